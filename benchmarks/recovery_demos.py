"""DAgger's data for VideoGlue's low level: the expert's recoveries from the states the low level itself reaches.

`oracle_subgoals.py` shows the low level following the expert while it is on the demos' path and drifting off it
for good once it leaves (its action agreement with the expert falls from cosine +0.85 to -0.13 in failed episodes):
the compounding error of behaviour cloning. DAgger (Ross et al., 2011) answers it with labels at the learner's own
states. Here, for each task, env seed and hand-over step h: reset(seed), the low level acts h steps towards oracle
subgoals exactly as in `oracle_subgoals.py`, then the scripted expert takes over from that state and its episode is
recorded (`expert_rollouts.record_from`: frames, the expert's actions) until the task is solved (plus
`STEPS_AFTER_SUCCESS`) or the env's episode length runs out. An episode is kept only when the expert solves the task
after a hand-over the low level had not solved yet. The dataset has the demos' features (`demo_features`), one
episode per (task, seed, h); merge it with the demos (`lerobot-edit-dataset --operation.type merge`) and train the
low level on both (DAgger's aggregation).

Env seeds must be the demos' (from `DEMO_SEED`, disjoint from the evaluation seeds 0..EVAL_SEEDS - 1).

    PYTHONPATH=. python benchmarks/recovery_demos.py --model outputs/bench/<variant>/regression \
        --tasks <the suite's 6> --seeds 10 --handoffs 20,40,60,80 --root outputs/bench/recovery/demos_raw
"""

import argparse
import json
import os
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from tqdm import tqdm

from benchmarks.common import write_result
from benchmarks.oracle_subgoals import SUBGOAL_INTERVAL, low_level_action, oracle_goal
from benchmarks.suite.protocol import DEMO_SEED, EVAL_SEEDS
from benchmarks.videoglue_runs import CAMERA, set_run_environment
from dataset_tools.metaworld_demos import STEPS_AFTER_SUCCESS, demo_features
from lerobot_videoglue.envs.metaworld_tasks import parse_crop, parse_tasks


def hand_over(policy: Any, env: Any, seed: int, text: str, steps: int) -> tuple[dict[str, Any], bool]:
    """reset(seed), then the low level acts `steps` steps towards oracle subgoals; the last observation and whether
    the task was already solved."""
    obs, _ = env.reset(seed=seed)
    policy.reset()
    goal = None
    for step in range(steps):
        if step % SUBGOAL_INTERVAL == 0:
            goal = oracle_goal(env)
        obs, _, _, _, info = env.step(low_level_action(policy, obs, goal, text))
        if info["is_success"]:
            return obs, True
    return obs, False


def recovery_episodes(policy: Any, env: Any, seed: int, text: str, handoffs: Sequence[int]) -> dict[int, Any]:
    """Per hand-over step h: the expert's recorded frames from where the low level was after h steps, or the
    reason none is kept ("solved by the low level", "expert failed")."""
    from dataset_tools.expert_rollouts import record_from

    out: dict[int, Any] = {}
    for h in handoffs:
        obs, solved = hand_over(policy, env, seed, text, h)
        if solved:
            out[h] = "solved by the low level"
            continue
        frames, recovered = record_from(env, obs, env._max_episode_steps - h, STEPS_AFTER_SUCCESS)
        out[h] = frames if recovered else "expert failed"
    return out


def main(argv: Sequence[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", type=Path, required=True, help="a videoglue_lowlevel checkpoint folder")
    parser.add_argument("--tasks", required=True, help="comma list of Meta-World v3 tasks")
    parser.add_argument("--seeds", type=int, default=10, help="env seeds per task, from --first-seed")
    parser.add_argument("--first-seed", type=int, default=DEMO_SEED)
    parser.add_argument("--handoffs", default="20,40,60,80", help="the low level's steps before the expert takes over")
    parser.add_argument("--image-size", type=int, default=64)
    parser.add_argument("--crop", help="top,left,side: the camera window the low level's demos were recorded with "
                        "(videoglue-metaworld-demos --crop)")
    parser.add_argument("--root", type=Path, required=True, help="the LeRobotDataset to write (must not exist)")
    parser.add_argument("--repo-id", default="local/recovery_demos")
    parser.add_argument("--out", type=Path, help="the run's JSON (default: <root>.json)")
    args = parser.parse_args(argv)
    try:
        tasks = parse_tasks(args.tasks, "--tasks")
        crop = None if args.crop is None else parse_crop(args.crop, "--crop")
    except ValueError as err:
        parser.error(str(err))
    handoffs = sorted({int(h) for h in args.handoffs.split(",")})
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    if min(seeds) < EVAL_SEEDS or min(handoffs) < 1:
        parser.error(f"--first-seed must be >= {EVAL_SEEDS} (the evaluation seeds are 0..{EVAL_SEEDS - 1}) and "
                     f"--handoffs >= 1, got seeds {seeds[0]}.. and hand-overs {handoffs}")
    if not (args.model / "config.json").is_file():
        parser.error(f"--model {args.model}: not a checkpoint folder (no config.json)")
    set_run_environment()
    import lerobot_policy_videoglue  # noqa: F401  (registers the part types)
    from dataset_tools.staging import StagedDataset
    from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
    from lerobot_videoglue.envs.metaworld_tasks import META_WORLD_FPS, task_descriptions
    from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGlueLowLevelPolicy

    load_start, t0 = os.getloadavg(), time.perf_counter()
    policy = VideoGlueLowLevelPolicy.from_pretrained(args.model).eval()
    outcomes: dict[str, dict[str, str]] = {}
    with StagedDataset(args.root, args.repo_id, META_WORLD_FPS, demo_features([CAMERA], args.image_size),
                       robot_type="sawyer") as staged:
        bar = tqdm(total=len(tasks) * len(seeds), desc="recovery demos", unit="seed")
        for task in tasks:
            text = task_descriptions()[task]
            env = MetaWorldRGBDEnv(task, cameras=[CAMERA], image_size=args.image_size, crop=crop)
            try:
                for seed in seeds:
                    for h, episode in recovery_episodes(policy, env, seed, text, handoffs).items():
                        source = f"{task}/seed={seed}/handoff={h}"
                        if isinstance(episode, str):
                            outcomes[source] = episode
                            continue
                        for frame in episode:
                            frame["task"] = text
                        staged.add_episode(source, iter(episode))
                        outcomes[source] = f"kept, {len(episode)} frames"
                    bar.update(1)
            finally:
                env.close()
        bar.close()
    kept = sum(o.startswith("kept") for o in outcomes.values())
    result = {"model": str(args.model), "tasks": tasks, "seeds": seeds, "handoffs": handoffs,
              "image_size": args.image_size, "crop": crop, "camera": CAMERA, "root": str(args.root),
              "episodes_kept": kept,
              "outcomes": outcomes, "total_wall_s": round(time.perf_counter() - t0, 1)}
    print(f"{kept} of {len(outcomes)} hand-overs kept -> {args.root}")
    out = args.out or args.root.with_suffix(".json")
    write_result(out, result, load_start)
    print(json.dumps({"kept": kept, "json": str(out)}))
    return result


if __name__ == "__main__":
    main()
