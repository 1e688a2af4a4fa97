"""Factorized space-time diffusion U-Net over future frames (B, C, T, H, W), conditioned on the current frame.

T = 1 is the image-subgoal model (SuSIE mode), T = 7 is AVDC, T = 15 the UniPi mode. The layout follows AVDC's
guided-diffusion U-Net with dims=3:
- every 3x3 conv is a spatial Conv2d per frame followed by a temporal Conv1d (k=3, symmetric zero padding,
  identity init, so the network starts as a per-frame image model); 1x1 convs are spatial only;
- down/upsampling is spatial only (T never changes);
- residual blocks GroupNorm -> SiLU -> conv -> + Linear(emb) -> GroupNorm -> SiLU -> dropout -> conv (zero init);
- self-attention over the pixels of each frame at the chosen downsample factors and in the middle block;
  temporal self-attention per pixel is optional (off, as in AVDC);
- the current frame is tiled over T and concatenated on channels;
- conditioning (text tokens pooled by a Perceiver, or one sentence vector) is projected and added to the
  timestep embedding; dropped per sample with probability `cond_drop_prob` in training, for classifier-free
  guidance.
The GroupNorms of the residual blocks and of the output normalise each group jointly over (T, H, W), as
guided-diffusion does on 5-D tensors. AVDC's attention block folds the frames into the batch before its GroupNorm,
so there each frame is normalised on its own: `attention_norm='frame'` (the AVDC preset's choice) does the same,
`'joint'` normalises the attention input over (T, H, W) like the residual blocks.

The other reference conventions are config choices too, so that AVDC's released checkpoints load exactly
(`lerobot_videoglue.policies.avdc.reference_checkpoint`): the legacy QKV channel order of guided-diffusion's
attention (`qkv_order`), imagen-pytorch's Perceiver (`perceiver_layout`, `perceiver_scale`, `perceiver_mask`) and
the unconditional branch as zeroed text run through the text pooling (`uncond_embedding='zero_text'`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Literal, get_args

import torch
import torch.nn.functional as F
from einops import rearrange, repeat
from torch import Tensor, nn
from torch.utils.checkpoint import checkpoint

from lerobot_videoglue.models.perceiver import PerceiverLayout, PerceiverResampler

TextPooling = Literal["perceiver", "vector", "none"]
AttentionNorm = Literal["joint", "frame"]
QKVOrder = Literal["qkv", "legacy"]
UncondEmbedding = Literal["zero", "zero_text"]


@dataclass
class VideoUNetConfig:
    """Hyperparameters of `VideoUNet`.

    in_channels: channels of one noisy frame (3 for RGB; 2 for AVDC's flow variant).
    cond_channels: channels of the current frame tiled over time (3 for RGB).
    out_channels: channels of the prediction; None means `in_channels`.
    num_frames: future frames T the model is built for. With 1 no temporal layers are created (image model);
        with T > 1 the temporal layers work for any number of frames.
    base_channels: channels of the first level (AVDC Meta-World: 128).
    channel_mult: per-level multiplier of `base_channels`; len(channel_mult) - 1 spatial downsamplings, so H and
        W must be divisible by 2 ** (len(channel_mult) - 1). AVDC Meta-World: (1, 2, 3, 4, 5).
    num_res_blocks: residual blocks per level in the encoder (the decoder has one more). AVDC: 2.
    attention_resolutions: downsample factors (1 = full resolution) with per-frame self-attention. AVDC MW (8, 16).
    head_channels: channels per attention head (AVDC: 32); ignored when `num_heads` is set.
    num_heads: fixed number of heads at every attention layer, or None to use channels // head_channels.
    temporal_attention: add self-attention over time after each spatial attention (AVDC: off).
    attention_norm: how the spatial attention normalises its input: 'frame' normalises each frame on its own
        (AVDC), 'joint' over all frames (T, H, W) together, like the residual blocks.
    qkv_order: channel order of the attention's fused q/k/v projection: 'qkv' = [q of all heads, k ..., v ...],
        'legacy' = per head [q, k, v] (guided-diffusion's QKVAttentionLegacy, in AVDC's checkpoints).
    dropout: dropout probability inside residual blocks (AVDC: 0).
    norm_groups: GroupNorm groups; every level's channel count must be divisible by it (AVDC: 32).
    text_pooling: 'perceiver' takes tokens (B, L, cond_dim) + mask; 'vector' takes one (B, cond_dim) vector;
        'none' builds an unconditional model (besides the current frame).
    cond_dim: width of the text tokens or vector (MiniLM 384, CLIP 512).
    perceiver_dim, perceiver_depth, perceiver_latents, perceiver_mean_latents, perceiver_heads,
        perceiver_dim_head, perceiver_max_seq_len: the Perceiver resampler (AVDC: dim = text width, depth 2,
        64 latents, 4 mean-pooled latents, 8 heads of 64, 512 positions). perceiver_dim None means cond_dim.
    perceiver_layout: 'videoglue' or 'imagen' (imagen-pytorch's norms and mean pooling, as in AVDC's checkpoints;
        see `PerceiverResampler`). perceiver_scale: its attention temperature (imagen: 8).
    perceiver_mask: the Perceiver ignores padding tokens (True) or attends to every token (AVDC: no mask).
    cond_drop_prob: probability of dropping the text conditioning per sample in training, for CFG (0.1).
    uncond_embedding: what a dropped row adds to the timestep embedding: 'zero' (nothing) or 'zero_text' (the
        pooling of all-zero text: AVDC zeroes the CLIP tokens and still runs them through its Perceiver, whose
        position embeddings then give a learned unconditional embedding).
    gradient_checkpointing: recompute block activations in the backward pass (training only).
    """

    in_channels: int = 3
    cond_channels: int = 3
    out_channels: int | None = None
    num_frames: int = 7
    base_channels: int = 128
    channel_mult: tuple[int, ...] = (1, 2, 3, 4, 5)
    num_res_blocks: int = 2
    attention_resolutions: tuple[int, ...] = (8, 16)
    head_channels: int = 32
    num_heads: int | None = None
    temporal_attention: bool = False
    attention_norm: AttentionNorm = "joint"
    qkv_order: QKVOrder = "qkv"
    dropout: float = 0.0
    norm_groups: int = 32
    text_pooling: TextPooling = "perceiver"
    cond_dim: int = 384
    perceiver_dim: int | None = None
    perceiver_depth: int = 2
    perceiver_latents: int = 64
    perceiver_mean_latents: int = 4
    perceiver_heads: int = 8
    perceiver_dim_head: int = 64
    perceiver_max_seq_len: int = 512
    perceiver_layout: PerceiverLayout = "videoglue"
    perceiver_scale: float = 16.0
    perceiver_mask: bool = True
    cond_drop_prob: float = 0.1
    uncond_embedding: UncondEmbedding = "zero"
    gradient_checkpointing: bool = False

    def __post_init__(self) -> None:
        self.channel_mult = tuple(self.channel_mult)
        self.attention_resolutions = tuple(self.attention_resolutions)
        if self.num_frames < 1:
            raise ValueError(f"num_frames must be >= 1, got {self.num_frames}")
        if not self.channel_mult or min(self.channel_mult) < 1:
            raise ValueError(f"channel_mult must be a non-empty tuple of positive ints, got {self.channel_mult}")
        if self.num_res_blocks < 1:
            raise ValueError(f"num_res_blocks must be >= 1, got {self.num_res_blocks}")
        max_factor = 2 ** (len(self.channel_mult) - 1)
        for factor in self.attention_resolutions:
            if factor < 1 or factor > max_factor or factor & (factor - 1):
                raise ValueError(
                    f"attention_resolutions holds downsample factors, powers of 2 in [1, {max_factor}] for "
                    f"{len(self.channel_mult)} levels; got {factor}"
                )
        for mult in self.channel_mult:
            channels = self.base_channels * mult
            if channels % self.norm_groups:
                raise ValueError(
                    f"base_channels * channel_mult = {channels} is not divisible by norm_groups={self.norm_groups}"
                )
            heads = self.heads_for(channels)
            if heads < 1 or channels % heads:
                raise ValueError(
                    f"{channels} channels cannot be split into {heads} attention heads; change head_channels "
                    f"({self.head_channels}) or num_heads ({self.num_heads})"
                )
        for name, kind in (
            ("text_pooling", TextPooling),
            ("attention_norm", AttentionNorm),
            ("qkv_order", QKVOrder),
            ("perceiver_layout", PerceiverLayout),
            ("uncond_embedding", UncondEmbedding),
        ):
            if getattr(self, name) not in get_args(kind):
                raise ValueError(f"{name} must be one of {get_args(kind)}, got {getattr(self, name)!r}")
        if self.perceiver_scale <= 0:
            raise ValueError(f"perceiver_scale must be > 0, got {self.perceiver_scale}")
        if not 0.0 <= self.cond_drop_prob < 1.0:
            raise ValueError(f"cond_drop_prob must be in [0, 1), got {self.cond_drop_prob}")
        if not 0.0 <= self.dropout < 1.0:
            raise ValueError(f"dropout must be in [0, 1), got {self.dropout}")

    def heads_for(self, channels: int) -> int:
        return self.num_heads if self.num_heads is not None else channels // self.head_channels

    @property
    def downsample_factor(self) -> int:
        return 2 ** (len(self.channel_mult) - 1)

    @classmethod
    def avdc_metaworld(cls, num_frames: int = 7, cond_dim: int = 384, **overrides: object) -> VideoUNetConfig:
        """AVDC's Meta-World U-Net (UnetMW): 128 channels, mult (1,2,3,4,5), 2 blocks, attention at 8 and 16,
        heads of 32 channels, each frame normalised on its own in attention, for 128x128 frames. AVDC fed CLIP
        (cond_dim 512); our default text is MiniLM (384)."""
        settings: dict[str, object] = {
            "num_frames": num_frames,
            "base_channels": 128,
            "channel_mult": (1, 2, 3, 4, 5),
            "num_res_blocks": 2,
            "attention_resolutions": (8, 16),
            "head_channels": 32,
            "attention_norm": "frame",
            "cond_dim": cond_dim,
        }
        settings.update(overrides)
        return cls(**settings)

    @classmethod
    def tiny(cls, num_frames: int = 1, cond_dim: int = 32, **overrides: object) -> VideoUNetConfig:
        """CPU-sized model for tests and smoke runs (32x32 frames): 16 channels, mult (1,2,2), 1 block per level,
        attention at factor 4 (8x8), a small Perceiver."""
        settings: dict[str, object] = {
            "num_frames": num_frames,
            "base_channels": 16,
            "channel_mult": (1, 2, 2),
            "num_res_blocks": 1,
            "attention_resolutions": (4,),
            "head_channels": 16,
            "norm_groups": 8,
            "cond_dim": cond_dim,
            "perceiver_dim": 32,
            "perceiver_latents": 8,
            "perceiver_mean_latents": 2,
            "perceiver_heads": 2,
            "perceiver_dim_head": 16,
            "perceiver_max_seq_len": 64,
        }
        settings.update(overrides)
        return cls(**settings)


def timestep_embedding(t: Tensor, dim: int, max_period: float = 10000.0) -> Tensor:
    """Sinusoidal features of (B,) timesteps (any real values, here integer steps 0..T_train-1) -> (B, dim).

    emb[:, i] = cos(t * w_i), emb[:, half + i] = sin(t * w_i), w_i = max_period ** (-i / half).
    """
    half = dim // 2
    freqs = torch.exp(-math.log(max_period) * torch.arange(half, device=t.device, dtype=torch.float32) / half)
    args = t.float()[:, None] * freqs[None]
    emb = torch.cat([torch.cos(args), torch.sin(args)], dim=-1)
    return F.pad(emb, (0, dim % 2))


def zero_init(module: nn.Module) -> nn.Module:
    """Zero a layer's weights and bias. For a FactorizedConv3d only the spatial conv is zeroed: the product with
    the identity temporal kernel is then zero while both still receive gradients."""
    target = module.spatial if isinstance(module, FactorizedConv3d) else module
    for p in target.parameters():
        nn.init.zeros_(p)
    return module


class FactorizedConv3d(nn.Module):
    """(B, C_in, T, H, W) -> (B, C_out, T, H/stride, W/stride).

    A k x k conv on every frame, then (for k > 1 and `temporal`) a k=3 conv over time at every pixel with
    symmetric zero padding. Both are stored as Conv3d kernels of shape (1, k, k) and (3, 1, 1), which compute
    exactly a per-frame Conv2d and a per-pixel Conv1d without folding T or H*W into the batch (their weights are
    the Conv2d / Conv1d weights with unit dims added). The temporal kernel starts as the identity (Dirac weights,
    zero bias) and is skipped when T = 1.
    """

    def __init__(
        self, in_channels: int, out_channels: int, kernel_size: int = 3, stride: int = 1, temporal: bool = True
    ):
        super().__init__()
        self.spatial = nn.Conv3d(
            in_channels,
            out_channels,
            (1, kernel_size, kernel_size),
            stride=(1, stride, stride),
            padding=(0, kernel_size // 2, kernel_size // 2),
        )
        self.temporal: nn.Conv3d | None = None
        if temporal and kernel_size > 1:
            self.temporal = nn.Conv3d(out_channels, out_channels, (3, 1, 1), padding=(1, 0, 0))
            nn.init.dirac_(self.temporal.weight)
            nn.init.zeros_(self.temporal.bias)

    def forward(self, x: Tensor) -> Tensor:
        if x.shape[2] == 1:
            # One frame: the same kernel as a Conv2d on the squeezed view, which is faster (no copy needed).
            conv = self.spatial
            out = F.conv2d(x.squeeze(2), conv.weight.squeeze(2), conv.bias, conv.stride[1:], conv.padding[1:])
            return out.unsqueeze(2)
        x = self.spatial(x)
        return x if self.temporal is None else temporal_conv(self.temporal, x)


def temporal_conv(conv: nn.Conv3d, x: Tensor) -> Tensor:
    """The (3, 1, 1) temporal conv of a FactorizedConv3d: (B, C, T, H, W) -> (B, C_out, T, H, W).

    On CPU in reduced precision (bf16 autocast, or bf16/fp16 inputs) it is computed in float32 and the result cast
    back to the reduced dtype. oneDNN's bf16 Conv3d gives wrong weight gradients for this kernel on some shapes
    (T = 2 with 64 channels: non-finite or huge on AVX512 CPUs, with and without native bf16; upstream bf16
    conv3d faults of the same kind: pytorch/pytorch#169688, #188426), and a float32 conv never reaches that kernel. On
    CPU the float32 kernel is as fast as the bf16 one here (`benchmarks/bench_temporal_conv.py`). Elsewhere (CUDA)
    the layer runs as autocast chooses.
    """
    reduced = torch.get_autocast_dtype("cpu") if torch.is_autocast_enabled("cpu") else x.dtype
    if x.device.type != "cpu" or reduced not in (torch.bfloat16, torch.float16):
        return conv(x)
    with torch.autocast("cpu", enabled=False):
        out = F.conv3d(x.float(), conv.weight.float(), conv.bias.float(), padding=conv.padding)
    return out.to(reduced)


class ResBlock(nn.Module):
    """(B, C_in, T, H, W), emb (B, E) -> (B, C_out, T, H, W); the embedding is added after the first conv."""

    def __init__(self, in_channels: int, out_channels: int, emb_dim: int, dropout: float, groups: int, temporal: bool):
        super().__init__()
        self.in_layers = nn.Sequential(
            nn.GroupNorm(groups, in_channels), nn.SiLU(), FactorizedConv3d(in_channels, out_channels, temporal=temporal)
        )
        self.emb_layers = nn.Sequential(nn.SiLU(), nn.Linear(emb_dim, out_channels))
        self.out_layers = nn.Sequential(
            nn.GroupNorm(groups, out_channels),
            nn.SiLU(),
            nn.Dropout(dropout),
            zero_init(FactorizedConv3d(out_channels, out_channels, temporal=temporal)),
        )
        self.skip = (
            nn.Identity() if in_channels == out_channels else FactorizedConv3d(in_channels, out_channels, kernel_size=1)
        )

    def forward(self, x: Tensor, emb: Tensor) -> Tensor:
        h = self.in_layers(x) + rearrange(self.emb_layers(emb), "b c -> b c 1 1 1")
        return self.skip(x) + self.out_layers(h)


# einops patterns splitting the fused projection (N, L, 3C) into q, k, v (3, N, heads, L, d) for each `qkv_order`.
QKV_PATTERNS: dict[str, str] = {
    "qkv": "n l (three heads d) -> three n heads l d",
    "legacy": "n l (heads three d) -> three n heads l d",
}


class _SelfAttention(nn.Module):
    """Multi-head self-attention over token sequences (N, L, C) -> (N, L, C), after a GroupNorm of the feature map;
    the output projection is zero-initialised, so a residual block built on it starts as the identity.
    `qkv_order` names the channel layout of the fused q/k/v projection (see `VideoUNetConfig`)."""

    def __init__(self, channels: int, heads: int, groups: int, qkv_order: QKVOrder = "qkv"):
        super().__init__()
        self.heads = heads
        self.qkv_pattern = QKV_PATTERNS[qkv_order]
        self.norm = nn.GroupNorm(groups, channels)
        self.qkv = nn.Linear(channels, 3 * channels)
        self.proj = zero_init(nn.Linear(channels, channels))

    def attend(self, tokens: Tensor) -> Tensor:
        q, k, v = rearrange(self.qkv(tokens), self.qkv_pattern, three=3, heads=self.heads)
        return self.proj(rearrange(F.scaled_dot_product_attention(q, k, v), "n heads l d -> n l (heads d)"))


class SpatialAttention(_SelfAttention):
    """Residual multi-head self-attention over the H*W pixels of each frame; (B, C, T, H, W) -> same shape.
    `per_frame_norm` normalises each frame's input on its own (AVDC), otherwise jointly over (T, H, W)."""

    def __init__(
        self, channels: int, heads: int, groups: int, qkv_order: QKVOrder = "qkv", per_frame_norm: bool = False
    ):
        super().__init__(channels, heads, groups, qkv_order)
        self.per_frame_norm = per_frame_norm

    def forward(self, x: Tensor) -> Tensor:
        b, _, t, h, w = x.shape
        if self.per_frame_norm:
            normed = rearrange(self.norm(rearrange(x, "b c t h w -> (b t) c h w")), "n c h w -> n (h w) c")
        else:
            normed = rearrange(self.norm(x), "b c t h w -> (b t) (h w) c")
        out = self.attend(normed)
        return x + rearrange(out, "(b t) (h w) c -> b c t h w", b=b, t=t, h=h, w=w)


class TemporalAttention(_SelfAttention):
    """Residual multi-head self-attention over the T frames at each pixel, with sinusoidal frame positions added
    to its input; (B, C, T, H, W) -> same shape. Identity at init (zero output projection) and for T = 1."""

    def forward(self, x: Tensor) -> Tensor:
        b, c, t, h, w = x.shape
        if t == 1:
            return x
        tokens = rearrange(self.norm(x), "b c t h w -> (b h w) t c")
        tokens = tokens + timestep_embedding(torch.arange(t, device=x.device), c).to(tokens.dtype)
        return x + rearrange(self.attend(tokens), "(b h w) t c -> b c t h w", b=b, h=h, w=w)


class Downsample(nn.Module):
    """Spatial stride-2 factorized conv: (B, C, T, H, W) -> (B, C, T, H/2, W/2)."""

    def __init__(self, channels: int, temporal: bool):
        super().__init__()
        self.conv = FactorizedConv3d(channels, channels, stride=2, temporal=temporal)

    def forward(self, x: Tensor) -> Tensor:
        return self.conv(x)


class Upsample(nn.Module):
    """Nearest x2 on H and W, then a factorized conv: (B, C, T, H, W) -> (B, C, T, 2H, 2W)."""

    def __init__(self, channels: int, temporal: bool):
        super().__init__()
        self.conv = FactorizedConv3d(channels, channels, temporal=temporal)

    def forward(self, x: Tensor) -> Tensor:
        return self.conv(F.interpolate(x, scale_factor=(1.0, 2.0, 2.0), mode="nearest"))


class EmbedSequential(nn.ModuleList):
    """Runs its layers in order, handing the embedding to the residual blocks."""

    def forward(self, x: Tensor, emb: Tensor) -> Tensor:
        for layer in self:
            x = layer(x, emb) if isinstance(layer, ResBlock) else layer(x)
        return x


class ConditionEmbedding(nn.Module):
    """Text conditioning -> (B, E) vector added to the timestep embedding (replaced on dropped rows, see
    `VideoUNetConfig.uncond_embedding`).

    'perceiver': tokens (B, L, cond_dim), mask (B, L) -> Perceiver latents -> Linear -> mean over latents
        (the mask is ignored when `perceiver_mask` is False).
    'vector':    (B, cond_dim) -> Linear.
    """

    def __init__(self, config: VideoUNetConfig, emb_dim: int):
        super().__init__()
        self.mode = config.text_pooling
        self.cond_dim = config.cond_dim
        self.use_mask = config.perceiver_mask
        self.perceiver: PerceiverResampler | None = None
        if self.mode == "perceiver":
            dim = config.perceiver_dim or config.cond_dim
            self.perceiver = PerceiverResampler(
                input_dim=config.cond_dim,
                dim=dim,
                depth=config.perceiver_depth,
                num_latents=config.perceiver_latents,
                num_mean_latents=config.perceiver_mean_latents,
                heads=config.perceiver_heads,
                dim_head=config.perceiver_dim_head,
                max_seq_len=config.perceiver_max_seq_len,
                layout=config.perceiver_layout,
                scale=config.perceiver_scale,
            )
            self.proj = nn.Linear(dim, emb_dim)
        else:
            self.proj = nn.Linear(config.cond_dim, emb_dim)

    def forward(self, text: Tensor, mask: Tensor | None) -> Tensor:
        if self.perceiver is not None:
            if text.ndim != 3 or text.shape[-1] != self.cond_dim:
                raise ValueError(
                    f"text_pooling='perceiver' expects text tokens (B, L, cond_dim={self.cond_dim}), "
                    f"got {tuple(text.shape)}"
                )
            return self.proj(self.perceiver(text, mask if self.use_mask else None)).mean(dim=1)
        if text.ndim != 2 or text.shape[-1] != self.cond_dim:
            raise ValueError(
                f"text_pooling='vector' expects one text vector (B, cond_dim={self.cond_dim}), got {tuple(text.shape)}"
            )
        return self.proj(text)


class VideoUNet(nn.Module):
    """Denoiser eps/v/x0-predictor for future frames.

    forward(x, t, cond_frame, text=None, text_mask=None, drop_cond=None):
        x: (B, in_channels, T, H, W) noisy future frames (diffusion space, clean data in [-1, 1]).
        t: (B,) diffusion timesteps (integers 0..T_train-1, any dtype).
        cond_frame: (B, cond_channels, H, W) the current frame, tiled over T.
        text: (B, L, cond_dim) tokens with text_mask (B, L) bool for 'perceiver'; (B, cond_dim) for 'vector';
            None only for text_pooling='none'.
        drop_cond: (B,) bool, True = drop the text condition for that row (the unconditional branch of CFG).
            None: in training mode each row is dropped with probability cond_drop_prob; in eval mode none are.
        cond_emb: (B, 4 * base_channels) the text's embedding from `encode_condition`, instead of `text`.
        uncond_emb: (B, 4 * base_channels) the embedding of a dropped row, from `encode_condition` (needed with
            `cond_emb` when uncond_embedding='zero_text' and rows are dropped).
    Returns (B, out_channels, T, H, W).

    The model runs in the dtype of its weights (fp32, bf16 autocast, or weights and inputs cast to bf16).
    """

    def __init__(self, config: VideoUNetConfig):
        super().__init__()
        self.config = config
        c = config
        temporal = c.num_frames > 1
        emb_dim = 4 * c.base_channels
        out_channels = c.out_channels or c.in_channels

        self.time_embed = nn.Sequential(nn.Linear(c.base_channels, emb_dim), nn.SiLU(), nn.Linear(emb_dim, emb_dim))
        self.cond_embed = ConditionEmbedding(c, emb_dim) if c.text_pooling != "none" else None

        def attention(channels: int) -> list[nn.Module]:
            heads = c.heads_for(channels)
            per_frame = c.attention_norm == "frame"
            layers: list[nn.Module] = [SpatialAttention(channels, heads, c.norm_groups, c.qkv_order, per_frame)]
            if c.temporal_attention and temporal:
                layers.append(TemporalAttention(channels, heads, c.norm_groups, c.qkv_order))
            return layers

        def res_block(cin: int, cout: int) -> ResBlock:
            return ResBlock(cin, cout, emb_dim, c.dropout, c.norm_groups, temporal)

        ch = c.base_channels
        self.input_blocks = nn.ModuleList(
            [EmbedSequential([FactorizedConv3d(c.in_channels + c.cond_channels, ch, temporal=temporal)])]
        )
        skip_channels = [ch]
        factor = 1
        for level, mult in enumerate(c.channel_mult):
            for _ in range(c.num_res_blocks):
                layers: list[nn.Module] = [res_block(ch, c.base_channels * mult)]
                ch = c.base_channels * mult
                if factor in c.attention_resolutions:
                    layers += attention(ch)
                self.input_blocks.append(EmbedSequential(layers))
                skip_channels.append(ch)
            if level != len(c.channel_mult) - 1:
                self.input_blocks.append(EmbedSequential([Downsample(ch, temporal)]))
                skip_channels.append(ch)
                factor *= 2

        self.middle_block = EmbedSequential([res_block(ch, ch), *attention(ch), res_block(ch, ch)])

        self.output_blocks = nn.ModuleList()
        for level, mult in reversed(list(enumerate(c.channel_mult))):
            for i in range(c.num_res_blocks + 1):
                layers = [res_block(ch + skip_channels.pop(), c.base_channels * mult)]
                ch = c.base_channels * mult
                if factor in c.attention_resolutions:
                    layers += attention(ch)
                if level and i == c.num_res_blocks:
                    layers.append(Upsample(ch, temporal))
                    factor //= 2
                self.output_blocks.append(EmbedSequential(layers))

        self.out = nn.Sequential(
            nn.GroupNorm(c.norm_groups, ch),
            nn.SiLU(),
            zero_init(FactorizedConv3d(ch, out_channels, temporal=temporal)),
        )

    def encode_condition(self, model_kwargs: dict[str, Any]) -> dict[str, Any]:
        """Sampling hook of the diffusion core: `text` (and `text_mask`) -> their (B, 4 * base_channels) embedding
        `cond_emb` (and, for uncond_embedding='zero_text', the unconditional `uncond_emb`), the same at every
        denoising step and for every candidate, so the sampler computes it once per call on the B input rows
        instead of once per step on B * K rows. Other entries pass through."""
        if self.cond_embed is None or model_kwargs.get("text") is None:
            return model_kwargs
        kwargs = dict(model_kwargs)
        text, mask = kwargs.pop("text"), kwargs.pop("text_mask", None)
        kwargs["cond_emb"] = self.cond_embed(text, mask)
        if self.config.uncond_embedding == "zero_text":
            kwargs["uncond_emb"] = self.cond_embed(torch.zeros_like(text), mask)
        return kwargs

    def _unconditional(
        self, drop: Tensor, text: Tensor | None, mask: Tensor | None, uncond_emb: Tensor | None, cond_emb: Tensor
    ) -> Tensor:
        """(B, E) embedding of the dropped rows: zeros, or the pooling of zeroed text (uncond_embedding)."""
        if self.config.uncond_embedding == "zero" or not bool(drop.any()):
            return torch.zeros_like(cond_emb)
        if uncond_emb is not None:
            if uncond_emb.shape != cond_emb.shape:
                raise ValueError(f"uncond_emb must be {tuple(cond_emb.shape)}, got {tuple(uncond_emb.shape)}")
            return uncond_emb
        if text is None:
            raise ValueError("uncond_embedding='zero_text' with `cond_emb` needs `uncond_emb` (see encode_condition)")
        return self.cond_embed(torch.zeros_like(text), mask)

    def _run(self, block: EmbedSequential, h: Tensor, emb: Tensor) -> Tensor:
        if self.config.gradient_checkpointing and self.training and torch.is_grad_enabled():
            return checkpoint(block, h, emb, use_reentrant=False)
        return block(h, emb)

    def forward(
        self,
        x: Tensor,
        t: Tensor,
        cond_frame: Tensor,
        text: Tensor | None = None,
        text_mask: Tensor | None = None,
        drop_cond: Tensor | None = None,
        cond_emb: Tensor | None = None,
        uncond_emb: Tensor | None = None,
    ) -> Tensor:
        c = self.config
        if x.ndim != 5 or x.shape[1] != c.in_channels:
            raise ValueError(f"x must be (B, in_channels={c.in_channels}, T, H, W), got {tuple(x.shape)}")
        b, _, frames, height, width = x.shape
        if frames > 1 and c.num_frames == 1:
            raise ValueError(f"x has T={frames} frames but the model was built with num_frames=1 (no temporal layers)")
        if height % c.downsample_factor or width % c.downsample_factor:
            raise ValueError(
                f"frame size {height}x{width} must be divisible by 2 ** (len(channel_mult) - 1) = {c.downsample_factor}"
            )
        if cond_frame.shape != (b, c.cond_channels, height, width):
            raise ValueError(
                f"cond_frame must be (B, cond_channels={c.cond_channels}, H, W) = "
                f"{(b, c.cond_channels, height, width)}, "
                f"got {tuple(cond_frame.shape)}"
            )
        if t.shape != (b,):
            raise ValueError(f"t must be (B,) = ({b},), got {tuple(t.shape)}")

        emb = self.time_embed(timestep_embedding(t, c.base_channels).to(x.dtype))
        if self.cond_embed is None:
            if text is not None or cond_emb is not None:
                raise ValueError("text_pooling='none' builds an unconditional model; got `text` or `cond_emb`")
        else:
            if (text is None) == (cond_emb is None):
                raise ValueError(
                    f"text_pooling={c.text_pooling!r} needs exactly one of `text` or `cond_emb`; "
                    "pass drop_cond to go unconditional"
                )
            if cond_emb is None:
                cond_emb = self.cond_embed(text, text_mask)
            elif cond_emb.shape != emb.shape:
                raise ValueError(
                    f"cond_emb must be (B, 4 * base_channels) = {tuple(emb.shape)}, got {tuple(cond_emb.shape)}"
                )
            if drop_cond is None:
                drop_cond = (
                    torch.rand(b, device=x.device) < c.cond_drop_prob
                    if self.training
                    else torch.zeros(b, dtype=torch.bool, device=x.device)
                )
            emb = emb + torch.where(
                rearrange(drop_cond, "b -> b 1"), self._unconditional(drop_cond, text, text_mask, uncond_emb, cond_emb),
                cond_emb,
            )

        h = torch.cat([x, repeat(cond_frame, "b c h w -> b c t h w", t=frames)], dim=1)
        skips = []
        for block in self.input_blocks:
            h = self._run(block, h, emb)
            skips.append(h)
        h = self._run(self.middle_block, h, emb)
        for block in self.output_blocks:
            h = self._run(block, torch.cat([h, skips.pop()], dim=1), emb)
        return self.out(h)


def count_parameters(module: nn.Module) -> int:
    """Number of scalar parameters of `module`."""
    return sum(p.numel() for p in module.parameters())
