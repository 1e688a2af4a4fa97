"""Deterministic input order and `--shard I/N` slices, so that many processes can share one conversion.

Inputs are sorted with `natural_key` ("traj2" before "traj10"); shard I of N is the I-th of N contiguous slices of
that list (I counts from 0). Merging the shards in order 0..N-1 gives the episodes of an unsharded run, in order.
"""

import re
from collections.abc import Sequence

_DIGITS = re.compile(r"(\d+)")


def natural_key(text: str) -> tuple[tuple[int, int | str], ...]:
    """Sort key that orders the digit runs of `text` by value: "im_2" < "im_10"."""
    return tuple((0, int(part)) if part.isdigit() else (1, part) for part in _DIGITS.split(text) if part)


def parse_shard(spec: str) -> tuple[int, int]:
    """Parse "I/N" into (I, N) with I in [0, N); raises ValueError saying what is expected otherwise."""
    match = re.fullmatch(r"\s*(\d+)\s*/\s*(\d+)\s*", spec)
    if not match:
        raise ValueError(f"--shard {spec!r}: expected I/N, e.g. 0/4 for the first of four shards")
    index, count = int(match[1]), int(match[2])
    if not 0 <= index < count:
        raise ValueError(f"--shard {spec}: I must be in [0, {count})" if count else f"--shard {spec}: N must be >= 1")
    return index, count


def select_shard[T](items: Sequence[T], shard: tuple[int, int] | None) -> list[T]:
    """The `shard` = (I, N) contiguous slice of `items` (all of them for None); slices of 0..N-1 partition it."""
    if shard is None:
        return list(items)
    index, count = shard
    return list(items[index * len(items) // count:(index + 1) * len(items) // count])
