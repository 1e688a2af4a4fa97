"""Synthetic scenes with known geometry: a pinhole camera looking at a plane that moves (or that it moves past) by
known rigid motions, with exact depth and exact flow."""

import numpy as np

from lerobot_videoglue.camera import backproject, intrinsics, project
from lerobot_videoglue.correspondence.object_plan import ObjectPlan


def look_at(eye: np.ndarray, target: np.ndarray, size: int = 128, fovy_deg: float = 45.0) -> np.ndarray:
    """(3, 4) world-to-pixel projection of a camera at `eye` looking at `target` (world z up, image v down)."""
    forward = (target - eye) / np.linalg.norm(target - eye)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    rotation = np.stack([right, down, forward])  # rows: camera x (right), y (down), z (forward) in the world
    return intrinsics(fovy_deg, size, size) @ np.concatenate([rotation, (-rotation @ eye)[:, None]], 1)


def motion(rotation: np.ndarray, translation: np.ndarray) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = rotation, translation
    return m


def about(center: np.ndarray, rotation: np.ndarray, shift: np.ndarray) -> np.ndarray:
    """(4, 4) world motion: rotate about `center`, then shift."""
    return motion(rotation, center + shift - rotation @ center)


def plan_through(points: np.ndarray) -> ObjectPlan:
    """A plan whose subgoals are `points` (T, 3): pure translations from each subgoal to the next."""
    points = np.asarray(points, float)
    motions = np.tile(np.eye(4), (len(points) - 1, 1, 1))
    motions[:, :3, 3] = np.diff(points, axis=0)
    return ObjectPlan.from_motions(points[0], motions)


def plane_depth(proj: np.ndarray, normal: np.ndarray, offset: float, size_hw: tuple[int, int]) -> np.ndarray:
    """(H, W) planar depth of the plane normal . X = offset seen through `proj` (inf where a ray misses it)."""
    h, w = size_hw
    v, u = np.mgrid[0:h, 0:w]
    pixels = np.stack([u.ravel(), v.ravel()], 1).astype(np.float64)
    unit = backproject(proj, pixels, np.ones(len(pixels)))  # points at depth 1 along each ray
    center = -np.linalg.solve(proj[:, :3], proj[:, 3])
    scale = (offset - normal @ center) / ((unit - center) @ normal)
    return np.where(scale > 0, scale, np.inf).reshape(h, w)


def moved_plane(normal: np.ndarray, offset: float, m: np.ndarray) -> tuple[np.ndarray, float]:
    """The plane n . X = d after the motion X -> R X + t: n' = R n, d' = d + n' . t."""
    n2 = m[:3, :3] @ normal
    return n2, offset + n2 @ m[:3, 3]


def plane_flows(proj: np.ndarray, normal: np.ndarray, offset: float, motions: list[np.ndarray],
                size_hw: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """Exact flows (T-1, H, W, 2) of a plane moved by `motions` frame to frame, and the first frame's depth."""
    h, w = size_hw
    v, u = np.mgrid[0:h, 0:w]
    pixels = np.stack([u.ravel(), v.ravel()], 1).astype(np.float64)
    first = plane_depth(proj, normal, offset, size_hw)
    flows = []
    for m in motions:
        depth = plane_depth(proj, normal, offset, size_hw)
        points = backproject(proj, pixels, depth.ravel())
        moved = points @ m[:3, :3].T + m[:3, 3]
        flows.append((project(proj, moved)[0] - pixels).reshape(h, w, 2))
        normal, offset = moved_plane(normal, offset, m)
    return np.stack(flows).astype(np.float32), first


def texture(size_hw: tuple[int, int], seed: int = 0, blur: float = 2.0) -> np.ndarray:
    """(H, W, 3) uint8 smooth random texture (good for optical flow)."""
    import cv2

    rng = np.random.default_rng(seed)
    noise = rng.uniform(0, 255, (*size_hw, 3)).astype(np.float32)
    return np.clip(cv2.GaussianBlur(noise, (0, 0), blur) * 3.0 - 255.0, 0, 255).astype(np.uint8)
