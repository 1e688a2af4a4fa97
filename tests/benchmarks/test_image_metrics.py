"""PSNR and SSIM against closed forms and a direct per-pixel computation."""

import numpy as np
import pytest

from benchmarks.image_metrics import SSIM_SIGMA, SSIM_WINDOW, psnr, ssim, ssim_map


def test_psnr_of_a_uniform_error_is_its_closed_form():
    a = np.full((4, 4, 3), 100.0)
    assert psnr(a, a + 5.0) == pytest.approx(10 * np.log10(255.0**2 / 25.0))
    assert psnr(a, a) == float("inf")


def test_ssim_of_flat_images_is_the_luminance_term_and_one_for_equal_images():
    c1 = (0.01 * 255.0) ** 2
    assert ssim(np.full((16, 16), 80.0), np.full((16, 16), 120.0)) == pytest.approx(
        (2 * 80 * 120 + c1) / (80**2 + 120**2 + c1))
    image = np.random.default_rng(0).uniform(0, 255, (20, 20, 3))
    assert ssim(image, image) == pytest.approx(1.0)
    assert ssim(image, 255.0 - image) < 0  # anti-correlated structure
    with pytest.raises(ValueError, match="one shape"):
        ssim(image, image[:10])


def test_ssim_at_a_pixel_is_the_gaussian_window_statistics_computed_directly():
    rng = np.random.default_rng(1)
    a = rng.uniform(0, 255, (11, 11))
    b = np.clip(a + rng.normal(0, 30, a.shape), 0, 255)
    r = np.arange(SSIM_WINDOW) - SSIM_WINDOW // 2
    g = np.exp(-(r**2) / (2 * SSIM_SIGMA**2))
    w = np.outer(g, g) / np.outer(g, g).sum()  # the window at the centre pixel covers the whole 11x11 image
    mu_a, mu_b = (w * a).sum(), (w * b).sum()
    var_a, var_b = (w * a * a).sum() - mu_a**2, (w * b * b).sum() - mu_b**2
    cov = (w * a * b).sum() - mu_a * mu_b
    c1, c2 = (0.01 * 255.0) ** 2, (0.03 * 255.0) ** 2
    centre = (2 * mu_a * mu_b + c1) * (2 * cov + c2) / ((mu_a**2 + mu_b**2 + c1) * (var_a + var_b + c2))
    assert ssim_map(a, b)[5, 5] == pytest.approx(centre, rel=1e-9)
