"""The low level on its own, driven by oracle subgoals: how well does VideoGlue's goal-conditioned diffusion policy
reach a true future frame, trained with de-synchronized vs synchronized augmentation? This separates the low
level's quality from the generator's.

1. `videoglue-metaworld-demos` on >= 5 tasks (corner2, env seeds 100..), depth and masks removed.
2. `lerobot-train --policy.type=videoglue_lowlevel` twice with the tiny config's low level
   (`--policy.lowlevel.desync_aug=true|false`), same data, steps and seed.
3. Held-out env seeds 0..N-1 per task (`--first-seed 1000` for dev seeds, to look at failures without the
   evaluation seeds): every SUBGOAL_INTERVAL = 20 steps (VideoGlue's decision interval in
   'susie') the subgoal is the true frame HORIZON = 20 steps ahead, rendered by Meta-World's scripted expert
   rolled forward from the same simulator state and put back
   (`lerobot_videoglue.envs.metaworld_oracle.expert_video`; the expert's last frame when it finishes sooner). The
   low level gets it as `observation.subgoal` and acts (chunks, temporal ensembling, EMA weights) until the task is
   solved or `--max-steps` pass. Each episode also records how well the low level's hand motion agrees with the
   expert's action in the same state, along the low level's own rollout (`action_agreement`): where it fails,
   this tells a wrong direction (cosine near or below 0) from a timid one (norm ratio well below 1).

    PYTHONPATH=. nice -n 10 python benchmarks/oracle_subgoals.py [--steps 2000] [--episodes 6] [--seeds 5]
        [--max-steps 300] [--tasks door-open-v3,...] [--work outputs/bench/oracle_subgoals] [--smoke]
        [--models regression=outputs/bench/lowlevel_fit/regression,...]

`--pictures DIR` saves one picture per episode, `DIR/<variant>/<task>_seed<k>_<success|failure>.png`: the frame
at each subgoal decision (and the last one) above the subgoal given there, to see where the hand stops following.

`--models` drives low levels trained elsewhere (`videoglue_lowlevel` checkpoints, e.g. `lowlevel_fit.py`'s)
instead of steps 1-2. The JSON's top-level `episodes` ({task, seed, success} of the first variant: the
de-synchronized low level, the paper's, or the first of `--models`) is the interface other checks read; each
variant's episodes, with the steps used, are under `variants`.
"""

import argparse
import json
import os
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
from tqdm import tqdm

from benchmarks.common import print_table
from benchmarks.videoglue_runs import (
    CAMERA,
    Trained,
    add_part_benchmark_arguments,
    benchmark_tasks,
    finish,
    make_demos,
    set_run_environment,
    spread,
    to_images,
    train_desync_variants,
)
from lerobot_videoglue.envs.metaworld_tasks import Crop, parse_crop

HORIZON = 20  # the oracle subgoal's steps ahead (SuSIE / VideoGlue subgoal_horizon)
SUBGOAL_INTERVAL = 20  # env steps between subgoals (VideoGlue's default in 'susie')
MIN_EXPERT_MOTION = 0.05  # expert xyz actions shorter than this are near their target: no direction to agree with


def action_agreement(executed: np.ndarray, expert: np.ndarray) -> dict[str, float | None]:
    """The median over steps of the cosine between the executed and the expert's xyz action (N, >= 3) and of their
    norm ratio (executed / expert), over the steps where the expert moves (|xyz| >= MIN_EXPERT_MOTION); None for
    both when it never does."""
    a, e = np.asarray(executed, np.float64)[:, :3], np.asarray(expert, np.float64)[:, :3]
    moving = np.linalg.norm(e, axis=1) >= MIN_EXPERT_MOTION
    if not moving.any():
        return {"action_cosine": None, "action_norm_ratio": None}
    a, e = a[moving], e[moving]
    norm_a, norm_e = np.linalg.norm(a, axis=1), np.linalg.norm(e, axis=1)
    cosine = (a * e).sum(1) / np.maximum(norm_a * norm_e, 1e-12)
    return {"action_cosine": round(float(np.median(cosine)), 3),
            "action_norm_ratio": round(float(np.median(norm_a / norm_e)), 3)}


def oracle_goal(env: Any) -> torch.Tensor:
    """(1, 3, H, W) in [0, 1]: the expert's frame HORIZON steps ahead of the env's state (its last frame when it
    finishes sooner), the state put back."""
    from lerobot_videoglue.envs.metaworld_oracle import expert_video

    video = expert_video(env, lambda length: [min(HORIZON, length - 1)], camera=CAMERA)
    return to_images(video.views["rgb"])


def low_level_action(policy: Any, obs: dict[str, Any], goal: torch.Tensor, text: str) -> np.ndarray:
    """The low level's next (A,) action from the env observation `obs` towards `goal` (chunks, temporal
    ensembling and EMA weights, as it acts in a policy)."""
    from lerobot.utils.constants import OBS_STATE

    from lerobot_videoglue.keys import SUBGOAL_KEY

    batch = {policy.config.image_key: to_images(obs["pixels"][CAMERA][None]), SUBGOAL_KEY: goal, "task": [text],
             OBS_STATE: torch.from_numpy(obs["agent_pos"][None])}
    with torch.no_grad():
        return policy.select_action(batch)[0].cpu().numpy()


def episode_picture(decisions: Sequence[tuple[np.ndarray, torch.Tensor]], last: np.ndarray) -> np.ndarray:
    """(H', W', 3) uint8: the frames (H, W, 3) uint8 at the subgoal decisions, then the last frame, in the top row;
    below each decision's frame the subgoal (1, 3, H, W) in [0, 1] given there."""
    from lerobot_videoglue.viz import image_grid

    frames = [frame for frame, _ in decisions] + [last]
    goals = [goal[0].numpy() for _, goal in decisions]
    return image_grid([frames, goals], row_labels=["frame", "subgoal"])


def oracle_episode(policy: Any, env: Any, seed: int, text: str, max_steps: int,
                   picture: Path | None = None) -> dict[str, Any]:
    """One episode of the low level towards oracle subgoals from `reset(seed)`; success, the steps used and the
    action agreement with the expert. With `picture`, the episode's `episode_picture` is saved there, its name
    ending in `_success.png` or `_failure.png`."""
    from lerobot_videoglue.envs.metaworld_experts import expert_action
    from lerobot_videoglue.viz import save_image

    obs, _ = env.reset(seed=seed)
    policy.reset()
    goal = None
    executed, expert, decisions = [], [], []
    for step in range(max_steps):
        if step % SUBGOAL_INTERVAL == 0:
            goal = oracle_goal(env)
            decisions.append((obs["pixels"][CAMERA].copy(), goal))
        action = low_level_action(policy, obs, goal, text)
        expert.append(expert_action(env.task, env.raw_observation))
        executed.append(action)
        obs, _, _, _, info = env.step(action)
        if info["is_success"]:
            break
    success = bool(info["is_success"])
    if picture is not None:
        save_image(picture.with_name(f"{picture.name}_{'success' if success else 'failure'}.png"),
                   episode_picture(decisions, obs["pixels"][CAMERA]))
    return {"seed": seed, "success": success, "steps": step + 1, **action_agreement(np.stack(executed),
                                                                                    np.stack(expert))}


def evaluate(model: Path, tasks: Sequence[str], seeds: Sequence[int], image_size: int, max_steps: int,
             label: str, pictures: Path | None = None,
             crop: Crop | None = None) -> dict[str, list[dict[str, Any]]]:
    """Per task, the oracle episodes of the low-level checkpoint on env seeds `seeds`, the camera's `crop` window
    (`MetaWorldRGBDEnv`'s) at `image_size` (with `pictures`, each episode's picture under `pictures / label`)."""
    import lerobot_policy_videoglue  # noqa: F401  (registers the part types)
    from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
    from lerobot_videoglue.envs.metaworld_tasks import task_descriptions
    from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGlueLowLevelPolicy

    policy = VideoGlueLowLevelPolicy.from_pretrained(model).eval()
    episodes: dict[str, list[dict[str, Any]]] = {}
    bar = tqdm(total=len(tasks) * len(seeds), desc=f"oracle {label}", unit="ep")
    for task in tasks:
        env = MetaWorldRGBDEnv(task, cameras=[CAMERA], image_size=image_size, crop=crop)
        try:
            episodes[task] = []
            for seed in seeds:
                picture = None if pictures is None else pictures / label / f"{task}_seed{seed}"
                episodes[task].append(oracle_episode(policy, env, seed, task_descriptions()[task], max_steps,
                                                     picture))
                bar.update(1)
        finally:
            env.close()
    bar.close()
    return episodes


def given_models(spec: str) -> list[tuple[str, Trained]]:
    """`name=path,...` -> (name, Trained) of low-level checkpoints trained elsewhere; their training steps are the
    ones their config recorded (`training_metrics.lowlevel_steps`)."""
    models = []
    for item in spec.split(","):
        name, sep, path = item.partition("=")
        config = Path(path) / "config.json"
        if not sep or not config.is_file():
            raise SystemExit(f"--models {item!r}: expected name=<a videoglue_lowlevel checkpoint folder (config.json)>")
        steps = json.loads(config.read_text()).get("training_metrics", {}).get("lowlevel_steps", 0)
        models.append((name, Trained(Path(path).resolve(), int(steps), 0.0, True)))
    return models


def main(argv: Sequence[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_part_benchmark_arguments(parser, "oracle_subgoals", "low-level", min_tasks=5)
    parser.add_argument("--seeds", type=int, default=5, help="env seeds per task (first-seed..first-seed+N-1)")
    parser.add_argument("--first-seed", type=int, default=0, help="the first env seed (evaluation: 0; dev: >= 1000)")
    parser.add_argument("--max-steps", type=int, default=300, help="env steps per episode (Meta-World: 500)")
    parser.add_argument("--models", help="name=checkpoint,...: evaluate these low levels instead of training")
    parser.add_argument("--crop", help="top,left,side: the camera window the low levels' demos were recorded with "
                        "(videoglue-metaworld-demos --crop; default: the whole frame)")
    parser.add_argument("--pictures", type=Path, help="save each episode's frames and subgoals under this folder")
    parser.add_argument("--smoke", action="store_true", help="2 tasks, 1 demo and 1 seed each, 2 training steps, "
                        "25 env steps, LeRobot's scripts run in this process")
    args = parser.parse_args(argv)
    tasks = benchmark_tasks(parser, args)
    try:
        crop = None if args.crop is None else parse_crop(args.crop, "--crop")
    except ValueError as err:
        parser.error(str(err))
    if args.smoke:
        args.episodes, args.seeds, args.steps, args.batch_size, args.max_steps = 1, 1, 2, 4, 25
    set_run_environment()
    load_start, t0 = os.getloadavg(), time.perf_counter()
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    results: dict[str, Any] = {}
    for name, trained in given_models(args.models) if args.models else train_desync_variants(
            make_demos(args.demos or args.work, tasks, args.episodes, args.image_size, args.smoke), args,
            "videoglue_lowlevel"):
        start = time.perf_counter()
        episodes = evaluate(trained.model, tasks, seeds, args.image_size, args.max_steps, name, args.pictures, crop)
        per_task = {task: 100.0 * float(np.mean([e["success"] for e in eps])) for task, eps in episodes.items()}
        results[name] = {"success_per_task": per_task, "success_mean": float(np.mean(list(per_task.values()))),
                         "success_over_tasks": spread(list(per_task.values())), "episodes": episodes,
                         "train_steps": trained.steps, "train_wall_s": round(trained.wall_s, 1),
                         "train_reused": trained.reused,
                         "eval_wall_s": round(time.perf_counter() - start, 1)}
    rows = [{"task": task, **{name: f"{results[name]['success_per_task'][task]:.0f}%" for name in results}}
            for task in tasks]
    rows.append({"task": "mean", **{name: f"{results[name]['success_mean']:.1f}%" for name in results}})
    print_table(f"low level towards oracle subgoals ({HORIZON} steps ahead, new one every {SUBGOAL_INTERVAL} steps): "
                f"success over {args.seeds} env seeds per task, at most {args.max_steps} steps",
                [("task", "task", 18), *((name, name, max(11, len(name) + 2)) for name in results)], rows)
    # The interface a check outside the tests reads (issue 20): the first variant's episodes (the paper's
    # de-synchronized augmentation, or the first of --models), flat; every variant's stay under "variants".
    first = next(iter(results))
    flat = [{"task": task, "seed": e["seed"], "success": e["success"]}
            for task, eps in results[first]["episodes"].items() for e in eps]
    # this run's training settings; with --models the checkpoints were trained elsewhere (their steps: variants)
    training = {"train_episodes_per_task": args.episodes, "steps": args.steps, "batch_size": args.batch_size,
                "seed": args.seed}
    if args.models:
        training = dict.fromkeys(training)
    result = {"smoke": args.smoke, "models": args.models,
              "episodes": flat, "tasks": tasks, "camera": CAMERA, "image_size": args.image_size, "crop": crop,
              "eval_seeds": seeds, "max_steps": args.max_steps, "horizon": HORIZON,
              "subgoal_interval": SUBGOAL_INTERVAL, **training, "variants": results}
    return finish(args.out, result, load_start, t0)


if __name__ == "__main__":
    main()
