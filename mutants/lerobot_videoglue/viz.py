"""Pictures a person would rather look at than read: labelled image grids (contact sheets, ranked subgoals)."""

import os
from collections.abc import Sequence
from pathlib import Path

import cv2
import numpy as np


def to_uint8_hwc(image: np.ndarray) -> np.ndarray:
    """(H, W, 3) or (3, H, W) image, uint8 or float in [0, 1] -> (H, W, 3) uint8."""
    image = np.asarray(image)
    if image.ndim == 3 and image.shape[0] in (1, 3) and image.shape[-1] not in (1, 3):
        image = image.transpose(1, 2, 0)
    if image.dtype != np.uint8:
        image = (np.clip(image, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
    if image.shape[-1] == 1:
        image = np.repeat(image, 3, axis=-1)
    return image


def image_grid(
    rows: Sequence[Sequence[np.ndarray]], row_labels: Sequence[str] | None = None, pad: int = 2,
    label_width: int = 0,
) -> np.ndarray:
    """Tile rows of equally sized images into one (H, W, 3) uint8 picture, a label at the left of each row.

    Args:
        rows: rows of images, each (h, w, 3) / (3, h, w), uint8 or float [0, 1]; rows may differ in length.
        row_labels: one text per row, drawn in a left margin of `label_width` pixels (auto-sized when 0).
        pad: white pixels between tiles.
    """
    tiles = [[to_uint8_hwc(im) for im in row] for row in rows]
    if not tiles or not any(tiles):
        raise ValueError("image_grid needs at least one image")
    h, w = next(t for row in tiles for t in row).shape[:2]
    if any(t.shape[:2] != (h, w) for row in tiles for t in row):
        raise ValueError("image_grid: all images must have the same height and width")
    font, scale = cv2.FONT_HERSHEY_SIMPLEX, 0.4
    if row_labels is not None and len(row_labels) != len(tiles):
        raise ValueError(f"image_grid: {len(row_labels)} labels for {len(tiles)} rows")
    if row_labels is not None and label_width == 0:
        label_width = max(cv2.getTextSize(text, font, scale, 1)[0][0] for text in row_labels) + 2 * pad
    ncols = max(len(row) for row in tiles)
    sheet = np.full((len(tiles) * (h + pad) + pad, label_width + ncols * (w + pad) + pad, 3), 255, np.uint8)
    for r, row in enumerate(tiles):
        y = pad + r * (h + pad)
        if row_labels is not None:
            cv2.putText(sheet, row_labels[r], (pad, y + h // 2), font, scale, (0, 0, 0), 1, cv2.LINE_AA)
        for c, tile in enumerate(row):
            x = label_width + pad + c * (w + pad)
            sheet[y:y + h, x:x + w] = tile
    return sheet


def save_image(path: str | Path, image: np.ndarray) -> Path:
    """Write an (H, W, 3) RGB uint8 image as PNG, atomically (a temporary file renamed into place)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f".{path.name}.tmp.png")
    if not cv2.imwrite(str(tmp), cv2.cvtColor(to_uint8_hwc(image), cv2.COLOR_RGB2BGR)):
        raise OSError(f"could not write image {tmp}")
    os.replace(tmp, path)
    return path
