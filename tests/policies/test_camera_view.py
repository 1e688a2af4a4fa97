"""The training-view check: resolution-free views, the view read from the dataset's frames, the refusal of an env
whose camera is elsewhere (LeRobot's own Meta-World env moves corner2) or that gives no camera matrix, and the acting
policies that record and check it."""

import mujoco
import numpy as np
import pytest
import torch
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.datasets.dataset_metadata import LeRobotDatasetMetadata
from lerobot.datasets.lerobot_dataset import LeRobotDataset
from lerobot.policies.factory import get_policy_class, make_policy_config

import lerobot_policy_videoglue  # noqa: F401  (registers the types)
from lerobot_videoglue.camera import projection_matrix
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
from lerobot_videoglue.keys import camera_keys
from lerobot_videoglue.policies.camera_view import VIEW_TOLERANCE, check_view, normalized_view, training_view

CAMERA = "corner2"
KEYS = camera_keys(CAMERA)
LEROBOT_CORNER2_POS = [0.75, 0.075, 0.7]  # lerobot/envs/metaworld.py, 0.6.1


def overhead(size: int, height: float = 1.2, fovy: float = 45.0) -> np.ndarray:
    return projection_matrix(np.array([0.0, 0.0, height]), np.eye(3), fovy, size, size)


def batch_of(matrix: np.ndarray, size: int, rows: int = 2) -> dict:
    return {KEYS.image: torch.zeros(rows, 3, size, size),
            KEYS.camera_matrix: torch.from_numpy(matrix).float().expand(rows, 3, 4).clone()}


def test_one_camera_at_two_resolutions_has_one_view_and_projects_a_point_to_the_same_image_fraction():
    small, large = normalized_view(overhead(32), 32, 32), normalized_view(overhead(128), 128, 128)
    np.testing.assert_allclose(small, large, atol=1e-12)
    point = np.array([0.1, -0.05, 0.0, 1.0])
    u, _, w = small @ point
    full = overhead(128) @ point
    assert abs((u / w + 0.5) * 128 - 0.5 - full[0] / full[2]) < 1e-9  # the 1 x 1 image's u, as a 128-px pixel


def test_a_projection_known_up_to_scale_is_the_same_view():
    np.testing.assert_allclose(normalized_view(2.5 * overhead(64), 64, 64), normalized_view(overhead(64), 64, 64),
                               atol=1e-12)


def test_a_camera_moved_by_a_centimetre_or_turned_is_another_view():
    base = normalized_view(overhead(64), 64, 64)
    moved = normalized_view(projection_matrix(np.array([0.01, 0.0, 1.2]), np.eye(3), 45.0, 64, 64), 64, 64)
    wider = normalized_view(overhead(64, fovy=50.0), 64, 64)
    assert np.abs(moved - base).max() > VIEW_TOLERANCE
    assert np.abs(wider - base).max() > VIEW_TOLERANCE


def write_matrices(root, matrices_per_episode: list[np.ndarray]) -> LeRobotDatasetMetadata:
    """A LeRobotDataset with one camera-matrix column (3 frames per episode, one matrix per episode)."""
    features = {KEYS.camera_matrix: {"dtype": "float32", "shape": (3, 4), "names": ["row", "col"]}}
    dataset = LeRobotDataset.create("local/views", fps=10, features=features, root=root, use_videos=False)
    for matrix in matrices_per_episode:
        for _ in range(3):
            dataset.add_frame({KEYS.camera_matrix: matrix.astype(np.float32), "task": "look"})
        dataset.save_episode()
    dataset.finalize()
    return LeRobotDatasetMetadata("local/views", root=root)


def test_training_view_is_read_from_the_datasets_frames_and_is_none_when_the_camera_moves_or_is_absent(tmp_path):
    proj = overhead(64)
    meta = write_matrices(tmp_path / "fixed", [proj, proj])
    np.testing.assert_allclose(training_view(meta, CAMERA, 64, 64), normalized_view(proj, 64, 64), atol=1e-6)
    moved = projection_matrix(np.array([0.0, 0.05, 1.2]), np.eye(3), 45.0, 64, 64)
    assert training_view(write_matrices(tmp_path / "moving", [proj, moved]), CAMERA, 64, 64) is None
    assert training_view(meta, "corner3", 64, 64) is None
    assert training_view(None, CAMERA, 64, 64) is None


def test_check_view_accepts_the_training_camera_at_another_resolution_and_refuses_a_moved_one():
    view = normalized_view(overhead(32), 32, 32).tolist()
    check_view(view, True, batch_of(overhead(96), 96), CAMERA)
    moved = projection_matrix(np.array([0.0, 0.03, 1.2]), np.eye(3), 45.0, 96, 96)
    with pytest.raises(ValueError, match="not the one this policy trained on.*check_view=false"):
        check_view(view, True, batch_of(moved, 96), CAMERA)
    check_view(view, False, batch_of(moved, 96), CAMERA)
    check_view(None, True, batch_of(moved, 96), CAMERA)


def test_an_env_without_a_camera_matrix_is_refused_naming_the_env_that_has_one():
    view = normalized_view(overhead(32), 32, 32).tolist()
    batch = {KEYS.image: torch.zeros(1, 3, 32, 32)}
    with pytest.raises(ValueError, match="gives no observation.camera_matrix.corner2.*metaworld_rgbd"):
        check_view(view, True, batch, CAMERA)
    check_view(view, False, batch, CAMERA)


def test_lerobots_moved_corner2_is_refused_and_our_corner2_accepted_at_any_resolution():
    """Meta-World's corner2 rendered by our env at 32 and 64 px is one view; moved to LeRobot 0.6.1's position it is
    another, which the check refuses."""
    envs = [MetaWorldRGBDEnv("push-v3", cameras=(CAMERA,), image_size=size) for size in (32, 64)]
    try:
        obs = [env.reset(seed=0)[0] for env in envs]
        view = normalized_view(obs[0][f"camera_matrix.{CAMERA}"], 32, 32).tolist()
        check_view(view, True, batch_of(obs[1][f"camera_matrix.{CAMERA}"], 64), CAMERA)
        sim = envs[1].sim
        sim.model.cam_pos[mujoco.mj_name2id(sim.model, mujoco.mjtObj.mjOBJ_CAMERA, CAMERA)] = LEROBOT_CORNER2_POS
        mujoco.mj_forward(sim.model, sim.data)
        moved = envs[1].render_camera(CAMERA)["camera_matrix"]
        with pytest.raises(ValueError, match="not the one this policy trained on"):
            check_view(view, True, batch_of(moved, 64), CAMERA)
    finally:
        for env in envs:
            env.close()


@pytest.mark.parametrize("name", ["videoglue", "videoglue_lowlevel", "avdc"])
def test_a_policy_trained_on_a_fixed_camera_keeps_its_view_and_refuses_an_env_without_one(tmp_path, name):
    camera, size = "front", 64
    keys = camera_keys(camera)
    features = {keys.camera_matrix: {"dtype": "float32", "shape": (3, 4), "names": ["row", "col"]}}
    dataset = LeRobotDataset.create("local/views", fps=10, features=features, root=tmp_path / "ds", use_videos=False)
    for _ in range(2):
        dataset.add_frame({keys.camera_matrix: overhead(size).astype(np.float32), "task": "look"})
    dataset.save_episode()
    dataset.finalize()
    config = make_policy_config(name, device="cpu", text_encoder="hashed")
    config.input_features = {keys.image: PolicyFeature(FeatureType.VISUAL, (3, size, size))}
    config.output_features = {"action": PolicyFeature(FeatureType.ACTION, (4,))}
    policy = get_policy_class(name)(config, dataset_meta=LeRobotDatasetMetadata("local/views", root=tmp_path / "ds"))
    np.testing.assert_allclose(policy.config.camera_view, normalized_view(overhead(size), size, size), atol=1e-6)
    batch = {keys.image: torch.rand(1, 3, size, size), "observation.state": torch.zeros(1, 4), "task": ["look"],
             "observation.subgoal": torch.rand(1, 3, size, size)}
    with pytest.raises(ValueError, match="gives no observation.camera_matrix.front"):
        policy.select_action(batch)
    moved = projection_matrix(np.array([0.0, 0.1, 1.2]), np.eye(3), 45.0, size, size)
    with pytest.raises(ValueError, match="not the one this policy trained on"):
        policy.select_action(batch | {keys.camera_matrix: torch.from_numpy(moved).float()[None]})
    if name == "videoglue_lowlevel":  # the training view acts
        same = batch | {keys.camera_matrix: torch.from_numpy(overhead(size)).float()[None]}
        assert policy.select_action(same).shape == (1, 4)
