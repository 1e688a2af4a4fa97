"""The learned flow backend: exact training flow with its visibility, the trainer's loss and resume, the backend."""

import json
import re
import shutil
import zlib
from pathlib import Path
from typing import ClassVar

import cv2
import numpy as np
import pytest
import torch

from lerobot_videoglue.correspondence import flow as flow_module
from lerobot_videoglue.correspondence import train_flow as tf
from lerobot_videoglue.correspondence.flow import make_flow_estimator, rigid_flow_and_depth, visible_after_motion
from lerobot_videoglue.correspondence.flow_pairs import (
    ARM_STEPS_MAX,
    OBJECT_SHIFT_M,
    ScenePairs,
    generate_pairs,
    load_scene_pairs,
    perturb_scene,
    save_scene_pairs,
    scene_pairs,
)
from lerobot_videoglue.correspondence.points import warp
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv

F, SIZE = 10.0, 12  # focal length (px) and side of the synthetic camera's image


def synthetic_camera() -> np.ndarray:
    c = (SIZE - 1) / 2.0
    return np.array([[F, 0.0, c], [0.0, F, c], [0.0, 0.0, 1.0]]) @ np.concatenate([np.eye(3), np.zeros((3, 1))], 1)


def test_visibility_hides_what_a_moving_patch_covers_and_what_leaves_the_frame():
    """A wall at 2 m; a patch at 1 m (columns 2-4) moves 3 px right, another (columns 10-11) moves out of frame."""
    depth = np.full((SIZE, SIZE), 2.0)
    labels = np.full((SIZE, SIZE), -1)
    labels[4:8, 2:5] = 0
    labels[4:8, 10:12] = 0
    depth[labels == 0] = 1.0
    shift = np.array([[3.0 * 1.0 / F, 0.0, 0.0]])  # 0.3 m at 1 m depth is 3 px
    flow, moved_depth = rigid_flow_and_depth(depth, synthetic_camera(), labels, np.eye(3)[None], shift)
    np.testing.assert_allclose(flow[labels == 0], np.tile([3.0, 0.0], ((labels == 0).sum(), 1)), atol=1e-9)
    assert not flow[labels == -1].any() and np.allclose(moved_depth, depth)
    next_depth = np.full((SIZE, SIZE), 2.0)
    next_depth[4:8, 5:8] = 1.0  # the first patch, moved; the second is out of the frame
    visible = visible_after_motion(flow, moved_depth, next_depth)
    hidden = np.zeros((SIZE, SIZE), bool)
    hidden[4:8, 5:8] = True  # the wall behind the patch's new place
    hidden[4:8, 10:12] = True  # the patch that left
    assert np.array_equal(visible, ~hidden)


def test_visibility_reads_the_next_depth_where_the_flow_lands_up_to_each_edge_of_the_frame():
    """Each pixel of a 4x5 frame moves one step; the next frame's depth differs row by row and column by column,
    so a read one row or column off fails the match; landing on any border pixel counts, one beyond it never (even
    where the depth at the nearest border pixel would match)."""
    h, w = 4, 5
    next_depth = 1.0 + 0.1 * np.arange(h)[:, None] + 0.01 * np.arange(w)[None, :]
    for du, dv in ((1, 0), (-1, 0), (0, 1), (0, -1)):
        flow = np.broadcast_to(np.array([du, dv], np.float32), (h, w, 2))
        v, u = np.mgrid[0:h, 0:w]
        lu, lv = u + du, v + dv
        inside = (lu >= 0) & (lu < w) & (lv >= 0) & (lv < h)
        moved_depth = next_depth[np.clip(lv, 0, h - 1), np.clip(lu, 0, w - 1)]
        visible = visible_after_motion(flow, moved_depth.astype(np.float32), next_depth, tolerance_m=0.001,
                                       relative=0.0)
        assert np.array_equal(visible, inside), (du, dv)
        assert not visible_after_motion(flow, moved_depth + 0.005, next_depth, tolerance_m=0.001, relative=0.0).any()


def test_the_depth_tolerance_is_inclusive_and_grows_with_the_depth():
    still = np.zeros((1, 1, 2), np.float32)
    assert visible_after_motion(still, np.array([[1.0]]), np.array([[1.5]]), tolerance_m=0.5, relative=0.0).all()
    assert not visible_after_motion(still, np.array([[1.0]]), np.array([[1.5]]), tolerance_m=0.25, relative=0.0).any()
    # 0.125 m off at 2 m: within 0.0625 * 2 = 0.125 (all exact in binary), but not within 0.0625 / 2
    assert visible_after_motion(still, np.array([[2.0]]), np.array([[2.125]]), tolerance_m=0.0, relative=0.0625).all()


def test_rigid_flow_leaves_the_given_depth_alone_and_gives_float32():
    depth = np.full((SIZE, SIZE), 2.0, np.float32)
    labels = np.zeros((SIZE, SIZE), int)
    flow, moved_depth = rigid_flow_and_depth(depth, synthetic_camera(), labels, np.eye(3)[None],
                                             np.array([[0.0, 0.0, 0.5]]))
    assert np.all(depth == 2.0) and moved_depth.dtype == np.float32 and flow.dtype == np.float32


def test_a_point_moving_away_from_the_camera_stays_visible_at_its_new_depth():
    depth = np.full((SIZE, SIZE), 2.0)
    labels = np.zeros((SIZE, SIZE), int)
    flow, moved_depth = rigid_flow_and_depth(depth, synthetic_camera(), labels, np.eye(3)[None],
                                             np.array([[0.0, 0.0, 0.5]]))
    np.testing.assert_allclose(moved_depth, 2.5)
    assert visible_after_motion(flow, moved_depth, np.full((SIZE, SIZE), 2.5)).all()
    assert not visible_after_motion(flow, moved_depth, np.full((SIZE, SIZE), 2.0)).any()  # something in front


_TWO_PUCKS_AND_A_HINGE = """<mujoco><worldbody>
  <body name="arm"><joint name="shoulder" type="hinge"/><geom size="0.05"/></body>
  <body name="puck" pos="0.1 0.2 0.3"><freejoint/><geom size="0.02"/></body>
  <body name="block" pos="-0.1 0.0 0.3"><freejoint/><geom type="box" size="0.02 0.02 0.02"/></body>
</worldbody></mujoco>"""


class _PhysicsEnv:
    """Just what `perturb_scene` touches: MuJoCo's model and data of a scene with two loose objects and a hinged
    arm, and the arm actions it is given (not applied)."""

    def __init__(self) -> None:
        import mujoco

        model = mujoco.MjModel.from_xml_string(_TWO_PUCKS_AND_A_HINGE)
        self.sim = type("Sim", (), {"model": model, "data": mujoco.MjData(model)})()
        self.actions: list[np.ndarray] = []

    def step_without_render(self, action: np.ndarray) -> None:
        self.actions.append(np.asarray(action))


def test_a_perturbation_shifts_each_loose_object_in_x_and_y_only_then_takes_a_few_random_arm_actions():
    import mujoco

    shifts, counts, actions = [], set(), []
    for seed in range(200):
        env = _PhysicsEnv()
        model, data = env.sim.model, env.sim.data
        before = data.qpos.copy()
        perturb_scene(env, np.random.default_rng(seed))
        free = [model.jnt_qposadr[j] for j in range(model.njnt) if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
        hinge = model.jnt_qposadr[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, "shoulder")]
        assert data.qpos[hinge] == before[hinge]
        draws = np.random.default_rng(seed)  # the same generator: each object's x and y shift, in joint order
        for address, body in zip(free, ("puck", "block"), strict=True):
            shift = data.qpos[address:address + 2] - before[address:address + 2]
            assert np.allclose(shift, draws.uniform(-OBJECT_SHIFT_M, OBJECT_SHIFT_M, 2)) and shift[0] != shift[1]
            assert np.all(np.abs(shift) <= OBJECT_SHIFT_M) and np.all(shift != 0)
            assert np.array_equal(data.qpos[address + 2:address + 7], before[address + 2:address + 7])  # z, rotation
            position = data.xpos[mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body)]
            assert np.allclose(position[:2], data.qpos[address:address + 2])  # the poses follow (mj_forward)
            shifts.append(shift)
        assert 1 <= len(env.actions) <= ARM_STEPS_MAX
        assert all(a.shape == (4,) and np.all(np.abs(a) <= 1.0) for a in env.actions)
        counts.add(len(env.actions))
        actions.extend(env.actions)
    assert counts == set(range(1, ARM_STEPS_MAX + 1))
    assert np.min(actions) < -0.95 and np.max(actions) > 0.95  # the whole action box
    shifts = np.array(shifts)
    assert shifts.min() < -0.9 * OBJECT_SHIFT_M and shifts.max() > 0.9 * OBJECT_SHIFT_M
    assert not np.allclose(shifts[0::2], shifts[1::2])  # each object its own shift
    again = _PhysicsEnv()
    perturb_scene(again, np.random.default_rng(0))
    first = _PhysicsEnv()
    perturb_scene(first, np.random.default_rng(0))
    assert np.array_equal(again.sim.data.qpos, first.sim.data.qpos)
    assert all(np.array_equal(a, b) for a, b in zip(again.actions, first.actions, strict=True))


class _RecordingEnv:
    """An env whose resets and perturbations are written down in order (`events`)."""

    def __init__(self) -> None:
        self.events: list[tuple[str, object]] = []

    def reset_without_render(self, seed: int) -> None:
        self.events.append(("reset", seed))


def test_scene_pairs_hold_one_scene_per_seed_and_camera_in_order_each_reset_and_perturbed_only_when_asked(
        monkeypatch):
    from lerobot_videoglue.correspondence import flow_pairs

    calls = []

    def fake_video(env, frame_steps, camera, views, poses):
        calls.append((frame_steps, camera, tuple(views), poses))
        env.events.append(("video", camera))
        seed = env.events[-2][1] if env.events[-2][0] == "reset" else env.events[-3][1]
        value = 10 * seed + ["corner", "corner2"].index(camera)
        frames = np.full((8, 4, 4, 3), value, np.uint8)
        flows, visible = np.full((7, 4, 4, 2), value, np.float32), np.full((7, 4, 4), value % 2 == 0)
        return fake_played(frames, np.full((8, 4, 4), value % 2, np.uint8), flows, visible)

    def fake_played(frames, mask, flows, visible):
        return type("Video", (), {"views": {"rgb": frames, "mask": mask},
                                  "true_flows_and_visibility": lambda self: (flows, visible),
                                  "reversed": lambda self: fake_played(frames[::-1] + 100, mask[::-1], -flows,
                                                                       ~visible)})()

    monkeypatch.setattr(flow_pairs, "expert_video", fake_video)
    monkeypatch.setattr(flow_pairs, "perturb_scene", lambda env, rng: env.events.append(("perturb", rng)))
    rng = np.random.default_rng(0)
    for perturb in (True, False):
        env, calls[:] = _RecordingEnv(), []
        pairs = scene_pairs(env, ["corner", "corner2"], [3, 5], perturb=perturb, rng=rng)
        assert pairs.seeds.tolist() == [3, 3, 5, 5] and pairs.cameras.tolist() == ["corner", "corner2"] * 2
        values = [30, 31, 50, 51]
        assert [int(f[0, 0, 0, 0]) for f in pairs.frames] == values and pairs.frames.shape == (4, 8, 4, 4, 3)
        assert [float(f[0, 0, 0, 0]) for f in pairs.flows] == values
        assert pairs.visible[:, 0, 0, 0].tolist() == [v % 2 == 0 for v in values]
        assert pairs.object_mask.dtype == bool
        assert pairs.object_mask[:, 0, 0, 0].tolist() == [v % 2 == 1 for v in values]
        scene = [("reset", 3), *([("perturb", rng)] if perturb else []), ("video", "corner")]
        assert env.events[:len(scene)] == scene and len(env.events) == 4 * len(scene)
        assert calls[0] == (flow_pairs.avdc_frame_steps, "corner", ("rgb", "depth", "mask", "segmentation"), True)
        assert not pairs.reversed.any()
    both = scene_pairs(_RecordingEnv(), ["corner", "corner2"], [3, 5], perturb=False, rng=rng, both_ways=True)
    assert both.reversed.tolist() == [False, True] * 4 and both.seeds.tolist() == [3, 3, 3, 3, 5, 5, 5, 5]
    assert both.cameras.tolist() == ["corner", "corner", "corner2", "corner2"] * 2
    assert [int(f[0, 0, 0, 0]) for f in both.frames] == [30, 130, 31, 131, 50, 150, 51, 151]  # each, then backwards
    assert [float(f[0, 0, 0, 0]) for f in both.flows] == [30, -30, 31, -31, 50, -50, 51, -51]
    assert both.visible[:, 0, 0, 0].tolist() == [True, False, False, True] * 2


@pytest.fixture(scope="module")
def door_scenes() -> "object":
    """A real scene and its video played backwards (rendered: its tests are `slow`, as under mutmut every mutant they
    covered ran to its timeout)."""
    env = MetaWorldRGBDEnv("door-open-v3", cameras=["corner2"], image_size=64)
    try:
        return scene_pairs(env, ["corner2"], [0], perturb=True, rng=np.random.default_rng(0), both_ways=True)
    finally:
        env.close()


@pytest.mark.slow
def test_the_true_flow_warps_the_next_render_onto_the_first_where_it_is_visible(door_scenes):
    """An independent check of flow and visibility: sampling frame k+1 where the flow says each pixel went gives
    frame k back on visible moving pixels (up to shading), far better than no flow, and not on hidden ones."""
    s = door_scenes
    assert s.frames.shape == (2, 8, 64, 64, 3) and s.flows.shape == (2, 7, 64, 64, 2) and s.num_pairs == 14
    gy, gx = np.mgrid[0:64, 0:64].astype(np.float32)
    warped_error, still_error, hidden_error = [], [], []
    for k in range(7):
        a, b = s.frames[0, k].astype(np.float32), s.frames[0, k + 1].astype(np.float32)
        flow = s.flows[0, k]
        warped = cv2.remap(b, gx + flow[..., 0], gy + flow[..., 1], cv2.INTER_LINEAR)
        moving = np.linalg.norm(flow, axis=-1) > 0.5
        error = np.abs(warped - a).mean(-1)
        warped_error.append(error[moving & s.visible[0, k]])
        still_error.append(np.abs(b - a).mean(-1)[moving & s.visible[0, k]])
        hidden_error.append(error[moving & ~s.visible[0, k]])
    warped_error, still_error, hidden_error = (np.concatenate(x).mean() for x in (warped_error, still_error,
                                                                                   hidden_error))
    assert warped_error < 0.5 * still_error and hidden_error > 2 * warped_error


@pytest.mark.slow
def test_the_backwards_video_is_the_scene_reversed_and_its_flow_brings_each_visible_pixel_back(door_scenes):
    """The second scene is the first played backwards: its frames in reverse order, and its flow (computed from the
    later frame's depth and the poses the other way round) takes every visible moving pixel of a forward pair back
    to where it started, to a fraction of a pixel; the pair at the same index instead (the order not reversed)
    misses by pixels."""
    s = door_scenes
    assert s.reversed.tolist() == [False, True] and np.array_equal(s.frames[1], s.frames[0, ::-1])
    checked = 0
    for k in range(7):
        moving = (np.linalg.norm(s.flows[0, k], axis=-1) > 0.5) & s.visible[0, k]
        ys, xs = np.nonzero(moving)
        uv = np.stack([xs, ys], 1).astype(np.float64)
        landed = uv + s.flows[0, k][ys, xs]
        back = warp(s.flows[1, 6 - k], landed, "nearest")
        if len(uv):
            assert np.percentile(np.linalg.norm(back - uv, axis=1), 90) < 0.5, k
            checked += 1
    assert checked >= 3
    first = np.nonzero((np.linalg.norm(s.flows[0, 0], axis=-1) > 0.5) & s.visible[0, 0])
    uv = np.stack(first[::-1], 1).astype(np.float64)
    unordered = warp(s.flows[1, 0], uv + s.flows[0, 0][first], "nearest")
    assert np.median(np.linalg.norm(unordered - uv, axis=1)) > 1.0


class _FakeEnv:
    """Stands in for MetaWorldRGBDEnv in `generate_pairs`: records what it was built with and that it was closed."""

    made: ClassVar[list[tuple[str, list[str], int]]] = []
    closed: ClassVar[list[str]] = []

    def __init__(self, task: str, cameras: list[str], image_size: int) -> None:
        self.task, self.image_size = task, image_size
        _FakeEnv.made.append((task, cameras, image_size))

    def close(self) -> None:
        _FakeEnv.closed.append(self.task)


def _fake_scene_pairs(env: _FakeEnv, cameras, seeds, perturb: bool, rng: np.random.Generator,
                      both_ways: bool = False) -> ScenePairs:
    """A scene per (seed, camera) of AVDC's 8 frames, drawn from `rng` (so a file shows which generator made it);
    the flow is 1 px right where `perturb` is set, else 0; every scene marked backwards with `both_ways`."""
    n, size = len(seeds) * len(cameras), env.image_size
    if env.task == "broken-v3":
        raise RuntimeError("simulator failed")
    return ScenePairs(frames=rng.integers(0, 256, (n, 8, size, size, 3), dtype=np.uint8),
                      flows=np.full((n, 7, size, size, 2), float(perturb), np.float32),
                      visible=np.ones((n, 7, size, size), bool), object_mask=np.ones((n, 8, size, size), bool),
                      cameras=np.array([c for _ in seeds for c in cameras]),
                      seeds=np.array([s for s in seeds for _ in cameras]), reversed=np.full(n, both_ways))


@pytest.fixture
def fake_simulator(monkeypatch: pytest.MonkeyPatch) -> type[_FakeEnv]:
    from lerobot_videoglue.correspondence import flow_pairs

    monkeypatch.setattr(flow_pairs, "MetaWorldRGBDEnv", _FakeEnv)
    monkeypatch.setattr(flow_pairs, "scene_pairs", _fake_scene_pairs)
    _FakeEnv.made, _FakeEnv.closed = [], []
    return _FakeEnv


def test_generation_resumes_at_the_first_missing_task_and_each_task_draws_from_its_own_generator(tmp_path,
                                                                                                  fake_simulator):
    """No simulator: a resumed generation builds only the missing task's env (closed after), writes what an
    uninterrupted run writes, and a task's draws come from `default_rng([rng_seed, crc32(task)])` alone."""
    kwargs = {"seeds": [3, 4], "image_size": 32, "cameras": ["corner2", "corner3"], "rng_seed": 5}
    first = generate_pairs(tmp_path / "a", ["reach-v3", "push-v3"], **kwargs)
    assert first == [tmp_path / "a" / "reach-v3.npz", tmp_path / "a" / "push-v3.npz"]
    assert fake_simulator.made == [("reach-v3", ["corner2", "corner3"], 32), ("push-v3", ["corner2", "corner3"], 32)]
    assert fake_simulator.closed == ["reach-v3", "push-v3"]
    stamp = first[0].stat().st_mtime_ns
    first[1].unlink()  # as if stopped after the first task
    fake_simulator.made.clear()
    again = generate_pairs(tmp_path / "a", ["reach-v3", "push-v3"], **kwargs)
    assert again == first and again[0].stat().st_mtime_ns == stamp and [m[0] for m in fake_simulator.made] == [
        "push-v3"]
    (alone,) = generate_pairs(tmp_path / "c", ["push-v3"], **kwargs)
    for task, path in (("reach-v3", again[0]), ("push-v3", again[1]), ("push-v3", alone)):
        expected = np.random.default_rng([5, zlib.crc32(task.encode())]).integers(0, 256, (4, 8, 32, 32, 3),
                                                                                  dtype=np.uint8)
        pairs = load_scene_pairs(path)
        assert np.array_equal(pairs.frames, expected), (task, path)
        assert pairs.cameras.tolist() == ["corner2", "corner3"] * 2 and pairs.seeds.tolist() == [3, 3, 4, 4]
        assert pairs.flows.min() == 1.0  # perturbed by default
    (still,) = generate_pairs(tmp_path / "d", ["push-v3"], **kwargs, perturb=False)
    assert load_scene_pairs(still).flows.max() == 0.0
    with pytest.raises(ValueError, match=r"push-v3.npz: made without the backwards videos, asked with: use another"):
        generate_pairs(tmp_path / "d", ["push-v3"], **kwargs, perturb=False, both_ways=True)
    (both,) = generate_pairs(tmp_path / "f", ["push-v3"], **kwargs, both_ways=True)
    assert load_scene_pairs(both).reversed.all()
    with pytest.raises(ValueError, match=r"push-v3.npz: made with the backwards videos, asked without: use another"):
        generate_pairs(tmp_path / "f", ["push-v3"], **kwargs)
    with pytest.raises(RuntimeError, match="simulator failed"):
        generate_pairs(tmp_path / "e", ["broken-v3"], **kwargs)
    assert fake_simulator.closed[-1] == "broken-v3" and not (tmp_path / "e" / "broken-v3.npz").exists()


def test_generation_defaults_are_128_pixels_every_fixed_camera_perturbed_from_seed_0_and_it_says_what_it_resumes(
        tmp_path, fake_simulator, caplog, capsys):
    from lerobot_videoglue.envs.metaworld_tasks import FIXED_CAMERAS

    with caplog.at_level("INFO", logger="lerobot_videoglue.correspondence.flow_pairs"):
        (path,) = generate_pairs(tmp_path, ["reach-v3"], seeds=[1])
    assert fake_simulator.made == [("reach-v3", list(FIXED_CAMERAS), 128)]
    pairs = load_scene_pairs(path)
    n = len(FIXED_CAMERAS)
    expected = np.random.default_rng([0, zlib.crc32(b"reach-v3")]).integers(0, 256, (n, 8, 128, 128, 3), np.uint8)
    assert np.array_equal(pairs.frames, expected) and pairs.flows.min() == 1.0
    bar = capsys.readouterr().err  # the progress bar: its name, and tasks as its unit
    assert re.search(r"(^|\r)flow pairs: 100%", bar) and re.search(r"\d(task/s|s/task)\]", bar), bar
    assert not caplog.records  # nothing was there before
    with caplog.at_level("INFO", logger="lerobot_videoglue.correspondence.flow_pairs"):
        generate_pairs(tmp_path, ["reach-v3", "push-v3"], seeds=[1])
    assert [r.getMessage() for r in caplog.records] == [f"flow pairs: 1 of 2 tasks already in {tmp_path}"]


@pytest.mark.slow
def test_a_generated_task_file_holds_the_simulators_scenes_with_the_tasks_own_perturbations(tmp_path):
    (path,) = generate_pairs(tmp_path, ["push-v3"], seeds=[0], image_size=32, cameras=["corner2"])
    env = MetaWorldRGBDEnv("push-v3", cameras=["corner2"], image_size=32)
    try:
        direct = scene_pairs(env, ["corner2"], [0], True, np.random.default_rng([0, zlib.crc32(b"push-v3")]))
    finally:
        env.close()
    stored = load_scene_pairs(path)
    assert stored.frames.shape == (1, 8, 32, 32, 3)
    for name in ("frames", "flows", "visible", "object_mask", "cameras", "seeds", "reversed"):
        assert np.array_equal(getattr(stored, name), getattr(direct, name)), name


def test_a_pairs_file_that_holds_objects_or_lacks_an_array_is_refused_by_name(tmp_path):
    np.savez(tmp_path / "evil.npz", **{name: np.array([object()], dtype=object) for name in
                                      ("frames", "flows", "visible", "object_mask", "cameras", "seeds",
                                       "reversed")})
    with pytest.raises(ValueError, match="allow_pickle"):
        load_scene_pairs(tmp_path / "evil.npz")
    np.savez(tmp_path / "other.npz", frames=np.zeros(1))
    with pytest.raises(ValueError, match=r"other\.npz: not a flow-pairs file \(missing \['flows'"):
        load_scene_pairs(tmp_path / "other.npz")
    with pytest.raises(ValueError, match=r"other\.npz: not a flow-pairs file \(missing \['reversed'\]\)"):
        generate_pairs(tmp_path, ["other"], seeds=[0])  # a file from before the backwards videos: regenerate it


def test_scene_pairs_round_trip_through_a_temporary_file_that_a_failed_write_never_puts_in_place(tmp_path,
                                                                                                   monkeypatch):
    """No simulator: two small scenes written and read back array by array (values and dtypes), nothing left
    beside the file, and a write that fails half-way leaves the earlier file whole."""
    rng = np.random.default_rng(0)
    pairs = ScenePairs(frames=rng.integers(0, 256, (2, 3, 4, 5, 3), dtype=np.uint8),
                       flows=rng.normal(size=(2, 2, 4, 5, 2)).astype(np.float32),
                       visible=rng.random((2, 2, 4, 5)) > 0.5, object_mask=rng.random((2, 3, 4, 5)) > 0.5,
                       cameras=np.array(["corner2", "corner3"]), seeds=np.array([7, 8]),
                       reversed=np.array([False, True]))
    path = tmp_path / "push-v3.npz"
    save_scene_pairs(path, pairs)
    back = load_scene_pairs(path)
    for name in ("frames", "flows", "visible", "object_mask", "cameras", "seeds", "reversed"):
        mine, theirs = getattr(pairs, name), getattr(back, name)
        assert mine.dtype == theirs.dtype and np.array_equal(mine, theirs), name
    assert [p.name for p in tmp_path.iterdir()] == ["push-v3.npz"]

    def fails_half_way(file, **arrays):
        Path(file).write_bytes(b"half")
        raise OSError("disk full")

    monkeypatch.setattr(np, "savez_compressed", fails_half_way)
    with pytest.raises(OSError, match="disk full"):
        save_scene_pairs(path, ScenePairs(**{**pairs.__dict__, "seeds": np.array([0, 0])}))
    assert load_scene_pairs(path).seeds.tolist() == [7, 8]


# The trainer.


def _target(h: int = 8, w: int = 8) -> tuple[torch.Tensor, torch.Tensor]:
    """A batch of one: the top quarter of rows moves 2 px right, the rest is static; every pixel visible."""
    target = torch.zeros(1, 2, h, w)
    target[:, 0, : h // 4] = 2.0
    return target, torch.ones(1, h, w, dtype=torch.bool)


def test_the_loss_averages_moving_and_static_pixels_separately_and_weights_later_updates_more():
    target, visible = _target()
    assert tf.sequence_loss([target.clone()], target, visible, 0.8) == 0
    off = target.clone()
    off[:, 0, :2] += 1.0  # moving pixels 1 px off
    off[:, 1, 2:] += 0.5  # static pixels 0.5 px off
    assert tf.sequence_loss([off], target, visible, 0.8).item() == pytest.approx(1.5)  # a plain mean: 0.625
    assert tf.sequence_loss([off, target], target, visible, 0.8).item() == pytest.approx(0.8 * 1.5)
    assert tf.sequence_loss([target, off], target, visible, 0.8).item() == pytest.approx(1.5)
    assert tf.sequence_loss([off, off, target], target, visible, 0.5).item() == pytest.approx(0.25 * 1.5 + 0.5 * 1.5)


def test_the_object_term_adds_its_weight_times_the_mean_error_over_the_visible_object_pixels():
    target, visible = _target()
    on_object = torch.zeros_like(visible)
    on_object[:, 6:, :4] = True  # 8 static object pixels, 2 of them hidden
    visible[:, 7, :2] = False
    off = target.clone()
    off[:, 0, 6:, :2] += 3.0  # 4 object pixels 3 px off, 2 of them hidden
    static = 3.0 * 2 / (6 * 8 - 2)  # the static half's mean: 2 visible pixels 3 px off
    assert tf.sequence_loss([off], target, visible, 0.8).item() == pytest.approx(static)
    assert tf.sequence_loss([off], target, visible, 0.8, on_object).item() == pytest.approx(static)  # weight 0: off
    with_object = tf.sequence_loss([off], target, visible, 0.8, on_object, object_weight=2.0).item()
    assert with_object == pytest.approx(static + 2.0 * 3.0 * 2 / 6)
    assert tf.sequence_loss([off, target], target, visible, 0.8, on_object, 2.0).item() == pytest.approx(
        0.8 * with_object)
    nothing = torch.zeros_like(visible)
    assert tf.sequence_loss([off], target, visible, 0.8, nothing, 2.0).item() == pytest.approx(static)


def test_the_loss_skips_hidden_pixels_and_flows_beyond_rafts_limit():
    target, visible = _target()
    wrong = target.clone()
    wrong[:, :, 0, 0] += 100.0
    visible[:, 0, 0] = False
    assert tf.sequence_loss([wrong], target, visible, 0.8) == 0
    far = target.clone()
    far[:, 0, 1, 1] = 500.0
    assert tf.sequence_loss([target], far, torch.ones_like(visible), 0.8) == 0


def test_end_point_errors_are_on_visible_object_pixels_and_on_visible_moving_pixels():
    flow = np.zeros((4, 4, 2), np.float32)
    flow[:2] = (1.0, 0.0)
    obj, visible = np.zeros((4, 4), bool), np.ones((4, 4), bool)
    obj[0, :2] = True
    visible[1, 0] = False
    predicted = flow.copy()
    predicted[0] += (3.0, 4.0)  # row 0: 5 px off
    errors = tf.end_point_errors(predicted[None], [{"flow": flow, "visible": visible, "object_mask": obj}])
    assert errors["epe_object_px"] == pytest.approx(5.0)
    assert errors["epe_moving_px"] == pytest.approx(5.0 * 4 / 7)  # 7 visible moving pixels, 4 of them 5 px off


def test_photometric_jitter_changes_both_frames_of_a_pair_alike_and_pairs_differently():
    frames = torch.rand(3, 1, 3, 6, 6) * 1.6 - 0.8
    pairs = torch.cat([frames, frames], dim=1)
    out = tf.photometric_jitter(pairs, torch.Generator().manual_seed(0))
    assert torch.equal(out[:, 0], out[:, 1]) and out.abs().max() <= 1.0
    change = (out[:, 0] - pairs[:, 0]).flatten(1).mean(1)
    assert not torch.allclose(change[0], change[1])


def _shift_pairs(count: int) -> list[dict[str, np.ndarray]]:
    rng = np.random.default_rng(0)
    pairs = []
    for _ in range(count):
        a = cv2.GaussianBlur(rng.integers(0, 255, (128, 128, 3), dtype=np.uint8), (5, 5), 0)
        flow = np.zeros((128, 128, 2), np.float32)
        flow[..., 0] = 2.0
        pairs.append({"frames": np.stack([a, np.roll(a, 2, axis=1)]), "flow": flow,
                      "visible": np.ones((128, 128), bool), "object_mask": np.ones((128, 128), bool)})
    return pairs


CONFIG = tf.FlowTrainConfig(steps=6, batch_size=2, num_flow_updates=2, eval_every=3, checkpoint_every=3,
                            eval_pairs=2)


@pytest.mark.slow
def test_a_stopped_training_continues_to_the_same_weights_as_an_uninterrupted_one(tmp_path, monkeypatch, one_thread):
    pairs = _shift_pairs(3)
    tf.train_flow(pairs, pairs, tmp_path / "whole", CONFIG)
    calls = {"n": 0}
    real = tf.sequence_loss

    def stopping_loss(*args, **kwargs):
        calls["n"] += 1
        if calls["n"] == 5:  # inside step 5: the checkpoint holds step 3
            raise KeyboardInterrupt
        return real(*args, **kwargs)

    monkeypatch.setattr(tf, "sequence_loss", stopping_loss)
    with pytest.raises(KeyboardInterrupt):
        tf.train_flow(pairs, pairs, tmp_path / "stopped", CONFIG)
    monkeypatch.setattr(tf, "sequence_loss", real)
    assert torch.load(tmp_path / "stopped" / tf.CHECKPOINT_FILE, weights_only=True)["step"] == 3
    tf.train_flow(pairs, pairs, tmp_path / "stopped", CONFIG)
    whole = torch.load(tmp_path / "whole" / tf.WEIGHTS_FILE, weights_only=True)
    resumed = torch.load(tmp_path / "stopped" / tf.WEIGHTS_FILE, weights_only=True)
    assert all(torch.equal(whole[k], resumed[k]) for k in whole)
    curve = json.loads((tmp_path / "stopped" / tf.CURVE_FILE).read_text())
    assert [e["step"] for e in curve["eval"]] == [3, 6] and curve["config"]["steps"] == 6


@pytest.mark.slow
def test_training_lowers_the_end_point_error_and_the_learned_backend_runs_its_weights(tmp_path, monkeypatch,
                                                                                      one_thread):
    pairs = _shift_pairs(2)
    config = tf.FlowTrainConfig(steps=24, batch_size=2, num_flow_updates=3, eval_every=4, checkpoint_every=24,
                                eval_pairs=2, lr=1e-3)
    curve = tf.train_flow(pairs, pairs, tmp_path, config)
    errors = [e["epe_moving_px"] for e in curve["eval"]]
    assert errors[-1] < 0.5 * errors[0], errors
    weights = tmp_path / tf.WEIGHTS_FILE
    frames = np.stack([cv2.resize(p, (64, 64)) for p in pairs[0]["frames"]])
    learned = make_flow_estimator("learned", weights=weights, num_flow_updates=3)
    assert learned.name == "learned"
    flows = learned(frames)
    assert flows.shape == (1, 64, 64, 2) and flows.dtype == np.float32
    np.testing.assert_array_equal(flows, make_flow_estimator("raft", weights=weights, num_flow_updates=3)(frames))
    monkeypatch.setattr(flow_module, "LEARNED_FLOW_WEIGHTS", weights)  # as if shipped
    np.testing.assert_array_equal(make_flow_estimator("learned", num_flow_updates=3)(frames), flows)


def _torchvision_raft_small(state: dict, frames: np.ndarray, updates: int) -> np.ndarray:
    """torchvision's RAFT-small with `state` on two (H, W, 3) uint8 frames (sides multiples of 8, >= 128): (H, W, 2);
    with RAFT-large's mask predictor where `state` holds one."""
    from torchvision.models.optical_flow import raft_small
    from torchvision.models.optical_flow.raft import MaskPredictor

    convex = any(k.startswith("mask_predictor.") for k in state)
    net = raft_small(weights=None, mask_predictor=MaskPredictor(in_channels=96, hidden_size=256, multiplier=0.25)
                     if convex else None).eval()
    net.load_state_dict(state)
    x = torch.from_numpy(frames).permute(0, 3, 1, 2).float() / 127.5 - 1.0  # RAFT's [-1, 1] input
    with torch.inference_mode():
        return net(x[:1], x[1:], num_flow_updates=updates)[-1][0].permute(1, 2, 0).numpy()


def test_the_learned_backend_is_raft_small_with_the_shipped_or_given_weights_and_twelve_updates(tmp_path, one_thread):
    rng = np.random.default_rng(0)
    texture = cv2.GaussianBlur(rng.integers(0, 256, (136, 136, 3), dtype=np.uint8), (5, 5), 1.5)
    frames = np.stack([texture[4:132, 4:132], texture[4:132, 2:130]])  # the scene moves 2 px right
    shipped = torch.load(flow_module.LEARNED_FLOW_WEIGHTS, map_location="cpu", weights_only=True)
    learned = make_flow_estimator("learned")
    assert learned.name == "learned"
    flows = learned(frames)
    assert flows.shape == (1, 128, 128, 2) and flows.dtype == np.float32
    np.testing.assert_allclose(flows[0], _torchvision_raft_small(shipped, frames, 12), atol=1e-4)
    torch.manual_seed(0)
    from torchvision.models.optical_flow import raft_small

    other = raft_small(weights=None).state_dict()
    torch.save(other, tmp_path / "other.pt")
    given = make_flow_estimator("learned", weights=tmp_path / "other.pt")(frames)
    np.testing.assert_allclose(given[0], _torchvision_raft_small(other, frames, 12), atol=1e-4)
    assert np.abs(given - flows).max() > 0.1


def test_the_learned_backend_builds_raft_small_with_the_settings_and_device_it_is_given(tmp_path, monkeypatch):
    built = []
    monkeypatch.setattr(flow_module, "raft_flow", lambda *args: built.append(args) or type("E", (), {})())
    (tmp_path / "w.pt").write_bytes(b"")
    estimator = flow_module.learned_flow(tmp_path / "w.pt", upsample=2.0, num_flow_updates=6, device="cuda:1")
    assert built == [(tmp_path / "w.pt", "small", 2.0, 6, "cuda:1", None)] and estimator.name == "learned"
    refined = flow_module.learned_flow(tmp_path / "w.pt", refine="dis")
    assert built[-1] == (tmp_path / "w.pt", "small", 1.0, 12, "cpu", "dis") and refined.name == "learned+dis"


def test_the_learned_backend_without_weights_says_how_to_train_them(tmp_path, monkeypatch):
    monkeypatch.setattr(flow_module, "LEARNED_FLOW_WEIGHTS", tmp_path / "none.pt")
    with pytest.raises(FileNotFoundError, match=r"none\.pt: train them with `videoglue-train-flow --out DIR`"):
        make_flow_estimator("learned")


def test_the_command_generates_pairs_trains_and_refuses_bad_flags(tmp_path, capsys, one_thread, fake_simulator):
    """The command's plumbing on the fake simulator (the real one's files are checked above)."""
    out = tmp_path / "run"
    args = ["--out", str(out), "--tasks", "reach-v3", "--seeds", "1", "--val-seeds", "1", "--cameras", "corner2",
            "--steps", "1", "--batch-size", "1", "--num-flow-updates", "1", "--eval-every", "1", "--threads", "1"]
    assert tf.main(args) == 0
    assert sorted(p.name for p in (out / "pairs" / "val").iterdir()) == [f"{t}.npz" for t in tf.HELD_OUT_TASKS]
    assert (out / tf.WEIGHTS_FILE).is_file() and "validation EPE" in capsys.readouterr().out
    curve = json.loads((out / tf.CURVE_FILE).read_text())
    assert curve["data"]["train_tasks"] == ["reach-v3"] and curve["data"]["train_pairs"] == 7
    assert curve["machine"]["torch_threads"] == 1 and len(curve["load_average_end"]) == 3
    assert curve["init"] is None and curve["data"]["both_ways"] is False
    assert curve["config"]["convex_upsampling"] is False
    assert tf.main([*args[:1], str(tmp_path / "convex"), *args[2:], "--convex-upsampling"]) == 0
    assert json.loads((tmp_path / "convex" / tf.CURVE_FILE).read_text())["config"]["convex_upsampling"] is True
    assert any(k.startswith("mask_predictor.") for k in torch.load(tmp_path / "convex" / tf.WEIGHTS_FILE,
                                                                    weights_only=True))
    assert tf.main([*args[:1], str(tmp_path / "both"), *args[2:], "--both-ways"]) == 0
    both = json.loads((tmp_path / "both" / tf.CURVE_FILE).read_text())["data"]
    assert both["both_ways"] is True and sorted(p.name for p in (tmp_path / "both" / "pairs").iterdir()) == [
        "train_both_ways", "val_both_ways"]
    assert load_scene_pairs(tmp_path / "both" / "pairs" / "train_both_ways" / "reach-v3.npz").reversed.all()
    first = torch.load(out / tf.WEIGHTS_FILE, weights_only=True)
    again = [*args[2:], "--out", str(tmp_path / "again"), "--pairs", str(out / "pairs"), "--lr", "1e-12"]
    assert tf.main([*again, "--init", str(out / tf.WEIGHTS_FILE)]) == 0  # one step of a vanishing rate: unchanged
    assert json.loads((tmp_path / "again" / tf.CURVE_FILE).read_text())["init"] == str(out / tf.WEIGHTS_FILE)
    started = torch.load(tmp_path / "again" / tf.WEIGHTS_FILE, weights_only=True)
    assert all(torch.equal(first[k], started[k]) for k in first)
    shutil.rmtree(tmp_path / "again")
    assert tf.main(again) == 0  # random weights instead
    fresh = torch.load(tmp_path / "again" / tf.WEIGHTS_FILE, weights_only=True)
    assert not all(torch.equal(first[k], fresh[k]) for k in first)
    for bad, message in ((["--init", str(tmp_path / "none.pt")], "no such weights file"),
                         (["--tasks", "window-open-v3"], "held out for validation"),
                         (["--cameras", "gripperPOV"], "move with the hand"),
                         (["--image-size", "64"], "needs >= 128 pixels"),
                         (["--tasks", "no-such-v3"], "unknown")):
        with pytest.raises(SystemExit):
            tf.main([*args, *bad])
        assert message in capsys.readouterr().err


def test_the_convex_upsamplers_starting_logits_are_bilinear_interpolation_between_cell_centres():
    import torch.nn.functional as F
    from torchvision.models.optical_flow._utils import upsample_flow

    coarse = torch.randn(2, 2, 6, 5, generator=torch.Generator().manual_seed(0))
    multiplier = tf.build_flow_net(convex_upsampling=True).mask_predictor.multiplier  # what the net scales them by
    logits = tf.bilinear_upsampling_logits() * multiplier
    up = upsample_flow(coarse, logits[None, :, None, None].expand(2, 576, 6, 5).contiguous())
    reference = 8 * F.interpolate(coarse, scale_factor=8, mode="bilinear", align_corners=False)
    # Inside the frame (the upsampler's 3 x 3 cells are zero-padded, bilinear interpolation repeats the edge).
    np.testing.assert_allclose(up[..., 4:-4, 4:-4], reference[..., 4:-4, 4:-4], atol=1e-3)
    assert tf.build_flow_net(convex_upsampling=True).mask_predictor.conv.weight.abs().max() == 0


def test_convex_upsampling_weights_load_into_the_learned_backend_and_fine_tune_from_plain_ones(tmp_path, one_thread):
    torch.manual_seed(0)
    convex = tf.build_flow_net(convex_upsampling=True)
    with torch.no_grad():
        convex.mask_predictor.conv.weight.normal_(std=0.1)  # a trained upsampler, not the bilinear start
    torch.save(convex.state_dict(), tmp_path / "convex.pt")
    rng = np.random.default_rng(0)
    texture = cv2.GaussianBlur(rng.integers(0, 256, (136, 136, 3), dtype=np.uint8), (5, 5), 1.5)
    frames = np.stack([texture[4:132, 4:132], texture[4:132, 2:130]])
    x = torch.from_numpy(frames).permute(0, 3, 1, 2).float() / 127.5 - 1.0
    with torch.inference_mode():
        expected = convex.eval()(x[:1], x[1:], num_flow_updates=4)[-1][0].permute(1, 2, 0).numpy()
    flows = make_flow_estimator("learned", weights=tmp_path / "convex.pt", num_flow_updates=4)(frames)
    np.testing.assert_allclose(flows[0], expected, atol=1e-4)

    plain = tf.build_flow_net().state_dict()
    torch.save(plain, tmp_path / "plain.pt")
    net = tf.build_flow_net(convex_upsampling=True)
    tf.load_init(net, tmp_path / "plain.pt", "cpu")
    state = net.state_dict()
    assert all(torch.equal(state[k], plain[k]) for k in plain)
    np.testing.assert_allclose(state["mask_predictor.conv.bias"], tf.bilinear_upsampling_logits())
    with pytest.raises(ValueError, match=r"convex\.pt has a convex upsampler: train with --convex-upsampling"):
        tf.load_init(tf.build_flow_net(), tmp_path / "convex.pt", "cpu")
    torch.save({**plain, "extra.weight": torch.zeros(1)}, tmp_path / "odd.pt")
    with pytest.raises(ValueError, match=r"odd\.pt does not fit RAFT-small"):
        tf.load_init(tf.build_flow_net(), tmp_path / "odd.pt", "cpu")
