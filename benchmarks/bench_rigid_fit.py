"""Rigid-motion fit: ours (`fit_object_motion`, each solver preset) vs the reference method (AVDC: 2-D similarity
RANSAC, then scipy BFGS on the 6-D pose with numeric gradients, restarted from 50 random poses when the first run
from zero motion does not reach a loss of 1e-3), on the same synthetic correspondences.

Objects are the visible surfaces of the 11 AVDC tasks' objects (500 points sampled in the env's object mask and
lifted with its depth, camera corner2 at 128x128, seed 0), moved by random rigid motions about their centroid
(rotation ~ 5 degrees, translation ~ 2 cm per axis), projected with the same camera matrix, with 20% outliers
(3-15 px off) and Gaussian pixel noise (0 and 0.5 px). Errors: the moved centroid (mm) and the rotation (degrees).
The reference ran its restarts in 8 processes; here they run one after another (2 cores), as do ours.

    python benchmarks/bench_rigid_fit.py [--trials 3] [--json benchmarks/results/bench_rigid_fit.json]
"""

import argparse
import os
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
from scipy.optimize import minimize

from lerobot_videoglue.envs.metaworld_tasks import use_default_mujoco_gl

use_default_mujoco_gl()

if __package__ in (None, ""):  # run as a script: the repository root makes `benchmarks.common` importable
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import print_table, write_result
from lerobot_videoglue.camera import backproject, project
from lerobot_videoglue.correspondence.points import sample_mask
from lerobot_videoglue.correspondence.rigid import (
    SOLVER_PRESETS,
    fit_object_motion,
    similarity_inliers,
    so3_exp,
    so3_log,
)

NOISE_PX = (0.0, 0.5)
OUTLIERS = 0.2


def object_clouds(size: int = 128, points: int = 500) -> tuple[dict[str, np.ndarray], np.ndarray]:
    """Visible object points (N, 3) per AVDC task, and the camera matrix (corner2 at `size`)."""
    from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
    from lerobot_videoglue.envs.metaworld_tasks import AVDC_TASKS

    rng = np.random.default_rng(0)
    clouds, proj = {}, None
    for task in AVDC_TASKS:
        env = MetaWorldRGBDEnv(task, cameras="corner2", image_size=size)
        try:
            env.reset(seed=0)
            view = env.render_camera("corner2")
        finally:
            env.close()
        proj = view["camera_matrix"].astype(np.float64)
        pixels = sample_mask(view["mask"].astype(bool), points, rng, jitter=False)
        ids = pixels.astype(int)
        clouds[task] = backproject(proj, pixels, view["depth"][ids[:, 1], ids[:, 0]])
    return clouds, proj


def reference_matrix(x: np.ndarray) -> np.ndarray:
    """AVDC's pose: translation (x, y, z), R = Rx(roll) Ry(pitch) Rz(yaw)."""
    roll, pitch, yaw = x[3:]
    rx = np.array([[1, 0, 0], [0, np.cos(roll), -np.sin(roll)], [0, np.sin(roll), np.cos(roll)]])
    ry = np.array([[np.cos(pitch), 0, np.sin(pitch)], [0, 1, 0], [-np.sin(pitch), 0, np.cos(pitch)]])
    rz = np.array([[np.cos(yaw), -np.sin(yaw), 0], [np.sin(yaw), np.cos(yaw), 0], [0, 0, 1]])
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = rx @ ry @ rz, x[:3]
    return m


def reference_fit(points: np.ndarray, pixels: np.ndarray, proj: np.ndarray, rng: np.random.Generator,
                  restarts: int = 50, early_stop: float = 1e-3) -> tuple[np.ndarray, np.ndarray]:
    """The reference: similarity RANSAC (100 tries, 0.5 px), BFGS from zero, else 50 random restarts -> (R, t)."""
    src = project(proj, points)[0]
    inliers = similarity_inliers(src, pixels, 100, 0.5, rng)
    hom = np.concatenate([points[inliers], np.ones((inliers.sum(), 1))], 1)
    target = pixels[inliers]

    def loss(x: np.ndarray) -> float:
        uvw = proj @ reference_matrix(x) @ hom.T
        uv = uvw[:2] / uvw[2:3]
        return float(np.mean((uv.T - target) ** 2) + max(1.0, np.linalg.norm(x[:3])) - 1.0)

    best = minimize(loss, np.zeros(6))
    if best.fun >= early_stop:
        for _ in range(restarts):
            run = minimize(loss, rng.normal(size=6))
            if run.fun < best.fun:
                best = run
    m = reference_matrix(best.x)
    return m[:3, :3], m[:3, 3]


def errors(rotation: np.ndarray, translation: np.ndarray, true_r: np.ndarray, true_t: np.ndarray,
           center: np.ndarray) -> tuple[float, float]:
    moved_err = (rotation @ center + translation) - (true_r @ center + true_t)
    return 1e3 * float(np.linalg.norm(moved_err)), float(np.degrees(np.linalg.norm(so3_log(rotation.T @ true_r))))


def main(argv: list[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=3, help="random motions per object and noise level")
    parser.add_argument("--json", type=Path, default=Path("benchmarks/results/bench_rigid_fit.json"))
    args = parser.parse_args(argv)
    load_start = os.getloadavg()
    clouds, proj = object_clouds()
    methods = [*SOLVER_PRESETS, "reference (scipy BFGS + restarts)"]
    results: dict[tuple[float, str], dict[str, list[float]]] = {}
    rng = np.random.default_rng(1)
    for noise in NOISE_PX:
        for task, points in clouds.items():
            for _ in range(args.trials):
                rotation = so3_exp(rng.normal(0.0, np.deg2rad(5.0), 3))
                center = points.mean(0)
                translation = center + rng.normal(0.0, 0.02, 3) - rotation @ center
                pixels = project(proj, points @ rotation.T + translation)[0]
                bad = rng.random(len(points)) < OUTLIERS
                pixels[bad] += rng.uniform(3.0, 15.0, (bad.sum(), 2)) * rng.choice([-1, 1], (bad.sum(), 2))
                pixels += rng.normal(0.0, noise, pixels.shape)
                for method in methods:
                    seed = int(rng.integers(1 << 31))
                    t0 = time.perf_counter()
                    if method in SOLVER_PRESETS:
                        fit = fit_object_motion(points, pixels, proj, options=SOLVER_PRESETS[method], rng=seed)
                        r, t = fit.rotation, fit.translation
                    else:
                        r, t = reference_fit(points, pixels, proj, np.random.default_rng(seed))
                    ms = 1e3 * (time.perf_counter() - t0)
                    t_err, r_err = errors(r, t, rotation, translation, center)
                    cell = results.setdefault((noise, method), {"t": [], "r": [], "ms": []})
                    cell["t"].append(t_err)
                    cell["r"].append(r_err)
                    cell["ms"].append(ms)
            print(f"noise {noise} px: {task} done", flush=True)
    rows = []
    for (noise, method), cell in results.items():
        ref_ms = np.mean(results[(noise, methods[-1])]["ms"])
        rows.append({
            "noise_px": noise, "method": method, "fits": len(cell["t"]),
            "translation_error_mm_mean": round(float(np.mean(cell["t"])), 3),
            "translation_error_mm_median": round(float(np.median(cell["t"])), 3),
            "rotation_error_deg_mean": round(float(np.mean(cell["r"])), 3),
            "rotation_error_deg_median": round(float(np.median(cell["r"])), 3),
            "ms_per_fit": round(float(np.mean(cell["ms"])), 2),
            "speedup_vs_reference": round(float(ref_ms / np.mean(cell["ms"])), 1),
        })
    print_table(f"Rigid fit: {OUTLIERS:.0%} outliers, {len(clouds)} objects x {args.trials} motions per noise level", [
        ("noise px", "noise_px", 8), ("method", "method", 34), ("t err mm", "translation_error_mm_mean", 9),
        ("median", "translation_error_mm_median", 7), ("rot err deg", "rotation_error_deg_mean", 11),
        ("median", "rotation_error_deg_median", 7), ("ms/fit", "ms_per_fit", 9),
        ("speedup", "speedup_vs_reference", 8)], rows)
    result = {"rows": rows, "trials_per_object": args.trials, "objects": list(clouds), "outliers": OUTLIERS}
    write_result(args.json, result, load_start)
    return result


if __name__ == "__main__":
    main()
