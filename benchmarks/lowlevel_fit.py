"""What limits VideoGlue's low level at CPU scale: how well each head fits the suite demos' actions after the same
training steps, and whether it reads its goal.

The low level (the tiny config's, `configs/policy/videoglue_susie_tiny.json`) trains on the suite's demos
(`benchmarks.suite`, 10 per task) through `VideoGlueLowLevelPolicy.forward`, its own loss, augmentation and
EMA, with batches built in memory the way `lerobot-train` builds them from the policy's delta timestamps (every
frame decoded once: `lerobot-train` spends about two thirds of its CPU decoding video at this size). The last
demo of every task is held out. Every `--eval-every` steps the EMA head acts on fixed frames of the training and
the held-out episodes, towards three goals: the true frame HORIZON steps ahead, the current frame, and another
frame's true goal; the score is the mean squared error per action dimension, normalised to [-1, 1], of the
sampled chunk against the demo's, beside the error of always predicting the mean action. A head that ignores its
goal scores the same on all three; one that has not learnt the motion scores near the mean's error. A stopped
run resumes at its last evaluation when it is run again with the same `--work` (`train_part`); a larger `--steps`
trains a finished head further.

    PYTHONPATH=. python benchmarks/lowlevel_fit.py [--heads diffusion,regression] [--steps 5000]
        [--eval-every 1000] [--set lowlevel.desync_aug=false ...] [--demos outputs/suite/cpu/demos/demos]
        [--out benchmarks/results/lowlevel_fit.json] [--work outputs/bench/lowlevel_fit]
"""

import argparse
import dataclasses
import hashlib
import logging
import os
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch
from lerobot.utils.constants import OBS_STATE
from tqdm import tqdm

from benchmarks.common import RUN_COMMIT, print_table, write_result
from benchmarks.videoglue_runs import part_options, set_run_environment
from lerobot_videoglue.atomic_files import replace_atomically

log = logging.getLogger(__name__)

HORIZON = 20  # the subgoal's steps ahead (SuSIE / VideoGlue subgoal horizon)
EVAL_FRAMES = 256  # fixed frames per split the fit is measured on
GOALS = ("true", "current", "other")
SUITE_DEMOS = "outputs/suite/cpu/demos/demos"  # the suite's demos, where `benchmarks.suite.run` writes them
RESUME_SUFFIX = ".training.pt"  # beside a trained part's folder: its training state, so a stopped run resumes


@dataclass
class Demos:
    """Every frame of one camera decoded once: frames (N, 3, H, W) uint8, actions (N, A), episode (N,) int and
    the index of each frame's episode's last frame `last` (N,), in dataset order; the robot states (N, S) when the
    dataset has `observation.state`; each frame's instruction (N strings)."""

    frames: torch.Tensor
    actions: torch.Tensor
    episode: torch.Tensor
    last: torch.Tensor
    camera_key: str
    fps: int
    meta: Any
    states: torch.Tensor | None = None
    tasks: list[str] = dataclasses.field(default_factory=list)


def load_demos(root: Path) -> Demos:
    """Decode a LeRobotDataset's first camera, its actions and states into memory (one pass, in order)."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    if not (root / "meta" / "info.json").exists():
        raise FileNotFoundError(f"{root} is not a LeRobot dataset (no meta/info.json); make the suite's demos with "
                                "`python -m benchmarks.suite.run --policy diffusion ...` or pass --demos")
    dataset = LeRobotDataset(f"local/{root.name}", root=root, video_backend="pyav")
    camera = dataset.meta.camera_keys[0]
    frames, actions, states, episode, tasks = [], [], [], [], []
    has_state = OBS_STATE in dataset.meta.features
    for i in tqdm(range(len(dataset)), desc="decode demos", unit="frame"):
        item = dataset[i]
        frames.append((item[camera] * 255).round().to(torch.uint8))
        actions.append(item["action"])
        if has_state:
            states.append(item[OBS_STATE])
        episode.append(int(item["episode_index"]))
        tasks.append(str(item["task"]))
    episodes = torch.tensor(episode)
    last = torch.empty_like(episodes)
    for e in episodes.unique():
        rows = (episodes == e).nonzero().flatten()
        last[rows] = rows.max()
    return Demos(torch.stack(frames), torch.stack(actions).float(), episodes, last, camera, dataset.meta.fps,
                 dataset.meta, torch.stack(states).float() if has_state else None, tasks)


def lerobot_batch(demos: Demos, rows: torch.Tensor, frame_offsets: Sequence[int],
                  action_offsets: Sequence[int], state_offsets: Sequence[int] | None = None) -> dict[str, torch.Tensor]:
    """The batch `lerobot-train` would give the policy for dataset rows `rows`: frames at `frame_offsets`
    (B, T, 3, H, W) in [0, 1], actions at `action_offsets` (B, C, A), offsets past the episode's end clamped to
    its last frame and flagged in `<key>_is_pad`, the state when the demos have one ((B, S) at the current frame,
    or (B, T', S) at `state_offsets`) and each row's instruction ("task")."""
    def gather(offsets: Sequence[int]) -> tuple[torch.Tensor, torch.Tensor]:
        wanted = rows[:, None] + torch.tensor(list(offsets))[None]
        last = demos.last[rows][:, None]
        return torch.minimum(wanted, last), wanted > last

    frame_rows, frame_pad = gather(frame_offsets)
    action_rows, action_pad = gather(action_offsets)
    batch = {demos.camera_key: demos.frames[frame_rows].float() / 255, f"{demos.camera_key}_is_pad": frame_pad,
             "action": demos.actions[action_rows], "action_is_pad": action_pad}
    if demos.states is not None and state_offsets is not None:
        state_rows, batch[f"{OBS_STATE}_is_pad"] = gather(state_offsets)
        batch[OBS_STATE] = demos.states[state_rows]
    elif demos.states is not None:
        batch[OBS_STATE] = demos.states[rows]
    if demos.tasks:
        batch["task"] = [demos.tasks[int(r)] for r in rows]
    return batch


def split(demos: Demos) -> tuple[torch.Tensor, torch.Tensor]:
    """Row indices of the training episodes and of the held-out ones (each task's last demo)."""
    tasks = demos.meta.episodes["tasks"] if "tasks" in demos.meta.episodes.column_names else None
    episodes = demos.episode.unique().tolist()
    if tasks is None:
        held = set(episodes[-1:])
    else:
        last_of_task: dict[str, int] = {}
        for e in episodes:
            last_of_task[str(tasks[e])] = e
        held = set(last_of_task.values())
    is_held = torch.tensor([int(e) in held for e in demos.episode])
    return (~is_held).nonzero().flatten(), is_held.nonzero().flatten()


def make_part_policy(policy_type: str, demos: Demos, seed: int, overrides: Sequence[str] = ()) -> Any:
    """A fresh VideoGlue part policy (`videoglue_lowlevel` or `videoglue_subgoal`) from the tiny config with the
    `overrides` (`field=value` of the part's config, e.g. `lowlevel.desync_aug=false`), its feature ranges the
    demos' (as `lerobot-train` passes the dataset's statistics)."""
    import draccus
    from lerobot.configs import FeatureType, PolicyFeature

    from lerobot_videoglue.policies.videoglue import configuration_videoglue as configs
    from lerobot_videoglue.policies.videoglue import modeling_videoglue as models

    classes = {"videoglue_lowlevel": (configs.VideoGlueLowLevelConfig, models.VideoGlueLowLevelPolicy),
               "videoglue_subgoal": (configs.VideoGlueSubgoalConfig, models.VideoGlueSubgoalPolicy)}
    config_class, policy_class = classes[policy_type]
    options = [o.replace("--policy.", "--") for o in part_options(policy_type) if not o.startswith("--policy.type")]
    config = draccus.parse(config_class=config_class, args=[*options, "--device=cpu", *(f"--{o}" for o in overrides)])
    config.input_features = {demos.camera_key: PolicyFeature(FeatureType.VISUAL, tuple(demos.frames.shape[1:]))}
    stats = {"action": {"min": demos.actions.min(0).values, "max": demos.actions.max(0).values}}
    if demos.states is not None:
        config.input_features[OBS_STATE] = PolicyFeature(FeatureType.STATE, (demos.states.shape[1],))
        stats[OBS_STATE] = {"min": demos.states.min(0).values, "max": demos.states.max(0).values}
    config.output_features = {"action": PolicyFeature(FeatureType.ACTION, (demos.actions.shape[1],))}
    config.validate_features()
    torch.manual_seed(seed)
    return policy_class(config, dataset_stats=stats)


def make_policy(head: str, demos: Demos, seed: int, overrides: Sequence[str] = ()) -> Any:
    """A fresh `VideoGlueLowLevelPolicy` (`make_part_policy`) with `lowlevel.action_head=head`."""
    return make_part_policy("videoglue_lowlevel", demos, seed, [*overrides, f"lowlevel.action_head={head}"])


def fit(policy: Any, demos: Demos, rows: torch.Tensor, seed: int) -> dict[str, list[float]]:
    """Per goal kind, the MSE per action dimension (normalised units) of the EMA head's sampled chunk against the
    demo's, over the real (not padded) actions of frames `rows`; and `mean`, the error of predicting the mean."""
    lowlevel = policy.lowlevel
    chunk = lowlevel.config.chunk_size
    batch = lerobot_batch(demos, rows, [0, HORIZON], range(chunk))
    frames = batch[demos.camera_key]
    real = (~batch["action_is_pad"]).float().unsqueeze(-1)
    target = lowlevel.normalize(batch["action"])
    other = torch.roll(torch.arange(len(rows)), 1)
    goals = {"true": frames[:, 1], "current": frames[:, 0], "other": frames[other, 1]}
    state = lowlevel.normalize_state(batch.get(OBS_STATE))
    out = {}
    for name in GOALS:
        generator = torch.Generator().manual_seed(seed)
        with torch.no_grad():
            sampled = lowlevel.head.sample(frames[:, 0], goals[name], denoiser=lowlevel.ema.model,
                                           generator=generator, state=state)
        out[name] = (((sampled - target) ** 2 * real).sum((0, 1)) / real.sum((0, 1))).tolist()
    mean = (target * real).sum((0, 1)) / real.sum((0, 1))
    out["mean"] = (((target - mean) ** 2 * real).sum((0, 1)) / real.sum((0, 1))).tolist()
    return out


def training_fingerprint(policy: Any, train_rows: torch.Tensor, batch_size: int, seed: int, label: str) -> str:
    """What a resumed training must share with the one that wrote its state: the part's whole config, the training
    rows, batch, seed and label (not the step count: a finished run can be trained further)."""
    text = repr((label, batch_size, seed, repr(policy.config), train_rows.tolist()))
    return hashlib.sha256(text.encode()).hexdigest()


def train_part(policy: Any, demos: Demos, train_rows: torch.Tensor, steps: int, eval_every: int, batch_size: int,
               seed: int, evaluate: Callable[[Any], dict[str, Any]], label: str,
               resume: Path | None = None) -> list[dict[str, Any]]:
    """Train a VideoGlue part policy as `lerobot-train` would (AdamW over its groups, linear warm-up, gradient
    clipping, EMA after every step) on batches of `train_rows`; every `eval_every` steps (and at the end) the curve
    gets the running loss, the commit of the code that trained it (`RUN_COMMIT`) and `evaluate(policy)` (called in
    eval mode).

    With `resume`, the training state (the weights with their EMA, optimiser, schedule, both random generators, the
    curve and the wall time so far) is written there (`torch.save`, read back with `weights_only`) at every
    evaluation, and a training that finds one there goes on from it: stopped and resumed, it ends with the weights
    and the curve of an uninterrupted run (on one thread), and `steps` beyond a finished run's trains it further.

    Raises:
        ValueError: the state at `resume` is from other settings (`training_fingerprint`) or has more steps.
    """
    config = policy.config
    optimizer = torch.optim.AdamW(policy.get_optim_params())
    warmup = config.warmup_steps
    scheduler = torch.optim.lr_scheduler.LambdaLR(optimizer, lambda s: min(1.0, (s + 1) / warmup))
    generator = torch.Generator().manual_seed(seed)
    curve, running, first, spent = [], None, 1, 0.0
    fingerprint = training_fingerprint(policy, train_rows, batch_size, seed, label) if resume is not None else ""
    if resume is not None and resume.is_file():
        state = torch.load(resume, weights_only=True)
        if state["fingerprint"] != fingerprint:
            raise ValueError(f"{resume}: the training state of other settings (config, demos, batch, seed); "
                             "delete it or train in another --work folder")
        if state["step"] > steps:
            raise ValueError(f"{resume}: already trained {state['step']} steps, more than the {steps} asked for")
        policy.load_state_dict(state["policy"])
        optimizer.load_state_dict(state["optimizer"])
        scheduler.load_state_dict(state["scheduler"])
        generator.set_state(state["generator"])
        torch.set_rng_state(state["torch_rng"])
        curve, running, first, spent = state["curve"], state["running"], state["step"] + 1, state["wall_s"]
        log.info("%s: resuming at step %d of %d from %s", label, first, steps, resume)
    start = time.perf_counter() - spent
    for step in tqdm(range(first, steps + 1), desc=f"train {label}", unit="step", initial=first - 1, total=steps):
        policy.train()
        rows = train_rows[torch.randint(len(train_rows), (batch_size,), generator=generator)]
        batch = lerobot_batch(demos, rows, config.observation_delta_indices, config.action_delta_indices or [0],
                              config.state_delta_indices)
        loss = policy.forward(batch)[0]
        optimizer.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(policy.parameters(), config.grad_clip_norm)
        optimizer.step()
        scheduler.step()
        policy.update()
        running = loss.item() if running is None else 0.98 * running + 0.02 * loss.item()
        if step % eval_every == 0 or step == steps:
            policy.eval()
            curve.append({"step": step, "loss": running, "wall_s": round(time.perf_counter() - start, 1),
                          "commit": RUN_COMMIT, **evaluate(policy)})
            if resume is not None:
                state = {"fingerprint": fingerprint, "step": step, "policy": policy.state_dict(),
                         "optimizer": optimizer.state_dict(), "scheduler": scheduler.state_dict(),
                         "generator": generator.get_state(), "torch_rng": torch.get_rng_state(), "curve": curve,
                         "running": running, "wall_s": time.perf_counter() - start}
                replace_atomically(resume, lambda tmp, state=state: torch.save(state, tmp))
    return curve


def train_head(head: str, demos: Demos, train_rows: torch.Tensor, eval_rows: dict[str, torch.Tensor],
               steps: int, eval_every: int, batch_size: int, seed: int, save: Path,
               overrides: Sequence[str] = ()) -> dict[str, Any]:
    """Train one head (with `make_policy`'s `overrides`); its loss and fit every `eval_every` steps. The trained
    policy is saved in `save` (a `videoglue_lowlevel` checkpoint: `oracle_subgoals.py --models` drives it with
    true subgoals)."""
    policy = make_policy(head, demos, seed, overrides)

    def evaluate(trained: Any) -> dict[str, Any]:
        return {"fit": {name: fit(trained, demos, rows_, seed) for name, rows_ in eval_rows.items()}}

    curve = train_part(policy, demos, train_rows, steps, eval_every, batch_size, seed, evaluate, head,
                       resume=save.with_name(f"{save.name}{RESUME_SUFFIX}"))
    policy.save_pretrained(save)
    return {"head": head, "curve": curve, "lowlevel": dataclasses.asdict(policy.config.lowlevel), "model": str(save)}


def add_training_arguments(parser: argparse.ArgumentParser, name: str, steps: int, eval_every: int,
                           example: str) -> None:
    """The options every in-memory part benchmark shares: steps, evaluation interval, batch, seed, config overrides
    (`example`: one for the help), the demos, the result JSON `benchmarks/results/<name>.json` and the work folder."""
    parser.add_argument("--steps", type=int, default=steps)
    parser.add_argument("--eval-every", type=int, default=eval_every)
    parser.add_argument("--batch-size", type=int, default=16)
    parser.add_argument("--seed", type=int, default=1000)
    parser.add_argument("--set", dest="overrides", action="append", default=[], metavar="FIELD=VALUE",
                        help=f"a config field of the part, e.g. {example} (repeatable)")
    parser.add_argument("--demos", type=Path, default=Path(SUITE_DEMOS))
    parser.add_argument("--out", type=Path, default=Path(f"benchmarks/results/{name}.json"))
    parser.add_argument("--work", type=Path, default=Path(f"outputs/bench/{name}"), help="trained models")


def start_run() -> None:
    """The run environment, torch's threads from OMP_NUM_THREADS (default 1), the part types registered."""
    set_run_environment()
    torch.set_num_threads(int(os.environ.get("OMP_NUM_THREADS", "1")))
    import lerobot_policy_videoglue  # noqa: F401


def main(argv: Sequence[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--heads", default="diffusion,regression", help="comma list of lowlevel.action_head values")
    add_training_arguments(parser, "lowlevel_fit", 5000, 1000, "lowlevel.desync_aug=false")
    args = parser.parse_args(argv)
    start_run()

    load_start, t0 = os.getloadavg(), time.perf_counter()
    demos = load_demos(args.demos)
    train_rows, held_rows = split(demos)
    generator = torch.Generator().manual_seed(0)
    eval_rows = {name: rows[torch.randperm(len(rows), generator=generator)[:EVAL_FRAMES]]
                 for name, rows in (("train", train_rows), ("held_out", held_rows))}
    runs = [train_head(head, demos, train_rows, eval_rows, args.steps, args.eval_every, args.batch_size, args.seed,
                       args.work / head, args.overrides) for head in args.heads.split(",")]
    table = []
    for run in runs:
        for point in run["curve"]:
            row = {"head": run["head"], "step": point["step"], "loss": f"{point['loss']:.3f}"}
            for name in ("train", "held_out"):
                f = point["fit"][name]
                row[name] = "/".join(f"{sum(f[g][:3]) / 3:.3f}" for g in (*GOALS, "mean"))
            table.append(row)
    print_table("sampled chunk vs demo, MSE of x, y, z (normalised) with goal true/current/other, and the mean's",
                [("head", "head", 11), ("step", "step", 6), ("loss", "loss", 7), ("train", "train", 29),
                 ("held-out", "held_out", 29)], table)
    result = {"demos": str(args.demos), "episodes": int(demos.episode.unique().numel()),
              "frames": len(demos.episode), "held_out_frames": len(held_rows), "horizon": HORIZON,
              "eval_frames": EVAL_FRAMES, "steps": args.steps, "batch_size": args.batch_size, "seed": args.seed,
              "overrides": args.overrides,
              "runs": runs, "total_wall_s": round(time.perf_counter() - t0, 1)}
    write_result(args.out, result, load_start)
    return result


if __name__ == "__main__":
    main()
