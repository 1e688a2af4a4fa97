"""The object plan against closed forms: subgoals as the chained SE(3) motions of the grasp point (products of
homogeneous matrices), the grasp point as the reference's medoid at the median depth of its 5 px neighbours, tracks
as projections of the chained fitted motions, and each point filter (forward-backward, colour, image border) at its
threshold, on a fronto-parallel patch whose flow is uniform (K [I | 0] camera: a shift t moves it f t / z pixels)."""

from types import SimpleNamespace

import numpy as np
import pytest
from scenes import look_at
from scipy.spatial.distance import cdist
from scipy.spatial.transform import Rotation

from lerobot_videoglue.camera import project, resize_camera_matrix
from lerobot_videoglue.correspondence import object_plan
from lerobot_videoglue.correspondence.object_plan import ObjectPlan, PlanTiming, plan_object_motion
from lerobot_videoglue.correspondence.rigid import FitOptions

F, C = 100.0, 32.0  # focal length and principal point, pixels (64 x 64 image)
PROJ = np.array([[F, 0.0, C, 0.0], [0.0, F, C, 0.0], [0.0, 0.0, 1.0, 0.0]])  # world = camera frame
SHIFT = np.array([2.0, 1.0])  # pixels per step: a (0.02, 0.01, 0) m shift at 1 m


def patch(size: int = 64, steps: int = 4, depth_m: float = 1.0):
    """A 24 x 16 px patch at `depth_m` (the background at 4 m) moving SHIFT pixels per step: flows, depth, mask."""
    depth = np.full((size, size), 4.0)
    mask = np.zeros((size, size), bool)
    scale = size // 64
    mask[24 * scale:40 * scale, 20 * scale:44 * scale] = True
    depth[mask] = depth_m
    flows = np.zeros((steps, size, size, 2), np.float32)
    flows[...] = SHIFT
    return flows, depth, mask


def still(n: int = 1, size: int = 64) -> np.ndarray:
    return np.zeros((n, size, size, 3), np.uint8)


def chain(points: np.ndarray, motions: np.ndarray) -> np.ndarray:
    for m in motions:
        points = points @ m[:3, :3].T + m[:3, 3]
    return points


def random_motion(seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    m = np.eye(4)
    m[:3, :3] = Rotation.from_rotvec(rng.normal(0, 0.5, 3)).as_matrix()
    m[:3, 3] = rng.normal(0, 0.1, 3)
    return m


def test_subgoals_are_the_grasp_point_moved_by_the_products_of_the_motions():
    motions = np.stack([random_motion(seed) for seed in range(5)])
    grasp = np.array([0.1, 0.6, 0.2])
    plan = ObjectPlan.from_motions(grasp, motions)
    assert plan.num_frames == 6 and plan.subgoals.shape == (6, 3)
    total = np.eye(4)
    for k in range(6):
        np.testing.assert_allclose(plan.subgoals[k], (total @ np.r_[grasp, 1.0])[:3], atol=1e-14)
        total = motions[k] @ total if k < 5 else total  # M_k ... M_0: motion k acts after motions 0..k-1
    # The order matters (rotations do not commute): the reversed motions end elsewhere.
    assert np.linalg.norm(ObjectPlan.from_motions(grasp, motions[::-1]).subgoals[-1] - plan.subgoals[-1]) > 0.05


def test_displacement_is_the_farthest_subgoal_not_the_last():
    plan = ObjectPlan.from_motions(np.zeros(3), np.stack([np.eye(4)] * 4))
    assert plan.displacement_m == 0.0
    out_and_back = np.tile(np.eye(4), (4, 1, 1))
    out_and_back[:, :3, 3] = [[0.03, 0.04, 0.0], [0.0, 0.0, 0.12], [-0.03, -0.04, -0.12], [0.0, 0.0, 0.01]]
    # Subgoals (0, 0, 0), (0.03, 0.04, 0), (0.03, 0.04, 0.12), (0, 0, 0), (0, 0, 0.01): farthest 0.13 m.
    assert ObjectPlan.from_motions(np.ones(3), out_and_back).displacement_m == pytest.approx(0.13, abs=1e-15)


def test_a_new_grasp_point_keeps_the_motions_and_the_camera():
    motions = np.stack([random_motion(seed) for seed in range(3)])
    plan = ObjectPlan.from_motions([0, 0, 0], motions, camera_matrix=PROJ)
    assert plan.grasp_point.dtype == np.float64 and plan.motions.dtype == np.float64
    assert ObjectPlan.from_motions([0, 0, 0], np.eye(4, dtype=int)[None]).motions.dtype == np.float64
    moved = plan.with_grasp_point([1, 2, 3])
    assert moved.grasp_point.dtype == np.float64 and moved.camera_matrix is PROJ
    expected = [chain(np.array([1.0, 2.0, 3.0]), motions[:k]) for k in range(4)]
    np.testing.assert_allclose(moved.subgoals, expected, atol=1e-14)
    np.testing.assert_array_equal(plan.grasp_point, np.zeros(3))  # the original is unchanged


def test_away_from_camera_is_the_horizontal_unit_direction_from_the_camera():
    eye, grasp = np.array([1.2, -0.6, 1.1]), np.array([0.0, 0.7, 0.1])
    plan = ObjectPlan.from_motions(grasp, np.eye(4)[None], camera_matrix=look_at(eye, grasp))
    np.testing.assert_allclose(plan.away_from_camera(), [-1.2, 1.3, 0.0] / np.hypot(1.2, 1.3), atol=1e-12)
    near = ObjectPlan.from_motions(grasp, np.eye(4)[None], camera_matrix=look_at(grasp + [0.3, -0.4, 0.5], grasp))
    np.testing.assert_allclose(near.away_from_camera(), [-0.6, 0.8, 0.0], atol=1e-12)  # 0.5 m away: still unit
    below = ObjectPlan.from_motions(eye - [0, 0, 1.0], np.eye(4)[None], camera_matrix=look_at(eye, grasp))
    np.testing.assert_allclose(below.away_from_camera(), 0.0, atol=1e-6)  # straight below: no direction, no NaN
    with pytest.raises(ValueError, match="^this plan has no camera matrix$"):
        ObjectPlan.from_motions(grasp, np.eye(4)[None]).away_from_camera()


def test_timing_rounds_to_10_microseconds():
    timing = PlanTiming(flow_s=0.1234567, tracking_s=1.0, fit_s=2e-6, total_s=3.000005)
    assert timing.as_dict() == {"flow_s": 0.12346, "tracking_s": 1.0, "fit_s": 0.0, "total_s": 3.0}


def test_500_points_by_default_from_a_mask_of_any_dtype():
    """The reference samples 500 points; a 0/255 uint8 mask (a PNG) selects the same pixels as a bool one."""
    flows, depth, mask = patch(steps=2)
    plan = plan_object_motion(still(), depth, mask, PROJ, flows)
    assert plan.points_world.shape == (500, 3) and plan.tracks.shape == (3, 500, 2)
    png = plan_object_motion(still(), depth, mask.astype(np.uint8) * 255, PROJ, flows)
    np.testing.assert_array_equal(png.points_world, plan.points_world)
    np.testing.assert_array_equal(png.grasp_point, plan.grasp_point)


def test_points_are_lifted_with_the_object_depth_only():
    """Planar depth 1 m on the patch, 4 m around it: bilinear lookups at the mask's edge must not mix the two."""
    flows, depth, mask = patch()
    plan = plan_object_motion(still(), depth, mask, PROJ, flows, num_points=300)
    assert plan.points_world.shape == (300, 3) and plan.tracks.shape == (5, 300, 2)
    np.testing.assert_array_equal(plan.points_world[:, 2], 1.0)
    uv = plan.tracks[0]  # the samples (video and image are the same size)
    np.testing.assert_allclose(plan.points_world[:, :2], (uv - C) / F, atol=1e-15)
    assert mask[np.round(uv[:, 1]).astype(int), np.round(uv[:, 0]).astype(int)].all()


@pytest.mark.parametrize("radius", [5.0, 2.0])
def test_grasp_point_is_the_medoid_at_the_median_depth_of_its_neighbours(radius):
    flows, depth, mask = patch()
    v, u = np.mgrid[0:64, 0:64]
    depth = np.where(mask, 1.0 + 0.01 * (u - 32) + 0.3 * (v >= 32), depth)  # a slope and a step near the middle
    kwargs = {} if radius == 5.0 else {"grasp_radius_px": radius}
    plan = plan_object_motion(still(), depth, mask, PROJ, flows, **kwargs)
    samples, sample_depth = plan.tracks[0], plan.points_world[:, 2]
    center = samples[np.argmin(cdist(samples, samples).sum(1))]
    z = np.median(sample_depth[np.linalg.norm(samples - center, axis=1) < radius])
    np.testing.assert_allclose(plan.grasp_point, [(center[0] - C) / F * z, (center[1] - C) / F * z, z], atol=1e-12)
    np.testing.assert_allclose(plan.grasp_pixel, center, atol=1e-12)
    np.testing.assert_allclose(project(plan.camera_matrix, plan.grasp_point)[0][0], plan.grasp_pixel, atol=1e-9)


def test_tracks_are_the_projections_of_the_chained_fitted_motions():
    flows, depth, mask = patch(steps=3)
    flows += np.random.default_rng(0).normal(0, 0.1, flows.shape).astype(np.float32)  # landed != projected
    plan = plan_object_motion(still(), depth, mask, PROJ, flows, consistency_px=None)
    for k in range(4):
        alive = ~np.isnan(plan.tracks[k, :, 0])
        assert alive.sum() > 200
        expected = project(PROJ, chain(plan.points_world[alive], plan.motions[:k]))[0]
        np.testing.assert_allclose(plan.tracks[k, alive], expected, atol=1e-9)
    dropped = np.isnan(plan.tracks[:, :, 0])
    assert (dropped[1:] >= dropped[:-1]).all()  # dropped for good


def test_a_smaller_video_is_tracked_through_the_resized_camera():
    _, depth, mask = patch(size=128)
    flows32 = np.zeros((4, 32, 32, 2), np.float32)
    flows32[...] = SHIFT / 4  # the same motion seen at a quarter of the resolution
    proj = np.array([[2 * F, 0.0, 63.5, 0.0], [0.0, 2 * F, 63.5, 0.0], [0.0, 0.0, 1.0, 0.0]])
    plan = plan_object_motion(still(5, 32), depth, mask, proj, flows32)
    small = resize_camera_matrix(proj, (128, 128), (32, 32))
    np.testing.assert_allclose(plan.camera_matrix, small, atol=1e-15)
    np.testing.assert_allclose(plan.tracks[0], project(small, plan.points_world)[0], atol=1e-9)
    np.testing.assert_allclose(plan.grasp_pixel, project(small, plan.grasp_point)[0][0], atol=1e-9)
    np.testing.assert_allclose(plan.motions[:, :2, 3], np.tile(SHIFT / (2 * F), (4, 1)), atol=2e-4)


@pytest.mark.parametrize(("miss", "kept"), [(1.10, True), (1.125, False)])
def test_forward_backward_misses_up_to_1px_plus_5_percent_of_the_shift_are_kept(miss, kept):
    """The threshold is 1 + 0.05 |(2, 1)| = 1.1118 px; the backward flow of step 1 misses by `miss` on the right."""
    flows, depth, mask = patch(steps=3)
    backward = -flows.copy()
    backward[1, :, 32:, 0] += miss
    plan = plan_object_motion(still(), depth, mask, PROJ, flows, backward_flows=backward)
    right = plan.tracks[0, :, 0] + 2 * SHIFT[0] > 33  # where the right half lands in frame 2
    left = plan.tracks[0, :, 0] + 2 * SHIFT[0] < 31
    assert not np.isnan(plan.tracks[-1, left, 0]).any() and not np.isnan(plan.tracks[1, right, 0]).any()
    assert (~np.isnan(plan.tracks[2:, right, 0])).all() == kept and np.isnan(plan.tracks[2, right, 0]).all() != kept
    coloured = plan_object_motion(np.full((4, 64, 64, 3), 9, np.uint8), depth, mask, PROJ, flows,
                                  backward_flows=backward, max_color_change=1.0)  # a colour check that passes
    np.testing.assert_array_equal(np.isnan(coloured.tracks), np.isnan(plan.tracks))
    unchecked = plan_object_motion(still(), depth, mask, PROJ, flows, backward_flows=backward, consistency_px=None)
    assert not np.isnan(unchecked.tracks[-1, :, 0]).any()
    loose = plan_object_motion(still(), depth, mask, PROJ, flows, backward_flows=backward, consistency_px=1.2)
    assert not np.isnan(loose.tracks[-1, :, 0]).any()


class VideoFlow:
    """A flow estimator that knows one video: its forward flows for it, its backward flows for it reversed (pairs
    T-1 -> T-2 first); it refuses any other video and counts its calls."""

    name = "known"

    def __init__(self, video: np.ndarray, forward: np.ndarray, backward: np.ndarray) -> None:
        self.video, self.forward, self.backward, self.calls = video, forward, backward, 0

    def __call__(self, frames: np.ndarray) -> np.ndarray:
        self.calls += 1
        if np.array_equal(frames, self.video):
            return self.forward
        assert np.array_equal(frames, self.video[::-1]), "not the video, nor the video reversed"
        return self.backward[::-1]


def test_an_estimator_gives_the_backward_flows_from_the_reversed_video():
    flows, depth, mask = patch(steps=3)
    backward = -flows.copy()
    backward[0, :, 32:, 0] += 3.0  # step 0's backward flow misses by 3 px on the right
    frames = np.arange(4, dtype=np.uint8)[:, None, None, None] * np.ones((4, 64, 64, 3), np.uint8)
    estimator = VideoFlow(frames, flows, backward)
    plan = plan_object_motion(frames, depth, mask, PROJ, estimator)
    assert estimator.calls == 2
    right = plan.tracks[0, :, 0] + SHIFT[0] > 33
    assert np.isnan(plan.tracks[1, right, 0]).all() and not np.isnan(plan.tracks[1, ~right & (
        plan.tracks[0, :, 0] + SHIFT[0] < 31), 0]).any()
    np.testing.assert_array_equal(plan.flows, flows)
    precomputed = plan_object_motion(still(), depth, mask, PROJ, flows.astype(np.float64), consistency_px=None)
    assert precomputed.flows.dtype == np.float32  # as an estimator returns them
    estimator = VideoFlow(frames, flows, backward)
    unchecked = plan_object_motion(frames, depth, mask, PROJ, estimator, consistency_px=None, keep_flows=False)
    assert estimator.calls == 1 and unchecked.flows is None
    assert not np.isnan(unchecked.tracks[-1, :, 0]).any()


def test_colour_changes_up_to_the_limit_from_the_first_frame_are_kept():
    flows, depth, mask = patch(steps=3)
    frames = np.full((4, 64, 64, 3), 100, np.uint8)
    frames[1, :, 32:, 0] += 60  # frame 1: exactly 60 off on the right (kept: <= 60)
    frames[2, :, 32:, 0] += 61  # frame 2: 61 off (dropped), though only 1 off frame 1
    frames[3, :, :30, 0] += 40  # frame 3: 40 off on the left (kept)
    plan = plan_object_motion(frames, depth, mask, PROJ, flows, max_color_change=60.0)
    u = plan.tracks[0, :, 0]
    right, left = u + 2 * SHIFT[0] > 33, u + 3 * SHIFT[0] < 29
    assert not np.isnan(plan.tracks[1, u + SHIFT[0] > 33, 0]).any()
    assert np.isnan(plan.tracks[2:, right, 0]).all() and not np.isnan(plan.tracks[-1, left, 0]).any()
    # The change is the Euclidean RGB distance: 40 on each channel is 69 > 60.
    frames = np.full((4, 64, 64, 3), 100, np.uint8)
    frames[1:, :, 32:] += 40
    plan = plan_object_motion(frames, depth, mask, PROJ, flows, max_color_change=60.0)
    assert np.isnan(plan.tracks[1, plan.tracks[0, :, 0] + SHIFT[0] > 33, 0]).all()
    # Without the frames (precomputed flows, the current frame alone) there is nothing to compare.
    one = plan_object_motion(frames[:1], depth, mask, PROJ, flows, max_color_change=0.0)
    assert not np.isnan(one.tracks[-1, :, 0]).any()


@pytest.mark.parametrize("checks", ["none", "backward", "colour"])
@pytest.mark.parametrize("carry_hidden", [False, True])
def test_points_leaving_the_image_are_dropped_or_carried(carry_hidden, checks):
    """Also when the checks pass there (lookups outside clamp to the border, where flow and colour agree)."""
    flows, depth, mask = patch(steps=3)
    flows[...] = [9.0, 0.0]  # the patch (u in [20, 44)) crosses the right border (u = 63) in step 2
    frames = np.full((4, 64, 64, 3), 100, np.uint8)
    kwargs = {"none": {}, "backward": {"backward_flows": -flows}, "colour": {"max_color_change": 1.0}}[checks]
    plan = plan_object_motion(frames, depth, mask, PROJ, flows, carry_hidden=carry_hidden, **kwargs)
    u = plan.tracks[0, :, 0]
    out = u + 27 > 63.5  # outside in frame 3
    assert out.sum() > 20 and plan.lost_at is None
    if carry_hidden:
        assert not np.isnan(plan.tracks[-1]).any() and plan.tracks[-1, :, 0].max() > 63
        np.testing.assert_allclose(plan.tracks[-1, :, 0], u + 27, atol=1e-3)
    else:
        assert np.isnan(plan.tracks[-1, out & (u + 27 > 64), 0]).all()
        assert not np.isnan(plan.tracks[-1, u + 27 < 63, 0]).any()


def test_lost_tracking_stops_the_plan_or_repeats_the_last_motion():
    flows, depth, mask = patch(steps=5)
    flows[2] = [500.0, 0.0]  # step 2 and step 4 carry every point out of the image
    flows[4] = [500.0, 0.0]
    stopped = plan_object_motion(still(), depth, mask, PROJ, flows)
    assert stopped.lost_at == 2 and stopped.fits[1] is not None and stopped.fits[2:] == [None] * 3
    np.testing.assert_array_equal(stopped.motions[2:], np.tile(np.eye(4), (3, 1, 1)))
    assert np.isnan(stopped.tracks[3:]).all()
    carried = plan_object_motion(still(), depth, mask, PROJ, flows, carry_hidden=True)
    assert carried.lost_at == 2 and carried.fits[2] is None and carried.fits[3] is not None
    np.testing.assert_array_equal(carried.motions[2], carried.motions[1])
    np.testing.assert_array_equal(carried.motions[4], carried.motions[3])
    flows[0] = [500.0, 0.0]
    first = plan_object_motion(still(), depth, mask, PROJ, flows, carry_hidden=True)
    assert first.lost_at == 0
    np.testing.assert_array_equal(first.motions[0], np.eye(4))  # nothing seen yet: no motion to repeat


def test_each_stage_is_timed_on_the_clock(monkeypatch):
    """A clock that advances 1 s per reading: flow 1 s, sampling 1 s, then per step tracking 2 s and fitting 1 s."""
    ticks = iter(range(100, 1000))  # (not from 0: a start time of 0 would hide its sign)
    monkeypatch.setattr(object_plan, "time", SimpleNamespace(perf_counter=lambda: float(next(ticks))))
    flows, depth, mask = patch(steps=4)
    timing = plan_object_motion(still(), depth, mask, PROJ, flows).timing
    assert timing.as_dict() == {"flow_s": 1.0, "tracking_s": 9.0, "fit_s": 4.0, "total_s": 29.0}
    ticks = iter(range(100, 1000))
    flows[2] = [500.0, 0.0]  # lost at step 2: two full steps, then the tracking and the failed fit of step 2
    timing = plan_object_motion(still(), depth, mask, PROJ, flows).timing
    assert timing.as_dict() == {"flow_s": 1.0, "tracking_s": 6.0, "fit_s": 3.0, "total_s": 21.0}


def test_the_fit_options_and_generator_reach_every_fit(monkeypatch):
    seen = []
    real = object_plan.fit_object_motion

    def spy(points, pixels, camera_matrix, *, options, rng, weights):
        assert weights is None  # the default: every point counts once
        seen.append((options, rng, camera_matrix))
        return real(points, pixels, camera_matrix, options=options, rng=rng)

    monkeypatch.setattr(object_plan, "fit_object_motion", spy)
    flows, depth, mask = patch(size=128, steps=2)
    proj = np.array([[2 * F, 0.0, 63.5, 0.0], [0.0, 2 * F, 63.5, 0.0], [0.0, 0.0, 1.0, 0.0]])
    options, rng = FitOptions(ransac_iterations=7), np.random.default_rng(3)
    plan_object_motion(still(1, 128), depth, mask, proj, flows, fit=options, rng=rng)
    assert len(seen) == 2 and all(o is options and r is rng for o, r, _ in seen)
    for _, _, camera in seen:
        np.testing.assert_array_equal(camera, proj)


def test_a_seed_makes_the_plan_reproducible():
    flows, depth, mask = patch(steps=2)
    a, b = (plan_object_motion(still(), depth, mask, PROJ, flows) for _ in range(2))
    np.testing.assert_array_equal(a.tracks, b.tracks)
    c = plan_object_motion(still(), depth, mask, PROJ, flows, rng=np.random.default_rng(0))
    np.testing.assert_array_equal(a.tracks, c.tracks)
    d = plan_object_motion(still(), depth, mask, PROJ, flows, rng=1)
    assert not np.array_equal(a.tracks[0], d.tracks[0])


def test_inputs_that_do_not_fit_together_are_refused_with_their_shapes():
    flows, depth, mask = patch(steps=3)
    with pytest.raises(ValueError, match=r"frames must be \(T, h, w, 3\), got \(64, 64, 3\)"):
        plan_object_motion(still()[0], depth, mask, PROJ, flows)
    with pytest.raises(ValueError, match=r"frames must be \(T, h, w, 3\), got \(1, 64, 64, 4\)"):
        plan_object_motion(np.zeros((1, 64, 64, 4), np.uint8), depth, mask, PROJ, flows)
    with pytest.raises(ValueError, match=r"depth and mask must both be \(H, W\), got \(64, 64\) and \(64, 63\)"):
        plan_object_motion(still(), depth, mask[:, 1:], PROJ, flows)
    with pytest.raises(ValueError, match=r"depth and mask must both be \(H, W\), got \(1, 64, 64\)"):
        plan_object_motion(still(), depth[None], mask[None], PROJ, flows)
    with pytest.raises(ValueError, match=r"camera_matrix must be \(3, 4\), got \(3, 3\)"):
        plan_object_motion(still(), depth, mask, PROJ[:, :3], flows)
    with pytest.raises(ValueError, match=r"flows must be \(T-1, 64, 64, 2\) for the frames, got \(3, 64, 64\)"):
        plan_object_motion(still(), depth, mask, PROJ, flows[..., 0])
    with pytest.raises(ValueError, match=r"flows must be \(T-1, 64, 64, 2\) for the frames, got \(0, 64, 64, 2\)"):
        plan_object_motion(still(), depth, mask, PROJ, flows[:0])
    with pytest.raises(ValueError, match=r"flows must be \(T-1, 48, 64, 2\) for the frames, got \(3, 64, 64, 2\)"):
        plan_object_motion(np.zeros((1, 48, 64, 3), np.uint8), depth, mask, PROJ, flows)
    with pytest.raises(ValueError, match=r"3 flows for 5 frames \(need T-1\)"):
        plan_object_motion(still(5), depth, mask, PROJ, flows)
    with pytest.raises(ValueError, match=r"3 flows for 2 frames \(need T-1\)"):
        plan_object_motion(still(2), depth, mask, PROJ, flows)
    plan_object_motion(still(4), depth, mask, PROJ, flows)  # T-1 flows for T frames
    assert plan_object_motion(still(2), depth, mask, PROJ, flows[:1]).num_frames == 2  # one flow is enough
    with pytest.raises(ValueError, match=r"backward flows \(2, 64, 64, 2\) must match the flows \(3, 64, 64, 2\)"):
        plan_object_motion(still(), depth, mask, PROJ, flows, backward_flows=-flows[:2])
