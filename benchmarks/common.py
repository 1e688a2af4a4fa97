"""What the benchmarks share: a fixed-width table printer and writing a result JSON with the machine's state
(CPU count, load average at the start and the end of the run), atomically."""

import json
import os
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
