"""Perceiver pooling's layout and the masked mean, pinned against closed forms: which linear layers carry a bias
(the attention and feed-forward layers have none; the input projection and the mean-token projection do), the
feed-forward width, the token limit."""

import pytest
import torch
from torch import nn

from lerobot_videoglue.models.text import PerceiverResampler, masked_mean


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
