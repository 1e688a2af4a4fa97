"""Pictures a person would rather look at than read: labelled image grids (contact sheets, ranked subgoals), and
AVDC's plans (flow as colour, tracked points and projected subgoals, the executed hand path, animated plans)."""

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import cv2
import numpy as np

from lerobot_videoglue.atomic_files import replace_atomically

if TYPE_CHECKING:
    from lerobot_videoglue.correspondence.object_plan import ObjectPlan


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
    bgr = cv2.cvtColor(to_uint8_hwc(image), cv2.COLOR_RGB2BGR)

    def write(tmp: Path) -> None:
        if not cv2.imwrite(str(tmp), bgr):
            raise OSError(f"could not write image {path}")

    return replace_atomically(Path(path), write)


# -- AVDC plans: flow, tracked points, subgoals, hand paths ---------------------------------------------------------

def flow_to_color(flow: np.ndarray, max_magnitude: float | None = None) -> np.ndarray:
    """(H, W, 2) flow in pixels -> (H, W, 3) uint8 RGB: hue is the direction, brightness the magnitude (full at
    `max_magnitude`, default the field's largest), black where nothing moves."""
    du, dv = flow[..., 0].astype(np.float32), flow[..., 1].astype(np.float32)
    magnitude, angle = cv2.cartToPolar(du, dv, angleInDegrees=True)
    top = float(max_magnitude if max_magnitude is not None else magnitude.max())
    hsv = np.zeros((*flow.shape[:2], 3), np.uint8)
    hsv[..., 0] = (angle / 2.0).astype(np.uint8)  # OpenCV hue is 0..180
    hsv[..., 1] = 255
    hsv[..., 2] = np.clip(magnitude / max(top, 1e-6) * 255.0, 0, 255).astype(np.uint8)
    return cv2.cvtColor(hsv, cv2.COLOR_HSV2RGB)


def _upscaled(image: np.ndarray, min_side: int) -> tuple[np.ndarray, float]:
    image = to_uint8_hwc(image)
    scale = max(1, int(np.ceil(min_side / min(image.shape[:2]))))
    big = cv2.resize(image, (image.shape[1] * scale, image.shape[0] * scale), interpolation=cv2.INTER_NEAREST)
    return np.ascontiguousarray(big), float(scale)


def _to_canvas(pixels: np.ndarray, scale: float) -> np.ndarray:
    """Pixel coordinates (N, 2) -> integer positions in an image upscaled by `scale` (pixel centres kept)."""
    return np.round((np.asarray(pixels, np.float64) + 0.5) * scale - 0.5).astype(np.int32)


def _project(camera_matrix: np.ndarray, points: np.ndarray) -> np.ndarray:
    hom = np.atleast_2d(points) @ camera_matrix[:, :3].T + camera_matrix[:, 3]
    return hom[:, :2] / hom[:, 2:3]


def draw_plan(frame: np.ndarray, plan: "ObjectPlan", min_side: int = 256) -> np.ndarray:
    """A plan on its first frame (h, w, 3): each tracked point's path (green: kept to the end, grey: dropped),
    the grasp point (white) and the 3-D subgoals projected (red to yellow, numbered). Returns an upscaled
    (>= `min_side` pixels) RGB uint8 image."""
    canvas, scale = _upscaled(frame, min_side)
    if plan.tracks is not None:
        alive = ~np.isnan(plan.tracks[-1, :, 0])
        for i in range(plan.tracks.shape[1]):
            path = plan.tracks[:, i][~np.isnan(plan.tracks[:, i, 0])]
            color = (0, 220, 0) if alive[i] else (150, 150, 150)
            if len(path) > 1:
                cv2.polylines(canvas, [_to_canvas(path, scale)], False, color, 1, cv2.LINE_AA)
            else:
                cv2.circle(canvas, tuple(_to_canvas(path, scale)[0]), 1, color, -1)
    if plan.camera_matrix is not None:
        goals = _to_canvas(_project(plan.camera_matrix, plan.subgoals), scale)
        cv2.polylines(canvas, [goals], False, (255, 0, 0), 1, cv2.LINE_AA)
        for k, (u, v) in enumerate(goals):
            color = (255, int(255 * k / max(len(goals) - 1, 1)), 0)
            cv2.circle(canvas, (int(u), int(v)), 4, color, -1, cv2.LINE_AA)
            cv2.putText(canvas, str(k), (int(u) + 5, int(v) - 5), cv2.FONT_HERSHEY_SIMPLEX, 0.35, color, 1)
    if plan.grasp_pixel is not None:
        cv2.circle(canvas, tuple(_to_canvas(plan.grasp_pixel[None], scale)[0]), 5, (255, 255, 255), 1, cv2.LINE_AA)
    return canvas


def draw_hand_path(
    frame: np.ndarray, hand_positions: np.ndarray, camera_matrix: np.ndarray, subgoals: np.ndarray | None = None,
    min_side: int = 256,
) -> np.ndarray:
    """The executed hand path (S, 3) world metres, projected with the frame's (3, 4) camera matrix, blue to cyan
    over time, with optional subgoals (T, 3) as red dots. Returns an upscaled RGB uint8 image."""
    canvas, scale = _upscaled(frame, min_side)
    path = _to_canvas(_project(camera_matrix, hand_positions), scale)
    for k in range(1, len(path)):
        shade = int(255 * k / max(len(path) - 1, 1))
        cv2.line(canvas, tuple(path[k - 1]), tuple(path[k]), (0, shade, 255), 2, cv2.LINE_AA)
    if subgoals is not None:
        for u, v in _to_canvas(_project(camera_matrix, subgoals), scale):
            cv2.circle(canvas, (int(u), int(v)), 4, (255, 0, 0), -1, cv2.LINE_AA)
    return canvas


def plan_frames(frames: np.ndarray, plan: "ObjectPlan", min_side: int = 256) -> list[np.ndarray]:
    """One picture per video frame (T, h, w, 3): the points where the plan has them in that frame and the
    subgoal of that frame, beside the flow out of it (colour). For `save_animation`."""
    pictures = []
    goals = _project(plan.camera_matrix, plan.subgoals) if plan.camera_matrix is not None else None
    top = float(np.linalg.norm(plan.flows, axis=-1).max()) if plan.flows is not None else None
    for k, frame in enumerate(frames):
        canvas, scale = _upscaled(frame, min_side)
        if plan.tracks is not None:
            for u, v in _to_canvas(plan.tracks[k][~np.isnan(plan.tracks[k, :, 0])], scale):
                cv2.circle(canvas, (int(u), int(v)), 1, (0, 220, 0), -1)
        if goals is not None:
            cv2.circle(canvas, tuple(_to_canvas(goals[k][None], scale)[0]), 5, (255, 0, 0), -1, cv2.LINE_AA)
        tiles = [canvas]
        if plan.flows is not None:
            flow = plan.flows[min(k, len(plan.flows) - 1)]
            tiles.append(_upscaled(flow_to_color(flow, top), min_side)[0])
        pictures.append(image_grid([tiles]))
    return pictures


def save_animation(path: str | Path, frames: Sequence[np.ndarray], fps: float = 4.0) -> Path:
    """Write equally sized RGB frames as an animated GIF (looping), atomically."""
    from PIL import Image

    if not frames:
        raise ValueError("save_animation needs at least one frame")
    images = [Image.fromarray(to_uint8_hwc(f)) for f in frames]
    return replace_atomically(Path(path), lambda tmp: images[0].save(tmp, save_all=True, append_images=images[1:],
                                                                     duration=int(1000 / fps), loop=0))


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
        tiles = [_upscaled(frame, min_tile)[0]]
        for k in order:
            tile = _upscaled(row[k], min_tile)[0]
            if scores is not None:
                cv2.putText(tile, f"{float(scores[n][k]):.2f}", (3, 12), cv2.FONT_HERSHEY_SIMPLEX, 0.35,
                            (255, 255, 255), 1, cv2.LINE_AA)
            if k == chosen[n]:
                cv2.rectangle(tile, (0, 0), (tile.shape[1] - 1, tile.shape[0] - 1), CHOSEN_COLOUR, 2)
            tiles.append(tile)
        rows.append(tiles)
    return image_grid(rows, row_labels)

