"""(obs, goal) augmentation: synchronized draws match, de-synchronized draws differ, seeded runs repeat."""

import torch

from lerobot_videoglue.augment import (
    AugmentConfig,
    apply_augment,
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
