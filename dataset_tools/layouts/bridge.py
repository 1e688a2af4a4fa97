"""Bridge V2 raw trajectories (as the Bridge robot stack records them) -> episodes.

A trajectory is a folder `traj<N>/` holding `images0..3/im_<t>.jpg` (one folder per camera, 640 x 480 as
recorded; `depth_images*` are not cameras), `obs_dict.pkl` (a dict with `state`, `full_state`: one row per image,
and `time_stamp`: a list with one entry per image), `policy_out.pkl` (a list of one dict per transition, one fewer
than images, with `actions` (7,) and the robot transforms; the last one can be a zero action with identity
transforms; older data stores plain arrays) and `lang.txt` (the instruction on the first line, optionally followed
by an annotator's "confidence: ..." line; a missing or empty file means action-only data). `agent_data.pkl` (ROS
messages) is never read; the pickles are read without running code (`dataset_tools.safe_pickle`). Trajectory
folders are found wherever they are below the input: in BridgeData's release layout
`<...>/<YYYY-MM-DD_HH-MM-SS>/raw/traj_group*/traj*/`, or a user's own flat folder of `traj0/`, `traj1/`, ...

Frame t of an episode pairs image t and state t with action t; the last image, which has no action, is dropped,
as in BridgeData's own conversion. Data collected before 2021-07-23 has one step of camera latency: as its authors
do, such trajectories drop their first observation (image and state) and their last action, so image t + 1 is
paired with action t. The date comes from the folder above `raw/` in the release layout (it must parse there); a
trajectory outside that layout has no date and is taken as recorded after the fix. Cameras: by default those every
trajectory has (`images0` always); state is `full_state`. Bridge V2 runs at 5 Hz.
"""
import os
import re
from collections.abc import Iterable
from dataclasses import dataclass
from datetime import datetime
from functools import partial
from pathlib import Path

import numpy as np

from dataset_tools.episode import Episode, drop_last_frame_for_actions
from dataset_tools.errors import ConversionError, SourceError
from dataset_tools.layouts.base import LayoutOptions, Listing
from dataset_tools.layouts.files import as_matrix, first_file, numbered_files, read_rgb_sequence
from dataset_tools.loading import Skipped, Source
from dataset_tools.safe_pickle import load_pickle
from dataset_tools.sharding import natural_key
from lerobot_videoglue.keys import STATE_KEY, camera_keys

BRIDGE_FPS = 5
LATENCY_FIXED_ON = datetime(2021, 7, 23)
DATE_FORMAT = "%Y-%m-%d_%H-%M-%S"
_TRAJECTORY = re.compile(r"traj\d+")
CAMERA_NAME = re.compile(r"images\d+")  # images0, images1, ...: not depth_images0


@dataclass(frozen=True)
class BridgeTrajectory(Source):
    """One `traj*` folder; `cameras` are the image folders to read, `latency_shift` applies before 2021-07-23."""

    cameras: tuple[str, ...]
    task: str
    latency_shift: bool


def list_episodes(input_dir: Path, options: LayoutOptions) -> Listing:
    """Every trajectory under `input_dir` (sorted by relative path), with the problems found while listing.

    Raises:
        ConversionError: no trajectory folder under `input_dir` (naming what was expected), or no common camera.
    """
    folders = find_trajectories(input_dir)
    if not folders:
        hint = "; it holds out.npy files: pass --layout bridge-numpy" if first_file(input_dir, "out.npy") else ""
        raise ConversionError(f"{input_dir}: no Bridge trajectories under it; expected traj<N>/ folders holding "
                              f"images0/im_0.jpg ... and obs_dict.pkl (BridgeData raw: <date>/raw/traj_group*/traj*/, "
                              f"or a flat folder of traj*/){hint}")
    found = {folder: _cameras(folder) for folder in folders}
    cameras = options.cameras or _common_cameras(found.values(), input_dir)
    keep_unlabelled = (options.unlabelled or "keep") == "keep"
    entries: list[Source | Skipped] = []
    undated = 0
    for folder in folders:
        source_id, path = folder.relative_to(input_dir).as_posix(), str(folder)
        missing = [c for c in cameras if c not in found[folder]]
        in_release_layout = folder.parent.name.startswith("traj_group") and folder.parents[1].name == "raw"
        date = _collection_date(folder) if in_release_layout else None
        undated += not in_release_layout
        task = read_instruction(folder / "lang.txt")
        if missing:
            entries.append(Skipped(source_id, path, f"no {missing} (it has {sorted(found[folder])})"))
        elif in_release_layout and date is None:
            entries.append(Skipped(source_id, path, f"cannot tell the collection date: {folder.parents[2].name!r} "
                                                    f"is not {DATE_FORMAT}"))
        elif not task and not keep_unlabelled:
            entries.append(Skipped(source_id, path, "no language label (--unlabelled drop)", filtered=True))
        else:
            entries.append(BridgeTrajectory(source_id, path, tuple(cameras), task,
                                            date is not None and date < LATENCY_FIXED_ON))
    undated_note = (f"{undated} trajectories outside <date>/raw/traj_group*/: no date, read as recorded after "
                    f"{LATENCY_FIXED_ON:%Y-%m-%d} (no latency shift)")
    notes = [undated_note] if undated else []
    return Listing(entries, partial(read_trajectory, options=options), BRIDGE_FPS, robot_type="widowx", notes=notes)


def find_trajectories(input_dir: Path) -> list[Path]:
    """The `traj<N>` folders below `input_dir` that hold an `obs_dict.pkl` or an `images<N>` folder, sorted by
    relative path (natural order)."""
    found = []
    for folder, subfolders, files in os.walk(input_dir):
        subfolders[:] = [name for name in subfolders if not name.startswith(".")]
        here = Path(folder)
        has_cameras = "obs_dict.pkl" in files or any(map(CAMERA_NAME.fullmatch, subfolders))
        if _TRAJECTORY.fullmatch(here.name) and has_cameras:
            found.append(here)
            subfolders[:] = []  # no trajectory inside a trajectory; its image folders hold thousands of files
    return sorted(found, key=lambda p: natural_key(p.relative_to(input_dir).as_posix()))


def read_trajectory(traj: BridgeTrajectory, options: LayoutOptions) -> Episode:
    """Read one trajectory: {observation.images.<camera>: (T, H, W, 3) uint8, observation.state: (T, D),
    action: (T, 7)} with T = images - 1 (images - 2 with the latency shift), or all images without actions.

    Raises:
        SourceError: missing or undecodable images, cameras with different frame counts, a state or action count
            that does not match the images, or unreadable pickles.
    """
    folder = Path(traj.path)
    arrays = {camera_keys(camera).image: read_rgb_sequence(numbered_files(folder / camera, r"im_(\d+)\.jpg"))
              for camera in traj.cameras}
    counts = {key: len(images) for key, images in arrays.items()}
    if len(set(counts.values())) != 1:
        raise SourceError(folder, f"cameras have different frame counts {counts}")
    n = len(next(iter(arrays.values())))
    arrays[STATE_KEY] = _state(folder / "obs_dict.pkl", options.state_key, n, options.allow_pickle)
    if not options.actions:
        return Episode(traj.source_id, traj.path, traj.task, arrays)
    actions = _actions(folder / "policy_out.pkl", options.allow_pickle)
    if len(actions) != n - 1:
        raise SourceError(folder / "policy_out.pkl", f"{len(actions)} actions for {n} images (expected {n - 1})")
    if traj.latency_shift:
        arrays = {key: values[1:] for key, values in arrays.items()}
        actions = actions[:-1]
    drop_last_frame_for_actions(arrays, actions, folder)
    return Episode(traj.source_id, traj.path, traj.task, arrays)


def read_instruction(path: Path) -> str:
    """The instruction in a `lang.txt`: its first line that is not a "confidence" score; "" if there is none."""
    if not path.is_file():
        return ""
    lines = [line.strip() for line in path.read_text(encoding="utf-8", errors="replace").splitlines()]
    return next((line for line in lines if line and "confidence" not in line), "")


def _cameras(folder: Path) -> set[str]:
    return {p.name for p in folder.iterdir() if p.is_dir() and CAMERA_NAME.fullmatch(p.name)}


def _common_cameras(found: Iterable[set[str]], input_dir: Path) -> list[str]:
    common = set.intersection(*found)
    if not common:
        raise ConversionError(f"{input_dir}: no camera folder (images0...) is in every trajectory; choose with "
                              f"--cameras")
    return sorted(common, key=natural_key)


def _collection_date(folder: Path) -> datetime | None:
    try:
        return datetime.strptime(folder.parents[2].name, DATE_FORMAT)
    except ValueError:
        return None


def _state(path: Path, key: str, images: int, allow_pickle: bool) -> np.ndarray:
    """The (images, D) `key` rows of an `obs_dict.pkl`, checked against the image count (and its `time_stamp` list)."""
    obs = load_pickle(path, allow_pickle=allow_pickle)
    if not isinstance(obs, dict) or key not in obs:
        raise SourceError(path, f"no {key!r} in it (keys: {sorted(obs) if isinstance(obs, dict) else type(obs)})")
    state = as_matrix(obs[key], path, key)
    if len(state) != images:
        raise SourceError(path, f"{len(state)} {key} rows for {images} images")
    stamps = obs.get("time_stamp")
    if stamps is not None and len(stamps) != images:
        raise SourceError(path, f"{len(stamps)} time_stamp entries for {images} images")
    return state


def _actions(path: Path, allow_pickle: bool) -> np.ndarray:
    steps = load_pickle(path, allow_pickle=allow_pickle)
    if isinstance(steps, list) and steps and isinstance(steps[0], dict):
        if any("actions" not in step for step in steps):
            raise SourceError(path, "a step has no 'actions'")
        steps = [step["actions"] for step in steps]
    return as_matrix(steps, path, "actions")
