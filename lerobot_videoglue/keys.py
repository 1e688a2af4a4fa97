"""The observation key scheme, shared by the env, its LeRobot feature maps, the demo generator, the converters and the
policies (so that a dataset and the env agree without a rename map).

For a camera `<cam>` a policy sees:
    observation.images.<cam>         (B, 3, H, W) RGB in [0, 1]
    observation.depth.<cam>          (B, 1, H, W) planar depth, metres
    observation.object_mask.<cam>    (B, 1, H, W) the task object's mask, {0, 1}
    observation.camera_matrix.<cam>  (B, 3, 4) world-to-pixel projection of the image as returned
and `observation.state`. The env's raw observation holds the image under `pixels[<cam>]` and the other three under
the key without the `observation.` prefix (`depth.<cam>`, ...), which LeRobot's `preprocess_observation` maps back.

In a LeRobotDataset (`camera_features`) the image is an RGB video, depth a LeRobot depth video (metres), the mask a
lossless uint16 image (never video: AV1 is lossy) and the camera matrix float32. Datasets converted from single-camera
video call their camera `MAIN_CAMERA`. They are read back with `VIDEO_BACKEND` (torchcodec needs FFmpeg's shared
libraries, which a machine may not have).
"""

from dataclasses import dataclass
from typing import Any, Literal, get_args

OBS_PREFIX = "observation."
IMAGE_PREFIX = "observation.images."
DEPTH_PREFIX = "observation.depth."
MASK_PREFIX = "observation.object_mask."
CAMERA_MATRIX_PREFIX = "observation.camera_matrix."
STATE_KEY = "observation.state"
SUBGOAL_KEY = "observation.subgoal"  # a goal image given to VideoGlue's low level (oracle-subgoal runs), (B, 3, H, W)
PER_PIXEL_PREFIXES = (DEPTH_PREFIX, MASK_PREFIX)
MAIN_CAMERA = "main"
VIDEO_BACKEND = "pyav"
PIXEL_NAMES = ("height", "width", "channels")  # the `names` of every per-pixel feature

CameraStream = Literal["image", "depth", "object_mask", "camera_matrix"]
CAMERA_STREAMS: tuple[CameraStream, ...] = get_args(CameraStream)


@dataclass(frozen=True)
class CameraKeys:
    """The keys of one camera: policy/dataset keys, and the env's raw observation and feature-map keys."""

    camera: str

    @property
    def image(self) -> str:
        return f"{IMAGE_PREFIX}{self.camera}"

    @property
    def depth(self) -> str:
        return f"{DEPTH_PREFIX}{self.camera}"

    @property
    def object_mask(self) -> str:
        return f"{MASK_PREFIX}{self.camera}"

    @property
    def camera_matrix(self) -> str:
        return f"{CAMERA_MATRIX_PREFIX}{self.camera}"

    @property
    def geometry(self) -> tuple[str, str, str]:
        """The keys AVDC's action pipeline needs besides the image: depth, object mask, camera matrix."""
        return self.depth, self.object_mask, self.camera_matrix

    @property
    def env_pixels(self) -> str:
        """The env feature key of the RGB image (`pixels` is a dict of cameras in the raw observation)."""
        return f"pixels/{self.camera}"


def camera_keys(camera: str) -> CameraKeys:
    """The keys of camera `camera`, e.g. `camera_keys("corner2").depth == "observation.depth.corner2"`."""
    return CameraKeys(camera)


def env_key(key: str) -> str:
    """The raw env observation (and env feature) key of a non-image key: `observation.depth.c` -> `depth.c`."""
    return key.removeprefix(OBS_PREFIX)


def camera_of_image_key(key: str) -> str:
    """`observation.images.<cam>` -> `<cam>`.

    Raises:
        ValueError: if `key` is not an image key of this scheme.
    """
    if not key.startswith(IMAGE_PREFIX) or key.endswith("_is_pad"):
        raise ValueError(f"{key!r} is not a camera image key ({IMAGE_PREFIX}<camera>)")
    return key.removeprefix(IMAGE_PREFIX)


def camera_features(camera: str, height: int, width: int,
                    streams: tuple[CameraStream, ...] = CAMERA_STREAMS) -> dict[str, dict[str, Any]]:
    """LeRobot feature entries (plain dicts) of `camera`'s `streams` for height x width pixel frames.

    image: RGB video (H, W, 3); depth: depth video (H, W, 1) in metres; object_mask: uint16 image (H, W, 1);
    camera_matrix: float32 (3, 4).
    """
    keys = camera_keys(camera)
    stored: dict[CameraStream, dict[str, Any]] = {
        "image": {"dtype": "video", "shape": (height, width, 3), "names": list(PIXEL_NAMES)},
        "depth": {"dtype": "video", "shape": (height, width, 1), "names": list(PIXEL_NAMES),
                  "info": {"is_depth_map": True}},
        "object_mask": {"dtype": "image", "shape": (height, width, 1), "names": list(PIXEL_NAMES)},
        "camera_matrix": {"dtype": "float32", "shape": (3, 4), "names": ["row", "col"]},
    }
    return {getattr(keys, stream): stored[stream] for stream in streams}


def camera_stream_of_key(key: str) -> tuple[str, CameraStream] | None:
    """(camera, stream) of a per-camera key, e.g. `observation.depth.c` -> ("c", "depth"); None for other keys."""
    for stream in CAMERA_STREAMS:
        prefix = getattr(camera_keys(""), stream)
        if key.startswith(prefix) and len(key) > len(prefix) and not key.endswith("_is_pad"):
            return key.removeprefix(prefix), stream
    return None
