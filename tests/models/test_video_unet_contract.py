"""The video U-Net's contract beyond its forward: the timestep features against diffusers, every config and input
check at its boundary with its full message, the paper presets' values, and the text mask reaching the Perceiver;
the building blocks against independent references (F.conv2d / F.conv1d for the factorized conv,
torch.nn.MultiheadAttention with copied weights and diffusers' sinusoidal positions for the attention layers)."""

import re

import pytest
import torch
import torch.nn.functional as F
from diffusers.models.embeddings import get_timestep_embedding
from model_weights import randomize_weights

from lerobot_videoglue.models.video_unet import (
    FactorizedConv3d,
    SpatialAttention,
    TemporalAttention,
    VideoUNet,
    VideoUNetConfig,
    timestep_embedding,
    zero_init,
)


@pytest.mark.parametrize("dim", [8, 32, 9])
def test_timestep_features_match_diffusers(dim):
    t = torch.tensor([0, 1, 17, 99, 999])
    reference = get_timestep_embedding(t, dim - dim % 2, flip_sin_to_cos=True, downscale_freq_shift=0,
                                       max_period=10000)
    ours = timestep_embedding(t, dim)
    assert ours.shape == (5, dim)
    assert torch.allclose(ours[:, : dim - dim % 2], reference, atol=1e-5)
    assert (ours[:, dim - dim % 2 :] == 0).all()  # an odd width is padded with a zero column


def _tiny(**overrides: object) -> VideoUNetConfig:
    return VideoUNetConfig.tiny(**overrides)


@pytest.mark.parametrize(("overrides", "message"), [
    ({"num_frames": 0}, "num_frames must be >= 1, got 0"),
    ({"channel_mult": ()}, "channel_mult must be a non-empty tuple of positive ints, got ()"),
    ({"channel_mult": (1, 0)}, "channel_mult must be a non-empty tuple of positive ints, got (1, 0)"),
    ({"num_res_blocks": 0}, "num_res_blocks must be >= 1, got 0"),
    ({"attention_resolutions": (8,)},
     "attention_resolutions holds downsample factors, powers of 2 in [1, 4] for 3 levels; got 8"),
    ({"attention_resolutions": (0,)},
     "attention_resolutions holds downsample factors, powers of 2 in [1, 4] for 3 levels; got 0"),
    ({"attention_resolutions": (3,)},
     "attention_resolutions holds downsample factors, powers of 2 in [1, 4] for 3 levels; got 3"),
    ({"num_heads": 3}, ("16 channels cannot be split into 3 attention heads; change head_channels (16) or "
                        "num_heads (3)")),
    ({"num_heads": 0}, ("16 channels cannot be split into 0 attention heads; change head_channels (16) or "
                        "num_heads (0)")),
    ({"text_pooling": "mean"}, "text_pooling must be one of ('perceiver', 'vector', 'none'), got 'mean'"),
    ({"perceiver_scale": 0.0}, "perceiver_scale must be > 0, got 0.0"),
    ({"cond_drop_prob": 1.0}, "cond_drop_prob must be in [0, 1), got 1.0"),
    ({"cond_drop_prob": -0.1}, "cond_drop_prob must be in [0, 1), got -0.1"),
    ({"dropout": 1.0}, "dropout must be in [0, 1), got 1.0"),
])
def test_config_names_the_bad_field(overrides, message):
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        _tiny(**overrides)


def test_config_accepts_its_boundaries():
    config = _tiny(attention_resolutions=(1, 2, 4), perceiver_scale=0.5, cond_drop_prob=0.0, dropout=0.0,
                   num_heads=2)
    assert config.heads_for(32) == 2 and _tiny().heads_for(48) == 3  # 48 channels // head_channels 16
    assert _tiny().heads_for(40) == 2  # rounded down: whole heads of at least head_channels


def test_paper_presets_hold_the_papers_values():
    avdc = VideoUNetConfig.avdc_metaworld()
    assert (avdc.num_frames, avdc.cond_dim, avdc.channel_mult) == (7, 384, (1, 2, 3, 4, 5))
    tiny = VideoUNetConfig.tiny()
    assert (tiny.num_frames, tiny.cond_dim, tiny.channel_mult, tiny.num_res_blocks) == (1, 32, (1, 2, 2), 1)
    assert (tiny.perceiver_dim, tiny.perceiver_latents, tiny.perceiver_mean_latents, tiny.perceiver_heads,
            tiny.perceiver_dim_head, tiny.perceiver_max_seq_len) == (32, 8, 2, 2, 16, 64)


def _inputs(b: int = 2, t: int = 2, size: int = 8) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(0)
    return {"x": torch.randn(b, 3, t, size, size, generator=g), "t": torch.tensor([3, 40][:b]),
            "cond_frame": torch.rand(b, 3, size, size, generator=g), "text": torch.randn(b, 5, 32, generator=g)}


@pytest.mark.parametrize(("change", "message"), [
    ({"x": torch.zeros(2, 3, 2, 8)}, "x must be (B, in_channels=3, T, H, W), got (2, 3, 2, 8)"),
    ({"x": torch.zeros(2, 4, 2, 8, 8)}, "x must be (B, in_channels=3, T, H, W), got (2, 4, 2, 8, 8)"),
    ({"x": torch.zeros(2, 3, 2, 8, 6)}, "frame size 8x6 must be divisible by 2 ** (len(channel_mult) - 1) = 4"),
    ({"x": torch.zeros(2, 3, 2, 6, 8)}, "frame size 6x8 must be divisible by 2 ** (len(channel_mult) - 1) = 4"),
    ({"t": torch.zeros(3, dtype=torch.long)}, "t must be (B,) = (2,), got (3,)"),
])
def test_forward_names_bad_inputs(change, message):
    model = VideoUNet(_tiny(num_frames=2)).eval()
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        model(**{**_inputs(), **change})


def test_an_image_model_refuses_two_frames_and_accepts_one():
    model = VideoUNet(_tiny()).eval()
    with pytest.raises(ValueError, match=r"^x has T=2 frames but the model was built with num_frames=1"):
        model(**_inputs())
    assert model(**_inputs(t=1)).shape == (2, 3, 1, 8, 8)


def test_unconditional_model_refuses_any_condition():
    model = VideoUNet(_tiny(num_frames=2, text_pooling="none")).eval()
    inputs = _inputs()
    message = "^text_pooling='none' builds an unconditional model; got `text` or `cond_emb`$"
    with pytest.raises(ValueError, match=message):
        model(**inputs)
    with pytest.raises(ValueError, match=message):
        model(**{k: v for k, v in inputs.items() if k != "text"}, cond_emb=torch.zeros(2, 64))
    assert model(**{k: v for k, v in inputs.items() if k != "text"}).shape == (2, 3, 2, 8, 8)


def test_vector_pooling_names_a_token_sequence():
    model = VideoUNet(_tiny(num_frames=2, text_pooling="vector")).eval()
    with pytest.raises(ValueError, match=re.escape("text_pooling='vector' expects one text vector (B, cond_dim=32), "
                                                   "got (2, 5, 32)")):
        model(**_inputs())
    with pytest.raises(ValueError, match=re.escape("got (2, 31)")):
        model(**{**_inputs(), "text": torch.zeros(2, 31)})


def test_zero_text_branch_needs_its_embedding_with_cond_emb():
    model = VideoUNet(_tiny(num_frames=2, uncond_embedding="zero_text")).eval()
    inputs = _inputs()
    kwargs = model.encode_condition({"text": inputs.pop("text")})
    drop = torch.tensor([True, False])
    with pytest.raises(ValueError, match="^" + re.escape("uncond_embedding='zero_text' with `cond_emb` needs "
                                                         "`uncond_emb` (see encode_condition)") + "$"):
        model(**inputs, cond_emb=kwargs["cond_emb"], drop_cond=drop)
    with pytest.raises(ValueError, match=re.escape("uncond_emb must be (2, 64), got (2, 63)")):
        model(**inputs, cond_emb=kwargs["cond_emb"], uncond_emb=torch.zeros(2, 63), drop_cond=drop)


def test_the_text_mask_reaches_the_perceiver_and_its_zero_text_branch():
    """Masked-out tokens must not change the output (masked Perceiver), in the conditional and the dropped rows."""
    model = randomize_weights(VideoUNet(_tiny(num_frames=2, uncond_embedding="zero_text")).eval())
    inputs = _inputs()
    mask = torch.tensor([[True, True, True, False, False]] * 2)
    noisy = inputs["text"].clone()
    noisy[:, 3:] += 5.0
    with torch.no_grad():
        for drop in (torch.tensor([False, False]), torch.tensor([True, False])):
            clean = model(**inputs, text_mask=mask, drop_cond=drop)
            assert torch.allclose(model(**{**inputs, "text": noisy}, text_mask=mask, drop_cond=drop), clean, atol=1e-5)
            assert not torch.allclose(model(**{**inputs, "text": noisy}, drop_cond=drop)[1], clean[1], atol=1e-3)
        conditional = model.encode_condition({"text": noisy, "text_mask": mask})
        assert torch.allclose(conditional["cond_emb"], model.encode_condition({"text": inputs["text"],
                                                                                "text_mask": mask})["cond_emb"],
                              atol=1e-5)


def test_a_dropped_row_is_the_row_run_on_zeroed_text_with_its_mask():
    model = randomize_weights(VideoUNet(_tiny(num_frames=2, uncond_embedding="zero_text")).eval(), seed=3)
    inputs = _inputs()
    mask = torch.tensor([[True, True, False, False, False], [True, True, True, True, False]])
    zeros = {**inputs, "text": torch.zeros_like(inputs["text"])}
    with torch.no_grad():
        dropped = model(**inputs, text_mask=mask, drop_cond=torch.ones(2, dtype=torch.bool))
        assert torch.allclose(dropped, model(**zeros, text_mask=mask), atol=1e-5)
        assert not torch.allclose(dropped, model(**zeros), atol=1e-4)  # the mask matters for zeroed text too
        kwargs = model.encode_condition({"text": inputs["text"], "text_mask": mask})
        assert torch.allclose(model(**{k: v for k, v in inputs.items() if k != "text"}, **kwargs,
                                    drop_cond=torch.ones(2, dtype=torch.bool)), dropped, atol=1e-5)


def test_zero_init_zeroes_only_the_spatial_kernel_which_still_learns():
    conv = zero_init(FactorizedConv3d(2, 3))
    assert all((p == 0).all() for p in conv.spatial.parameters())
    identity = torch.nn.init.dirac_(torch.empty(3, 3, 3, 1, 1))
    assert torch.equal(conv.temporal.weight, identity) and (conv.temporal.bias == 0).all()
    x = torch.randn(1, 2, 3, 4, 4, generator=torch.Generator().manual_seed(0))
    (conv(x) * torch.arange(3.0).view(1, 3, 1, 1, 1)).sum().backward()
    assert conv.spatial.weight.grad.abs().sum() > 0  # through the identity temporal kernel (a zero one blocks it)


@pytest.mark.parametrize(("kernel", "stride", "frames"), [(1, 1, 3), (2, 1, 3), (3, 1, 3), (3, 2, 3), (5, 1, 3),
                                                         (3, 1, 1), (3, 2, 1), (5, 1, 1)])
def test_factorized_conv_is_a_per_frame_conv2d_then_a_per_pixel_conv1d(kernel, stride, frames):
    conv = randomize_weights(FactorizedConv3d(2, 3, kernel_size=kernel, stride=stride), std=0.3)
    assert (conv.temporal is not None) == (kernel > 1)  # a temporal conv for every spatial kernel wider than 1
    x = torch.randn(2, 2, frames, 6, 6, generator=torch.Generator().manual_seed(0))
    weight = conv.spatial.weight[:, :, 0]  # (C_out, C_in, k, k)
    frames_out = [F.conv2d(x[:, :, i], weight, conv.spatial.bias, stride=stride, padding=kernel // 2)
                  for i in range(frames)]
    expected = torch.stack(frames_out, dim=2)  # (B, C_out, T, H', W')
    if conv.temporal is not None and frames > 1:
        b, c, t, h, w = expected.shape
        pixels = expected.permute(0, 3, 4, 1, 2).reshape(b * h * w, c, t)
        mixed = F.conv1d(pixels, conv.temporal.weight[..., 0, 0], conv.temporal.bias, padding=1)
        expected = mixed.reshape(b, h, w, c, t).permute(0, 3, 4, 1, 2)
    with torch.no_grad():
        assert torch.allclose(conv(x), expected, atol=1e-5)


def _group_norm(x: torch.Tensor, norm: torch.nn.GroupNorm, per_frame: bool) -> torch.Tensor:
    """GroupNorm of (B, C, T, H, W) by its formula, over (C/G, T, H, W) or, per frame, over (C/G, H, W)."""
    b, c, t, h, w = x.shape
    groups = x.reshape(b, norm.num_groups, c // norm.num_groups, t, h, w)
    axes = (2, 4, 5) if per_frame else (2, 3, 4, 5)
    centred = groups - groups.mean(dim=axes, keepdim=True)
    normed = centred / torch.sqrt(centred.pow(2).mean(dim=axes, keepdim=True) + norm.eps)
    return normed.reshape(b, c, t, h, w) * norm.weight.view(1, c, 1, 1, 1) + norm.bias.view(1, c, 1, 1, 1)


def _multihead_attention(layer, tokens: torch.Tensor, qkv_order: str) -> torch.Tensor:
    """torch.nn.MultiheadAttention with the layer's weights; 'legacy' rows (heads, [q, k, v], d) are reordered to
    MultiheadAttention's ([q, k, v], heads, d)."""
    c, heads = tokens.shape[-1], layer.heads
    mha = torch.nn.MultiheadAttention(c, heads, batch_first=True)
    weight, bias = layer.qkv.weight, layer.qkv.bias
    if qkv_order == "legacy":
        weight = weight.reshape(heads, 3, c // heads, c).transpose(0, 1).reshape(3 * c, c)
        bias = bias.reshape(heads, 3, c // heads).transpose(0, 1).reshape(3 * c)
    with torch.no_grad():
        mha.in_proj_weight.copy_(weight)
        mha.in_proj_bias.copy_(bias)
        mha.out_proj.weight.copy_(layer.proj.weight)
        mha.out_proj.bias.copy_(layer.proj.bias)
    return mha(tokens, tokens, tokens, need_weights=False)[0]


def _reference_attention_layer(layer, x: torch.Tensor, qkv_order: str, per_frame: bool) -> torch.Tensor:
    """Spatial (over H*W per frame) or temporal (over T per pixel, with diffusers' sinusoidal frame positions)
    residual self-attention of (B, C, T, H, W), through torch.nn.MultiheadAttention."""
    b, c, t, h, w = x.shape
    if isinstance(layer, TemporalAttention):
        normed = _group_norm(x, layer.norm, per_frame=False).permute(0, 3, 4, 2, 1).reshape(b * h * w, t, c)
        normed = normed + get_timestep_embedding(torch.arange(t), c, flip_sin_to_cos=True, downscale_freq_shift=0)
        out = _multihead_attention(layer, normed, qkv_order).reshape(b, h, w, t, c).permute(0, 4, 3, 1, 2)
    else:
        normed = _group_norm(x, layer.norm, per_frame).permute(0, 2, 3, 4, 1).reshape(b * t, h * w, c)
        out = _multihead_attention(layer, normed, qkv_order).reshape(b, t, h, w, c).permute(0, 4, 1, 2, 3)
    return x + out


@pytest.mark.parametrize("qkv_order", ["qkv", "legacy"])
@pytest.mark.parametrize("kind", ["joint", "frame", "temporal"])
def test_attention_layers_match_torch_multihead_attention(kind, qkv_order):
    if kind == "temporal":
        layer = TemporalAttention(16, heads=2, groups=4, qkv_order=qkv_order)
    else:
        layer = SpatialAttention(16, heads=2, groups=4, qkv_order=qkv_order, per_frame_norm=kind == "frame")
    randomize_weights(layer, std=0.3)
    x = torch.randn(2, 16, 3, 2, 3, generator=torch.Generator().manual_seed(0))
    x[:, :, 1:] = x[:, :, 1:] * 3.0 + 1.0  # frames with their own statistics
    with torch.no_grad():
        for frames in (2, 3):
            expected = _reference_attention_layer(layer, x[:, :, :frames], qkv_order, per_frame=kind == "frame")
            assert torch.allclose(layer(x[:, :, :frames]), expected, atol=1e-5)
        if kind == "temporal":
            assert torch.equal(layer(x[:, :, :1]), x[:, :, :1])  # one frame: nothing to attend to


def test_attention_layers_default_to_the_qkv_order_and_joint_norm():
    for layer in (SpatialAttention(16, heads=2, groups=4), TemporalAttention(16, heads=2, groups=4)):
        randomize_weights(layer, std=0.3)
        x = torch.randn(1, 16, 3, 2, 2, generator=torch.Generator().manual_seed(0))
        x[:, :, 1:] *= 4.0
        with torch.no_grad():
            assert torch.allclose(layer(x), _reference_attention_layer(layer, x, "qkv", per_frame=False), atol=1e-5)


def test_every_attention_layer_of_a_model_uses_its_qkv_order():
    model = VideoUNet(_tiny(num_frames=3, temporal_attention=True, qkv_order="legacy"))
    layers = [m for m in model.modules() if isinstance(m, (SpatialAttention, TemporalAttention))]
    assert {type(m) for m in layers} == {SpatialAttention, TemporalAttention}
    x = torch.randn(1, 32, 3, 2, 2, generator=torch.Generator().manual_seed(0))
    with torch.no_grad():
        for layer in layers:
            randomize_weights(layer, std=0.3)
            expected = _reference_attention_layer(layer, x[:, : layer.norm.num_channels], "legacy", per_frame=False)
            assert torch.allclose(layer(x[:, : layer.norm.num_channels]), expected, atol=1e-5)


def test_temporal_attention_with_bf16_weights_runs_in_bf16():
    layer = randomize_weights(TemporalAttention(16, heads=2, groups=4), std=0.3)
    x = torch.randn(1, 16, 3, 2, 2, generator=torch.Generator().manual_seed(0))
    with torch.no_grad():
        reference = layer(x)
        out = layer.to(torch.bfloat16)(x.bfloat16())
    assert out.dtype == torch.bfloat16
    assert (out.float() - reference).norm() / reference.norm() < 0.02


def test_every_perceiver_field_reaches_the_perceiver():
    config = _tiny(num_frames=2, perceiver_dim=24, perceiver_depth=1, perceiver_latents=3, perceiver_mean_latents=1,
                   perceiver_heads=4, perceiver_dim_head=8, perceiver_max_seq_len=16, perceiver_layout="imagen",
                   perceiver_scale=5.0)
    embedding = VideoUNet(config).cond_embed
    perceiver = embedding.perceiver
    attention = perceiver.layers[0][0]
    assert (len(perceiver.layers), tuple(perceiver.latents.shape), perceiver.num_mean_latents) == (1, (3, 24), 1)
    assert (attention.heads, attention.q_scale.shape[0], attention.scale) == (4, 8, 5.0)
    assert (perceiver.max_seq_len, perceiver.layout, perceiver.proj_in.in_features) == (16, "imagen", 32)
    assert embedding.proj.in_features == 24


def test_encode_condition_without_text_passes_its_arguments_through():
    kwargs = {"cond_frame": torch.zeros(1, 3, 8, 8)}
    assert VideoUNet(_tiny(num_frames=2)).encode_condition(kwargs) is kwargs
    with_text = {"text": torch.zeros(1, 5, 32)}
    assert VideoUNet(_tiny(num_frames=2, text_pooling="none")).encode_condition(with_text) is with_text
