"""The low level's goal-state target (`lowlevel.goal_state_weight`): training decodes `observation.state` at the
camera's offsets, the part takes each row's goal state at the offset its goal was drawn from, lerobot-train runs it
and the checkpoint acts from images and the current state alone; a config that cannot use it is refused by name;
with `goal_state_from='goal_image'` a reader of the goal image alone learns it and survives a checkpoint."""

from types import SimpleNamespace

import pytest
import torch
from lerobot.datasets import factory
from lerobot.utils.constants import OBS_STATE
from videoglue_fixtures import STATS, acting_batch, state_config, train_state_lowlevel

import lerobot_policy_videoglue  # noqa: F401  (installs the delta-timestamps hook)
from lerobot_videoglue.policies.videoglue.configuration_videoglue import LowLevelConfig
from lerobot_videoglue.policies.videoglue.frames import FrameWindow
from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGlueLowLevelPolicy

GOAL_STATE = {"action_head": "regression", "goal_state_weight": 1.0}


def test_training_decodes_the_state_at_the_cameras_offsets_only_with_the_goal_state():
    features = {"observation.images.corner2": {"dtype": "video", "shape": (32, 32, 3),
                                              "names": ["height", "width", "channels"]},
                OBS_STATE: {"dtype": "float32", "shape": (4,), "names": None},
                "action": {"dtype": "float32", "shape": (4,), "names": None}}
    meta = SimpleNamespace(features=features, fps=10)
    config = state_config(**GOAL_STATE)
    assert config.state_delta_indices == config.observation_delta_indices and len(config.observation_delta_indices) > 1
    timestamps = factory.resolve_delta_timestamps(config, meta)
    assert timestamps[OBS_STATE] == timestamps[config.image_key]
    assert OBS_STATE not in factory.resolve_delta_timestamps(state_config(action_head="regression"), meta)
    assert state_config(action_head="regression").state_delta_indices is None


def test_each_rows_goal_state_is_the_one_at_its_goals_offset():
    part = VideoGlueLowLevelPolicy(state_config(**GOAL_STATE), dataset_stats=STATS).lowlevel
    offsets = [0, 4, 8]
    window = FrameWindow(torch.zeros(3, 3, 3, 8, 8), None, offsets)
    state = torch.arange(3 * 3 * 4, dtype=torch.float32).view(3, 3, 4) / 18  # inside the stats' box [0, 2]
    current, displacement = part.training_states(window, state, torch.tensor([8, 0, 4]))
    normalised = state - 1  # (2 s / 2) - 1
    assert torch.allclose(current, normalised[:, 0])
    expected = torch.stack([normalised[0, 2], normalised[1, 0], normalised[2, 1]]) - normalised[:, 0]
    assert torch.allclose(displacement, expected)
    with pytest.raises(ValueError, match=r"observation.state \(B, T, S\) at the camera's offsets \[0, 4, 8\]"):
        part.training_states(window, state[:, 0], torch.tensor([8, 0, 4]))
    with pytest.raises(ValueError, match=r"must be \(B, T=3, S\)"):
        part.training_states(window, state[:, :2], torch.tensor([8, 0, 4]))
    plain = VideoGlueLowLevelPolicy(state_config(action_head="regression"), dataset_stats=STATS).lowlevel
    current, displacement = plain.training_states(window, state[:, 0], torch.tensor([8, 0, 4]))
    assert displacement is None and torch.allclose(current, normalised[:, 0])


def test_other_goals_train_the_readout_on_each_observation_with_the_previous_rows_goal(monkeypatch):
    part = VideoGlueLowLevelPolicy(state_config(**GOAL_STATE, goal_state_other_goals=True),
                                   dataset_stats=STATS).lowlevel
    offsets = [0, 8]
    window = FrameWindow(torch.rand(3, 2, 3, 32, 32), None, offsets)
    state = torch.rand(3, 2, 4) * 2  # inside the stats' box [0, 2]: normalised = state - 1
    seen = {}

    def head_loss(obs, goal, actions, mask, state, goal_displacement):
        seen["goal"] = goal
        return torch.tensor(1.0)

    def readout_loss(obs, goal, goal_displacement):
        seen["other"], seen["target"] = goal, goal_displacement
        return torch.tensor(2.0)

    monkeypatch.setattr(part.head, "loss", head_loss)
    monkeypatch.setattr(part.head, "goal_state_loss", readout_loss)
    loss, _ = part.loss(window, torch.zeros(3, 4, 4), None, [8], state)
    assert loss.item() == 3.0
    assert torch.equal(seen["other"], seen["goal"][[2, 0, 1]])
    normalised = state - 1
    assert torch.allclose(seen["target"], normalised[[2, 0, 1], 1] - normalised[:, 0])


def test_a_config_that_cannot_learn_the_goal_state_is_refused_by_name():
    for fields in ({"goal_state_weight": 1.0, "state_input": True},
                   {"goal_state_weight": 1.0, "action_head": "regression"}):
        with pytest.raises(ValueError, match="state_input=true and --policy.lowlevel.action_head=regression"):
            LowLevelConfig(**fields).check("susie")
    with pytest.raises(ValueError, match="goal_state_weight must be >= 0"):
        LowLevelConfig(goal_state_weight=-1.0).check("susie")
    with pytest.raises(ValueError, match="goal_state_other_goals trains the goal-state readout"):
        LowLevelConfig(goal_state_other_goals=True, state_input=True, action_head="regression").check("susie")
    reads_state = {"state_input": True, "action_head": "regression"}
    with pytest.raises(ValueError, match="goal_state_from='goal_image' chooses what predicts the goal's state"):
        LowLevelConfig(goal_state_from="goal_image", **reads_state).check("susie")
    with pytest.raises(ValueError, match="set --policy.lowlevel.goal_state_other_goals=false"):
        LowLevelConfig(goal_state_from="goal_image", goal_state_other_goals=True, goal_state_weight=1.0,
                       **reads_state).check("susie")
    with pytest.raises(ValueError, match="image_dropout hides the image features"):
        config = LowLevelConfig(action_head="regression")
        config.regression_head.image_dropout = 0.5
        config.check("susie")
    with pytest.raises(ValueError, match=r"lowlevel.goal_state_from must be one of \('pair', 'goal_image'\)"):
        LowLevelConfig(goal_state_from="observation", goal_state_weight=1.0, **reads_state).check("susie")


def test_the_regression_heads_image_dropout_reaches_the_head():
    config = state_config(action_head="regression")
    config.lowlevel.regression_head.image_dropout = 0.25
    assert VideoGlueLowLevelPolicy(config, dataset_stats=STATS).lowlevel.head.image_dropout == 0.25


def test_a_low_level_reading_the_goal_image_alone_trains_its_reader_and_keeps_it_through_a_checkpoint(tmp_path):
    policy = VideoGlueLowLevelPolicy(state_config(**GOAL_STATE, goal_state_from="goal_image"), dataset_stats=STATS)
    part = policy.lowlevel
    assert part.head.goal_state is None and part.head.goal_reader is not None
    window = FrameWindow(torch.rand(3, 2, 3, 32, 32), None, [0, 8])
    loss, _ = part.loss(window, torch.zeros(3, 4, 4), None, [8], torch.rand(3, 2, 4) * 2)
    loss.backward()
    assert part.head.goal_reader[1].weight.grad.abs().sum() > 0
    policy.save_pretrained(tmp_path)
    loaded = VideoGlueLowLevelPolicy.from_pretrained(tmp_path)
    assert loaded.config.lowlevel.goal_state_from == "goal_image"
    reader = loaded.lowlevel.head.goal_reader.state_dict()
    assert all(torch.equal(v, reader[k]) for k, v in part.head.goal_reader.state_dict().items())


def test_lerobot_train_learns_the_goal_state_and_the_checkpoint_acts_from_images(toy_dataset, tmp_path, monkeypatch):
    checkpoint = train_state_lowlevel(toy_dataset, tmp_path / "train", monkeypatch,
                                      "--policy.lowlevel.goal_state_weight=0.5",
                                      "--policy.lowlevel.goal_state_other_goals=true")
    policy = VideoGlueLowLevelPolicy.from_pretrained(checkpoint).eval()
    assert policy.config.lowlevel.goal_state_weight == 0.5 and policy.lowlevel.head.goal_state is not None
    assert policy.config.lowlevel.goal_state_other_goals
    assert policy.predict_action_chunk(acting_batch(torch.rand(2, 4))).shape[-1] == 4
