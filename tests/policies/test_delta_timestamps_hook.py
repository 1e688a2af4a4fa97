"""The plugin's one change to LeRobot's dataset factory: configs with a `delta_timestamps(ds_meta)` method (AVDC,
VideoGlue) choose the frames of each key; every LeRobot policy's config gets exactly LeRobot's own result."""

import importlib
import pkgutil
from types import SimpleNamespace

import lerobot.policies
import pytest
from lerobot.configs import PreTrainedConfig
from lerobot.datasets import factory

import lerobot_policy_videoglue  # noqa: F401  (installs the hook)
from lerobot_videoglue.policies import delta_timestamps
from lerobot_videoglue.policies.videoglue.configuration_videoglue import VideoGlueConfig, VideoGlueSubgoalConfig

CAMERA, OTHER = "observation.images.corner2", "observation.images.corner3"
FEATURES = {
    OTHER: {"dtype": "video", "shape": (64, 64, 3), "names": ["height", "width", "channels"]},
    CAMERA: {"dtype": "video", "shape": (64, 64, 3), "names": ["height", "width", "channels"]},
    "observation.depth.corner2": {"dtype": "video", "shape": (64, 64, 1), "names": ["height", "width", "channels"]},
    "observation.object_mask.corner2": {"dtype": "image", "shape": (64, 64, 1), "names": ["height", "width",
                                                                                        "channels"]},
    "observation.state": {"dtype": "float32", "shape": (4,), "names": None},
    "action": {"dtype": "float32", "shape": (4,), "names": None},
}
META = SimpleNamespace(features=FEATURES, fps=80, episodes={"dataset_from_index": [0], "dataset_to_index": [100]})


def _lerobot_configs() -> list[PreTrainedConfig]:
    """A default config of every LeRobot policy type that builds offline."""
    for module in pkgutil.iter_modules(lerobot.policies.__path__):
        if module.ispkg:
            try:
                importlib.import_module(f"lerobot.policies.{module.name}.configuration_{module.name}")
            except ImportError:
                continue
    configs = []
    for name, cls in PreTrainedConfig.get_known_choices().items():
        if name.startswith(("videoglue", "avdc")):
            continue
        try:
            configs.append(cls())
        except OSError:  # a config that downloads from the Hub when built
            continue
    return configs


def test_the_plugin_routes_lerobot_through_the_hook():
    assert factory.resolve_delta_timestamps is delta_timestamps.resolve_delta_timestamps


def test_every_lerobot_policy_gets_lerobots_own_delta_timestamps():
    configs = _lerobot_configs()
    assert {"act", "diffusion", "tdmpc", "vqbet"} <= {c.type for c in configs}
    for config in configs:
        assert factory.resolve_delta_timestamps(config, META) == delta_timestamps._lerobot_resolve(config, META), (
            config.type)


@pytest.mark.parametrize(("camera", "chosen"), [(None, OTHER), ("corner2", CAMERA)])  # None: the first RGB camera
def test_videoglue_decodes_only_its_camera_at_its_offsets_and_the_action_chunk(camera, chosen):
    config = VideoGlueConfig(device="cpu", goal_offset_stride=4, camera=camera)
    timestamps = factory.resolve_delta_timestamps(config, META)
    assert config.image_key == chosen and config.camera == chosen.removeprefix("observation.images.")
    assert timestamps == {chosen: [k * 4 / 80 for k in range(7)], "action": [k / 80 for k in range(4)]}
    subgoal = factory.resolve_delta_timestamps(VideoGlueSubgoalConfig(device="cpu"), META)
    assert subgoal == {OTHER: [0.0, 20 / 80]}  # the generator reads no action


def test_a_datasets_unnamed_camera_is_named_by_its_full_key():
    features = {"observation.image": FEATURES[CAMERA], "action": FEATURES["action"]}
    config = VideoGlueConfig(device="cpu", goal_offset_stride=4)
    timestamps = factory.resolve_delta_timestamps(config, SimpleNamespace(features=features, fps=10))
    assert config.camera == config.image_key == "observation.image" and "observation.image" in timestamps
