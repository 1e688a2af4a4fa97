"""Does the progress classifier pick the true subgoal? GHIL-Glue's f(s, g, l) ranks 1 true subgoal against 7
distractors on held-out Meta-World episodes, trained with and without de-synchronized augmentation.

1. `videoglue-metaworld-demos` on >= 3 tasks (corner2, env seeds 100..), depth and masks removed.
2. `lerobot-train --policy.type=videoglue_classifier` twice with the tiny config's classifier
   (`--policy.classifier.desync_aug=true|false`), same data, steps and seed.
3. Held-out expert episodes (env seeds 0.., never in the demos). Each query is (s_t, l) with the true subgoal
   g = s_{t+k}, k drawn in [16, 24] (the classifier's positive range), and 7 distractor pairs, scored with l:
   another task's frame as the goal; the reversed pair (g, s); a frame far from s (40 steps past g, or 40 before s
   where the episode is too short); and corrupted copies of g standing in for a generator's hallucinations:
   colour shift (hue turned by a third), blur (Gaussian, sigma 1.5 px at 64 px), cut-out of the gripper (a grey
   square), a second gripper pasted beside the real one.
4. top-1: the share of queries where the true pair has the highest logit (chance 1/8 = 12.5%); ROC-AUC over all
   scored pairs (true = 1, distractors = 0; scikit-learn); per distractor kind, the share of queries where the true
   pair beats it.

Goal (issue 11): top-1 >= 80%, AUC >= 0.95.

    PYTHONPATH=. nice -n 10 python benchmarks/classifier_ranking.py [--steps 2000] [--episodes 6] [--held-out 3]
        [--tasks door-open-v3,...] [--work outputs/bench/classifier_ranking] [--smoke]
"""

import argparse
import os
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F

from benchmarks.common import print_table
from benchmarks.videoglue_runs import (
    CAMERA,
    Demos,
    add_part_benchmark_arguments,
    benchmark_tasks,
    finish,
    make_demos,
    set_run_environment,
    to_images,
    train_desync_variants,
)
from lerobot_videoglue.augment import hsv_to_rgb, rgb_to_hsv
from lerobot_videoglue.camera import project
from lerobot_videoglue.keys import STATE_KEY, camera_keys

DISTRACTORS = ("other_task", "reversed", "far", "colour_shift", "blur", "cutout", "second_gripper")
HORIZON = (16, 24)  # k of the true subgoal: the classifier's positive range (classifier_goal_range)
FAR = 40  # steps between the far frame and the pair
QUERY_STRIDE = 8  # steps between query frames within an episode


def held_out_episodes(tasks: Sequence[str], seeds: Sequence[int], image_size: int) -> dict[str, list[dict]]:
    """Per task, expert episodes from env seeds `seeds` (successful or not): frames (T, H, W, 3) uint8 and the
    gripper's pixel (T, 2) as (u, v) from the hand position and the camera matrix."""
    from dataset_tools.expert_rollouts import ExpertRollouts
    from lerobot_videoglue.envs.metaworld_tasks import task_descriptions

    keys = camera_keys(CAMERA)
    episodes: dict[str, list[dict]] = {}
    with ExpertRollouts([CAMERA], image_size, steps_after_success=10) as experts:
        for task in tasks:
            episodes[task] = []
            for _, frames, _ in experts.rollouts(task, seeds):
                pixels = np.stack([project(f[keys.camera_matrix], f[STATE_KEY][None, :3])[0][0] for f in frames])
                episodes[task].append({"frames": np.stack([f[keys.image] for f in frames]), "gripper": pixels,
                                       "text": task_descriptions()[task]})
    return episodes


def colour_shift(image: torch.Tensor) -> torch.Tensor:
    """(3, H, W) in [0, 1] with the hue turned by a third (red -> green -> blue)."""
    hsv = rgb_to_hsv(image[None])
    hsv[:, 0] = (hsv[:, 0] + 1 / 3) % 1.0
    return hsv_to_rgb(hsv)[0]


def blur(image: torch.Tensor) -> torch.Tensor:
    """(3, H, W) Gaussian-blurred, sigma = 1.5 px per 64 px of width (kernel 4 sigma + 1, odd)."""
    sigma = 1.5 * image.shape[-1] / 64
    radius = int(2 * sigma)
    x = torch.arange(-radius, radius + 1, dtype=image.dtype)
    kernel = torch.exp(-0.5 * (x / sigma) ** 2)
    kernel = kernel / kernel.sum()
    padded = F.pad(image[None], (radius, radius, radius, radius), mode="replicate")
    out = F.conv2d(padded, kernel.view(1, 1, 1, -1).expand(3, 1, 1, -1), groups=3)
    return F.conv2d(out, kernel.view(1, 1, -1, 1).expand(3, 1, -1, 1), groups=3)[0]


def patch_box(center: np.ndarray, side: int, height: int, width: int) -> tuple[int, int]:
    """Top-left (row, col) of a side x side square centred on the (u, v) pixel, kept inside the image."""
    u, v = center
    return (int(np.clip(round(v) - side // 2, 0, height - side)), int(np.clip(round(u) - side // 2, 0, width - side)))


def cutout(image: torch.Tensor, gripper: np.ndarray) -> torch.Tensor:
    """(3, H, W) with a grey square of a quarter of the width over the gripper."""
    _, h, w = image.shape
    side = max(2, w // 4)
    r, c = patch_box(gripper, side, h, w)
    out = image.clone()
    out[:, r:r + side, c:c + side] = 0.5
    return out


def second_gripper(image: torch.Tensor, gripper: np.ndarray) -> torch.Tensor:
    """(3, H, W) with the square around the gripper (a quarter of the width) copied a third of the width to the
    side (towards the image's larger free side), as a generator that draws the arm twice."""
    _, h, w = image.shape
    side = max(2, w // 4)
    r, c = patch_box(gripper, side, h, w)
    shift = w // 3 if c + side // 2 < w / 2 else -(w // 3)
    c2 = int(np.clip(c + shift, 0, w - side))
    out = image.clone()
    out[:, r:r + side, c2:c2 + side] = image[:, r:r + side, c:c + side]
    return out


def build_queries(episodes: dict[str, list[dict]], rng: np.random.Generator) -> list[dict[str, Any]]:
    """Every query: obs (8, 3, H, W) and goal (8, 3, H, W) in [0, 1], the true pair first then DISTRACTORS in
    order, its instruction, task and which way the far frame went."""
    tasks = list(episodes)
    queries = []
    for task in tasks:
        others = [t for t in tasks if t != task]
        for episode in episodes[task]:
            frames = to_images(episode["frames"])
            length = len(frames)
            for t in range(0, length - HORIZON[1], QUERY_STRIDE):
                k = int(rng.integers(HORIZON[0], HORIZON[1] + 1))
                s, g = frames[t], frames[t + k]
                other = episodes[others[int(rng.integers(len(others)))]]
                other = other[int(rng.integers(len(other)))]["frames"]
                other_goal = to_images(other[min(len(other) - 1, round((t + k) / length * len(other)))][None])[0]
                far_future = t + k + FAR < length
                far = frames[t + k + FAR] if far_future else frames[max(0, t - FAR)]
                gripper = episode["gripper"][t + k]
                goals = [g, other_goal, s, far, colour_shift(g), blur(g), cutout(g, gripper),
                         second_gripper(g, gripper)]
                obs = [s, s, g, s, s, s, s, s]
                queries.append({"obs": torch.stack(obs), "goal": torch.stack(goals), "text": episode["text"],
                                "task": task, "far": "future" if far_future else "past"})
    return queries


def score_queries(model_path: Path, queries: list[dict[str, Any]], batch_queries: int = 16) -> np.ndarray:
    """(Q, 8) logits of the classifier checkpoint for every query's 8 pairs."""
    import lerobot_policy_videoglue  # noqa: F401  (registers the part types)
    from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGlueClassifierPolicy

    policy = VideoGlueClassifierPolicy.from_pretrained(model_path).eval()
    logits = []
    with torch.no_grad():
        for i in range(0, len(queries), batch_queries):
            chunk = queries[i:i + batch_queries]
            obs = torch.cat([q["obs"] for q in chunk])
            goal = torch.cat([q["goal"] for q in chunk])
            texts = [q["text"] for q in chunk for _ in range(len(DISTRACTORS) + 1)]
            logits.append(policy.score(obs, goal, texts).view(len(chunk), -1).cpu().numpy())
    return np.concatenate(logits)


def ranking_metrics(logits: np.ndarray) -> dict[str, Any]:
    """top-1 (share of rows whose column 0 is the strict maximum), pooled ROC-AUC (column 0 positive, the others
    negative; scikit-learn) and, per distractor kind, the share of rows where column 0 beats it."""
    from sklearn.metrics import roc_auc_score

    labels = np.zeros_like(logits)
    labels[:, 0] = 1
    return {
        "top1": float((logits[:, 0] > logits[:, 1:].max(axis=1)).mean()),
        "auc": float(roc_auc_score(labels.ravel(), logits.ravel())),
        "true_beats": {kind: float((logits[:, 0] > logits[:, i + 1]).mean()) for i, kind in enumerate(DISTRACTORS)},
    }


def main(argv: Sequence[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_part_benchmark_arguments(parser, "classifier_ranking", "classifier", min_tasks=3)
    parser.add_argument("--held-out", type=int, default=3, help="held-out episodes per task (env seeds 0..N-1)")
    parser.add_argument("--smoke", action="store_true", help="2 tasks, 1 demo and 1 held-out episode each, 2 steps, "
                        "LeRobot's scripts run in this process")
    args = parser.parse_args(argv)
    tasks = benchmark_tasks(parser, args)
    if args.smoke:
        args.episodes, args.held_out, args.steps, args.batch_size = 1, 1, 2, 4
    set_run_environment()
    load_start, t0 = os.getloadavg(), time.perf_counter()
    demos: Demos = make_demos(args.demos or args.work, tasks, args.episodes, args.image_size, args.smoke)
    episodes = held_out_episodes(tasks, range(args.held_out), args.image_size)
    queries = build_queries(episodes, np.random.default_rng(args.seed))
    if not queries:
        raise RuntimeError(f"no held-out episode is longer than {HORIZON[1]} steps")
    rows, results = [], {}
    for name, trained in train_desync_variants(demos, args, "videoglue_classifier"):
        logits = score_queries(trained.model, queries)
        metrics = ranking_metrics(logits)
        results[name] = {**metrics, "train_steps": trained.steps, "train_wall_s": round(trained.wall_s, 1),
                         "train_reused": trained.reused,
                         "logits": np.round(logits, 4).tolist()}
        rows.append({"variant": name, "top1": f"{100 * metrics['top1']:.1f}%", "auc": f"{metrics['auc']:.3f}",
                     **{k: f"{100 * v:.0f}%" for k, v in metrics["true_beats"].items()},
                     "goal": "met" if metrics["top1"] >= 0.8 and metrics["auc"] >= 0.95 else "missed"})
    print_table(f"classifier ranking: 1 true subgoal vs 7 distractors, {len(queries)} queries from "
                f"{args.held_out} held-out episodes x {len(tasks)} tasks (chance top-1 12.5%); "
                "columns after AUC: share of queries where the true pair beats that distractor",
                [("aug", "variant", 6), ("top-1", "top1", 6), ("AUC", "auc", 5)]
                + [(kind, kind, max(5, len(kind))) for kind in DISTRACTORS] + [("goal", "goal", 6)], rows)
    result = {"smoke": args.smoke, "tasks": tasks, "camera": CAMERA, "image_size": args.image_size,
              "train_episodes_per_task": args.episodes, "held_out_episodes_per_task": args.held_out,
              "held_out_seeds": list(range(args.held_out)), "queries": len(queries),
              "far_future_queries": sum(q["far"] == "future" for q in queries), "horizon": HORIZON,
              "distractors": DISTRACTORS, "steps": args.steps, "batch_size": args.batch_size, "seed": args.seed,
              "goal": {"top1": 0.8, "auc": 0.95}, "variants": results}
    return finish(args.out, result, load_start, t0)


if __name__ == "__main__":
    main()
