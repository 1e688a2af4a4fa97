"""The rigid fit's maths against independent references: SO(3) maps against scipy's Rotation, their power series
and finite differences, the Levenberg-Marquardt MAP fit against scipy's least_squares on the same objective (and
its stop and damping rules by counting its evaluations), PnP against OpenCV, the whole fit against the estimator
FitOptions documents, RANSAC on constructed consensus sets, and every input check at its boundary with its full
message."""

import math
import re
from dataclasses import replace

import cv2
import numpy as np
import pytest
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from lerobot_videoglue.correspondence import rigid
from lerobot_videoglue.correspondence.rigid import (
    MIN_POINTS,
    FitOptions,
    fit_object_motion,
    similarity_inliers,
    so3_exp,
    so3_left_jacobian,
    so3_log,
)

PROJ = np.array([[100.0, 0.0, 32.0, 0.0], [0.0, 100.0, 32.0, 0.0], [0.0, 0.0, 1.0, 0.0]])  # camera at the origin


def scene(n: int = 40, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Points (n, 3) on a 10 cm box 1 m ahead, and a small true motion x = (w, tau) about their centroid."""
    rng = np.random.default_rng(seed)
    points = rng.uniform([-0.05, -0.05, 0.95], [0.05, 0.05, 1.05], size=(n, 3))
    return points, np.r_[rng.normal(0, 0.05, 3), rng.normal(0, 0.01, 3)]


def project(points: np.ndarray) -> np.ndarray:
    hom = points @ PROJ[:, :3].T + PROJ[:, 3]
    return hom[:, :2] / hom[:, 2:3]


@pytest.mark.parametrize("scale", [1e-9, 1e-8, 1e-7, 1e-3, 0.25, 0.5, 2.0, 0.75 * np.pi, 3.0, np.pi - 1e-3,
                                   np.pi - 1e-4, np.pi - 1e-6, np.pi - 1e-9])
def test_exp_and_log_agree_with_scipy(scale):
    """To float64 precision at every angle: across the small-angle switch (1e-8), the switch to the symmetric part
    (3 pi / 4) and up to a half turn, where the axis' sign must still come from the antisymmetric part."""
    for seed in range(5):
        w = np.random.default_rng(seed).normal(size=3)
        w *= scale / np.linalg.norm(w)
        np.testing.assert_allclose(so3_exp(w), Rotation.from_rotvec(w).as_matrix(), atol=1e-15, rtol=0)
        matrix = Rotation.from_rotvec(w).as_matrix()
        log = so3_log(matrix)
        np.testing.assert_allclose(log, Rotation.from_matrix(matrix).as_rotvec(), atol=3e-15, rtol=0)
        assert np.abs(log - w).max() < 1e-15 * scale  # relative too: tiny angles keep their digits


def test_log_of_float32_matrices_and_of_a_trace_rounded_past_its_range():
    matrix = Rotation.from_rotvec([0.3, -0.2, 0.1]).as_matrix().astype(np.float32)
    np.testing.assert_allclose(so3_log(matrix), so3_log(matrix.astype(np.float64)), atol=1e-14, rtol=0)
    np.testing.assert_array_equal(so3_log(np.eye(3) * (1 + 1e-12)), np.zeros(3))  # trace just above 3
    half_turn = np.diag([1.0, -1.0, -1.0]) * (1 + 1e-12)  # trace just below -1
    np.testing.assert_allclose(np.abs(so3_log(half_turn)), [np.pi, 0.0, 0.0], atol=1e-6)


@pytest.mark.parametrize("scale", [1e-7, 1e-3, 0.8, 2.5])
def test_left_jacobian_is_the_derivative_of_exp(scale):
    """exp(w + d) = exp(J_l(w) d) exp(w): central differences of exp(w + e_i h) exp(w)^T give J_l's columns."""
    w = np.array([0.6, -0.3, 0.74]) * scale / np.linalg.norm([0.6, -0.3, 0.74])
    h = 1e-6
    numeric = np.stack([
        so3_log(so3_exp(w + h * e) @ so3_exp(w).T) / (2 * h) - so3_log(so3_exp(w - h * e) @ so3_exp(w).T) / (2 * h)
        for e in np.eye(3)], axis=1)
    np.testing.assert_allclose(so3_left_jacobian(w), numeric, atol=1e-8, rtol=0)


def map_cost_residuals(points, pixels, center, noise_var, precision, weights=None):
    row_scale = np.ones(2 * len(points)) if weights is None else np.sqrt(np.repeat(weights, 2))

    def residuals(x):
        moved = (points - center) @ Rotation.from_rotvec(x[:3]).as_matrix().T + center + x[3:]
        return np.r_[row_scale * (project(moved) - pixels).ravel() / np.sqrt(noise_var), np.sqrt(precision) * x]
    return residuals


@pytest.mark.parametrize("prior", [False, True])
def test_levenberg_marquardt_reaches_scipys_map_optimum_in_few_iterations(prior):
    points, x_true = scene()
    x_true[:3] *= 0.5 / np.linalg.norm(x_true[:3])  # half a radian: the left Jacobian is far from the identity
    center = points.mean(0)
    moved = (points - center) @ so3_exp(x_true[:3]).T + center + x_true[3:]
    pixels = project(moved) + np.random.default_rng(1).normal(0, 0.5, size=(len(points), 2))
    noise_var = 0.25
    precision = np.r_[np.full(3, 0.02**-2), np.full(3, 0.004**-2)] if prior else np.zeros(6)  # a prior that pulls
    reference = least_squares(map_cost_residuals(points, pixels, center, noise_var, precision), np.zeros(6),
                              method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15).x
    ours = rigid._levenberg_marquardt(points, pixels, PROJ, center, noise_var, precision, np.zeros(6), 6)
    np.testing.assert_allclose(ours, reference, atol=3e-7, rtol=0)  # LM stops at a 1e-10 relative decrease
    if prior:
        assert np.linalg.norm(reference - x_true) > 1e-3  # the prior moved the optimum: its sign and size matter


def test_weighted_levenberg_marquardt_reaches_scipys_weighted_map_optimum():
    """Each point's residual counts `weights` times against the prior: scipy on sqrt(weight)-scaled residuals."""
    points, x_true = scene()
    center = points.mean(0)
    moved = (points - center) @ so3_exp(x_true[:3]).T + center + x_true[3:]
    pixels = project(moved) + np.random.default_rng(2).normal(0, 0.5, size=(len(points), 2))
    precision = np.r_[np.full(3, 0.02**-2), np.full(3, 0.004**-2)]
    weights = np.random.default_rng(3).uniform(0.05, 3.0, len(points))
    reference = least_squares(map_cost_residuals(points, pixels, center, 0.25, precision, weights), np.zeros(6),
                              method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15).x
    ours = rigid._levenberg_marquardt(points, pixels, PROJ, center, 0.25, precision, np.zeros(6), 30, weights)
    np.testing.assert_allclose(ours, reference, atol=3e-7, rtol=0)
    unweighted = rigid._levenberg_marquardt(points, pixels, PROJ, center, 0.25, precision, np.zeros(6), 30)
    assert np.abs(unweighted - reference).max() > 1e-4  # the weights moved the optimum


def test_a_point_repeated_k_times_with_weight_1_over_k_fits_as_the_point_once():
    """What `plan_object_motion(point_weights="pixel")` relies on: copies that share one measurement's weight
    leave the fit (inliers, noise estimate, prior's weight) as the measurement alone; unweighted, the copies
    outweigh the prior."""
    rng = np.random.default_rng(4)
    points, x_true = scene(30, seed=4)
    rotation, translation = rigid._params_to_world(0.3 * x_true, points.mean(0))
    pixels = project(points @ rotation.T + translation) + rng.normal(0, 0.3, (30, 2))
    once = fit_object_motion(points, pixels, PROJ, ransac_threshold_px=3.0)
    copies = fit_object_motion(np.repeat(points, 5, axis=0), np.repeat(pixels, 5, axis=0), PROJ,
                               ransac_threshold_px=3.0, weights=np.full(150, 0.2))
    np.testing.assert_array_equal(copies.inliers, np.repeat(once.inliers, 5))
    np.testing.assert_allclose(copies.rotation, once.rotation, atol=1e-9, rtol=0)
    np.testing.assert_allclose(copies.translation, once.translation, atol=1e-9, rtol=0)
    counted = fit_object_motion(np.repeat(points, 5, axis=0), np.repeat(pixels, 5, axis=0), PROJ,
                                ransac_threshold_px=3.0)
    assert np.abs(counted.translation - once.translation).max() > 1e-5


def test_weights_scale_against_the_prior_as_its_variance_does():
    """Every weight c: the same fit as a prior whose standard deviations are sqrt(c) times the options'."""
    rng = np.random.default_rng(5)
    points, x_true = scene(40, seed=5)
    rotation, translation = rigid._params_to_world(0.3 * x_true, points.mean(0))
    pixels = project(points @ rotation.T + translation) + rng.normal(0, 0.3, (40, 2))
    options = FitOptions(ransac_threshold_px=3.0)
    weighted = fit_object_motion(points, pixels, PROJ, options=options, weights=np.full(40, 0.25))
    tighter = fit_object_motion(points, pixels, PROJ, options=options, prior_rotation_rad=0.05,
                                prior_translation_m=0.01)
    np.testing.assert_allclose(weighted.translation, tighter.translation, atol=1e-9, rtol=0)
    np.testing.assert_allclose(weighted.rotation, tighter.rotation, atol=1e-9, rtol=0)


@pytest.mark.parametrize("weights", [np.ones(5), np.r_[np.ones(5), 0.0], np.r_[np.ones(5), -1.0],
                                     np.r_[np.ones(5), np.nan], np.ones((6, 1))])
def test_fit_refuses_weights_of_the_wrong_shape_or_not_positive(weights):
    points, _ = scene(6)
    with pytest.raises(ValueError, match=re.escape(f"weights must be (6,) positive and finite, got shape "
                                                   f"{np.shape(weights)}")):
        fit_object_motion(points, project(points), PROJ, weights=weights)


def test_prior_precision_is_the_inverse_variance_of_each_parameter():
    np.testing.assert_allclose(rigid._prior_precision(FitOptions(prior_rotation_rad=0.2, prior_translation_m=0.05)),
                               [25.0, 25.0, 25.0, 400.0, 400.0, 400.0])
    np.testing.assert_array_equal(rigid._prior_precision(FitOptions(prior=False)), np.zeros(6))


def test_levenberg_marquardt_refuses_a_start_behind_the_camera():
    points, _ = scene()
    with pytest.raises(ValueError, match="^points are behind the camera at the initial motion$"):
        rigid._levenberg_marquardt(points, project(points), PROJ, points.mean(0), 1.0, np.zeros(6),
                                   np.r_[0.0, 0.0, 0.0, 0.0, 0.0, -3.0], 5)


def test_fit_of_noisy_points_with_the_prior_is_that_map_estimate_and_world_frame_motion():
    points, x_true = scene(60, seed=3)
    center = points.mean(0)
    moved = (points - center) @ so3_exp(x_true[:3]).T + center + x_true[3:]
    fit = fit_object_motion(points, project(moved), PROJ)
    np.testing.assert_allclose(fit.rotation @ points.T + fit.translation[:, None], moved.T, atol=1e-6)
    np.testing.assert_allclose(fit.translation, center + x_true[3:] - so3_exp(x_true[:3]) @ center, atol=1e-6)
    assert fit.inliers.all() and fit.reprojection_px < 1e-3


@pytest.mark.parametrize(("points", "pixels", "proj", "message"), [
    (np.zeros((5, 2)), np.zeros((5, 2)), PROJ, "need points (N, 3) and pixels (N, 2), got (5, 2) and (5, 2)"),
    (np.zeros(15), np.zeros((5, 2)), PROJ, "need points (N, 3) and pixels (N, 2), got (15,) and (5, 2)"),
    (np.zeros((5, 3)), np.zeros((4, 2)), PROJ, "need points (N, 3) and pixels (N, 2), got (5, 3) and (4, 2)"),
    (np.zeros((5, 3)), np.zeros((5, 2)), PROJ[:, :3], "camera_matrix must be (3, 4), got (3, 3)"),
    (np.zeros((3, 3)), np.zeros((3, 2)), PROJ, f"a rigid fit needs at least {MIN_POINTS} correspondences, got 3"),
])
def test_fit_names_bad_shapes(points, pixels, proj, message):
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        fit_object_motion(points, pixels, proj)


@pytest.mark.parametrize("bad", ["points", "pixels"])
def test_fit_refuses_non_finite_points_or_pixels_alone(bad):
    points, _ = scene(8)
    pixels = project(points)
    (points if bad == "points" else pixels)[2, 0] = np.nan
    with pytest.raises(ValueError, match="^points and pixels must be finite$"):
        fit_object_motion(points, pixels, PROJ)


def test_fit_accepts_exactly_the_minimum_number_of_points():
    points, _ = scene(MIN_POINTS, seed=5)
    fit = fit_object_motion(points, project(points), PROJ)
    np.testing.assert_allclose(fit.rotation, np.eye(3), atol=1e-6)


@pytest.mark.parametrize(("offsets", "spread"), [
    (np.zeros((6, 3)), "[0.0, 0.0, 0.0]"),  # one point six times
    (np.outer(np.linspace(0, 0.1, 6), [1.0, 0.0, 0.0]), None),  # collinear
    (np.outer(np.linspace(0, 2e-7, 6), [1.0, 0.0, 0.0]) + np.outer(np.linspace(0, 1, 6) ** 2, [0, 1e-13, 0]), None),
])
def test_degenerate_point_sets_are_refused(offsets, spread):
    points = np.array([0.0, 0.0, 1.0]) + offsets
    message = f"degenerate point set: the 6 points are (nearly) coincident or collinear (spread {spread}"
    with pytest.raises(ValueError, match=re.escape(message) if spread else "^degenerate point set: the 6 points"):
        fit_object_motion(points, project(points), PROJ)


def test_a_thin_but_planar_point_set_is_accepted():
    # second singular value 2e-6 of a 1 m spread: above 1e-6 x max(1, spread), so the fit runs
    rng = np.random.default_rng(0)
    points = np.array([0.0, 0.0, 1.0]) + np.c_[rng.uniform(-0.5, 0.5, 12), rng.uniform(-4e-6, 4e-6, 12), np.zeros(12)]
    rigid._check_spread(points)
    small = np.array([0.0, 0.0, 1.0]) + np.c_[rng.uniform(-4e-6, 4e-6, 12), rng.uniform(-4e-6, 4e-6, 12), np.zeros(12)]
    rigid._check_spread(small)  # a 1e-5 m object: the tolerance is absolute below 1 m


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"solver": "bfgs"}, "FitOptions.solver must be one of ('local', 'pnp'), got 'bfgs'"),
    ({"ransac_iterations": 0}, "FitOptions.ransac_iterations and max_iterations must be >= 1"),
    ({"max_iterations": 0}, "FitOptions.ransac_iterations and max_iterations must be >= 1"),
    ({"prior_translation_m": 0.0}, "FitOptions.prior_translation_m must be positive, got 0.0"),
])
def test_fit_options_name_the_bad_field(kwargs, message):
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        FitOptions(**kwargs)


def test_fit_options_accept_one_iteration():
    FitOptions(ransac_iterations=1, max_iterations=1)


def test_too_few_agreeing_correspondences_are_named():
    points, _ = scene(12, seed=2)
    pixels = np.random.default_rng(0).uniform(0, 64, size=(12, 2))  # nothing agrees on a motion
    with pytest.raises(ValueError, match=r"^only \d of 12 correspondences agree on one motion \(need 4\)$"):
        fit_object_motion(points, pixels, PROJ, solver="local", prior=False, reselect_inliers=False)


def test_parameters_about_a_centre_and_world_motion_convert_both_ways():
    points, x = scene(10, seed=4)
    rotation, translation = rigid._params_to_world(x, points[0])
    moved = (points - points[0]) @ so3_exp(x[:3]).T + points[0] + x[3:]
    np.testing.assert_allclose(points @ rotation.T + translation, moved, atol=1e-12)
    other = points.mean(0)
    x_other = rigid._world_to_params(rotation, translation, other)
    np.testing.assert_allclose((points - other) @ so3_exp(x_other[:3]).T + other + x_other[3:], moved, atol=1e-12)


def power_series(w: np.ndarray, shift: int) -> np.ndarray:
    """sum_n skew(w)^n / (n + shift)!: exp(w) for shift 0, J_l(w) for shift 1 (converges fast for |w| < 1)."""
    k, term, total = rigid.skew(w), np.eye(3), np.zeros((3, 3))
    for n in range(30):
        total, term = total + term / math.factorial(n + shift), term @ k
    return total


def second_order_part(matrix: np.ndarray) -> np.ndarray:
    """The off-diagonal symmetric part: for exp(w) and J_l(w) it holds the skew(w)^2 terms alone."""
    sym = (matrix + matrix.T) / 2
    return sym - np.diag(np.diag(sym))


@pytest.mark.parametrize("theta", [1e-9, 1e-8, 2e-8, 5e-7, 1e-6, 2e-6, 1e-5, 1e-3])
def test_exp_and_left_jacobian_match_their_power_series_near_and_across_the_small_angle_switch(theta):
    w = np.array([0.6, -0.3, 0.74]) * theta / np.linalg.norm([0.6, -0.3, 0.74])
    for ours, shift, rtol in [(so3_exp(w), 0, 1e-9), (so3_left_jacobian(w), 1, 1e-3)]:
        reference = power_series(w, shift)
        np.testing.assert_allclose(ours, reference, atol=2.3e-16, rtol=0)
        # the theta^2 terms, far below the identity's rounding, relative to their own size (J_l's general form
        # computes theta - sin(theta), which keeps about 4 digits of it at theta = 1e-6)
        np.testing.assert_allclose(second_order_part(ours), second_order_part(reference), rtol=rtol, atol=0)


def test_solver_presets_are_looked_up_by_name_and_unknown_names_are_listed():
    for name, options in rigid.SOLVER_PRESETS.items():
        assert rigid.solver_options(name) is options
    with pytest.raises(ValueError, match=r"^unknown solver preset 'bfgs'; valid: prior, reference, pnp, pnp-prior$"):
        rigid.solver_options("bfgs")


def rectangle(half_length: float, half_width: float) -> np.ndarray:
    """Four corners of a rectangle 1 m ahead: the spread (singular values) is (2 x half_length, 2 x half_width)."""
    return np.array([[1.0, 1.0, 0.0], [1.0, -1.0, 0.0], [-1.0, 1.0, 0.0], [-1.0, -1.0, 0.0]]) * [
        half_length, half_width, 0.0] + [0.0, 0.0, 1.0]


@pytest.mark.parametrize(("half_length", "half_width", "accepted"), [
    (0.25, 5e-7, True),  # width 1e-6 m of a 0.5 m set: exactly at the tolerance, accepted
    (0.5, 7.5e-7, True),  # 1.5e-6 of 1 m: the tolerance is 1e-6 m up to 1 m
    (5.0, 2.5e-6, False),  # 5e-6 of 10 m: above 1 m the tolerance grows with the length (1e-5 here)
    (2e3, 1e-3, False),  # 2 mm across 4 km: collinear at that scale
])
def test_spread_tolerance_is_absolute_below_one_metre_and_relative_above(half_length, half_width, accepted):
    points = rectangle(half_length, half_width)
    width = np.linalg.svd(points - points.mean(0), compute_uv=False)[1]
    assert width == (1e-6 if half_width == 5e-7 else pytest.approx(2 * half_width, rel=1e-12))
    if accepted:
        rigid._check_spread(points)
    else:
        with pytest.raises(ValueError, match="^degenerate point set: the 4 points"):
            rigid._check_spread(points)


def test_degenerate_spread_is_reported_to_seven_decimals():
    points = rectangle(0.123456789 / 2, 0.0)
    message = ("degenerate point set: the 4 points are (nearly) coincident or collinear "
               "(spread [0.1234568, 0.0, 0.0] m); a rigid motion is not determined")
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        rigid._check_spread(points)


def test_residual_norms_are_pixel_distances_under_the_motion_about_the_centre():
    points, _ = scene(30, seed=6)
    x = np.r_[0.3, -0.2, 0.25, 0.2, -0.1, 0.05]  # a large translation along x: its entries are not the rotation's
    center = points.mean(0)
    pixels = np.random.default_rng(2).uniform(0, 64, size=(30, 2))
    moved = (points - center) @ Rotation.from_rotvec(x[:3]).as_matrix().T + center + x[3:]
    np.testing.assert_allclose(rigid._residual_norms(points, pixels, PROJ, center, x),
                               np.hypot(*(project(moved) - pixels).T), rtol=1e-12)


def test_robust_sigma_is_the_pixel_noise_and_a_minority_of_outliers_barely_moves_it():
    points, _ = scene(2000, seed=7)
    x = np.r_[0.1, 0.2, -0.1, 0.2, 0.0, 0.0]  # translation entries unlike the rotation's
    center = points.mean(0)
    moved = (points - center) @ Rotation.from_rotvec(x[:3]).as_matrix().T + center + x[3:]
    assert rigid._robust_sigma(points, project(moved), PROJ, center, x) < 1e-12  # the exact motion: no residual
    rng = np.random.default_rng(3)
    pixels = project(moved) + rng.normal(0.0, 0.3, size=(2000, 2))
    assert rigid._robust_sigma(points, pixels, PROJ, center, x) == pytest.approx(0.3, rel=0.05)
    pixels[:200] += 20.0  # 10 % gross outliers: the median absolute deviation grows by about 13 %
    assert rigid._robust_sigma(points, pixels, PROJ, center, x) == pytest.approx(0.3 * 1.13, rel=0.05)


def exact_scene() -> np.ndarray:
    """16 points on a 1/64 m grid 1 m ahead: with PROJ's integer entries every projection, the centroid and the
    zero-motion prediction are exact in float64, so the zero motion fits their projections with cost exactly 0."""
    grid = np.array([[i, j, k] for i in (-2, -1, 1, 2) for j in (-1, 1) for k in (0, 1)], dtype=np.float64)
    return grid / 64 + [0.0, 0.0, 1.0]


def test_levenberg_marquardt_gives_up_when_no_step_lowers_the_cost_once_damping_passes_1e12(monkeypatch):
    points = exact_scene()
    evaluations = []
    monkeypatch.setattr(rigid, "so3_exp", lambda w: evaluations.append(w) or so3_exp(w))
    x = rigid._levenberg_marquardt(points, project(points), PROJ, points.mean(0), 1.0, np.zeros(6), np.zeros(6), 30)
    np.testing.assert_array_equal(x, np.zeros(6))
    assert len(evaluations) == 1 + 20  # the start, then one try per damping 1e-6, 1e-5, ..., 1e13 (x 10 each)


def noisy_problem(noise_px: float = 0.5) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Points (40, 3), pixels, centre and the true motion x of a 0.4 rad, 2 cm motion seen with pixel noise."""
    points, _ = scene()
    x_true = np.r_[0.3, -0.2, 0.1, 0.02, 0.01, -0.01]
    center = points.mean(0)
    moved = (points - center) @ so3_exp(x_true[:3]).T + center + x_true[3:]
    pixels = project(moved) + np.random.default_rng(4).normal(0, noise_px, size=(len(points), 2))
    return points, pixels, center, x_true


def count_iterations(monkeypatch) -> list:
    """Each Levenberg-Marquardt iteration evaluates the left Jacobian once: the list grows by one per iteration."""
    iterations = []
    monkeypatch.setattr(rigid, "so3_left_jacobian", lambda w: iterations.append(w) or so3_left_jacobian(w))
    return iterations


def test_levenberg_marquardt_stops_when_a_step_lowers_the_cost_by_less_than_1e10_of_it(monkeypatch):
    points, pixels, center, _ = noisy_problem()
    optimum = least_squares(map_cost_residuals(points, pixels, center, 0.25, np.zeros(6)), np.zeros(6), method="lm",
                            xtol=1e-15, ftol=1e-15, gtol=1e-15).x
    start = optimum + 3e-8 * np.r_[1.0, -1.0, 1.0, 1.0, 1.0, -1.0]  # a step of 3e-8 (> 1e-8) gains 4e-11 of the cost
    iterations = count_iterations(monkeypatch)
    x = rigid._levenberg_marquardt(points, pixels, PROJ, center, 0.25, np.zeros(6), start, 30)
    assert len(iterations) == 1
    assert np.abs(x - start).max() > 1e-8 and np.abs(x - optimum).max() < 0.2 * 3e-8  # it took the step


def test_levenberg_marquardt_stops_when_its_step_is_below_1e8(monkeypatch):
    points, x_true = scene()
    center = points.mean(0)
    pixels = project((points - center) @ so3_exp(x_true[:3]).T + center + x_true[3:])  # clean: the cost falls to ~0
    iterations = count_iterations(monkeypatch)
    x = rigid._levenberg_marquardt(points, pixels, PROJ, center, 1.0, np.zeros(6), x_true + 3e-9, 30)
    assert len(iterations) == 1
    np.testing.assert_allclose(x, x_true, atol=1e-13, rtol=0)


def test_levenberg_marquardt_converges_quadratically_from_zero_motion_on_clean_data():
    """Gauss-Newton with the exact Jacobian (damping 1e-6 at the start): the error squares at each iteration."""
    points, _ = scene()
    center = points.mean(0)
    x_true = np.r_[0.3, -0.4, 0.2, 0.2, -0.1, 0.1]  # large enough for every entry of x to matter in the Jacobian
    pixels = project((points - center) @ so3_exp(x_true[:3]).T + center + x_true[3:])
    errors = [np.abs(rigid._levenberg_marquardt(points, pixels, PROJ, center, 1.0, np.zeros(6), np.zeros(6), k)
                     - x_true).max() for k in range(1, 6)]
    assert errors[1] < 0.02 and errors[2] < 1e-4 and errors[3] < 1e-8 and errors[4] < 1e-14, errors


def test_levenberg_marquardt_reaches_the_map_optimum_from_a_start_beyond_it():
    points, pixels, center, x_true = noisy_problem()
    precision = np.r_[np.full(3, 0.02**-2), np.full(3, 0.004**-2)]
    reference = least_squares(map_cost_residuals(points, pixels, center, 0.25, precision), np.zeros(6), method="lm",
                              xtol=1e-15, ftol=1e-15, gtol=1e-15).x
    ours = rigid._levenberg_marquardt(points, pixels, PROJ, center, 0.25, precision, 1.5 * x_true, 30)
    np.testing.assert_allclose(ours, reference, atol=1e-7, rtol=0)


@pytest.mark.parametrize("x_true", [np.r_[2.5, 0.5, 0.3, 0.0, 0.0, 0.0], np.r_[0.1, 0.1, 0.1, 0.0, 0.0, -0.6]])
def test_levenberg_marquardt_damps_the_steps_that_overshoot_and_still_converges(monkeypatch, x_true):
    """A 2.6 rad turn, or a move 0.6 m towards the camera, from zero motion: some Gauss-Newton steps raise the
    cost, are refused and retried with more damping (more evaluations than iterations), and the fit converges."""
    points, _ = scene()
    center = points.mean(0)
    pixels = project((points - center) @ so3_exp(x_true[:3]).T + center + x_true[3:])
    iterations = count_iterations(monkeypatch)
    evaluations = []
    monkeypatch.setattr(rigid, "so3_exp", lambda w: evaluations.append(w) or so3_exp(w))
    x = rigid._levenberg_marquardt(points, pixels, PROJ, center, 1.0, np.zeros(6), np.zeros(6), 30)
    np.testing.assert_allclose(x, x_true, atol=1e-12, rtol=0)
    assert len(evaluations) > len(iterations) + 2


def test_pnp_accepts_exactly_the_minimum_number_of_points():
    points, x = scene(MIN_POINTS, seed=5)
    rotation, translation = rigid._params_to_world(x, points.mean(0))
    fit = fit_object_motion(points, project(points @ rotation.T + translation), PROJ, solver="pnp", prior=False,
                            reselect_inliers=False)
    assert fit.inliers.all()
    np.testing.assert_allclose(fit.rotation, rotation, atol=1e-6)


def test_pnp_without_an_agreeing_subset_is_refused_by_name():
    points, _ = scene(12, seed=2)
    pixels = np.random.default_rng(0).uniform(0, 64, size=(12, 2))
    with pytest.raises(ValueError, match=r"^PnP found no motion that 4 or more of 12 correspondences agree on$"):
        fit_object_motion(points, pixels, PROJ, solver="pnp")


def test_pnp_ransac_draws_as_many_hypotheses_as_it_is_given():
    """40 % outliers: one SQPnP hypothesis rarely finds the motion, the default 100 always do."""
    found = {1: 0, 100: 0}
    for seed in range(5):
        rng = np.random.default_rng(seed)
        points, x = scene(40, seed=seed)
        rotation, translation = rigid._params_to_world(x, points.mean(0))
        pixels = project(points @ rotation.T + translation)
        bad = rng.random(40) < 0.4
        pixels[bad] += rng.uniform(5, 20, (bad.sum(), 2)) * rng.choice([-1, 1], (bad.sum(), 2))
        for iterations in found:
            try:
                fit_object_motion(points, pixels, PROJ, solver="pnp", ransac_iterations=iterations)
                found[iterations] += 1
            except ValueError as error:
                assert str(error).startswith("PnP found no motion")
    assert found[100] == 5 and found[1] <= 2, found


def seed_sensitive_problem() -> tuple[np.ndarray, np.ndarray]:
    """0.4 px noise against the 0.5 px similarity threshold: which points RANSAC keeps depends on its draws."""
    points, x = scene(60, seed=8)
    rotation, translation = rigid._params_to_world(x, points.mean(0))
    return points, project(points @ rotation.T + translation) + np.random.default_rng(5).normal(0, 0.4, (60, 2))


def test_fits_are_reproducible_from_the_seed_and_the_default_seed_is_zero():
    points, pixels = seed_sensitive_problem()
    fits = {seed: fit_object_motion(points, pixels, PROJ, rng=seed, options=rigid.SOLVER_PRESETS["reference"])
            for seed in (0, 3, 4)}
    assert (fits[3].inliers != fits[4].inliers).any()  # the seed matters here ...
    again = fit_object_motion(points, pixels, PROJ, rng=3, options=rigid.SOLVER_PRESETS["reference"])
    np.testing.assert_array_equal(again.inliers, fits[3].inliers)  # ... and the same seed gives the same fit
    np.testing.assert_array_equal(again.translation, fits[3].translation)
    default = fit_object_motion(points, pixels, PROJ, options=rigid.SOLVER_PRESETS["reference"])
    np.testing.assert_array_equal(default.inliers, fits[0].inliers)
    np.testing.assert_array_equal(default.translation, fits[0].translation)


def test_keyword_overrides_replace_the_fields_of_the_options():
    points, pixels = seed_sensitive_problem()
    overridden = fit_object_motion(points, pixels, PROJ, options=FitOptions(), prior=False, reselect_inliers=False)
    explicit = fit_object_motion(points, pixels, PROJ, options=rigid.SOLVER_PRESETS["reference"])
    default = fit_object_motion(points, pixels, PROJ)
    np.testing.assert_array_equal(overridden.translation, explicit.translation)
    assert np.abs(default.translation - explicit.translation).max() > 1e-4


def test_pnp_inliers_are_opencvs_sqpnp_ransac_at_999_per_mille_confidence():
    rng = np.random.default_rng(2)  # 0.2 px noise and 20 % outliers: stopping at 99 % confidence keeps one point fewer
    points = rng.uniform([-0.05, -0.05, 0.95], [0.05, 0.05, 1.05], size=(40, 3))
    pixels = project(points) + rng.normal(0, 0.2, (40, 2))
    bad = rng.random(40) < 0.2
    pixels[bad] += rng.uniform(5, 20, (bad.sum(), 2)) * rng.choice([-1, 1], (bad.sum(), 2))
    _, _, inliers = rigid._pnp(points, pixels, PROJ, FitOptions(solver="pnp"))
    found = {}
    for confidence in (0.99, 0.999):
        _, _, _, idx = cv2.solvePnPRansac(points, pixels, PROJ[:, :3], None, iterationsCount=100, reprojectionError=0.5,
                                          confidence=confidence, flags=cv2.SOLVEPNP_SQPNP)
        found[confidence] = set(idx.ravel().tolist())
    assert found[0.99] != found[0.999]
    assert set(np.flatnonzero(inliers).tolist()) == found[0.999]


def map_fit(points, pixels, center, noise_var, precision):
    """scipy's least-squares optimum of the MAP cost from zero motion."""
    return least_squares(map_cost_residuals(points, pixels, center, noise_var, precision), np.zeros(6), method="lm",
                         xtol=1e-15, ftol=1e-15, gtol=1e-15).x


def documented_fit(points, pixels, options):
    """`fit_object_motion` as FitOptions documents it, with scipy's optimiser: similarity-RANSAC inliers, a fit at
    the noise floor, the pixel noise from its residuals (1.4826 x median absolute residual), optionally the inliers
    of that rigid motion (residual below max(threshold, 3.5 sigma)), then the MAP fit with that noise."""
    inliers = rigid.similarity_inliers(project(points), pixels, options.ransac_iterations,
                                       options.ransac_threshold_px, np.random.default_rng(0))
    precision = rigid._prior_precision(options)
    floor_var = options.noise_floor_px**2
    center = points[inliers].mean(0)
    x = map_fit(points[inliers], pixels[inliers], center, floor_var, precision)
    rotation, translation = rigid._params_to_world(x, center)
    residuals = project(points @ rotation.T + translation) - pixels
    sigma = 1.4826 * np.median(np.abs(residuals))
    if options.reselect_inliers:
        inliers = np.hypot(*residuals.T) < max(options.ransac_threshold_px, 3.5 * sigma)
        center = points[inliers].mean(0)
    if options.reselect_inliers or options.prior:
        noise_var = max(sigma**2, floor_var) if options.prior else floor_var
        x = map_fit(points[inliers], pixels[inliers], center, noise_var, precision)
        rotation, translation = rigid._params_to_world(x, center)
    return rotation, translation, inliers


@pytest.mark.parametrize(("noise_px", "overrides"), [
    (0.3, {}),  # the default: reselection and the prior weighed by the measured noise
    (0.3, {"reselect_inliers": False}),  # the prior alone
    (0.0, {"noise_floor_px": 0.3}),  # clean data: the prior weighed by the noise floor
])
def test_fit_is_the_documented_estimator(noise_px, overrides):
    rng = np.random.default_rng(9)
    points, x_true = scene(80, seed=9)
    rotation, translation = rigid._params_to_world(x_true * 3, points.mean(0))  # beyond the prior's scale
    pixels = project(points @ rotation.T + translation) + rng.normal(0, noise_px, (80, 2))
    pixels[:10] += rng.uniform(3, 15, (10, 2)) * rng.choice([-1, 1], (10, 2))  # outliers ...
    pixels[10:16] += 1.25 * np.c_[np.cos(np.arange(6)), np.sin(np.arange(6))]  # ... and points 1.25 px off
    options = replace(FitOptions(), **overrides)
    fit = fit_object_motion(points, pixels, PROJ, options=options)
    rotation, translation, inliers = documented_fit(points, pixels, options)
    np.testing.assert_array_equal(fit.inliers, inliers)
    np.testing.assert_allclose(fit.rotation, rotation, atol=1e-7, rtol=0)  # LM stops at a 1e-10 relative gain
    np.testing.assert_allclose(fit.translation, translation, atol=1e-7, rtol=0)


def stepwise_fit(points, pixels, options):
    """`fit_object_motion` without reselection, step by step with its Levenberg-Marquardt (pinned against scipy
    above): the fit at the noise floor, then, with the prior and measured noise, the MAP fit, started from zero
    motion when the noise is over 10 x the floor (the clean-data fit may have run off) and from that fit below."""
    if options.solver == "pnp":
        rotation, translation, inliers = rigid._pnp(points, pixels, PROJ, options)
        start = rigid._world_to_params(rotation, translation, points[inliers].mean(0))
    else:
        inliers = rigid.similarity_inliers(project(points), pixels, options.ransac_iterations,
                                           options.ransac_threshold_px, np.random.default_rng(0))
        start = np.zeros(6)
    center, precision, floor_var = points[inliers].mean(0), rigid._prior_precision(options), options.noise_floor_px**2
    x = rigid._levenberg_marquardt(points[inliers], pixels[inliers], PROJ, center, floor_var, precision, start,
                                   options.max_iterations)
    rotation, translation = rigid._params_to_world(x, center)
    noise_var = max((1.4826 * np.median(np.abs(project(points @ rotation.T + translation) - pixels)))**2, floor_var)
    if options.prior and noise_var > floor_var:
        start = np.zeros(6) if noise_var > 100 * floor_var else x
        x = rigid._levenberg_marquardt(points[inliers], pixels[inliers], PROJ, center, noise_var, precision, start,
                                       options.max_iterations)
    return (*rigid._params_to_world(x, center), inliers)


@pytest.mark.parametrize(("noise_px", "overrides"), [
    (0.3, {}),  # noise 300 x the floor: the MAP fit starts from zero motion
    (0.004, {}),  # 4 x the floor: it starts from the fit at the floor
    (0.3, {"prior": False}),  # no prior: the fit at the floor is the answer
    (0.0, {"noise_floor_px": 0.05}),  # clean data: no noise above the floor, no second fit
    (0.004, {"solver": "pnp"}),  # PnP with the prior: the fit at the floor starts from PnP's motion
])
def test_one_iteration_fits_show_where_each_fit_starts(noise_px, overrides):
    """With one Levenberg-Marquardt iteration per fit the answer depends on every start and on which fits run."""
    rng = np.random.default_rng(10)
    points, x_true = scene(60, seed=10)
    rotation, translation = rigid._params_to_world(0.2 * x_true, points.mean(0))
    pixels = project(points @ rotation.T + translation) + rng.normal(0, noise_px, (60, 2))
    options = replace(FitOptions(), reselect_inliers=False, max_iterations=1, ransac_threshold_px=2.0, **overrides)
    fit = fit_object_motion(points, pixels, PROJ, options=options)
    rotation, translation, inliers = stepwise_fit(points, pixels, options)
    np.testing.assert_array_equal(fit.inliers, inliers)
    np.testing.assert_allclose(fit.rotation, rotation, atol=1e-14, rtol=0)
    np.testing.assert_allclose(fit.translation, translation, atol=1e-14, rtol=0)


@pytest.mark.parametrize("ratio", [99.5, 100.5])
def test_the_map_fit_starts_from_zero_motion_once_the_noise_variance_passes_100_floors(ratio):
    rng = np.random.default_rng(10)
    points, x_true = scene(60, seed=10)
    rotation, translation = rigid._params_to_world(0.2 * x_true, points.mean(0))
    pixels = project(points @ rotation.T + translation) + rng.normal(0, 0.004, (60, 2))
    options = FitOptions(reselect_inliers=False, max_iterations=1, ransac_threshold_px=2.0)
    fit = fit_object_motion(points, pixels, PROJ, options=options, prior=False)  # the fit at the noise floor
    sigma = 1.4826 * np.median(np.abs(project(fit.apply(points)) - pixels))
    options = replace(options, noise_floor_px=sigma / np.sqrt(ratio))  # noise variance `ratio` x the floor's
    fit = fit_object_motion(points, pixels, PROJ, options=options)
    rotation, translation, _ = stepwise_fit(points, pixels, options)
    np.testing.assert_allclose(fit.translation, translation, atol=1e-14, rtol=0)
    np.testing.assert_allclose(fit.rotation, rotation, atol=1e-14, rtol=0)


def similarity_pixels(src: np.ndarray, scale_rotation: complex, shift: complex) -> np.ndarray:
    """(N, 2) pixels under the 2-D similarity z -> scale_rotation z + shift (pixels as complex numbers u + iv)."""
    z = scale_rotation * (src[:, 0] + 1j * src[:, 1]) + shift
    return np.c_[z.real, z.imag]


def test_similarity_ransac_of_two_points_is_the_similarity_through_them():
    src = np.array([[10.0, 20.0], [30.0, 25.0]])
    dst = similarity_pixels(src, 1.1 * np.exp(0.3j), 4.0 - 2.0j)
    for seed in range(10):
        assert similarity_inliers(src, dst, 1, 0.5, np.random.default_rng(seed)).all()


def test_similarity_ransac_finds_a_third_of_points_that_agree_among_scattered_outliers():
    rng = np.random.default_rng(0)
    src = rng.uniform(0, 64, (60, 2))
    dst = rng.uniform(0, 64, (60, 2))  # outliers: anywhere ...
    dst[:20] = similarity_pixels(src[:20], 0.95 * np.exp(-0.2j), 3.0 + 1.0j)  # ... but 20 points on one similarity
    for seed in range(10):  # (each hypothesis pairs two independently drawn points)
        np.testing.assert_array_equal(similarity_inliers(src, dst, 100, 0.5, np.random.default_rng(seed)),
                                      np.arange(60) < 20)


def test_similarity_ransac_pairs_of_coincident_pixels_propose_no_motion():
    src = np.array([[10.0, 20.0], [10.0, 20.0], [10.0, 20.0], [30.0, 25.0]])  # three points on one viewing ray
    for seed in range(10):  # one hypothesis: half the draws are a coincident pair, the others the identity too
        assert similarity_inliers(src, src.copy(), 1, 0.5, np.random.default_rng(seed)).all()


@pytest.mark.parametrize(("offset_px", "winner"), [(0.4, "second"), (0.7, "first")])
def test_similarity_ransac_votes_count_the_points_within_the_threshold(offset_px, winner):
    """70 points on one similarity, 30 on a second and 100 at `offset_px` from the second in all directions: within
    the 0.5 px threshold they vote for it (130 against 70), beyond it they do not (30 against 70)."""
    for seed in range(3):
        rng = np.random.default_rng(seed)
        src = rng.uniform(0, 64, (200, 2))
        dst = np.r_[similarity_pixels(src[:70], 1.02 * np.exp(0.05j), 2.0 + 1.0j),
                    similarity_pixels(src[70:], 0.97 * np.exp(-0.08j), -3.0 + 2.0j)]
        angles = np.linspace(0, 2 * np.pi, 100, endpoint=False)
        dst[100:] += offset_px * np.c_[np.cos(angles), np.sin(angles)]
        inliers = similarity_inliers(src, dst, 100, 0.5, np.random.default_rng(seed))
        if winner == "first":
            np.testing.assert_array_equal(inliers, np.arange(200) < 70)
        else:
            assert inliers[70:].all() and not inliers[:70].any()



def test_similarity_ransac_points_exactly_at_the_threshold_are_not_inliers():
    src = np.full((8, 2), [10.0, 20.0])  # one viewing ray: every pair is coincident and proposes no motion
    dst = src + np.r_[np.zeros((4, 2)), [[0.5, 0.0], [-0.5, 0.0], [0.0, 0.5], [0.0, -0.5]]]  # 0.5 px: the threshold
    for seed in range(3):
        np.testing.assert_array_equal(similarity_inliers(src, dst, 10, 0.5, np.random.default_rng(seed)),
                                      np.arange(8) < 4)



@pytest.mark.parametrize("seed", range(4))
def test_pnp_returns_the_least_squares_reprojection_optimum_on_its_inliers(seed):
    """SQPnP's global solution lets OpenCV's LM refinement converge: the motion minimises the inliers' squared
    reprojection error to 1e-8 (an iterative PnP start leaves the same refinement 1e-7 short)."""
    rng = np.random.default_rng(seed)
    points = rng.uniform([-0.05, -0.05, 0.95], [0.05, 0.05, 1.05], size=(40, 3))
    pixels = project(points) + rng.normal(0, 0.2, (40, 2))
    bad = rng.random(40) < 0.2
    pixels[bad] += rng.uniform(5, 20, (bad.sum(), 2)) * rng.choice([-1, 1], (bad.sum(), 2))
    fit = fit_object_motion(points, pixels, PROJ, options=rigid.SOLVER_PRESETS["pnp"])
    inliers = fit.inliers

    def residuals(v):
        moved = points[inliers] @ Rotation.from_rotvec(v[:3]).as_matrix().T + v[3:]
        return (project(moved) - pixels[inliers]).ravel()

    start = np.r_[Rotation.from_matrix(fit.rotation).as_rotvec(), fit.translation]
    optimum = least_squares(residuals, start, method="lm", xtol=1e-15, ftol=1e-15, gtol=1e-15).x
    np.testing.assert_allclose(fit.rotation, Rotation.from_rotvec(optimum[:3]).as_matrix(), atol=1e-8, rtol=0)
    np.testing.assert_allclose(fit.translation, optimum[3:], atol=1e-8, rtol=0)


def test_rigid_reselection_drops_a_point_exactly_at_the_threshold():
    """15 points symmetric about (0, 0, 1) m and one more, all on a 1/64 m grid: with no motion every prediction
    is exact, the 15 fit with zero residual (noise estimate 0), and the 16th, 0.5 px off, is at the threshold."""
    pairs = np.array([[1, 0, 0], [0, 1, 0], [1, 1, 1], [2, -1, 1], [-1, 2, -1], [2, 2, 0], [1, -2, 2]]) / 64
    points = np.r_[[[0.0, 0.0, 1.0]], 1.0 * np.eye(3)[2] + pairs, 1.0 * np.eye(3)[2] - pairs, [[3 / 64, 0.0, 1.0]]]
    pixels = project(points)
    pixels[15, 0] += 0.5
    fit = fit_object_motion(points, pixels, PROJ, ransac_iterations=1)  # seed 0 draws two of the 15: no motion
    np.testing.assert_array_equal(fit.inliers, np.arange(16) < 15)
    np.testing.assert_array_equal(fit.rotation, np.eye(3))


@pytest.mark.parametrize(("depth", "refused"), [(1e-6, True), (2e-6, False)])
def test_levenberg_marquardt_counts_a_point_at_1e6_m_depth_as_behind_the_camera(depth, refused):
    """Points on the camera's z = 0 plane, centred on its origin, moved `depth` along z: every depth is exactly
    `depth` in float64, at or above the 1e-6 m the fit requires."""
    points = np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]]) / 64
    start = np.r_[0.0, 0.0, 0.0, 0.0, 0.0, depth]
    pixels = np.full((4, 2), 32.0)
    if refused:
        with pytest.raises(ValueError, match="^points are behind the camera at the initial motion$"):
            rigid._levenberg_marquardt(points, pixels, PROJ, points.mean(0), 1.0, np.zeros(6), start, 1)
    else:
        rigid._levenberg_marquardt(points, pixels, PROJ, points.mean(0), 1.0, np.zeros(6), start, 1)


def test_similarity_ransac_every_point_votes():
    """Three points that no similarity fits together: each pair is a hypothesis its two points alone support, so
    which pair wins depends only on the random voters, and over 20 seeds each pair wins at least once."""
    src = np.array([[10.0, 10.0], [40.0, 12.0], [20.0, 45.0]])
    dst = src + np.array([[0.0, 0.0], [5.0, -3.0], [-7.0, 4.0]])
    winners = {tuple(similarity_inliers(src, dst, 100, 0.5, np.random.default_rng(seed))) for seed in range(20)}
    assert winners == {(True, True, False), (True, False, True), (False, True, True)}


def test_similarity_ransac_draws_every_pair_equally_often():
    """One hypothesis per call on the three points above: over 300 seeds each pair is drawn a third of the time
    (binomial standard deviation 0.027)."""
    src = np.array([[10.0, 10.0], [40.0, 12.0], [20.0, 45.0]])
    dst = src + np.array([[0.0, 0.0], [5.0, -3.0], [-7.0, 4.0]])
    drawn = np.array([similarity_inliers(src, dst, 1, 0.5, np.random.default_rng(seed)) for seed in range(300)])
    frequencies = [np.mean(~drawn[:, left_out]) for left_out in range(3)]
    np.testing.assert_allclose(frequencies, 1 / 3, atol=0.08)


def test_similarity_ransac_pixels_1e9_apart_count_as_coincident():
    src = np.array([[0.0, 0.0], [1e-9, 0.0]])  # 1e-9 px apart: the tolerance, still a coincident pair
    dst = src + [3.0, 0.0]  # shifted 3 px: the pair's "no motion" explains neither point
    np.testing.assert_array_equal(similarity_inliers(src, dst, 1, 0.5, np.random.default_rng(0)), [False, False])
    src[1, 0] = 2e-9  # just beyond it the pair proposes the shift
    np.testing.assert_array_equal(similarity_inliers(src, src + [3.0, 0.0], 1, 0.5, np.random.default_rng(0)),
                                  [True, True])
