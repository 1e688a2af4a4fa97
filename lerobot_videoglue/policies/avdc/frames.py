"""Frame geometry shared by AVDC's training and acting: centre crops (of images, depth, masks and the camera matrix)
and resizing to the video model's resolution."""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as F
from torch import Tensor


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


def to_resolution(frames: Tensor, crop: tuple[int, int] | None, resolution: tuple[int, int]) -> Tensor:
    """(N, C, H, W) or (N, T, C, H, W) frames in [0, 1] -> centre-cropped, then resized (bilinear, antialiased)
    to `resolution` = (h, w)."""
    frames = center_crop(frames, crop)
    if tuple(frames.shape[-2:]) == tuple(resolution):
        return frames
    lead = frames.shape[:-3]
    flat = frames.reshape(-1, *frames.shape[-3:])
    resized = F.interpolate(flat.float(), size=resolution, mode="bilinear", antialias=True, align_corners=False)
    return resized.clamp(0.0, 1.0).reshape(*lead, *resized.shape[-3:])


def to_uint8_video(frames: Tensor) -> np.ndarray:
    """(T, 3, h, w) float frames in [0, 1] -> (T, h, w, 3) uint8 (what the flow backends take)."""
    return (frames.detach().float().clamp(0, 1) * 255.0 + 0.5).to(torch.uint8).permute(0, 2, 3, 1).cpu().numpy()
