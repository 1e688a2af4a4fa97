"""Rigid motion from 3-D points and their next-frame pixels: known motions come back, outliers are rejected, the
small-motion prior leaves well-determined fits alone, bad input is refused."""

import numpy as np
import pytest
from scenes import look_at

from lerobot_videoglue.camera import project
from lerobot_videoglue.correspondence.rigid import (
    SOLVER_PRESETS,
    FitOptions,
    fit_object_motion,
    so3_exp,
    so3_left_jacobian,
    so3_log,
)

CAMERA = look_at(np.array([1.2, -0.6, 1.1]), np.array([0.0, 0.7, 0.1]))
OBJECT = np.array([0.0, 0.7, 0.1])


def correspondences(rotvec, shift, noise_px=0.0, outliers=0.2, n=400, seed=0, extent=(0.03, 0.01, 0.03)):
    """Object-sized points (N, 3), their pixels after the motion (rotation about the centroid, then shift), the
    true world motion (R, t) and the outlier mask."""
    rng = np.random.default_rng(seed)
    points = OBJECT + rng.uniform(-1, 1, (n, 3)) * extent
    rotation = so3_exp(np.asarray(rotvec, float))
    center = points.mean(0)
    translation = center + np.asarray(shift, float) - rotation @ center
    pixels = project(CAMERA, points @ rotation.T + translation)[0]
    bad = rng.random(n) < outliers
    pixels[bad] += rng.uniform(3.0, 15.0, (bad.sum(), 2)) * rng.choice([-1, 1], (bad.sum(), 2))
    pixels += rng.normal(0.0, noise_px, pixels.shape)
    return points, pixels, rotation, translation, bad


def errors(fit, rotation, translation, points):
    """Error of the moved centroid (m) and of the rotation (degrees)."""
    center = points.mean(0)
    moved = rotation @ center + translation
    angle = np.degrees(np.linalg.norm(so3_log(fit.rotation.T @ rotation)))
    return float(np.linalg.norm(fit.apply(center[None])[0] - moved)), float(angle)


@pytest.mark.parametrize("preset", sorted(SOLVER_PRESETS))
def test_rigid_fit_recovers_known_motion_and_rejects_outliers(preset):
    points, pixels, rotation, translation, bad = correspondences([0.05, -0.08, 0.1], [0.02, -0.015, 0.01])
    fit = fit_object_motion(points, pixels, CAMERA, options=SOLVER_PRESETS[preset])
    t_err, r_err = errors(fit, rotation, translation, points)
    assert t_err < 1e-4 and r_err < 0.01, (preset, t_err, r_err)
    assert not (fit.inliers & bad).any()  # every injected outlier is rejected ...
    assert fit.inliers[~bad].mean() > 0.95  # ... and the good correspondences are kept
    assert fit.reprojection_px < 1e-3


def test_prior_does_not_bias_a_well_determined_fit():
    # A motion far larger than the prior's scale (2 cm, 0.1 rad): clean data must still return it exactly.
    points, pixels, rotation, translation, _ = correspondences([0.3, 0.2, -0.25], [0.12, 0.08, -0.1], outliers=0)
    fit = fit_object_motion(points, pixels, CAMERA)  # the default: local fit with the prior
    t_err, r_err = errors(fit, rotation, translation, points)
    assert t_err < 1e-5 and r_err < 1e-3, (t_err, r_err)
    np.testing.assert_allclose(fit.rotation, rotation, atol=1e-6)
    np.testing.assert_allclose(fit.translation, translation, atol=1e-5)


def test_prior_reduces_the_error_along_the_viewing_ray_on_noisy_flow():
    # 0.5 px noise on a 6 cm object 1.7 m away: without the prior the depth of the motion is barely determined.
    with_prior, without = [], []
    for seed in range(8):
        points, pixels, rotation, translation, _ = correspondences(
            [0.03, -0.02, 0.04], [0.01, -0.01, 0.01], noise_px=0.5, seed=seed)
        with_prior.append(errors(fit_object_motion(points, pixels, CAMERA), rotation, translation, points)[0])
        without.append(errors(fit_object_motion(points, pixels, CAMERA, options=SOLVER_PRESETS["reference"]),
                              rotation, translation, points)[0])
    assert np.mean(with_prior) < 0.5 * np.mean(without), (np.mean(with_prior), np.mean(without))
    assert np.mean(with_prior) < 0.02


def test_noisy_fit_keeps_the_inliers_of_a_rotating_object():
    # The image motion of a rotating object is not a 2-D similarity: rigid reselection keeps its points.
    points, pixels, rotation, translation, bad = correspondences([0.0, 0.0, 0.35], [0.0, 0.0, 0.0], noise_px=0.2,
                                                                 extent=(0.05, 0.05, 0.05))
    prior = fit_object_motion(points, pixels, CAMERA)
    reference = fit_object_motion(points, pixels, CAMERA, options=SOLVER_PRESETS["reference"])
    assert prior.inliers[~bad].mean() > 0.9
    assert reference.inliers[~bad].mean() < prior.inliers[~bad].mean()
    assert errors(prior, rotation, translation, points)[1] < 2.0


def test_too_few_or_degenerate_correspondences_are_refused():
    points, pixels, *_ = correspondences([0, 0, 0], [0.01, 0, 0], outliers=0)
    with pytest.raises(ValueError, match="at least 4"):
        fit_object_motion(points[:3], pixels[:3], CAMERA)
    line = OBJECT + np.linspace(0, 0.05, 20)[:, None] * np.array([1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="collinear"):
        fit_object_motion(line, project(CAMERA, line)[0], CAMERA)
    with pytest.raises(ValueError, match=r"\(N, 3\)"):
        fit_object_motion(points, pixels[:-1], CAMERA)
    with pytest.raises(ValueError, match="positive"):
        FitOptions(prior_translation_m=0.0)


def test_so3_maps_are_consistent():
    rng = np.random.default_rng(0)
    w = rng.normal(0, 0.5, 3)
    np.testing.assert_allclose(so3_log(so3_exp(w)), w, atol=1e-10)
    # exp(w + d) = exp(J_l(w) d) exp(w) to first order.
    d = rng.normal(0, 1e-6, 3)
    np.testing.assert_allclose(so3_exp(w + d), so3_exp(so3_left_jacobian(w) @ d) @ so3_exp(w), atol=1e-11)
