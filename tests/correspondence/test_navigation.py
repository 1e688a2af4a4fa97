"""AVDC's navigation mode on a textured wall seen by a pinhole camera moved by known motions: the camera motion is
recovered and mapped to MoveAhead / RotateLeft / RotateRight / Done."""

import cv2
import numpy as np
from scenes import texture

from lerobot_videoglue.camera import intrinsics
from lerobot_videoglue.correspondence.flow import make_flow_estimator, rigid_flow
from lerobot_videoglue.correspondence.navigation import (
    camera_motion,
    intrinsics_projection,
    navigation_actions,
    scene_motions,
)
from lerobot_videoglue.correspondence.rigid import so3_exp

SIZE = 64
K = intrinsics(90.0, SIZE, SIZE)  # iTHOR's 90-degree camera at 64x64
WALL = 2.0  # metres ahead, facing the camera


def wall_flows(rotation: np.ndarray, translation: np.ndarray, steps: int = 2) -> np.ndarray:
    """Exact flows of the static wall when the scene moves by (R, t) in camera coordinates at every step."""
    proj = intrinsics_projection(K)
    normal, offset = np.array([0.0, 0.0, 1.0]), WALL
    flows = []
    v, u = np.mgrid[0:SIZE, 0:SIZE]
    rays = np.linalg.solve(K, np.stack([u.ravel(), v.ravel(), np.ones(u.size)]))  # depth-1 points
    for _ in range(steps):
        depth = (offset / (normal @ rays)).reshape(SIZE, SIZE)
        flows.append(rigid_flow(depth, proj, np.zeros((SIZE, SIZE), int), rotation[None], translation[None]))
        normal = rotation @ normal
        offset = offset + normal @ translation
    return np.stack(flows)


def yaw(degrees: float) -> np.ndarray:
    """Scene rotation seen by a camera that turns left by `degrees` (about its down axis y)."""
    return so3_exp(np.array([0.0, np.deg2rad(degrees), 0.0]))


DEPTH = np.full((SIZE, SIZE), WALL)


def test_camera_moving_forward_turning_or_still_gives_the_reference_actions():
    ahead = wall_flows(np.eye(3), np.array([0.0, 0.0, -0.25]))
    assert navigation_actions(ahead, DEPTH, K) == ["MoveAhead", "MoveAhead"]
    assert navigation_actions(wall_flows(yaw(45), np.zeros(3), steps=1), DEPTH, K) == ["RotateLeft"]
    assert navigation_actions(wall_flows(yaw(-45), np.zeros(3), steps=1), DEPTH, K) == ["RotateRight"]
    assert navigation_actions(np.zeros((3, SIZE, SIZE, 2), np.float32), DEPTH, K) == ["Done"]


def test_camera_motion_is_the_inverse_of_the_scene_motion():
    (scene,) = scene_motions(wall_flows(yaw(20), np.array([0.0, 0.0, -0.1]), steps=1), DEPTH, K)
    np.testing.assert_allclose(scene[:3, :3], yaw(20), atol=1e-3)
    np.testing.assert_allclose(scene[:3, 3], [0.0, 0.0, -0.1], atol=1e-3)
    cam = camera_motion(scene)
    np.testing.assert_allclose(cam[:3, :3], yaw(20).T, atol=1e-3)  # the camera turned the other way
    np.testing.assert_allclose(cam @ scene, np.eye(4), atol=1e-9)


def test_moving_ahead_from_rendered_frames_and_dis_flow():
    # Render the wall's texture as the camera moves 0.25 m toward it (a homography), estimate flow with DIS.
    base = texture((SIZE, SIZE), seed=3, blur=1.5)
    zoom = K @ (np.eye(3) + np.outer([0.0, 0.0, -0.25], [0.0, 0.0, 1.0]) / WALL) @ np.linalg.inv(K)
    frames = [base]
    for _ in range(2):
        frames.append(cv2.warpPerspective(frames[-1], zoom, (SIZE, SIZE), borderMode=cv2.BORDER_REFLECT))
    flows = make_flow_estimator("dis", upsample=2.0)(np.stack(frames))
    assert navigation_actions(flows, DEPTH, K) == ["MoveAhead", "MoveAhead"]
