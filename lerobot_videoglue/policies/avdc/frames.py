"""Frame geometry shared by AVDC's training and acting: centre crops (of images, depth, masks and the camera matrix)
and resizing to the video model's size."""

from __future__ import annotations

import numpy as np
import torch
from torch import Tensor

from lerobot_videoglue.policies.resize import resize


def crop_box(height: int, width: int, crop: tuple[int, int] | None) -> tuple[int, int, int, int]:
    """(top, left, crop_h, crop_w) of the centre crop `crop` = (h, w) of an image; the whole image for None.

    Raises:
        ValueError: the crop is larger than the image.
    """
    if crop is None:
        return 0, 0, height, width
    ch, cw = crop
    if ch > height or cw > width:
        raise ValueError(f"`policy.center_crop` {crop} is larger than the {height}x{width} frames")
    return (height - ch) // 2, (width - cw) // 2, ch, cw


def center_crop(images: Tensor, crop: tuple[int, int] | None) -> Tensor:
    """Centre crop of (..., H, W) tensors (images, depth, masks) to `crop` = (h, w); unchanged for None."""
    top, left, ch, cw = crop_box(images.shape[-2], images.shape[-1], crop)
    return images[..., top : top + ch, left : left + cw]


def crop_camera_matrix(proj: np.ndarray, top: int, left: int) -> np.ndarray:
    """The (3, 4) world-to-pixel projection of the image cropped at (top, left): pixels shift by (-left, -top)."""
    shift = np.array([[1.0, 0.0, -left], [0.0, 1.0, -top], [0.0, 0.0, 1.0]])
    return shift @ np.asarray(proj, dtype=np.float64)


def to_resolution(frames: Tensor, crop: tuple[int, int] | None, size: tuple[int, int]) -> Tensor:
    """(N, C, H, W) or (N, T, C, H, W) frames in [0, 1] -> centre-cropped, then resized to `size` = (h, w)
    (`policies.resize`)."""
    return resize(center_crop(frames, crop), size)


def to_uint8_video(frames: Tensor) -> np.ndarray:
    """(T, 3, h, w) float frames in [0, 1] -> (T, h, w, 3) uint8 (what the flow backends take)."""
    return (frames.detach().float().clamp(0, 1) * 255.0 + 0.5).to(torch.uint8).permute(0, 2, 3, 1).cpu().numpy()
