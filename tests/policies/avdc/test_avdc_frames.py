"""AVDC's frame geometry (`policies/avdc/frames.py`) and its frame stride without a model: centre crops and the
camera matrix that follows them (3-D points projected before and after the crop), resizing against PIL's
antialiased bilinear resize (an independent implementation of the same filter), uint8 conversion, and the stride
derived from the episode lengths."""

import re
from types import SimpleNamespace

import numpy as np
import pytest
import torch
from PIL import Image

from lerobot_videoglue.camera import backproject, project, projection_matrix
from lerobot_videoglue.policies.avdc.configuration_avdc import episode_lengths, stride_for_episodes
from lerobot_videoglue.policies.avdc.frames import (
    center_crop,
    crop_box,
    crop_camera_matrix,
    to_resolution,
    to_uint8_video,
)

H, W = 48, 64


def camera() -> np.ndarray:
    """(3, 4) projection of a MuJoCo-style camera 1 m above the origin looking down and sideways, H x W pixels."""
    yaw, pitch = np.deg2rad(30.0), np.deg2rad(-60.0)
    forward = np.array([np.cos(pitch) * np.cos(yaw), np.cos(pitch) * np.sin(yaw), np.sin(pitch)])
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    axes = np.stack([right, np.cross(right, forward), -forward], axis=1)
    return projection_matrix(np.array([-0.3, -0.2, 1.0]), axes, 45.0, H, W)


@pytest.mark.parametrize(("crop", "box"), [
    (None, (0, 0, H, W)),
    ((32, 40), (8, 12, 32, 40)),
    ((33, 41), (7, 11, 33, 41)),  # odd margins: the extra row and column stay at the bottom and the right
    ((H, W), (0, 0, H, W)),
    ((1, 1), (23, 31, 1, 1)),
])
def test_crop_box_is_the_centred_window_with_the_floor_of_half_the_margin(crop, box):
    assert crop_box(H, W, crop) == box


@pytest.mark.parametrize("crop", [(H + 1, W), (H, W + 1), (H + 1, W + 1)])
def test_a_crop_larger_than_the_frames_names_the_field_and_both_sizes(crop):
    message = f"`policy.center_crop` {crop} is larger than the 48x64 frames"
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        crop_box(H, W, crop)


def test_center_crop_keeps_exactly_the_box_of_every_leading_index():
    images = torch.arange(2 * 3 * H * W, dtype=torch.float64).view(2, 3, H, W)
    crop = center_crop(images, (33, 41))
    assert crop.shape == (2, 3, 33, 41)
    assert torch.equal(crop, images[:, :, 7:40, 11:52])
    assert torch.equal(center_crop(images[0, 0], None), images[0, 0])


def test_cropped_camera_matrix_projects_every_point_to_its_pixel_in_the_cropped_image():
    proj = camera()
    rng = np.random.default_rng(0)
    grid = np.stack(np.meshgrid(np.arange(14, 50, 3), np.arange(10, 38, 3)), -1).reshape(-1, 2)  # (u, v) inside
    near = grid + rng.uniform(-0.3, 0.3, size=grid.shape)
    points = backproject(proj, near, rng.uniform(0.5, 1.5, size=len(grid)))
    # a depth image with one marker per point, rendered at the rounded projections
    pixels, depth = project(proj, points)
    cols, rows = np.rint(pixels).astype(int).T
    image = torch.zeros(H, W, dtype=torch.float64)
    image[rows, cols] = torch.from_numpy(depth)
    top, left, _, _ = crop_box(H, W, (32, 40))
    cropped, cropped_proj = center_crop(image, (32, 40)), crop_camera_matrix(proj, top, left)
    cropped_pixels, cropped_depth = project(cropped_proj, points)
    np.testing.assert_allclose(cropped_pixels, pixels - [left, top], atol=1e-9)  # the shift by the crop offset
    np.testing.assert_allclose(cropped_depth, depth, atol=1e-12)
    c, r = np.rint(cropped_pixels).astype(int).T
    np.testing.assert_array_equal(cropped[r, c].numpy(), depth)  # each marker is where the new matrix says
    np.testing.assert_allclose(backproject(cropped_proj, cropped_pixels, depth), points, atol=1e-9)


def test_cropped_camera_matrix_is_float64_and_leaves_the_input_alone():
    proj = camera().astype(np.float32)
    before = proj.copy()
    out = crop_camera_matrix(proj, 3, 5)
    assert out.dtype == np.float64 and out.shape == (3, 4)
    np.testing.assert_array_equal(proj, before)
    np.testing.assert_allclose(out, [proj[0] - 5 * proj[2], proj[1] - 3 * proj[2], proj[2]], rtol=1e-6)


def pil_resize(planes: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """PIL's bilinear resize (antialiased when shrinking) of every (H, W) plane of (..., H, W)."""
    out = [np.asarray(Image.fromarray(p.astype(np.float32), mode="F").resize(size[::-1], Image.BILINEAR))
           for p in planes.reshape(-1, *planes.shape[-2:])]
    return np.stack(out).reshape(*planes.shape[:-2], *size)


@pytest.mark.parametrize("lead", [(2,), (2, 3)])
def test_to_resolution_crops_then_resizes_like_pil(lead):
    frames = torch.rand(*lead, 3, H, W, generator=torch.Generator().manual_seed(0))
    out = to_resolution(frames, (32, 40), (12, 20))
    assert out.shape == (*lead, 3, 12, 20) and out.dtype == torch.float32
    expected = pil_resize(frames[..., 8:40, 12:52].numpy(), (12, 20))
    np.testing.assert_allclose(out.numpy(), expected, atol=1e-5)


def test_to_resolution_keeps_white_frames_within_one():
    """Antialiased weights sum to one only up to rounding (an all-white 48x64 frame resizes to 1 + 2e-7)."""
    out = to_resolution(torch.ones(2, 3, H, W), None, (13, 17))
    assert out.max().item() == 1.0 and out.min().item() > 1.0 - 1e-6


def test_to_resolution_returns_a_crop_of_the_model_size_as_it_is():
    frames = torch.rand(2, 4, 3, H, W, dtype=torch.float64)
    out = to_resolution(frames, (32, 40), (32, 40))
    assert out.dtype == torch.float64 and torch.equal(out, frames[..., 8:40, 12:52])


def test_uint8_video_rounds_to_the_nearest_level_clamps_and_puts_channels_last():
    levels = torch.arange(256, dtype=torch.float64)
    frames = torch.stack([levels, levels + 0.4, levels + 0.6]).view(1, 3, 16, 16) / 255.0
    out = to_uint8_video(frames)
    assert out.dtype == np.uint8 and out.shape == (1, 16, 16, 3)
    np.testing.assert_array_equal(out[0, ..., 0].ravel(), np.arange(256))  # every level comes back exactly
    np.testing.assert_array_equal(out[0, ..., 1].ravel(), np.arange(256))
    np.testing.assert_array_equal(out[0, ..., 2].ravel(), np.minimum(np.arange(256) + 1, 255))
    clipped = to_uint8_video(torch.tensor([-0.3, 1.4, 0.5]).view(1, 3, 1, 1))
    assert clipped.tolist() == [[[[0, 255, 128]]]]


def test_uint8_video_keeps_each_frame_and_pixel_in_place():
    frames = torch.rand(2, 3, 4, 5, generator=torch.Generator().manual_seed(1))
    out = to_uint8_video(frames.requires_grad_())
    expected = np.rint(frames.detach().numpy().transpose(0, 2, 3, 1) * 255)
    np.testing.assert_array_equal(out, expected.astype(np.uint8))


@pytest.mark.parametrize(("lengths", "frames", "stride"), [
    ([100, 80, 150], 8, 15),  # median 100: ceil(99 / 7)
    ([64], 8, 9),  # ceil(63 / 7)
    ([57, 71], 8, 9),  # median 64 (the mean of the middle two): ceil(63 / 7)
    ([50, 58], 8, 8),  # median 54: ceil(53 / 7) = 8, the same as 53 / 7 rounded up
    ([29, 200, 29], 8, 4),  # median 29: ceil(28 / 7) = 4 exactly
    ([30], 2, 29),
    ([3], 8, 1),  # shorter than a clip: at least one frame apart
    ([1, 1], 4, 1),
])
def test_stride_spreads_a_clip_over_the_median_episode(lengths, frames, stride):
    assert stride_for_episodes(lengths, frames) == stride


def test_stride_of_a_dataset_without_episodes_is_refused_with_the_field():
    message = "cannot derive `policy.frame_stride`: the dataset has no episodes"
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        stride_for_episodes([], 8)


def test_episode_lengths_are_the_index_ranges_of_the_metadata():
    meta = SimpleNamespace(episodes={"dataset_from_index": [0, 100, 180], "dataset_to_index": [100, 180, 330]})
    assert episode_lengths(meta) == [100, 80, 150]
    meta.episodes["dataset_to_index"] = [100, 180]
    with pytest.raises(ValueError):
        episode_lengths(meta)
