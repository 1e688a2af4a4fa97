"""One policy on the suite: trained by `lerobot-train` on the suite's demos within the budget, evaluated by
`lerobot-eval` on every suite task, written as `benchmarks/results/suite/runs/<policy>_seed<k>.json` with the
commit, the machine and its load, the budget, the training command, the steps and samples trained, and every
episode (task, env seed, success).

Policies (`POLICIES`): VideoGlue in SuSIE and UniPi mode (the tiny configs), AVDC (the tiny config, on the demos
stripped to video and instruction), LeRobot's `diffusion` and `act` (offline: no pretrained backbone). Variants: `-k1`
acts with one unranked subgoal (`--policy.filter_subgoals=false`, the same trained checkpoint), `-sync` trains the low
level and the classifier with synchronized augmentation, `-reg` trains the low level with the regression head
(`--policy.lowlevel.action_head=regression`), `-goalstate` trains the low level that reads its goal
(`GOAL_READING_LOWLEVEL`: regression head, robot state input, goal-state readout, no crop), `avdc-tuned` acts with the
oracle run's controller (`--policy.tuned_controller=true`, AVDC's checkpoint), `avdc-k4` imagines 4 videos per plan and
follows the one its fit finds most consistent (`--policy.num_videos=4`, AVDC's checkpoint), and `<policy>-window` trains
on demos of the workspace's camera window and acts on it (`protocol.WORKSPACE_CROP`, `--env.crop`); variants stack
(`videoglue-susie-reg-window`). Every policy gets the same budget: CPU time for training on this machine (`--budget
cpu`: lerobot-train's process tree, so other jobs on the machine change it far less than wall time) or the paper-scale
steps (`--budget gpu`); the steps, samples and wall time it reached are recorded beside it. Training and each task's
evaluation are kept under `--work` and reused, so a stopped run continues where it stopped (`--resume` is the default;
`--fresh` starts over): a training stopped mid-way (the sitting ended) resumes from its last checkpoint (every 250
steps) with the CPU time left, counting the seconds that reached it (`videoglue_runs.train`).

    python -m benchmarks.suite.run --policy videoglue-susie --training-seed 0 [--budget cpu|gpu] [--smoke]
"""

import argparse
import json
import os
import platform
import shutil
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from benchmarks.common import RUN_COMMIT
from benchmarks.suite import protocol as p
from benchmarks.videoglue_ablation import CPU_DIFFUSION
from benchmarks.videoglue_runs import REPO, Demos, make_demos, run_script, set_run_environment, train
from lerobot_videoglue.atomic_files import write_json_atomic
from lerobot_videoglue.envs.metaworld_tasks import Crop

RUNS = Path("benchmarks/results/suite/runs")
SAVE_FREQ = 250  # a checkpoint every this many steps: where a stopped training resumes, or stops to match another


@dataclass(frozen=True)
class Budget:
    """What every policy gets: training CPU time (lerobot-train's process tree, so other load on the machine does
    not change it; None: run `steps` to the end), the schedule's steps, batch size, device, eval episodes per task
    and envs stepped together."""

    name: str
    train_cpu_seconds: float | None
    steps: int
    batch_size: int
    device: str
    eval_episodes: int
    eval_batch: int


BUDGETS = {
    "cpu": Budget("cpu", train_cpu_seconds=40 * 60, steps=10_000, batch_size=16, device="cpu", eval_episodes=10,
                  eval_batch=5),
    "gpu": Budget("gpu", train_cpu_seconds=None, steps=100_000, batch_size=32, device="cuda", eval_episodes=25,
                  eval_batch=25),
    "smoke": Budget("smoke", train_cpu_seconds=None, steps=2, batch_size=4, device="cpu", eval_episodes=1,
                    eval_batch=1),
}


@dataclass(frozen=True)
class PolicySpec:
    """How a suite policy trains (`train_options`, on the `dataset` kind: "actions" or "video") and the options
    its evaluation adds."""

    train_options: tuple[str, ...]
    dataset: str = "actions"
    eval_options: tuple[str, ...] = ()
    crop: Crop | None = None  # the camera window of demos and evaluation (None: whole frame)


def _config(name: str) -> str:
    return f"--config_path={REPO / 'configs' / 'policy' / f'{name}.json'}"


OFFLINE_LEROBOT = ("--policy.push_to_hub=false",)
POLICIES: dict[str, PolicySpec] = {
    "videoglue-susie": PolicySpec((_config("videoglue_susie_tiny"),)),
    "videoglue-unipi": PolicySpec((_config("videoglue_unipi_tiny"),)),
    "avdc": PolicySpec((_config("avdc_tiny"),), dataset="video"),
    "diffusion": PolicySpec(("--policy.type=diffusion", *CPU_DIFFUSION, *OFFLINE_LEROBOT)),
    "act": PolicySpec(("--policy.type=act", "--policy.pretrained_backbone_weights=null", *OFFLINE_LEROBOT)),
}
@dataclass(frozen=True)
class Variant:
    """A policy variant `<base>-<suffix>`: the bases it applies to, and the options it adds to training (a training
    of its own) or only to evaluation (it acts differently with the base's checkpoint)."""

    bases: tuple[str, ...]
    train_options: tuple[str, ...] = ()
    eval_options: tuple[str, ...] = ()
    crop: Crop | None = None  # trained and evaluated on this camera window


VIDEOGLUE = ("videoglue-susie", "videoglue-unipi")
# The low level that reads its goal (docs/benchmarks.md, "Does the low level read its goal?"): the regression head
# with the robot state as input, a readout of the goal's state displacement, and no random crop.
GOAL_READING_LOWLEVEL = ("--policy.lowlevel.action_head=regression", "--policy.lowlevel.state_input=true",
                         "--policy.lowlevel.goal_state_weight=1.0", "--policy.lowlevel.augment.crop_scale=[1.0,1.0]")
VARIANTS: dict[str, Variant] = {
    "k1": Variant(VIDEOGLUE, eval_options=("--policy.filter_subgoals=false",)),
    "sync": Variant(VIDEOGLUE, ("--policy.lowlevel.desync_aug=false", "--policy.classifier.desync_aug=false")),
    "reg": Variant(VIDEOGLUE, ("--policy.lowlevel.action_head=regression",)),  # the low level's MSE head
    "goalstate": Variant(VIDEOGLUE, GOAL_READING_LOWLEVEL),  # the oracle runs' best low level
    "tuned": Variant(("avdc",), eval_options=("--policy.tuned_controller=true",)),  # the oracle's controller
    "k4": Variant(("avdc",), eval_options=("--policy.num_videos=4",)),  # 4 imagined videos, the most consistent
    "window": Variant(tuple(POLICIES), crop=p.WORKSPACE_CROP),  # demos and evaluation on the workspace's window
}


def resolve(policy: str) -> tuple[PolicySpec, str]:
    """The spec of `policy` (a base name, `<base>-<variant>`, or variants stacked: `<base>-reg-window`) and the name
    of the training it shares."""
    if policy in POLICIES:
        return POLICIES[policy], policy
    base, _, suffix = policy.rpartition("-")
    variant = VARIANTS.get(suffix)
    root = next((name for name in POLICIES if base == name or base.startswith(f"{name}-")), None)
    if variant is None or root not in variant.bases:
        names = [f"{b}-{s}" for s, v in VARIANTS.items() for b in v.bases]
        raise SystemExit(f"--policy {policy!r}: one of {sorted(POLICIES)} or {', '.join(names)} (variants stack: "
                         "<base>-reg-window)")
    spec, trained = resolve(base)
    if variant.train_options or variant.crop:  # a variant that trains has its own checkpoint; the others act with
        trained = policy                       # the base's
    return PolicySpec((*spec.train_options, *variant.train_options), spec.dataset,
                      (*spec.eval_options, *variant.eval_options), variant.crop or spec.crop), trained


def suite_tasks(smoke: bool) -> list[str]:
    if smoke:
        return ["reach-v3"]
    path = RUNS.parent / "suite.json"
    if not path.is_file():
        raise SystemExit(f"{path} is missing: run python -m benchmarks.suite.blind first (it chooses the suite)")
    return json.loads(path.read_text())["tasks"]


def demos_for(work: Path, tasks: list[str], kind: str, smoke: bool,
              crop: Crop | None = None) -> Demos:
    """The suite's demos (camera, state, action) or, for `kind` "video", the same without `action`; with `crop`,
    of that camera window (in their own folders)."""
    window = "_window" if crop else ""
    demos = make_demos(work / f"demos{window}", tasks, 2 if smoke else p.DEMOS_PER_TASK, p.IMAGE_SIZE,
                       in_process=smoke, crop=crop)
    if kind == "actions":
        return demos
    root = work / f"demos{window}_video"
    if not root.exists():
        run_script("lerobot-edit-dataset", ["--repo_id", demos.repo_id, "--root", str(demos.root),
                   "--new_repo_id", f"{demos.repo_id}_video", "--new_root", str(root), "--operation.type",
                   "remove_feature", "--operation.feature_names", "['action']"], work / "edit_video.log", smoke)
    return Demos(root, f"{demos.repo_id}_video", demos.tasks, demos.episodes, demos.image_size)


def evaluate_task(model: Path, task: str, budget: Budget, spec: PolicySpec, out: Path,
                  smoke: bool) -> list[dict[str, Any]]:
    """`lerobot-eval` of one task on env seeds 0 .. eval_episodes - 1 (reused when already done): its episodes."""
    info_path = out / "eval_info.json"
    if not info_path.exists():
        shutil.rmtree(out, ignore_errors=True)
        out.parent.mkdir(parents=True, exist_ok=True)
        episodes = budget.eval_episodes
        run_script("lerobot-eval", [f"--policy.path={model}", f"--policy.device={budget.device}",
                   "--env.type=metaworld_rgbd", f"--env.camera={p.CAMERA}", f"--env.image_size={p.IMAGE_SIZE}",
                   f"--env.task={task}", f"--env.episode_length={30 if smoke else p.EPISODE_LENGTH}",
                   f"--eval.n_episodes={episodes}", f"--eval.batch_size={min(budget.eval_batch, episodes)}",
                   f"--eval.use_async_envs={'false' if smoke else 'true'}", "--seed=0", f"--output_dir={out}",
                   *([f"--env.crop={list(spec.crop)}"] if spec.crop else []), *spec.eval_options],
                   out.with_name(f"{out.name}.log"), smoke)
    info = json.loads(info_path.read_text())
    return [{"task": task, "seed": int(e["seed"]), "success": bool(e["success"])}
            for group in info["per_task"] for e in _episodes(group)]


def matched_steps(policy: str, training_seed: int) -> int:
    """The steps that `policy`'s committed run of `training_seed` trained (`RUNS`), a multiple of SAVE_FREQ."""
    path = RUNS / f"{policy}_seed{training_seed}.json"
    if not path.exists():
        raise SystemExit(f"--match-steps {policy}: no committed run {path}")
    steps = json.loads(path.read_text())["training"]["steps"]
    if steps % SAVE_FREQ:
        raise SystemExit(f"--match-steps {policy}: {path} trained {steps} steps, not a multiple of {SAVE_FREQ}")
    return steps


def _episodes(group: dict[str, Any]) -> list[dict[str, Any]]:
    """(seed, success) of one task group of eval_info.json: LeRobot seeds episode i with start seed + i."""
    successes = group["metrics"]["successes"]
    return [{"seed": i, "success": s} for i, s in enumerate(successes)]


def main(argv: list[str] | None = None) -> Path:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--policy", required=True, help=f"{', '.join(POLICIES)}, or a variant: {', '.join(VARIANTS)}")
    parser.add_argument("--training-seed", type=int, required=True)
    parser.add_argument("--budget", choices=("cpu", "gpu"), default="cpu")
    parser.add_argument("--smoke", action="store_true", help="one task, 2 demos, 2 steps, 1 short episode (CI)")
    parser.add_argument("--fresh", action="store_true", help="remove this run's work folder first")
    parser.add_argument("--match-steps", metavar="POLICY",
                        help="also stop at the steps that POLICY's committed run of this training seed reached (a "
                             "variant compared with its base at the same steps, on the same schedule)")
    parser.add_argument("--work", type=Path, default=Path("outputs/suite"))
    parser.add_argument("--out", type=Path, help=f"result JSON (default: {RUNS}/<policy>_seed<k>.json)")
    args = parser.parse_args(argv)
    set_run_environment()
    spec, trained_as = resolve(args.policy)
    budget = BUDGETS["smoke" if args.smoke else args.budget]
    tasks = suite_tasks(args.smoke)
    run_dir = args.work / budget.name / f"{trained_as}_seed{args.training_seed}"
    if args.fresh:
        shutil.rmtree(run_dir, ignore_errors=True)
    load_start, start = os.getloadavg(), time.perf_counter()
    stop_at_step = None if args.match_steps is None else matched_steps(args.match_steps, args.training_seed)
    demos = demos_for(args.work / budget.name, tasks, spec.dataset, args.smoke, spec.crop)
    trained = train(demos, run_dir / "train", spec.train_options, budget.steps, budget.batch_size,
                    args.training_seed, num_workers=0 if args.smoke else 1, device=budget.device,
                    max_cpu_seconds=budget.train_cpu_seconds, save_freq=None if args.smoke else SAVE_FREQ,
                    in_process=args.smoke, stop_at_step=stop_at_step)
    eval_dir = args.work / budget.name / f"{args.policy}_seed{args.training_seed}" / "eval"
    eval_start = time.perf_counter()
    episodes = [e for task in tasks
                for e in evaluate_task(trained.model, task, budget, spec, eval_dir / task, args.smoke)]
    result = {
        "policy": args.policy, "training_seed": args.training_seed, "budget": asdict(budget), "commit": RUN_COMMIT,
        "machine": {"cpu_count": os.cpu_count(), "processor": platform.processor() or platform.machine()},
        "load_average_start": load_start, "load_average_end": os.getloadavg(),
        "config": {"train_options": list(spec.train_options), "eval_options": list(spec.eval_options),
                   "dataset": spec.dataset, "demos_per_task": demos.episodes, "image_size": demos.image_size,
                   "crop": list(spec.crop) if spec.crop else None,
                   "episode_length": 30 if args.smoke else p.EPISODE_LENGTH},
        "training": {"steps": trained.steps, "samples": trained.steps * budget.batch_size,
                     "wall_s": round(trained.wall_s, 1), "reused": trained.reused,
                     **({"steps_of": args.match_steps, "stop_at_step": stop_at_step} if stop_at_step else {})},
        "eval_wall_s": round(time.perf_counter() - eval_start, 1), "total_wall_s": round(time.perf_counter() - start),
        "tasks": tasks, "episodes": episodes,
    }
    out = args.out or RUNS / f"{args.policy}_seed{args.training_seed}.json"
    write_json_atomic(out, result)
    rate = sum(e["success"] for e in episodes) / max(1, len(episodes))
    print(f"{args.policy} seed {args.training_seed}: {rate:.0%} of {len(episodes)} episodes -> {out}")
    return out


if __name__ == "__main__":
    main()
