"""What the VideoGlue benchmarks share: Meta-World demos reduced to what the policies read (one RGB camera, the
state, the action), the tiny configs' fields of each part as `lerobot-train` options, one `lerobot-train` run of a
part (or of LeRobot's own policies) with its wall time, and env frames as policy tensors.

Every run goes through LeRobot's own scripts (`videoglue-metaworld-demos`, `lerobot-edit-dataset`, `lerobot-train`,
`lerobot-eval`): as subprocesses with their logs kept beside the outputs, or, for the benchmarks' `--smoke` modes,
their `main()` called in this process (the same argument parsing, without a new interpreter's start-up).
"""

import argparse
import dataclasses
import importlib
import json
import os
import shutil
import sys
import time
from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any
from unittest import mock

import numpy as np
import torch

from benchmarks.common import REPO, run, write_result
from lerobot_videoglue.atomic_files import write_json_atomic
from lerobot_videoglue.envs.metaworld_tasks import DEFAULT_CAMERA, use_default_mujoco_gl
from lerobot_videoglue.keys import camera_keys
from lerobot_videoglue.policies.videoglue.configuration_videoglue import PART_TYPES, VideoGlueBaseConfig

BIN = Path(sys.executable).parent
CAMERA = DEFAULT_CAMERA
TASKS = ("door-open-v3", "button-press-v3", "drawer-close-v3", "reach-v3", "window-open-v3")
DEMO_SEED = 100  # demos from env seeds 100, 101, ...: evaluations use seeds 0.. (unseen initial states)
SCRIPT_MODULES = {"videoglue-metaworld-demos": "dataset_tools.metaworld_demos",
                  "lerobot-edit-dataset": "lerobot.scripts.lerobot_edit_dataset",
                  "lerobot-train": "lerobot.scripts.lerobot_train", "lerobot-eval": "lerobot.scripts.lerobot_eval"}


def set_run_environment() -> None:
    """Offscreen MuJoCo, no Hub, one thread per process (two OpenMP threads spin-wait on a shared 2-core machine)."""
    use_default_mujoco_gl()
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    os.environ.setdefault("SVT_LOG", "1")
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    paths = [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    if str(REPO) not in paths:  # lerobot-train / lerobot-eval subprocesses import this checkout's plugin
        os.environ["PYTHONPATH"] = os.pathsep.join([str(REPO), *paths])


def add_part_benchmark_arguments(parser: argparse.ArgumentParser, name: str, trained: str, min_tasks: int) -> None:
    """The flags of the benchmarks that train one part twice (`classifier_ranking`, `oracle_subgoals`): tasks,
    demos, training steps / batch / seed, work, demos and result paths. `name` names the default folders;
    `min_tasks` is kept in the parsed arguments for `benchmark_tasks`."""
    parser.set_defaults(min_tasks=min_tasks)
    parser.add_argument("--tasks", default=",".join(TASKS), help=f"comma list, >= {min_tasks} Meta-World tasks")
    parser.add_argument("--episodes", type=int, default=6, help="training demos per task")
    parser.add_argument("--steps", type=int, default=2000, help=f"{trained} training steps")
    parser.add_argument("--batch-size", type=int, default=16)
    parser.add_argument("--image-size", type=int, default=64)
    parser.add_argument("--seed", type=int, default=1000, help="training seed")
    parser.add_argument("--work", type=Path, default=Path(f"outputs/bench/{name}"))
    parser.add_argument("--demos", type=Path, help="reuse this demos work folder (made by another benchmark)")
    parser.add_argument("--out", type=Path, default=Path(f"benchmarks/results/{name}.json"))


def benchmark_tasks(parser: argparse.ArgumentParser, args: argparse.Namespace) -> list[str]:
    """The --tasks list: its first two with --smoke, else at least the `min_tasks` that
    `add_part_benchmark_arguments` was given (a parser error if fewer)."""
    tasks = args.tasks.split(",")
    if args.smoke:
        return tasks[:2]
    if len(tasks) < args.min_tasks:
        parser.error(f"--tasks: the benchmark needs >= {args.min_tasks} tasks")
    return tasks


def run_script(script: str, args: Sequence[str], log: Path, in_process: bool = False) -> None:
    """Run one of SCRIPT_MODULES' console scripts: a subprocess writing `log`, or its `main()` in this process
    (output to this process's stdout; `log` then holds the command line)."""
    if not in_process:
        run([str(BIN / script), *args], log)
        return
    log.write_text(" ".join([script, *args]) + "\n(run in-process)\n")
    main = importlib.import_module(SCRIPT_MODULES[script]).main
    with mock.patch.object(sys, "argv", [script, *args]):
        main()


@dataclass
class Demos:
    """A LeRobotDataset of expert demos: root folder, repo id, tasks, episodes per task, image side (pixels)."""

    root: Path
    repo_id: str
    tasks: tuple[str, ...]
    episodes: int
    image_size: int


def make_demos(work: Path, tasks: Sequence[str], episodes: int, image_size: int, in_process: bool = False,
               crop: Sequence[float] | None = None) -> Demos:
    """`episodes` successful expert demos per task from env seeds DEMO_SEED.., CAMERA only (its `crop` window, when
    given: `videoglue-metaworld-demos --crop`), then depth, object masks and camera matrices removed
    (`lerobot-edit-dataset remove_feature`). Reuses `work/demos` if present."""
    raw, root = work / "demos_raw", work / "demos"
    name = f"local/{work.name}"
    if not root.exists():
        shutil.rmtree(raw, ignore_errors=True)
        work.mkdir(parents=True, exist_ok=True)
        run_script("videoglue-metaworld-demos", ["--tasks", ",".join(tasks), "--episodes", str(episodes),
             "--cameras", CAMERA, "--size", str(image_size), "--seed", str(DEMO_SEED), "--root", str(raw),
             "--repo-id", f"{name}_raw", *(["--crop", ",".join(map(str, crop))] if crop else [])],
                   work / "demos.log", in_process)
        keys = camera_keys(CAMERA)
        dropped = [keys.depth, keys.object_mask, keys.camera_matrix]
        run_script("lerobot-edit-dataset", ["--repo_id", f"{name}_raw", "--root", str(raw),
             "--new_repo_id", name, "--new_root", str(root), "--operation.type", "remove_feature",
             "--operation.feature_names", json.dumps(dropped).replace('"', "'")], work / "edit.log",
                   in_process)
        shutil.rmtree(raw)
    return Demos(root, name, tuple(tasks), episodes, image_size)


def part_options(policy_type: str, config: str = "videoglue_susie_tiny") -> list[str]:
    """`--policy.<field>=<value>` for a part type (`videoglue_subgoal|_lowlevel|_classifier`): the fields every
    VideoGlue type shares and that part's config from configs/policy/<config>.json, so that parts trained alone
    are that composite's parts (the device comes from the run)."""
    parts = {part_type: part for part, part_type in PART_TYPES.items()}
    if policy_type not in parts:
        raise ValueError(f"policy_type must be one of {sorted(parts)}, got {policy_type!r}")
    fields = json.loads((REPO / "configs" / "policy" / f"{config}.json").read_text())["policy"]
    shared = {f.name for f in dataclasses.fields(VideoGlueBaseConfig)} - {"device", "type"}
    chosen = {k: v for k, v in fields.items() if k in shared or k == parts[policy_type]}
    return [f"--policy.type={policy_type}"] + [f"--policy.{k}={v if isinstance(v, str) else json.dumps(v)}"
                                            for k, v in chosen.items()]


@dataclass
class Trained:
    """A finished lerobot-train run: the checkpoint folder, its steps, the run's wall time (seconds) and whether
    it was an earlier run's checkpoint found in place (its wall time is then that run's)."""

    model: Path
    steps: int
    wall_s: float
    reused: bool


def checkpoint_step(checkpoint: Path) -> int | None:
    """The step of a lerobot-train checkpoint folder (`checkpoints/last`), None when it has none yet."""
    step_file = checkpoint / "training_state" / "training_step.json"
    return json.loads(step_file.read_text())["step"] if step_file.exists() else None


class CheckpointProgress:
    """Records, each time lerobot-train's `last` checkpoint moves on, its step and the CPU and wall seconds spent to
    reach it (this sitting's on top of `spent`, the earlier sittings') in `path` (JSON, written whole), with every
    earlier checkpoint's under "history": what a budgeted run stopped by the end of a sitting resumes from. Called
    with the process tree's CPU seconds; returns True (stop) once the checkpoint reached `stop_at_step`."""

    def __init__(self, checkpoint: Path, path: Path, spent: dict[str, Any], stop_at_step: int | None = None):
        self.checkpoint, self.path, self.spent, self.start = checkpoint, path, spent, time.perf_counter()
        self.step, self.stop_at_step = spent["step"], stop_at_step
        self.history = [*spent.get("history", []), *([_record(spent)] if spent["step"] else [])]

    def __call__(self, cpu_s: float) -> bool:
        step = checkpoint_step(self.checkpoint)
        if step is not None and step != self.step:
            self.step = step
            record = {"step": step, "cpu_s": self.spent["cpu_s"] + cpu_s,
                      "wall_s": self.spent["wall_s"] + time.perf_counter() - self.start}
            write_json_atomic(self.path, {**record, "history": self.history}, indent=None)
            self.history.append(record)
        return self.stop_at_step is not None and self.step >= self.stop_at_step


def _record(progress: dict[str, Any]) -> dict[str, Any]:
    return {key: progress[key] for key in ("step", "cpu_s", "wall_s")}


def seconds_at(progress: Path, step: int) -> dict[str, Any] | None:
    """The CPU and wall seconds `progress` (a `CheckpointProgress` file) recorded at checkpoint `step`, if any."""
    if not progress.exists():
        return None
    recorded = json.loads(progress.read_text())
    return next((r for r in [*recorded.get("history", []), _record(recorded)] if r["step"] == step), None)


def resumable(out: Path, progress: Path) -> dict[str, float] | None:
    """The progress of an unfinished budgeted run in `out` whose `last` checkpoint is the one `progress` recorded
    (so the CPU and wall seconds it holds are that checkpoint's), None when there is none to resume."""
    config = out / "checkpoints" / "last" / "pretrained_model" / "train_config.json"
    if not (progress.exists() and config.exists()):
        return None
    spent = json.loads(progress.read_text())
    return spent if checkpoint_step(out / "checkpoints" / "last") == spent["step"] else None


def train(demos: Demos, out: Path, policy_options: Sequence[str], steps: int, batch_size: int, seed: int,
          num_workers: int = 1, device: str = "cpu", max_seconds: float | None = None, save_freq: int | None = None,
          in_process: bool = False, max_cpu_seconds: float | None = None, stop_at_step: int | None = None) -> Trained:
    """One `lerobot-train` run on the demos (log in `out`.log); reuses a finished run's checkpoint in `out`.

    With `max_seconds` (wall time) or `max_cpu_seconds` (CPU time of lerobot-train and its loader workers), the run
    is stopped when that runs out and its last checkpoint (saved every `save_freq` steps) is the result ("the same
    time" as another run); `steps` still sets LeRobot's schedule. Such a run stopped before its end (the sitting
    ended) resumes from its last checkpoint (`lerobot-train --resume`) with what is left of its budget, counting
    the seconds that reached that checkpoint (`CheckpointProgress`, `out`.progress.json). With `stop_at_step` too
    (a multiple of `save_freq`), a budgeted run also stops at that checkpoint, which is then the result with the
    seconds recorded there ("the same steps" as another run, on the same schedule), also when it went past it."""
    budgeted = max_seconds is not None or max_cpu_seconds is not None
    if stop_at_step is not None and (not budgeted or save_freq is None or stop_at_step % save_freq):
        raise ValueError(f"stop_at_step={stop_at_step} needs a time budget and a multiple of save_freq={save_freq}")
    last = out / "checkpoints" / "last"
    timing = out.with_name(f"{out.name}.time.json")
    progress = out.with_name(f"{out.name}.progress.json")
    reused = timing.exists() and (_result(out, last, stop_at_step) / "pretrained_model" / "model.safetensors").exists()
    reached = None if stop_at_step is None else seconds_at(progress, stop_at_step)
    if not reused and reached is not None and (out / "checkpoints" / f"{stop_at_step:06d}").exists():
        print(f"{out} reached step {stop_at_step} in an earlier sitting: that checkpoint is the result")
        timing.write_text(json.dumps({"wall_s": reached["wall_s"]}))
    elif not reused:
        spent = resumable(out, progress) if budgeted else None
        if spent is None:
            shutil.rmtree(out, ignore_errors=True)
            progress.unlink(missing_ok=True)
            spent = {"step": 0, "cpu_s": 0.0, "wall_s": 0.0}
            args = [*policy_options, f"--dataset.repo_id={demos.repo_id}",
                    f"--dataset.root={demos.root}", "--dataset.video_backend=pyav", f"--output_dir={out}",
                    f"--steps={steps}", f"--batch_size={batch_size}", f"--seed={seed}",
                    f"--num_workers={num_workers}", f"--save_freq={save_freq or steps}",
                    f"--log_freq={max(1, min(50, steps // 4))}", "--wandb.enable=false",
                    "--policy.push_to_hub=false", f"--policy.device={device}"]
        else:
            print(f"resuming {out} from step {spent['step']} ({spent['cpu_s']:.0f} CPU s spent)")
            args = [f"--config_path={last / 'pretrained_model' / 'train_config.json'}", "--resume=true"]
        out.parent.mkdir(parents=True, exist_ok=True)
        start = time.perf_counter()
        log = out.with_name(f"{out.name}.log" if not spent["step"] else f"{out.name}.resumed{spent['step']}.log")
        if not budgeted:
            run_script("lerobot-train", args, log, in_process)
        else:
            left = {name: None if limit is None else max(0.0, limit - spent[key])
                    for name, limit, key in (("timeout_s", max_seconds, "wall_s"),
                                             ("cpu_budget_s", max_cpu_seconds, "cpu_s"))}
            run([str(BIN / "lerobot-train"), *args], log, **left,
                on_poll=CheckpointProgress(last, progress, spent, stop_at_step))
        reached = None if stop_at_step is None else seconds_at(progress, stop_at_step)
        timing.write_text(json.dumps({"wall_s": reached["wall_s"] if reached else
                                      spent["wall_s"] + time.perf_counter() - start}))
    checkpoint = _result(out, last, stop_at_step)
    step = checkpoint_step(checkpoint)
    if step is None:
        raise RuntimeError(f"{out} has no checkpoint (stopped by its time budget before step {save_freq}?)")
    return Trained((checkpoint / "pretrained_model").resolve(), step, json.loads(timing.read_text())["wall_s"], reused)


def _result(out: Path, last: Path, stop_at_step: int | None) -> Path:
    """The checkpoint a run gives: the one at `stop_at_step` once there is one, else its last."""
    stop = None if stop_at_step is None else out / "checkpoints" / f"{stop_at_step:06d}"
    return stop if stop is not None and stop.exists() else last


def to_images(frames: np.ndarray) -> torch.Tensor:
    """(N, H, W, 3) uint8 frames -> (N, 3, H, W) float32 in [0, 1]."""
    return torch.from_numpy(np.ascontiguousarray(frames)).permute(0, 3, 1, 2).float() / 255.0


def spread(values: Sequence[float]) -> dict[str, float]:
    """Mean, sample standard deviation (0 for one value), min and max of a list of numbers."""
    array = np.asarray(values, dtype=np.float64)
    return {"mean": float(array.mean()), "std": float(array.std(ddof=1)) if len(array) > 1 else 0.0,
            "min": float(array.min()), "max": float(array.max())}


def train_desync_variants(demos: Demos, args: argparse.Namespace, policy_type: str) -> Iterator[tuple[str, Trained]]:
    """The part trained twice from the tiny config with its `desync_aug` true ("desync") and false ("sync"), with
    the flags of `add_part_benchmark_arguments` (in this process and without loader workers with --smoke)."""
    part = policy_type.removeprefix("videoglue_")
    for name, desync in (("desync", "true"), ("sync", "false")):
        options = [*part_options(policy_type), f"--policy.{part}.desync_aug={desync}"]
        yield name, train(demos, args.work / f"train_{name}", options,
                          args.steps, args.batch_size, args.seed, num_workers=0 if args.smoke else 1,
                          in_process=args.smoke)


def finish(out: Path, result: dict, load_start: tuple[float, float, float], start: float) -> dict:
    """Add the run's wall time (since perf_counter `start`) to the result, write it (with the commit), print the
    load; return it."""
    result = {**result, "total_wall_s": round(time.perf_counter() - start, 1)}
    write_result(out, result, load_start)
    print(f"load {load_start[0]:.1f} -> {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; "
          f"{result['total_wall_s'] / 60:.1f} min; {out}")
    return result
