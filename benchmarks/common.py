"""What the benchmarks share: a fixed-width table printer, writing a result JSON with the machine's state
(the commit, CPU count, load average at the start and the end of the run) atomically, and running a command with
its log within a wall-time or CPU-time budget."""

import contextlib
import os
import signal
import subprocess
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import psutil

from lerobot_videoglue.atomic_files import write_json_atomic

REPO = Path(__file__).resolve().parents[1]  # the checkout the benchmarks run from


def print_table(title: str, columns: list[tuple[str, str, int]], rows: list[dict]) -> None:
    """Print rows as a fixed-width table; columns are (header, key, width); the first column is left-aligned."""
    print(f"\n{title}")
    aligns = ["<"] + [">"] * (len(columns) - 1)
    print(" ".join(f"{header:{a}{width}}" for (header, _, width), a in zip(columns, aligns, strict=True)))
    print("-" * (sum(width + 1 for _, _, width in columns) - 1))
    for row in rows:
        print(" ".join(f"{row[key]!s:{a}{width}}" for (_, key, width), a in zip(columns, aligns, strict=True)))


def git_commit(repo: Path | None = None, ignore: Sequence[str] = ()) -> str:
    """The short commit of `repo` (default: the checkout the benchmarks run from), "+dirty" appended when a tracked
    file differs from it, other than the paths in `ignore` (relative to `repo`) ("unknown" outside git)."""
    repo = REPO if repo is None else repo
    try:
        commit = subprocess.run(["git", "-C", str(repo), "rev-parse", "--short", "HEAD"], capture_output=True,
                                text=True, check=True).stdout.strip()
        changed = subprocess.run(["git", "-C", str(repo), "status", "--porcelain", "--untracked-files=no", "--", ".",
                                  *(f":!{path}" for path in ignore)],
                                 capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return f"{commit}+dirty" if changed else commit


RUN_COMMIT = git_commit()  # when the benchmark started: its code was read then, whatever is committed meanwhile


def write_result(path: Path, result: dict[str, Any], load_average_start: tuple[float, float, float]) -> None:
    """Write `result` plus the commit the run started at (`RUN_COMMIT`, unless `result` has one), cpu_count and load
    averages as JSON to `path` (a temporary file moved into place)."""
    result = {"commit": RUN_COMMIT, **result, "cpu_count": os.cpu_count(), "load_average_start": load_average_start,
              "load_average_end": os.getloadavg()}
    write_json_atomic(path, result)


def cpu_seconds(process: psutil.Process) -> float:
    """CPU time (user + system, seconds) used by `process`, its finished children and its live descendants."""
    try:
        own = process.cpu_times()
        total = own.user + own.system + own.children_user + own.children_system
        for child in process.children(recursive=True):
            with contextlib.suppress(psutil.NoSuchProcess):
                times = child.cpu_times()
                total += times.user + times.system
        return total
    except psutil.NoSuchProcess:
        return 0.0


POLL_S = 2.0  # seconds between two looks at a budgeted process tree


def _wait(proc: subprocess.Popen, timeout_s: float | None, cpu_budget_s: float | None,
          on_poll: Callable[[float], bool | None] | None = None) -> int | None:
    """The exit code, or None when the wall time or the CPU time (process tree) ran out first or `on_poll`, which
    gets the tree's CPU seconds at each look, returned True (enough)."""
    if cpu_budget_s is None and on_poll is None:
        try:
            return proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            return None
    tree, start = psutil.Process(proc.pid), time.monotonic()
    while proc.poll() is None:
        used = cpu_seconds(tree)
        if on_poll is not None and on_poll(used):
            return None
        if ((cpu_budget_s is not None and used >= cpu_budget_s)
                or (timeout_s is not None and time.monotonic() - start >= timeout_s)):
            return None
        time.sleep(POLL_S)
    return proc.returncode


def run(cmd: list[str], log: Path, timeout_s: float | None = None, cpu_budget_s: float | None = None,
        on_poll: Callable[[float], bool | None] | None = None) -> bool:
    """Run a command with its output in `log`; raise with the log's tail if it fails. With `timeout_s` (wall
    time) or `cpu_budget_s` (CPU time of its process tree: far steadier than wall time on a loaded machine, not
    wholly: threads that wait on a busy machine still burn CPU time), stop
    it when one runs out (SIGTERM to its process group, SIGKILL a minute later) and return True. `on_poll` is
    called every POLL_S seconds with the tree's CPU seconds so far (to record progress); it stops the command the
    same way when it returns True."""
    with log.open("w") as f:
        proc = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env=os.environ, start_new_session=True)
        code = _wait(proc, timeout_s, cpu_budget_s, on_poll)
        if code is None:  # time is up (lerobot-train does not stop on SIGINT)
            os.killpg(proc.pid, signal.SIGTERM)
            try:
                proc.wait(timeout=60)
            except subprocess.TimeoutExpired:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
            return True
    if code:
        tail = "".join(log.read_text().splitlines(True)[-30:])
        raise RuntimeError(f"{' '.join(cmd[:2])} failed ({code}); see {log}:\n{tail}")
    return False
