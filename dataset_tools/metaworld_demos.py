"""`videoglue-metaworld-demos`: scripted Meta-World expert demonstrations -> LeRobotDataset v3.

Each frame holds, for every camera, the keys the `metaworld_rgbd` env returns (RGB video, depth, object mask,
camera matrix) plus `observation.state`, the expert's `action`, `next.reward`, `next.success` and the task
instruction as `task`, at Meta-World's 80 Hz. Only successful episodes are kept unless `keep_failures`; failed seeds
are reported. `--shard I/N` (and `--executor`) split the list of tasks.

    videoglue-metaworld-demos --tasks button-press-v3,door-open-v3 --episodes 25 --root data/mw
"""

import argparse
import logging
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import partial

from dataset_tools.cli import add_output_arguments, run
from dataset_tools.errors import ConversionError
from dataset_tools.options import OutputOptions
from dataset_tools.sharding import select_shard
from dataset_tools.summary import RunSummary, empty_shard_note
from lerobot_videoglue.envs.metaworld_tasks import (
    DEFAULT_CAMERA,
    META_WORLD_FPS,
    Crop,
    parse_cameras,
    parse_crop,
    parse_tasks,
)
from lerobot_videoglue.keys import STATE_KEY, camera_features

DEFAULT_SIZE = 128  # pixels: AVDC's Meta-World resolution
STEPS_AFTER_SUCCESS = 10  # frames recorded after the expert first solves the task
MAX_ATTEMPTS_FACTOR = 3  # seeds tried per task: this many times the episodes asked for
log = logging.getLogger("videoglue-metaworld-demos")


def demo_features(cameras: Sequence[str], image_size: int) -> dict[str, dict]:
    """LeRobot features of a demo dataset: every camera's streams (`keys.camera_features`), state, action, reward,
    success."""
    features: dict[str, dict] = {}
    for cam in cameras:
        features |= camera_features(cam, image_size, image_size)
    features[STATE_KEY] = {"dtype": "float32", "shape": (4,), "names": ["x", "y", "z", "gripper"]}
    features["action"] = {"dtype": "float32", "shape": (4,), "names": ["dx", "dy", "dz", "gripper"]}
    features["next.reward"] = {"dtype": "float32", "shape": (1,), "names": None}
    features["next.success"] = {"dtype": "bool", "shape": (1,), "names": None}
    return features


@dataclass
class DemoReport(RunSummary):
    """A demo run: episodes kept per task and the seeds dropped because the expert failed."""

    episodes: dict[str, int] = field(default_factory=dict)
    dropped: dict[str, list[int]] = field(default_factory=dict)

    def details(self) -> str:
        dropped = {task: seeds for task, seeds in self.dropped.items() if seeds}
        return (f"{sum(self.episodes.values())} episodes {self.episodes}, {self.frames} frames, "
                f"{sum(map(len, dropped.values()))} dropped (failed) seeds {dropped}")


def generate_demos(
    tasks: Sequence[str],
    episodes: int,
    out: OutputOptions,
    *,
    cameras: Sequence[str] = (DEFAULT_CAMERA,),
    seed: int = 0,
    max_attempts_factor: int = MAX_ATTEMPTS_FACTOR,
    steps_after_success: int = STEPS_AFTER_SUCCESS,
    keep_failures: bool = False,
    action_noise: float = 0.0,
    crop: Crop | None = None,
) -> DemoReport:
    """Write `episodes` expert demos of every task (of `out.shard`'s slice of `tasks`) to a LeRobotDataset.

    Seeds `seed, seed + 1, ...` are tried per task until `episodes` succeed (or were kept, with `keep_failures`),
    at most `max_attempts_factor * episodes` seeds. `action_noise` perturbs the executed actions, not the recorded
    ones (`expert_rollouts.record_episode`). `crop` (top, left, side) records a window of each camera's frame
    (`MetaWorldRGBDEnv`'s). With `out.resume`, seeds already in the dataset are skipped.
    `out.workers` processes render episodes while this one writes; the dataset is the same either way. Frames are
    `out.size` (square; default 128 x 128) at Meta-World's rate.

    Raises:
        ConversionError: an existing destination (checked first), a non-square size, or a frame rate other than
            Meta-World's.
    """
    out.check_destination()
    size = out.size or (DEFAULT_SIZE, DEFAULT_SIZE)
    if size[0] != size[1]:
        raise ConversionError(f"--size {size[0]} {size[1]}: Meta-World renders square images; give one number")
    if out.fps not in (None, META_WORLD_FPS):
        raise ConversionError(f"--fps {out.fps}: the demos are recorded at Meta-World's {META_WORLD_FPS} Hz")
    mine = select_shard(list(tasks), out.shard)
    if not mine:
        return DemoReport(out.root.resolve(), written=False, notes=[empty_shard_note(out.shard, len(tasks))])
    from tqdm import tqdm  # the rest loads LeRobot and Meta-World (not needed for --help or an empty shard)

    from dataset_tools.expert_rollouts import ExpertRollouts
    from dataset_tools.staging import StagedDataset
    from lerobot_videoglue.envs.metaworld_tasks import task_descriptions

    start = time.perf_counter()  # the summary's frames/s counts rendering and writing, not the imports
    cameras, image_size = list(cameras), size[0]
    report = DemoReport(out.root.resolve())
    with StagedDataset(out.root, out.repo_id, META_WORLD_FPS, demo_features(cameras, image_size),
                       overwrite=out.overwrite, resume=out.resume, video=out.video, robot_type="sawyer") as staged:
        bar = tqdm(total=episodes * len(mine), desc="demos", unit="ep")
        with ExpertRollouts(cameras, image_size, steps_after_success, out.workers, action_noise, crop) as experts:
            for task in mine:
                kept = sum(1 for s in staged.sources if s.startswith(f"{task}/"))
                bar.update(min(kept, episodes))
                report.dropped[task] = []
                seeds = [s for s in range(seed, seed + max_attempts_factor * episodes)
                         if not staged.has(f"{task}/seed={s}")]
                rollouts = experts.rollouts(task, seeds)
                try:
                    for s, frames, solved in rollouts:
                        if kept >= episodes:
                            break
                        if not solved:
                            report.dropped[task].append(s)
                            if not keep_failures:
                                continue
                        for frame in frames:
                            frame["task"] = task_descriptions()[task]
                        report.frames += staged.add_episode(f"{task}/seed={s}", iter(frames))
                        kept += 1
                        bar.update(1)
                finally:
                    rollouts.close()
                report.episodes[task] = kept
                if kept < episodes:
                    log.warning("%s: only %d of %d episodes succeeded within %d seeds", task, kept, episodes,
                                max_attempts_factor * episodes)
        bar.close()
    report.seconds = time.perf_counter() - start
    return report


def build_parser() -> argparse.ArgumentParser:
    """The command line of `videoglue-metaworld-demos` (every flag with its help text)."""
    parser = argparse.ArgumentParser(prog="videoglue-metaworld-demos", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tasks", required=True, help="comma list of Meta-World v3 tasks, e.g. door-open-v3,push-v3")
    parser.add_argument("--episodes", type=int, required=True, help="successful episodes per task")
    parser.add_argument("--cameras", default=DEFAULT_CAMERA, help="comma list of cameras (default: %(default)s; AVDC "
                        "used corner,corner2,corner3)")
    parser.add_argument("--seed", type=int, default=0, help="first env seed; each attempt uses the next one "
                        "(default: %(default)s)")
    parser.add_argument("--steps-after-success", type=int, default=STEPS_AFTER_SUCCESS,
                        help="frames recorded after the task is first solved (default: %(default)s)")
    parser.add_argument("--keep-failures", action="store_true", help="also keep episodes that did not succeed")
    parser.add_argument("--action-noise", type=float, default=0.0,
                        help="std of Gaussian noise added to the executed hand motion (x, y, z; the recorded action "
                        "stays the expert's), so the demos show recoveries (DART; default: %(default)s, none)")
    parser.add_argument("--crop", help="top,left,side: record this square window of each camera's frame, fractions of "
                        "the frame, at --size (rendered at size / side: more pixels on the workspace; default: the "
                        "whole frame)")
    add_output_arguments(parser, reads_inputs=False)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.episodes < 1:
        parser.error("--episodes must be at least 1")
    if args.action_noise < 0:
        parser.error("--action-noise must be >= 0")
    try:
        tasks, cameras = parse_tasks(args.tasks, "--tasks"), parse_cameras(args.cameras, "--cameras")
        crop = None if args.crop is None else parse_crop(args.crop, "--crop")
    except ValueError as err:
        parser.error(str(err))
    work = partial(generate_demos, tasks, args.episodes, cameras=cameras, seed=args.seed,
                   steps_after_success=args.steps_after_success, keep_failures=args.keep_failures,
                   action_noise=args.action_noise, crop=crop)
    return run("videoglue-metaworld-demos", work, args)


if __name__ == "__main__":
    raise SystemExit(main())
