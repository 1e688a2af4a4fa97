"""benchmarks/recovery_demos.py: the expert's episode starts where the low level left the env (not at reset), an
episode the low level solved is not kept, and the run writes a dataset of the demos' features with its outcomes."""

import json
from types import SimpleNamespace

import numpy as np
import pytest
import torch

from benchmarks import recovery_demos as rd

TASK = "reach-v3"


class ExpertAsLowLevel:
    """Stands in for a low level: acts as the scripted expert would in the env's state."""

    config = SimpleNamespace(image_key="observation.images.corner2")

    def __init__(self, env) -> None:
        self.env = env

    def reset(self) -> None:
        pass

    def eval(self) -> "ExpertAsLowLevel":
        return self

    def select_action(self, batch: dict) -> torch.Tensor:
        from lerobot_videoglue.envs.metaworld_experts import expert_action

        return torch.from_numpy(expert_action(self.env.task, self.env.raw_observation))[None]


class StandStill(ExpertAsLowLevel):
    def select_action(self, batch: dict) -> torch.Tensor:
        return torch.zeros(1, 4)


@pytest.fixture(scope="module")
def env():
    from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv

    env = MetaWorldRGBDEnv(TASK, cameras=["corner2"], image_size=32)
    yield env
    env.close()


def test_the_recording_starts_where_the_low_level_left_the_hand(env):
    text = "reach"
    low_level = ExpertAsLowLevel(env)
    obs, solved = rd.hand_over(low_level, env, 100, text, steps=5)
    assert not solved
    episodes = rd.recovery_episodes(low_level, env, 100, text, [5])
    frames = episodes[5]
    np.testing.assert_allclose(frames[0]["observation.state"], obs["agent_pos"], atol=1e-6)
    start, _ = env.reset(seed=100)
    assert np.linalg.norm(frames[0]["observation.state"][:3] - start["agent_pos"][:3]) > 1e-3  # not the reset pose
    assert frames[-1]["next.success"][0] and len(frames) < env._max_episode_steps - 5


def test_a_hand_over_the_low_level_already_solved_is_not_kept(env):
    episodes = rd.recovery_episodes(ExpertAsLowLevel(env), env, 100, "reach", [150])
    assert episodes == {150: "solved by the low level"}


def test_a_run_writes_the_kept_episodes_with_the_demos_features(tmp_path, monkeypatch):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from dataset_tools.metaworld_demos import demo_features
    from lerobot_videoglue.envs.metaworld_tasks import task_descriptions

    model = tmp_path / "model"
    model.mkdir()
    (model / "config.json").write_text("{}")
    made = []

    def stand_still(path):
        made.append(path)
        return StandStill(None)

    monkeypatch.setattr("lerobot_videoglue.policies.videoglue.modeling_videoglue.VideoGlueLowLevelPolicy."
                        "from_pretrained", staticmethod(stand_still))
    root = tmp_path / "recovery"
    rd.main(["--model", str(model), "--tasks", TASK, "--seeds", "1", "--handoffs", "3,1", "--image-size", "32",
             "--root", str(root)])
    result = json.loads((tmp_path / "recovery.json").read_text())
    assert made == [model] and result["handoffs"] == [1, 3] and result["episodes_kept"] == 2
    assert set(result["outcomes"]) == {f"{TASK}/seed=100/handoff=1", f"{TASK}/seed=100/handoff=3"}
    dataset = LeRobotDataset("local/recovery_demos", root=root)
    assert dataset.meta.total_episodes == 2 and set(demo_features(["corner2"], 32)) <= set(dataset.meta.features)
    assert dataset[0]["task"] == task_descriptions()[TASK]


def test_evaluation_seeds_and_a_missing_checkpoint_are_refused(tmp_path):
    with pytest.raises(SystemExit):
        rd.main(["--model", str(tmp_path), "--tasks", TASK, "--first-seed", "3", "--root", str(tmp_path / "r")])
    with pytest.raises(SystemExit):
        rd.main(["--model", str(tmp_path), "--tasks", TASK, "--root", str(tmp_path / "r")])


def test_noise_without_its_generator_is_refused(env):
    from dataset_tools.expert_rollouts import record_from

    obs, _ = env.reset(seed=100)
    with pytest.raises(ValueError, match=r"action_noise > 0 needs the generator"):
        record_from(env, obs, 5, 0, action_noise=0.1)
    frames, _ = record_from(env, obs, 3, 0)
    assert len(frames) == 3  # at most max_steps
