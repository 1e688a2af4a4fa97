"""What the benchmarks share: a fixed-width table printer, writing a result JSON with the machine's state
(CPU count, load average at the start and the end of the run) atomically, and running a command with its log."""

import json
import os
import signal
import subprocess
from pathlib import Path
from typing import Any


def print_table(title: str, columns: list[tuple[str, str, int]], rows: list[dict]) -> None:
    """Print rows as a fixed-width table; columns are (header, key, width); the first column is left-aligned."""
    print(f"\n{title}")
    aligns = ["<"] + [">"] * (len(columns) - 1)
    print(" ".join(f"{header:{a}{width}}" for (header, _, width), a in zip(columns, aligns, strict=True)))
    print("-" * (sum(width + 1 for _, _, width in columns) - 1))
    for row in rows:
        print(" ".join(f"{row[key]!s:{a}{width}}" for (_, key, width), a in zip(columns, aligns, strict=True)))


def write_result(path: Path, result: dict[str, Any], load_average_start: tuple[float, float, float]) -> None:
    """Write `result` plus cpu_count and load averages as JSON to `path` (a temporary file moved into place)."""
    result = {**result, "cpu_count": os.cpu_count(), "load_average_start": load_average_start,
              "load_average_end": os.getloadavg()}
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(json.dumps(result, indent=1))
    os.replace(tmp, path)


def run(cmd: list[str], log: Path, timeout_s: float | None = None) -> bool:
    """Run a command with its output in `log`; raise with the log's tail if it fails. With `timeout_s`, stop it
    (SIGTERM to its process group, SIGKILL a minute later) when that much wall time has passed and return True."""
    with log.open("w") as f:
        proc = subprocess.Popen(cmd, stdout=f, stderr=subprocess.STDOUT, env=os.environ, start_new_session=True)
        try:
            code = proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:  # time is up (lerobot-train does not stop on SIGINT)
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
