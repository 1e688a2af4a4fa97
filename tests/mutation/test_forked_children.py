"""mutmut forks a child per mutant and kills one at its timeout; a later child must still draw its progress bars
(tests/conftest.py locks tqdm per process: its default lock holds a semaphore that forked processes share)."""

import os
import signal
import time

import tqdm


def test_a_child_killed_inside_the_progress_bar_lock_does_not_freeze_later_children() -> None:
    lock = tqdm.tqdm.get_lock()
    holder = os.fork()
    if holder == 0:  # holds the lock until killed, as a mutant's tests can when their time runs out
        lock.acquire()
        time.sleep(60)
        os._exit(0)
    time.sleep(0.5)
    os.kill(holder, signal.SIGKILL)
    os.waitpid(holder, 0)
    drawer = os.fork()
    if drawer == 0:
        for _ in tqdm.tqdm(range(3), disable=False):
            pass
        os._exit(0)
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline:
        done, status = os.waitpid(drawer, os.WNOHANG)
        if done:
            assert os.waitstatus_to_exitcode(status) == 0
            return
        time.sleep(0.05)
    os.kill(drawer, signal.SIGKILL)
    os.waitpid(drawer, 0)
    raise AssertionError("a child that draws a progress bar waited on the lock a killed child held")
