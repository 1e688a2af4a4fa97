"""Test-wide settings: offscreen MuJoCo through EGL, no Hub access."""

import os

from lerobot_videoglue.envs.metaworld_tasks import use_default_mujoco_gl

use_default_mujoco_gl()
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("SVT_LOG", "1")
