"""Training pairs for a flow network: Meta-World renders whose flow is exact.

A scene is one (task, camera, seed): the env reset from the seed, optionally perturbed (every free joint, the loose
objects, moved up to `OBJECT_SHIFT_M` in x and y, then a few random arm actions), and the scripted expert rolled
forward from there; the frames kept are AVDC's 8 (`avdc_frame_steps`), so consecutive pairs have the strides a video
model's frames have. With `both_ways`, each scene's video played backwards follows it as a scene of its own: the
pairs the plan's forward-backward check asks of the flow (frame k+1 back to frame k), which forward-only training
never shows it (the arm and the objects only ever move as the experts move them). The flow between them is the
simulator's (`ExpertVideo.true_flows_and_visibility`: depth, segmentation and every body's pose), with the pixels
the next frame does not show (out of frame, or hidden behind another surface) marked not visible. Only cameras fixed
in the world (`FIXED_CAMERAS`) are used: the flow of a moving camera's static scene is not modelled.

Scenes of one task are stored together in `<folder>/<task>.npz` (written whole to a temporary file, then moved
into place, and read back without pickle), so an interrupted generation resumes at the first missing task.
"""

import logging
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from lerobot_videoglue.atomic_files import replace_atomically
from lerobot_videoglue.envs.metaworld_oracle import avdc_frame_steps, expert_video
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
from lerobot_videoglue.envs.metaworld_tasks import FIXED_CAMERAS

log = logging.getLogger(__name__)

ARM_STEPS_MAX = 15  # random arm actions before the expert takes over, at most
OBJECT_SHIFT_M = 0.02  # each free joint (a loose object) moves up to this far in x and y
_ARRAYS = ("frames", "flows", "visible", "object_mask", "cameras", "seeds", "reversed")


@dataclass
class ScenePairs:
    """Scenes of one task with their exact flows.

    Attributes:
        frames: (S, F, H, W, 3) uint8, the F kept frames of each of S scenes.
        flows: (S, F-1, H, W, 2) float32 pixels from frame k to k+1 (see `correspondence.flow`).
        visible: (S, F-1, H, W) bool, the pixels of frame k that frame k+1 shows where their flow lands.
        object_mask: (S, F, H, W) bool, the task object's pixels.
        cameras: (S,) camera name of each scene; seeds: (S,) env seed of each scene.
        reversed: (S,) bool, the scenes that are the video before them played backwards.
    """

    frames: np.ndarray
    flows: np.ndarray
    visible: np.ndarray
    object_mask: np.ndarray
    cameras: np.ndarray
    seeds: np.ndarray
    reversed: np.ndarray

    def __len__(self) -> int:
        return len(self.frames)

    @property
    def num_pairs(self) -> int:
        return int(np.prod(self.flows.shape[:2]))


def perturb_scene(env: MetaWorldRGBDEnv, rng: np.random.Generator) -> None:
    """Move every free joint (the scene's loose objects) up to `OBJECT_SHIFT_M` in x and y, then take
    1-`ARM_STEPS_MAX` random arm actions (the physics stays consistent: objects settle, the arm leaves its start
    pose)."""
    import mujoco

    model, data = env.sim.model, env.sim.data
    for joint in np.flatnonzero(model.jnt_type == mujoco.mjtJoint.mjJNT_FREE):
        address = model.jnt_qposadr[joint]
        data.qpos[address:address + 2] += rng.uniform(-OBJECT_SHIFT_M, OBJECT_SHIFT_M, 2)
    mujoco.mj_forward(model, data)
    for _ in range(int(rng.integers(1, ARM_STEPS_MAX + 1))):
        env.step_without_render(rng.uniform(-1.0, 1.0, 4))


def scene_pairs(env: MetaWorldRGBDEnv, cameras: Sequence[str], seeds: Sequence[int], perturb: bool,
                rng: np.random.Generator, both_ways: bool = False) -> ScenePairs:
    """One scene per (seed, camera) of `env`'s task: reset, perturb (if asked), expert video, exact flows; with
    `both_ways`, the video played backwards right after it."""
    out: dict[str, list[np.ndarray]] = {name: [] for name in _ARRAYS}
    for seed in seeds:
        for camera in cameras:
            env.reset_without_render(seed)
            if perturb:
                perturb_scene(env, rng)
            video = expert_video(env, avdc_frame_steps, camera, views=("rgb", "depth", "mask", "segmentation"),
                                 poses=True)
            for played, backwards in [(video, False), *([(video.reversed(), True)] if both_ways else [])]:
                flows, visible = played.true_flows_and_visibility()
                for name, value in (("frames", played.views["rgb"]), ("flows", flows), ("visible", visible),
                                    ("object_mask", played.views["mask"].astype(bool)), ("cameras", np.array(camera)),
                                    ("seeds", np.array(seed)), ("reversed", np.array(backwards))):
                    out[name].append(value)
    return ScenePairs(**{name: np.stack(values) for name, values in out.items()})


def save_scene_pairs(path: Path, pairs: ScenePairs) -> None:
    """Write `pairs` to `path` (.npz) through a temporary file, so `path` is never half-written."""
    replace_atomically(path, lambda tmp: np.savez_compressed(tmp, **{name: getattr(pairs, name) for name in _ARRAYS}))


def load_scene_pairs(path: Path) -> ScenePairs:
    """Read a file `save_scene_pairs` wrote (no pickle: a data file never runs code).

    Raises:
        ValueError: the file lacks one of the arrays, naming it and the file.
    """
    with np.load(path, allow_pickle=False) as stored:
        missing = [name for name in _ARRAYS if name not in stored.files]
        if missing:
            raise ValueError(f"{path}: not a flow-pairs file (missing {missing}); regenerate it")
        return ScenePairs(**{name: stored[name] for name in _ARRAYS})


def _holds_reversed(path: Path) -> bool:
    """Whether a pairs file holds backwards videos (reads that array alone)."""
    with np.load(path, allow_pickle=False) as stored:
        if "reversed" not in stored.files:
            raise ValueError(f"{path}: not a flow-pairs file (missing ['reversed']); regenerate it")
        return bool(stored["reversed"].any())


def generate_pairs(folder: Path, tasks: Sequence[str], seeds: Sequence[int], image_size: int = 128,
                   cameras: Sequence[str] = FIXED_CAMERAS, perturb: bool = True, rng_seed: int = 0,
                   both_ways: bool = False) -> list[Path]:
    """Write `<folder>/<task>.npz` for every task that does not have one yet; returns every task's file. With
    `both_ways`, every scene is followed by its video played backwards (`scene_pairs`).

    Each task's perturbations draw from `np.random.default_rng([rng_seed, crc32(task name)])`: a task's file is the
    same whatever else is generated with it, and a resumed generation writes what an uninterrupted one would.
    """
    folder.mkdir(parents=True, exist_ok=True)
    paths = [folder / f"{task}.npz" for task in tasks]
    todo = [(i, task) for i, (task, path) in enumerate(zip(tasks, paths, strict=True)) if not path.is_file()]
    seeds_of = {task: np.random.default_rng([rng_seed, zlib.crc32(task.encode())]) for _, task in todo}
    for path in paths:
        if path.is_file() and _holds_reversed(path) != both_ways:
            raise ValueError(f"{path}: made {'with' if not both_ways else 'without'} the backwards videos, asked "
                             f"{'with' if both_ways else 'without'}: use another folder")
    if len(todo) < len(tasks):
        log.info("flow pairs: %d of %d tasks already in %s", len(tasks) - len(todo), len(tasks), folder)
    for i, task in tqdm(todo, desc="flow pairs", unit="task"):
        env = MetaWorldRGBDEnv(task, cameras=list(cameras), image_size=image_size)
        try:
            pairs = scene_pairs(env, cameras, seeds, perturb, seeds_of[task], both_ways)
        finally:
            env.close()
        save_scene_pairs(paths[i], pairs)
    return paths
