"""Resize images and depth maps to a target size: centre crop, pad, or squash.

`crop` scales the image to cover the target and cuts the centre; `pad` scales it to fit inside and centres it on
zeros (black, or 0 m depth meaning "no reading"); `squash` resizes both axes independently (what BridgeData's own
128x128 conversion does). Colour uses area interpolation when shrinking and linear when enlarging; depth uses
nearest neighbour so that no depth is invented between foreground and background.
"""

from typing import Literal, get_args

import cv2
import numpy as np

ResizeMode = Literal["crop", "pad", "squash"]
RESIZE_MODES: tuple[str, ...] = get_args(ResizeMode)


def fit(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
    """Resize one image to `size` = (height, width) pixels.

    Args:
        image: (H, W, C) or (H, W) array; uint8 colour or float32 depth in metres.
        size: target (height, width) in pixels.
        mode: "crop", "pad" or "squash" (see the module docstring).
        depth: use nearest-neighbour interpolation (for depth maps).

    Returns:
        (height, width, C) or (height, width) array of the input dtype.
    """
    height, width = size
    h, w = image.shape[:2]
    if (h, w) == (height, width):
        return image
    if mode == "squash":
        return _resize(image, (height, width), depth)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    # crop: scale >= height / h and >= width / w, so the rounded size covers the target.
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def _resize(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def fit_stack(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack([fit(frame, size, mode, depth=depth) for frame in frames])
