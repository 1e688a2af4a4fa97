"""The benchmarks' command runner: a CPU-time budget counts the whole process tree and stops it when spent; a result
JSON records the commit it ran at."""

import json
import subprocess
import sys
import time
from pathlib import Path

import psutil

from benchmarks import common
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


def test_a_result_records_the_commit_and_whether_a_tracked_file_differs_from_it(tmp_path: Path, monkeypatch) -> None:
    repo = tmp_path / "repo"
    repo.mkdir()
    git = ["git", "-C", str(repo), "-c", "user.name=t", "-c", "user.email=t@t"]
    subprocess.run(["git", "init", "-q", str(repo)], check=True)
    (repo / "a.txt").write_text("1")
    subprocess.run([*git, "add", "a.txt"], check=True)
    subprocess.run([*git, "commit", "-q", "-m", "one"], check=True)
    head = subprocess.run([*git, "rev-parse", "--short", "HEAD"], capture_output=True, text=True, check=True)
    head = head.stdout.strip()
    (repo / "untracked.txt").write_text("outputs do not count")
    assert common.git_commit(repo) == head
    (repo / "a.txt").write_text("2")
    assert common.git_commit(repo) == f"{head}+dirty"
    assert common.git_commit(repo, ignore=["a.txt"]) == head  # a file the caller writes itself does not count
    assert common.git_commit(tmp_path / "not-a-repo") == "unknown"

    assert common.RUN_COMMIT == common.git_commit()  # this checkout's, read when the module was imported
    monkeypatch.setattr(common, "RUN_COMMIT", common.git_commit(repo))
    common.write_result(tmp_path / "r.json", {"x": 1}, (0.0, 0.0, 0.0))
    common.write_result(tmp_path / "kept.json", {"commit": "given"}, (0.0, 0.0, 0.0))
    written = json.loads((tmp_path / "r.json").read_text())
    assert written["commit"] == f"{head}+dirty" and written["x"] == 1 and written["cpu_count"] > 0
    assert json.loads((tmp_path / "kept.json").read_text())["commit"] == "given"


def test_a_budgeted_run_reports_its_growing_cpu_time_at_each_look(tmp_path: Path) -> None:
    seen: list[float] = []
    run([sys.executable, "-c", SPIN.format(s=5)], tmp_path / "log", cpu_budget_s=60, on_poll=seen.append)
    assert len(seen) >= 2 and seen == sorted(seen) and seen[-1] >= 2.0
    seen.clear()
    run([sys.executable, "-c", SPIN.format(s=3)], tmp_path / "log", on_poll=seen.append)  # no budget: still looked at
    assert seen and seen[-1] >= 0.5
