"""flow_precision_bound's degradations of an exact flow, and the true subgoals it scores plans against."""

import numpy as np
import pytest

from benchmarks.flow_precision_bound import best_convex_flow, cell_average_flow, ray_split, true_subgoals
from lerobot_videoglue.envs.metaworld_oracle import ExpertVideo


def _object_on_background() -> np.ndarray:
    """16x16 flow: a 3x3 object at rows/cols 5-7 moving (2, -1) px on a static background."""
    flow = np.zeros((16, 16, 2), np.float32)
    flow[5:8, 5:8] = (2.0, -1.0)
    return flow


def test_cell_averages_are_the_block_means_and_a_constant_flow_is_unchanged():
    constant = np.full((16, 16, 2), 1.5, np.float32)
    np.testing.assert_allclose(cell_average_flow(constant, 4), constant)
    ramp = np.zeros((8, 8, 2), np.float32)
    ramp[..., 0] = np.arange(8)[None, :]  # u = column index
    # Block means of the ramp are 1.5 and 5.5 at block centres 1.5 and 5.5: the bilinear upsampling of a linear
    # field is the field itself between those centres.
    np.testing.assert_allclose(cell_average_flow(ramp, 4)[:, 2:6, 0], ramp[:, 2:6, 0], atol=1e-5)


def test_a_small_object_is_blurred_by_its_cells_and_a_best_convex_pick_keeps_it_where_a_neighbour_holds_it():
    flow = _object_on_background()
    blurred = cell_average_flow(flow, 8)
    assert np.linalg.norm(blurred[6, 6] - flow[6, 6]) > 1.0  # 9 of 64 pixels of its cell move
    assert np.abs(blurred[0, 15]).max() < np.abs(blurred[6, 6]).max()
    convex = best_convex_flow(flow, 8)
    # Background pixels keep the zero flow of a static cell exactly; the object's pixels get the nearest block
    # average, its own cell's 9/64 of the motion (every other cell is static), which bilinear upsampling dilutes.
    np.testing.assert_allclose(convex[12:, 12:], 0.0)
    np.testing.assert_allclose(convex[5:8, 5:8], np.broadcast_to(np.array([2.0, -1.0]) * 9 / 64, (3, 3, 2)),
                               rtol=1e-5)
    assert np.linalg.norm(convex[6, 6] - flow[6, 6]) < np.linalg.norm(blurred[6, 6] - flow[6, 6])
    cells_of_one_pixel = best_convex_flow(flow, 1)
    np.testing.assert_allclose(cells_of_one_pixel, flow)


def test_the_best_convex_pick_is_never_farther_than_its_own_cell_average():
    rng = np.random.default_rng(0)
    flow = rng.normal(size=(16, 16, 2)).astype(np.float32)
    own = flow.reshape(4, 4, 4, 4, 2).mean(axis=(1, 3)).repeat(4, 0).repeat(4, 1)
    error = np.linalg.norm(best_convex_flow(flow, 4) - flow, axis=-1)
    assert np.all(error <= np.linalg.norm(own - flow, axis=-1) + 1e-6)
    assert np.any(error < np.linalg.norm(own - flow, axis=-1) - 1e-3)  # it does pick neighbours


def test_sizes_that_do_not_split_into_cells_are_refused():
    with pytest.raises(ValueError, match="10x16 pixels"):
        cell_average_flow(np.zeros((10, 16, 2), np.float32), 4)
    with pytest.raises(ValueError, match="10x16 pixels"):
        best_convex_flow(np.zeros((10, 16, 2), np.float32), 4)


def test_true_subgoals_carry_the_grasp_point_with_the_masks_body():
    """Body 1 starts turned 90 degrees about z, turns 90 more and moves 0.1 m in x; the grasp point's offset turns
    with it."""
    turn = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    start = np.concatenate([turn, [[0.5], [0.0], [0.2]]], axis=1)
    end = np.concatenate([turn @ turn, [[0.6], [0.0], [0.2]]], axis=1)
    static = np.concatenate([np.eye(3), np.zeros((3, 1))], axis=1)
    poses = np.stack([np.stack([static, start]), np.stack([static, end])])  # (K=2, nbody=2, 3, 4)
    seg = np.full((1, 4, 4), -1, np.int32)
    seg[0, 1:3, 1:3] = 2  # geom 2 belongs to body 1
    seg[0, 3, 3] = 0  # a geom of body 0, outside the mask
    video = ExpertVideo(steps=np.array([0, 10]), views={"segmentation": np.concatenate([seg, seg])},
                        camera_matrix=np.eye(3, 4), length=11, success_step=None, body_poses=poses,
                        geom_bodies=np.array([0, 0, 1]))
    mask = seg[0] >= 0
    goals = true_subgoals(video, mask, np.array([0.55, 0.0, 0.2]))
    np.testing.assert_allclose(goals, [[0.55, 0.0, 0.2], [0.6, 0.05, 0.2]], atol=1e-12)
    with pytest.raises(ValueError, match="no body"):
        true_subgoals(video, np.zeros((4, 4), bool), np.zeros(3))


def test_ray_split_takes_the_error_apart_along_and_across_the_ray_through_the_true_point():
    """A camera at c = (1, 0, 0) looking down +z (P = [I | -c]): the ray through the true point (1, 0, 2) is +z, so an
    error (0.03, 0.04, -0.1) is 0.1 along it and 0.05 across; through a true point off the axis the ray is oblique."""
    camera = np.concatenate([np.eye(3), [[-1.0], [0.0], [0.0]]], axis=1)
    true = np.array([1.0, 0.0, 2.0])
    along, across = ray_split(true + [0.03, 0.04, -0.1], true, camera)
    assert along == pytest.approx(0.1, abs=1e-12) and across == pytest.approx(0.05, abs=1e-12)
    beside = np.array([3.0, 0.0, 2.0])  # ray direction (2, 0, 2) / |.|: an error along x is half along, half across
    along, across = ray_split(beside + [0.1, 0.0, 0.0], beside, camera)
    assert along == pytest.approx(0.1 / np.sqrt(2), abs=1e-12) and across == pytest.approx(0.1 / np.sqrt(2), abs=1e-12)


def test_the_results_section_counts_good_plans_overall_and_on_the_hard_tasks():
    from benchmarks.flow_precision_bound import summarize
    from benchmarks.part_results import precision_bound_section

    def episode(task: str, error: float) -> dict:
        rows = {name: {"end_error_m": error, "along_ray_m": 0.8 * error, "across_ray_m": 0.6 * error, "lost_at": None}
                for name in ("exact", "exact cells 8")}
        rows["learned"] = {"end_error_m": 0.3, "along_ray_m": 0.3, "across_ray_m": 0.0, "lost_at": 1}
        rows["exact"]["true_along_ray_m"] = 2 * error
        return {"task": task, "camera": "corner", "seed": 1002, "mask_pixels": int(1000 * error), "rows": rows}

    episodes = [episode("basketball-v3", 0.01), episode("door-open-v3", 0.02), episode("hammer-v3", 0.2)]
    bound = {"commit": "abc1234", "tasks": ["basketball-v3", "door-open-v3", "hammer-v3"], "cameras": ["corner"],
             "seeds": [1002], "image_size": 128, "good_plan_m": 0.05, "colour_check_rgb": 80.0,
             "consistency_px": 1.0, "summary": summarize(episodes), "episodes": episodes,
             "learned_weights": {"convex": "w/convex.pt"}}
    lines = precision_bound_section(bound)
    assert "`learned convex`: the learned backend with `w/convex.pt`." in lines[2]
    exact = next(line for line in lines if line.startswith("| exact |"))
    assert "| 0.020 | 0.077 | 0.016 / 0.012 | 2 / 3 [" in exact  # the medians along and across the ray
    assert "| 1 / 2 | 0.084 / 0.063 | 0 / 3 |" in exact  # on basketball and hammer, medians of 0.01 and 0.2
    learned = next(line for line in lines if line.startswith("| learned |"))
    assert "| 0.300 / 0.000 | 0 / 3 [0%, " in learned and "| 0 / 2 | 0.300 / 0.000 | 3 / 3 |" in learned
    sizes = next(line for line in lines if line.startswith("The object's mask"))
    assert "20 over all plans, 105 on " in sizes and "a median of 0.210 m." in sizes


def test_plan_variants_plan_from_their_flow_with_their_options(monkeypatch):
    """Each `PLAN_VARIANTS` row is the plan of its flow's forward and backward fields with its own options; every
    other row plans with none."""
    from types import SimpleNamespace

    from benchmarks import flow_precision_bound as bound

    calls = {}

    def plan(frames, depth, mask, camera, forward, **kwargs):
        options = {k: v for k, v in kwargs.items() if k in ("point_weights", "carry_hidden")}
        calls.setdefault((float(forward.flat[0]), float(kwargs["backward_flows"].flat[0])), []).append(options)
        return SimpleNamespace(grasp_point=np.zeros(3), subgoals=np.zeros((2, 3)), lost_at=None)

    monkeypatch.setattr(bound, "plan_object_motion", plan)
    monkeypatch.setattr(bound, "true_subgoals", lambda video, mask, grasp: np.ones((2, 3)))  # off the camera centre
    shape = (1, 8, 8, 2)
    video = SimpleNamespace(views={"rgb": np.zeros((2, 8, 8, 3), np.uint8), "depth": np.ones((2, 8, 8)),
                                   "mask": np.ones((2, 8, 8), np.uint8)}, camera_matrix=np.eye(3, 4),
                            true_flows=lambda backward=False: np.full(shape, 2.0 if backward else 1.0, np.float32))
    estimators = {"learned+dis": lambda frames: np.full(shape, 3.0, np.float32)}
    monkeypatch.setattr(bound, "CELLS", ())
    rows = bound.episode_rows(video, estimators, seed=0)
    assert set(rows) == {"exact", "exact bilinear", "learned+dis", *bound.PLAN_VARIANTS}
    assert calls[(1.0, 2.0)] == [{}, {}, {"point_weights": "pixel"}]  # exact, exact bilinear, its variant
    assert calls[(3.0, 3.0)] == [{}, {"point_weights": "pixel"}, {"point_weights": "pixel", "carry_hidden": True}]
