"""The plugin's check at load: `lerobot-eval`'s `make_policy` on an env without what AVDC acts from stops before the
first episode with the missing keys; our env passes; features from a dataset and every LeRobot config get exactly
LeRobot's own check."""

import pytest
from lerobot.configs import FeatureType, PolicyFeature, PreTrainedConfig
from lerobot.envs.configs import MetaworldEnv
from lerobot.policies import factory
from lerobot.policies.act.configuration_act import ACTConfig

import lerobot_policy_videoglue  # noqa: F401  (installs the hook)
from lerobot_videoglue.envs.configuration_metaworld_rgbd import MetaWorldRGBDEnvConfig
from lerobot_videoglue.keys import camera_keys
from lerobot_videoglue.models.video_unet import VideoUNetConfig
from lerobot_videoglue.policies import env_features
from lerobot_videoglue.policies.avdc.configuration_avdc import AVDCConfig
from lerobot_videoglue.policies.avdc.modeling_avdc import AVDCPolicy

KEYS = camera_keys("corner2")


@pytest.fixture(scope="module")
def avdc_checkpoint(tmp_path_factory) -> str:
    config = AVDCConfig(device="cpu", text_encoder="hashed", image_size=(32, 32), sampler="ddim", sampling_steps=2,
                        unet=VideoUNetConfig.tiny(attention_norm="frame"),
                        input_features={KEYS.image: PolicyFeature(FeatureType.VISUAL, (3, 64, 64))})
    path = tmp_path_factory.mktemp("avdc") / "pretrained_model"
    AVDCPolicy(config).save_pretrained(path)
    return str(path)


def load_config(path: str) -> PreTrainedConfig:
    config = PreTrainedConfig.from_pretrained(path)
    config.pretrained_path = path
    return config


def test_the_plugin_routes_lerobots_factory_through_the_hook():
    assert factory.validate_visual_features_consistency is env_features.validate_visual_features_consistency


def test_avdc_on_lerobots_rgb_only_metaworld_env_is_refused_at_load_naming_depth_mask_and_camera_matrix(
        avdc_checkpoint):
    missing = (r"without \['observation.images.corner2', 'observation.depth.corner2', "
               r"'observation.object_mask.corner2', 'observation.camera_matrix.corner2'\]")
    with pytest.raises(ValueError, match=missing + ".*--env.type=metaworld_rgbd"):
        factory.make_policy(load_config(avdc_checkpoint), env_cfg=MetaworldEnv(task="push-v3"))


def test_avdc_on_our_env_with_its_camera_loads(avdc_checkpoint):
    policy = factory.make_policy(load_config(avdc_checkpoint), env_cfg=MetaWorldRGBDEnvConfig(task="push-v3"))
    assert isinstance(policy, AVDCPolicy)


def test_features_from_a_dataset_are_not_asked_about_acting(avdc_checkpoint):
    config = load_config(avdc_checkpoint)
    config._runtime_dataset_meta = object()  # what make_policy sets when it builds from a dataset
    env_features.validate_visual_features_consistency(config, {KEYS.image: PolicyFeature(FeatureType.VISUAL,
                                                                                          (3, 64, 64))})


def test_a_lerobot_config_gets_lerobots_own_check():
    config = ACTConfig(input_features={"observation.images.top": PolicyFeature(FeatureType.VISUAL, (3, 8, 8))})
    same = {"observation.images.top": PolicyFeature(FeatureType.VISUAL, (3, 8, 8))}
    other = {"observation.images.side": PolicyFeature(FeatureType.VISUAL, (3, 8, 8))}
    env_features.validate_visual_features_consistency(config, same)
    with pytest.raises(ValueError) as ours:
        env_features.validate_visual_features_consistency(config, other)
    with pytest.raises(ValueError) as lerobots:
        env_features._lerobot_validate(config, other)
    assert str(ours.value) == str(lerobots.value)
