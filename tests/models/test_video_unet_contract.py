"""The video U-Net's contract beyond its forward: the timestep features against diffusers, every config and input
check at its boundary with its full message, the paper presets' values, and the text mask reaching the Perceiver."""

import re

import pytest
import torch
from diffusers.models.embeddings import get_timestep_embedding
from model_weights import randomize_weights

from lerobot_videoglue.models.video_unet import VideoUNet, VideoUNetConfig, timestep_embedding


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


def test_paper_presets_hold_the_papers_values():
    avdc = VideoUNetConfig.avdc_metaworld()
    assert (avdc.num_frames, avdc.cond_dim, avdc.channel_mult) == (7, 384, (1, 2, 3, 4, 5))
    tiny = VideoUNetConfig.tiny()
    assert (tiny.num_frames, tiny.cond_dim, tiny.channel_mult, tiny.num_res_blocks) == (1, 32, (1, 2, 2), 1)
    assert (tiny.perceiver_dim, tiny.perceiver_latents, tiny.perceiver_heads, tiny.perceiver_dim_head,
            tiny.perceiver_max_seq_len) == (32, 8, 2, 16, 64)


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
    with pytest.raises(ValueError, match=re.escape("uncond_embedding='zero_text' with `cond_emb` needs `uncond_emb` "
                                                   "(see encode_condition)")):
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
