"""The one image resize both policies use: camera frames in [0, 1] to a model's (h, w)."""

from collections.abc import Sequence

import torch.nn.functional as F
from torch import Tensor


def resize(frames: Tensor, size: Sequence[int]) -> Tensor:
    """(..., C, H, W) frames in [0, 1] -> (..., C, size[0], size[1]): bilinear with antialiasing (area-like when
    shrinking, as PIL's), clamped to [0, 1]; frames already of that size are returned as they are."""
    size = tuple(int(s) for s in size)
    if tuple(frames.shape[-2:]) == size:
        return frames
    lead = frames.shape[:-3]
    flat = frames.reshape(-1, *frames.shape[-3:])
    resized = F.interpolate(flat.float(), size=size, mode="bilinear", antialias=True, align_corners=False)
    return resized.clamp(0.0, 1.0).reshape(*lead, *resized.shape[-3:])
