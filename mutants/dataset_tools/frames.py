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


from mutmut.mutation.trampoline import wrap_in_trampoline as _mutmut_mutated, MutantDict
mutants_x_fit__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_fit__mutmut)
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_orig(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_1(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "XXcropXX", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_2(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "CROP", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_3(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = True) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_4(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
    """Resize one image to `size` = (height, width) pixels.

    Args:
        image: (H, W, C) or (H, W) array; uint8 colour or float32 depth in metres.
        size: target (height, width) in pixels.
        mode: "crop", "pad" or "squash" (see the module docstring).
        depth: use nearest-neighbour interpolation (for depth maps).

    Returns:
        (height, width, C) or (height, width) array of the input dtype.
    """
    height, width = None
    h, w = image.shape[:2]
    if (h, w) == (height, width):
        return image
    if mode == "squash":
        return _resize(image, (height, width), depth)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_5(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    h, w = None
    if (h, w) == (height, width):
        return image
    if mode == "squash":
        return _resize(image, (height, width), depth)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_6(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    h, w = image.shape[:3]
    if (h, w) == (height, width):
        return image
    if mode == "squash":
        return _resize(image, (height, width), depth)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_7(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    if (h, w) != (height, width):
        return image
    if mode == "squash":
        return _resize(image, (height, width), depth)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_8(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    if mode != "squash":
        return _resize(image, (height, width), depth)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_9(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    if mode == "XXsquashXX":
        return _resize(image, (height, width), depth)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_10(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    if mode == "SQUASH":
        return _resize(image, (height, width), depth)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_11(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
        return _resize(None, (height, width), depth)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_12(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
        return _resize(image, None, depth)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_13(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
        return _resize(image, (height, width), None)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_14(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
        return _resize((height, width), depth)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_15(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
        return _resize(image, depth)
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_16(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
        return _resize(image, (height, width), )
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_17(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = None
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_18(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, width / w) if (mode == "crop") and False else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_19(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, width / w) if (mode == "crop") or True else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_20(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(None, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_21(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, None) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_22(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_23(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, ) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_24(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height * h, width / w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_25(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, width * w) if mode == "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_26(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, width / w) if mode != "crop" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_27(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, width / w) if mode == "XXcropXX" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_28(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, width / w) if mode == "CROP" else min(height / h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_29(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, width / w) if mode == "crop" else min(None, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_30(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, None)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_31(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, width / w) if mode == "crop" else min(width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_32(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, )
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_33(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, width / w) if mode == "crop" else min(height * h, width / w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_34(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    scale = max(height / h, width / w) if mode == "crop" else min(height / h, width * w)
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_35(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = None
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_36(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(None, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_37(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, None), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_38(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_39(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, ), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_40(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(2, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_41(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(None)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_42(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h / scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_43(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(None, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_44(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, None)
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_45(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_46(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, )
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_47(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(2, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_48(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(None))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_49(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w / scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_50(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode != "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_51(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "XXcropXX":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_52(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "CROP":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_53(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = None
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_54(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(None, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_55(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, None), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_56(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_57(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, ), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_58(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(None, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_59(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, None)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_60(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_61(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, )
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_62(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = None
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_63(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(None, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_64(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, None, depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_65(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), None)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_66(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize((new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_67(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_68(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), )
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_69(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode != "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_70(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "XXcropXX":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_71(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "CROP":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_72(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = None
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_73(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) / 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_74(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h + height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_75(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 3, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_76(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) / 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_77(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w + width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_78(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 3
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_79(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top - height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_80(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left - width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_81(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = None
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_82(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros(None, dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_83(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=None)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_84(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros(dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_85(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), )
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_86(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[3:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_87(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = None
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_88(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) / 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_89(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height + new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_90(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 3, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_91(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) / 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_92(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width + new_w) // 2
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_93(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 3
    out[top:top + new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_94(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left + new_w] = None
    return out


def x_fit__mutmut_95(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top - new_h, left:left + new_w] = scaled
    return out


def x_fit__mutmut_96(image: np.ndarray, size: tuple[int, int], mode: ResizeMode = "crop", *, depth: bool = False) -> np.ndarray:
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
    new_h, new_w = max(1, round(h * scale)), max(1, round(w * scale))
    if mode == "crop":
        new_h, new_w = max(new_h, height), max(new_w, width)
    scaled = _resize(image, (new_h, new_w), depth)
    if mode == "crop":
        top, left = (new_h - height) // 2, (new_w - width) // 2
        return scaled[top:top + height, left:left + width]
    out = np.zeros((height, width, *image.shape[2:]), dtype=image.dtype)
    top, left = (height - new_h) // 2, (width - new_w) // 2
    out[top:top + new_h, left:left - new_w] = scaled
    return out

mutants_x_fit__mutmut['_mutmut_orig'] = x_fit__mutmut_orig # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_1'] = x_fit__mutmut_1 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_2'] = x_fit__mutmut_2 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_3'] = x_fit__mutmut_3 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_4'] = x_fit__mutmut_4 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_5'] = x_fit__mutmut_5 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_6'] = x_fit__mutmut_6 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_7'] = x_fit__mutmut_7 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_8'] = x_fit__mutmut_8 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_9'] = x_fit__mutmut_9 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_10'] = x_fit__mutmut_10 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_11'] = x_fit__mutmut_11 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_12'] = x_fit__mutmut_12 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_13'] = x_fit__mutmut_13 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_14'] = x_fit__mutmut_14 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_15'] = x_fit__mutmut_15 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_16'] = x_fit__mutmut_16 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_17'] = x_fit__mutmut_17 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_18'] = x_fit__mutmut_18 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_19'] = x_fit__mutmut_19 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_20'] = x_fit__mutmut_20 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_21'] = x_fit__mutmut_21 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_22'] = x_fit__mutmut_22 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_23'] = x_fit__mutmut_23 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_24'] = x_fit__mutmut_24 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_25'] = x_fit__mutmut_25 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_26'] = x_fit__mutmut_26 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_27'] = x_fit__mutmut_27 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_28'] = x_fit__mutmut_28 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_29'] = x_fit__mutmut_29 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_30'] = x_fit__mutmut_30 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_31'] = x_fit__mutmut_31 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_32'] = x_fit__mutmut_32 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_33'] = x_fit__mutmut_33 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_34'] = x_fit__mutmut_34 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_35'] = x_fit__mutmut_35 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_36'] = x_fit__mutmut_36 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_37'] = x_fit__mutmut_37 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_38'] = x_fit__mutmut_38 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_39'] = x_fit__mutmut_39 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_40'] = x_fit__mutmut_40 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_41'] = x_fit__mutmut_41 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_42'] = x_fit__mutmut_42 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_43'] = x_fit__mutmut_43 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_44'] = x_fit__mutmut_44 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_45'] = x_fit__mutmut_45 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_46'] = x_fit__mutmut_46 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_47'] = x_fit__mutmut_47 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_48'] = x_fit__mutmut_48 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_49'] = x_fit__mutmut_49 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_50'] = x_fit__mutmut_50 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_51'] = x_fit__mutmut_51 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_52'] = x_fit__mutmut_52 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_53'] = x_fit__mutmut_53 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_54'] = x_fit__mutmut_54 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_55'] = x_fit__mutmut_55 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_56'] = x_fit__mutmut_56 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_57'] = x_fit__mutmut_57 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_58'] = x_fit__mutmut_58 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_59'] = x_fit__mutmut_59 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_60'] = x_fit__mutmut_60 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_61'] = x_fit__mutmut_61 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_62'] = x_fit__mutmut_62 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_63'] = x_fit__mutmut_63 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_64'] = x_fit__mutmut_64 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_65'] = x_fit__mutmut_65 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_66'] = x_fit__mutmut_66 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_67'] = x_fit__mutmut_67 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_68'] = x_fit__mutmut_68 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_69'] = x_fit__mutmut_69 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_70'] = x_fit__mutmut_70 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_71'] = x_fit__mutmut_71 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_72'] = x_fit__mutmut_72 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_73'] = x_fit__mutmut_73 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_74'] = x_fit__mutmut_74 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_75'] = x_fit__mutmut_75 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_76'] = x_fit__mutmut_76 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_77'] = x_fit__mutmut_77 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_78'] = x_fit__mutmut_78 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_79'] = x_fit__mutmut_79 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_80'] = x_fit__mutmut_80 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_81'] = x_fit__mutmut_81 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_82'] = x_fit__mutmut_82 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_83'] = x_fit__mutmut_83 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_84'] = x_fit__mutmut_84 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_85'] = x_fit__mutmut_85 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_86'] = x_fit__mutmut_86 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_87'] = x_fit__mutmut_87 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_88'] = x_fit__mutmut_88 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_89'] = x_fit__mutmut_89 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_90'] = x_fit__mutmut_90 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_91'] = x_fit__mutmut_91 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_92'] = x_fit__mutmut_92 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_93'] = x_fit__mutmut_93 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_94'] = x_fit__mutmut_94 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_95'] = x_fit__mutmut_95 # type: ignore # mutmut generated
mutants_x_fit__mutmut['x_fit__mutmut_96'] = x_fit__mutmut_96 # type: ignore # mutmut generated
mutants_x__resize__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x__resize__mutmut)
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


def x__resize__mutmut_orig(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_1(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = None
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_2(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = None
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_3(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] and width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_4(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height <= image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_5(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[1] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_6(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width <= image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_7(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[2]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_8(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = None
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_9(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = None
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_10(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = None
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_11(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(None, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_12(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, None, interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_13(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=None)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_14(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize((width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_15(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, interpolation=interpolation)
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_16(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), )
    return out.reshape(height, width, *image.shape[2:])


def x__resize__mutmut_17(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(None, width, *image.shape[2:])


def x__resize__mutmut_18(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, None, *image.shape[2:])


def x__resize__mutmut_19(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(width, *image.shape[2:])


def x__resize__mutmut_20(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, *image.shape[2:])


def x__resize__mutmut_21(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, )


def x__resize__mutmut_22(image: np.ndarray, size: tuple[int, int], depth: bool) -> np.ndarray:
    height, width = size
    if depth:
        interpolation = cv2.INTER_NEAREST
    elif height < image.shape[0] or width < image.shape[1]:
        interpolation = cv2.INTER_AREA
    else:
        interpolation = cv2.INTER_LINEAR
    out = cv2.resize(image, (width, height), interpolation=interpolation)
    return out.reshape(height, width, *image.shape[3:])

mutants_x__resize__mutmut['_mutmut_orig'] = x__resize__mutmut_orig # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_1'] = x__resize__mutmut_1 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_2'] = x__resize__mutmut_2 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_3'] = x__resize__mutmut_3 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_4'] = x__resize__mutmut_4 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_5'] = x__resize__mutmut_5 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_6'] = x__resize__mutmut_6 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_7'] = x__resize__mutmut_7 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_8'] = x__resize__mutmut_8 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_9'] = x__resize__mutmut_9 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_10'] = x__resize__mutmut_10 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_11'] = x__resize__mutmut_11 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_12'] = x__resize__mutmut_12 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_13'] = x__resize__mutmut_13 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_14'] = x__resize__mutmut_14 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_15'] = x__resize__mutmut_15 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_16'] = x__resize__mutmut_16 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_17'] = x__resize__mutmut_17 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_18'] = x__resize__mutmut_18 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_19'] = x__resize__mutmut_19 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_20'] = x__resize__mutmut_20 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_21'] = x__resize__mutmut_21 # type: ignore # mutmut generated
mutants_x__resize__mutmut['x__resize__mutmut_22'] = x__resize__mutmut_22 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_fit_stack__mutmut)
def fit_stack(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack([fit(frame, size, mode, depth=depth) for frame in frames])


def x_fit_stack__mutmut_orig(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack([fit(frame, size, mode, depth=depth) for frame in frames])


def x_fit_stack__mutmut_1(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = True) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack([fit(frame, size, mode, depth=depth) for frame in frames])


def x_fit_stack__mutmut_2(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[2:3] == tuple(size):
        return frames
    return np.stack([fit(frame, size, mode, depth=depth) for frame in frames])


def x_fit_stack__mutmut_3(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:4] == tuple(size):
        return frames
    return np.stack([fit(frame, size, mode, depth=depth) for frame in frames])


def x_fit_stack__mutmut_4(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] != tuple(size):
        return frames
    return np.stack([fit(frame, size, mode, depth=depth) for frame in frames])


def x_fit_stack__mutmut_5(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(None):
        return frames
    return np.stack([fit(frame, size, mode, depth=depth) for frame in frames])


def x_fit_stack__mutmut_6(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack(None)


def x_fit_stack__mutmut_7(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack([fit(None, size, mode, depth=depth) for frame in frames])


def x_fit_stack__mutmut_8(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack([fit(frame, None, mode, depth=depth) for frame in frames])


def x_fit_stack__mutmut_9(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack([fit(frame, size, None, depth=depth) for frame in frames])


def x_fit_stack__mutmut_10(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack([fit(frame, size, mode, depth=None) for frame in frames])


def x_fit_stack__mutmut_11(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack([fit(size, mode, depth=depth) for frame in frames])


def x_fit_stack__mutmut_12(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack([fit(frame, mode, depth=depth) for frame in frames])


def x_fit_stack__mutmut_13(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack([fit(frame, size, depth=depth) for frame in frames])


def x_fit_stack__mutmut_14(frames: np.ndarray, size: tuple[int, int], mode: ResizeMode, *, depth: bool = False) -> np.ndarray:
    """`fit` applied to every frame of a (T, H, W, C) stack; returns (T, height, width, C)."""
    if frames.shape[1:3] == tuple(size):
        return frames
    return np.stack([fit(frame, size, mode, ) for frame in frames])

mutants_x_fit_stack__mutmut['_mutmut_orig'] = x_fit_stack__mutmut_orig # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_1'] = x_fit_stack__mutmut_1 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_2'] = x_fit_stack__mutmut_2 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_3'] = x_fit_stack__mutmut_3 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_4'] = x_fit_stack__mutmut_4 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_5'] = x_fit_stack__mutmut_5 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_6'] = x_fit_stack__mutmut_6 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_7'] = x_fit_stack__mutmut_7 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_8'] = x_fit_stack__mutmut_8 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_9'] = x_fit_stack__mutmut_9 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_10'] = x_fit_stack__mutmut_10 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_11'] = x_fit_stack__mutmut_11 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_12'] = x_fit_stack__mutmut_12 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_13'] = x_fit_stack__mutmut_13 # type: ignore # mutmut generated
mutants_x_fit_stack__mutmut['x_fit_stack__mutmut_14'] = x_fit_stack__mutmut_14 # type: ignore # mutmut generated
