"""Which camera a policy reads: one rule and one set of messages for both policies.

A policy reads one RGB camera (VISUAL, 3 channels; depth and masks are never read as images). `camera` names it as
`--env.camera` does (`corner2` is `observation.images.corner2`), or gives a dataset's unnamed camera by its full
key (LeRobot's `observation.image`) where the policy allows that; unset, the first RGB camera is taken
(`observation.images.*` first, in the dataset's order, as LeRobot's own policies take `image_features`) and the
choice is logged.
"""

import logging

from lerobot.configs import FeatureType, PolicyFeature

from lerobot_videoglue.keys import IMAGE_PREFIX, PER_PIXEL_PREFIXES, camera_keys, camera_of_image_key

log = logging.getLogger(__name__)


def camera_name(key: str) -> str:
    """The `camera` field's value for an image key: the name of `observation.images.<name>`, else the key."""
    return camera_of_image_key(key) if key.startswith(IMAGE_PREFIX) else key


def image_key_of(camera: str) -> str:
    """The image key a `camera` value reads: a full `observation.*` key as it is, a name as its
    `observation.images.<name>`."""
    return camera if camera.startswith("observation.") else camera_keys(camera).image


def rgb_cameras(features: dict[str, PolicyFeature], named_only: bool = False) -> list[str]:
    """The RGB camera keys (VISUAL, 3 channels, not depth or masks) of policy features, `observation.images.*`
    first, each group in the features' order; `named_only`: only `observation.images.*`."""
    cameras = [key for key, ft in features.items()
               if ft.type is FeatureType.VISUAL and not key.startswith(PER_PIXEL_PREFIXES) and ft.shape[0] == 3
               and (key.startswith(IMAGE_PREFIX) or not named_only)]
    return sorted(cameras, key=lambda key: not key.startswith(IMAGE_PREFIX))  # stable: the features' order


def choose_camera(policy_type: str, camera: str | None, features: dict[str, PolicyFeature], named_only: bool = False,
                  hint: str = "") -> str:
    """The image key `policy_type` reads among `features` (see the module docstring).

    Raises:
        ValueError: there is no RGB camera (naming the inputs, then `hint`), or `camera` is not an input or not
            RGB (naming the RGB cameras there are).
    """
    cameras = rgb_cameras(features, named_only)
    if camera is None:
        if not cameras:
            raise ValueError(
                f"{policy_type} needs an RGB camera ({IMAGE_PREFIX}<camera>, shape (3, H, W)); the inputs are "
                f"{ {k: (ft.type.name, ft.shape) for k, ft in features.items()} }" + (f". {hint}" if hint else ""))
        log.info("%s: RGB cameras %s; reading %s (set --policy.camera to choose)", policy_type, cameras, cameras[0])
        return cameras[0]
    key = image_key_of(camera)
    if key not in features:
        raise ValueError(f"{policy_type}: camera={camera!r} ({key}) is not an input; the RGB cameras are {cameras}")
    if key not in cameras:
        raise ValueError(f"{policy_type}: camera={camera!r} ({key}) is not an RGB camera (3, H, W): {features[key]}"
                         + ("" if key.startswith(IMAGE_PREFIX) or not named_only else
                            f"; {policy_type} reads {IMAGE_PREFIX}<camera> with its depth and masks"))
    return key
