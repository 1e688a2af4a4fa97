"""Perceiver pooling's layout and the masked mean, pinned against closed forms: which linear layers carry a bias
(the attention and feed-forward layers have none; the input projection and the mean-token projection do), the
feed-forward width, the token limit; and the whole forward pass of both layouts against a hand-written
reference (LayerNorm by its formula, cosine-similarity attention with an explicit softmax)."""

import pytest
import torch
from model_weights import randomize_weights
from torch import nn

from lerobot_videoglue.models.perceiver import PerceiverAttention, PerceiverResampler
from lerobot_videoglue.models.text import masked_mean


def test_masked_mean_is_the_mean_of_the_kept_tokens_and_zero_for_none():
    x = torch.tensor([[[1.0, 2.0], [3.0, 4.0], [50.0, 60.0]], [[7.0, 8.0], [9.0, 10.0], [11.0, 12.0]]])
    mask = torch.tensor([[False, True, False], [False, False, False]])
    assert torch.equal(masked_mean(x, mask), torch.tensor([[3.0, 4.0], [0.0, 0.0]]))
    both = torch.tensor([[True, True, False], [True, True, True]])
    assert torch.equal(masked_mean(x, both), torch.tensor([[2.0, 3.0], [9.0, 10.0]]))


@pytest.mark.parametrize("input_dim", [16, 24])
def test_only_the_input_projection_has_a_bias_and_the_feed_forward_is_four_times_wider(input_dim):
    perceiver = PerceiverResampler(input_dim=input_dim, dim=16, depth=1, num_latents=4, heads=2, dim_head=8)
    linears = {name: m for name, m in perceiver.named_modules() if isinstance(m, nn.Linear)}
    with_bias = [name for name, m in linears.items() if m.bias is not None]
    assert with_bias == (["proj_in"] if input_dim != 16 else []) + ["mean_to_latents.1"]
    assert isinstance(perceiver.proj_in, nn.Linear if input_dim != 16 else nn.Identity)
    assert (linears["layers.0.1.1"].out_features, linears["layers.0.1.3"].in_features) == (64, 64)  # ff 16 -> 64


def test_tokens_beyond_the_limit_are_refused_and_the_limit_itself_is_accepted():
    perceiver = PerceiverResampler(input_dim=16, dim=16, depth=1, num_latents=4, heads=2, dim_head=8)
    assert perceiver(torch.randn(1, 512, 16)).shape[0] == 1
    with pytest.raises(ValueError, match="^text has 513 tokens, more than the Perceiver's max_seq_len=512$"):
        perceiver(torch.randn(1, 513, 16))


def _layer_norm(x: torch.Tensor, norm: nn.LayerNorm, bias: bool) -> torch.Tensor:
    """LayerNorm over the last axis by its formula; `bias` says whether the layout gives this norm a bias."""
    centred = x - x.mean(dim=-1, keepdim=True)
    out = centred / torch.sqrt(centred.pow(2).mean(dim=-1, keepdim=True) + norm.eps) * norm.weight
    return out + norm.bias if bias else out


def _reference_attention(attention: PerceiverAttention, tokens, latents, mask, scale: float) -> torch.Tensor:
    """Cosine-similarity attention of the latents to [tokens; latents], written with an explicit softmax."""
    b, n, _ = latents.shape
    heads, d = attention.heads, attention.q_scale.shape[0]
    tokens = _layer_norm(tokens, attention.norm_tokens, bias=True)
    latents = _layer_norm(latents, attention.norm_latents, bias=True)
    both = torch.cat([tokens, latents], dim=1)
    q = (latents @ attention.to_q.weight.T).view(b, n, heads, d).transpose(1, 2)
    kv = both @ attention.to_kv.weight.T
    k = kv[..., : heads * d].view(b, -1, heads, d).transpose(1, 2)
    v = kv[..., heads * d :].view(b, -1, heads, d).transpose(1, 2)
    q = q / q.norm(dim=-1, keepdim=True) * attention.q_scale
    k = k / k.norm(dim=-1, keepdim=True) * attention.k_scale
    logits = scale * q @ k.transpose(-1, -2)
    if mask is not None:
        keep = torch.cat([mask, torch.ones(b, n, dtype=torch.bool)], dim=1)
        logits = logits.masked_fill(~keep[:, None, None, :], float("-inf"))
    out = (torch.softmax(logits, dim=-1) @ v).transpose(1, 2).reshape(b, n, heads * d)
    return _layer_norm(out @ attention.to_out[0].weight.T, attention.to_out[1], bias=True)


def _gelu(x: torch.Tensor) -> torch.Tensor:
    return 0.5 * x * (1 + torch.erf(x / 2**0.5))


def _reference_perceiver(perceiver: PerceiverResampler, tokens, mask, scale: float) -> torch.Tensor:
    """The Perceiver's forward pass from its docstring, for either layout, with the module's weights."""
    imagen = perceiver.layout == "imagen"
    b, length, _ = tokens.shape
    proj = perceiver.proj_in
    projected = tokens @ proj.weight.T + proj.bias if isinstance(proj, nn.Linear) else tokens
    x = projected + perceiver.pos_emb.weight[:length]
    latents = perceiver.latents.expand(b, -1, -1)
    if perceiver.num_mean_latents:
        keep = (torch.ones(b, length) if mask is None else mask.float())[..., None]
        mean = ((projected if imagen else x) * keep).sum(dim=1) / keep.sum(dim=1)
        norm, linear = perceiver.mean_to_latents
        pooled = _layer_norm(mean, norm, bias=not imagen) @ linear.weight.T + linear.bias
        latents = torch.cat([pooled.view(b, perceiver.num_mean_latents, -1), latents], dim=1)
    for attention, ff in perceiver.layers:
        latents = latents + _reference_attention(attention, x, latents, mask, scale)
        h = _gelu(_layer_norm(latents, ff[0], bias=not imagen) @ ff[1].weight.T)
        if imagen:
            h = _layer_norm(h, ff[3], bias=False)
        latents = latents + h @ ff[-1].weight.T
    return latents if imagen else _layer_norm(latents, perceiver.norm_out, bias=True)


@pytest.mark.parametrize("layout", ["videoglue", "imagen"])
@pytest.mark.parametrize("masked", [True, False])
def test_perceiver_matches_a_hand_written_reference(layout, masked):
    kwargs = {} if layout == "videoglue" else {"scale": 8.0}  # videoglue: the default temperature, 16
    perceiver = PerceiverResampler(input_dim=12, dim=16, depth=2, num_latents=3, num_mean_latents=2, heads=2,
                                   dim_head=8, max_seq_len=8, layout=layout, **kwargs)
    randomize_weights(perceiver, std=0.3).double()  # float64: the two orders of summation agree to 1e-13
    tokens = torch.randn(2, 5, 12, generator=torch.Generator().manual_seed(1), dtype=torch.float64)
    mask = torch.tensor([[True] * 5, [True, True, False, True, False]]) if masked else None
    with torch.no_grad():
        expected = _reference_perceiver(perceiver, tokens, mask, scale=16.0 if layout == "videoglue" else 8.0)
        assert torch.allclose(perceiver(tokens, mask), expected, rtol=0.0, atol=1e-10)


def test_attention_temperature_defaults_to_16():
    attention = randomize_weights(PerceiverAttention(dim=16, heads=2, dim_head=8), std=0.3).double()
    g = torch.Generator().manual_seed(0)
    tokens, latents = (torch.randn(2, n, 16, generator=g, dtype=torch.float64) for n in (5, 3))
    mask = torch.tensor([[True] * 5, [False, True, True, True, False]])
    with torch.no_grad():
        assert torch.allclose(attention(tokens, latents, mask),
                              _reference_attention(attention, tokens, latents, mask, scale=16.0), rtol=0.0, atol=1e-10)


def test_perceiver_defaults_are_avdcs_depth_2_and_64_plus_4_latents_of_8_heads_of_64():
    perceiver = PerceiverResampler(input_dim=8, dim=384)
    assert perceiver(torch.randn(1, 3, 8)).shape == (1, 64 + 4, 384)
    assert len(perceiver.layers) == 2
    attention = perceiver.layers[0][0]
    assert (attention.heads, attention.q_scale.shape[0], attention.scale) == (8, 64, 16.0)
    assert perceiver.latents.std().item() == pytest.approx(0.02, rel=0.05)  # 64 * 384 draws of N(0, 0.02^2)


@pytest.mark.filterwarnings("ignore:Initializing zero-element tensors")  # the empty mean-to-latents Linear
@pytest.mark.parametrize("num_mean_latents", [0, 1])
def test_each_mean_latent_adds_one_output(num_mean_latents):
    perceiver = PerceiverResampler(input_dim=8, dim=8, depth=1, num_latents=3, num_mean_latents=num_mean_latents,
                                   heads=1, dim_head=8)
    assert perceiver(torch.randn(2, 4, 8)).shape == (2, 3 + num_mean_latents, 8)


def test_an_unknown_layout_is_named_with_the_choices():
    with pytest.raises(ValueError, match=r"^Perceiver layout must be one of \('videoglue', 'imagen'\), got 'lucid'$"):
        PerceiverResampler(input_dim=8, dim=8, layout="lucid")
