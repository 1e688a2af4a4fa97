"""Batched image augmentation for (obs, goal) pairs, synchronized or de-synchronized.

The SuSIE / GHIL-Glue low-level recipe, applied in this order: random resized crop (area scale 0.8-1.0, aspect
ratio 0.9-1.1, resized back to the input size), brightness (additive delta in [-0.2, 0.2]), contrast (factor
0.8-1.2 around each channel's mean), saturation (factor 0.8-1.2 on HSV saturation), hue (shift in [-0.1, 0.1]
turns of the colour wheel), clipping to [0, 1] after each step as TF's ops do. Saturation and hue act on
independent HSV components, so they share one HSV round trip.

`desync=False` applies one parameter draw to every image of a sample (SuSIE); `desync=True` draws independent
parameters for each image (GHIL-Glue's `augment_next_obs_goal_differently`). Parameters are drawn per sample from
a `torch.Generator`, so results are reproducible under a seed.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from torch import Tensor


@dataclass
class AugmentConfig:
    """crop_scale: range of the crop's area as a fraction of the image. crop_ratio: range of its width/height in
    pixels (sampled log-uniformly). brightness: max additive delta on [0, 1] images. contrast, saturation: factor
    ranges. hue: max shift in turns (0.1 = 36 degrees). Values are the SuSIE / GHIL-Glue ones."""

    crop_scale: tuple[float, float] = (0.8, 1.0)
    crop_ratio: tuple[float, float] = (0.9, 1.1)
    brightness: float = 0.2
    contrast: tuple[float, float] = (0.8, 1.2)
    saturation: tuple[float, float] = (0.8, 1.2)
    hue: float = 0.1

    def __post_init__(self) -> None:
        self.crop_scale = tuple(self.crop_scale)
        self.crop_ratio = tuple(self.crop_ratio)
        self.contrast = tuple(self.contrast)
        self.saturation = tuple(self.saturation)
        for name in ("crop_scale", "crop_ratio", "contrast", "saturation"):
            low, high = getattr(self, name)
            if not 0 < low <= high:
                raise ValueError(f"{name} must be a range 0 < low <= high, got {getattr(self, name)}")
        if self.crop_scale[1] > 1:
            raise ValueError(f"crop_scale must not exceed 1 (the whole image), got {self.crop_scale}")
        if not 0 <= self.brightness <= 1:
            raise ValueError(f"brightness must be in [0, 1], got {self.brightness}")
        if not 0 <= self.hue <= 0.5:
            raise ValueError(f"hue must be in [0, 0.5] turns, got {self.hue}")


@dataclass
class AugmentParams:
    """One draw per sample, each (B,) float32: crop centre (cx, cy) and size (w, h) as fractions of the image,
    brightness delta, contrast / saturation factors, hue shift in turns."""

    cx: Tensor
    cy: Tensor
    w: Tensor
    h: Tensor
    brightness: Tensor
    contrast: Tensor
    saturation: Tensor
    hue: Tensor


def _uniform(n: int, low: float, high: float, generator: torch.Generator | None) -> Tensor:
    return low + (high - low) * torch.rand(n, generator=generator)


def sample_params(
    batch: int, height: int, width: int, config: AugmentConfig, generator: torch.Generator | None = None
) -> AugmentParams:
    """Draw (B,) parameters on the CPU. The crop has area s * H * W and pixel aspect w/h = r, so its size as a
    fraction of the image is w = sqrt(s r H / W), h = sqrt(s W / (r H)), clipped to 1; its centre is uniform
    over the positions that keep it inside the image."""
    scale = _uniform(batch, *config.crop_scale, generator)
    log_ratio = _uniform(batch, math.log(config.crop_ratio[0]), math.log(config.crop_ratio[1]), generator)
    ratio = log_ratio.exp()
    w = (scale * ratio * height / width).sqrt().clamp(max=1.0)
    h = (scale / ratio * width / height).sqrt().clamp(max=1.0)
    cx = w / 2 + (1 - w) * torch.rand(batch, generator=generator)
    cy = h / 2 + (1 - h) * torch.rand(batch, generator=generator)
    return AugmentParams(
        cx=cx,
        cy=cy,
        w=w,
        h=h,
        brightness=_uniform(batch, -config.brightness, config.brightness, generator),
        contrast=_uniform(batch, *config.contrast, generator),
        saturation=_uniform(batch, *config.saturation, generator),
        hue=_uniform(batch, -config.hue, config.hue, generator),
    )


def rgb_to_hsv(rgb: Tensor) -> Tensor:
    """(B, 3, H, W) RGB in [0, 1] -> HSV, each channel in [0, 1] (hue in turns)."""
    r, g, b = rgb.unbind(dim=1)
    maxc, _ = rgb.max(dim=1)
    minc, _ = rgb.min(dim=1)
    delta = maxc - minc
    safe = torch.where(delta > 0, delta, torch.ones_like(delta))
    hue = torch.where(maxc == r, ((g - b) / safe) % 6, torch.where(maxc == g, (b - r) / safe + 2, (r - g) / safe + 4))
    hue = torch.where(delta > 0, hue / 6, torch.zeros_like(hue))
    sat = torch.where(maxc > 0, delta / torch.where(maxc > 0, maxc, torch.ones_like(maxc)), torch.zeros_like(maxc))
    return torch.stack([hue, sat, maxc], dim=1)


def hsv_to_rgb(hsv: Tensor) -> Tensor:
    """(B, 3, H, W) HSV -> RGB in [0, 1] (the six-sector formula); hue in turns, read modulo 1, S and V in [0, 1]."""
    h, s, v = hsv.unbind(dim=1)
    h6 = h * 6
    sector = h6.floor()
    f = h6 - sector
    p, q, t = v * (1 - s), v * (1 - s * f), v * (1 - s * (1 - f))
    sector = sector.long() % 6  # hue modulo one turn
    candidates = torch.stack(
        [
            torch.stack([v, t, p], dim=1),
            torch.stack([q, v, p], dim=1),
            torch.stack([p, v, t], dim=1),
            torch.stack([p, q, v], dim=1),
            torch.stack([t, p, v], dim=1),
            torch.stack([v, p, q], dim=1),
        ]
    )
    index = sector[None, :, None].expand(1, -1, 3, -1, -1)
    return candidates.gather(0, index)[0]


def apply_augment(images: Tensor, params: AugmentParams) -> Tensor:
    """Apply one parameter draw per sample to (B, 3, H, W) images in [0, 1]; returns the same shape in [0, 1]."""
    if images.ndim != 4 or images.shape[1] != 3:
        raise ValueError(f"augmentation expects RGB images (B, 3, H, W) in [0, 1], got {tuple(images.shape)}")
    b = images.shape[0]
    p = AugmentParams(**{k: v.to(images.device, images.dtype) for k, v in vars(params).items()})
    if p.cx.shape != (b,):
        raise ValueError(f"augment params hold {p.cx.shape[0]} samples but images hold {b}")
    zeros = torch.zeros_like(p.w)
    # Output coordinate u in [-1, 1] samples the input at w * u + (2 cx - 1) (normalised, align_corners=False).
    theta = torch.stack(
        [torch.stack([p.w, zeros, 2 * p.cx - 1], dim=1), torch.stack([zeros, p.h, 2 * p.cy - 1], dim=1)], dim=1
    )
    grid = F.affine_grid(theta, list(images.shape), align_corners=False)
    x = F.grid_sample(images, grid, mode="bilinear", padding_mode="border", align_corners=False)
    x = (x + p.brightness.view(b, 1, 1, 1)).clamp(0, 1)
    mean = x.mean(dim=(2, 3), keepdim=True)
    x = ((x - mean) * p.contrast.view(b, 1, 1, 1) + mean).clamp(0, 1)
    hsv = rgb_to_hsv(x)
    hue = hsv[:, 0] + p.hue.view(b, 1, 1)  # hsv_to_rgb reads hue modulo one turn
    sat = (hsv[:, 1] * p.saturation.view(b, 1, 1)).clamp(0, 1)
    # With S and V in [0, 1], HSV -> RGB stays in [0, 1]: no clamp needed.
    return hsv_to_rgb(torch.stack([hue, sat, hsv[:, 2]], dim=1))


def augment_images(
    images: Sequence[Tensor],
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> list[Tensor]:
    """Augment several aligned batches (e.g. obs, goal), each (B, 3, H, W) in [0, 1].

    desync=False: one draw per sample shared by every image; desync=True: an independent draw per image.
    """
    config = config or AugmentConfig()
    if not images:
        raise ValueError("augment_images got no images")
    b, _, height, width = images[0].shape
    for img in images[1:]:
        if img.shape[0] != b or img.shape[2:] != (height, width):
            raise ValueError(f"all images must share batch and size {(b, height, width)}, got {tuple(img.shape)}")
    if not desync:
        params = sample_params(b, height, width, config, generator)
        return [apply_augment(img, params) for img in images]
    return [apply_augment(img, sample_params(b, height, width, config, generator)) for img in images]


def augment_pair(
    obs: Tensor,
    goal: Tensor,
    config: AugmentConfig | None = None,
    desync: bool = False,
    generator: torch.Generator | None = None,
) -> tuple[Tensor, Tensor]:
    """(obs, goal), each (B, 3, H, W) in [0, 1] -> augmented (obs, goal); see `augment_images`."""
    out_obs, out_goal = augment_images([obs, goal], config, desync, generator)
    return out_obs, out_goal
