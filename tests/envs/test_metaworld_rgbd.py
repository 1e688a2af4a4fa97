"""The metaworld_rgbd env: geometry of camera matrices, depth and masks, orientation, config errors."""

import numpy as np
import pytest

from lerobot_videoglue.camera import backproject, project
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv

CORNERS = ("corner", "corner2", "corner3")


@pytest.fixture(scope="module")
def push_env():
    env = MetaWorldRGBDEnv("push-v3", cameras=CORNERS, image_size=128)
    obs, _ = env.reset(seed=3)
    yield env, obs
    env.close()


def distance_to_mask(mask: np.ndarray, uv: np.ndarray) -> float:
    ys, xs = np.nonzero(mask)
    assert len(xs) > 0, "object mask is empty"
    return float(np.min(np.hypot(xs - uv[0], ys - uv[1])))


@pytest.mark.parametrize("task", ["push-v3", "assembly-v3", "drawer-open-v3", "door-open-v3", "faucet-open-v3"])
def test_true_object_position_projects_into_object_mask(task):
    env = MetaWorldRGBDEnv(task, cameras=("corner2", "corner3"), image_size=128)
    try:
        obs, _ = env.reset(seed=0)
        for cam in env.cameras:
            uv, depth = project(obs[f"camera_matrix.{cam}"].astype(np.float64), env.object_position())
            assert depth[0] > 0.1
            assert distance_to_mask(obs[f"object_mask.{cam}"], uv[0]) < 1.0, (task, cam, uv)
    finally:
        env.close()


def test_depth_pixel_backprojects_and_reprojects_to_the_same_pixel(push_env):
    _, obs = push_env
    rng = np.random.default_rng(0)
    for cam in CORNERS:
        proj = obs[f"camera_matrix.{cam}"].astype(np.float64)
        pixels = rng.uniform(0, 127, size=(50, 2))
        depth = obs[f"depth.{cam}"][pixels[:, 1].round().astype(int), pixels[:, 0].round().astype(int)]
        uv, z = project(proj, backproject(proj, pixels, depth))
        assert np.abs(uv - pixels).max() < 0.5
        np.testing.assert_allclose(z, depth, rtol=1e-4)


def test_depth_at_the_object_pixel_lifts_to_the_object(push_env):
    env, obs = push_env
    for cam in CORNERS:
        proj = obs[f"camera_matrix.{cam}"].astype(np.float64)
        uv, _ = project(proj, env.object_position())
        u, v = np.round(uv[0]).astype(int)
        lifted = backproject(proj, uv, obs[f"depth.{cam}"][v, u])[0]
        assert np.linalg.norm(lifted - env.object_position()) < 0.05, cam  # the puck's radius is ~2 cm


def test_image_depth_and_mask_share_one_upright_orientation(push_env):
    env, obs = push_env
    for cam in CORNERS:
        rgb = obs["pixels"][cam].astype(np.float64).mean(-1)
        depth = np.clip(obs[f"depth.{cam}"], 0, 3.0)
        # Upright: the table is below the horizon, so the bottom rows are nearer than the top rows.
        assert np.median(depth[-32:]) < np.median(depth[:32]), cam
        # Depth edges coincide with colour edges in the same orientation, not in the rotated one.
        edges_rgb = np.hypot(*np.gradient(rgb))
        edges_depth = np.hypot(*np.gradient(depth))
        same = np.corrcoef(edges_rgb.ravel(), edges_depth.ravel())[0, 1]
        rotated = np.corrcoef(edges_rgb.ravel(), np.rot90(edges_depth, 2).ravel())[0, 1]
        assert same > rotated + 0.1, (cam, same, rotated)
        # The mask covers the object where depth says it is: near the projected object depth.
        proj = obs[f"camera_matrix.{cam}"].astype(np.float64)
        _, object_depth = project(proj, env.object_position())
        mask = obs[f"object_mask.{cam}"].astype(bool)
        assert np.abs(np.median(obs[f"depth.{cam}"][mask]) - object_depth[0]) < 0.05, cam


def test_step_reports_success_and_keeps_shapes(push_env):
    env, _ = push_env
    obs, _, terminated, truncated, info = env.step(np.zeros(4, np.float32))
    assert set(info) >= {"is_success"} and not terminated and not truncated
    assert obs["pixels"]["corner"].shape == (128, 128, 3) and obs["pixels"]["corner"].dtype == np.uint8
    assert obs["depth.corner"].shape == (128, 128) and obs["depth.corner"].dtype == np.float32
    assert obs["camera_matrix.corner"].shape == (3, 4)
    assert obs["agent_pos"].shape == (4,)
    assert env.task_description == "Push the puck to a goal"


def test_unknown_task_error_lists_valid_names():
    with pytest.raises(ValueError, match="door-open-v3.*") as err:
        MetaWorldRGBDEnv("door-opne-v3")
    assert "door-opne-v3" in str(err.value) and "window-close-v3" in str(err.value)


def test_unknown_camera_is_refused():
    with pytest.raises(ValueError, match="corner4"):
        MetaWorldRGBDEnv("push-v3", cameras="corner4")


def test_expert_reaches_success_which_terminates_the_episode():
    from lerobot_videoglue.envs.metaworld_experts import expert_policy

    env = MetaWorldRGBDEnv("button-press-v3", cameras="corner2", image_size=32, episode_length=200)
    try:
        env.reset(seed=0)
        policy = expert_policy(env.task)
        for _ in range(200):
            _, _, terminated, truncated, info = env.step(policy.get_action(env.raw_observation))
            if terminated or truncated:
                break
        assert terminated and info["is_success"] and not truncated
    finally:
        env.close()


def test_episode_length_truncates_without_success():
    env = MetaWorldRGBDEnv("button-press-v3", cameras="corner2", image_size=32, episode_length=3)
    try:
        env.reset(seed=0)
        flags = [env.step(np.zeros(4, np.float32))[2:4] for _ in range(3)]
        assert flags == [(False, False), (False, False), (False, True)]
    finally:
        env.close()


@pytest.mark.parametrize("camera", ["corner2", "topview"])  # corner2 renders upside down: cropped once upright
def test_a_cropped_view_is_the_window_of_a_larger_render_with_that_windows_camera_matrix(camera):
    from lerobot_videoglue.camera import crop_camera_matrix

    full = MetaWorldRGBDEnv("push-v3", cameras=(camera,), image_size=80)
    cropped = MetaWorldRGBDEnv("push-v3", cameras=(camera,), image_size=40, crop=(0.25, 0.5, 0.5))
    try:
        assert cropped.render_size == 80 and cropped.crop_offset == (20, 40)
        whole, _ = full.reset(seed=2)
        window, _ = cropped.reset(seed=2)
        rows, cols = slice(20, 60), slice(40, 80)
        np.testing.assert_array_equal(window["pixels"][camera], whole["pixels"][camera][rows, cols])
        for key in (f"depth.{camera}", f"object_mask.{camera}"):
            assert window[key].shape == (40, 40)
            np.testing.assert_array_equal(window[key], whole[key][rows, cols])
        full_matrix, crop_matrix = (o[f"camera_matrix.{camera}"].astype(np.float64) for o in (whole, window))
        np.testing.assert_allclose(crop_matrix, crop_camera_matrix(full_matrix, 20, 40), rtol=1e-5)
        uv_full, _ = project(full_matrix, cropped.object_position())
        uv_crop, _ = project(crop_matrix, cropped.object_position())
        np.testing.assert_allclose(uv_crop, uv_full - [40, 20], atol=1e-3)  # (u, v): columns, rows
        assert cropped.observation_space["pixels"][camera].shape == (40, 40, 3)
    finally:
        full.close()
        cropped.close()


def test_a_crop_renders_beyond_meta_worlds_offscreen_buffer():
    env = MetaWorldRGBDEnv("push-v3", cameras=("corner2",), image_size=128, crop=(0.3, 0.3, 0.25))
    try:
        obs, _ = env.reset(seed=0)  # the frame is rendered at 512 x 512, above Meta-World's 640 x 480 buffer
        assert env.render_size == 512 and obs["pixels"]["corner2"].shape == (128, 128, 3)
        assert obs["pixels"]["corner2"].std() > 5  # a picture, not an empty buffer
    finally:
        env.close()


def test_a_crop_outside_the_frame_or_not_three_fractions_is_refused_naming_the_field():
    from lerobot_videoglue.envs.configuration_metaworld_rgbd import MetaWorldRGBDEnvConfig
    from lerobot_videoglue.envs.metaworld_tasks import crop_window, parse_crop

    with pytest.raises(ValueError, match=r"`env.crop` \(top, left, side\) = \(0.6, 0.0, 0.5\) must have"):
        MetaWorldRGBDEnvConfig(crop=[0.6, 0.0, 0.5])
    with pytest.raises(ValueError, match="`crop` must be"):
        MetaWorldRGBDEnv("push-v3", crop=(0.1, 0.1))
    with pytest.raises(ValueError, match="`--crop`: expected three numbers"):
        parse_crop("0.1,a,0.5", "--crop")
    with pytest.raises(ValueError, match="0 < side <= 1"):
        parse_crop("0,0,0", "--crop")
    assert parse_crop("0.1,0.2,0.5") == (0.1, 0.2, 0.5)
    assert crop_window(64, None) == (64, (0, 0)) and crop_window(64, (0.0, 0.5, 0.5)) == (128, (0, 64))
    assert crop_window(30, (0.5, 0.5, 0.5)) == (60, (30, 30))  # the window ends at the frame's edge
    config = MetaWorldRGBDEnvConfig(crop=[0.25, 0.5, 0.5], image_size=40)
    assert config.gym_kwargs["crop"] == [0.25, 0.5, 0.5]
    env = config.create_envs(1)["door-open-v3"][0]
    try:
        assert env.envs[0].unwrapped.crop_offset == (20, 40)
    finally:
        env.close()
