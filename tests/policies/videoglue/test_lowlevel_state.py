"""The low level's robot-state input (`lowlevel.state_input`): lerobot-train feeds it `observation.state` and the
part keeps the state's range in its weights; acting reads the state, the saved checkpoint acts the same, and a
dataset, batch or mode without a state is refused by name."""


import pytest
import torch
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.utils.constants import OBS_STATE
from videoglue_fixtures import (
    EPISODE_LENGTH,
    STATS,
    acting_batch,
    state_config,
    tiny_config,
    train_state_lowlevel,
)

import lerobot_policy_videoglue  # noqa: F401
from lerobot_videoglue.policies.videoglue.configuration_videoglue import LowLevelConfig, VideoGlueLowLevelConfig
from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGlueLowLevelPolicy


@pytest.mark.parametrize("head", ["regression", "diffusion"])
def test_the_state_reaches_the_head_and_survives_save_and_load(head, tmp_path):
    policy = VideoGlueLowLevelPolicy(state_config(action_head=head), dataset_stats=STATS).eval()
    assert policy.config.lowlevel.state_dim == 4 and OBS_STATE in policy.config.input_features
    low = torch.zeros(2, 4)
    high = torch.full((2, 4), 2.0)
    assert torch.equal(policy.lowlevel.normalize_state(high), torch.ones(2, 4))
    torch.manual_seed(0)
    at_low = policy.predict_action_chunk(acting_batch(low))
    torch.manual_seed(0)
    assert not torch.allclose(at_low, policy.predict_action_chunk(acting_batch(high)))
    policy.save_pretrained(tmp_path)
    loaded = VideoGlueLowLevelPolicy.from_pretrained(tmp_path).eval()
    assert torch.equal(loaded.lowlevel.state_high, torch.full((4,), 2.0))
    torch.manual_seed(0)
    assert torch.allclose(loaded.predict_action_chunk(acting_batch(low)), at_low)


def test_a_missing_state_is_named():
    policy = VideoGlueLowLevelPolicy(state_config(), dataset_stats=STATS).eval()
    batch = acting_batch(torch.zeros(2, 4))
    del batch[OBS_STATE]
    with pytest.raises(KeyError, match="observation.state"):
        policy.select_action(batch)
    without = tiny_config(VideoGlueLowLevelConfig, lowlevel={"state_input": True})
    with pytest.raises(ValueError, match="lowlevel.state_input reads observation.state"):
        without.validate_features()
    with pytest.raises(ValueError, match="mode 'unipi'"):
        LowLevelConfig(state_input=True).check("unipi")


def test_a_low_level_without_state_input_drops_the_state():
    config = tiny_config(VideoGlueLowLevelConfig)
    config.input_features[OBS_STATE] = PolicyFeature(FeatureType.STATE, (4,))
    policy = VideoGlueLowLevelPolicy(config, dataset_stats=STATS)
    assert list(policy.config.input_features) == [policy.config.image_key]
    assert not hasattr(policy.lowlevel, "state_low")


def test_lerobot_train_feeds_the_state_and_the_part_keeps_its_range(toy_dataset, tmp_path, monkeypatch):
    policy = VideoGlueLowLevelPolicy.from_pretrained(train_state_lowlevel(toy_dataset, tmp_path / "train",
                                                                          monkeypatch))
    assert policy.config.training_metrics["lowlevel_steps"] == 2
    # the toy dataset's state is t / 30 in every dimension, t = 0 .. EPISODE_LENGTH - 1
    assert torch.allclose(policy.lowlevel.state_low, torch.zeros(4))
    assert torch.allclose(policy.lowlevel.state_high, torch.full((4,), (EPISODE_LENGTH - 1) / 30))


@pytest.mark.parametrize(("key", "field"), [("action", "action_dim"), (OBS_STATE, "state_dim")])
def test_a_width_other_than_the_low_levels_is_refused_by_name(key, field):
    config = state_config(**{field: 3})
    with pytest.raises(ValueError, match=f"built for a 3-D {key} but the dataset or env has 4-D"):
        config.validate_features()
    config = state_config()
    config.input_features[OBS_STATE] = PolicyFeature(FeatureType.STATE, (2, 2))
    with pytest.raises(ValueError, match="observation.state must be a vector"):
        config.validate_features()


def test_a_composite_plugs_in_a_state_reading_low_level_with_its_range(tmp_path):
    from lerobot_videoglue.policies.videoglue.configuration_videoglue import VideoGlueConfig
    from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGluePolicy

    part = VideoGlueLowLevelPolicy(state_config(action_head="regression"), dataset_stats=STATS).eval()
    part.save_pretrained(tmp_path / "lowlevel")
    composite = VideoGluePolicy(tiny_config(VideoGlueConfig, lowlevel={"path": str(tmp_path / "lowlevel")}))
    assert composite.config.input_features[OBS_STATE].shape == (4,) and "lowlevel" not in composite.config.trained_parts
    assert torch.equal(composite.lowlevel.state_high, torch.full((4,), 2.0))
    batch = acting_batch(torch.rand(2, 4) * 2)
    assert torch.allclose(composite.eval().predict_action_chunk(batch), part.predict_action_chunk(batch))
