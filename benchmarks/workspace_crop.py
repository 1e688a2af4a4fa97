"""The camera window that holds a task list's workspace: where the hand and the task object go in the scripted
experts' demos, as a crop for `--crop` / `--env.crop`.

At 64x64 or 128x128, corner2 spends most of its pixels on the table's front, the robot's base and the sky; the hand
and the objects move in a band around the upper middle (a puck 3-4 pixels wide at 128x128). A window around that band,
rendered at the same image size, gives the low level more pixels per centimetre.

For each task the expert runs from the demo seeds (`--first-seed`, default the suite's DEMO_SEED; never the
evaluation seeds) without rendering; every step's hand position and object position (Meta-World's
`_get_pos_objects`) are projected with the camera's matrix. The crop is the smallest square, centred on the box of
every projected point, that holds the box grown by `--margin` (a fraction of the frame) on each side, moved inside
the frame. The JSON holds each task's box, the crop and the share of points inside it; `--picture` draws, per task,
the full 64x64 frame with the window outlined beside the window's own 64x64 view (first demo seed).

    PYTHONPATH=. python benchmarks/workspace_crop.py --tasks basketball-v3,... [--camera corner2] [--seeds 5]
        [--margin 0.08] [--out benchmarks/results/workspace_crop.json] [--picture benchmarks/results/workspace_crop.png]
"""

import argparse
import os
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from benchmarks.common import print_table, write_result
from benchmarks.suite.protocol import DEMO_SEED, EVAL_SEEDS
from lerobot_videoglue.envs.metaworld_tasks import DEFAULT_CAMERA, parse_cameras, parse_tasks

Box = tuple[float, float, float, float]  # (top, left, bottom, right), fractions of the frame


def expert_points(task: str, camera: str, seed: int, max_steps: int = 500) -> np.ndarray:
    """(N, 2) (x, y) fractions of the frame of the hand and the task object at every step of the expert's episode
    from `reset(seed)` until it solves the task (at most `max_steps`)."""
    from lerobot_videoglue.camera import project
    from lerobot_videoglue.envs.metaworld_experts import expert_action
    from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv

    size = 64
    env = MetaWorldRGBDEnv(task, cameras=[camera], image_size=size)
    try:
        obs, _ = env.reset(seed=seed)
        matrix = obs[f"camera_matrix.{camera}"].astype(np.float64)
        points = []
        for _ in range(max_steps):
            points += [env.raw_observation[:3].copy(), env.object_position()]
            _, solved = env.step_without_render(expert_action(task, env.raw_observation))
            if solved:
                break
    finally:
        env.close()
    uv, _ = project(matrix, np.stack(points))
    return (uv + 0.5) / size  # pixel centres -> fractions of the frame


def bounding_box(points: np.ndarray) -> Box:
    """(top, left, bottom, right) of (N, 2) (x, y) points."""
    return float(points[:, 1].min()), float(points[:, 0].min()), float(points[:, 1].max()), float(points[:, 0].max())


def square_crop(box: Box, margin: float) -> tuple[float, float, float]:
    """(top, left, side): the smallest square centred on `box` grown by `margin` on each side, moved inside the
    frame [0, 1] (side at most 1)."""
    top, left, bottom, right = box
    side = min(1.0, max(bottom - top, right - left) + 2 * margin)
    centre_y, centre_x = (top + bottom) / 2, (left + right) / 2
    return (float(np.clip(centre_y - side / 2, 0.0, 1.0 - side)), float(np.clip(centre_x - side / 2, 0.0, 1.0 - side)),
            float(side))


def inside(points: np.ndarray, crop: tuple[float, float, float]) -> float:
    """Share of (N, 2) (x, y) points inside the `crop` window."""
    top, left, side = crop
    x, y = points[:, 0], points[:, 1]
    return float(((x >= left) & (x <= left + side) & (y >= top) & (y <= top + side)).mean())


def comparison_picture(tasks: Sequence[str], camera: str, seed: int, crop: tuple[float, float, float],
                       size: int = 64) -> np.ndarray:
    """Per task a row: the full `size` frame at `reset(seed)` with the `crop` window outlined, then the window's own
    `size` view; both shown at 2x."""
    import cv2

    from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
    from lerobot_videoglue.viz import image_grid

    rows = []
    for task in tasks:
        views = []
        for window in (None, crop):
            env = MetaWorldRGBDEnv(task, cameras=[camera], image_size=size, crop=window)
            try:
                obs, _ = env.reset(seed=seed)
            finally:
                env.close()
            views.append(cv2.resize(obs["pixels"][camera], None, fx=2, fy=2, interpolation=cv2.INTER_NEAREST))
        top, left, side = (round(2 * size * v) for v in crop)
        cv2.rectangle(views[0], (left, top), (left + side - 1, top + side - 1), (255, 255, 0), 1)
        rows.append(views)
    return image_grid(rows, row_labels=list(tasks))


def main(argv: Sequence[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", required=True, help="comma list of Meta-World v3 tasks")
    parser.add_argument("--camera", default=DEFAULT_CAMERA)
    parser.add_argument("--seeds", type=int, default=5, help="expert episodes per task, from --first-seed")
    parser.add_argument("--first-seed", type=int, default=DEMO_SEED)
    parser.add_argument("--margin", type=float, default=0.08, help="fraction of the frame added on each side")
    parser.add_argument("--out", default="benchmarks/results/workspace_crop.json")
    parser.add_argument("--picture", type=Path, help="also draw the full frames and the windows (PNG)")
    args = parser.parse_args(argv)
    try:
        tasks, (camera,) = parse_tasks(args.tasks, "--tasks"), parse_cameras(args.camera, "--camera")
    except ValueError as err:
        parser.error(str(err))
    if args.first_seed < EVAL_SEEDS or args.seeds < 1 or not 0 <= args.margin < 0.5:
        parser.error(f"--first-seed must be >= {EVAL_SEEDS} (not the evaluation seeds), --seeds >= 1 and --margin "
                     f"in [0, 0.5), got {args.first_seed}, {args.seeds} and {args.margin}")
    load_start, t0 = os.getloadavg(), time.perf_counter()
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    per_task = {task: np.concatenate([expert_points(task, camera, seed) for seed in seeds])
                for task in tqdm(tasks, desc="expert episodes", unit="task")}
    crop = tuple(round(v, 3) for v in square_crop(bounding_box(np.concatenate(list(per_task.values()))), args.margin))
    rows = [{"task": task, "box": " ".join(f"{v:.2f}" for v in bounding_box(points)),
             "inside": f"{inside(points, crop):.0%}"} for task, points in per_task.items()]
    print_table(f"{camera}: hand and object boxes (top left bottom right); crop (top, left, side) = "
                f"({crop[0]:.3f}, {crop[1]:.3f}, {crop[2]:.3f})",
                [("task", "task", 22), ("box", "box", 24), ("inside", "inside", 7)], rows)
    result = {"tasks": tasks, "camera": camera, "seeds": seeds, "margin": args.margin,
              "boxes": {task: bounding_box(points) for task, points in per_task.items()},
              "inside": {task: inside(points, crop) for task, points in per_task.items()},
              "crop": list(crop), "total_wall_s": round(time.perf_counter() - t0, 1)}
    write_result(Path(args.out), result, load_start)
    if args.picture:
        from lerobot_videoglue.viz import save_image

        save_image(args.picture, comparison_picture(tasks, camera, args.first_seed, crop))
    return result


if __name__ == "__main__":
    main()
