"""Perceiver pooling of text tokens: the trainable part of the text conditioning. `PerceiverResampler` pools a
variable-length token sequence into a fixed set of latents (AVDC: depth 2, 64 latents plus 4 latents made from the
mean-pooled sequence)."""

from __future__ import annotations

from typing import Literal, get_args

import torch
import torch.nn.functional as F
from einops import rearrange, repeat
from torch import Tensor, nn

from lerobot_videoglue.models.text import masked_mean


class PerceiverAttention(nn.Module):
    """Latents attend to [tokens; latents]. q and k are L2-normalised with learned per-dim scales (cosine-sim
    attention, temperature `scale`: 16 here, 8 in imagen-pytorch, whose Perceiver AVDC used), which keeps logits
    bounded for any token norm."""

    def __init__(self, dim: int, heads: int, dim_head: int, scale: float = 16.0) -> None:
        super().__init__()
        inner = heads * dim_head
        self.heads = heads
        self.scale = scale
        self.norm_tokens = nn.LayerNorm(dim)
        self.norm_latents = nn.LayerNorm(dim)
        self.to_q = nn.Linear(dim, inner, bias=False)
        self.to_kv = nn.Linear(dim, 2 * inner, bias=False)
        self.q_scale = nn.Parameter(torch.ones(dim_head))
        self.k_scale = nn.Parameter(torch.ones(dim_head))
        self.to_out = nn.Sequential(nn.Linear(inner, dim, bias=False), nn.LayerNorm(dim))

    def forward(self, tokens: Tensor, latents: Tensor, mask: Tensor | None) -> Tensor:
        """tokens (B, L, D), latents (B, N, D), mask (B, L) bool or None (attend to every token) -> (B, N, D)."""
        tokens, latents = self.norm_tokens(tokens), self.norm_latents(latents)
        q = rearrange(self.to_q(latents), "b n (h d) -> b h n d", h=self.heads)
        kv = self.to_kv(torch.cat([tokens, latents], dim=1))
        k, v = rearrange(kv, "b n (two h d) -> two b h n d", two=2, h=self.heads)
        q = F.normalize(q, dim=-1) * self.q_scale
        k = F.normalize(k, dim=-1) * self.k_scale
        attn_mask = None
        if mask is not None:
            kv_mask = torch.cat([mask, mask.new_ones(latents.shape[:2])], dim=1)
            attn_mask = rearrange(kv_mask, "b n -> b 1 1 n")
        out = F.scaled_dot_product_attention(q, k, v, attn_mask=attn_mask, scale=self.scale)
        return self.to_out(rearrange(out, "b h n d -> b n (h d)"))


PerceiverLayout = Literal["videoglue", "imagen"]


class PerceiverResampler(nn.Module):
    """Pool a token sequence into a fixed number of latents.

    tokens (B, L, input_dim) with mask (B, L) bool (None: every token counts)
        -> (B, num_mean_latents + num_latents, dim).
    Tokens get a learned position embedding (L <= max_seq_len); `num_mean_latents` extra latents are made from the
    masked mean of the sequence; `depth` blocks of [attention to (tokens ++ latents), feed-forward], each residual.

    layout 'videoglue': the mean is taken over the position-embedded tokens, the feed-forward is
        LayerNorm -> Linear -> GELU -> Linear, and a LayerNorm closes the stack.
    layout 'imagen' (imagen-pytorch's resampler, the one in AVDC's released checkpoints): the mean is taken over the
        tokens without positions, the mean-to-latents and feed-forward LayerNorms have no bias, the feed-forward has a
        second LayerNorm before its last Linear (LayerNorm -> Linear -> GELU -> LayerNorm -> Linear), and there is no
        closing norm. Its attention temperature is 8 (`scale`).
    """

    def __init__(
        self,
        input_dim: int,
        dim: int,
        depth: int = 2,
        num_latents: int = 64,
        num_mean_latents: int = 4,
        heads: int = 8,
        dim_head: int = 64,
        ff_mult: int = 4,
        max_seq_len: int = 512,
        layout: PerceiverLayout = "videoglue",
        scale: float = 16.0,
    ) -> None:
        super().__init__()
        if layout not in get_args(PerceiverLayout):
            raise ValueError(f"Perceiver layout must be one of {get_args(PerceiverLayout)}, got {layout!r}")
        self.layout = layout
        self.max_seq_len = max_seq_len
        self.num_mean_latents = num_mean_latents
        imagen = layout == "imagen"
        self.proj_in = nn.Linear(input_dim, dim) if input_dim != dim else nn.Identity()
        self.pos_emb = nn.Embedding(max_seq_len, dim)
        self.latents = nn.Parameter(torch.randn(num_latents, dim) * 0.02)
        self.mean_to_latents = nn.Sequential(nn.LayerNorm(dim, bias=not imagen), nn.Linear(dim, dim * num_mean_latents))

        def feed_forward() -> nn.Sequential:
            hidden = dim * ff_mult
            layers: list[nn.Module] = [
                nn.LayerNorm(dim, bias=not imagen), nn.Linear(dim, hidden, bias=False), nn.GELU()
            ]
            if imagen:
                layers.append(nn.LayerNorm(hidden, bias=False))
            return nn.Sequential(*layers, nn.Linear(hidden, dim, bias=False))

        self.layers = nn.ModuleList(
            nn.ModuleList([PerceiverAttention(dim, heads, dim_head, scale), feed_forward()]) for _ in range(depth)
        )
        self.norm_out = nn.Identity() if imagen else nn.LayerNorm(dim)

    def forward(self, tokens: Tensor, mask: Tensor | None = None) -> Tensor:
        b, length, _ = tokens.shape
        if length > self.max_seq_len:
            raise ValueError(f"text has {length} tokens, more than the Perceiver's max_seq_len={self.max_seq_len}")
        projected = self.proj_in(tokens)
        x = projected + self.pos_emb(torch.arange(length, device=tokens.device))
        latents = repeat(self.latents, "n d -> b n d", b=b)
        if self.num_mean_latents > 0:
            every = torch.ones(b, length, dtype=torch.bool, device=tokens.device)
            source = projected if self.layout == "imagen" else x
            pooled = self.mean_to_latents(masked_mean(source, every if mask is None else mask))
            mean_latents = rearrange(pooled, "b (n d) -> b n d", n=self.num_mean_latents)
            latents = torch.cat([mean_latents, latents], dim=1)
        for attention, feed_forward in self.layers:
            latents = latents + attention(x, latents, mask)
            latents = latents + feed_forward(latents)
        return self.norm_out(latents)
