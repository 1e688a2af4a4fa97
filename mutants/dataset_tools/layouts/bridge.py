"""Bridge V2 raw trajectories -> episodes.

Layout: `<...>/<YYYY-MM-DD_HH-MM-SS>/raw/traj_group*/traj*/` holding `images0..3/im_<t>.jpg` (one folder per
camera), `obs_dict.pkl` (`state`, `full_state`, `time_stamp`: one row per image), `policy_out.pkl` (a list of
dicts with `actions`, or of arrays: one action per transition, so one fewer than images) and `lang.txt` (the
instruction on the first line; lines with "confidence" are annotator scores, not instructions; a missing or empty
file means action-only data).

Frame t of an episode pairs image t and state t with action t; the last image, which has no action, is dropped,
as in BridgeData's own conversion. Data collected before 2021-07-23 has one step of camera latency: as its authors
do, such trajectories drop their first observation (image and state) and their last action, so image t + 1 is
paired with action t. Cameras: by default those every trajectory has (`images0` always); state is `full_state`.
Bridge V2 runs at 5 Hz.
"""

from collections.abc import Iterable
from dataclasses import dataclass
from datetime import datetime
from functools import partial
from pathlib import Path

import numpy as np

from dataset_tools.episode import IMAGE_PREFIX, Episode, drop_last_frame_for_actions
from dataset_tools.errors import ConversionError, SourceError
from dataset_tools.layouts.base import LayoutOptions, Listing
from dataset_tools.layouts.files import as_matrix, numbered_files, read_pickle, read_rgb_sequence
from dataset_tools.loading import Skipped, Source
from dataset_tools.sharding import natural_key

BRIDGE_FPS = 5
LATENCY_FIXED_ON = datetime(2021, 7, 23)
DATE_FORMAT = "%Y-%m-%d_%H-%M-%S"


@dataclass(frozen=True)
class BridgeTrajectory(Source):
    """One `traj*` folder; `cameras` are the image folders to read, `latency_shift` applies before 2021-07-23."""

    cameras: tuple[str, ...]
    task: str
    latency_shift: bool


def list_episodes(input_dir: Path, options: LayoutOptions) -> Listing:
    """Every trajectory under `input_dir` (sorted by relative path), with the problems found while listing."""
    folders = sorted((p for p in input_dir.glob("**/raw/traj_group*/traj*") if p.is_dir()),
                     key=lambda p: natural_key(p.relative_to(input_dir).as_posix()))
    if not folders:
        raise ConversionError(f"{input_dir}: no Bridge trajectories (<date>/raw/traj_group*/traj*/) under it")
    found = {folder: _cameras(folder) for folder in folders}
    cameras = options.cameras or _common_cameras(found.values(), input_dir)
    keep_unlabelled = (options.unlabelled or "keep") == "keep"
    entries: list[Source | Skipped] = []
    for folder in folders:
        source_id, path = folder.relative_to(input_dir).as_posix(), str(folder)
        missing = [c for c in cameras if c not in found[folder]]
        date = _collection_date(folder)
        task = read_instruction(folder / "lang.txt")
        if missing:
            entries.append(Skipped(source_id, path, f"no {missing} (it has {sorted(found[folder])})"))
        elif date is None:
            entries.append(Skipped(source_id, path, f"cannot tell the collection date: {folder.parents[2].name!r} "
                                                    f"is not {DATE_FORMAT}"))
        elif not task and not keep_unlabelled:
            entries.append(Skipped(source_id, path, "no language label (--unlabelled drop)", filtered=True))
        else:
            entries.append(BridgeTrajectory(source_id, path, tuple(cameras), task, date < LATENCY_FIXED_ON))
    return Listing(entries, partial(read_trajectory, options=options), BRIDGE_FPS, robot_type="widowx")


def read_trajectory(traj: BridgeTrajectory, options: LayoutOptions) -> Episode:
    """Read one trajectory: {observation.images.<camera>: (T, H, W, 3) uint8, observation.state: (T, D),
    action: (T, 7)} with T = images - 1 (images - 2 with the latency shift), or all images without actions.

    Raises:
        SourceError: missing or undecodable images, cameras with different frame counts, a state or action count
            that does not match the images, or unreadable pickles.
    """
    folder = Path(traj.path)
    arrays = {}
    for camera in traj.cameras:
        arrays[f"{IMAGE_PREFIX}{camera}"] = read_rgb_sequence(numbered_files(folder / camera, r"im_(\d+)\.jpg"))
    counts = {key: len(images) for key, images in arrays.items()}
    if len(set(counts.values())) != 1:
        raise SourceError(folder, f"cameras have different frame counts {counts}")
    n = len(next(iter(arrays.values())))
    state = _state(folder / "obs_dict.pkl", options.state_key)
    if len(state) != n:
        raise SourceError(folder / "obs_dict.pkl", f"{len(state)} {options.state_key} rows for {n} images")
    arrays["observation.state"] = state
    if not options.actions:
        return Episode(traj.source_id, traj.path, traj.task, arrays)
    actions = _actions(folder / "policy_out.pkl")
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
    return {p.name for p in folder.iterdir() if p.is_dir() and p.name.startswith("images") and p.name[6:].isdigit()}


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


def _state(path: Path, key: str) -> np.ndarray:
    obs = read_pickle(path)
    if not isinstance(obs, dict) or key not in obs:
        raise SourceError(path, f"no {key!r} in it (keys: {sorted(obs) if isinstance(obs, dict) else type(obs)})")
    return as_matrix(obs[key], path, key)


def _actions(path: Path) -> np.ndarray:
    steps = read_pickle(path)
    if isinstance(steps, list) and steps and isinstance(steps[0], dict):
        if any("actions" not in step for step in steps):
            raise SourceError(path, "a step has no 'actions'")
        steps = [step["actions"] for step in steps]
    return as_matrix(steps, path, "actions")
