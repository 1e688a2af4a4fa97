"""Files that are never half-written: each writer writes a temporary file beside the target, then moves it into place.

A reader (or a resumed run) sees either the earlier file or the whole new one. The temporary name keeps the
target's extension (`.x.png.tmp.png`), because some writers (OpenCV, PIL, matplotlib, NumPy) choose the format
from it; a writer that fails leaves no temporary file behind.
"""

import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any


def replace_atomically(path: Path, write: Callable[[Path], object]) -> Path:
    """Call `write(tmp)` on a temporary path beside `path`, then move it onto `path` (creating the parent folder).

    Returns `path`. If `write` raises, the temporary file is removed and `path` is left as it was.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp{path.suffix}")
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def write_text_atomic(path: Path, text: str) -> Path:
    """Write `text` to `path` through a temporary file."""
    return replace_atomically(path, lambda tmp: tmp.write_text(text))


def write_json_atomic(path: Path, payload: Any, indent: int | None = 1) -> Path:
    """Write `payload` as JSON (`indent` spaces; None: one line) to `path` through a temporary file."""
    return write_text_atomic(path, json.dumps(payload, indent=indent))
