"""Optical flow on Meta-World frames: milliseconds per frame pair and end-point error on the task object against
the simulator's true flow, for each backend and setting at 64^2, 128^2 and 320x240.

The pairs are consecutive frames of AVDC's 8-frame oracle videos (the expert rolled forward from reset, frames at
`avdc_frame_steps`), for the 11 AVDC tasks on corner2: the displacements a video model's frames have. The true flow
comes from the first frame's depth, segmentation and every body's pose in both frames (`ExpertVideo.true_flows`);
the error is measured on the pixels of the object mask that are still visible in the second frame's mask, and on the
whole arm-and-object region (pixels that move). `object_round_trip` is the share of those object pixels that pass
AVDC's forward-backward check (`object_plan.round_trip_consistent` at its default tolerance, with the backward flow
of the same backend): the points a plan keeps, a pair at a time; `epe_object_backward_px` is the backend's error on
the reversed pair against the true backward flow, on the second frame's object pixels that were visible in the
first. 320x240 is the middle of a 320x320 render. All backends run on the same pairs in one process, one OpenCV
thread unless `--threads`.

    python benchmarks/bench_flow.py [--tasks ...] [--seeds 1] [--sizes 64,128,320x240] [--repeats 3]
        [--json benchmarks/results/bench_flow.json]
"""

import argparse
import os
import sys
import time
from pathlib import Path
from typing import Any

import cv2
import numpy as np
import torch

from lerobot_videoglue.envs.metaworld_tasks import use_default_mujoco_gl

use_default_mujoco_gl()

if __package__ in (None, ""):  # run as a script: the repository root makes `benchmarks.common` importable
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import print_table, write_result
from lerobot_videoglue.correspondence.flow import DIS_SMALL_OBJECTS, LEARNED_FLOW_WEIGHTS, make_flow_estimator
from lerobot_videoglue.correspondence.object_plan import CONSISTENCY_PX, round_trip_consistent
from lerobot_videoglue.correspondence.points import inside
from lerobot_videoglue.envs.metaworld_oracle import avdc_frame_steps, expert_video
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
from lerobot_videoglue.envs.metaworld_tasks import AVDC_TASKS, parse_tasks

TUNED = DIS_SMALL_OBJECTS  # the AVDC policy's DIS settings for small objects
TUNED_FAST = {**DIS_SMALL_OBJECTS, "patch_stride": 2, "gradient_descent_iterations": 16}
SETTINGS: dict[str, tuple[str, dict[str, Any]]] = {
    "dis-ultrafast": ("dis", {"preset": "ultrafast"}),
    "dis-fast": ("dis", {"preset": "fast"}),
    "dis-medium": ("dis", {"preset": "medium"}),
    "dis-medium x2": ("dis", {"preset": "medium", "upsample": 2.0}),
    "dis-medium x4": ("dis", {"preset": "medium", "upsample": 4.0}),
    "dis-tuned": ("dis", TUNED),
    "dis-tuned x2": ("dis", {**TUNED, "upsample": 2.0}),
    "dis-tuned x4": ("dis", {**TUNED, "upsample": 4.0}),
    "dis-tuned-fast x2": ("dis", {**TUNED_FAST, "upsample": 2.0}),
    "dis-tuned-fast x4": ("dis", {**TUNED_FAST, "upsample": 4.0}),
    "farneback": ("farneback", {}),
    "farneback x2": ("farneback", {"upsample": 2.0}),
    "learned": ("learned", {}),  # RAFT-small trained by videoglue-train-flow (skipped without weights)
    "learned x2": ("learned", {"upsample": 2.0}),  # the same on frames upsampled 2x (a finer 1/8 grid)
    "learned+dis": ("learned", {"refine": "dis"}),  # the same refined by DIS-tuned x4 started from it
}
MAX_PIXELS = 640 * 480  # settings whose upsampled frames exceed this many pixels are skipped (minutes per run)


def parse_size(text: str) -> tuple[int, int]:
    """'128' -> (128, 128); '320x240' -> (240, 320) as (height, width)."""
    if "x" in text:
        w, h = (int(x) for x in text.split("x"))
        return h, w
    return int(text), int(text)


def collect_pairs(tasks: list[str], seeds: int, size_hw: tuple[int, int]) -> list[dict[str, np.ndarray]]:
    """Consecutive oracle frames with the true flow and the masks, at (H, W)."""
    h, w = size_hw
    render = max(h, w)
    top = (render - h) // 2
    pairs = []
    for task in tasks:
        env = MetaWorldRGBDEnv(task, cameras="corner2", image_size=render)
        try:
            for seed in range(seeds):
                env.reset(seed=seed)
                video = expert_video(env, avdc_frame_steps, views=("rgb", "depth", "mask", "segmentation"),
                                     poses=True)
                crop = (slice(None), slice(top, top + h), slice(0, w))
                rgb, masks, flows, backs = (x[crop] for x in (video.views["rgb"], video.views["mask"],
                                                              video.true_flows(), video.true_flows(backward=True)))
                for k in range(len(flows)):
                    pairs.append({"frames": rgb[k:k + 2], "flow": flows[k], "flow_back": backs[k],
                                  "mask": masks[k].astype(bool), "mask_next": masks[k + 1].astype(bool)})
        finally:
            env.close()
    return pairs


def lands_on(mask: np.ndarray, flow: np.ndarray, target: np.ndarray) -> np.ndarray:
    """(count of `mask`,) bool: the pixels of `mask` (H, W) that `flow` (H, W, 2) moves onto `target` (H, W)."""
    landed = np.round(np.argwhere(mask)[:, ::-1] + flow[mask]).astype(int)
    ok = inside(landed, mask.shape)
    hits = np.zeros(len(landed), bool)
    hits[ok] = target[landed[ok, 1], landed[ok, 0]]
    return hits


def evaluate(name: str, backend: str, options: dict[str, Any], pairs: list[dict[str, np.ndarray]],
             repeats: int) -> dict[str, Any]:
    estimator = make_flow_estimator(backend, **options)
    estimator(pairs[0]["frames"])  # warm-up
    errors_object, errors_back, errors_moving, seconds, round_trips = [], [], [], [], []
    for pair in pairs:
        best = np.inf
        for _ in range(repeats):
            t0 = time.perf_counter()
            flow = estimator(pair["frames"])[0]
            best = min(best, time.perf_counter() - t0)
        seconds.append(best)
        backward = estimator(pair["frames"][::-1])[0]
        error = np.linalg.norm(flow - pair["flow"], axis=-1)
        still_visible = lands_on(pair["mask"], pair["flow"], pair["mask_next"])
        if still_visible.any():
            errors_object.append(error[pair["mask"]][still_visible])
            uv = np.argwhere(pair["mask"])[still_visible][:, ::-1].astype(np.float64)
            round_trips.append(round_trip_consistent(uv, uv + flow[pair["mask"]][still_visible], backward,
                                                     CONSISTENCY_PX))
        seen_before = lands_on(pair["mask_next"], pair["flow_back"], pair["mask"])
        if seen_before.any():
            errors_back.append(np.linalg.norm(backward - pair["flow_back"], axis=-1)[pair["mask_next"]][seen_before])
        moving = np.linalg.norm(pair["flow"], axis=-1) > 0.5
        if moving.any():
            errors_moving.append(error[moving])
    obj = np.concatenate(errors_object)
    return {
        "setting": name, "ms_per_pair": round(1e3 * float(np.median(seconds)), 2),
        "epe_object_px": round(float(obj.mean()), 3), "epe_object_median_px": round(float(np.median(obj)), 3),
        "object_within_1px": round(float((obj < 1.0).mean()), 3),
        "object_round_trip": round(float(np.concatenate(round_trips).mean()), 3),
        "epe_object_backward_px": round(float(np.concatenate(errors_back).mean()), 3),
        "epe_moving_px": round(float(np.concatenate(errors_moving).mean()), 3),
    }


def main(argv: list[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default=",".join(AVDC_TASKS))
    parser.add_argument("--seeds", type=int, default=1)
    parser.add_argument("--sizes", default="64,128,320x240")
    parser.add_argument("--settings", default=",".join(SETTINGS))
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1, help="OpenCV and torch threads")
    parser.add_argument("--learned-weights", type=Path, default=LEARNED_FLOW_WEIGHTS,
                        help="weights of the 'learned' setting (default: the shipped ones)")
    parser.add_argument("--json", type=Path, default=Path("benchmarks/results/bench_flow.json"))
    args = parser.parse_args(argv)
    cv2.setNumThreads(args.threads)
    torch.set_num_threads(args.threads)
    tasks = parse_tasks(args.tasks, "--tasks")
    names = [s.strip() for s in args.settings.split(",")]
    unknown = [n for n in names if n not in SETTINGS]
    if unknown:
        raise SystemExit(f"unknown settings {unknown}; valid: {list(SETTINGS)}")
    load_start = os.getloadavg()
    rows = []
    for size_text in args.sizes.split(","):
        size = parse_size(size_text)
        pairs = collect_pairs(tasks, args.seeds, size)
        for name in names:
            backend, options = SETTINGS[name]
            if size[0] * size[1] * options.get("upsample", 1.0) ** 2 > MAX_PIXELS:
                continue
            if backend == "learned":
                if not args.learned_weights.is_file():
                    print(f"skipping {name}: no weights at {args.learned_weights}")
                    continue
                options = {**options, "weights": args.learned_weights}
            row = {"size": f"{size[1]}x{size[0]}", "pairs": len(pairs), **evaluate(name, backend, options, pairs,
                                                                                    args.repeats)}
            rows.append(row)
            print(f"{row['size']} {name}: {row['ms_per_pair']} ms, EPE object {row['epe_object_px']} px", flush=True)
    print_table("Optical flow on Meta-World oracle frames (EPE against the simulator's true flow)", [
        ("size", "size", 8), ("setting", "setting", 18), ("ms/pair", "ms_per_pair", 8),
        ("EPE obj px", "epe_object_px", 10), ("median px", "epe_object_median_px", 9),
        ("obj <1px", "object_within_1px", 8), ("round trip", "object_round_trip", 10),
        ("EPE obj back px", "epe_object_backward_px", 15),
        ("EPE moving px", "epe_moving_px", 13)], rows)
    result = {"rows": rows, "tasks": tasks, "seeds": args.seeds, "threads": args.threads,
              "raft": "not measured: needs a weights file (nothing can be downloaded here)",
              "learned_weights": str(args.learned_weights) if "learned" in names else None}
    write_result(args.json, result, load_start)
    return result


if __name__ == "__main__":
    main()
