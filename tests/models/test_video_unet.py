"""Video U-Net: shapes for T in {1, 7, 15}, identity temporal init, conditioning and its dropout, configs."""

import pytest
import torch
from model_weights import randomize_weights

from lerobot_videoglue.models.video_unet import (
    FactorizedConv3d,
    SpatialAttention,
    TemporalAttention,
    VideoUNet,
    VideoUNetConfig,
    count_parameters,
)


def _inputs(b: int, t: int, size: int = 16, cond_dim: int = 32, length: int = 5) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(1)
    return {
        "x": torch.randn(b, 3, t, size, size, generator=g),
        "t": torch.randint(0, 100, (b,), generator=g),
        "cond_frame": torch.rand(b, 3, size, size, generator=g) * 2 - 1,
        "text": torch.randn(b, length, cond_dim, generator=g),
        "text_mask": torch.ones(b, length, dtype=torch.bool),
    }


@pytest.mark.parametrize("frames", [1, 7, 15])
def test_output_has_the_shape_of_the_noisy_input(frames: int) -> None:
    model = VideoUNet(VideoUNetConfig.tiny(num_frames=frames)).eval()
    inputs = _inputs(2, frames, size=8)
    with torch.no_grad():
        out = model(**inputs)
    assert out.shape == inputs["x"].shape


@pytest.mark.parametrize("frames", [2, 7])
def test_image_mode_builds_no_temporal_layers(frames: int) -> None:
    image = VideoUNet(VideoUNetConfig.tiny(num_frames=1))
    video = VideoUNet(VideoUNetConfig.tiny(num_frames=frames))
    assert not any("temporal" in name for name, _ in image.named_parameters())
    assert any("temporal" in name for name, _ in video.named_parameters())
    with pytest.raises(ValueError, match="num_frames=1"):
        image(**_inputs(1, 3))


def test_temporal_conv_starts_as_identity_and_mixes_frames_once_changed() -> None:
    torch.manual_seed(0)
    conv = FactorizedConv3d(4, 6)
    x = torch.randn(2, 4, 5, 8, 8)
    spatial_only = conv.spatial(x)
    assert torch.allclose(conv(x), spatial_only, atol=1e-6)
    with torch.no_grad():
        conv.temporal.weight.add_(0.1)
    changed = conv(x)
    assert not torch.allclose(changed, spatial_only, atol=1e-3)
    frame_alone = conv(x[:, :, 2:3])
    assert torch.allclose(frame_alone, conv.spatial(x[:, :, 2:3]), atol=1e-6)


@pytest.mark.parametrize("frames", [1, 3])
def test_unet_output_depends_on_the_current_frame(frames: int) -> None:
    """Every output frame of a row reads that row's current frame (tiled over time), and no other row's."""
    model = randomize_weights(VideoUNet(VideoUNetConfig.tiny(num_frames=frames)).eval())
    inputs = _inputs(2, frames, size=8)
    other = inputs["cond_frame"].clone()
    other[1] = torch.rand_like(other[1]) * 2 - 1
    with torch.no_grad():
        out, changed = model(**inputs), model(**dict(inputs, cond_frame=other))
    assert torch.allclose(changed[0], out[0], atol=1e-6)
    for t in range(frames):
        assert not torch.allclose(changed[1, :, t], out[1, :, t], atol=1e-3)


def test_text_changes_the_output_and_drop_cond_removes_it() -> None:
    model = VideoUNet(VideoUNetConfig.tiny(num_frames=2)).eval()
    randomize_weights(model)
    inputs = _inputs(2, 2, size=8)
    other_text = dict(inputs, text=torch.randn_like(inputs["text"]))
    dropped = torch.ones(2, dtype=torch.bool)
    with torch.no_grad():
        assert not torch.allclose(model(**inputs), model(**other_text), atol=1e-4)
        assert torch.allclose(model(**inputs, drop_cond=dropped), model(**other_text, drop_cond=dropped), atol=1e-6)


def test_training_mode_drops_the_condition_with_its_probability() -> None:
    model = VideoUNet(VideoUNetConfig.tiny(num_frames=1, text_pooling="vector", cond_drop_prob=0.5))
    randomize_weights(model)
    b = 64
    inputs = _inputs(b, 1, size=8)
    inputs["text"] = inputs["text"][:, 0]
    del inputs["text_mask"]
    torch.manual_seed(0)
    with torch.no_grad():
        trained = model.train()(**inputs)
        cond = model.eval()(**inputs)
        uncond = model(**inputs, drop_cond=torch.ones(b, dtype=torch.bool))
    is_uncond = (trained - uncond).flatten(1).abs().amax(dim=1) < 1e-5
    is_cond = (trained - cond).flatten(1).abs().amax(dim=1) < 1e-5
    assert torch.all(is_uncond ^ is_cond)
    assert 16 <= int(is_uncond.sum()) <= 48


def test_encoded_condition_gives_the_text_path_and_is_dropped_like_it() -> None:
    model = VideoUNet(VideoUNetConfig.tiny(num_frames=2)).eval()
    randomize_weights(model)
    inputs = _inputs(3, 2, size=8)
    encoded = model.encode_condition(inputs)
    assert "text" not in encoded and "text_mask" not in encoded and encoded["cond_emb"].shape == (3, 64)
    drop = torch.tensor([False, True, False])
    with torch.no_grad():
        assert torch.allclose(model(**encoded), model(**inputs), atol=1e-6)
        assert torch.allclose(model(**encoded, drop_cond=drop), model(**inputs, drop_cond=drop), atol=1e-6)
        unconditional = model(**dict(encoded, cond_emb=torch.randn(3, 64)), drop_cond=torch.ones(3, dtype=torch.bool))
        assert torch.allclose(unconditional[1], model(**encoded, drop_cond=drop)[1], atol=1e-6)
    with pytest.raises(ValueError, match="^text_pooling='perceiver' needs exactly one of `text` or `cond_emb`; pass "
                                         "drop_cond to go unconditional$"):
        model(**inputs, cond_emb=encoded["cond_emb"])
    with pytest.raises(ValueError, match="cond_emb must be"):
        model(**dict(encoded, cond_emb=torch.randn(3, 32)))


def test_gradient_checkpointing_gives_the_same_gradients() -> None:
    grads = []
    for checkpointing in (False, True):
        torch.manual_seed(0)
        model = VideoUNet(VideoUNetConfig.tiny(num_frames=2, cond_drop_prob=0.0, gradient_checkpointing=checkpointing))
        randomize_weights(model)
        model.train()
        model(**_inputs(2, 2, size=8)).square().mean().backward()
        grads.append(torch.cat([p.grad.flatten() for p in model.parameters()]))
    assert torch.allclose(grads[0], grads[1], atol=1e-6)


def test_forward_and_backward_under_bf16_autocast_on_cpu_match_fp32() -> None:
    torch.manual_seed(0)  # the same weights whatever ran before: bf16's error on small gradients varies with them
    model = VideoUNet(VideoUNetConfig.tiny(num_frames=2)).eval()  # no random condition dropout between the two
    randomize_weights(model)
    reference = model(**_inputs(2, 2, size=8))
    reference.square().mean().backward()
    expected = {name: p.grad.clone() for name, p in model.named_parameters()}
    model.zero_grad()
    with torch.autocast("cpu", dtype=torch.bfloat16):
        out = model(**_inputs(2, 2, size=8))
    assert out.shape == (2, 3, 2, 8, 8) and out.dtype == torch.bfloat16
    assert (out.float() - reference).norm() / reference.norm() < 0.05  # wrong-but-finite bf16 paths are far off
    out.float().square().mean().backward()
    for name, p in model.named_parameters():  # every weight, the temporal kernels included, as in fp32
        assert torch.isfinite(p.grad).all(), name
        assert (p.grad - expected[name]).norm() <= 0.1 * expected[name].norm() + 1e-6, name


def test_bf16_weights_run_in_bf16_close_to_fp32() -> None:
    model = VideoUNet(VideoUNetConfig.tiny(num_frames=2)).eval()
    randomize_weights(model)
    inputs = _inputs(2, 2, size=8)
    half = {k: v.bfloat16() if v.is_floating_point() else v for k, v in inputs.items()}
    with torch.no_grad():
        reference = model(**inputs)
        out = model.to(torch.bfloat16)(**half)
    assert out.dtype == torch.bfloat16
    assert (out.float() - reference).norm() / reference.norm() < 0.05


def test_tiny_and_avdc_metaworld_configs_are_constructible() -> None:
    tiny = VideoUNet(VideoUNetConfig.tiny(num_frames=7))
    assert count_parameters(tiny) < 1_000_000
    with torch.device("meta"):
        avdc = VideoUNet(VideoUNetConfig.avdc_metaworld(cond_dim=512))
    # AVDC's UnetMW with CLIP-B/32 text is about 201 M parameters (reference analytic estimate).
    assert 190e6 < count_parameters(avdc) < 212e6
    assert [len(block) for block in avdc.output_blocks][-1] == 1


def test_bad_inputs_and_configs_name_the_field() -> None:
    model = VideoUNet(VideoUNetConfig.tiny(num_frames=3))
    inputs = _inputs(1, 3)
    with pytest.raises(ValueError, match="cond_dim=32"):
        model(**dict(inputs, text=torch.randn(1, 5, 8)))
    with pytest.raises(ValueError, match="divisible"):
        model(**_inputs(1, 3, size=18))
    with pytest.raises(ValueError, match="cond_frame"):
        model(**dict(inputs, cond_frame=torch.rand(1, 3, 8, 8)))
    with pytest.raises(ValueError, match="norm_groups"):
        VideoUNetConfig.tiny(norm_groups=5)
    with pytest.raises(ValueError, match="attention_resolutions"):
        VideoUNetConfig.tiny(attention_resolutions=(3,))


def test_optional_temporal_attention_starts_as_identity_and_mixes_frames_once_changed() -> None:
    model = VideoUNet(VideoUNetConfig.tiny(num_frames=3, temporal_attention=True)).eval()
    layers = [m for m in model.modules() if isinstance(m, TemporalAttention)]
    assert layers and not any(
        isinstance(m, TemporalAttention) for m in VideoUNet(VideoUNetConfig.tiny(num_frames=3)).modules()
    )
    layer = layers[0]
    x = torch.randn(2, layer.norm.num_channels, 3, 4, 4)
    assert torch.equal(layer(x), x)
    with torch.no_grad():
        torch.nn.init.normal_(layer.proj.weight, std=0.1)
        out = layer(x)
        later = x.clone()
        later[:, :, 2] += 1.0
        assert not torch.allclose(layer(later)[:, :, 0], out[:, :, 0], atol=1e-4)
    assert model(**_inputs(1, 3, size=8)).shape == (1, 3, 3, 8, 8)


@pytest.mark.parametrize("norm", ["frame", "joint"])
def test_per_frame_attention_norm_ignores_the_other_frames_statistics(norm: str) -> None:
    torch.manual_seed(0)
    layer = SpatialAttention(32, heads=2, groups=8, per_frame_norm=norm == "frame").eval()
    randomize_weights(layer)
    x = torch.randn(2, 32, 3, 4, 4)
    shifted = x.clone()
    shifted[:, :, 1:] = shifted[:, :, 1:] * 5.0 + 3.0  # other frames: new mean and scale
    with torch.no_grad():
        same = torch.allclose(layer(shifted)[:, :, 0], layer(x)[:, :, 0], atol=1e-5)
        # Frame 0 attended on its own: the attention of a one-frame clip.
        alone = torch.allclose(layer(x[:, :, :1])[:, :, 0], layer(x)[:, :, 0], atol=1e-5)
    assert same == alone == (norm == "frame")


def test_avdc_preset_normalises_attention_per_frame() -> None:
    assert VideoUNetConfig.avdc_metaworld().attention_norm == "frame"
    assert VideoUNetConfig().attention_norm == "joint"
    with pytest.raises(ValueError, match="attention_norm"):
        VideoUNetConfig(attention_norm="time")


def test_legacy_qkv_order_splits_q_k_v_inside_each_head() -> None:
    torch.manual_seed(0)
    channels, heads, length = 8, 2, 5
    layer = SpatialAttention(channels, heads=heads, groups=1, qkv_order="legacy")
    randomize_weights(layer)
    tokens = torch.randn(3, length, channels)
    # guided-diffusion's QKVAttentionLegacy: the 3C channels are (heads, [q, k, v], head_dim).
    qkv = layer.qkv(tokens).reshape(3, length, heads, 3, channels // heads)
    q, k, v = (qkv[:, :, :, i].transpose(1, 2) for i in range(3))  # (N, heads, L, d)
    weights = torch.softmax(q @ k.transpose(-1, -2) / (channels // heads) ** 0.5, dim=-1)
    expected = layer.proj((weights @ v).transpose(1, 2).reshape(3, length, channels))
    with torch.no_grad():
        assert torch.allclose(layer.attend(tokens), expected, atol=1e-5)
        default_order = SpatialAttention(channels, heads=heads, groups=1)
        default_order.load_state_dict(layer.state_dict())
        assert not torch.allclose(default_order.attend(tokens), expected, atol=1e-3)


def test_zero_text_unconditional_branch_is_the_pooling_of_zeroed_text() -> None:
    model = VideoUNet(VideoUNetConfig.tiny(num_frames=2, uncond_embedding="zero_text")).eval()
    randomize_weights(model)
    inputs = _inputs(2, 2, size=8)
    zeroed = dict(inputs, text=torch.zeros_like(inputs["text"]))
    drop = torch.tensor([True, False])
    with torch.no_grad():
        dropped = model(**inputs, drop_cond=drop)
        assert torch.allclose(dropped[0], model(**zeroed)[0], atol=1e-6)
        assert torch.allclose(dropped[1], model(**inputs)[1], atol=1e-6)
        encoded = model.encode_condition(inputs)
        assert torch.allclose(model(**encoded, drop_cond=drop), dropped, atol=1e-6)
        # The other convention adds nothing for a dropped row, which differs from pooling zeroed text.
        plain = VideoUNet(VideoUNetConfig.tiny(num_frames=2)).eval()
        plain.load_state_dict(model.state_dict())
        assert not torch.allclose(plain(**inputs, drop_cond=drop)[0], dropped[0], atol=1e-4)
    with pytest.raises(ValueError, match="uncond_emb"):
        model(**{k: v for k, v in encoded.items() if k != "uncond_emb"}, drop_cond=drop)
