"""How precise must the flow be for AVDC's plan? The simulator's exact flow, degraded the way an estimator's output
is degraded, against the learned flow and DIS, all on the same oracle videos.

At reset, the expert's 8-frame oracle video (as in `avdc_oracle.py`) gives the first plan from each flow setting,
with the plan's own checks (forward-backward at 1 px with that setting's backward flow, and the oracle's colour
check) and the same sampled points. Its subgoals are scored against the grasp point moved with the object's true
pose at each kept frame (the body that most of the mask's pixels belong to): the error at the last frame, metres.

Settings: `exact` (the true flow, each point reading the pixel it falls in, as `--flow true`); `exact bilinear`
(read bilinearly: a blend across body edges); `exact cells N` (averaged over N x N cells and upsampled bilinearly:
a flow network's 1/N grid fitted to every pixel of a cell alike and upsampled as RAFT-small upsamples its 1/8 grid);
`exact convex N` (each pixel takes the one of the 3 x 3 cells around its own whose average is nearest its true
flow: a one-hot choice of RAFT's convex upsampler, which mixes those 9 cells);
`learned` (the shipped weights); `learned+dis` (refined by DIS started from it: `flow.dis_refinement`);
`dis-medium x4` (the oracle's DIS); `dis-tuned x4` (the AVDC policy's default DIS, the one the refinement runs, from
zero); `learned NAME` for each `--learned NAME=PATH` (other weights of the learned backend). `PLAN_VARIANTS`: plans
from one of those flows made another way (`exact, pixel weights`, `learned+dis, pixel weights`: every flow pixel
counted once in the fits; `learned+dis, pixel weights, carried`: and hidden points carried along, as the
full-protocol oracle run plans). Each error is also split along the camera's viewing ray and across it.

    python benchmarks/flow_precision_bound.py [--tasks ...] [--cameras corner,corner2,corner3] [--first-seed 1002]
        [--seeds 3] [--learned NAME=PATH ...] [--json benchmarks/results/flow_precision_bound.json]
"""

import argparse
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from lerobot_videoglue.envs.metaworld_tasks import use_default_mujoco_gl

use_default_mujoco_gl()

if __package__ in (None, ""):  # run as a script: the repository root makes `benchmarks.common` importable
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.avdc_oracle import CAMERAS, COLOUR_CHECK_RGB
from benchmarks.common import print_table, write_result
from benchmarks.suite.stats import wilson
from lerobot_videoglue.camera import camera_center
from lerobot_videoglue.correspondence.flow import AVDC_FLOW_OPTIONS, make_flow_estimator
from lerobot_videoglue.correspondence.object_plan import CONSISTENCY_PX, plan_object_motion
from lerobot_videoglue.correspondence.rigid import solver_options
from lerobot_videoglue.envs.metaworld_oracle import ExpertVideo, avdc_frame_steps, expert_video
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
from lerobot_videoglue.envs.metaworld_tasks import AVDC_TASKS, parse_cameras, parse_tasks

GOOD_PLAN_M = 0.05  # a plan whose last subgoal lands this close to the true one counts as good
CELLS = (2, 4, 8)
# the estimated flows compared with the exact one: name -> (what it is, for RESULTS.md; backend; its options)
ESTIMATED_FLOWS: dict[str, tuple[str, str, dict[str, Any]]] = {
    "learned": ("the learned backend with the weights shipped at the JSON's commit", "learned", {}),
    "learned+dis": ("the same, each pair refined by DIS started from it (`refine=\"dis\"`)", "learned",
                    {"refine": "dis"}),
    "dis-medium x4": ("DIS's medium preset on frames upsampled 4x (the oracle's `--flow dis`)", "dis",
                      {"preset": "medium", "upsample": 4.0}),
    "dis-tuned x4": (("the AVDC policy's default DIS (small patches down to full resolution, 4x), the one the "
                      "refinement runs, started from zero"), "dis", AVDC_FLOW_OPTIONS),
}

# plans from one of the flows above made another way: name -> (what it is, for RESULTS.md; the flow; plan options)
PLAN_VARIANTS: dict[str, tuple[str, str, dict[str, Any]]] = {
    "exact, pixel weights": (("the exact flow's plan with every flow pixel counted once in its fits "
                              "(`point_weights=\"pixel\"`)"), "exact", {"point_weights": "pixel"}),
    "learned+dis, pixel weights": ("the same for `learned+dis`", "learned+dis", {"point_weights": "pixel"}),
    "learned+dis, pixel weights, carried": (("and with hidden points carried along (`carry_hidden=True`): the "
                                             "full-protocol oracle run's plan"), "learned+dis",
                                            {"point_weights": "pixel", "carry_hidden": True}),
}


def cell_average_flow(flow: np.ndarray, cell: int) -> np.ndarray:
    """(H, W, 2) flow averaged over `cell` x `cell` blocks, upsampled back to (H, W) bilinearly (H, W multiples of
    `cell`): a 1/`cell` grid fitted to every pixel of its cell alike, upsampled as RAFT-small upsamples."""
    h, w = flow.shape[:2]
    if h % cell or w % cell:
        raise ValueError(f"flow of {h}x{w} pixels does not split into {cell}x{cell} cells")
    coarse = flow.reshape(h // cell, cell, w // cell, cell, 2).mean(axis=(1, 3))
    return cv2.resize(coarse, (w, h), interpolation=cv2.INTER_LINEAR)


def best_convex_flow(flow: np.ndarray, cell: int) -> np.ndarray:
    """(H, W, 2): each pixel takes, of the 3 x 3 block averages around its own `cell` x `cell` block (edge blocks
    repeated at the border), the one nearest its own flow."""
    h, w = flow.shape[:2]
    if h % cell or w % cell:
        raise ValueError(f"flow of {h}x{w} pixels does not split into {cell}x{cell} cells")
    coarse = np.pad(flow.reshape(h // cell, cell, w // cell, cell, 2).mean(axis=(1, 3)), ((1, 1), (1, 1), (0, 0)),
                    mode="edge")
    hc, wc = h // cell, w // cell
    candidates = np.stack([coarse[dy:dy + hc, dx:dx + wc] for dy in range(3) for dx in range(3)])
    candidates = candidates.repeat(cell, axis=1).repeat(cell, axis=2)  # (9, H, W, 2)
    pick = np.linalg.norm(candidates - flow[None], axis=-1).argmin(axis=0)
    return np.take_along_axis(candidates, pick[None, :, :, None], axis=0)[0]


def true_subgoals(video: ExpertVideo, mask: np.ndarray, grasp_point: np.ndarray) -> np.ndarray:
    """(K, 3) the grasp point carried by the true pose, at each kept frame, of the body most of `mask`'s first-frame
    pixels belong to."""
    seg = video.views["segmentation"][0][mask]
    bodies = video.geom_bodies[seg[seg >= 0]]
    if len(bodies) == 0:
        raise ValueError("the object mask shows no body in the first frame")
    body = np.bincount(bodies).argmax()
    poses = video.body_poses[:, body]
    local = poses[0, :, :3].T @ (grasp_point - poses[0, :, 3])
    return np.einsum("kij,j->ki", poses[:, :, :3], local) + poses[:, :, 3]


def ray_split(planned: np.ndarray, true: np.ndarray, camera_matrix: np.ndarray) -> tuple[float, float]:
    """The error of a planned point (3,) against the true one (3,), metres, split into its size along the camera's
    viewing ray through the true point (the depth a flow shows only as a few-pixel object's change of scale) and its
    size across it (what the image shows as motion)."""
    ray = true - camera_center(camera_matrix)
    ray = ray / np.linalg.norm(ray)
    error = planned - true
    along = float(error @ ray)
    return abs(along), float(np.linalg.norm(error - along * ray))


def degraded(transform: Callable[[np.ndarray, int], np.ndarray], flows: np.ndarray, cell: int) -> np.ndarray:
    """(K-1, H, W, 2) `transform(flow, cell)` of each flow."""
    return np.stack([transform(f, cell) for f in flows]).astype(np.float32)


def episode_rows(video: ExpertVideo, estimators: dict[str, Any], seed: int) -> dict[str, dict[str, Any]]:
    """Per setting: the first plan's last-frame error (m), in all and split along and across the viewing ray
    (`ray_split`), where the plan was lost; in the `exact` row, the farthest true displacement and the true motion's
    part along the ray."""
    frames, depth, mask = video.views["rgb"], video.views["depth"][0], video.views["mask"][0].astype(bool)
    forward, backward = video.true_flows(), video.true_flows(backward=True)
    flows: dict[str, tuple[np.ndarray, np.ndarray, str]] = {"exact": (forward, backward, "nearest"),
                                                           "exact bilinear": (forward, backward, "bilinear")}
    for n in CELLS:
        for name, fn in ((f"exact cells {n}", cell_average_flow), (f"exact convex {n}", best_convex_flow)):
            flows[name] = (degraded(fn, forward, n), degraded(fn, backward, n), "bilinear")
    for name, estimator in estimators.items():
        flows[name] = (estimator(frames), estimator(frames[::-1])[::-1], "bilinear")
    plans = [(name, name, {}) for name in flows] + [(name, flow, options)
                                                      for name, (_, flow, options) in PLAN_VARIANTS.items()]
    rows, truth = {}, None
    for name, flow, options in plans:
        fwd, bwd, lookup = flows[flow]
        plan = plan_object_motion(frames, depth, mask, video.camera_matrix, fwd, fit=solver_options("prior"),
                                  rng=seed, max_color_change=COLOUR_CHECK_RGB, consistency_px=CONSISTENCY_PX,
                                  backward_flows=bwd, flow_lookup=lookup, keep_flows=False, **options)
        if truth is None:  # every setting samples the same points (same seed): one grasp point
            truth = true_subgoals(video, mask, plan.grasp_point)
        along, across = ray_split(plan.subgoals[-1], truth[-1], video.camera_matrix)
        rows[name] = {"end_error_m": round(float(np.linalg.norm(plan.subgoals[-1] - truth[-1])), 4),
                      "along_ray_m": round(along, 4), "across_ray_m": round(across, 4), "lost_at": plan.lost_at}
    rows["exact"]["true_displacement_m"] = round(float(np.linalg.norm(truth - truth[0], axis=1).max()), 4)
    rows["exact"]["true_along_ray_m"] = round(ray_split(truth[0], truth[-1], video.camera_matrix)[0], 4)
    return rows


def summarize(episodes: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """Per setting (in the episodes' order): median and mean last-frame error, the medians of its parts along and
    across the viewing ray, the share of good plans (Wilson 95 %) and of lost plans."""
    out = {}
    for name in episodes[0]["rows"]:
        errors = np.array([e["rows"][name]["end_error_m"] for e in episodes])
        good = wilson(int((errors < GOOD_PLAN_M).sum()), len(errors))
        out[name] = {"median_error_m": round(float(np.median(errors)), 4),
                     "mean_error_m": round(float(errors.mean()), 4),
                     **{f"median_{part}_m": round(float(np.median([e["rows"][name][f"{part}_m"] for e in episodes])), 4)
                        for part in ("along_ray", "across_ray")},
                     "good": good.successes, "good_low": round(good.low, 4), "good_high": round(good.high, 4),
                     "lost": sum(e["rows"][name]["lost_at"] is not None for e in episodes), "episodes": len(errors)}
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default=",".join(AVDC_TASKS))
    parser.add_argument("--cameras", default=",".join(CAMERAS))
    parser.add_argument("--first-seed", type=int, default=1002, help="dev seeds (the protocol's are 0-24)")
    parser.add_argument("--seeds", type=int, default=3)
    parser.add_argument("--learned", action="append", default=[], metavar="NAME=PATH",
                        help="also the learned backend with these weights, as the row `learned NAME`")
    parser.add_argument("--json", type=Path, default=Path("benchmarks/results/flow_precision_bound.json"))
    args = parser.parse_args(argv)
    extra = dict(spec.split("=", 1) for spec in args.learned if "=" in spec)
    if len(extra) != len(args.learned) or not all(Path(p).is_file() for p in extra.values()):
        parser.error(f"--learned takes NAME=PATH with an existing weights file, got {args.learned}")
    tasks, cameras = parse_tasks(args.tasks, "--tasks"), parse_cameras(args.cameras, "--cameras")
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    from tqdm import tqdm

    cv2.setNumThreads(1)
    load, t0 = os.getloadavg(), time.perf_counter()
    estimators = {**{name: make_flow_estimator(backend, **options)
                     for name, (_, backend, options) in ESTIMATED_FLOWS.items()},
                  **{f"learned {name}": make_flow_estimator("learned", weights=path) for name, path in extra.items()}}
    episodes = []
    with tqdm(total=len(tasks) * len(cameras) * len(seeds), desc="episodes") as bar:
        for task in tasks:
            for camera in cameras:
                env = MetaWorldRGBDEnv(task, cameras=camera, image_size=128)
                try:
                    for seed in seeds:
                        env.reset(seed=seed)
                        video = expert_video(env, avdc_frame_steps, camera,
                                             views=("rgb", "depth", "mask", "segmentation"), poses=True)
                        episodes.append({"task": task, "camera": camera, "seed": seed,
                                         "mask_pixels": int(video.views["mask"][0].astype(bool).sum()),
                                         "rows": episode_rows(video, estimators, seed)})
                        bar.update()
                finally:
                    env.close()
    summary = summarize(episodes)
    print_table("first plan's last subgoal against the object's true pose",
                [("setting", "setting", 26), ("median m", "median_error_m", 9), ("mean m", "mean_error_m", 8),
                 ("good", "good", 5), ("lost", "lost", 5)], [{"setting": k, **v} for k, v in summary.items()])
    write_result(args.json, {"tasks": tasks, "cameras": cameras, "seeds": seeds, "image_size": 128,
                             "good_plan_m": GOOD_PLAN_M, "colour_check_rgb": COLOUR_CHECK_RGB,
                             "consistency_px": CONSISTENCY_PX, "learned_weights": extra,
                             "wall_s": round(time.perf_counter() - t0, 1),
                             "summary": summary, "episodes": episodes}, load)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
