"""Pinhole camera maths for MuJoCo cameras: 3x4 projection matrices, projection and back-projection.

Conventions. Pixel coordinates (u, v) have u to the right and v down, with pixel centres at integer values
(the centre of the top-left pixel is (0, 0)). Depth is the planar distance along the optical axis, in metres,
which is what `mujoco.Renderer` returns with depth rendering on. A projection matrix P (3x4) maps a world
point X (metres) to homogeneous pixels: [u*w, v*w, w] = P @ [X, 1], and its last row is [r3 | t3], so
w is the point's depth. That property survives a 180-degree image rotation, so back-projection is the same
formula for flipped and upright images.
"""

import numpy as np


def intrinsics(fovy_deg: float, height: int, width: int) -> np.ndarray:
    """(3, 3) intrinsic matrix of a MuJoCo camera with square pixels: f = (H / 2) / tan(fovy / 2) pixels."""
    f = 0.5 * height / np.tan(np.deg2rad(fovy_deg) / 2.0)
    return np.array([[f, 0.0, (width - 1) / 2.0], [0.0, f, (height - 1) / 2.0], [0.0, 0.0, 1.0]])


def projection_matrix(
    cam_pos: np.ndarray, cam_mat: np.ndarray, fovy_deg: float, height: int, width: int, rotate_180: bool = False
) -> np.ndarray:
    """(3, 4) world-to-pixel projection for a MuJoCo camera.

    Args:
        cam_pos: (3,) camera position in the world, metres (`data.cam_xpos[i]`).
        cam_mat: (3, 3) or (9,) camera orientation (`data.cam_xmat[i]`); its columns are the camera's x (right),
            y (up) and z (backwards: MuJoCo/OpenGL cameras look along -z) axes in world coordinates.
        fovy_deg: vertical field of view in degrees (`model.cam_fovy[i]`).
        height, width: image size in pixels.
        rotate_180: the returned image is rotated by 180 degrees (flipped on both axes); the matrix follows it.
    """
    axes = np.asarray(cam_mat, dtype=np.float64).reshape(3, 3)
    # OpenGL camera (x right, y up, z back) -> vision camera (x right, y down, z forward).
    world_to_cam = np.diag([1.0, -1.0, -1.0]) @ axes.T
    extrinsic = np.concatenate([world_to_cam, (-world_to_cam @ np.asarray(cam_pos, dtype=np.float64))[:, None]], 1)
    proj = intrinsics(fovy_deg, height, width) @ extrinsic
    if rotate_180:
        proj = np.array([[-1.0, 0.0, width - 1.0], [0.0, -1.0, height - 1.0], [0.0, 0.0, 1.0]]) @ proj
    return proj


def project(proj: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Project world points (N, 3) metres -> pixels (N, 2) as (u, v), and their depths (N,) metres."""
    points = np.atleast_2d(points)
    hom = np.concatenate([points, np.ones((len(points), 1))], 1) @ proj.T
    return hom[:, :2] / hom[:, 2:3], hom[:, 2]


def backproject(proj: np.ndarray, pixels: np.ndarray, depth: np.ndarray) -> np.ndarray:
    """Lift pixels (N, 2) as (u, v) with planar depths (N,) metres to world points (N, 3) metres."""
    pixels = np.atleast_2d(pixels)
    depth = np.asarray(depth, dtype=np.float64).reshape(-1, 1)
    rhs = np.concatenate([pixels, np.ones((len(pixels), 1))], 1) * depth - proj[:, 3]
    return np.linalg.solve(proj[:, :3], rhs.T).T
