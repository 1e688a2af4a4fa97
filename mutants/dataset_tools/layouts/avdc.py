"""AVDC's released dataset layout -> episodes: `<root>/<task>/<camera>/<episode>/<frame>.png`.

Frames are numbered 0..N-1 and sorted by number (10.png after 9.png). The task folder name is the task text with
hyphens as spaces ("door-open" -> "door open"). One episode per (task, episode folder), with every camera as its
own image key `observation.images.<camera>`; by default the cameras every task has.

Actions, when present, come from an `action.pkl`: either `<task>/<camera>/action.pkl`, a pickled list with one
(N_i - 1, 4) array per episode of that task and camera (entry i for episode folder i), or a per-episode
`<task>/<camera>/<episode>/action.pkl` holding one (N - 1, 4) array. Frame t pairs with action t and the final
frame, which has no action, is dropped. Cameras of one episode must agree on frame count and actions. Without any
`action.pkl` the episode is actionless and keeps every frame. Meta-World runs at 80 Hz (one frame per env step).
"""

from collections.abc import Iterable
from dataclasses import dataclass
from functools import lru_cache, partial
from pathlib import Path
from typing import Any

import numpy as np

from dataset_tools.episode import IMAGE_PREFIX, Episode, drop_last_frame_for_actions
from dataset_tools.errors import ConversionError, SourceError
from dataset_tools.layouts.base import LayoutOptions, Listing
from dataset_tools.layouts.files import as_matrix, numbered_files, read_pickle, read_rgb_sequence
from dataset_tools.loading import Skipped, Source
from dataset_tools.sharding import natural_key

AVDC_FPS = 80


@dataclass(frozen=True)
class AvdcEpisode(Source):
    """Episode folder `episode` of task folder `task_dir`, read from every camera in `cameras`."""

    task_dir: str
    episode: str
    cameras: tuple[str, ...]
    task: str


def list_episodes(input_dir: Path, options: LayoutOptions) -> Listing:
    """Every (task, episode) under `input_dir`, sorted by task then episode number.

    Raises:
        ConversionError: no task folders, or no camera that every task has.
    """
    tasks = _subfolders(input_dir) if input_dir.is_dir() else []
    if not tasks:
        raise ConversionError(f"{input_dir}: no <task>/<camera>/<episode>/<frame>.png folders under it")
    cameras = list(options.cameras or _common_cameras(tasks, input_dir))
    entries: list[Source | Skipped] = []
    for task_dir in tasks:
        episodes: dict[str, set[str]] = {}
        for camera in cameras:
            for folder in _subfolders(task_dir / camera) if (task_dir / camera).is_dir() else []:
                episodes.setdefault(folder.name, set()).add(camera)
        for episode in sorted(episodes, key=natural_key):
            source_id = f"{task_dir.name}/{episode}"
            missing = [c for c in cameras if c not in episodes[episode]]
            if missing:
                entries.append(Skipped(source_id, str(task_dir / missing[0] / episode), "missing folder; this "
                                       f"episode has cameras {sorted(episodes[episode])}, the dataset {cameras}"))
                continue
            entries.append(AvdcEpisode(source_id, str(task_dir / cameras[0] / episode), str(task_dir), episode,
                                       tuple(cameras), task_dir.name.replace("-", " ")))
    return Listing(entries, partial(read_episode, options=options), AVDC_FPS, robot_type="sawyer")


def read_episode(ref: AvdcEpisode, options: LayoutOptions) -> Episode:
    """Read the frames of every camera, {observation.images.<camera>: (T, H, W, 3) uint8}, plus `action` (T, 4)
    when an `action.pkl` has this episode's actions (T = N - 1), else all N frames.

    Raises:
        SourceError: frames not numbered 0..N-1, undecodable PNGs, cameras with different frame counts or
            actions, or an action count that is not N - 1.
    """
    task_dir = Path(ref.task_dir)
    arrays = {f"{IMAGE_PREFIX}{c}": read_rgb_sequence(numbered_files(task_dir / c / ref.episode, r"(\d+)\.png"))
              for c in ref.cameras}
    counts = {camera: len(arrays[f"{IMAGE_PREFIX}{camera}"]) for camera in ref.cameras}
    if len(set(counts.values())) != 1:
        raise SourceError(ref.path, f"cameras have different frame counts {counts}")
    if not options.actions:
        return Episode(ref.source_id, ref.path, ref.task, arrays)
    actions = {camera: a for camera in ref.cameras if (a := _actions(task_dir / camera, ref.episode)) is not None}
    if actions:
        first = next(iter(actions.values()))
        differ = [c for c, a in actions.items() if a.shape != first.shape or not np.allclose(a, first)]
        if differ:
            raise SourceError(ref.path, f"cameras {sorted(actions)} have different actions; convert one camera at "
                                        f"a time with --cameras")
        drop_last_frame_for_actions(arrays, first, task_dir / next(iter(actions)) / ref.episode)
    return Episode(ref.source_id, ref.path, ref.task, arrays)


def _actions(camera_dir: Path, episode: str) -> np.ndarray | None:
    """This episode's (N - 1, D) actions from a per-episode or per-camera `action.pkl`; None if neither exists."""
    own = camera_dir / episode / "action.pkl"
    if own.is_file():
        return as_matrix(read_pickle(own), own, "actions")
    shared = camera_dir / "action.pkl"
    if not shared.is_file():
        return None
    entries = _action_list(shared)
    index = int(episode) if episode.isdigit() else -1
    if not isinstance(entries, list | tuple) or not 0 <= index < len(entries):
        count = len(entries) if isinstance(entries, list | tuple) else type(entries).__name__
        raise SourceError(shared, f"expected a list with an entry for episode folder {episode!r}, it has {count}")
    return as_matrix(entries[index], shared, f"entry {index}")


@lru_cache(maxsize=8)
def _action_list(path: Path) -> Any:
    return read_pickle(path)


def _subfolders(folder: Path) -> list[Path]:
    return sorted((p for p in folder.iterdir() if p.is_dir() and not p.name.startswith(".")),
                  key=lambda p: natural_key(p.name))


def _common_cameras(tasks: Iterable[Path], input_dir: Path) -> list[str]:
    common = set.intersection(*({p.name for p in _subfolders(task)} for task in tasks))
    if not common:
        raise ConversionError(f"{input_dir}: no camera folder is in every task folder; choose with --cameras")
    return sorted(common, key=natural_key)
