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
from typing import Any

import numpy as np
from tqdm import tqdm

from dataset_tools.cli import setup_console_output
from dataset_tools.staging import StagedDataset
from dataset_tools.writer import push_to_hub
from lerobot_videoglue.envs.configuration_metaworld_rgbd import feature_keys
from lerobot_videoglue.envs.metaworld_rgbd import META_WORLD_FPS, MetaWorldRGBDEnv
from lerobot_videoglue.envs.metaworld_tasks import parse_cameras, parse_tasks

log = logging.getLogger("videoglue-metaworld-demos")
HWC = ["height", "width", "channels"]


def demo_features(cameras: list[str], image_size: int) -> dict[str, dict]:
    """LeRobot features of a demo dataset; depth is LeRobot depth video (metres), masks lossless uint16 images."""
    s = image_size
    features: dict[str, dict] = {}
    for cam in cameras:
        keys = feature_keys(cam)
        features[keys["image"]] = {"dtype": "video", "shape": (s, s, 3), "names": HWC}
        features[keys["depth"]] = {"dtype": "video", "shape": (s, s, 1), "names": HWC, "info": {"is_depth_map": True}}
        features[keys["object_mask"]] = {"dtype": "image", "shape": (s, s, 1), "names": HWC}
        features[keys["camera_matrix"]] = {"dtype": "float32", "shape": (3, 4), "names": ["row", "col"]}
    features["observation.state"] = {"dtype": "float32", "shape": (4,), "names": ["x", "y", "z", "gripper"]}
    features["action"] = {"dtype": "float32", "shape": (4,), "names": ["dx", "dy", "dz", "gripper"]}
    features["next.reward"] = {"dtype": "float32", "shape": (1,), "names": None}
    features["next.success"] = {"dtype": "bool", "shape": (1,), "names": None}
    return features


def expert_policy(task: str) -> Any:
    """Meta-World's scripted expert for a task (an object with `get_action(obs39) -> (4,)`)."""
    from metaworld.policies import ENV_POLICY_MAP

    return ENV_POLICY_MAP[task]()


def frame_from_observation(obs: dict[str, Any], cameras: list[str]) -> dict[str, Any]:
    """Env observation -> the dataset's observation features for one frame (no action, no task yet)."""
    frame: dict[str, Any] = {"observation.state": obs["agent_pos"].astype(np.float32)}
    for cam in cameras:
        keys = feature_keys(cam)
        frame[keys["image"]] = obs["pixels"][cam]
        frame[keys["depth"]] = obs[f"depth.{cam}"][..., None]
        frame[keys["object_mask"]] = obs[f"object_mask.{cam}"][..., None].astype(np.uint16)
        frame[keys["camera_matrix"]] = obs[f"camera_matrix.{cam}"]
    return frame


def record_episode(env: MetaWorldRGBDEnv, seed: int, steps_after_success: int) -> tuple[list[dict[str, Any]], bool]:
    """Roll out the expert from `reset(seed)`; frame t holds the observation before action t.

    The episode ends `steps_after_success` steps after the task is first solved, or at the env's episode length.
    Returns the frames and whether the task was solved.
    """
    policy = expert_policy(env.task)
    obs, _ = env.reset(seed=seed)
    frames: list[dict[str, Any]] = []
    solved_at: int | None = None
    for t in range(env._max_episode_steps):
        action = np.clip(policy.get_action(env.raw_observation), -1.0, 1.0).astype(np.float32)
        frame = frame_from_observation(obs, env.cameras)
        obs, reward, _, _, info = env.step(action)
        solved_at = t if solved_at is None and info["is_success"] else solved_at
        frame.update({"action": action, "next.reward": np.array([reward], np.float32),
                      "next.success": np.array([solved_at is not None])})
        frames.append(frame)
        if solved_at is not None and t - solved_at >= steps_after_success:
            break
    return frames, solved_at is not None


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
) -> DemoReport:
    """Write `episodes` expert demos of every task to a LeRobotDataset at `root`.

    Seeds `seed, seed + 1, ...` are tried per task until `episodes` succeed (or were kept, with `keep_failures`),
    at most `max_attempts_factor * episodes` seeds. With `resume`, seeds already in the dataset are skipped.
    """
    cameras = list(cameras)
    report = DemoReport()
    start = time.perf_counter()
    features = demo_features(cameras, image_size)
    with StagedDataset(root, repo_id, META_WORLD_FPS, features, overwrite=overwrite, resume=resume,
                       robot_type="sawyer") as out:
        bar = tqdm(total=episodes * len(tasks), desc="demos", unit="ep")
        for task in tasks:
            env = MetaWorldRGBDEnv(task, cameras=cameras, image_size=image_size)
            kept = sum(1 for s in out.sources if s.startswith(f"{task}/"))
            bar.update(min(kept, episodes))
            report.dropped[task] = []
            try:
                for s in range(seed, seed + max_attempts_factor * episodes):
                    if kept >= episodes:
                        break
                    source = f"{task}/seed={s}"
                    if out.has(source):
                        continue
                    frames, solved = record_episode(env, s, steps_after_success)
                    if not solved:
                        report.dropped[task].append(s)
                        if not keep_failures:
                            continue
                    for frame in frames:
                        frame["task"] = env.task_description
                    report.frames += out.add_episode(source, iter(frames))
                    kept += 1
                    bar.update(1)
            finally:
                env.close()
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
            overwrite=args.overwrite, resume=args.resume,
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
