"""An independent, functional rendering of AVDC's video U-Net for the importer's tests: guided-diffusion's
`UNetModel(dims=3, task_tokens=True, num_head_channels=32, conv_resample=True, use_scale_shift_norm=False)` with
AVDC's factorized `Conv3d`, `AttentionBlock` (frames folded into the batch before its GroupNorm,
`QKVAttentionLegacy`) and imagen-pytorch's `PerceiverResampler`, written from the reference's published structure
(anchors.md section 2) as plain functions over a state dict with the reference's key names.

`reference_state_dict(arch)` makes random weights under exactly those names; `reference_forward` runs them.
Nothing here imports the plugin's models, so the importer is checked against a second implementation.
"""

import math
from dataclasses import dataclass

import torch
import torch.nn.functional as F
from einops import rearrange
from torch import Tensor

GROUPS = 32
HEAD_CHANNELS = 32


@dataclass(frozen=True)
class Arch:
    """The reference constructor's arguments (model_channels, channel_mult, ...) and the Perceiver's."""

    model_channels: int = 32
    channel_mult: tuple[int, ...] = (1, 2)
    num_res_blocks: int = 1
    attention_resolutions: tuple[int, ...] = (2,)
    in_channels: int = 6  # noisy frame + current frame
    out_channels: int = 3
    token_dim: int = 64  # task_token_channels
    depth: int = 2
    heads: int = 2
    dim_head: int = 16
    num_latents: int = 8
    num_mean_latents: int = 2
    max_seq_len: int = 16
    ff_mult: int = 4


def _layout(arch: Arch) -> tuple[list[tuple], list[tuple], list[int]]:
    """The blocks of the encoder and decoder as the reference builds them: ("res", cin, cout, attn) or
    ("down", ch) / with an upsample flag for the decoder; returns (input blocks, output blocks, skip channels)."""
    mc = arch.model_channels
    ch = mc * arch.channel_mult[0]
    inputs: list[tuple] = [("conv", arch.in_channels, ch)]
    skips = [ch]
    ds = 1
    for level, mult in enumerate(arch.channel_mult):
        for _ in range(arch.num_res_blocks):
            inputs.append(("res", ch, mc * mult, ds in arch.attention_resolutions))
            ch = mc * mult
            skips.append(ch)
        if level != len(arch.channel_mult) - 1:
            inputs.append(("down", ch))
            skips.append(ch)
            ds *= 2
    outputs: list[tuple] = []
    pending = list(skips)
    for level, mult in list(enumerate(arch.channel_mult))[::-1]:
        for i in range(arch.num_res_blocks + 1):
            cin = ch + pending.pop()
            ch = mc * mult
            up = bool(level) and i == arch.num_res_blocks
            outputs.append(("res", cin, ch, ds in arch.attention_resolutions, up))
            if up:
                ds //= 2
    return inputs, outputs, skips


def reference_state_dict(arch: Arch, seed: int = 0, device: str = "cpu") -> dict[str, Tensor]:
    """Random weights under the reference's key names (device='meta' gives shapes only)."""
    g = torch.Generator().manual_seed(seed)
    state: dict[str, Tensor] = {}

    def put(name: str, *shape: int, scale: float = 0.2, center: float = 0.0) -> None:
        if device == "meta":
            state[name] = torch.empty(shape, device="meta")
        else:
            state[name] = center + scale * torch.randn(shape, generator=g)

    def conv(prefix: str, cin: int, cout: int, k: int = 3) -> None:
        put(f"{prefix}.spatial_conv.weight", cout, cin, k, k, scale=1.0 / math.sqrt(cin * k * k))
        put(f"{prefix}.spatial_conv.bias", cout, scale=0.05)
        if k > 1:
            put(f"{prefix}.temporal_conv.weight", cout, cout, 3, scale=0.6 / math.sqrt(cout))
            put(f"{prefix}.temporal_conv.bias", cout, scale=0.05)

    def norm(prefix: str, c: int) -> None:
        put(f"{prefix}.weight", c, scale=0.1, center=1.0)
        put(f"{prefix}.bias", c, scale=0.1)

    def linear(prefix: str, cin: int, cout: int, bias: bool = True) -> None:
        put(f"{prefix}.weight", cout, cin, scale=1.0 / math.sqrt(cin))
        if bias:
            put(f"{prefix}.bias", cout, scale=0.05)

    def res(prefix: str, cin: int, cout: int) -> None:
        norm(f"{prefix}.in_layers.0", cin)
        conv(f"{prefix}.in_layers.2", cin, cout)
        linear(f"{prefix}.emb_layers.1", 4 * arch.model_channels, cout)
        norm(f"{prefix}.out_layers.0", cout)
        conv(f"{prefix}.out_layers.3", cout, cout)
        if cin != cout:
            conv(f"{prefix}.skip_connection", cin, cout, k=1)

    def attention(prefix: str, c: int) -> None:
        norm(f"{prefix}.norm", c)
        put(f"{prefix}.qkv.weight", 3 * c, c, 1, scale=1.0 / math.sqrt(c))
        put(f"{prefix}.qkv.bias", 3 * c, scale=0.05)
        put(f"{prefix}.proj_out.weight", c, c, 1, scale=1.0 / math.sqrt(c))
        put(f"{prefix}.proj_out.bias", c, scale=0.05)

    mc, d = arch.model_channels, arch.token_dim
    inner = arch.heads * arch.dim_head
    linear("time_embed.0", mc, 4 * mc)
    linear("time_embed.2", 4 * mc, 4 * mc)
    p = "task_attnpool.0"
    put(f"{p}.pos_emb.weight", arch.max_seq_len, d)
    put(f"{p}.latents", arch.num_latents, d, scale=1.0)
    put(f"{p}.to_latents_from_mean_pooled_seq.0.g", d, scale=0.1, center=1.0)
    linear(f"{p}.to_latents_from_mean_pooled_seq.1", d, d * arch.num_mean_latents)
    for i in range(arch.depth):
        norm(f"{p}.layers.{i}.0.norm", d)
        norm(f"{p}.layers.{i}.0.norm_latents", d)
        linear(f"{p}.layers.{i}.0.to_q", d, inner, bias=False)
        linear(f"{p}.layers.{i}.0.to_kv", d, 2 * inner, bias=False)
        put(f"{p}.layers.{i}.0.q_scale", arch.dim_head, scale=0.1, center=1.0)
        put(f"{p}.layers.{i}.0.k_scale", arch.dim_head, scale=0.1, center=1.0)
        linear(f"{p}.layers.{i}.0.to_out.0", inner, d, bias=False)
        norm(f"{p}.layers.{i}.0.to_out.1", d)
        put(f"{p}.layers.{i}.1.0.g", d, scale=0.1, center=1.0)
        linear(f"{p}.layers.{i}.1.1", d, d * arch.ff_mult, bias=False)
        put(f"{p}.layers.{i}.1.3.g", d * arch.ff_mult, scale=0.1, center=1.0)
        linear(f"{p}.layers.{i}.1.4", d * arch.ff_mult, d, bias=False)
    linear("task_attnpool.1", d, 4 * mc)
    inputs, outputs, _ = _layout(arch)
    for i, block in enumerate(inputs):
        if block[0] == "conv":
            conv(f"input_blocks.{i}.0", block[1], block[2])
        elif block[0] == "down":
            conv(f"input_blocks.{i}.0.op", block[1], block[1])
        else:
            res(f"input_blocks.{i}.0", block[1], block[2])
            if block[3]:
                attention(f"input_blocks.{i}.1", block[2])
    ch = inputs[-1][2] if inputs[-1][0] == "res" else inputs[-1][1]
    res("middle_block.0", ch, ch)
    attention("middle_block.1", ch)
    res("middle_block.2", ch, ch)
    for i, (_, cin, cout, attn, up) in enumerate(outputs):
        res(f"output_blocks.{i}.0", cin, cout)
        if attn:
            attention(f"output_blocks.{i}.1", cout)
        if up:
            conv(f"output_blocks.{i}.{2 if attn else 1}.conv", cout, cout)
    norm("out.0", outputs[-1][2])
    conv("out.2", outputs[-1][2], arch.out_channels)
    return state


def _conv(state: dict, prefix: str, x: Tensor, stride: int = 1) -> Tensor:
    """AVDC's Conv3d: a Conv2d on every frame, then (k > 1) a Conv1d over time, zero-padded on both sides."""
    b = x.shape[0]
    weight = state[f"{prefix}.spatial_conv.weight"]
    y = F.conv2d(rearrange(x, "b c f h w -> (b f) c h w"), weight, state[f"{prefix}.spatial_conv.bias"],
                 stride=stride, padding=weight.shape[-1] // 2)
    y = rearrange(y, "(b f) c h w -> b c f h w", b=b)
    if f"{prefix}.temporal_conv.weight" not in state:
        return y
    h, w = y.shape[-2:]
    z = F.pad(rearrange(y, "b c f h w -> (b h w) c f"), (1, 1))
    z = F.conv1d(z, state[f"{prefix}.temporal_conv.weight"], state[f"{prefix}.temporal_conv.bias"])
    return rearrange(z, "(b h w) c f -> b c f h w", h=h, w=w)


def _group_norm(state: dict, prefix: str, x: Tensor) -> Tensor:
    return F.group_norm(x, GROUPS, state[f"{prefix}.weight"], state[f"{prefix}.bias"], eps=1e-5)


def _res(state: dict, prefix: str, x: Tensor, emb: Tensor) -> Tensor:
    h = _conv(state, f"{prefix}.in_layers.2", F.silu(_group_norm(state, f"{prefix}.in_layers.0", x)))
    h = h + F.linear(F.silu(emb), state[f"{prefix}.emb_layers.1.weight"],
                     state[f"{prefix}.emb_layers.1.bias"])[:, :, None, None, None]
    h = _conv(state, f"{prefix}.out_layers.3", F.silu(_group_norm(state, f"{prefix}.out_layers.0", h)))
    has_skip_conv = f"{prefix}.skip_connection.spatial_conv.weight" in state
    skip = _conv(state, f"{prefix}.skip_connection", x) if has_skip_conv else x
    return skip + h


def _attention(state: dict, prefix: str, x: Tensor) -> Tensor:
    """AVDC's AttentionBlock: frames into the batch, GroupNorm, 1x1 conv to qkv, QKVAttentionLegacy, 1x1 conv."""
    b, c, f, hh, ww = x.shape
    flat = rearrange(x, "b c f x y -> (b f) c (x y)")
    qkv = F.conv1d(_group_norm(state, f"{prefix}.norm", flat), state[f"{prefix}.qkv.weight"],
                   state[f"{prefix}.qkv.bias"])
    heads = c // HEAD_CHANNELS
    n, width, length = qkv.shape
    ch = width // (3 * heads)
    q, k, v = qkv.reshape(n * heads, 3 * ch, length).split(ch, dim=1)
    scale = 1 / math.sqrt(math.sqrt(ch))
    weight = torch.softmax(torch.einsum("bct,bcs->bts", q * scale, k * scale), dim=-1)
    a = torch.einsum("bts,bcs->bct", weight, v).reshape(n, -1, length)
    h = F.conv1d(a, state[f"{prefix}.proj_out.weight"], state[f"{prefix}.proj_out.bias"])
    return rearrange(flat + h, "(b f) c (x y) -> b c f x y", b=b, f=f, x=hh, y=ww)


def _bias_free_layer_norm(x: Tensor, gain: Tensor) -> Tensor:
    """imagen-pytorch's LayerNorm: (x - mean) / sqrt(var + 1e-5) * g."""
    var = x.var(dim=-1, unbiased=False, keepdim=True)
    return (x - x.mean(dim=-1, keepdim=True)) * (var + 1e-5).rsqrt() * gain


def _perceiver(state: dict, arch: Arch, tokens: Tensor) -> Tensor:
    """imagen-pytorch's PerceiverResampler (no mask), as AVDC's `task_attnpool.0`."""
    p = "task_attnpool.0"
    b, n, d = tokens.shape
    x = tokens + state[f"{p}.pos_emb.weight"][:n]
    pool = f"{p}.to_latents_from_mean_pooled_seq"
    mean_latents = F.linear(_bias_free_layer_norm(tokens.mean(dim=1), state[f"{pool}.0.g"]), state[f"{pool}.1.weight"],
                            state[f"{pool}.1.bias"])
    latents = torch.cat([mean_latents.reshape(b, arch.num_mean_latents, d), state[f"{p}.latents"].expand(b, -1, -1)], 1)
    for i in range(arch.depth):
        a = f"{p}.layers.{i}.0"
        xn = F.layer_norm(x, (d,), state[f"{a}.norm.weight"], state[f"{a}.norm.bias"])
        ln = F.layer_norm(latents, (d,), state[f"{a}.norm_latents.weight"], state[f"{a}.norm_latents.bias"])
        q = F.linear(ln, state[f"{a}.to_q.weight"])
        k, v = F.linear(torch.cat([xn, ln], dim=1), state[f"{a}.to_kv.weight"]).chunk(2, dim=-1)
        q, k, v = (rearrange(t, "b n (h d) -> b h n d", h=arch.heads) for t in (q, k, v))
        q = F.normalize(q, dim=-1) * state[f"{a}.q_scale"]
        k = F.normalize(k, dim=-1) * state[f"{a}.k_scale"]
        attn = (torch.einsum("bhid,bhjd->bhij", q, k) * 8).softmax(dim=-1)
        out = rearrange(torch.einsum("bhij,bhjd->bhid", attn, v), "b h n d -> b n (h d)")
        out = F.layer_norm(F.linear(out, state[f"{a}.to_out.0.weight"]), (d,), state[f"{a}.to_out.1.weight"],
                           state[f"{a}.to_out.1.bias"])
        latents = latents + out
        f = f"{p}.layers.{i}.1"
        hidden = F.gelu(F.linear(_bias_free_layer_norm(latents, state[f"{f}.0.g"]), state[f"{f}.1.weight"]))
        latents = latents + F.linear(_bias_free_layer_norm(hidden, state[f"{f}.3.g"]), state[f"{f}.4.weight"])
    return latents


def reference_forward(state: dict, arch: Arch, x: Tensor, t: Tensor, cond_frame: Tensor, tokens: Tensor) -> Tensor:
    """UnetMW.forward: x (B, C, F, H, W) noisy frames, cond_frame (B, 3, H, W) in [0, 1] tiled over the F frames and
    concatenated on channels, t (B,) integer steps, tokens (B, L, token_dim) -> (B, out_channels, F, H, W)."""
    mc = arch.model_channels
    half = mc // 2
    freqs = torch.exp(-math.log(10000) * torch.arange(half, dtype=torch.float32) / half)
    args = t.float()[:, None] * freqs[None]
    temb = torch.cat([torch.cos(args), torch.sin(args)], dim=-1)
    emb = F.linear(F.silu(F.linear(temb, state["time_embed.0.weight"], state["time_embed.0.bias"])),
                   state["time_embed.2.weight"], state["time_embed.2.bias"])
    emb = emb + F.linear(_perceiver(state, arch, tokens), state["task_attnpool.1.weight"],
                         state["task_attnpool.1.bias"]).mean(dim=1)
    h = torch.cat([x, cond_frame[:, :, None].expand(-1, -1, x.shape[2], -1, -1)], dim=1)
    inputs, outputs, _ = _layout(arch)
    skips = []
    for i, block in enumerate(inputs):
        if block[0] == "conv":
            h = _conv(state, f"input_blocks.{i}.0", h)
        elif block[0] == "down":
            h = _conv(state, f"input_blocks.{i}.0.op", h, stride=2)
        else:
            h = _res(state, f"input_blocks.{i}.0", h, emb)
            if block[3]:
                h = _attention(state, f"input_blocks.{i}.1", h)
        skips.append(h)
    h = _res(state, "middle_block.2", _attention(state, "middle_block.1", _res(state, "middle_block.0", h, emb)), emb)
    for i, (_, _, _, attn, up) in enumerate(outputs):
        h = _res(state, f"output_blocks.{i}.0", torch.cat([h, skips.pop()], dim=1), emb)
        if attn:
            h = _attention(state, f"output_blocks.{i}.1", h)
        if up:
            h = F.interpolate(h, (h.shape[2], h.shape[3] * 2, h.shape[4] * 2), mode="nearest")
            h = _conv(state, f"output_blocks.{i}.{2 if attn else 1}.conv", h)
    return _conv(state, "out.2", F.silu(_group_norm(state, "out.0", h)))
