"""Read and conform episodes in worker processes while the main process writes, keeping the input order.

Decoding, resizing and checking run in a pool of `workers` processes (spawned, so they import only this package's
readers, never LeRobot); at most `2 * workers` episodes are in flight, so memory stays bounded however long the
input list is. `workers=0` reads in the calling process. Spawned processes also re-import the `__main__` module
(the console script), so the converter modules import LeRobot inside their functions, not at the top.
"""

import multiprocessing
from collections import deque
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import Future, ProcessPoolExecutor
from dataclasses import dataclass
from functools import partial
from typing import Any

import av

from dataset_tools.episode import Episode, conform
from dataset_tools.errors import Filtered, SourceError
from dataset_tools.frames import ResizeMode


@dataclass(frozen=True)
class Source:
    """One input to convert: `source_id` is stable across runs (recorded for `--resume`), `path` is shown in errors."""

    source_id: str
    path: str


@dataclass(frozen=True)
class Skipped:
    """An input left out: `filtered` for an option's choice, otherwise bad input with the reason."""

    source_id: str
    path: str
    reason: str
    filtered: bool = False


Reader = Callable[[Source], Episode]


def load_conformed(read: Reader, features: dict[str, dict[str, Any]], resize_mode: ResizeMode,
                   source: Source) -> Episode | Skipped:
    """`read(source)` conformed to `features`, or a `Skipped` naming the path and the reason."""
    try:
        return conform(read(source), features, resize_mode)
    except SourceError as exc:
        return Skipped(source.source_id, exc.path, exc.reason, filtered=isinstance(exc, Filtered))


def iter_loaded(sources: Sequence[Source], read: Reader, features: dict[str, dict[str, Any]],
                resize_mode: ResizeMode, workers: int) -> Iterator[tuple[Source, Episode | Skipped]]:
    """Yield (source, conformed episode or Skipped) in the order of `sources`, reading with `workers` processes."""
    job = partial(load_conformed, read, features, resize_mode)
    if workers <= 0:
        for source in sources:
            yield source, job(source)
        return
    with ProcessPoolExecutor(workers, mp_context=multiprocessing.get_context("spawn"),
                             initializer=_quiet_ffmpeg) as pool:
        pending: deque[tuple[Source, Future]] = deque()
        remaining = iter(sources)
        try:
            for source in remaining:
                pending.append((source, pool.submit(job, source)))
                if len(pending) >= 2 * workers:
                    break
            while pending:
                source, future = pending.popleft()
                result = future.result()
                for next_source in remaining:
                    pending.append((next_source, pool.submit(job, next_source)))
                    break
                yield source, result
        finally:
            for _, future in pending:
                future.cancel()


def _quiet_ffmpeg() -> None:
    """Reader processes print FFmpeg errors only (not its notes on every file); failures still raise."""
    av.logging.set_libav_level(av.logging.ERROR)
