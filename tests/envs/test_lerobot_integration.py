"""LeRobot sees the plugin: discovery by distribution name, env registry, make_env with async workers."""

import subprocess
import sys

import numpy as np
import pytest


def test_plugin_is_discovered_by_lerobot():
    code = (
        "from lerobot.utils.import_utils import register_third_party_plugins\n"
        "from lerobot.envs.configs import EnvConfig\n"
        "register_third_party_plugins()\n"
        "print(sorted(EnvConfig.get_known_choices()))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert "'metaworld_rgbd'" in out


def test_config_rejects_unknown_task_with_valid_names():
    from lerobot_videoglue.envs.configuration_metaworld_rgbd import MetaWorldRGBDEnvConfig

    with pytest.raises(ValueError, match="Valid v3 names: .*push-v3"):
        MetaWorldRGBDEnvConfig(task="push-v9")


def test_make_env_rolls_out_two_async_envs():
    from lerobot.envs.factory import make_env
    from lerobot.envs.utils import preprocess_observation

    from lerobot_videoglue.envs.configuration_metaworld_rgbd import MetaWorldRGBDEnvConfig

    cfg = MetaWorldRGBDEnvConfig(task="reach-v3", camera="corner2", image_size=64, episode_length=5)
    envs = make_env(cfg, n_envs=2, use_async_envs=True)
    vec = envs["reach-v3"][0]
    try:
        assert type(vec).__name__ == "AsyncVectorEnv"
        obs, _ = vec.reset(seed=[0, 1])
        assert list(vec.get_attr("task_description")) == ["Reach a goal position"] * 2
        assert list(vec.get_attr("task")) == ["reach-v3"] * 2
        flags = []
        for _ in range(5):
            obs, _, terminated, truncated, _ = vec.step(np.zeros((2, 4), np.float32))
            flags.append((terminated.tolist(), truncated.tolist()))
        # A still arm never succeeds; both envs truncate exactly at episode_length (5), not before.
        assert flags == [([False, False], [False, False])] * 4 + [([False, False], [True, True])]
        batch = preprocess_observation(obs)
        batch["task"] = list(vec.call("task_description"))
        pre, _ = cfg.get_env_processors()
        out = pre(batch)  # what lerobot-eval does before the policy's own preprocessor
        assert out["observation.images.corner2"].shape == (2, 3, 64, 64)
        assert out["observation.depth.corner2"].shape == (2, 1, 64, 64)
        assert out["observation.object_mask.corner2"].shape == (2, 1, 64, 64)
        assert out["observation.camera_matrix.corner2"].shape == (2, 3, 4)
        assert out["observation.state"].shape == (2, 4)
        # Different seeds place the goal differently, so the two renders differ.
        assert not np.allclose(obs["pixels"]["corner2"][0], obs["pixels"]["corner2"][1])
    finally:
        vec.close()
