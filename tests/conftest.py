"""Test-wide settings: offscreen MuJoCo through EGL, no Hub access."""

import os

import pytest
import torch

from lerobot_videoglue.envs.metaworld_tasks import use_default_mujoco_gl

use_default_mujoco_gl()
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("SVT_LOG", "1")


@pytest.fixture
def one_thread():
    """Torch on one thread for the test (bit-exact resumes; several threads on a busy machine are several times
    slower); the session's setting comes back afterwards."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)
