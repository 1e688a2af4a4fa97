"""`policies/videoglue/frames.py` without a model: the frames of a window at the decoded offsets, padding past the
episode's end, the draw of goal frames, and resizing against PIL's antialiased bilinear resize (an independent
implementation of the same filter)."""

import re

import numpy as np
import pytest
import torch
from PIL import Image

from lerobot_videoglue.policies.resize import resize
from lerobot_videoglue.policies.videoglue.frames import FrameWindow

OFFSETS = [0, 1, 4, 8]


def window(b: int = 3, is_pad: torch.Tensor | None = None, offsets: list[int] = OFFSETS, **kw) -> FrameWindow:
    """Frames whose every pixel of row r at offset o holds 100 r + o (so a frame tells where it came from)."""
    values = 100.0 * torch.arange(b).view(b, 1) + torch.tensor(offsets, dtype=torch.float32).view(1, -1)
    return FrameWindow(values.view(b, len(offsets), 1, 1, 1).expand(b, len(offsets), 3, 2, 2), is_pad, offsets, **kw)


def test_frames_at_an_offset_and_a_span_are_those_decoded_for_it():
    w = window()
    assert w.batch_size == 3
    assert w.at(4)[:, 0, 0, 0].tolist() == [4.0, 104.0, 204.0] and w.at(4).shape == (3, 3, 2, 2)
    span = w.span([8, 1])
    assert span.shape == (3, 2, 3, 2, 2) and span[:, :, 0, 0, 0].tolist() == [[8, 1], [108, 101], [208, 201]]


def test_an_offset_that_was_not_decoded_is_refused_with_the_key_and_the_offsets():
    message = "offset {} is not among the decoded offsets [0, 1, 4, 8] of {}"
    with pytest.raises(ValueError, match="^" + re.escape(message.format(2, "camera")) + "$"):
        window().at(2)
    with pytest.raises(ValueError, match="^" + re.escape(message.format(3, "cam0")) + "$"):
        window(key="cam0").padded(3)


@pytest.mark.parametrize("shape", [(2, 4, 3, 2), (2, 3, 3, 2, 2), (2, 4, 3, 2, 2, 1)])
def test_frames_of_the_wrong_layout_name_the_key_the_offsets_and_the_shape(shape):
    message = (f"cam0 must be (B, T=4, 3, H, W) with the policy's observation_delta_indices [0, 1, 4, 8], got "
               f"{shape}; train through lerobot-train (it decodes those offsets), or build the batch with the same "
               "delta timestamps")
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        FrameWindow(torch.zeros(shape), None, OFFSETS, "cam0")


def test_padding_is_read_per_offset_and_none_means_no_padding():
    is_pad = torch.tensor([[0, 0, 0, 1], [0, 0, 1, 1], [0, 1, 1, 1]], dtype=torch.uint8)
    w = window(is_pad=is_pad)
    assert w.is_pad.dtype == torch.bool
    assert w.padded(4).tolist() == [False, True, True] and w.padded(8).tolist() == [True, True, True]
    unpadded = window(is_pad=None)
    assert unpadded.is_pad.dtype == torch.bool and unpadded.is_pad.shape == (3, 4) and not unpadded.is_pad.any()


def test_the_episode_ends_where_every_future_offset_is_padding():
    is_pad = torch.tensor([[False, False, False, True], [False, False, True, True], [False, True, True, True],
                           [True, True, True, True]])
    assert window(4, is_pad).at_episode_end().tolist() == [False, False, True, True]
    # offsets at or before the sampled frame never end the episode; the offset-1 frame alone does
    past = torch.tensor([[True, False, True], [False, False, True], [True, True, False]])
    assert window(3, past, offsets=[-2, 0, 1]).at_episode_end().tolist() == [True, True, False]


def test_a_window_without_future_offsets_is_never_at_the_episode_end():
    w = window(2, torch.ones(2, 2, dtype=torch.bool), offsets=[-3, 0])
    end = w.at_episode_end()
    assert end.dtype == torch.bool and end.tolist() == [False, False]


def test_goal_frames_are_drawn_uniformly_among_the_given_offsets_and_returned_with_them():
    w = window(b=3000)
    frames, offsets = w.random_among([1, 8], torch.Generator().manual_seed(0))
    assert frames.shape == (3000, 3, 2, 2) and offsets.dtype == torch.long
    assert set(offsets.tolist()) == {1, 8} and abs((offsets == 8).float().mean().item() - 0.5) < 0.04
    assert torch.equal(frames[:, 0, 0, 0], 100.0 * torch.arange(3000) + offsets)  # each row's own frame there


def test_goal_frames_follow_the_generator_not_the_global_seed():
    w = window(b=64)
    draws = []
    for global_seed in (1, 2):
        torch.manual_seed(global_seed)
        draws.append(w.random_among(OFFSETS, torch.Generator().manual_seed(7))[1])
    assert torch.equal(draws[0], draws[1]) and len(set(draws[0].tolist())) == 4


def pil_resize(images: torch.Tensor, size: tuple[int, int]) -> torch.Tensor:
    """PIL's bilinear resize (antialiased when shrinking) of every (H, W) plane of (B, C, H, W)."""
    planes = [np.asarray(Image.fromarray(p.numpy().astype(np.float32), mode="F").resize(size[::-1], Image.BILINEAR))
              for p in images.reshape(-1, *images.shape[-2:])]
    return torch.from_numpy(np.stack(planes)).view(*images.shape[:2], *size)


@pytest.mark.parametrize("size", [(12, 20), (48, 30), (5, 7)])
def test_resize_resizes_like_pils_antialiased_bilinear(size):
    images = torch.rand(2, 3, 24, 40, generator=torch.Generator().manual_seed(0))
    out = resize(images, size)
    assert out.shape == (2, 3, *size)
    torch.testing.assert_close(out, pil_resize(images, size), rtol=0, atol=1e-5)


def test_resize_returns_frames_of_the_right_size_untouched():
    images = torch.rand(2, 3, 24, 40)
    assert resize(images, [24, 40]) is images


def test_padding_and_episode_ends_stay_on_the_frames_device():
    meta = torch.device("meta")  # a device other than the CPU's (shapes and devices only), standing in for a GPU
    w = FrameWindow(torch.empty(2, 3, 3, 4, 4, device=meta), None, [0, 1, 2])
    assert w.is_pad.device == meta and w.at_episode_end().device == meta
    assert FrameWindow(torch.empty(2, 1, 3, 4, 4, device=meta), None, [0]).at_episode_end().device == meta
