"""The benchmarks' command runner: a CPU-time budget counts the whole process tree and stops it when spent."""

import sys
import time
from pathlib import Path

import psutil

from benchmarks.common import cpu_seconds, run

SPIN = "import time\nend = time.time() + {s}\nwhile time.time() < end: pass\n"
PARENT_OF_SPINNER = ("import subprocess, sys\nsubprocess.run([sys.executable, '-c', {child!r}])\n"
                     "import time\ntime.sleep(30)\n")


def test_a_cpu_budget_stops_a_process_tree_whose_child_does_the_work(tmp_path: Path) -> None:
    script = PARENT_OF_SPINNER.format(child=SPIN.format(s=30))  # the parent sleeps; its child spins
    start = time.monotonic()
    stopped = run([sys.executable, "-c", script], tmp_path / "log", cpu_budget_s=1.5)
    elapsed = time.monotonic() - start
    assert stopped and 1.5 <= elapsed < 20  # the child's CPU time counted (the parent alone never reaches 1.5 s)


def test_a_run_within_its_budget_finishes_normally(tmp_path: Path) -> None:
    assert not run([sys.executable, "-c", "print('done')"], tmp_path / "log", cpu_budget_s=60)
    assert (tmp_path / "log").read_text().strip() == "done"


def test_cpu_seconds_of_a_finished_process_is_zero_not_an_error() -> None:
    process = psutil.Popen([sys.executable, "-c", "pass"])
    process.wait()
    assert cpu_seconds(process) == 0.0
