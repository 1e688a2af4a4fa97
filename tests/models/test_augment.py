"""(obs, goal) augmentation: synchronized draws match, de-synchronized draws differ, seeded runs repeat; each
operation pinned against its closed form or an independent reference (torchvision, colorsys)."""

import colorsys
import re

import pytest
import torch
import torchvision.transforms.v2.functional as TF

from lerobot_videoglue.augment import (
    AugmentConfig,
    AugmentParams,
    apply_augment,
    augment_images,
    augment_pair,
    hsv_to_rgb,
    rgb_to_hsv,
    sample_params,
)


def _images(seed: int = 0, batch: int = 4, size: int = 24) -> torch.Tensor:
    g = torch.Generator().manual_seed(seed)
    smooth = torch.rand(batch, 3, size // 4, size // 4, generator=g)
    return torch.nn.functional.interpolate(smooth, size=(size, size), mode="bilinear", align_corners=False)


def test_sync_applies_one_draw_to_obs_and_goal() -> None:
    images = _images()
    obs, goal = augment_pair(images, images.clone(), desync=False, generator=torch.Generator().manual_seed(1))
    assert torch.equal(obs, goal)
    assert not torch.allclose(obs, images, atol=1e-3)


def test_desync_draws_independent_parameters_for_obs_and_goal() -> None:
    images = _images()
    obs, goal = augment_pair(images, images.clone(), desync=True, generator=torch.Generator().manual_seed(1))
    per_sample_gap = (obs - goal).abs().flatten(1).mean(dim=1)
    assert (per_sample_gap > 1e-3).all()


def test_same_seed_gives_same_output_and_other_seed_differs() -> None:
    obs, goal = _images(0), _images(1)
    first = augment_pair(obs, goal, desync=True, generator=torch.Generator().manual_seed(7))
    again = augment_pair(obs, goal, desync=True, generator=torch.Generator().manual_seed(7))
    other = augment_pair(obs, goal, desync=True, generator=torch.Generator().manual_seed(8))
    assert all(torch.equal(a, b) for a, b in zip(first, again))
    assert not torch.allclose(first[0], other[0])


def test_samples_of_a_batch_get_their_own_parameters() -> None:
    params = sample_params(16, 32, 32, AugmentConfig(), torch.Generator().manual_seed(0))
    assert params.hue.unique().numel() == 16
    area = params.w * params.h
    assert ((area >= 0.8 - 1e-6) & (area <= 1 + 1e-6)).all()
    assert ((params.cx - params.w / 2 >= -1e-6) & (params.cx + params.w / 2 <= 1 + 1e-6)).all()


def test_neutral_config_is_the_identity() -> None:
    neutral = AugmentConfig(
        crop_scale=(1.0, 1.0),
        crop_ratio=(1.0, 1.0),
        brightness=0.0,
        contrast=(1.0, 1.0),
        saturation=(1.0, 1.0),
        hue=0.0,
    )
    images = _images()
    out = apply_augment(images, sample_params(4, 24, 24, neutral, torch.Generator().manual_seed(0)))
    assert torch.allclose(out, images, atol=1e-5)


def test_output_stays_in_unit_range_and_keeps_shape() -> None:
    strong = AugmentConfig(brightness=0.5, contrast=(0.5, 2.0), saturation=(0.0 + 1e-3, 3.0), hue=0.5)
    images = _images(batch=8, size=20)
    obs, goal = augment_pair(images, images, strong, desync=True, generator=torch.Generator().manual_seed(3))
    assert obs.shape == goal.shape == images.shape
    assert obs.min() >= 0 and obs.max() <= 1


def test_hsv_round_trip_and_full_turn_hue_shift_are_identities() -> None:
    images = _images(batch=3)
    hsv = rgb_to_hsv(images)
    assert torch.allclose(hsv_to_rgb(hsv), images, atol=1e-5)
    shifted = hsv.clone()
    shifted[:, 0] = (shifted[:, 0] + 1.0) % 1.0
    assert torch.allclose(hsv_to_rgb(shifted), images, atol=1e-5)
    pure_red = torch.tensor([1.0, 0.0, 0.0]).view(1, 3, 1, 1)
    third_turn = torch.tensor([1 / 3, 1.0, 1.0]).view(1, 3, 1, 1)
    assert torch.allclose(hsv_to_rgb(third_turn), torch.tensor([0.0, 1.0, 0.0]).view(1, 3, 1, 1), atol=1e-6)
    assert torch.allclose(rgb_to_hsv(pure_red), torch.tensor([0.0, 1.0, 1.0]).view(1, 3, 1, 1))


# -- the maths, pinned against closed forms and independent references ----------------------------------------


def _params(batch: int = 1, **values: float) -> AugmentParams:
    """A neutral draw (whole image, no colour change) with some fields set."""
    neutral = {"cx": 0.5, "cy": 0.5, "w": 1.0, "h": 1.0, "brightness": 0.0, "contrast": 1.0, "saturation": 1.0,
               "hue": 0.0}
    return AugmentParams(**{k: torch.full((batch,), float(values.get(k, v))) for k, v in neutral.items()})


def test_crop_with_known_params_selects_that_window() -> None:
    """A crop of rows 4..19 and columns 8..23 of a 32x32 image resized back to 32x32 is torchvision's
    bilinear resized_crop of that window (interior pixels: at the window's border ours reads the pixel beyond it,
    torchvision clamps to the window)."""
    images = _images(seed=3, batch=2, size=32)
    top, left, size = 4, 8, 16
    params = _params(2, cx=(left + size / 2) / 32, cy=(top + size / 2) / 32, w=size / 32, h=size / 32)
    ours = apply_augment(images, params)
    reference = TF.resized_crop(images, top, left, size, size, [32, 32], antialias=False)
    assert torch.allclose(ours[..., 2:-2, 2:-2], reference[..., 2:-2, 2:-2], atol=1e-5)
    assert not torch.allclose(ours, images, atol=1e-2)


def test_a_crop_touching_the_border_keeps_a_constant_image_constant() -> None:
    """Bilinear samples half a pixel beyond the image at its border: they must repeat the border, not read black."""
    images = torch.full((1, 3, 16, 16), 0.6)
    out = apply_augment(images, _params(cx=0.4, cy=0.6, w=0.8, h=0.8))
    assert torch.allclose(out, images, atol=1e-6)


def test_brightness_adds_its_delta_and_clips() -> None:
    images = torch.tensor([0.1, 0.5, 0.95]).view(1, 3, 1, 1).expand(1, 3, 2, 2).contiguous()
    up = apply_augment(images, _params(brightness=0.1))
    assert torch.allclose(up[0, :, 0, 0], torch.tensor([0.2, 0.6, 1.0]), atol=1e-6)
    down = apply_augment(images, _params(brightness=-0.2))
    assert torch.allclose(down[0, :, 0, 0], torch.tensor([0.0, 0.3, 0.75]), atol=1e-6)


def test_contrast_scales_around_each_channels_own_mean() -> None:
    g = torch.Generator().manual_seed(0)
    images = 0.3 + 0.4 * torch.rand(2, 3, 8, 8, generator=g)
    out = apply_augment(images, _params(2, contrast=1.2))
    mean = images.mean(dim=(2, 3), keepdim=True)
    assert torch.allclose(out, (images - mean) * 1.2 + mean, atol=1e-5)


def test_brightness_is_applied_before_contrast() -> None:
    """With clipping the two do not commute: brighten (clip) then contrast (clip) is the recipe's order."""
    g = torch.Generator().manual_seed(1)
    images = 0.6 + 0.4 * torch.rand(1, 3, 8, 8, generator=g)
    delta, factor = 0.2, 1.2
    bright = (images + delta).clamp(0, 1)
    bright_mean = bright.mean(dim=(2, 3), keepdim=True)
    expected = ((bright - bright_mean) * factor + bright_mean).clamp(0, 1)
    contrast_first = images.mean(dim=(2, 3), keepdim=True)
    swapped = (((images - contrast_first) * factor + contrast_first).clamp(0, 1) + delta).clamp(0, 1)
    out = apply_augment(images, _params(brightness=delta, contrast=factor))
    assert torch.allclose(out, expected, atol=1e-5)
    assert (out - swapped).abs().max() > 5e-3
    dark = 0.25 * torch.rand(1, 3, 8, 8, generator=g)
    darker = (dark - 0.2).clamp(0, 1)
    darker_mean = darker.mean(dim=(2, 3), keepdim=True)
    expected = ((darker - darker_mean) * factor + darker_mean).clamp(0, 1)
    assert torch.allclose(apply_augment(dark, _params(brightness=-0.2, contrast=factor)), expected, atol=1e-5)


def test_hsv_conversions_match_colorsys_including_grey_and_black() -> None:
    g = torch.Generator().manual_seed(2)
    pixels = torch.cat([torch.rand(64, 3, generator=g), torch.tensor([[0.5, 0.5, 0.5], [0.0, 0.0, 0.0],
                                                                       [0.2, 0.9, 0.2], [0.1, 0.3, 0.8]])])
    hsv = rgb_to_hsv(pixels.T.reshape(1, 3, -1, 1))[0, :, :, 0].T
    expected = torch.tensor([colorsys.rgb_to_hsv(*p.tolist()) for p in pixels])
    assert torch.allclose(hsv, expected, atol=1e-5)
    rgb = hsv_to_rgb(expected.T.reshape(1, 3, -1, 1))[0, :, :, 0].T
    assert torch.allclose(rgb, pixels, atol=1e-5)
    full_turn = hsv_to_rgb(torch.tensor([1.0, 1.0, 1.0]).view(1, 3, 1, 1))
    assert torch.allclose(full_turn.flatten(), torch.tensor([1.0, 0.0, 0.0]))


def test_hue_shift_matches_torchvision_adjust_hue() -> None:
    images = _images(seed=4, batch=2)
    for shift in (0.1, -0.07):
        out = apply_augment(images, _params(2, hue=shift))
        assert torch.allclose(out, TF.adjust_hue(images, shift), atol=1e-4)


def test_saturation_scales_hsv_saturation_and_clips_at_one() -> None:
    pixels = torch.tensor([[0.8, 0.4, 0.2], [0.9, 0.1, 0.1], [0.3, 0.6, 0.5]])
    images = pixels.T.reshape(1, 3, 3, 1)
    for factor in (0.8, 1.5):
        out = apply_augment(images, _params(saturation=factor))[0, :, :, 0].T
        expected = []
        for p in pixels.tolist():
            h, s, v = colorsys.rgb_to_hsv(*p)
            expected.append(colorsys.hsv_to_rgb(h, min(1.0, s * factor), v))
        assert torch.allclose(out, torch.tensor(expected), atol=1e-5)


def test_sampled_crops_have_the_configured_area_and_pixel_aspect_on_non_square_images() -> None:
    config = AugmentConfig(crop_scale=(0.3, 0.45), crop_ratio=(0.7, 1.4))
    params = sample_params(512, 40, 50, config, torch.Generator().manual_seed(0))
    area, aspect = params.w * params.h, (params.w * 50) / (params.h * 40)
    assert area.min() >= 0.3 - 1e-5 and area.max() <= 0.45 + 1e-5
    assert aspect.min() >= 0.7 - 1e-4 and aspect.max() <= 1.4 + 1e-4
    assert aspect.min() < 0.8 and aspect.max() > 1.25
    for centre, size in ((params.cx, params.w), (params.cy, params.h)):
        assert (centre - size / 2 >= -1e-6).all() and (centre + size / 2 <= 1 + 1e-6).all()
        assert (centre < 0.5).any() and (centre > 0.5).any()
    assert (params.brightness < 0).any() and (params.brightness > 0).any()
    tall = sample_params(64, 32, 32, AugmentConfig(crop_scale=(1.0, 1.0), crop_ratio=(0.9, 0.9)))
    assert torch.allclose(tall.h, torch.ones(64)) and (tall.cy == 0.5).all()


def test_config_ranges_are_checked_at_their_boundaries() -> None:
    AugmentConfig(crop_scale=(0.5, 1.0), brightness=1.0, hue=0.5)
    bad = [({"crop_scale": (0.0, 1.0)}, "crop_scale must be a range 0 < low <= high, got \\(0.0, 1.0\\)"),
           ({"contrast": (1.2, 0.8)}, "contrast must be a range"),
           ({"crop_scale": (0.8, 1.5)}, "crop_scale must not exceed 1 .*1.5"),
           ({"brightness": 1.5}, "brightness must be in \\[0, 1\\], got 1.5"),
           ({"hue": 0.6}, "hue must be in \\[0, 0.5\\] turns, got 0.6")]
    for kwargs, message in bad:
        with pytest.raises(ValueError, match=message):
            AugmentConfig(**kwargs)


def test_bad_inputs_are_refused_with_what_was_expected() -> None:
    with pytest.raises(ValueError, match="RGB images \\(B, 3, H, W\\).*\\(3, 8, 8\\)"):
        apply_augment(torch.rand(3, 8, 8), _params())
    with pytest.raises(ValueError, match="\\(2, 1, 8, 8\\)"):
        apply_augment(torch.rand(2, 1, 8, 8), _params(2))
    with pytest.raises(ValueError, match="augment params hold 3 samples but images hold 2"):
        apply_augment(torch.rand(2, 3, 8, 8), _params(3))
    with pytest.raises(ValueError, match="^augment_images got no images$"):
        augment_images([])
    obs = torch.rand(2, 3, 8, 8)
    for goal in (torch.rand(2, 3, 6, 6), torch.rand(3, 3, 8, 8)):
        with pytest.raises(ValueError, match=re.escape(f"share batch and size (2, 8, 8), got {tuple(goal.shape)}")):
            augment_pair(obs, goal)
        with pytest.raises(ValueError, match="share batch and size"):
            augment_images([obs, obs, goal])


def test_defaults_are_synchronized_the_given_config_and_the_given_generator() -> None:
    images = _images()
    obs, goal = augment_pair(images, images.clone(), generator=torch.Generator().manual_seed(5))
    assert torch.equal(obs, goal)
    again = augment_images([images, images.clone()], generator=torch.Generator().manual_seed(5))
    assert torch.equal(again[0], obs) and torch.equal(again[1], obs)
    neutral = AugmentConfig(crop_scale=(1.0, 1.0), crop_ratio=(1.0, 1.0), brightness=0.0, contrast=(1.0, 1.0),
                            saturation=(1.0, 1.0), hue=0.0)
    same, _ = augment_pair(images, images, neutral, generator=torch.Generator().manual_seed(5))
    assert torch.allclose(same, images, atol=1e-5)


def test_params_follow_the_images_dtype() -> None:
    images = _images().double()
    out = apply_augment(images, sample_params(4, 24, 24, AugmentConfig(), torch.Generator().manual_seed(0)))
    assert out.dtype == torch.float64
