"""Blind baselines on every Meta-World v3 task: what success needs no camera, so that a policy's success rate
means something only where these fail.

Per task, on the eval seeds 0 .. EVAL_SEEDS - 1 (the same env, seeds and success rule as `lerobot-eval` with
`--env.type=metaworld_rgbd --seed=0`, `benchmarks.suite.protocol`):
- `expert`: Meta-World's scripted expert (reads the true state; the ceiling a demo-trained policy can reach);
- `still`: the zero action;
- `constant`: the best single action of a grid ({-1, 0, 1}^3 for the hand, {-1, 1} for the gripper), chosen by
  success (then by mean reward) on the first demo seeds, never on the eval seeds;
- `replay-mean`: the mean of the demos' action sequences, step by step (over the demos still running at that step;
  zero after the longest), open loop;
- `replay-nearest`: the action sequence of the demo whose first image is nearest in pixels (sum of squared
  differences of the 64x64 RGB frames) to the episode's first image, open loop: a one-image nearest neighbour.
The demos are the expert's first DEMOS_PER_TASK successes from seed DEMO_SEED on, the episodes that
`videoglue-metaworld-demos` keeps. Each finished task is written into the result file at once, so a run that stops
can `--resume`; `suite.json` is written when all 50 tasks are in.

    python -m benchmarks.suite.blind [--tasks all|a,b] [--workers 2] [--resume] [--smoke]
        [--out benchmarks/results/suite/blind.json]
"""

import argparse
import itertools
import json
import multiprocessing
import os
import platform
import time
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks.common import RUN_COMMIT, write_result
from benchmarks.suite import protocol as p
from benchmarks.suite.tasks import select_suite
from lerobot_videoglue.atomic_files import write_json_atomic
from lerobot_videoglue.envs.metaworld_experts import expert_action
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
from lerobot_videoglue.envs.metaworld_tasks import parse_tasks, task_names

Act = Callable[[int], np.ndarray]  # step index -> (4,) action (reads the env when it needs the state)
RESULTS = Path("benchmarks/results/suite")
SMOKE_TASKS = ("reach-v3", "door-open-v3")  # the expert solves both within 100 steps


@dataclass(frozen=True)
class Demo:
    """One kept expert demo: its env seed, (T, 4) actions and first (H, W, 3) uint8 image."""

    seed: int
    actions: np.ndarray
    first_image: np.ndarray


def run_episode(env: MetaWorldRGBDEnv, seed: int, act: Act, length: int) -> tuple[bool, int, float]:
    """One episode from `reset(seed)`: (success at any step, steps taken, summed reward); stops at the first success,
    as `lerobot-eval` stops an env that terminated."""
    env.reset_without_render(seed)
    total = 0.0
    for t in range(length):
        reward, success = env.step_without_render(act(t))
        total += reward
        if success:
            return True, t + 1, total
    return False, length, total


def replay(actions: np.ndarray) -> Act:
    """Open-loop replay of (T, 4) actions, then the zero action."""
    zero = np.zeros(4, np.float32)
    return lambda t: actions[t] if t < len(actions) else zero


def mean_sequence(demos: list[Demo]) -> np.ndarray:
    """(T_max, 4): at step t the mean action of the demos longer than t."""
    longest = max(len(d.actions) for d in demos)
    total, count = np.zeros((longest, 4)), np.zeros((longest, 1))
    for demo in demos:
        total[: len(demo.actions)] += demo.actions
        count[: len(demo.actions)] += 1
    return (total / count).astype(np.float32)


def nearest_demo(image: np.ndarray, demos: list[Demo]) -> Demo:
    """The demo whose first image has the smallest sum of squared pixel differences to `image` (first on ties)."""
    distances = [float(np.sum((d.first_image.astype(np.int64) - image.astype(np.int64)) ** 2)) for d in demos]
    return demos[int(np.argmin(distances))]


def constant_grid() -> list[np.ndarray]:
    return [np.array(a, np.float32) for a in itertools.product(p.CONSTANT_GRID_XYZ, p.CONSTANT_GRID_XYZ,
                                                               p.CONSTANT_GRID_XYZ, p.CONSTANT_GRID_GRIPPER)]


def collect_demos(env: MetaWorldRGBDEnv, count: int, length: int) -> list[Demo]:
    """The expert's first `count` successes from seed DEMO_SEED on (at most DEMO_SEEDS_TRIED seeds), each recorded
    up to STEPS_AFTER_SUCCESS steps past its first success, as the demo generator records them."""
    demos = []
    for seed in range(p.DEMO_SEED, p.DEMO_SEED + p.DEMO_SEEDS_TRIED):
        env.reset_without_render(seed)
        first = env.render_camera(p.CAMERA)["rgb"]
        actions, solved_at = [], None
        for t in range(length):
            action = expert_action(env.task, env.raw_observation)
            _, success = env.step_without_render(action)
            actions.append(action)
            solved_at = t if solved_at is None and success else solved_at
            if solved_at is not None and t - solved_at >= p.STEPS_AFTER_SUCCESS:
                break
        if solved_at is not None:
            demos.append(Demo(seed, np.stack(actions), first))
            if len(demos) == count:
                break
    return demos


def best_constant(env: MetaWorldRGBDEnv, seeds: list[int], length: int) -> tuple[np.ndarray, dict[str, float]]:
    """The grid action with the most successes on `seeds` (ties: the higher mean reward, then grid order)."""
    scored = []
    for action in constant_grid():
        runs = [run_episode(env, seed, lambda t, a=action: a, length) for seed in seeds]
        scored.append((sum(r[0] for r in runs), float(np.mean([r[2] for r in runs])), action))
    wins, reward, action = max(scored, key=lambda s: (s[0], s[1]))
    return action, {"selection_successes": wins, "selection_seeds": len(seeds), "selection_mean_reward": reward}


def evaluate_task(task: str, eval_seeds: list[int], demos_per_task: int, length: int) -> dict[str, Any]:
    """Every baseline on one task: {"task", "demo_seeds", "constant", "episodes": [...], "seconds"}."""
    start = time.perf_counter()
    env = MetaWorldRGBDEnv(task, cameras=[p.CAMERA], image_size=p.IMAGE_SIZE, episode_length=length)
    try:
        demos = collect_demos(env, demos_per_task, length)
        selection = [d.seed for d in demos[: p.CONSTANT_SELECTION_DEMOS]]
        constant, chosen = best_constant(env, selection, length) if demos else (np.zeros(4, np.float32), {})
        mean = mean_sequence(demos) if demos else np.zeros((0, 4), np.float32)
        episodes = []
        for seed in eval_seeds:
            env.reset_without_render(seed)
            first = env.render_camera(p.CAMERA)["rgb"]
            nearest = nearest_demo(first, demos) if demos else None
            acts: dict[str, Act] = {
                "expert": lambda t: expert_action(task, env.raw_observation),
                "still": lambda t: np.zeros(4, np.float32),
                "constant": lambda t: constant,
                "replay-mean": replay(mean),
                "replay-nearest": replay(nearest.actions if nearest else mean),
            }
            for baseline, act in acts.items():
                success, steps, _ = run_episode(env, seed, act, length)
                row = {"task": task, "baseline": baseline, "seed": seed, "success": success, "steps": steps}
                if baseline == "replay-nearest" and nearest is not None:
                    row["demo_seed"] = nearest.seed
                episodes.append(row)
    finally:
        env.close()
    return {"task": task, "demo_seeds": [d.seed for d in demos], "constant": constant.tolist(), **chosen,
            "episodes": episodes, "seconds": round(time.perf_counter() - start, 1)}


def _config(args: argparse.Namespace) -> dict[str, Any]:
    return {"camera": p.CAMERA, "image_size": p.IMAGE_SIZE, "episode_length": args.episode_length,
            "eval_seeds": list(range(args.seeds)), "demos_per_task": args.demos, "demo_seed": p.DEMO_SEED,
            "constant_grid": {"xyz": list(p.CONSTANT_GRID_XYZ), "gripper": list(p.CONSTANT_GRID_GRIPPER)},
            "constant_selection_demos": p.CONSTANT_SELECTION_DEMOS, "smoke": args.smoke}


def _load_previous(out: Path, config: dict[str, Any]) -> dict[str, dict[str, Any]]:
    if not out.is_file():
        return {}
    previous = json.loads(out.read_text())
    if previous.get("config") != config:
        raise SystemExit(f"{out}: written with another config ({previous.get('config')}); --resume needs the same "
                         f"flags, or remove the file")
    return {t["task"]: {**t, "episodes": [e for e in previous["episodes"] if e["task"] == t["task"]]}
            for t in previous["tasks"]}


def _write(out: Path, config: dict[str, Any], done: dict[str, dict[str, Any]], started: dict[str, Any]) -> None:
    tasks = [done[t] for t in task_names() if t in done]
    result = {"config": config, "commit": started["commit"], "machine": started["machine"],
              "complete": len(tasks) == len(task_names()) and not config["smoke"],
              "seconds": round(sum(t["seconds"] for t in tasks), 1),
              "tasks": [{k: v for k, v in t.items() if k != "episodes"} for t in tasks],
              "episodes": [e for t in tasks for e in t["episodes"]]}
    write_result(out, result, started["load_average_start"])


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default="all", help="comma list of v3 tasks, or all (default)")
    parser.add_argument("--seeds", type=int, default=p.EVAL_SEEDS, help="eval seeds 0..N-1")
    parser.add_argument("--demos", type=int, default=p.DEMOS_PER_TASK, help="expert demos per task")
    parser.add_argument("--episode-length", type=int, default=p.EPISODE_LENGTH)
    parser.add_argument("--workers", type=int, default=2, help="processes, one task each at a time")
    parser.add_argument("--resume", action="store_true", help="keep the tasks already in --out")
    parser.add_argument("--smoke", action="store_true", help=f"{', '.join(SMOKE_TASKS)} (unless --tasks), 2 seeds, "
                        "2 demos, 100 steps (CI)")
    parser.add_argument("--out", type=Path, default=RESULTS / "blind.json")
    args = parser.parse_args(argv)
    if args.smoke:
        args.seeds, args.demos, args.episode_length = 2, 2, 100
        args.tasks = ",".join(SMOKE_TASKS) if args.tasks == "all" else args.tasks
    tasks = task_names() if args.tasks == "all" else parse_tasks(args.tasks, "--tasks")
    config = _config(args)
    done = _load_previous(args.out, config) if args.resume else {}
    if not args.resume and args.out.exists():
        raise SystemExit(f"{args.out} exists: pass --resume to continue it, or remove it")
    started = {"commit": RUN_COMMIT, "load_average_start": os.getloadavg(),
               "machine": {"cpu_count": os.cpu_count(), "processor": platform.processor() or platform.machine(),
                           "python": platform.python_version()}}
    todo = [t for t in tasks if t not in done]
    from tqdm import tqdm

    bar = tqdm(total=len(todo), desc="blind baselines", unit="task")
    seeds = list(range(args.seeds))
    if args.workers <= 1:
        for task in todo:
            done[task] = evaluate_task(task, seeds, args.demos, args.episode_length)
            _write(args.out, config, done, started)
            bar.update()
    else:
        with ProcessPoolExecutor(args.workers, mp_context=multiprocessing.get_context("spawn")) as pool:
            futures = {pool.submit(evaluate_task, t, seeds, args.demos, args.episode_length): t for t in todo}
            for future in as_completed(futures):
                done[futures[future]] = future.result()
                _write(args.out, config, done, started)
                bar.update()
                bar.set_postfix(task=futures[future])
    bar.close()
    result = json.loads(args.out.read_text())
    if result["complete"]:
        suite = select_suite(result)
        suite_path = args.out.with_name("suite.json")
        write_json_atomic(suite_path, asdict(suite))
        print(f"suite ({len(suite.tasks)} tasks): {', '.join(suite.tasks)} -> {suite_path}")


if __name__ == "__main__":
    main()
