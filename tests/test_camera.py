"""Pinhole maths of `lerobot_videoglue.camera` against closed forms and OpenCV (an independent implementation)."""

import re

import cv2
import numpy as np
import pytest

from lerobot_videoglue.camera import (
    backproject,
    camera_center,
    decompose_projection,
    intrinsics,
    project,
    projection_matrix,
    resize_camera_matrix,
    resize_pixels,
)

H, W, FOVY = 48, 64, 45.0


def mujoco_camera(yaw_deg: float = 30.0, pitch_deg: float = -40.0) -> tuple[np.ndarray, np.ndarray]:
    """A MuJoCo-style camera: position (3,) and orientation whose columns are x right, y up, z backwards."""
    yaw, pitch = np.deg2rad(yaw_deg), np.deg2rad(pitch_deg)
    forward = np.array([np.cos(pitch) * np.cos(yaw), np.cos(pitch) * np.sin(yaw), np.sin(pitch)])
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    return np.array([0.3, -0.8, 1.1]), np.stack([right, up, -forward], axis=1)


def random_points_in_view(proj: np.ndarray, n: int, seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    pixels = rng.uniform([0, 0], [W - 1, H - 1], size=(n, 2))
    return backproject(proj, pixels, rng.uniform(0.4, 2.0, size=n))


def test_intrinsics_match_the_mujoco_closed_form():
    k = intrinsics(FOVY, H, W)
    f = (H / 2) / np.tan(np.deg2rad(FOVY) / 2)
    np.testing.assert_allclose(k, [[f, 0, (W - 1) / 2], [0, f, (H - 1) / 2], [0, 0, 1]])


def test_a_point_on_the_axis_lands_on_the_principal_point_and_the_fov_edge_on_the_image_edge():
    pos, axes = mujoco_camera()
    proj = projection_matrix(pos, axes, FOVY, H, W)
    right, up, back = axes.T
    d = 1.7
    half = d * np.tan(np.deg2rad(FOVY) / 2)
    points = np.stack([pos - d * back, pos - d * back + half * up, pos - d * back + 0.25 * right])
    pixels, depth = project(proj, points)
    f = (H / 2) / np.tan(np.deg2rad(FOVY) / 2)
    # on the axis: the image centre; half the vertical field of view up: the top edge (v = -0.5, the pixel edge)
    np.testing.assert_allclose(pixels[0], [(W - 1) / 2, (H - 1) / 2], atol=1e-9)
    np.testing.assert_allclose(pixels[1], [(W - 1) / 2, -0.5], atol=1e-9)
    np.testing.assert_allclose(pixels[2], [(W - 1) / 2 + f * 0.25 / d, (H - 1) / 2], atol=1e-9)
    np.testing.assert_allclose(depth, [d, d, d], atol=1e-12)


def test_rotated_matrix_draws_the_image_rotated_by_180_degrees():
    pos, axes = mujoco_camera()
    upright = projection_matrix(pos, axes.reshape(9), FOVY, H, W)
    rotated = projection_matrix(pos, axes, FOVY, H, W, rotate_180=True)
    points = random_points_in_view(upright, 20)
    (uv, depth), (uv_rot, depth_rot) = project(upright, points), project(rotated, points)
    np.testing.assert_allclose(uv_rot, np.stack([W - 1 - uv[:, 0], H - 1 - uv[:, 1]], 1), atol=1e-9)
    np.testing.assert_allclose(depth_rot, depth, atol=1e-12)
    np.testing.assert_allclose(backproject(rotated, uv_rot, depth_rot), points, atol=1e-9)


@pytest.mark.parametrize("rotate", [False, True])
def test_projection_agrees_with_opencv_project_points(rotate):
    pos, axes = mujoco_camera(-70.0, -25.0)
    proj = projection_matrix(pos, axes, FOVY, H, W, rotate_180=rotate)
    k, rot, t = decompose_projection(proj)
    points = random_points_in_view(proj, 30, seed=1)
    reference, _ = cv2.projectPoints(points, cv2.Rodrigues(rot)[0], t, k, None)
    pixels, depth = project(proj, points)
    np.testing.assert_allclose(pixels, reference[:, 0], atol=1e-6)
    np.testing.assert_allclose(depth, (points @ rot.T + t)[:, 2], atol=1e-9)


def test_backprojection_inverts_projection():
    pos, axes = mujoco_camera()
    proj = projection_matrix(pos, axes, FOVY, H, W)
    points = np.random.default_rng(2).normal([0.0, 0.5, 0.2], 0.2, size=(25, 3))
    pixels, depth = project(proj, points)
    np.testing.assert_allclose(backproject(proj, pixels, depth), points, atol=1e-9)
    np.testing.assert_allclose(backproject(proj, pixels[3], depth[3]), points[3:4], atol=1e-9)  # one pixel


def test_resized_matrix_projects_where_opencv_resize_moves_the_pixel():
    """cv2.resize (bilinear, half-pixel centres) of a horizontal/vertical ramp image gives each output pixel the
    source coordinate it samples; resize_pixels must send that source coordinate to the output pixel."""
    src_hw, dst_hw = (H, W), (80, 96)
    ramp_u = np.tile(np.arange(W, dtype=np.float32), (H, 1))
    ramp_v = np.tile(np.arange(H, dtype=np.float32)[:, None], (1, W))
    sampled_u = cv2.resize(ramp_u, dst_hw[::-1], interpolation=cv2.INTER_LINEAR)
    sampled_v = cv2.resize(ramp_v, dst_hw[::-1], interpolation=cv2.INTER_LINEAR)
    out = np.array([[30, 40], [5, 70], [88, 11]])  # (u', v') away from the clamped border
    source = np.stack([sampled_u[out[:, 1], out[:, 0]], sampled_v[out[:, 1], out[:, 0]]], 1)
    np.testing.assert_allclose(resize_pixels(source, src_hw, dst_hw), out, atol=1e-4)

    pos, axes = mujoco_camera()
    proj = projection_matrix(pos, axes, FOVY, H, W)
    points = random_points_in_view(proj, 10, seed=3)
    (uv, depth), (uv2, depth2) = project(proj, points), project(resize_camera_matrix(proj, src_hw, dst_hw), points)
    np.testing.assert_allclose(uv2, resize_pixels(uv, src_hw, dst_hw), atol=1e-9)
    np.testing.assert_allclose(depth2, depth, atol=1e-12)
    np.testing.assert_allclose(resize_pixels([[0.0, 0.0]], (4, 4), (8, 16)), [[1.5, 0.5]])
    sub_pixel = np.array([[0.7, 0.3], [1.1, 2.9]], np.float32)  # float32 input, float64 arithmetic
    expected = (sub_pixel.astype(np.float64) + 0.5) * [96 / W, 80 / H] - 0.5
    np.testing.assert_array_equal(resize_pixels(sub_pixel, src_hw, dst_hw), expected)


@pytest.mark.parametrize("sizes", [((0, 4), (8, 8)), ((4, 0), (8, 8)), ((4, 4), (0, 8)), ((4, 4), (8, 0))])
def test_resize_refuses_empty_images(sizes):
    with pytest.raises(ValueError, match=re.escape(f"positive, got {sizes[0]} -> {sizes[1]}")):
        resize_camera_matrix(np.eye(3, 4), *sizes)


def test_resize_accepts_a_one_pixel_side():
    np.testing.assert_allclose(resize_camera_matrix(np.eye(3, 4), (1, 4), (2, 8)), np.diag([2.0, 2.0, 1.0]) @
                               np.eye(3, 4) + np.array([[0, 0, 0.5, 0], [0, 0, 0.5, 0], [0, 0, 0, 0]]))


@pytest.mark.parametrize("rotate", [False, True])
def test_camera_centre_is_the_mujoco_camera_position(rotate):
    pos, axes = mujoco_camera()
    proj = projection_matrix(pos, axes, FOVY, H, W, rotate_180=rotate)
    np.testing.assert_allclose(camera_center(proj), pos, atol=1e-9)
    np.testing.assert_allclose(proj @ np.append(camera_center(proj), 1.0), 0.0, atol=1e-9)


@pytest.mark.parametrize("scale", [1.0, 3.5, -2.0])
def test_decomposition_agrees_with_opencv(scale):
    pos, axes = mujoco_camera(10.0, -60.0)
    proj = projection_matrix(pos, axes, FOVY, H, W, rotate_180=True)
    k, rot, t = decompose_projection(scale * proj)
    k_cv, rot_cv, centre_cv = cv2.decomposeProjectionMatrix(proj)[:3]
    np.testing.assert_allclose(k, k_cv / k_cv[2, 2], atol=1e-9)
    np.testing.assert_allclose(k, intrinsics(FOVY, H, W), atol=1e-9)  # centred principal point: K survives the flip
    np.testing.assert_allclose(rot, rot_cv, atol=1e-9)
    np.testing.assert_allclose(np.linalg.det(rot), 1.0, atol=1e-12)
    np.testing.assert_allclose(-rot.T @ t, centre_cv[:3, 0] / centre_cv[3, 0], atol=1e-9)
    np.testing.assert_allclose(k @ np.concatenate([rot, t[:, None]], 1), proj, atol=1e-9)
