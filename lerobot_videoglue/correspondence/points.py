"""Points on images: sampling from a mask, bilinear lookup, moving points along a flow field.

Pixel coordinates are (u, v), u to the right and v down, pixel centres at integer values.
"""

from typing import Literal, get_args

import numpy as np

Lookup = Literal["bilinear", "nearest"]
LOOKUPS: tuple[str, ...] = get_args(Lookup)


def bilinear(image: np.ndarray, pixels: np.ndarray) -> np.ndarray:
    """Sample an (H, W) or (H, W, C) array at (N, 2) sub-pixel positions; positions outside are clamped to the edge.

    Returns (N,) or (N, C) float64.
    """
    h, w = image.shape[:2]
    u = np.clip(pixels[:, 0], 0.0, w - 1.0)  # any dtype: u - u0 below is float64
    v = np.clip(pixels[:, 1], 0.0, h - 1.0)
    u0, v0 = np.floor(u).astype(np.int64), np.floor(v).astype(np.int64)
    u1, v1 = np.minimum(u0 + 1, w - 1), np.minimum(v0 + 1, h - 1)  # on the last row/column a (b) is 0
    a, b = u - u0, v - v0
    if image.ndim == 3:
        a, b = a[:, None], b[:, None]
    top = image[v0, u0] * (1 - a) + image[v0, u1] * a
    bottom = image[v1, u0] * (1 - a) + image[v1, u1] * a
    return top * (1 - b) + bottom * b


def sample_mask(mask: np.ndarray, count: int, rng: np.random.Generator, jitter: bool = True) -> np.ndarray:
    """`count` pixels (N, 2) drawn uniformly with replacement from the True pixels of an (H, W) mask.

    With `jitter`, each point moves by U(-0.5, 0.5) pixels on both axes (the reference's sub-pixel samples).

    Raises:
        ValueError: the mask is empty.
    """
    v, u = np.nonzero(mask)
    if len(u) == 0:
        raise ValueError("the object mask is empty: no object pixels to sample")
    pick = rng.integers(0, len(u), size=count)
    pixels = np.stack([u[pick], v[pick]], 1).astype(np.float64)
    if jitter:
        pixels += rng.uniform(-0.5, 0.5, size=pixels.shape)
    return pixels


def nearest(image: np.ndarray, pixels: np.ndarray) -> np.ndarray:
    """Sample an (H, W) or (H, W, C) array at the pixel each of the (N, 2) positions falls in (clamped to the edge).

    Returns (N,) or (N, C) float64.
    """
    h, w = image.shape[:2]
    u = np.clip(np.rint(pixels[:, 0]), 0, w - 1).astype(np.int64)
    v = np.clip(np.rint(pixels[:, 1]), 0, h - 1).astype(np.int64)
    return image[v, u].astype(np.float64)


def warp(flow: np.ndarray, pixels: np.ndarray, lookup: Lookup = "bilinear") -> np.ndarray:
    """Move (N, 2) pixels along an (H, W, 2) flow field: p + flow(p), flow sampled bilinearly, or at the pixel p
    falls in with `lookup="nearest"` (for an exact flow, which jumps at the edge between two bodies: bilinear
    lookup there gives a motion that neither body has)."""
    if lookup not in LOOKUPS:
        raise ValueError(f"lookup must be one of {LOOKUPS}, got {lookup!r}")
    return pixels + (bilinear(flow, pixels) if lookup == "bilinear" else nearest(flow, pixels))


def inside(pixels: np.ndarray, size_hw: tuple[int, int], margin: float = 0.0) -> np.ndarray:
    """(N,) bool: pixels at least `margin` pixels inside an image of size (H, W) (centres span [0, W-1])."""
    h, w = size_hw
    u, v = pixels[:, 0], pixels[:, 1]
    return (u >= margin) & (u <= w - 1 - margin) & (v >= margin) & (v <= h - 1 - margin)


def medoid(pixels: np.ndarray) -> int:
    """Index of the point (N, 2) with the smallest summed distance to all others."""
    diff = pixels[:, None, :] - pixels[None, :, :]
    return int(np.argmin(np.sqrt((diff**2).sum(-1)).sum(1)))
