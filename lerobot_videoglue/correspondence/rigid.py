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
RANSAC_VOTERS = 200  # correspondences each RANSAC hypothesis is scored on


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
    """(3,) -> (3, 3) cross-product matrix, skew(a) @ b = a x b."""
    x, y, z = float(v[0]), float(v[1]), float(v[2])
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def _one_minus_cos_over_square(theta: float) -> float:
    """(1 - cos theta) / theta^2 without the cancellation of 1 - cos theta at small angles (theta > 0 radians)."""
    return 0.5 * (np.sin(0.5 * theta) / (0.5 * theta)) ** 2


def so3_exp(w: np.ndarray) -> np.ndarray:
    """Rotation vector (3,) radians -> rotation matrix (3, 3) (Rodrigues)."""
    theta = float(np.sqrt(w @ w))
    k = skew(w)
    if theta < 1e-8:
        return np.eye(3) + k + 0.5 * k @ k
    return np.eye(3) + np.sin(theta) / theta * k + _one_minus_cos_over_square(theta) * k @ k


def so3_log(rotation: np.ndarray) -> np.ndarray:
    """Rotation matrix (3, 3) -> rotation vector (3,) radians, angle in [0, pi]."""
    rotation = np.asarray(rotation, dtype=np.float64)
    axis = np.array([rotation[2, 1] - rotation[1, 2], rotation[0, 2] - rotation[2, 0], rotation[1, 0] - rotation[0, 1]])
    two_sin = float(np.sqrt(axis @ axis))  # the antisymmetric part is 2 sin(theta) n
    two_cos = float(np.trace(rotation) - 1.0)
    theta = float(np.arctan2(two_sin, two_cos))  # no arccos ill-conditioning near 0 or pi
    if theta < 1e-8:  # theta / (2 sin(theta)) = 1/2 to float64 precision
        return 0.5 * axis
    if theta < 0.75 * np.pi:
        return theta / two_sin * axis
    # Near pi the antisymmetric part vanishes: the axis n from (R + R^T) / 2 - cos(theta) I = (1 - cos(theta)) n n^T,
    # its largest column; the antisymmetric part still gives the sign.
    one_minus_cos = 1.0 - 0.5 * two_cos
    outer = 0.5 * (rotation + rotation.T) - 0.5 * two_cos * np.eye(3)
    col = int(np.argmax(np.diag(outer)))
    unit = outer[:, col] / np.sqrt(outer[col, col] * one_minus_cos)
    return theta * (-unit if unit @ axis < 0 else unit)


def so3_left_jacobian(w: np.ndarray) -> np.ndarray:
    """J_l(w) (3, 3): exp(w + d) = exp(J_l(w) d) exp(w) to first order in d."""
    theta = float(np.sqrt(w @ w))
    k = skew(w)
    if theta < 1e-6:
        return np.eye(3) + 0.5 * k + k @ k / 6.0
    return np.eye(3) + _one_minus_cos_over_square(theta) * k + (theta - np.sin(theta)) / theta**3 * k @ k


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
    if spread[1] < 1e-6 * max(1.0, spread[0]):  # coincident points too: spread[1] <= spread[0]
        raise ValueError(
            f"degenerate point set: the {len(points)} points are (nearly) coincident or collinear "
            f"(spread {spread.round(7).tolist()} m); a rigid motion is not determined"
        )


def _project(proj: np.ndarray, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    hom = points @ proj[:, :3].T + proj[:, 3]
    return hom[:, :2] / hom[:, 2:3], hom[:, 2]


def _levenberg_marquardt(
    points: np.ndarray, pixels: np.ndarray, proj: np.ndarray, center: np.ndarray, noise_var: float,
    prior_precision: np.ndarray, x0: np.ndarray, max_iterations: int, weights: np.ndarray | None = None,
) -> np.ndarray:
    """Minimise sum_i weights_i |proj(exp(w)(X_i - c) + c + tau) - uv_i|^2 / noise_var + sum(prior_precision * x^2),
    x = (w, tau); weights (N,) default to 1.

    Returns x (6,). Analytic Jacobian of the left-perturbed rotation; steps that increase the cost (or put a
    point behind the camera) are refused and the damping raised.
    """
    rel = points - center
    lin, offset = proj[:, :3], proj[:, 3] + center @ proj[:, :3].T
    target = pixels.ravel()
    row_weights = np.ones(2 * len(points)) if weights is None else np.repeat(weights, 2)  # u and v of each point

    def evaluate(x: np.ndarray) -> tuple[float, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        rotated = rel @ so3_exp(x[:3]).T
        hom = (rotated + x[3:]) @ lin.T + offset
        w = hom[:, 2]
        if not (w > 1e-6).all():
            return np.inf, rotated, rotated, w, rotated
        uv = hom[:, :2] / w[:, None]
        r = uv.ravel() - target
        return float(r @ (row_weights * r) / noise_var + prior_precision @ (x * x)), r, uv, w, rotated

    x = x0.astype(np.float64).copy()
    cost, r, uv, w, rotated = evaluate(x)
    if not np.isfinite(cost):
        raise ValueError("points are behind the camera at the initial motion")
    damping = 1e-6  # start as Gauss-Newton; raised when a step fails
    jac = np.empty((2 * len(points), 6))
    for _ in range(max_iterations):
        # d(pixel)/d(moved point), rows (2N, 3); d(moved)/d(w) = -[R(X - c)]x J_l(w): row a -> ((R(X - c)) x a) J_l.
        a = ((lin[None, :2, :] - uv[:, :, None] * lin[None, 2:3, :]) / w[:, None, None]).reshape(-1, 3)
        q = np.repeat(rotated, 2, axis=0)
        cross = np.stack([q[:, 1] * a[:, 2] - q[:, 2] * a[:, 1], q[:, 2] * a[:, 0] - q[:, 0] * a[:, 2],
                          q[:, 0] * a[:, 1] - q[:, 1] * a[:, 0]], axis=1)
        jac[:, :3] = cross @ so3_left_jacobian(x[:3])
        jac[:, 3:] = a
        weighted = jac * row_weights[:, None]
        hessian = weighted.T @ jac / noise_var + np.diag(prior_precision)
        gradient = weighted.T @ r / noise_var + prior_precision * x
        while True:
            step = np.linalg.solve(hessian + damping * np.diag(np.diag(hessian)), -gradient)
            new = evaluate(x + step)
            if new[0] < cost or damping > 1e12:
                break
            damping *= 10.0
        if new[0] >= cost:
            break
        decrease = cost - new[0]
        x = x + step
        cost, r, uv, w, rotated = new
        damping = max(damping / 10.0, 1e-9)
        if np.abs(step).max() < 1e-8 or decrease <= 1e-10 * cost:
            break
    return x


def similarity_inliers(
    src: np.ndarray, dst: np.ndarray, iterations: int, threshold: float, rng: np.random.Generator
) -> np.ndarray:
    """The reference's inliers: the correspondences (N,) bool within `threshold` pixels of the 2-D similarity
    (rotation, scale, translation) that the most agree with, among `iterations` fitted to random pairs (a pair
    of coincident pixels proposes no motion)."""
    n = len(src)
    first = rng.integers(0, n, size=iterations)
    second = (first + rng.integers(1, n, size=iterations)) % n  # a different point
    zs, zd = src[:, 0] + 1j * src[:, 1], dst[:, 0] + 1j * dst[:, 1]
    span = zs[second] - zs[first]
    ok = np.abs(span) > 1e-9
    a = np.where(ok, (zd[second] - zd[first]) / np.where(ok, span, 1.0), 1.0)
    b = np.where(ok, zd[first] - a * zs[first], 0.0)
    voters = rng.integers(0, n, size=min(n, RANSAC_VOTERS))  # score hypotheses on a random subset
    miss = a[:, None] * zs[None, voters] + b[:, None] - zd[None, voters]
    votes = (miss.real**2 + miss.imag**2 < threshold**2).sum(1)
    best = int(np.argmax(votes))
    return np.abs(a[best] * zs + b[best] - zd) < threshold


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


def _params_to_world(x: np.ndarray, center: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """x = (w, tau) of the rotation about `center` -> (R (3, 3), t (3,)) in the world: X -> R X + t."""
    rotation = so3_exp(x[:3])
    return rotation, center + x[3:] - rotation @ center


def _world_to_params(rotation: np.ndarray, translation: np.ndarray, center: np.ndarray) -> np.ndarray:
    """(R, t) in the world -> x = (w, tau) of the rotation about `center`."""
    return np.r_[so3_log(rotation), rotation @ center + translation - center]


def fit_object_motion(
    points_world: np.ndarray, pixels_next: np.ndarray, camera_matrix: np.ndarray, *,
    options: FitOptions | None = None, rng: np.random.Generator | int | None = 0, weights: np.ndarray | None = None,
    **overrides: object,
) -> RigidFit:
    """The rigid motion that carries 3-D points onto their pixels in the next frame.

    Args:
        points_world: (N, 3) world points in the first frame, metres.
        pixels_next: (N, 2) where they are in the next frame, pixels (u, v).
        camera_matrix: (3, 4) world-to-pixel projection of the next frame's image.
        options: how to fit (default: `FitOptions()`, the "prior" preset); keyword `overrides` replace its fields.
        rng: RANSAC's random generator or seed (a fixed default keeps fits reproducible).
        weights: (N,) positive weight of each correspondence's pixel residual against the prior (default: 1 each).
            Correspondences that repeat one measurement (points that read the same flow pixel) should share its
            weight, so that repeating it does not outweigh the prior. Inliers are chosen without weights.
    Returns:
        `RigidFit` with rotation (3, 3), translation (3,), inliers (N,) and the inliers' mean reprojection error.
    Raises:
        ValueError: fewer than 4 correspondences, a degenerate (coincident or collinear) point set, or too few
            correspondences that agree on one motion.
    """
    points, pixels, proj = _check_inputs(points_world, pixels_next, camera_matrix)
    weights = _check_weights(weights, len(points))
    options = replace(options or FitOptions(), **overrides)
    rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    if options.solver == "pnp":
        rotation, translation, inliers = _pnp(points, pixels, proj, options)
        start = _world_to_params(rotation, translation, points[inliers].mean(0))
    else:
        src, _ = _project(proj, points)
        inliers = similarity_inliers(src, pixels, options.ransac_iterations, options.ransac_threshold_px, rng)
        start = np.zeros(6)
    _check_consensus(points, inliers)
    precision = _prior_precision(options)
    floor_var = options.noise_floor_px**2
    center = points[inliers].mean(0)
    # As if the data were clean (the prior has almost no weight at the noise floor): the residuals of this fit
    # measure the noise, and pick the inliers of the rigid motion (not of a 2-D similarity).
    if options.solver == "local" or options.prior or options.reselect_inliers:
        x = _levenberg_marquardt(points[inliers], pixels[inliers], proj, center, floor_var, precision, start,
                                 options.max_iterations, weights[inliers])
    else:
        x = start
    sigma = _robust_sigma(points, pixels, proj, center, x)
    noise_var = max(sigma**2, floor_var)
    if options.reselect_inliers:
        inliers = _residual_norms(points, pixels, proj, center, x) < max(options.ransac_threshold_px, 3.5 * sigma)
        _check_consensus(points, inliers)
        new_center = points[inliers].mean(0)
        x = _world_to_params(*_params_to_world(x, center), new_center)  # the same motion, about the new centroid
        center = new_center
    if options.reselect_inliers or (options.prior and noise_var > floor_var):
        # With the prior weighed by the measured noise; from zero motion when there is noise (the clean-data fit
        # may have run off along the viewing ray), else from the clean-data fit.
        start = np.zeros(6) if options.prior and noise_var > 100.0 * floor_var else x
        x = _levenberg_marquardt(points[inliers], pixels[inliers], proj, center,
                                 noise_var if options.prior else floor_var, precision, start, options.max_iterations,
                                 weights[inliers])
    rotation, translation = _params_to_world(x, center)
    residual = _residual_norms(points[inliers], pixels[inliers], proj, center, x)
    return RigidFit(rotation, translation, inliers, float(residual.mean()))


def _check_weights(weights: np.ndarray | None, count: int) -> np.ndarray:
    """(count,) float64 weights: ones for None; anything but `count` positive finite weights is refused."""
    if weights is None:
        return np.ones(count)
    weights = np.asarray(weights, dtype=np.float64)
    if weights.shape != (count,) or not (np.isfinite(weights).all() and (weights > 0).all()):
        raise ValueError(f"weights must be ({count},) positive and finite, got shape {weights.shape}")
    return weights


def _check_consensus(points: np.ndarray, inliers: np.ndarray) -> None:
    if inliers.sum() < MIN_POINTS:
        raise ValueError(f"only {int(inliers.sum())} of {len(points)} correspondences agree on one motion "
                         f"(need {MIN_POINTS})")
    _check_spread(points[inliers])
