"""AVDC's navigation mode (iTHOR): the camera's own motion from the flow of a static scene, mapped to actions.

Points where the first flow moves more than `moving_threshold_px` are sampled and lifted with the first frame's
depth in camera coordinates (x right, y down, z forward). Each flow moves them; the scene's rigid motion T_k
(camera frame k -> k+1) is fitted without RANSAC (points leaving the image are dropped, the plan stops when fewer
than `min_fraction` remain); the camera's motion is its inverse. A point 1 m straight ahead, p = T_k (0, 0, 1),
gives the action: unchanged (atol 1e-3) -> Done; p.x > `turn_threshold_m` -> RotateLeft; p.x < -threshold ->
RotateRight; otherwise MoveAhead. The reference's values: 1 px, 1000 points, 4 px border, 10%, 0.2 m.
"""

from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np

from lerobot_videoglue.camera import backproject, project
from lerobot_videoglue.correspondence.points import bilinear, inside, sample_mask, warp
from lerobot_videoglue.correspondence.rigid import FitOptions, fit_object_motion

NavigationAction = Literal["MoveAhead", "RotateLeft", "RotateRight", "Done"]
NAVIGATION_ACTIONS: tuple[str, ...] = get_args(NavigationAction)


@dataclass(frozen=True)
class NavigationThresholds:
    """The reference's constants (AVDC `get_transforms_nav`, `transforms2actions`)."""

    moving_threshold_px: float = 1.0
    num_points: int = 1000
    border_px: float = 4.0
    min_fraction: float = 0.1
    turn_threshold_m: float = 0.2
    done_atol_m: float = 1e-3


def intrinsics_projection(intrinsics: np.ndarray) -> np.ndarray:
    """(3, 3) K -> (3, 4) [K | 0]: the projection of camera coordinates."""
    return np.concatenate([intrinsics, np.zeros((3, 1))], 1)  # float64 whatever K's dtype


def scene_motions(
    flows: np.ndarray, depth: np.ndarray, intrinsics: np.ndarray,
    thresholds: NavigationThresholds = NavigationThresholds(), rng: np.random.Generator | int | None = 0,
) -> list[np.ndarray]:
    """The static scene's motion in camera coordinates for each flow, as (4, 4) matrices (X_k+1 = T X_k).

    Args:
        flows: (T-1, H, W, 2) pixels. depth: (H, W) the first frame's planar depth, metres.
        intrinsics: (3, 3) pinhole K of the (H, W) image.
    Returns:
        up to T-1 motions; fewer when the points left the image (or no pixel moves: then none).
    """
    rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    proj = intrinsics_projection(intrinsics)
    size = depth.shape
    moving = np.linalg.norm(flows[0], axis=-1) > thresholds.moving_threshold_px
    if not moving.any():
        return []
    uv = sample_mask(moving, thresholds.num_points, rng)
    points = backproject(proj, uv, bilinear(depth, uv))
    minimum = thresholds.num_points * thresholds.min_fraction
    options = FitOptions(prior=False, reselect_inliers=False, ransac_threshold_px=np.inf)
    motions = []
    for flow in flows:
        landed = warp(flow, uv)
        keep = inside(landed, size, thresholds.border_px)
        if keep.sum() < minimum:
            break
        fit = fit_object_motion(points[keep], landed[keep], proj, options=options, rng=rng)
        points = fit.apply(points[keep])
        uv = project(proj, points)[0]
        keep = inside(uv, size, thresholds.border_px)
        motions.append(fit.matrix)
        if keep.sum() < minimum:
            break
        points, uv = points[keep], uv[keep]
    return motions


def motion_to_action(motion: np.ndarray, thresholds: NavigationThresholds = NavigationThresholds()) -> NavigationAction:
    """One scene motion (4, 4) -> the action whose camera motion explains it (see the module docstring)."""
    ahead = motion[:3, :3] @ np.array([0.0, 0.0, 1.0]) + motion[:3, 3]
    if np.allclose(ahead, [0.0, 0.0, 1.0], atol=thresholds.done_atol_m):
        return "Done"
    if ahead[0] > thresholds.turn_threshold_m:
        return "RotateLeft"
    if ahead[0] < -thresholds.turn_threshold_m:
        return "RotateRight"
    return "MoveAhead"


def camera_motion(scene_motion: np.ndarray) -> np.ndarray:
    """The camera's motion (4, 4) (its new pose in the old camera frame) = the inverse of the scene's motion."""
    return np.linalg.inv(scene_motion)


def navigation_actions(
    flows: np.ndarray, depth: np.ndarray, intrinsics: np.ndarray,
    thresholds: NavigationThresholds = NavigationThresholds(), rng: np.random.Generator | int | None = 0,
) -> list[NavigationAction]:
    """Actions to execute open-loop for a video's flows (T-1, H, W, 2); the list ends at the first Done.

    A video where nothing moves gives ["Done"].
    """
    motions = scene_motions(flows, depth, intrinsics, thresholds, rng)
    if not motions:
        return ["Done"]
    actions: list[NavigationAction] = []
    for m in motions:
        actions.append(motion_to_action(m, thresholds))
        if actions[-1] == "Done":
            break
    return actions
