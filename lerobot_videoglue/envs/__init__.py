"""Env plugins. Importing this registers `--env.type=metaworld_rgbd` and its gym id (no simulator import)."""

import gymnasium as gym

from lerobot_videoglue.envs.configuration_metaworld_rgbd import GYM_ID, MetaWorldRGBDEnvConfig

if GYM_ID not in gym.registry:
    gym.register(id=GYM_ID, entry_point="lerobot_videoglue.envs.metaworld_rgbd:MetaWorldRGBDEnv")

__all__ = ["GYM_ID", "MetaWorldRGBDEnvConfig"]
