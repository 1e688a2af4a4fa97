"""AVDC's released Meta-World data -> episodes: `<root>/<task>/<camera>/<episode>/<frame>.png` and `action.pkl`.

As released (flow-diffusion/AVDC, `datasets/metaworld/metaworld_dataset`): task folders ("door-open"; the task text
is the name with hyphens as spaces, as AVDC prompts it), camera folders (`corner`, `corner2`, `corner3`), episode
folders `000`, `001`, ... holding frames `00.png`, `01.png`, ..., `132.png` (320 x 240 RGB, sorted by number) and an
`action.pkl`: a Python list with one entry per episode folder of that camera, entry i being the N_i - 1 actions
(a list of (4,) float64 arrays) of episode folder i (the sample's list has 10 entries of 132 to 266 actions). Frame
t pairs with action t and the last frame, which has no action, is dropped; an episode without `action.pkl` (or
with `--no-actions`) keeps all its frames.

Cameras (`cameras_as`):
- "views" (default): the camera folders of a task show the same episodes. One episode per (task, episode folder)
  with a video `observation.images.<camera>` per camera (default: the cameras every task has); the cameras' frame
  counts and actions must agree.
- "episodes": each camera folder holds its own rollouts. One episode per (task, camera, episode folder), with one
  video `observation.images.main` (default: every camera folder).
Meta-World runs at 80 Hz (one frame per env step).
"""

from dataclasses import dataclass
from functools import partial
from pathlib import Path

import numpy as np

from dataset_tools.episode import Episode, drop_last_frame_for_actions
from dataset_tools.errors import ConversionError, SourceError
from dataset_tools.layouts.base import LayoutOptions, Listing
from dataset_tools.layouts.files import (
    as_matrix,
    first_file,
    numbered_files,
    read_rgb_sequence,
    subfolders,
)
from dataset_tools.loading import Skipped, Source
from dataset_tools.safe_pickle import load_pickle
from dataset_tools.sharding import natural_key
from lerobot_videoglue.envs.metaworld_tasks import META_WORLD_FPS
from lerobot_videoglue.keys import MAIN_CAMERA, camera_keys

EXPECTED = "<task>/<camera>/<episode>/<frame>.png (AVDC's Meta-World data, e.g. door-open/corner/000/00.png)"
FRAME_PATTERN = r"(\d+)\.png"
_VIEWS_HINT = "if the camera folders hold separate rollouts, convert them with --cameras-as episodes"


@dataclass(frozen=True)
class AvdcEpisode(Source):
    """Episode folder `episode` of task folder `task_dir`; `views` pairs each camera folder to read with the camera
    name of its video feature."""

    task_dir: str
    episode: str
    views: tuple[tuple[str, str], ...]
    task: str


def list_episodes(input_dir: Path, options: LayoutOptions) -> Listing:
    """Every (task, episode), or (task, camera, episode) with cameras_as="episodes", sorted in that order.

    Raises:
        ConversionError: a tree without the released shape (the message shows what it found), or no camera that every
            task has.
    """
    check_shape(input_dir)
    tasks = subfolders(input_dir)
    by_episode = options.cameras_as == "episodes"
    cameras = list(options.cameras or (_all_cameras(tasks) if by_episode else _common_cameras(tasks, input_dir)))
    entries: list[Source | Skipped] = []
    for task_dir in tasks:
        task = task_dir.name.replace("-", " ")
        folders = {camera: _episode_folders(task_dir / camera, entries) for camera in cameras}
        if by_episode:
            for camera, episodes in folders.items():
                entries += [AvdcEpisode(f"{task_dir.name}/{camera}/{ep}", str(task_dir / camera / ep), str(task_dir),
                                        ep, ((camera, MAIN_CAMERA),), task) for ep in episodes]
            continue
        for episode in sorted(set().union(*folders.values()), key=natural_key):
            source_id = f"{task_dir.name}/{episode}"
            missing = [c for c in cameras if episode not in folders[c]]
            if missing:
                entries.append(Skipped(source_id, str(task_dir / missing[0] / episode), f"missing folder: this "
                                       f"episode is only in cameras {[c for c in cameras if c not in missing]}; "
                                       f"{_VIEWS_HINT}"))
                continue
            entries.append(AvdcEpisode(source_id, str(task_dir / cameras[0] / episode), str(task_dir), episode,
                                       tuple((c, c) for c in cameras), task))
    note = (f"cameras as episodes ({', '.join(cameras)} -> {camera_keys(MAIN_CAMERA).image})" if by_episode
            else f"cameras as views ({', '.join(cameras)})")
    return Listing(entries, partial(read_episode, options=options), META_WORLD_FPS, robot_type="sawyer",
                   notes=[note])


def check_shape(input_dir: Path) -> None:
    """Raise `ConversionError` unless the first frame under `input_dir` sits at <task>/<camera>/<episode>/<N>.png."""
    example = first_file(input_dir, "*.png")
    if example is None:
        raise ConversionError(f"{input_dir}: no PNG frames under it; expected {EXPECTED}")
    parts = example.parts
    if len(parts) == 4 and parts[2] == "frames":
        raise ConversionError(f"{input_dir}: found {example}, AVDC's iTHOR layout (<target>/<episode>/frames/"
                              f"<frame>.png): pass --layout avdc-thor")
    if len(parts) != 4:
        raise ConversionError(f"{input_dir}: found {example}, expected {EXPECTED}"
                              + ("; --input is one level too deep" if len(parts) == 3 else ""))


def read_episode(ref: AvdcEpisode, options: LayoutOptions) -> Episode:
    """Read the frames of every view, {observation.images.<camera>: (T, H, W, 3) uint8}, plus `action` (T, 4) when
    the episode has an `action.pkl` (T = N - 1), else all N frames.

    Raises:
        SourceError: frames not numbered 0..N-1, undecodable PNGs, an `action.pkl` that is not AVDC's per-episode
            list or whose entry does not have N - 1 actions, or views with different frame counts or actions.
    """
    task_dir = Path(ref.task_dir)
    arrays = {camera_keys(name).image: read_rgb_sequence(numbered_files(task_dir / folder / ref.episode,
                                                                        FRAME_PATTERN))
              for folder, name in ref.views}
    counts = {folder: len(arrays[camera_keys(name).image]) for folder, name in ref.views}
    if len(set(counts.values())) != 1:
        raise SourceError(ref.path, f"cameras have different frame counts {counts}; {_VIEWS_HINT}")
    if not options.actions:
        return Episode(ref.source_id, ref.path, ref.task, arrays)
    frames = next(iter(counts.values()))
    actions = {folder: a for folder, _ in ref.views
               if (a := episode_actions(task_dir / folder / ref.episode, frames, options.allow_pickle)) is not None}
    if actions:
        first = next(iter(actions.values()))
        differ = [c for c, a in actions.items() if not np.array_equal(a, first)]
        if differ or len(actions) != len(ref.views):
            raise SourceError(ref.path, f"cameras {[f for f, _ in ref.views]} have different actions; {_VIEWS_HINT}")
        drop_last_frame_for_actions(arrays, first, task_dir / next(iter(actions)) / ref.episode)
    return Episode(ref.source_id, ref.path, ref.task, arrays)


def episode_actions(episode_dir: Path, frames: int, allow_pickle: bool = False) -> np.ndarray | None:
    """The (frames - 1, D) actions of an episode folder from its `action.pkl` (AVDC's list, entry = folder number,
    read by the restricted unpickler unless `allow_pickle`); None if the folder has no `action.pkl`.

    Raises:
        SourceError: not a list, a folder name that is not a number, no entry for it, or an entry whose length is
            not frames - 1 (naming both counts).
    """
    path = episode_dir / "action.pkl"
    if not path.is_file():
        return None
    entries = load_pickle(path, allow_pickle=allow_pickle)
    if not isinstance(entries, list):
        raise SourceError(path, f"expected AVDC's list with one action sequence per episode folder, found "
                                f"{type(entries).__name__}")
    if not episode_dir.name.isdigit():
        raise SourceError(path, f"episode folder {episode_dir.name!r} is not a number, so it has no entry in the list")
    index = int(episode_dir.name)
    if index >= len(entries):
        raise SourceError(path, f"the list has {len(entries)} entries, none for episode folder {episode_dir.name} "
                                f"(entry {index})")
    actions = as_matrix(entries[index], path, f"entry {index}")
    if len(actions) != frames - 1:
        raise SourceError(path, f"entry {index} has {len(actions)} actions but episode folder {episode_dir.name} "
                                f"has {frames} frames (expected {frames - 1}: one per transition)")
    return actions


def _episode_folders(camera_dir: Path, problems: list[Source | Skipped]) -> list[str]:
    """The episode folders of a camera folder; a camera folder without any is recorded as a problem."""
    episodes = [p.name for p in subfolders(camera_dir)]
    if camera_dir.is_dir() and not episodes:
        problems.append(Skipped(f"{camera_dir.parent.name}/{camera_dir.name}", str(camera_dir),
                                f"no episode folders in it; expected {EXPECTED}"))
    return episodes


def _all_cameras(tasks: list[Path]) -> list[str]:
    return sorted({p.name for task in tasks for p in subfolders(task)}, key=natural_key)


def _common_cameras(tasks: list[Path], input_dir: Path) -> list[str]:
    common = set.intersection(*({p.name for p in subfolders(task)} for task in tasks))
    if not common:
        raise ConversionError(f"{input_dir}: no camera folder is in every task folder; choose with --cameras")
    return sorted(common, key=natural_key)
