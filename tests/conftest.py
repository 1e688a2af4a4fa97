"""Test-wide settings: offscreen MuJoCo through EGL, no Hub access, progress bars locked per process."""

import os
import threading

import pytest
import torch
import tqdm

from lerobot_videoglue.envs.metaworld_tasks import use_default_mujoco_gl

use_default_mujoco_gl()
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("SVT_LOG", "1")
# tqdm's default lock includes a multiprocessing lock, a semaphore that forked processes share: one mutmut child
# killed at its timeout while holding it left every later child that drew a progress bar waiting on it forever.
tqdm.tqdm.set_lock(threading.RLock())


@pytest.fixture
def one_thread():
    """Torch on one thread for the test (bit-exact resumes; several threads on a busy machine are several times
    slower); the session's setting comes back afterwards."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)
