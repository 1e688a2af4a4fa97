"""`videoglue-metaworld-demos`: scripted Meta-World expert demonstrations -> LeRobotDataset v3.

Each frame holds, for every camera, the keys the `metaworld_rgbd` env returns (RGB video, depth, object mask,
camera matrix) plus `observation.state`, the expert's `action`, `next.reward`, `next.success` and the task
instruction as `task`. Only successful episodes are kept unless `keep_failures`; failed seeds are reported.
"""

import argparse
import logging
import time
from dataclasses import dataclass, field
from pathlib import Path

from tqdm import tqdm

from dataset_tools.cli import setup_console_output
from dataset_tools.episode import IMAGE_NAMES
from dataset_tools.expert_rollouts import ExpertRollouts
from dataset_tools.staging import StagedDataset
from dataset_tools.writer import push_to_hub
from lerobot_videoglue.envs.keys import STATE_KEY, camera_keys
from lerobot_videoglue.envs.metaworld_rgbd import META_WORLD_FPS
from lerobot_videoglue.envs.metaworld_tasks import parse_cameras, parse_tasks, task_descriptions

log = logging.getLogger("videoglue-metaworld-demos")


def demo_features(cameras: list[str], image_size: int) -> dict[str, dict]:
    """LeRobot features of a demo dataset; depth is LeRobot depth video (metres), masks lossless uint16 images."""
    s = image_size
    features: dict[str, dict] = {}
    for cam in cameras:
        keys = camera_keys(cam)
        features[keys.image] = {"dtype": "video", "shape": (s, s, 3), "names": IMAGE_NAMES}
        features[keys.depth] = {"dtype": "video", "shape": (s, s, 1), "names": IMAGE_NAMES, "info": {"is_depth_map": True}}
        features[keys.object_mask] = {"dtype": "image", "shape": (s, s, 1), "names": IMAGE_NAMES}
        features[keys.camera_matrix] = {"dtype": "float32", "shape": (3, 4), "names": ["row", "col"]}
    features[STATE_KEY] = {"dtype": "float32", "shape": (4,), "names": ["x", "y", "z", "gripper"]}
    features["action"] = {"dtype": "float32", "shape": (4,), "names": ["dx", "dy", "dz", "gripper"]}
    features["next.reward"] = {"dtype": "float32", "shape": (1,), "names": None}
    features["next.success"] = {"dtype": "bool", "shape": (1,), "names": None}
    return features


@dataclass
class DemoReport:
    """What a run wrote: episodes and frames per task, dropped (failed) seeds, wall time."""

    episodes: dict[str, int] = field(default_factory=dict)
    frames: int = 0
    dropped: dict[str, list[int]] = field(default_factory=dict)
    seconds: float = 0.0

    @property
    def frames_per_second(self) -> float:
        return self.frames / self.seconds if self.seconds > 0 else 0.0


def generate_demos(
    tasks: list[str],
    episodes: int,
    root: Path,
    cameras: list[str] = ("corner2",),
    image_size: int = 128,
    repo_id: str = "local/metaworld_demos",
    seed: int = 0,
    max_attempts_factor: int = 3,
    steps_after_success: int = 10,
    keep_failures: bool = False,
    overwrite: bool = False,
    resume: bool = False,
    workers: int = 0,
) -> DemoReport:
    """Write `episodes` expert demos of every task to a LeRobotDataset at `root`.

    Seeds `seed, seed + 1, ...` are tried per task until `episodes` succeed (or were kept, with `keep_failures`),
    at most `max_attempts_factor * episodes` seeds. With `resume`, seeds already in the dataset are skipped.
    `workers` processes render episodes while this one writes (0: render here); the dataset is the same either way.
    """
    cameras = list(cameras)
    report = DemoReport()
    start = time.perf_counter()
    features = demo_features(cameras, image_size)
    with StagedDataset(root, repo_id, META_WORLD_FPS, features, overwrite=overwrite, resume=resume,
                       robot_type="sawyer") as out:
        bar = tqdm(total=episodes * len(tasks), desc="demos", unit="ep")
        with ExpertRollouts(cameras, image_size, steps_after_success, workers) as experts:
            for task in tasks:
                kept = sum(1 for s in out.sources if s.startswith(f"{task}/"))
                bar.update(min(kept, episodes))
                report.dropped[task] = []
                seeds = [s for s in range(seed, seed + max_attempts_factor * episodes)
                         if not out.has(f"{task}/seed={s}")]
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
                        report.frames += out.add_episode(f"{task}/seed={s}", iter(frames))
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


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="videoglue-metaworld-demos", description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", required=True, help="comma list of Meta-World v3 tasks, e.g. door-open-v3,push-v3")
    parser.add_argument("--episodes", type=int, required=True, help="successful episodes per task")
    parser.add_argument("--cameras", default="corner2", help="comma list; AVDC used corner,corner2,corner3")
    parser.add_argument("--image-size", type=int, default=128)
    parser.add_argument("--root", type=Path, required=True, help="output dataset folder (must not exist)")
    parser.add_argument("--repo-id", default=None, help="dataset id (default: local/<root folder name>)")
    parser.add_argument("--seed", type=int, default=0, help="first env seed; each attempt uses the next one")
    parser.add_argument("--steps-after-success", type=int, default=10, help="frames recorded after success")
    parser.add_argument("--workers", type=int, default=0, help="processes rendering episodes while the main one "
                        "writes (0: render in the main process; use cores - 1 on bigger machines)")
    parser.add_argument("--keep-failures", action="store_true", help="also keep episodes that did not succeed")
    existing = parser.add_mutually_exclusive_group()
    existing.add_argument("--overwrite", action="store_true", help="replace an existing dataset at --root")
    existing.add_argument("--resume", action="store_true", help="continue an interrupted run or append seeds")
    parser.add_argument("--push-to-hub", default=None, metavar="REPO", help="upload to this Hub dataset repo")
    args = parser.parse_args(argv)
    setup_console_output()
    if args.episodes < 1:
        parser.error("--episodes must be at least 1")
    try:
        tasks, cameras = parse_tasks(args.tasks, "--tasks"), parse_cameras(args.cameras, "--cameras")
    except ValueError as err:
        parser.error(str(err))
    try:
        report = generate_demos(
            tasks, args.episodes, args.root, cameras, args.image_size, args.repo_id or f"local/{args.root.name}",
            args.seed, steps_after_success=args.steps_after_success, keep_failures=args.keep_failures,
            overwrite=args.overwrite, resume=args.resume, workers=args.workers,
        )
    except FileExistsError as err:
        parser.error(str(err))
    dropped = sum(len(v) for v in report.dropped.values())
    log.info("episodes %s | frames %d | dropped (failed) %d %s | %.1f s | %.1f frames/s",
             report.episodes, report.frames, dropped, {k: v for k, v in report.dropped.items() if v},
             report.seconds, report.frames_per_second)
    if args.push_to_hub:
        push_to_hub(args.root, args.push_to_hub)


if __name__ == "__main__":
    main()
