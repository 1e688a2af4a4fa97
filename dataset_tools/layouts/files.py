"""File readers shared by the layouts: numbered image sequences, images, arrays. Errors name the file (pickles:
`dataset_tools.safe_pickle`)."""

import re
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from dataset_tools.errors import SourceError
from dataset_tools.sharding import natural_key


def numbered_files(folder: Path, pattern: str) -> list[Path]:
    """Files of `folder` named by `pattern` (a regex with one group of digits, e.g. r"im_(\\d+)\\.jpg"), in numeric
    order.

    Raises:
        SourceError: the numbers are not exactly 0..N-1 (a frame is missing or duplicated), or there are none.
    """
    regex = re.compile(pattern)
    numbered = {}
    for path in folder.iterdir():
        match = regex.fullmatch(path.name)
        if match:
            number = int(match[1])
            if number in numbered:
                raise SourceError(folder, f"two files for frame {number}: {numbered[number].name}, {path.name}")
            numbered[number] = path
    if not numbered:
        raise SourceError(folder, "zero frames")
    missing = sorted(set(range(len(numbered))) - set(numbered))
    if missing:
        raise SourceError(folder, f"frames are not numbered 0..{len(numbered) - 1}: missing {missing[:10]}")
    return [numbered[i] for i in range(len(numbered))]


def read_rgb(path: Path) -> np.ndarray:
    """An image file as (H, W, 3) uint8 RGB; raises `SourceError` if it cannot be decoded."""
    image = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if image is None:
        raise SourceError(path, "cannot decode the image (missing, truncated or not an image)")
    return cv2.cvtColor(image, cv2.COLOR_BGR2RGB)


def read_rgb_sequence(paths: list[Path]) -> np.ndarray:
    """Images of one camera as (T, H, W, 3) uint8; raises `SourceError` if their sizes differ."""
    images = [read_rgb(path) for path in paths]
    first = images[0].shape
    for path, image in zip(paths, images, strict=True):
        if image.shape != first:
            raise SourceError(path, f"size {image.shape[:2]} differs from {first[:2]} of {paths[0].name}")
    return np.stack(images)


def as_matrix(values: Any, path: Path, what: str) -> np.ndarray:
    """`values` (array, list of rows) as a (T, D) float64 array; raises `SourceError` naming `what` otherwise."""
    try:
        matrix = np.asarray(values, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise SourceError(path, f"{what} is not an array of numbers ({exc})") from exc
    if matrix.ndim != 2:
        raise SourceError(path, f"{what} has shape {matrix.shape}, expected (T, D)")
    return matrix


def subfolders(folder: Path) -> list[Path]:
    """The visible subfolders of `folder`, in natural order ("2" before "10"); [] if it is not a folder."""
    if not folder.is_dir():
        return []
    return sorted((p for p in folder.iterdir() if p.is_dir() and not p.name.startswith(".")),
                  key=lambda p: natural_key(p.name))


def first_file(folder: Path, pattern: str, max_depth: int = 5) -> Path | None:
    """The first file (breadth first, natural order) under `folder` whose name matches the glob `pattern`, relative
    to `folder`; None if there is none within `max_depth` folder levels. Shows what shape a tree really has."""
    level = [folder]
    for _ in range(max_depth + 1):
        for parent in level:
            match = next((p for p in sorted(parent.glob(pattern), key=lambda p: natural_key(p.name)) if p.is_file()),
                         None)
            if match is not None:
                return match.relative_to(folder)
        level = [child for parent in level for child in subfolders(parent)]
    return None
