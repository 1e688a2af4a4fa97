"""Text- and frame-conditioned generator of future frames: the one `VideoUNet` + `GaussianDiffusion` pairing that
both policies use (AVDC's 7-frame video model, VideoGlue's image subgoal (T = 1) and video (UniPi) generators).

Value ranges. Frames enter and leave in [0, 1]. Diffusion runs on targets in [-1, 1] (`to_diffusion_space`).
The current frame is the U-Net's condition; AVDC feeds it in [0, 1] (its released checkpoints expect that), the
symmetric choice feeds it in [-1, 1] like the target (`cond_range`). Targets that are not images (AVDC's flow
variant) are scaled by the caller and passed to `loss` / returned by `sample` in diffusion space.

Text. A frozen `TextEncoder` (not a module: its weights are not saved) turns the instructions into tokens for a
Perceiver (`text_pooling='perceiver'`) or one sentence vector (`'vector'`); its cache makes repeated instructions
free. An unconditional U-Net (`'none'`) takes no text.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, Literal

import torch
from torch import Tensor, nn

from lerobot_videoglue.models.diffusion import DiffusionConfig, GaussianDiffusion, Sampler
from lerobot_videoglue.models.text import TextEncoder
from lerobot_videoglue.models.video_unet import VideoUNet, VideoUNetConfig

CondRange = Literal["unit", "symmetric"]


def to_diffusion_space(frames: Tensor) -> Tensor:
    """[0, 1] -> [-1, 1]."""
    return frames * 2.0 - 1.0


def from_diffusion_space(x: Tensor) -> Tensor:
    """[-1, 1] -> [0, 1] (clamped)."""
    return ((x + 1.0) / 2.0).clamp(0.0, 1.0)


class VideoGenerator(nn.Module):
    """Future frames (B, C, T, H, W) given the current frame (B, C_cond, H, W) and one instruction per row.

    Args:
        unet_config: the denoiser; `num_frames` is T (1 = an image subgoal).
        diffusion_config: schedule, objective, loss weighting.
        text_encoder: frozen encoder whose width is `unet_config.cond_dim`; None only for text_pooling='none'.
        cond_range: 'unit' feeds the current frame in [0, 1] (AVDC), 'symmetric' in [-1, 1].
    """

    def __init__(
        self,
        unet_config: VideoUNetConfig,
        diffusion_config: DiffusionConfig,
        text_encoder: TextEncoder | None,
        cond_range: CondRange = "unit",
    ) -> None:
        super().__init__()
        if cond_range not in ("unit", "symmetric"):
            raise ValueError(f"cond_range must be 'unit' or 'symmetric', got {cond_range!r}")
        conditioned = unet_config.text_pooling != "none"
        if conditioned and text_encoder is None:
            raise ValueError(f"text_pooling={unet_config.text_pooling!r} needs a text encoder")
        if conditioned and text_encoder.dim != unet_config.cond_dim:
            raise ValueError(
                f"the text encoder gives {text_encoder.dim}-d embeddings but the U-Net's cond_dim is "
                f"{unet_config.cond_dim}; set cond_dim to the encoder's width"
            )
        self.unet = VideoUNet(unet_config)
        self.diffusion = GaussianDiffusion(diffusion_config)
        self.text_encoder = text_encoder if conditioned else None
        self.cond_range = cond_range

    def condition(self, current: Tensor, texts: Sequence[str] | None) -> dict[str, Any]:
        """The U-Net's keyword arguments for B rows: the current frame (B, C, H, W) in [0, 1] and B strings."""
        cond_frame = current if self.cond_range == "unit" else to_diffusion_space(current)
        kwargs: dict[str, Any] = {"cond_frame": cond_frame}
        if self.text_encoder is None:
            return kwargs
        if texts is None or len(texts) != current.shape[0]:
            raise ValueError(f"need one instruction per row ({current.shape[0]}), got {texts!r}")
        embedding = self.text_encoder.encode(list(texts), device=current.device)
        if self.unet.config.text_pooling == "perceiver":
            kwargs.update(text=embedding.tokens.to(current.dtype), text_mask=embedding.mask)
        else:
            kwargs["text"] = embedding.pooled.to(current.dtype)
        return kwargs

    def loss(
        self, current: Tensor, target: Tensor, texts: Sequence[str] | None, mask: Tensor | None = None
    ) -> Tensor:
        """Scalar diffusion loss. current: (B, C_cond, H, W) in [0, 1]; target: (B, C, T, H, W) in diffusion space
        ([-1, 1]); mask: optional, broadcastable to target, 1 where the error counts (e.g. frames not padded)."""
        return self.diffusion.training_loss(self.unet, target, self.condition(current, texts), mask=mask)

    @torch.no_grad()
    def sample(
        self,
        current: Tensor,
        texts: Sequence[str] | None,
        num_frames: int | None = None,
        *,
        num_samples: int = 1,
        sampler: Sampler = "ddim",
        steps: int = 10,
        guidance_weight: float | None = None,
        denoiser: nn.Module | None = None,
        generator: torch.Generator | None = None,
    ) -> Tensor:
        """K = `num_samples` candidates per row in one batched call: (B * K, C, T, H, W) in diffusion space,
        rows b*K .. b*K+K-1 for input b. `denoiser` replaces the online U-Net (pass the EMA copy)."""
        c = self.unet.config
        b, _, h, w = current.shape
        shape = (b, c.out_channels or c.in_channels, num_frames or c.num_frames, h, w)
        return self.diffusion.sample(
            self.unet if denoiser is None else denoiser, shape, self.condition(current, texts), sampler=sampler,
            steps=steps,
            guidance_weight=guidance_weight, num_samples=num_samples, generator=generator,
        )
