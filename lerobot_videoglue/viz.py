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


CHOSEN_COLOUR = (40, 200, 40)


def ranked_candidates_grid(
    current: Sequence[np.ndarray], candidates: Sequence[Sequence[np.ndarray]], scores: np.ndarray | None,
    chosen: Sequence[int], row_labels: Sequence[str] | None = None, min_tile: int = 96,
) -> np.ndarray:
    """One row per high-level decision: the current frame, then its K candidate subgoals from the highest score
    to the lowest, each tile labelled with its score, the chosen candidate framed in green.

    Args:
        current: N frames, (h, w, 3) / (3, h, w), uint8 or float [0, 1].
        candidates: N rows of K candidates, the same size as the frames.
        scores: (N, K) classifier logits, or None (no ranking: candidates stay in sampling order, unlabelled).
        chosen: N indices into each row's candidates (in sampling order).
        min_tile: tiles smaller than this are enlarged (nearest neighbour) so the labels stay readable.
    """
    if len(current) != len(candidates) or len(chosen) != len(current):
        raise ValueError(f"{len(current)} frames, {len(candidates)} candidate rows and {len(chosen)} choices differ")
    rows = []
    for n, (frame, row) in enumerate(zip(current, candidates, strict=True)):
        order = np.argsort(-np.asarray(scores[n]), kind="stable") if scores is not None else np.arange(len(row))
        tiles = [_enlarge(to_uint8_hwc(frame), min_tile)]
        for k in order:
            tile = _enlarge(to_uint8_hwc(row[k]), min_tile).copy()
            if scores is not None:
                cv2.putText(tile, f"{float(scores[n][k]):.2f}", (3, 12), cv2.FONT_HERSHEY_SIMPLEX, 0.35,
                            (255, 255, 255), 1, cv2.LINE_AA)
            if k == chosen[n]:
                cv2.rectangle(tile, (0, 0), (tile.shape[1] - 1, tile.shape[0] - 1), CHOSEN_COLOUR, 2)
            tiles.append(tile)
        rows.append(tiles)
    return image_grid(rows, row_labels)


def _enlarge(image: np.ndarray, min_side: int) -> np.ndarray:
    factor = -(-min_side // min(image.shape[:2]))
    return image if factor <= 1 else cv2.resize(image, None, fx=factor, fy=factor, interpolation=cv2.INTER_NEAREST)
