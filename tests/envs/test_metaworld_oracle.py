"""Simulator snapshots replay bit-exactly; expert videos keep the frames a direct rollout renders and leave the env
as it was; AVDC's tasks mask the part to grasp or push, chosen by name."""

import numpy as np
import pytest

from lerobot_videoglue.envs.metaworld_experts import expert_action
from lerobot_videoglue.envs.metaworld_oracle import avdc_frame_steps, expert_video
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv, select_geoms


@pytest.fixture(scope="module")
def door_env():
    env = MetaWorldRGBDEnv("door-open-v3", cameras="corner2", image_size=64)
    env.reset(seed=1)
    yield env
    env.close()


def expert_steps(env: MetaWorldRGBDEnv, n: int) -> np.ndarray:
    states = []
    for _ in range(n):
        env.step_without_render(expert_action(env.task, env.raw_observation))
        states.append(env.raw_observation.copy())
    return np.stack(states)


def test_restore_replays_bit_exactly(door_env):
    env = door_env
    env.reset(seed=1)
    expert_steps(env, 20)
    snap = env.snapshot()
    first = expert_steps(env, 40)
    env.restore(snap)
    np.testing.assert_array_equal(expert_steps(env, 40), first)  # observation slice 18:36 (previous frame) too
    assert env.sim.curr_path_length == 60


def test_expert_video_keeps_the_frames_a_rollout_renders_and_restores_the_env(door_env):
    env = door_env
    env.reset(seed=1)
    expert_steps(env, 5)
    before, path_length = env.raw_observation.copy(), env.sim.curr_path_length
    video = expert_video(env, [0, 3, 7], views=("rgb", "depth", "mask"))
    np.testing.assert_array_equal(env.raw_observation, before)
    assert env.sim.curr_path_length == path_length
    assert video.views["rgb"].shape == (3, 64, 64, 3) and video.views["depth"].shape == (3, 64, 64)
    # The same frames, rendered by stepping the expert here.
    direct = [env.render_camera("corner2")["rgb"]]
    for _ in range(7):
        env.step_without_render(expert_action(env.task, env.raw_observation))
        direct.append(env.render_camera("corner2")["rgb"])
    np.testing.assert_array_equal(video.views["rgb"], np.stack(direct)[[0, 3, 7]])


def test_avdc_frames_cover_the_whole_rollout(door_env):
    assert avdc_frame_steps(100) == [0, 14, 28, 42, 57, 71, 85, 99]
    env = door_env
    env.reset(seed=1)
    video = expert_video(env, avdc_frame_steps, views=("rgb",))
    assert video.success and video.length == video.success_step + 11  # 10 steps after success, plus the start
    assert video.steps[0] == 0 and video.steps[-1] == video.length - 1 and len(video.steps) == 8
    with pytest.raises(ValueError, match="outside the rollout"):
        expert_video(env, [video.length + 5])


def assert_fastest_pixel_moves_with_its_body(video, flow: np.ndarray, start: int, end: int) -> np.ndarray:
    """The pixel of frame `start` that moves most (on the arm), lifted to 3-D with that frame's depth and moved with
    its body from frame `start` to frame `end`, lands where the flow says. Returns frame `start`'s segmentation."""
    from lerobot_videoglue.camera import backproject, project

    seg = video.views["segmentation"][start]
    v, u = np.unravel_index(np.argmax(np.linalg.norm(flow, axis=-1)), seg.shape)
    assert np.linalg.norm(flow[v, u]) > 2.0
    body = video.geom_bodies[seg[v, u]]
    pixel = np.array([[u, v]], float)
    point = backproject(video.camera_matrix, pixel, video.views["depth"][start][v, u])[0]
    r0, p0 = video.body_poses[start, body, :, :3], video.body_poses[start, body, :, 3]
    r1, p1 = video.body_poses[end, body, :, :3], video.body_poses[end, body, :, 3]
    moved = r1 @ r0.T @ (point - p0) + p1
    np.testing.assert_allclose(pixel[0] + flow[v, u], project(video.camera_matrix, moved)[0][0], atol=1e-3)
    return seg


def test_true_flow_of_the_expert_video_moves_pixels_where_the_bodies_go(door_env):
    door_env.reset(seed=1)
    video = expert_video(door_env, [0, 15], views=("rgb", "depth", "segmentation"), poses=True)
    (flow,) = video.true_flows()
    seg = assert_fastest_pixel_moves_with_its_body(video, flow, 0, 1)
    table = np.isin(seg, np.flatnonzero(video.geom_bodies == 0))
    assert np.abs(flow[table]).max() < 1e-6  # static world geoms do not move


def test_backward_true_flow_moves_the_later_frame_back_where_the_bodies_were(door_env):
    door_env.reset(seed=1)
    video = expert_video(door_env, [0, 8, 15], views=("rgb", "depth", "segmentation"), poses=True)
    back = video.true_flows(backward=True)
    assert back.shape == video.true_flows().shape
    for k in (0, 1):  # entry k: from frame k + 1 back to frame k
        assert_fastest_pixel_moves_with_its_body(video, back[k], k + 1, k)
    np.testing.assert_array_equal(video.true_flows(), video.true_flows(backward=False))  # forward unchanged


def test_door_open_mask_is_the_handle_not_the_door(door_env):
    env = door_env
    env.reset(seed=1)
    view = env.render_camera("corner2")
    handle = env.sim.model.geom("handle").id
    assert view["mask"].any()
    np.testing.assert_array_equal(view["mask"].astype(bool), view["segmentation"] == handle)
    with pytest.raises(ValueError, match="'knob' is not among"):
        select_geoms(env.sim.model, np.array([handle]), ["knob"])
