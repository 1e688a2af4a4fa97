"""BridgeData's numpy format, as AVDC trains on it -> episodes: `<...>/<task>/<train|val>/out.npy`.

Each `out.npy` (written by BridgeData's `bridgedata_raw_to_numpy.py`; AVDC's `datasets/bridge/numpy/bridge_data_v1/
berkeley/<scene>/<task>/<split>/out.npy`) is a pickled NumPy object array of trajectories, each a dict with
`observations` (a list of T dicts holding `images0`, `images1`, ... (128, 128, 3) uint8 and `state` (7,)),
`next_observations`, `actions` (a list of T (7,) arrays: action t is taken at observation t) and `terminals`. The
latency shift of old data is already applied. One episode per trajectory, the task being the task folder's name with
underscores as spaces (as AVDC reads it); cameras: those of the first trajectory unless chosen. Bridge runs at 5 Hz.

The trajectories are unpickled by the restricted reader (`dataset_tools.safe_pickle`: plain data and NumPy
arrays, no code runs); a file that needs other classes is refused unless `allow_pickle` (`--allow-pickle`). Listing
reads the files' headers (shape and dtype) and the first file's trajectories (for its cameras). A reader process
keeps the last file it read in memory (one file at a time).
"""

from dataclasses import dataclass
from functools import lru_cache, partial
from pathlib import Path
from typing import Any

import numpy as np

from dataset_tools.episode import Episode
from dataset_tools.errors import ConversionError, SourceError, reading
from dataset_tools.layouts.base import LayoutOptions, Listing
from dataset_tools.layouts.bridge import BRIDGE_FPS, CAMERA_NAME
from dataset_tools.layouts.files import as_matrix, first_file
from dataset_tools.loading import Source
from dataset_tools.safe_pickle import load_npy, npy_header
from dataset_tools.sharding import natural_key
from lerobot_videoglue.keys import STATE_KEY, camera_keys

EXPECTED = "<task>/<train|val>/out.npy (BridgeData's numpy format, e.g. put_banana_in_pot_or_pan/val/out.npy)"
SPLITS = ("train", "val")
_TRAJECTORY = "a dict with 'observations' (a list of dicts with images0... and 'state') and 'actions'"


@dataclass(frozen=True)
class NumpyTrajectory(Source):
    """Trajectory `index` of the `out.npy` file `path`, read from `cameras`."""

    index: int
    cameras: tuple[str, ...]
    task: str


def list_episodes(input_dir: Path, options: LayoutOptions) -> Listing:
    """Every trajectory of every `out.npy` under `input_dir`, sorted by file then index.

    Raises:
        ConversionError: no `out.npy`, one outside <task>/<train|val>/, one that is not a 1-D object array, or a
            first file that names classes outside the restricted reader's allowlist without `allow_pickle`.
    """
    files = sorted(input_dir.rglob("out.npy"), key=lambda p: natural_key(p.relative_to(input_dir).as_posix()))
    if not files:
        hint = "; it holds traj*/ folders: pass --layout bridge" if first_file(input_dir, "obs_dict.pkl") else ""
        raise ConversionError(f"{input_dir}: no out.npy files under it; expected {EXPECTED}{hint}")
    counts = {file: _trajectory_count(file) for file in files}
    first = next((file for file, count in counts.items() if count), None)
    if first is None:
        raise ConversionError(f"{input_dir}: its {len(files)} out.npy files hold no trajectories")
    try:
        cameras = options.cameras or _image_keys(_load(first, options.allow_pickle)[0], first)
    except SourceError as exc:
        raise ConversionError(str(exc)) from exc
    entries: list[Source] = []
    for file, count in counts.items():
        relative = file.relative_to(input_dir).as_posix()
        task = file.parents[1].name.replace("_", " ")
        entries += [NumpyTrajectory(f"{relative}/{i}", str(file), i, tuple(cameras), task) for i in range(count)]
    return Listing([*entries], partial(read_trajectory, options=options), BRIDGE_FPS, robot_type="widowx")


def read_trajectory(ref: NumpyTrajectory, options: LayoutOptions) -> Episode:
    """{observation.images.<camera>: (T, H, W, 3) uint8, observation.state: (T, 7), action: (T, 7)} of one
    trajectory (without actions: the same T frames).

    Raises:
        SourceError: the trajectory is not a dict of observations and actions, lacks a chosen camera or the state,
            or has as many actions as observations.
    """
    path = Path(ref.path)
    trajectory = _load(path, options.allow_pickle)[ref.index]
    where = f"trajectory {ref.index}"
    if not isinstance(trajectory, dict) or not {"observations", "actions"} <= set(trajectory):
        raise SourceError(path, f"{where} is {type(trajectory).__name__}; expected {_TRAJECTORY}")
    observations, actions = trajectory["observations"], trajectory["actions"]
    if not observations or not all(isinstance(o, dict) for o in observations):
        raise SourceError(path, f"{where}: 'observations' is not a list of dicts; expected {_TRAJECTORY}")
    missing = sorted({key for key in (*ref.cameras, "state") if key not in observations[0]})
    if missing:
        raise SourceError(path, f"{where}: no {missing} in its observations (keys: {sorted(observations[0])})")
    with reading(path):
        arrays = {camera_keys(c).image: np.stack([o[c] for o in observations]) for c in ref.cameras}
        arrays[STATE_KEY] = as_matrix([o["state"] for o in observations], path, f"{where}: state")
    if options.actions:
        arrays["action"] = as_matrix(actions, path, f"{where}: actions")
        if len(arrays["action"]) != len(observations):
            raise SourceError(path, f"{where}: {len(arrays['action'])} actions for {len(observations)} observations "
                                    f"(expected one action per observation)")
    return Episode(ref.source_id, ref.path, ref.task, arrays)


def _trajectory_count(file: Path) -> int:
    """The length of the 1-D object array in `file`, read from its header (nothing is unpickled)."""
    if file.parent.name not in SPLITS:
        raise ConversionError(f"{file}: expected {EXPECTED}")
    try:
        with reading(file), file.open("rb") as handle:
            shape, _, dtype = npy_header(handle, file)
    except SourceError as exc:
        raise ConversionError(str(exc)) from exc
    if dtype != np.dtype(object) or len(shape) != 1:
        raise ConversionError(f"{file}: a {dtype} array of shape {shape}; expected a 1-D object array of trajectories "
                              f"({_TRAJECTORY})")
    return shape[0]


@lru_cache(maxsize=1)
def _load(path: Path, allow_pickle: bool) -> Any:
    """The trajectories of one `out.npy`: restricted unpickling unless `allow_pickle`."""
    return load_npy(path, allow_pickle=allow_pickle)


def _image_keys(trajectory: Any, path: Path) -> list[str]:
    """The cameras (`images<N>` keys) of a trajectory's first observation."""
    try:
        first = trajectory["observations"][0]
        return sorted((key for key in first if CAMERA_NAME.fullmatch(key)), key=natural_key)
    except (TypeError, KeyError, IndexError) as exc:
        raise ConversionError(f"{path}: trajectory 0 is not {_TRAJECTORY}") from exc
