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


def resize_camera_matrix(proj: np.ndarray, from_hw: tuple[int, int], to_hw: tuple[int, int]) -> np.ndarray:
    """The (3, 4) projection of the same camera for the image resized from `from_hw` to `to_hw` (height, width).

    With pixel centres at integer values, a pixel u of the W-wide image is at u' = (u + 0.5) * W' / W - 0.5 in the
    W'-wide one (what `cv2.resize` and bilinear interpolation with half-pixel centres do). Depth (the last row) is
    unchanged, so back-projection keeps working.
    """
    (h, w), (h2, w2) = from_hw, to_hw
    if min(h, w, h2, w2) <= 0:
        raise ValueError(f"image sizes must be positive, got {from_hw} -> {to_hw}")
    sx, sy = w2 / w, h2 / h
    scale = np.array([[sx, 0.0, 0.5 * sx - 0.5], [0.0, sy, 0.5 * sy - 0.5], [0.0, 0.0, 1.0]])
    return scale @ np.asarray(proj, dtype=np.float64)


def crop_camera_matrix(proj: np.ndarray, top: int, left: int) -> np.ndarray:
    """The (3, 4) projection for the window of an image whose top-left pixel is (row `top`, column `left`) of the
    full one: pixel (u, v) of the full image is (u - left, v - top) in the window; depth is unchanged."""
    shift = np.array([[1.0, 0.0, -left], [0.0, 1.0, -top], [0.0, 0.0, 1.0]])
    return shift @ np.asarray(proj, dtype=np.float64)


def resize_pixels(pixels: np.ndarray, from_hw: tuple[int, int], to_hw: tuple[int, int]) -> np.ndarray:
    """Pixel coordinates (N, 2) as (u, v) of an image of size `from_hw` -> the same points in the `to_hw` image."""
    (h, w), (h2, w2) = from_hw, to_hw
    scale = np.array([w2 / w, h2 / h])
    return (np.asarray(pixels, dtype=np.float64) + 0.5) * scale - 0.5


def camera_center(proj: np.ndarray) -> np.ndarray:
    """(3,) world position of the camera (metres): the point that P maps to zero, -P[:, :3]^-1 P[:, 3]."""
    proj = np.asarray(proj, dtype=np.float64)
    return -np.linalg.solve(proj[:, :3], proj[:, 3])


def decompose_projection(proj: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Split P = K [R | t] into intrinsics K (3, 3) with positive focal lengths, rotation R (3, 3) and t (3,).

    R maps world directions to the camera frame (x right, y down, z forward in the image as P draws it), so a
    world point X is at R @ X + t in camera coordinates and its depth is the third coordinate. For the 180-degree
    rotated corner cameras the rotation is absorbed into R (R = diag(-1, -1, 1) R_upright), still a proper rotation.
    """
    proj = np.asarray(proj, dtype=np.float64)
    # RQ decomposition of the left 3x3 block: M = K R with K upper triangular.
    flip = np.flipud(np.eye(3))
    q, r = np.linalg.qr((flip @ proj[:, :3]).T)
    k = flip @ r.T @ flip
    rot = flip @ q.T
    signs = np.diag(np.sign(np.diag(k)))
    k, rot = k @ signs, signs @ rot
    t = np.linalg.solve(k, proj[:, 3])
    if np.linalg.det(rot) < 0:  # P was scaled by a negative number: same camera, opposite sign of P
        rot, t = -rot, -t
    scale = k[2, 2]
    return k / scale, rot, t
