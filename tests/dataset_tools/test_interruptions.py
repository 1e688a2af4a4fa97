"""SIGTERM (what `timeout`, `docker stop` and Slurm send) stops `videoglue-metaworld-demos` like Ctrl-C: the
complete episodes are kept, the exit says so, and `--resume` then gives exactly the uninterrupted dataset."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from convert_readback import read_back

from dataset_tools.staging import SOURCES_FILE, staging_path

ARGS = ["--tasks", "reach-v3", "--episodes", "4", "--size", "32", "--steps-after-success", "0"]


def _demos(root: Path, *extra: str) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "dataset_tools.metaworld_demos", *ARGS, "--root", str(root),
                             "--repo-id", "local/test", *extra], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env={**os.environ, "OMP_NUM_THREADS": "1"})


def _episodes_written(root: Path) -> int:
    path = staging_path(root) / SOURCES_FILE
    try:
        return len(json.loads(path.read_text())["episodes"])
    except (OSError, ValueError):
        return 0


def test_sigterm_keeps_the_finished_episodes_and_resume_gives_the_uninterrupted_dataset(tmp_path: Path) -> None:
    whole = _demos(tmp_path / "whole")
    assert whole.wait(timeout=600) == 0, whole.stderr.read()[-2000:]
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
    (_, a), (_, b) = read_back(tmp_path / "whole"), read_back(stopped)
    assert [e.source for e in a] == [e.source for e in b] and len(a) == 4
    for x, y in zip(a, b, strict=True):
        assert x.length == y.length and np.array_equal(x.arrays["action"], y.arrays["action"])
        assert np.array_equal(x.arrays["observation.state"], y.arrays["observation.state"])
