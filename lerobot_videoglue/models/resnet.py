"""ResNet-18/34 image encoders with GroupNorm, SiLU and optional FiLM conditioning after every residual block.

This is the Bridge/SuSIE `resnetv1-{18,34}-bridge(-film)` design in PyTorch: basic blocks, GroupNorm(4), swish,
7x7/2 stem and 3x3/2 max-pool, optional 2 coordinate channels appended to the input, global average pooling
(or, as a measured deviation, a spatial soft-argmax: where each learned keypoint sits on the feature map, the
pooling of diffusion policy and robomimic, which keeps the positions that average pooling throws away).
FiLM maps a conditioning vector (e.g. a sentence embedding) to x * (1 + gamma) + beta per channel; its projection
is zero-initialised, so a FiLM network starts identical to the plain one. `in_channels` allows stacking images
on channels (obs || goal = 6).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import torch
from einops import rearrange, repeat
from torch import Tensor, nn

STAGE_BLOCKS: dict[int, tuple[int, ...]] = {18: (2, 2, 2, 2), 34: (3, 4, 6, 3)}


@dataclass
class ResNetConfig:
    """depth: 18 or 34 (GHIL-Glue and SuSIE: 34).
    in_channels: image channels fed in (3; 6 for obs || goal stacked on channels).
    base_width: channels of the stem and the first stage; stage i has base_width * 2**i (64 -> 512 features).
    norm_groups: GroupNorm groups (Bridge: 4); base_width must be divisible by it.
    film_dim: width of the FiLM conditioning vector, or None for no FiLM.
    coord_channels: append 2 channels of (x, y) pixel coordinates in [-1, 1] to the input.
    pooling: "avg" (Bridge, SuSIE) -> out_dim features; "spatial_softmax" -> the (x, y) of `keypoints` learned
        keypoints on the last feature map, 2 * keypoints features.
    keypoints: keypoints of "spatial_softmax" (diffusion policy: 32).
    """

    depth: int = 34
    in_channels: int = 3
    base_width: int = 64
    norm_groups: int = 4
    film_dim: int | None = None
    coord_channels: bool = True
    pooling: Literal["avg", "spatial_softmax"] = "avg"
    keypoints: int = 32

    def __post_init__(self) -> None:
        if self.depth not in STAGE_BLOCKS:
            raise ValueError(f"depth must be one of {sorted(STAGE_BLOCKS)}, got {self.depth}")
        if self.in_channels < 1:
            raise ValueError(f"in_channels must be >= 1, got {self.in_channels}")
        if self.base_width % self.norm_groups:
            raise ValueError(f"base_width={self.base_width} is not divisible by norm_groups={self.norm_groups}")
        if self.film_dim is not None and self.film_dim < 1:
            raise ValueError(f"film_dim must be >= 1 or None, got {self.film_dim}")
        if self.pooling not in ("avg", "spatial_softmax"):
            raise ValueError(f"pooling must be 'avg' or 'spatial_softmax', got {self.pooling!r}")
        if self.keypoints < 1:
            raise ValueError(f"keypoints must be >= 1, got {self.keypoints}")

    @property
    def feature_channels(self) -> int:
        """Channels of the last feature map."""
        return self.base_width * 2 ** (len(STAGE_BLOCKS[self.depth]) - 1)

    @property
    def out_dim(self) -> int:
        return self.feature_channels if self.pooling == "avg" else 2 * self.keypoints


class FiLM(nn.Module):
    """(B, C, H, W), cond (B, D) -> x * (1 + gamma(cond)) + beta(cond); identity at init (zero projection)."""

    def __init__(self, cond_dim: int, channels: int):
        super().__init__()
        self.proj = nn.Linear(cond_dim, 2 * channels)
        nn.init.zeros_(self.proj.weight)
        nn.init.zeros_(self.proj.bias)

    def forward(self, x: Tensor, cond: Tensor) -> Tensor:
        gamma, beta = rearrange(self.proj(cond), "b (two c) -> two b c 1 1", two=2)
        return x * (1 + gamma) + beta


class BasicBlock(nn.Module):
    """Two 3x3 convs with GroupNorm and SiLU plus a (projected when the shape changes) shortcut."""

    def __init__(self, in_channels: int, out_channels: int, stride: int, groups: int):
        super().__init__()
        self.conv1 = nn.Conv2d(in_channels, out_channels, 3, stride=stride, padding=1, bias=False)
        self.norm1 = nn.GroupNorm(groups, out_channels)
        self.conv2 = nn.Conv2d(out_channels, out_channels, 3, padding=1, bias=False)
        self.norm2 = nn.GroupNorm(groups, out_channels)
        self.act = nn.SiLU()
        self.shortcut: nn.Module = nn.Identity()
        if stride != 1 or in_channels != out_channels:
            self.shortcut = nn.Sequential(
                nn.Conv2d(in_channels, out_channels, 1, stride=stride, bias=False), nn.GroupNorm(groups, out_channels)
            )

    def forward(self, x: Tensor) -> Tensor:
        h = self.act(self.norm1(self.conv1(x)))
        h = self.norm2(self.conv2(h))
        return self.act(h + self.shortcut(x))


def coordinate_channels(x: Tensor) -> Tensor:
    """(B, C, H, W) -> (B, 2, H, W): x and y pixel-centre coordinates, each in [-1, 1]."""
    b, _, h, w = x.shape
    ys = torch.linspace(-1, 1, h, device=x.device, dtype=x.dtype)
    xs = torch.linspace(-1, 1, w, device=x.device, dtype=x.dtype)
    grid = torch.stack([repeat(xs, "w -> h w", h=h), repeat(ys, "h -> h w", w=w)])
    return repeat(grid, "two h w -> b two h w", b=b)


def spatial_soft_argmax(logits: Tensor) -> Tensor:
    """(B, K, H, W) keypoint logits -> (B, 2K): per keypoint the softmax-weighted mean (x, y) of the pixel-centre
    coordinates in [-1, 1], x before y (Finn et al. 2016)."""
    weights = logits.flatten(2).softmax(dim=-1)  # (B, K, H*W)
    grid = coordinate_channels(logits[:1]).flatten(2)[0]  # (2, H*W)
    return torch.einsum("bkn,cn->bkc", weights, grid).flatten(1)


class ResNet(nn.Module):
    """Image (B, in_channels, H, W), images scaled to [-1, 1], and optional FiLM vector (B, film_dim)
    -> (B, out_dim) pooled features (average: 512 for base_width 64; spatial soft-argmax: 2 * keypoints)."""

    def __init__(self, config: ResNetConfig):
        super().__init__()
        self.config = config
        c = config
        width = c.base_width
        stem_in = c.in_channels + (2 if c.coord_channels else 0)
        self.stem = nn.Sequential(
            nn.Conv2d(stem_in, width, 7, stride=2, padding=3, bias=False),
            nn.GroupNorm(c.norm_groups, width),
            nn.SiLU(),
            nn.MaxPool2d(3, stride=2, padding=1),
        )
        self.blocks = nn.ModuleList()
        self.films = nn.ModuleList()
        in_ch = width
        for stage, num_blocks in enumerate(STAGE_BLOCKS[c.depth]):
            out_ch = width * 2**stage
            for i in range(num_blocks):
                self.blocks.append(BasicBlock(in_ch, out_ch, 2 if (i == 0 and stage > 0) else 1, c.norm_groups))
                if c.film_dim is not None:
                    self.films.append(FiLM(c.film_dim, out_ch))
                in_ch = out_ch
        if c.pooling == "spatial_softmax":
            self.keypoint_logits = nn.Conv2d(in_ch, c.keypoints, 1)

    @property
    def out_dim(self) -> int:
        return self.config.out_dim

    def forward_features(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        """(B, in_channels, H, W) -> (B, out_dim, H/32, W/32) feature map."""
        c = self.config
        if x.ndim != 4 or x.shape[1] != c.in_channels:
            raise ValueError(f"ResNet expects (B, in_channels={c.in_channels}, H, W), got {tuple(x.shape)}")
        if c.film_dim is not None and cond is None:
            raise ValueError(f"this ResNet has FiLM (film_dim={c.film_dim}); pass cond (B, {c.film_dim})")
        if c.film_dim is None and cond is not None:
            raise ValueError("this ResNet has no FiLM (film_dim=None) but got a cond vector")
        if cond is not None and cond.shape != (x.shape[0], c.film_dim):
            raise ValueError(f"cond must be (B, film_dim) = {(x.shape[0], c.film_dim)}, got {tuple(cond.shape)}")
        if c.coord_channels:
            x = torch.cat([x, coordinate_channels(x)], dim=1)
        h = self.stem(x)
        for i, block in enumerate(self.blocks):
            h = block(h)
            if cond is not None:
                h = self.films[i](h, cond)
        return h

    def forward(self, x: Tensor, cond: Tensor | None = None) -> Tensor:
        features = self.forward_features(x, cond)
        if self.config.pooling == "spatial_softmax":
            return spatial_soft_argmax(self.keypoint_logits(features))
        return features.mean(dim=(2, 3))
