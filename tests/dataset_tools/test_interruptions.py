"""Interrupted runs keep every finished episode: SIGTERM (what `timeout`, `docker stop` and Slurm send) stops
`videoglue-metaworld-demos` like Ctrl-C, SIGKILL (the OOM killer) at any moment loses at most the episode being
written, a full disk is reported in one line; in each case `--resume` then gives exactly the uninterrupted dataset."""

import errno
import os
import random
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from convert_readback import read_back

from dataset_tools import staging
from dataset_tools.errors import ConversionError
from dataset_tools.staging import EPISODES_DIR, StagedDataset, staging_path

# Lossless video (h264 4:4:4 at CRF 0: frames come back within 2 levels of the render): through a lossy codec a
# one-level difference in one rendered pixel can move decoded pixels by 20 or more, so only a lossless comparison
# tells a resumed dataset from a wrong one without depending on the renderer being bit-exact across processes.
ARGS = ["--tasks", "reach-v3", "--episodes", "4", "--size", "32", "--steps-after-success", "0", "--crf", "0"]


def _demos(root: Path, *extra: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "dataset_tools.metaworld_demos", *ARGS, "--root", str(root),
                             "--repo-id", "local/test", *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env={**os.environ, "OMP_NUM_THREADS": "1"})


def _episodes_written(root: Path) -> int:
    folder = staging_path(root) / EPISODES_DIR
    return sum(1 for p in folder.iterdir() if p.name.isdigit()) if folder.is_dir() else 0


def _same_as(whole: Path, resumed: Path) -> None:
    (_, a), (_, b) = read_back(whole), read_back(resumed)
    assert [e.source for e in a] == [e.source for e in b] and len(a) == 4
    for x, y in zip(a, b, strict=True):
        assert x.length == y.length and np.array_equal(x.arrays["action"], y.arrays["action"])
        assert np.array_equal(x.arrays["observation.state"], y.arrays["observation.state"])
        assert np.abs(x.arrays["observation.images.corner2"] - y.arrays["observation.images.corner2"]).max() <= 3.0


@pytest.fixture(scope="module")
def whole(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("whole") / "demos"
    run = _demos(root)
    assert run.wait(timeout=600) == 0, run.stderr.read()[-2000:]
    return root


def test_sigterm_keeps_the_finished_episodes_and_resume_gives_the_uninterrupted_dataset(tmp_path: Path,
                                                                                         whole: Path) -> None:
    stopped = tmp_path / "stopped"
    run = _demos(stopped)
    deadline = time.monotonic() + 300
    while _episodes_written(stopped) < 1 and time.monotonic() < deadline and run.poll() is None:
        time.sleep(0.2)
    run.send_signal(signal.SIGTERM)
    _, err = run.communicate(timeout=300)
    assert run.returncode == 128 + signal.SIGTERM, err[-2000:]
    assert "stopped by SIGTERM" in err and "--resume" in err
    kept = _episodes_written(stopped)
    assert 1 <= kept < 4 and not stopped.exists()  # nothing half-written at the destination
    resumed = _demos(stopped, "--resume")
    assert resumed.wait(timeout=600) == 0, resumed.stderr.read()[-2000:]
    _same_as(whole, stopped)


@pytest.mark.parametrize("seed", [0, 1])
def test_sigkill_at_a_random_moment_loses_no_finished_episode(tmp_path: Path, whole: Path, seed: int) -> None:
    """Killed (no handler runs) at a random moment after the first finished episode, once or twice: what the journal
    holds is kept, and resuming until done gives the uninterrupted dataset."""
    killed = tmp_path / "killed"
    rng = random.Random(seed)
    for _ in range(2):
        run = _demos(killed, "--resume") if staging_path(killed).exists() else _demos(killed)
        start, deadline = _episodes_written(killed), time.monotonic() + 300
        while _episodes_written(killed) <= start and time.monotonic() < deadline and run.poll() is None:
            time.sleep(0.05)
        time.sleep(rng.uniform(0.0, 1.5))  # somewhere inside the next episode, or in its encoding
        if run.poll() is not None:
            break
        kept = _episodes_written(killed)
        run.kill()
        run.communicate(timeout=120)
        assert _episodes_written(killed) >= kept >= 1 and not killed.exists()
    resumed = _demos(killed, "--resume")
    assert resumed.wait(timeout=600) == 0, resumed.stderr.read()[-2000:]
    _same_as(whole, killed)


def test_a_full_disk_is_one_line_and_resume_works_once_space_is_freed(tmp_path: Path, monkeypatch) -> None:
    """LeRobot buries "No space left on device" under a KeyError; the writer says the disk is full and where, drops
    the partial episode, and the next run resumes from the finished ones."""
    features = {"action": {"dtype": "float32", "shape": (2,), "names": None}}

    def frames():  # fresh dicts: LeRobot's add_frame takes "task" out of the dict it is given
        return iter([{"action": np.full(2, i, np.float32), "task": "t"} for i in range(3)])

    root = tmp_path / "ds"
    real_save = staging.LeRobotDataset.save_episode
    full = {"now": False}

    def save_episode(self, *args, **kwargs):
        if full["now"]:
            try:
                raise OSError(errno.ENOSPC, "No space left on device")
            except OSError as exc:
                raise KeyError("size") from exc  # what LeRobot's writer raises on top
        return real_save(self, *args, **kwargs)

    monkeypatch.setattr(staging.LeRobotDataset, "save_episode", save_episode)
    message = r"the disk is full at .*\.ds\.partial .*1 complete episodes are kept there; free some space and rerun"
    with pytest.raises(ConversionError, match=message), StagedDataset(root, "local/test", 10, features) as staged:
        staged.add_episode("a", frames())
        full["now"] = True
        staged.add_episode("b", frames())
    assert not root.exists() and _episodes_written(root) == 1
    assert not (staging_path(root) / EPISODES_DIR / ".writing").exists()  # the partial episode's space is freed
    full["now"] = False
    with StagedDataset(root, "local/test", 10, features, resume=True) as staged:
        assert staged.sources == ["a"]
        staged.add_episode("b", frames())
    _, episodes = read_back(root)
    assert [e.source for e in episodes] == ["a", "b"] and all(e.length == 3 for e in episodes)
