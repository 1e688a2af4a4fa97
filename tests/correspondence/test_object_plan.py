"""AVDC's object plan on scenes with exact flow: the chained subgoals of a known motion end at the right 3-D point,
also when the video is smaller than the depth image; flow that disagrees is dropped; bad input is refused."""

import numpy as np
import pytest
from scenes import about, look_at, plane_flows

from lerobot_videoglue.camera import camera_center, resize_camera_matrix
from lerobot_videoglue.correspondence import object_plan
from lerobot_videoglue.correspondence.object_plan import (
    ObjectPlan,
    pixel_share_weights,
    plan_consistency,
    plan_object_motion,
)
from lerobot_videoglue.correspondence.rigid import so3_exp

CAMERA = look_at(np.array([1.2, -0.6, 1.1]), np.array([0.0, 0.7, 0.1]))
NORMAL = np.array([0.6, -0.6, 0.5]) / np.linalg.norm([0.6, -0.6, 0.5])  # a face turned toward the camera
CENTER = np.array([0.0, 0.7, 0.1])


def scene(size: int = 128, steps: int = 7):
    """A plane patch (the object) rotating about and moving with its centre; exact flows, first-frame depth,
    its mask, and the true per-step motions."""
    motions, center = [], CENTER.copy()
    for _ in range(steps):
        m = about(center, so3_exp(np.array([0.0, 0.05, 0.08])), np.array([0.01, -0.008, 0.012]))
        motions.append(m)
        center = m[:3, :3] @ center + m[:3, 3]
    proj = resize_camera_matrix(CAMERA, (128, 128), (size, size))
    flows, depth = plane_flows(proj, NORMAL, NORMAL @ CENTER, motions, (size, size))
    rows, cols = np.mgrid[0:size, 0:size] * (128 / size)
    mask = (np.abs(cols - 64) < 10) & (np.abs(rows - 64) < 8)
    return flows, depth, mask, np.stack(motions)


def chain(point: np.ndarray, motions: np.ndarray) -> np.ndarray:
    for m in motions:
        point = m[:3, :3] @ point + m[:3, 3]
    return point


def test_chained_plan_of_a_known_motion_ends_at_the_right_point():
    flows, depth, mask, motions = scene()
    frames = np.zeros((1, 128, 128, 3), np.uint8)  # precomputed flows: the current frame is enough
    plan = plan_object_motion(frames, depth, mask, CAMERA, flows, rng=0)
    assert plan.subgoals.shape == (8, 3) and plan.lost_at is None
    np.testing.assert_allclose(plan.subgoals[0], plan.grasp_point)
    np.testing.assert_allclose(plan.subgoals[-1], chain(plan.grasp_point, motions), atol=1e-4)
    np.testing.assert_allclose(plan.motions, motions, atol=2e-4)
    # The grasp point lies on the object (the plane, inside the patch near its middle).
    assert abs(NORMAL @ plan.grasp_point - NORMAL @ CENTER) < 1e-3
    assert np.linalg.norm(plan.grasp_point - CENTER) < 0.03
    assert (~np.isnan(plan.tracks[-1, :, 0])).all()  # exact flow: no point dropped
    assert set(plan.timing.as_dict()) == {"flow_s", "tracking_s", "fit_s", "total_s"}


def test_plan_on_a_video_smaller_than_the_depth_image():
    flows64, _, _, motions = scene(size=64)
    _, depth, mask, _ = scene(size=128)
    plan = plan_object_motion(np.zeros((8, 64, 64, 3), np.uint8), depth, mask, CAMERA, flows64, rng=0)
    np.testing.assert_allclose(plan.subgoals[-1], chain(plan.grasp_point, motions), atol=5e-4)
    np.testing.assert_allclose(plan.camera_matrix, resize_camera_matrix(CAMERA, (128, 128), (64, 64)))
    assert plan.tracks.max() < 64 and plan.grasp_pixel.max() < 64


def test_points_whose_flow_disagrees_are_dropped_for_good():
    flows, depth, mask, motions = scene()
    flows[2, :, :64] += 6.0  # the left half of the object "moves" 6 px more in step 2
    plan = plan_object_motion(np.zeros((1, 128, 128, 3), np.uint8), depth, mask, CAMERA, flows, rng=0)
    left, right = plan.tracks[0, :, 0] < 63, plan.tracks[0, :, 0] > 65
    assert np.isnan(plan.tracks[3:, left, 0]).all() and not np.isnan(plan.tracks[-1, right, 0]).any()
    np.testing.assert_allclose(plan.subgoals[-1], chain(plan.grasp_point, motions), atol=1e-3)


def test_covered_points_are_dropped_or_ride_along_with_the_object():
    flows, depth, mask, motions = scene()
    frames = np.full((8, 128, 128, 3), 200, np.uint8)
    frames[4:, :, :64] = 20  # from frame 4 on, something dark covers the left half
    dropped = plan_object_motion(frames, depth, mask, CAMERA, flows, rng=0, max_color_change=60.0)
    left = dropped.tracks[0, :, 0] < 60
    assert not np.isnan(dropped.tracks[3, left, 0]).any() and np.isnan(dropped.tracks[4:, left, 0]).all()
    carried = plan_object_motion(frames, depth, mask, CAMERA, flows, rng=0, max_color_change=60.0,
                                 carry_hidden=True)
    assert not np.isnan(carried.tracks[-1, :, 0]).any()  # hidden, not lost: they follow the fitted motion
    np.testing.assert_allclose(carried.subgoals[-1], chain(carried.grasp_point, motions), atol=1e-4)
    unchecked = plan_object_motion(frames, depth, mask, CAMERA, flows, rng=0)
    assert not np.isnan(unchecked.tracks[-1, :, 0]).any()


def test_a_step_with_the_object_hidden_repeats_the_previous_motion():
    flows, depth, mask, _ = scene()
    frames = np.full((8, 128, 128, 3), 200, np.uint8)
    frames[3] = 20  # frame 3 shows nothing of the object
    plan = plan_object_motion(frames, depth, mask, CAMERA, flows, rng=0, max_color_change=60.0, carry_hidden=True)
    assert plan.lost_at == 2 and plan.fits[2] is None and plan.fits[3] is not None
    np.testing.assert_allclose(plan.motions[2], plan.motions[1])
    stopped = plan_object_motion(frames, depth, mask, CAMERA, flows, rng=0, max_color_change=60.0)
    assert stopped.lost_at == 2 and all(f is None for f in stopped.fits[2:])
    np.testing.assert_allclose(stopped.motions[2:], np.tile(np.eye(4), (5, 1, 1)))


def test_a_small_object_on_a_still_background_reads_its_own_flow_with_the_nearest_lookup():
    """The simulator's flow of an 11 x 7 pixel object: its motion (about 1.5 px) on its pixels, zero on the background
    around it. The nearest read moves the grasp point to within millimetres; a bilinear read blends the background's
    zero in at the object's edge and misses by centimetres."""
    m = about(CENTER, so3_exp(np.array([0.0, 0.05, 0.08])), np.array([0.04, -0.032, 0.048]))
    flows, depth = plane_flows(CAMERA, NORMAL, NORMAL @ CENTER, [m], (128, 128))
    rows, cols = np.mgrid[0:128, 0:128]
    mask = (np.abs(cols - 64) < 6) & (np.abs(rows - 64) < 4)
    flows = np.where(mask[None, ..., None], flows, 0.0).astype(np.float32)
    frames = np.zeros((1, 128, 128, 3), np.uint8)
    error = {}
    for lookup in ("nearest", "bilinear"):
        plan = plan_object_motion(frames, depth, mask, CAMERA, flows, rng=0, consistency_px=None, flow_lookup=lookup)
        error[lookup] = np.linalg.norm(plan.subgoals[1] - chain(plan.grasp_point, m[None]))
    assert error["nearest"] < 0.003 and error["bilinear"] > 0.01, error


def test_points_in_one_pixel_share_its_weight():
    uv = np.array([[2.1, 3.9], [2.9, 3.1], [3.0, 3.5], [10.0, 10.0], [2.5, 3.0], [-0.5, 0.2]])
    np.testing.assert_allclose(pixel_share_weights(uv), [1 / 3, 1 / 3, 1.0, 1.0, 1 / 3, 1.0])


def test_pixel_weights_are_what_each_step_fits_with(monkeypatch):
    """With `point_weights="pixel"` every fit gets the pixel-share weights of the points it fits, whose sum is the
    number of flow pixels those points read; without, none."""
    flows, depth, mask, _ = scene()
    seen = []

    def spy(points, pixels, proj, weights=None, **kwargs):
        seen.append(weights)
        return fit(points, pixels, proj, weights=weights, **kwargs)

    fit = object_plan.fit_object_motion
    monkeypatch.setattr(object_plan, "fit_object_motion", spy)
    frames = np.zeros((1, 128, 128, 3), np.uint8)
    plan = plan_object_motion(frames, depth, mask, CAMERA, flows, rng=0, point_weights="pixel")
    assert len(seen) == 7
    for k, weights in enumerate(seen):
        pixels = np.floor(plan.tracks[k][np.isfinite(plan.tracks[k, :, 0])])
        np.testing.assert_allclose(weights, pixel_share_weights(plan.tracks[k][np.isfinite(plan.tracks[k, :, 0])]))
        assert weights.sum() == pytest.approx(len(np.unique(pixels, axis=0)))
    assert seen[0].sum() < 0.5 * len(seen[0])  # 500 points on a 20 x 16 pixel patch: many share a pixel
    seen.clear()
    plan_object_motion(frames, depth, mask, CAMERA, flows, rng=0)
    assert seen == [None] * 7
    with pytest.raises(ValueError, match="point_weights must be None or one of \\('pixel',\\), got 'point'"):
        plan_object_motion(frames, depth, mask, CAMERA, flows, point_weights="point")


def test_pixel_weights_keep_a_small_objects_motion_along_the_viewing_ray_from_following_the_flows_noise():
    """A 35-pixel object moving mostly along the viewing ray, its flow with 0.3 px of noise per pixel: 500 samples
    counted as 500 measurements outweigh the small-motion prior and the plan follows the noise along the ray,
    where the pixels barely see the motion; counted as the 35 pixels they read, the prior holds it."""
    ray = CENTER - camera_center(CAMERA)
    ray /= np.linalg.norm(ray)
    motions = [about(CENTER, np.eye(3), 0.012 * ray + np.array([0.004, 0.0, 0.0]))] * 6
    flows, depth = plane_flows(CAMERA, NORMAL, NORMAL @ CENTER, motions, (128, 128))
    rows, cols = np.mgrid[0:128, 0:128]
    mask = (np.abs(cols - 64) < 4) & (np.abs(rows - 64) < 3)
    errors = {}
    for weights in (None, "pixel"):
        errors[weights] = []
        for seed in range(12):
            noisy = flows + np.random.default_rng(seed).normal(0, 0.3, flows.shape).astype(np.float32)
            plan = plan_object_motion(np.zeros((1, 128, 128, 3), np.uint8), depth, mask, CAMERA, noisy, rng=seed,
                                      consistency_px=None, flow_lookup="nearest", point_weights=weights)
            errors[weights].append(np.linalg.norm(plan.subgoals[-1] - chain(plan.grasp_point, np.stack(motions))))
    assert np.mean(errors["pixel"]) < 0.7 * np.mean(errors[None]), errors


def test_a_plan_moves_with_a_new_grasp_point_and_checks_its_inputs():
    motions = np.tile(np.eye(4), (3, 1, 1))
    motions[:, :3, 3] = [0.0, 0.0, 0.05]
    plan = ObjectPlan.from_motions(np.zeros(3), motions)
    np.testing.assert_allclose(plan.subgoals[:, 2], [0.0, 0.05, 0.1, 0.15])
    assert plan.displacement_m == pytest.approx(0.15)
    np.testing.assert_allclose(plan.with_grasp_point(np.ones(3)).subgoals[-1], [1.0, 1.0, 1.15])
    flows, depth, mask, _ = scene()
    with pytest.raises(ValueError, match="empty"):
        plan_object_motion(np.zeros((1, 128, 128, 3), np.uint8), depth, np.zeros_like(mask), CAMERA, flows)
    with pytest.raises(ValueError, match="flows must be"):
        plan_object_motion(np.zeros((1, 64, 64, 3), np.uint8), depth, mask, CAMERA, flows)


def test_consistency_ranks_a_rigid_video_above_a_torn_one_and_a_lost_one_last():
    flows, depth, mask, _ = scene()
    frame = np.zeros((1, 128, 128, 3), np.uint8)
    rigid = plan_object_motion(frame, depth, mask, CAMERA, flows, rng=0)
    torn_flows = flows.copy()
    torn_flows[2, :, :64] += 6.0  # half the object tears away: those points are dropped, the rest fits
    torn = plan_object_motion(frame, depth, mask, CAMERA, torn_flows, rng=0)
    noisy_flows = flows + np.random.default_rng(0).normal(0.0, 0.3, flows.shape).astype(np.float32)
    noisy = plan_object_motion(frame, depth, mask, CAMERA, noisy_flows, rng=0)
    lost_flows = flows.copy()
    lost_flows[3:] = 500.0  # everything leaves the image after step 3
    lost = plan_object_motion(frame, depth, mask, CAMERA, lost_flows, rng=0)
    scores = {name: plan_consistency(plan) for name, plan in
              (("rigid", rigid), ("torn", torn), ("noisy", noisy), ("lost", lost))}
    assert scores["rigid"][0] == 1.0 and scores["rigid"][1] > -1e-3  # every point kept, zero reprojection
    assert 0.3 < scores["torn"][0] < 0.7 and scores["lost"][0] == 0.0
    assert scores["noisy"][1] < -0.1  # the same points kept or fewer, each step fitted worse
    assert sorted(scores, key=scores.__getitem__, reverse=True) == ["rigid", "noisy", "torn", "lost"]
    with pytest.raises(ValueError, match="no tracks"):
        plan_consistency(ObjectPlan.from_motions(np.zeros(3), np.tile(np.eye(4), (2, 1, 1))))


def test_a_round_trip_passes_within_the_tolerance_plus_five_percent_of_the_displacement():
    from lerobot_videoglue.correspondence.object_plan import round_trip_consistent

    uv = np.array([[10.0, 10.0], [20.0, 12.0]])
    landed = uv + (3.0, 4.0)  # 5 px: a tolerance of 1 + 0.25 px
    for miss, expected in ((1.24, True), (1.26, False)):
        backward = np.zeros((32, 32, 2))
        backward[...] = (-3.0 + miss, -4.0)
        assert round_trip_consistent(uv, landed, backward, 1.0).tolist() == [expected, expected]
    backward = np.zeros((32, 32, 2))
    backward[...] = (-3.0, -4.0)
    backward[16, 23] = (10.0, 0.0)  # only the second point's landing pixel sends it elsewhere (nearest lookup)
    assert round_trip_consistent(uv, landed, backward, 0.0, "nearest").tolist() == [True, False]
