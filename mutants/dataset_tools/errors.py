"""Errors for bad conversion inputs: every one names the file and the reason.

Readers raise `SourceError` for input they cannot convert (unreadable, truncated, mismatched, NaN) and `Filtered`
for input that is fine but left out by an option (too short, no language label). `reading(path)` turns the
exceptions that decoders raise on broken files into a `SourceError` naming that file; programming errors still
propagate unchanged.
"""

import pickle
import zipfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import av

# What decoders raise on a broken or truncated file (PyAV's FFmpegError subclasses OSError/ValueError/EOFError).
_INPUT_ERRORS = (OSError, EOFError, ValueError, KeyError, IndexError, pickle.UnpicklingError, zipfile.BadZipFile,
                 av.FFmpegError)


class SourceError(Exception):
    """An input that cannot be converted. `str()` is "<path>: <reason>"."""

    def __init__(self, path: str | Path, reason: str) -> None:
        super().__init__(f"{path}: {reason}")
        self.path, self.reason = str(path), reason


class Filtered(SourceError):
    """A readable input that an option leaves out (counted as filtered, never an error)."""


class ConversionError(Exception):
    """A conversion stopped: bad input with `--on-error fail`, or options that contradict the data."""


@contextmanager
def reading(path: str | Path) -> Iterator[None]:
    """Re-raise decoder and I/O errors raised inside the block as `SourceError(path, "<type>: <message>")`."""
    try:
        yield
    except SourceError:
        raise
    except _INPUT_ERRORS as exc:
        raise SourceError(path, f"cannot read it ({type(exc).__name__}: {exc})") from exc
