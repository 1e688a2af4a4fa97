"""The whole AVDC method at CPU scale with generated video, through LeRobot's own scripts.

1. `videoglue-metaworld-demos`: scripted demos of button-press-v3 and door-open-v3 (corner2, 64 x 64), from env
   seeds 100 on (the evaluation's seeds are unseen).
2. `lerobot-edit-dataset remove_feature`: actions, depth, masks, camera matrices, state, rewards dropped: what is
   left is an actionless video dataset (camera video and instruction).
3. `lerobot-train --config_path=configs/policy/avdc_tiny.json` for `--minutes` of wall time (stopped then; the last
   checkpoint, saved every `--save-freq` steps, is used).
4. `lerobot-eval --env.type=metaworld_rgbd --env.image_size=64` on `--seeds` seeds (0..N-1) per task, every plan's
   timings and pictures saved (`--policy.save_decisions`).
5. beside it, `benchmarks/avdc_oracle.py` on the same tasks, camera, seeds and image size: the same pipeline driven
   by the true future frames (the ceiling for any video model), with the same flow settings, grasp/push table and
   controller (`ControllerThresholds.tuned()`).

Prints the success table and the mean seconds per plan, writes benchmarks/results/avdc_tiny_e2e.json (or
avdc_tiny_e2e_<variant>.json) and the first plan's pictures (.._plan.png / .gif) beside it.

    PYTHONPATH=. nice -n 10 python benchmarks/avdc_tiny_e2e.py --minutes 30 [--episodes 10] [--seeds 25]
        [--work outputs/avdc_e2e] [--variant full|no_replan|flow] [--model CHECKPOINT] [--skip-oracle]

`--variant no_replan` evaluates with `--policy.replan=false`, `flow` trains AVDC (Flow) (`--policy.variant=flow`);
`--model` evaluates an existing checkpoint instead of training one (e.g. the full run's for no_replan).
"""

import argparse
import json
import os
import shutil
import statistics
import sys
import time
from pathlib import Path
from typing import Any

from benchmarks.common import REPO, run, write_result
from lerobot_videoglue.correspondence.flow import AVDC_FLOW_OPTIONS
from lerobot_videoglue.envs.metaworld_tasks import DEFAULT_CAMERA, use_default_mujoco_gl

BIN = Path(sys.executable).parent
TASKS = ("button-press-v3", "door-open-v3")
CAMERA = DEFAULT_CAMERA
SIZE = 64
DEMO_SEED = 100  # demos from env seeds 100, 101, ...: the evaluation's seeds 0..24 are unseen initial states
# What each variant changes: (lerobot-train options, lerobot-eval options).
VARIANTS: dict[str, tuple[list[str], list[str]]] = {
    "full": ([], []),
    "no_replan": ([], ["--policy.replan=false"]),
    "flow": (["--policy.variant=flow"], []),
}
DROPPED = ["action", "next.reward", "next.success", "observation.state", f"observation.depth.{CAMERA}",
           f"observation.object_mask.{CAMERA}", f"observation.camera_matrix.{CAMERA}"]


def make_dataset(work: Path, episodes: int) -> Path:
    """Demos, then the actionless video dataset (steps 1 and 2)."""
    demos, videos = work / "demos", work / "videos"
    if not demos.exists():
        run([str(BIN / "videoglue-metaworld-demos"), "--tasks", ",".join(TASKS), "--episodes", str(episodes),
             "--cameras", CAMERA, "--size", str(SIZE), "--seed", str(DEMO_SEED), "--root", str(demos),
             "--repo-id", "local/avdc_e2e"],
            work / "demos.log")
    if not videos.exists():
        run([str(BIN / "lerobot-edit-dataset"), "--repo_id", "local/avdc_e2e", "--root", str(demos),
             "--new_repo_id", "local/avdc_e2e_videos", "--new_root", str(videos), "--operation.type", "remove_feature",
             "--operation.feature_names", json.dumps(DROPPED).replace('"', "'")], work / "edit.log")
    return videos


def train(work: Path, videos: Path, minutes: float, save_freq: int, variant: str) -> dict[str, Any]:
    """lerobot-train for `minutes`, then stopped (step 3). Returns the steps of the last checkpoint and the time."""
    out = work / f"train_{variant}"
    shutil.rmtree(out, ignore_errors=True)
    cmd = [str(BIN / "lerobot-train"), f"--config_path={REPO / 'configs/policy/avdc_tiny.json'}",
           "--dataset.repo_id=local/avdc_e2e_videos", f"--dataset.root={videos}", f"--output_dir={out}",
           "--steps=1000000", f"--save_freq={save_freq}", "--log_freq=25", *VARIANTS[variant][0]]
    start = time.perf_counter()
    run(cmd, work / f"train_{variant}.log", timeout_s=minutes * 60)
    seconds = time.perf_counter() - start
    checkpoint = out / "checkpoints" / "last"
    if not (checkpoint / "pretrained_model" / "model.safetensors").exists():
        raise RuntimeError(f"no checkpoint after {minutes} minutes; see {work / f'train_{variant}.log'}")
    step = json.loads((checkpoint / "training_state" / "training_step.json").read_text())["step"]
    return {"steps": step, "wall_s": seconds, "model": (checkpoint / "pretrained_model").resolve()}


def evaluate(work: Path, model: Path, seeds: int, batch: int, variant: str) -> dict[str, Any]:
    """lerobot-eval of the checkpoint on every task (step 4); success per task and the plans' timings."""
    out, plans = work / f"eval_{variant}", work / f"plans_{variant}"
    shutil.rmtree(out, ignore_errors=True)
    shutil.rmtree(plans, ignore_errors=True)
    run([str(BIN / "lerobot-eval"), f"--policy.path={model}", "--env.type=metaworld_rgbd", f"--env.image_size={SIZE}",
         f"--env.camera={CAMERA}", f"--env.task={','.join(TASKS)}", f"--eval.n_episodes={seeds}",
         f"--eval.batch_size={batch}", "--seed=0", f"--output_dir={out}", f"--policy.save_decisions={plans}",
         f"--policy.flow_options={json.dumps(AVDC_FLOW_OPTIONS)}",  # the oracle's flow, whatever the checkpoint says
         "--policy.grasp_mode=table", "--policy.tuned_controller=true",
         *VARIANTS[variant][1]], work / f"eval_{variant}.log")
    info = json.loads((out / "eval_info.json").read_text())
    success = {e["task_group"]: 100.0 * statistics.mean(e["metrics"]["successes"]) for e in info["per_task"]}
    records = [json.loads(line) for line in (plans / "plans.jsonl").read_text().splitlines()]
    made = [r for r in records if "failed" not in r]
    timing = {k: statistics.mean(r[k] for r in made) for k in ("sample_s", "flow_s", "tracking_s", "fit_s",
                                                               "plan_total_s")} if made else {}
    return {"success": success, "plans": len(records), "failed_plans": len(records) - len(made),
            "mean_plan_timing_s": timing, "pictures": sorted(plans.glob("plan_0001_*"))}


def oracle(work: Path, seeds: int) -> dict[str, Any]:
    """The same pipeline on true future frames (step 5)."""
    out = work / "oracle.json"
    run([sys.executable, str(REPO / "benchmarks" / "avdc_oracle.py"), "--tasks", ",".join(TASKS), "--cameras", CAMERA,
         "--seeds", str(seeds), "--image-size", str(SIZE), "--json", str(out)], work / "oracle.log")
    return json.loads(out.read_text())["summary"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--minutes", type=float, help="training wall time (required unless --model; with --model, "
                        "the minutes that checkpoint trained, for the record)")
    parser.add_argument("--variant", choices=sorted(VARIANTS), default="full")
    parser.add_argument("--model", type=Path, help="evaluate this checkpoint instead of training one")
    parser.add_argument("--episodes", type=int, default=10, help="demos per task")
    parser.add_argument("--seeds", type=int, default=25, help="evaluation seeds per task (0..N-1)")
    parser.add_argument("--eval-batch", type=int, default=5, help="envs stepped together in lerobot-eval")
    parser.add_argument("--save-freq", type=int, default=50)
    parser.add_argument("--skip-oracle", action="store_true")
    parser.add_argument("--work", type=Path, default=Path("outputs/avdc_e2e"))
    parser.add_argument("--out", type=Path, help="default: benchmarks/results/avdc_tiny_e2e[_<variant>].json")
    args = parser.parse_args()
    if args.model is None and args.minutes is None:
        parser.error("give --minutes (train) or --model (evaluate a checkpoint)")
    suffix = "" if args.variant == "full" else f"_{args.variant}"
    args.out = args.out or Path(f"benchmarks/results/avdc_tiny_e2e{suffix}.json")
    use_default_mujoco_gl()
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    os.environ.setdefault("SVT_LOG", "1")
    # One thread per process: on a shared 2-core machine two OpenMP threads spin-wait and run ~10x slower.
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    args.work.mkdir(parents=True, exist_ok=True)
    load_start, t0 = os.getloadavg(), time.perf_counter()
    videos = make_dataset(args.work, args.episodes)
    if args.model is None:
        trained = train(args.work, videos, args.minutes, args.save_freq, args.variant)
    else:
        step = json.loads((args.model.parent / "training_state" / "training_step.json").read_text())["step"]
        trained = {"steps": step, "wall_s": 60.0 * (args.minutes or 0.0), "model": args.model.resolve()}
    evaluated = evaluate(args.work, trained["model"], args.seeds, args.eval_batch, args.variant)
    truth = None if args.skip_oracle else oracle(args.work, args.seeds)
    pictures = []
    for picture in evaluated.pop("pictures"):
        target = args.out.parent / f"{args.out.stem}_plan{picture.suffix}"
        shutil.copyfile(picture, target)
        pictures.append(str(target))
    result = {
        "variant": args.variant, "tasks": list(TASKS), "camera": CAMERA, "image_size": SIZE,
        "episodes_per_task": args.episodes,
        "seeds": args.seeds, "minutes": args.minutes, "train_steps": trained["steps"],
        "train_wall_s": round(trained["wall_s"], 1), **evaluated,
        "oracle_success": truth["per_task"] if truth else None, "pictures": pictures,
        "total_wall_s": round(time.perf_counter() - t0, 1), "model": str(trained["model"]),
    }
    print(f"trained {trained['steps']} steps in {trained['wall_s'] / 60:.1f} min; {evaluated['plans']} plans "
          f"({evaluated['failed_plans']} without the object in view)")
    print(f"{'task':<18} {'AVDC (generated)':>17} {'oracle video':>13}")
    for task in TASKS:
        oracle_cell = f"{truth['per_task'][task]:>12.0f}%" if truth else f"{'-':>13}"
        print(f"{task:<18} {evaluated['success'][task]:>16.0f}% {oracle_cell}")
    print(f"mean seconds per plan: {evaluated['mean_plan_timing_s']}")
    print(f"load {load_start[0]:.1f} -> {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; "
          f"{result['total_wall_s'] / 60:.1f} min in all")
    write_result(args.out, result, load_start)


if __name__ == "__main__":
    main()
