"""The per-camera observation key scheme, shared by the env, its LeRobot feature maps, the demo generator, the
converters and the policies (so that a dataset and the env agree without a rename map).

For a camera `<cam>` a policy sees:
    observation.images.<cam>         (B, 3, H, W) RGB in [0, 1]
    observation.depth.<cam>          (B, 1, H, W) planar depth, metres
    observation.object_mask.<cam>    (B, 1, H, W) the task object's mask, {0, 1}
    observation.camera_matrix.<cam>  (B, 3, 4) world-to-pixel projection of the image as returned
and `observation.state`. The env's raw observation holds the image under `pixels[<cam>]` and the other three under
the key without the `observation.` prefix (`depth.<cam>`, ...), which LeRobot's `preprocess_observation` maps back.
"""

from dataclasses import dataclass

OBS_PREFIX = "observation."
IMAGE_PREFIX = "observation.images."
DEPTH_PREFIX = "observation.depth."
MASK_PREFIX = "observation.object_mask."
CAMERA_MATRIX_PREFIX = "observation.camera_matrix."
STATE_KEY = "observation.state"
PER_PIXEL_PREFIXES = (DEPTH_PREFIX, MASK_PREFIX)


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
