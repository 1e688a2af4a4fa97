"""The rigid motion of an object between two frames, from its 3-D points in the first and their pixels in the next.

A Perspective-n-Point problem in the world frame: find R, t such that projecting R @ X + t through the (3, 4)
camera matrix lands on the observed pixels. Small, nearly flat objects seen from 1.5-2 m leave the motion along the
viewing ray barely constrained, so the solvers differ in how they handle that:

    "local"  the reference (AVDC): 2-D similarity RANSAC for inliers, then least squares from zero motion
             (Levenberg-Marquardt with analytic Jacobians instead of BFGS with 50 random restarts).
    "pnp"    OpenCV: `solvePnPRansac` (SQPnP) then `solvePnPRefineLM`, in first-frame camera coordinates.
Either takes a small-motion prior (`FitOptions.prior`): a Gaussian on the rotation vector (about the points'
centroid) and the translation, weighed against the pixel residuals by their noise level, which is estimated from
the data. Clean correspondences have no noise, so the prior has no weight there and the true motion comes back;
with noisy flow it stops the poorly determined directions from running off. `SOLVER_PRESETS` names the
combinations used by the benchmarks and the oracle run.
"""

from dataclasses import dataclass, replace
from typing import Literal, get_args

import cv2
import numpy as np

from lerobot_videoglue.camera import decompose_projection

Solver = Literal["local", "pnp"]
SOLVERS: tuple[str, ...] = get_args(Solver)
MIN_POINTS = 4


@dataclass(frozen=True)
class FitOptions:
    """How `fit_object_motion` fits.

    Attributes:
        solver: "local" (least squares from zero motion) or "pnp" (OpenCV SQPnP + LM); see the module docstring.
        prior: add the small-motion prior (rotation about the inliers' centroid).
        prior_translation_m: standard deviation of the prior on the translation, metres.
        prior_rotation_rad: standard deviation of the prior on the rotation vector, radians.
        noise_floor_px: lowest pixel noise assumed when weighing the prior (clean data: the prior vanishes).
        ransac_iterations: hypotheses drawn (reference: 100).
        ransac_threshold_px: inlier threshold, pixels (reference: 0.5, on a 2-D similarity).
        reselect_inliers: after a first fit, take as inliers the points the rigid motion explains (residual below
            max(threshold, 3 x the estimated noise)) and fit again; the similarity RANSAC alone drops the points of
            rotating objects whose image motion is not a similarity.
        max_iterations: Levenberg-Marquardt iterations per fit.
    """

    solver: Solver = "local"
    prior: bool = True
    prior_translation_m: float = 0.02
    prior_rotation_rad: float = 0.1
    noise_floor_px: float = 1e-3
    ransac_iterations: int = 100
    ransac_threshold_px: float = 0.5
    reselect_inliers: bool = True
    max_iterations: int = 30

    def __post_init__(self) -> None:
        if self.solver not in SOLVERS:
            raise ValueError(f"FitOptions.solver must be one of {SOLVERS}, got {self.solver!r}")
        for name in ("prior_translation_m", "prior_rotation_rad", "noise_floor_px", "ransac_threshold_px"):
            if getattr(self, name) <= 0:
                raise ValueError(f"FitOptions.{name} must be positive, got {getattr(self, name)}")
        if self.ransac_iterations < 1 or self.max_iterations < 1:
            raise ValueError("FitOptions.ransac_iterations and max_iterations must be >= 1")


SOLVER_PRESETS: dict[str, FitOptions] = {
    "prior": FitOptions(),
    "reference": FitOptions(solver="local", prior=False, reselect_inliers=False),
    "pnp": FitOptions(solver="pnp", prior=False, reselect_inliers=False),
    "pnp-prior": FitOptions(solver="pnp"),
}
DEFAULT_SOLVER = "prior"


def solver_options(name: str) -> FitOptions:
    """The `FitOptions` of a preset name in `SOLVER_PRESETS`."""
    if name not in SOLVER_PRESETS:
        raise ValueError(f"unknown solver preset {name!r}; valid: {', '.join(SOLVER_PRESETS)}")
    return SOLVER_PRESETS[name]


@dataclass(frozen=True)
class RigidFit:
    """A rigid motion in the world frame: a point X moves to rotation @ X + translation.

    Attributes:
        rotation: (3, 3). translation: (3,) metres.
        inliers: (N,) bool, the correspondences the motion was fitted to.
        reprojection_px: mean reprojection error of the inliers under the motion, pixels.
    """

    rotation: np.ndarray
    translation: np.ndarray
    inliers: np.ndarray
    reprojection_px: float

    @property
    def matrix(self) -> np.ndarray:
        """(4, 4) homogeneous form."""
        m = np.eye(4)
        m[:3, :3], m[:3, 3] = self.rotation, self.translation
        return m

    def apply(self, points: np.ndarray) -> np.ndarray:
        """Move world points (N, 3) -> (N, 3)."""
        return np.atleast_2d(points) @ self.rotation.T + self.translation


def skew(v: np.ndarray) -> np.ndarray:
    """(..., 3) -> (..., 3, 3) cross-product matrices, skew(a) @ b = a x b."""
    z = np.zeros(v.shape[:-1])
    x, y, w = v[..., 0], v[..., 1], v[..., 2]
    return np.stack([np.stack([z, -w, y], -1), np.stack([w, z, -x], -1), np.stack([-y, x, z], -1)], -2)


def so3_exp(w: np.ndarray) -> np.ndarray:
    """Rotation vector (3,) radians -> rotation matrix (3, 3) (Rodrigues)."""
    theta = float(np.linalg.norm(w))
    k = skew(w)
    if theta < 1e-8:
        return np.eye(3) + k + 0.5 * k @ k
    return np.eye(3) + np.sin(theta) / theta * k + (1 - np.cos(theta)) / theta**2 * k @ k


def so3_log(rotation: np.ndarray) -> np.ndarray:
    """Rotation matrix (3, 3) -> rotation vector (3,) radians."""
    vec, _ = cv2.Rodrigues(np.asarray(rotation, dtype=np.float64))
    return vec.ravel()


def so3_left_jacobian(w: np.ndarray) -> np.ndarray:
    """J_l(w) (3, 3): exp(w + d) = exp(J_l(w) d) exp(w) to first order in d."""
    theta = float(np.linalg.norm(w))
    k = skew(w)
    if theta < 1e-6:
        return np.eye(3) + 0.5 * k + k @ k / 6.0
    return np.eye(3) + (1 - np.cos(theta)) / theta**2 * k + (theta - np.sin(theta)) / theta**3 * k @ k


def _check_inputs(points: np.ndarray, pixels: np.ndarray, proj: np.ndarray) -> tuple[np.ndarray, ...]:
    points = np.asarray(points, dtype=np.float64)
    pixels = np.asarray(pixels, dtype=np.float64)
    proj = np.asarray(proj, dtype=np.float64)
    if points.ndim != 2 or points.shape[1] != 3 or pixels.shape != (len(points), 2):
        raise ValueError(f"need points (N, 3) and pixels (N, 2), got {points.shape} and {pixels.shape}")
    if proj.shape != (3, 4):
        raise ValueError(f"camera_matrix must be (3, 4), got {proj.shape}")
    if len(points) < MIN_POINTS:
        raise ValueError(f"a rigid fit needs at least {MIN_POINTS} correspondences, got {len(points)}")
    if not (np.isfinite(points).all() and np.isfinite(pixels).all()):
        raise ValueError("points and pixels must be finite")
    _check_spread(points)
    return points, pixels, proj


def _check_spread(points: np.ndarray) -> None:
    spread = np.linalg.svd(points - points.mean(0), compute_uv=False)
    if spread[1] < 1e-6 * max(1.0, spread[0]) or spread[0] < 1e-6:
        raise ValueError(
            f"degenerate point set: the {len(points)} points are (nearly) coincident or collinear "
            f"(spread {spread.round(7).tolist()} m); a rigid motion is not determined"
        )


def _project(proj: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    hom = points @ proj[:, :3].T + proj[:, 3]
    return hom[:, :2] / hom[:, 2:3], hom[:, 2]


def _levenberg_marquardt(
    points: np.ndarray, pixels: np.ndarray, proj: np.ndarray, center: np.ndarray, noise_var: float,
    prior_precision: np.ndarray, x0: np.ndarray, max_iterations: int,
) -> np.ndarray:
    """Minimise sum |proj(exp(w)(X - c) + c + tau) - uv|^2 / noise_var + sum(prior_precision * x^2), x = (w, tau).

    Returns x (6,). Analytic Jacobian of the left-perturbed rotation; steps that increase the cost (or put a
    point behind the camera) are refused and the damping raised.
    """
    rel = points - center

    def residual(x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
        rot = so3_exp(x[:3])
        moved = rel @ rot.T + center + x[3:]
        uv, w = _project(proj, moved)
        r = uv - pixels
        cost = float((r**2).sum() / noise_var + (prior_precision * x**2).sum()) if (w > 1e-6).all() else np.inf
        return r, uv, w, cost

    x = x0.astype(np.float64).copy()
    r, uv, w, cost = residual(x)
    if not np.isfinite(cost):
        raise ValueError("points are behind the camera at the initial motion")
    damping = 1e-3
    for _ in range(max_iterations):
        rot = so3_exp(x[:3])
        rotated = rel @ rot.T
        # d(pixel)/d(moved point): (N, 2, 3).
        jac_proj = (proj[None, :2, :3] - uv[:, :, None] * proj[None, 2:3, :3]) / w[:, None, None]
        d_rot = -skew(rotated) @ so3_left_jacobian(x[:3])  # (N, 3, 3)
        jac = np.concatenate([jac_proj @ d_rot, jac_proj], axis=2)  # (N, 2, 6)
        hessian = np.einsum("nki,nkj->ij", jac, jac) / noise_var + np.diag(prior_precision)
        gradient = np.einsum("nki,nk->i", jac, r) / noise_var + prior_precision * x
        improved = False
        while damping < 1e12:
            step = np.linalg.solve(hessian + damping * np.diag(np.diag(hessian)), -gradient)
            r_new, uv_new, w_new, cost_new = residual(x + step)
            if cost_new < cost:
                x, r, uv, w = x + step, r_new, uv_new, w_new
                improved, converged = True, cost - cost_new <= 1e-12 * max(cost, 1e-300)
                cost = cost_new
                damping = max(damping / 10.0, 1e-9)
                break
            damping *= 10.0
        if not improved or converged or np.abs(step).max() < 1e-12:
            break
    return x


def _similarity_ransac(
    src: np.ndarray, dst: np.ndarray, iterations: int, threshold: float, rng: np.random.Generator
) -> np.ndarray:
    """The reference's inliers: 2-D similarities (rotation, scale, translation) from random pairs; (N,) bool."""
    n = len(src)
    first = rng.integers(0, n, size=iterations)
    second = (first + rng.integers(1, n, size=iterations)) % n  # a different point
    zs, zd = src[:, 0] + 1j * src[:, 1], dst[:, 0] + 1j * dst[:, 1]
    span = zs[second] - zs[first]
    ok = np.abs(span) > 1e-9
    a = np.where(ok, (zd[second] - zd[first]) / np.where(ok, span, 1.0), 1.0)
    b = np.where(ok, zd[first] - a * zs[first], 0.0)
    error = np.abs(a[:, None] * zs[None, :] + b[:, None] - zd[None, :])
    votes = (error < threshold).sum(1)
    return error[int(np.argmax(votes))] < threshold


def _pnp(
    points: np.ndarray, pixels: np.ndarray, proj: np.ndarray, options: FitOptions
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """OpenCV SQPnP-RANSAC + LM in first-frame camera coordinates -> world (R, t) and inliers (N,) bool."""
    k, rot_cam, t_cam = decompose_projection(proj)
    cam_points = points @ rot_cam.T + t_cam
    ok, rvec, tvec, idx = cv2.solvePnPRansac(
        cam_points, pixels, k, None, iterationsCount=options.ransac_iterations,
        reprojectionError=options.ransac_threshold_px, confidence=0.999, flags=cv2.SOLVEPNP_SQPNP,
    )
    if not ok or idx is None or len(idx) < MIN_POINTS:
        raise ValueError(f"PnP found no motion that {MIN_POINTS} or more of {len(points)} correspondences agree on")
    inliers = np.zeros(len(points), bool)
    inliers[idx.ravel()] = True
    rvec, tvec = cv2.solvePnPRefineLM(cam_points[inliers], pixels[inliers], k, None, rvec, tvec)
    rot_m, t_m = cv2.Rodrigues(rvec)[0], tvec.ravel()
    # Camera-frame motion M (X_c -> R_m X_c + t_m) to the world: E^-1 M E with E = (rot_cam, t_cam).
    rotation = rot_cam.T @ rot_m @ rot_cam
    translation = rot_cam.T @ (rot_m @ t_cam + t_m - t_cam)
    return rotation, translation, inliers


def _prior_precision(options: FitOptions) -> np.ndarray:
    """(6,) inverse variances of the prior on x = (rotation vector, translation); zero without the prior."""
    if not options.prior:
        return np.zeros(6)
    return np.r_[np.full(3, options.prior_rotation_rad**-2), np.full(3, options.prior_translation_m**-2)]


def _residual_norms(points: np.ndarray, pixels: np.ndarray, proj: np.ndarray, center: np.ndarray,
                    x: np.ndarray) -> np.ndarray:
    moved = (points - center) @ so3_exp(x[:3]).T + center + x[3:]
    return np.linalg.norm(_project(proj, moved)[0] - pixels, axis=1)


def _robust_sigma(points: np.ndarray, pixels: np.ndarray, proj: np.ndarray, center: np.ndarray,
                  x: np.ndarray) -> float:
    """Per-coordinate pixel noise from the residuals of all correspondences (median absolute deviation, so a
    minority of outliers does not inflate it)."""
    moved = (points - center) @ so3_exp(x[:3]).T + center + x[3:]
    return 1.4826 * float(np.median(np.abs(_project(proj, moved)[0] - pixels)))


def _world_to_params(rotation: np.ndarray, translation: np.ndarray, center: np.ndarray) -> np.ndarray:
    """(R, t) in the world -> x = (w, tau) of the rotation about `center`."""
    return np.r_[so3_log(rotation), rotation @ center + translation - center]


def fit_object_motion(
    points_world: np.ndarray, pixels_next: np.ndarray, camera_matrix: np.ndarray, *,
    options: FitOptions | None = None, rng: np.random.Generator | int | None = 0, **overrides: object,
) -> RigidFit:
    """The rigid motion that carries 3-D points onto their pixels in the next frame.

    Args:
        points_world: (N, 3) world points in the first frame, metres.
        pixels_next: (N, 2) where they are in the next frame, pixels (u, v).
        camera_matrix: (3, 4) world-to-pixel projection of the next frame's image.
        options: how to fit (default: `FitOptions()`, the "prior" preset); keyword `overrides` replace its fields.
        rng: RANSAC's random generator or seed (a fixed default keeps fits reproducible).
    Returns:
        `RigidFit` with rotation (3, 3), translation (3,), inliers (N,) and the inliers' mean reprojection error.
    Raises:
        ValueError: fewer than 4 correspondences, a degenerate (coincident or collinear) point set, or too few
            correspondences that agree on one motion.
    """
    points, pixels, proj = _check_inputs(points_world, pixels_next, camera_matrix)
    options = replace(options or FitOptions(), **overrides)
    rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    if options.solver == "pnp":
        rotation, translation, inliers = _pnp(points, pixels, proj, options)
        start = _world_to_params(rotation, translation, points[inliers].mean(0))
    else:
        src, _ = _project(proj, points)
        inliers = _similarity_ransac(src, pixels, options.ransac_iterations, options.ransac_threshold_px, rng)
        start = np.zeros(6)
    _check_consensus(points, inliers)
    precision = _prior_precision(options)
    floor_var = options.noise_floor_px**2
    center = points[inliers].mean(0)
    # As if the data were clean (the prior has almost no weight at the noise floor): the residuals of this fit
    # measure the noise, and pick the inliers of the rigid motion (not of a 2-D similarity).
    if options.solver == "local" or options.prior or options.reselect_inliers:
        x = _levenberg_marquardt(points[inliers], pixels[inliers], proj, center, floor_var, precision, start,
                                 options.max_iterations)
    else:
        x = start
    sigma = _robust_sigma(points, pixels, proj, center, x)
    if options.reselect_inliers:
        inliers = _residual_norms(points, pixels, proj, center, x) < max(options.ransac_threshold_px, 3.5 * sigma)
        _check_consensus(points, inliers)
        rotation = so3_exp(x[:3])
        translation = center + x[3:] - rotation @ center
        center = points[inliers].mean(0)
        x = _levenberg_marquardt(points[inliers], pixels[inliers], proj, center, floor_var, precision,
                                 _world_to_params(rotation, translation, center), options.max_iterations)
    noise_var = max(sigma**2, floor_var)
    if options.prior and noise_var > floor_var:
        x = _levenberg_marquardt(points[inliers], pixels[inliers], proj, center, noise_var, precision, np.zeros(6),
                                 options.max_iterations)
    rotation = so3_exp(x[:3])
    translation = center + x[3:] - rotation @ center
    residual = _residual_norms(points[inliers], pixels[inliers], proj, center, x)
    return RigidFit(rotation, translation, inliers, float(residual.mean()))


def _check_consensus(points: np.ndarray, inliers: np.ndarray) -> None:
    if inliers.sum() < MIN_POINTS:
        raise ValueError(f"only {int(inliers.sum())} of {len(points)} correspondences agree on one motion "
                         f"(need {MIN_POINTS})")
    _check_spread(points[inliers])
