"""AVDC's navigation rules at their boundaries (AVDC_experiments `get_transforms_nav`, `transforms2actions`;
/work/shared/reference/anchors.md section 2.10): the reference's thresholds, the action thresholds of a point 1 m
ahead, the moving-pixel threshold, the fewer-than-10%-of-the-points stop, and the plan's motions against scipy's
least squares on the same points."""

import numpy as np
import pytest
from scenes import motion, plane_flows
from scipy.optimize import least_squares
from scipy.spatial.transform import Rotation

from lerobot_videoglue.camera import intrinsics, project
from lerobot_videoglue.correspondence.navigation import (
    NavigationThresholds,
    intrinsics_projection,
    motion_to_action,
    navigation_actions,
    scene_motions,
)
from lerobot_videoglue.correspondence.points import bilinear, inside, sample_mask, warp

SIZE = 64
K = intrinsics(90.0, SIZE, SIZE)  # iTHOR's 90-degree camera at 64x64: f = 32 px
PROJ = intrinsics_projection(K)
FACING = (np.array([0.0, 0.0, 1.0]), 2.0)  # a wall 2 m ahead, facing the camera
TILTED = (np.array([0.3, -0.2, 1.0]) / np.linalg.norm([0.3, -0.2, 1.0]), 2.0)


def flows_of(plane: tuple[np.ndarray, float], motions: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """Exact flows (T-1, 64, 64, 2) of the plane moved by each (4, 4) scene motion, and the first depth."""
    return plane_flows(PROJ, *plane, motions, (SIZE, SIZE))


def translation(x: float = 0.0, y: float = 0.0, z: float = 0.0) -> np.ndarray:
    return motion(np.eye(3), np.array([x, y, z]))


def test_the_default_thresholds_are_the_references():
    """|flow| > 1 px, 1000 points, >= 4 px inside, stop below 100 points, |p.x| > 0.2 m, Done within 1e-3."""
    assert NavigationThresholds() == NavigationThresholds(moving_threshold_px=1.0, num_points=1000, border_px=4.0,
                                                          min_fraction=0.1, turn_threshold_m=0.2, done_atol_m=1e-3)


def test_intrinsics_projection_is_k_with_a_zero_column():
    np.testing.assert_array_equal(PROJ, np.c_[K, np.zeros(3)])
    point = np.array([[0.4, -0.3, 2.0]])
    np.testing.assert_allclose(project(PROJ, point)[0], (point @ K.T)[:, :2] / 2.0, atol=1e-12)


@pytest.mark.parametrize("scene_motion, action", [
    (np.eye(4), "Done"),
    (translation(9e-4, -9e-4, 9e-4), "Done"),  # every coordinate of the point ahead within 1e-3
    (translation(x=1.2e-3), "MoveAhead"),
    (translation(z=-1.2e-3), "MoveAhead"),
    (translation(x=0.2), "MoveAhead"),  # the turn thresholds are strict
    (translation(x=0.2 + 1e-9), "RotateLeft"),
    (translation(x=-0.2), "MoveAhead"),
    (translation(x=-0.2 - 1e-9), "RotateRight"),
    (translation(y=0.5), "MoveAhead"),  # only the sideways coordinate turns
    (motion(Rotation.from_euler("y", 10, degrees=True).as_matrix(), np.array([0.03, 0, 0])), "RotateLeft"),
    (motion(Rotation.from_euler("y", 10, degrees=True).as_matrix(), np.array([0.02, 0, 0])), "MoveAhead"),
    (motion(Rotation.from_euler("y", -10, degrees=True).as_matrix(), np.array([-0.03, 0, 0])), "RotateRight"),
])
def test_motion_to_action_maps_the_point_one_metre_ahead(scene_motion, action):
    """p = R (0, 0, 1) + t: sin(10 deg) = 0.174 m plus the shift decides the turn."""
    assert motion_to_action(scene_motion) == action


def test_motion_to_action_uses_the_given_thresholds():
    wide = NavigationThresholds(turn_threshold_m=0.5, done_atol_m=0.01)
    assert motion_to_action(translation(x=0.3), wide) == "MoveAhead"
    assert motion_to_action(translation(x=-0.3), wide) == "MoveAhead"
    assert motion_to_action(translation(x=0.5 + 1e-9), wide) == "RotateLeft"
    assert motion_to_action(translation(0.009, 0.009, -0.009), wide) == "Done"


def reference_motion(points: np.ndarray, pixels: np.ndarray) -> np.ndarray:
    """scipy's least-squares reprojection fit X -> R X + t of (N, 3) camera points onto (N, 2) pixels."""
    def residuals(x):
        moved = points @ Rotation.from_rotvec(x[:3]).as_matrix().T + x[3:]
        return (project(PROJ, moved)[0] - pixels).ravel()

    x = least_squares(residuals, np.zeros(6), xtol=1e-15, ftol=1e-15, gtol=1e-15).x
    return motion(Rotation.from_rotvec(x[:3]).as_matrix(), x[3:])


def test_the_first_motion_is_the_least_squares_fit_of_the_sampled_points_without_a_prior():
    """Noisy flow of a tilted wall: the motion is scipy's plain least-squares fit on the same samples (the sample
    draw is the generator's first use), lifted with the bilinearly sampled depth; no prior pulls it to zero."""
    true = motion(Rotation.from_rotvec([0.01, 0.06, -0.02]).as_matrix(), np.array([0.05, -0.02, -0.1]))
    flows, depth = flows_of(TILTED, [true])
    flows = flows + np.random.default_rng(8).normal(0.0, 0.5, flows.shape).astype(np.float32)
    (fitted,) = scene_motions(flows, depth, K, rng=np.random.default_rng(9))
    uv = sample_mask(np.linalg.norm(flows[0], axis=-1) > 1.0, 1000, np.random.default_rng(9))
    landed = warp(flows[0], uv)
    keep = inside(landed, (SIZE, SIZE), 4.0)
    points = np.linalg.solve(K, np.c_[uv, np.ones(len(uv))].T).T * bilinear(depth, uv)[:, None]
    np.testing.assert_allclose(fitted, reference_motion(points[keep], landed[keep]), atol=1e-7)
    assert np.abs(fitted[:3, 3] - true[:3, 3]).max() < 0.02  # and near the true motion


def test_every_motion_of_a_tilted_wall_is_recovered_from_its_exact_flow():
    truths = [motion(Rotation.from_rotvec([0.02, -0.05, 0.01]).as_matrix(), np.array([0.04, 0.01, -0.15])),
              motion(Rotation.from_rotvec([-0.01, 0.03, 0.02]).as_matrix(), np.array([-0.02, 0.03, -0.1]))]
    flows, depth = flows_of(TILTED, truths)
    fitted = scene_motions(flows, depth, K)
    assert len(fitted) == 2
    for got, true in zip(fitted, truths, strict=True):  # bilinear flow and depth of a tilted plane: 1e-5 off
        np.testing.assert_allclose(got, true, atol=5e-5)
    np.testing.assert_array_equal(scene_motions(flows, depth, K, rng=0), fitted)  # the default seed is 0
    generator = scene_motions(flows, depth, K, rng=np.random.default_rng(4))
    np.testing.assert_array_equal(scene_motions(flows, depth, K, rng=4), generator)  # a seed or its generator


def test_pixels_moving_exactly_the_threshold_are_not_sampled():
    """Half the image moves 1.0 px exactly (not more than the threshold); the other half is the wall shifted by
    8 px. Only the second half is sampled, so its motion comes back (but for the few samples within half a pixel
    of the seam, whose flow mixes both halves)."""
    shift = translation(x=0.5)  # 0.5 m at 2 m with f = 32 px: 8 px to the right
    flows, depth = flows_of(FACING, [shift])
    flows[0, :, SIZE // 2:] = [0.6, 0.8]  # |(0.6, 0.8)| = 1.0

    def error(thresholds: NavigationThresholds) -> float:
        return np.abs(scene_motions(flows, depth, K, thresholds)[0] - shift).max()

    assert error(NavigationThresholds()) < 0.005
    assert error(NavigationThresholds(moving_threshold_px=0.5)) > 0.1  # the 1 px half sampled too
    assert scene_motions(np.ones_like(flows) * [0.6, 0.8], depth, K) == []
    assert scene_motions(flows, depth, K, NavigationThresholds(moving_threshold_px=9.0)) == []


def test_the_plan_stops_when_fewer_than_the_minimum_fraction_of_points_stay_inside():
    """The wall shifts 8 px right, then stays. With 1024 points (so the fraction times the count is exact), exactly
    `kept` stay >= 4 px inside: a minimum of `kept` points gives both motions, `kept + 1` none."""
    flows, depth = flows_of(FACING, [translation(x=0.5), np.eye(4)])
    uv = sample_mask(np.ones((SIZE, SIZE), bool), 1024, np.random.default_rng(0))
    kept = int(inside(uv + [8.0, 0.0], (SIZE, SIZE), 4.0).sum())
    assert 100 < kept < 1024

    def motions(minimum: int) -> list[np.ndarray]:
        return scene_motions(flows, depth, K, NavigationThresholds(num_points=1024, min_fraction=minimum / 1024))

    first, second = motions(kept)
    np.testing.assert_allclose(first, translation(x=0.5), atol=1e-6)
    np.testing.assert_allclose(second, np.eye(4), atol=1e-6)
    assert motions(kept + 1) == []
    wider = NavigationThresholds(num_points=1024, min_fraction=kept / 1024, border_px=4.5)  # fewer stay inside
    assert scene_motions(flows, depth, K, wider) == []
    # Points near the right edge that move 1.5 px (not 8) land inside, but the fitted motion carries them out:
    # dropped after the fit, the rest are too few to go on.
    stuck = flows.copy()
    stuck[0, :, SIZE - 12:] = [1.5, 0.0]
    landed = int(inside(warp(stuck[0], uv), (SIZE, SIZE), 4.0).sum())
    assert landed > kept + 20
    assert len(scene_motions(stuck, depth, K, NavigationThresholds(num_points=1024, min_fraction=landed / 1024))) == 1


def test_fitted_points_carried_into_the_border_are_dropped_for_good():
    """A band of pixels moves 2 px where the rest moves 8: they land inside, but the fitted 8 px motion carries
    them into the 4 px border. They are dropped there even though the next flow (4 px back) would bring them in,
    so with a minimum of all landed points but half the band's the plan stops after its first motion."""
    flows, depth = flows_of(FACING, [translation(x=0.5), translation(x=-0.25)])
    flows[0, :, 52:55] = [2.0, 0.0]
    uv = sample_mask(np.ones((SIZE, SIZE), bool), 1024, np.random.default_rng(0))
    landed = inside(warp(flows[0], uv), (SIZE, SIZE), 4.0)
    band = int((landed & (uv[:, 0] > 51.5) & (uv[:, 0] < 54.5)).sum())
    thresholds = NavigationThresholds(num_points=1024, min_fraction=(landed.sum() - band // 2) / 1024)
    assert len(scene_motions(flows, depth, K, thresholds)) == 1
    assert len(scene_motions(flows, depth, K, NavigationThresholds(num_points=1024, min_fraction=0.5))) == 2


def test_the_actions_follow_the_generator_and_the_default_seed_of_the_motions():
    """On a turn right at the 0.2 m threshold, with noisy flow, the sampled points decide the action."""
    flows, depth = flows_of(FACING, [translation(x=0.2)])
    flows = flows + np.random.default_rng(0).normal(0.0, 1.0, flows.shape).astype(np.float32)

    def action(rng) -> str:
        (scene_motion,) = scene_motions(flows, depth, K, rng=rng)
        return motion_to_action(scene_motion)

    assert {action(seed) for seed in range(2)} == {"MoveAhead", "RotateLeft"}
    assert navigation_actions(flows, depth, K) == [action(0)]
    for seed in range(2):
        generator = np.random.default_rng(seed)
        assert navigation_actions(flows, depth, K, rng=generator) == [action(seed)]
        assert generator.bit_generator.state != np.random.default_rng(seed).bit_generator.state  # it was drawn from


def test_the_actions_end_at_the_first_done():
    ahead = translation(z=-0.25)  # the camera moves 0.25 m toward the wall
    flows, depth = flows_of(FACING, [ahead, np.eye(4), ahead])
    assert navigation_actions(flows, depth, K) == ["MoveAhead", "Done"]
    assert navigation_actions(flows[:1], depth, K) == ["MoveAhead"]
    assert navigation_actions(flows[:1], depth, K, NavigationThresholds(done_atol_m=0.3)) == ["Done"]
