"""The README's main job: Meta-World demos -> VideoGlue trained by `lerobot-train` -> `lerobot-eval` -> a report.

    python -m apps.demo [--scale tiny|paper] [--mode unipi|susie] [--tasks handle-pull-v3,push-v3]
        [--out outputs/demo] [--steps N] [--demos N] [--eval-episodes N] [--dry-run]

Stages, each announced by one line and closed by one with its wall time:
1. demos: Meta-World's scripted experts through `videoglue-metaworld-demos` (its `main()`, in this process), from
   env seed 100 on, so that the evaluation's seeds 0, 1, ... are initial states the policy never saw.
2. train: `lerobot-train --config_path=configs/policy/videoglue_<mode>[_tiny].json` in a subprocess; its own
   logging is shown as it comes and kept in `<out>/train.log`.
3. eval: `lerobot-eval --env.type=metaworld_rgbd` on every task, `--policy.save_decisions` writing each high-level
   decision's ranked candidates; LeRobot's log in `<out>/eval.log`, its videos under `<out>/eval/videos/`.
4. report: `<out>/report.md` (success per task, the stage times, the training loss curves
   `<out>/loss_curves.png`, the demos' frames `<out>/demos.png`, a ranked-subgoal grid of a real decision (the
   middle one saved), links to the eval videos) and the same numbers in `<out>/report.json`.

`--scale tiny` (default) runs on 2 CPU cores; its wall time on an idle machine, against the 20-minute budget, is in
benchmarks/RESULTS.md (from `benchmarks/results/suite/demo_tiny.json`, a copy of a run's report.json). `--scale paper`
uses the paper's configs (a GPU).
Options after `--train-args` / `--eval-args` (one quoted string each) are appended to that command.
"""

import argparse
import codecs
import json
import logging
import os
import re
import shlex
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from benchmarks.common import RUN_COMMIT
from benchmarks.videoglue_runs import BIN, CAMERA, DEMO_SEED, REPO
from lerobot_videoglue.atomic_files import replace_atomically, write_json_atomic, write_text_atomic
from lerobot_videoglue.envs.metaworld_tasks import MUJOCO_GL_DEFAULT
from lerobot_videoglue.keys import VIDEO_BACKEND

# Two of the suite's tasks (benchmarks/results/suite/suite.json): ones no blind policy solves, unlike the
# button-press and door-open of earlier demos (a constant action pressed the button).
DEFAULT_TASKS = ("handle-pull-v3", "push-v3")
BLIND_TABLE = REPO / "benchmarks" / "results" / "suite" / "blind.json"
EVAL_SEED = 0  # lerobot-eval --seed=0 starts its episodes at seed 0; the demos use seeds DEMO_SEED, ...
MODES = ("unipi", "susie")
# The curves drawn from lerobot-train's log lines, in this order; the composite logs each part's loss on its own.
CURVES = ("loss", "subgoal_loss", "lowlevel_loss", "classifier_loss", "classifier_accuracy")
log = logging.getLogger("videoglue-demo")


@dataclass(frozen=True)
class Scale:
    """What one `--scale` runs.

    config_suffix: appended to `videoglue_<mode>` to name the train config in configs/policy/.
    image_size: demo and env image side, pixels (each part resizes to its own `<part>.image_size`).
    demos_per_task: successful expert episodes per task.
    eval_episodes: lerobot-eval episodes per task (seeds 0..N-1); eval_batch of them step together.
    episode_length: env steps before an eval episode is cut (the experts need about 70 on these tasks).
    log_freq: lerobot-train's logging interval in steps (one point of the loss curves each).
    steps: training steps; None keeps the config's.
    """

    config_suffix: str
    image_size: int
    demos_per_task: int
    eval_episodes: int
    eval_batch: int
    episode_length: int
    log_freq: int
    steps: int | None = None


SCALES = {
    # 500 steps, not the config's 600, so that the whole job fits its 20-minute budget (the measured wall time and
    # stages: benchmarks/RESULTS.md, "The main job"); the loss curves flatten before the end.
    "tiny": Scale("_tiny", image_size=64, demos_per_task=4, eval_episodes=5, eval_batch=5, episode_length=200,
                  log_freq=10, steps=500),
    "paper": Scale("", image_size=128, demos_per_task=25, eval_episodes=25, eval_batch=5, episode_length=500,
                   log_freq=200),
}


@dataclass
class Plan:
    """The three commands of one run, with the paths they write."""

    demos: list[str]  # videoglue-metaworld-demos arguments (run through its main())
    train: list[str]
    eval: list[str]
    config: Path
    steps: int
    log_freq: int
    demos_per_task: int
    eval_episodes: int


def make_plan(args: argparse.Namespace, tasks: list[str]) -> Plan:
    """The commands for `args` (scale, mode, overrides), writing under `args.out`."""
    scale = SCALES[args.scale]
    config = REPO / "configs" / "policy" / f"videoglue_{args.mode}{scale.config_suffix}.json"
    steps = args.steps or scale.steps or json.loads(config.read_text())["steps"]
    log_freq = args.log_freq or scale.log_freq
    out = args.out
    demos_per_task = args.demos or scale.demos_per_task
    demos = ["--tasks", ",".join(tasks), "--episodes", str(demos_per_task), "--cameras", CAMERA,
             "--size", str(scale.image_size), "--seed", str(DEMO_SEED), "--root", str(out / "data"),
             "--repo-id", "local/videoglue-demo", "--overwrite"]
    train = [str(BIN / "lerobot-train"), f"--config_path={config}", "--dataset.repo_id=local/videoglue-demo",
             f"--dataset.root={out / 'data'}", f"--output_dir={out / 'train'}", f"--steps={steps}",
             f"--log_freq={log_freq}", *shlex.split(args.train_args)]
    episodes = args.eval_episodes or scale.eval_episodes
    evaluate = [str(BIN / "lerobot-eval"), f"--policy.path={checkpoint(out)}", "--env.type=metaworld_rgbd",
                f"--env.task={','.join(tasks)}", f"--env.camera={CAMERA}", f"--env.image_size={scale.image_size}",
                f"--env.episode_length={episode_length(args)}", f"--eval.n_episodes={episodes}",
                f"--eval.batch_size={min(scale.eval_batch, episodes)}", "--eval.use_async_envs=false",
                f"--seed={EVAL_SEED}", f"--output_dir={out / 'eval'}", f"--policy.save_decisions={out / 'decisions'}",
                *shlex.split(args.eval_args)]
    return Plan(demos, train, evaluate, config, steps, log_freq, demos_per_task, episodes)


def episode_length(args: argparse.Namespace) -> int:
    return args.episode_length or SCALES[args.scale].episode_length


def checkpoint(out: Path) -> Path:
    return out / "train" / "checkpoints" / "last" / "pretrained_model"


def contact_sheet(root: Path, frames_per_episode: int = 6) -> Any:
    """One row per demo episode of frames evenly spaced in time, read back through LeRobotDataset; (H, W, 3) uint8."""
    import numpy as np
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from lerobot_videoglue.keys import camera_keys
    from lerobot_videoglue.viz import image_grid

    ds = LeRobotDataset("local/videoglue-demo", root=root, video_backend=VIDEO_BACKEND)
    rows, labels = [], []
    for ep in ds.meta.episodes:
        begin, end = ep["dataset_from_index"], ep["dataset_to_index"]
        items = [ds[int(i)] for i in np.linspace(begin, end - 1, frames_per_episode).round().astype(int)]
        rows.append([item[camera_keys(CAMERA).image].numpy() for item in items])
        labels.append(f"{items[0]['task']} ({end - begin} frames)")
    return image_grid(rows, labels)


def run_shown(cmd: list[str], log_path: Path) -> None:
    """Run `cmd` with its output (stdout and stderr) printed as it comes and kept in `log_path`.

    Raises:
        RuntimeError: naming the command, its exit status and the log, with the log's last lines.
    """
    decoder = codecs.getincrementaldecoder("utf-8")(errors="replace")
    with log_path.open("wb") as kept, subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT) as proc:
        while chunk := proc.stdout.read1(1 << 16):
            kept.write(chunk)
            sys.stdout.write(decoder.decode(chunk))
            sys.stdout.flush()
    if proc.returncode:
        tail = "".join(log_path.read_text(errors="replace").splitlines(True)[-30:])
        raise RuntimeError(f"{Path(cmd[0]).name} failed (exit status {proc.returncode}); see {log_path}:\n{tail}")


def parse_training_log(text: str, log_freq: int) -> dict[str, list[float]]:
    """The metrics of lerobot-train's periodic log lines (`step:30 smpl:480 ... loss:1.255 ... subgoal_loss:0.17`).

    LeRobot logs at every step that is a multiple of `log_freq`, each value the mean over the interval; its `step:`
    field is abbreviated (1K), so the n-th line's step is n * log_freq. Returns {"step": [...], <metric>: [...]} for
    the metrics of CURVES present in every line.
    """
    rows = []
    for line in text.splitlines():
        match = re.search(r" step:\S+ smpl:\S+ (.*)", line)
        if match:
            rows.append({k: float(v) for k, v in re.findall(r"(\w+):(-?\d+(?:\.\d+)?(?:e[-+]?\d+)?)", match[1])})
    curves: dict[str, list[float]] = {"step": [log_freq * (i + 1) for i in range(len(rows))]}
    for key in CURVES:
        if rows and all(key in row for row in rows):
            curves[key] = [row[key] for row in rows]
    return curves


def plot_curves(curves: dict[str, list[float]], path: Path) -> Path:
    """One panel per metric against the training step (losses on a log scale), saved as a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keys = [k for k in CURVES if k in curves]
    if not keys:
        raise RuntimeError(f"lerobot-train logged no metrics line to plot (fewer steps than --log-freq?): {path}")
    fig, axes = plt.subplots(1, len(keys), figsize=(3.2 * len(keys), 2.8), squeeze=False)
    for ax, key in zip(axes[0], keys, strict=True):
        ax.plot(curves["step"], curves[key], marker=".", linewidth=1)
        ax.set_title(key)
        ax.set_xlabel("training step")
        if key.endswith("loss") and min(curves[key]) > 0:
            ax.set_yscale("log")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    try:
        return replace_atomically(path, lambda tmp: fig.savefig(tmp, dpi=100))
    finally:
        plt.close(fig)


def eval_results(eval_dir: Path) -> dict[str, dict[str, Any]]:
    """Per task from lerobot-eval's eval_info.json: successes, episodes, success rate (%) and its video paths."""
    info = json.loads((eval_dir / "eval_info.json").read_text())
    results = {}
    for entry in info["per_task"]:
        successes = [bool(s) for s in entry["metrics"]["successes"]]
        results[entry["task_group"]] = {
            "successes": sum(successes), "episodes": len(successes),
            "success_rate": 100.0 * sum(successes) / len(successes),
            "videos": entry["metrics"].get("video_paths", []),
        }
    return results


def blind_results(tasks: list[str], episodes: int, length: int) -> dict[str, dict[str, Any]]:
    """The blind baselines (`benchmarks.suite.blind`) on exactly the evaluation's tasks and env seeds, from the
    committed table: {task: {baseline: successes}, "episodes": n}; {} when it does not cover them (another episode
    length, tasks or seeds beyond its own)."""
    if not BLIND_TABLE.is_file():
        return {}
    table = json.loads(BLIND_TABLE.read_text())
    seeds = set(range(EVAL_SEED, EVAL_SEED + episodes))
    covered = {e["task"] for e in table["episodes"]}
    if (table["config"]["episode_length"] != length or not seeds <= set(table["config"]["eval_seeds"])
            or not set(tasks) <= covered):
        return {}
    results: dict[str, dict[str, Any]] = {task: {"episodes": episodes} for task in tasks}
    for e in table["episodes"]:
        if e["task"] in results and e["seed"] in seeds:
            results[e["task"]][e["baseline"]] = results[e["task"]].get(e["baseline"], 0) + bool(e["success"])
    return results


def summarize(args: argparse.Namespace, plan: Plan, tasks: list[str], stages: list[dict[str, Any]],
              load_start: tuple[float, float, float], start: float) -> dict[str, Any]:
    """The run's measured numbers (paths relative to `args.out`); draws loss_curves.png and demos.png."""
    from lerobot_videoglue.viz import save_image

    out = args.out
    curves = parse_training_log((out / "train.log").read_text(errors="replace"), plan.log_freq)
    plot_curves(curves, out / "loss_curves.png")
    save_image(out / "demos.png", contact_sheet(out / "data"))
    success = eval_results(out / "eval")
    for r in success.values():
        r["videos"] = [os.path.relpath(v, out) for v in r["videos"]]
    decisions = sorted((out / "decisions").glob("decision_*.png"))
    if not decisions:
        raise RuntimeError(f"lerobot-eval saved no decision under {out / 'decisions'}")
    return {
        "scale": args.scale, "mode": args.mode, "config": str(plan.config.relative_to(REPO)), "tasks": tasks,
        "image_size": SCALES[args.scale].image_size, "episode_length": episode_length(args),
        "train_steps": plan.steps, "success": success, "stages": stages, "curves": curves,
        "blind": blind_results(tasks, plan.eval_episodes, episode_length(args)),
        "final_metrics": {k: v[-1] for k, v in curves.items() if k != "step"},
        "decision": os.path.relpath(decisions[len(decisions) // 2], out), "decisions_saved": len(decisions),
        "commit": RUN_COMMIT, "cpu_count": os.cpu_count(),
        "load_average_start": list(load_start), "load_average_end": list(os.getloadavg()),
        "total_s": time.perf_counter() - start,
    }


def write_report(out: Path, summary: dict[str, Any]) -> Path:
    """`<out>/report.md` and `<out>/report.json` from the run's measured numbers (paths relative to `out`)."""
    lines = [
        "# VideoGlue demo report", "",
        (f"`python -m apps.demo {summary['argv']}`: scale `{summary['scale']}`, mode `{summary['mode']}` "
        f"(`{summary['config']}`), {summary['train_steps']} training steps, tasks {', '.join(summary['tasks'])}, "
        f"camera {CAMERA}, {summary['image_size']}x{summary['image_size']} pixels."),
        (f"Commit {summary['commit']}. Machine: {summary['cpu_count']} CPU cores, load average "
        f"{fmt_load(summary['load_average_start'])} at the start, {fmt_load(summary['load_average_end'])} at the "
        f"end; {summary['total_s']:.0f} s in all."), "",
        "## Success per task (lerobot-eval)", "",
        (f"Episodes from env seeds {EVAL_SEED}.. (the demos used seeds {DEMO_SEED}..), at most "
        f"{summary['episode_length']} steps each."), "",
        "| task | successes | episodes | success rate |", "|---|---|---|---|",
    ]
    for task, r in summary["success"].items():
        lines.append(f"| {task} | {r['successes']} | {r['episodes']} | {r['success_rate']:.0f}% |")
    blind = summary["blind"]
    if blind:
        baselines = [b for b in next(iter(blind.values())) if b != "episodes"]
        lines += ["", ("Blind baselines on the same tasks, env seeds and episode length (successes of "
                  f"{next(iter(blind.values()))['episodes']}; `benchmarks/results/suite/blind.json`, see "
                  "`benchmarks/RESULTS.md`): a success rate means something only above these."), "",
                  "| task | " + " | ".join(baselines) + " |", "|---|" + "---|" * len(baselines)]
        lines += [f"| {task} | " + " | ".join(str(r[b]) for b in baselines) + " |" for task, r in blind.items()]
    else:
        lines += ["", ("No blind baseline covers these tasks, seeds and episode length (`benchmarks.suite.blind`): "
                  "without it these rates cannot be told from a policy that ignores the camera.")]
    lines += ["", "## The demos", "", ("Frames of every expert episode the policy trained on, read back from the "
              "dataset (`data/`)."), "", "![demos](demos.png)"]
    lines += ["", "## Stages", "", "| stage | seconds | what |", "|---|---|---|"]
    lines += [f"| {s['stage']} | {s['seconds']:.1f} | {s['detail']} |" for s in summary["stages"]]
    final = summary["final_metrics"]
    lines += ["", "## Training (lerobot-train's log)", "",
              "Last logged interval: " + ", ".join(f"{k} {v:.4g}" for k, v in final.items()) + ".", "",
              "![training loss curves](loss_curves.png)", "",
              "## A high-level decision", "",
              ("The current frame and the K generated candidates ranked by the progress classifier's logit; the "
              f"chosen one is framed in green: the middle one of the {summary['decisions_saved']} decisions the "
              "evaluation saved (`--policy.save_decisions`), one row per env stepped together."), "",
              f"![ranked subgoals]({summary['decision']})", "", "## Eval videos", ""]
    for task, r in summary["success"].items():
        lines += [f"- {task}: " + ", ".join(f"[{Path(v).name}]({v})" for v in r["videos"])]
    lines.append("")
    write_json_atomic(out / "report.json", summary)
    return write_text_atomic(out / "report.md", "\n".join(lines))


def fmt_load(load: list[float]) -> str:
    return " / ".join(f"{x:.2f}" for x in load)


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="python -m apps.demo", description=__doc__.splitlines()[0])
    parser.add_argument("--scale", choices=sorted(SCALES), default="tiny")
    parser.add_argument("--mode", choices=MODES, default="unipi",
                        help="the generator: unipi (a video plan) or susie (an image subgoal)")
    parser.add_argument("--tasks", default=",".join(DEFAULT_TASKS), help="comma list of Meta-World v3 tasks")
    parser.add_argument("--out", type=Path, default=Path("outputs/demo"))
    parser.add_argument("--steps", type=int, help="training steps (default: the config's)")
    parser.add_argument("--demos", type=int, help="expert episodes per task (default: the scale's)")
    parser.add_argument("--eval-episodes", type=int, help="evaluation episodes per task (default: the scale's)")
    parser.add_argument("--episode-length", type=int, help="env steps per eval episode (default: the scale's)")
    parser.add_argument("--log-freq", type=int, help="lerobot-train's logging interval (default: the scale's)")
    parser.add_argument("--train-args", default="", help="more lerobot-train options, one quoted string")
    parser.add_argument("--eval-args", default="", help="more lerobot-eval options, one quoted string")
    parser.add_argument("--dry-run", action="store_true", help="print the commands and stop")
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    from lerobot_videoglue.envs.metaworld_tasks import parse_tasks

    try:
        tasks = parse_tasks(args.tasks, "--tasks")
    except ValueError as err:
        parser.error(str(err))
    plan = make_plan(args, tasks)
    if args.dry_run:
        print("videoglue-metaworld-demos " + shlex.join(plan.demos))
        print(shlex.join(plan.train))
        print(shlex.join(plan.eval))
        return 0
    # One thread per process: on a shared 2-core machine PyTorch's spin-waiting threads are ~10x slower.
    for key, value in (("MUJOCO_GL", MUJOCO_GL_DEFAULT), ("HF_HUB_OFFLINE", "1"), ("OMP_NUM_THREADS", "1")):
        os.environ.setdefault(key, value)
    # lerobot-train and lerobot-eval import the plugin from this checkout, as this process does.
    os.environ["PYTHONPATH"] = os.pathsep.join(p for p in (str(REPO), os.environ.get("PYTHONPATH")) if p)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    args.out.mkdir(parents=True, exist_ok=True)
    for previous in ("train", "eval", "decisions"):  # lerobot-train refuses an existing output_dir
        shutil.rmtree(args.out / previous, ignore_errors=True)
    load_start, start = os.getloadavg(), time.perf_counter()
    stages: list[dict[str, Any]] = []

    def stage(name: str, detail: str, work) -> Any:
        log.info("[demo %d/3] %s: %s", len(stages) + 1, name, detail)
        t0 = time.perf_counter()
        result = work()
        stages.append({"stage": name, "seconds": time.perf_counter() - t0, "detail": detail})
        log.info("[demo %d/3] %s done in %.1f s", len(stages), name, stages[-1]["seconds"])
        return result

    from dataset_tools.metaworld_demos import main as demos_main

    if stage("demos", f"{plan.demos_per_task} expert episodes per task of {', '.join(tasks)}",
             lambda: demos_main(plan.demos)):
        raise SystemExit(f"videoglue-metaworld-demos failed: {shlex.join(plan.demos)}")
    stage("train", f"lerobot-train {plan.config.name}, {plan.steps} steps",
          lambda: run_shown(plan.train, args.out / "train.log"))
    stage("eval", f"lerobot-eval, {plan.eval_episodes} episodes per task",
          lambda: run_shown(plan.eval, args.out / "eval.log"))

    log.info("[demo] report: loss curves, demos' frames, success table")
    summary = summarize(args, plan, tasks, stages, load_start, start)
    summary["argv"] = shlex.join(argv if argv is not None else sys.argv[1:])
    path = write_report(args.out, summary)
    rates = ", ".join(f"{t} {r['successes']}/{r['episodes']}" for t, r in summary["success"].items())
    log.info("success: %s | %s | %.1f min in all", rates, path, (time.perf_counter() - start) / 60)
    return 0


if __name__ == "__main__":
    sys.exit(main())
