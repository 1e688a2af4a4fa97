"""One file per episode (npz or HDF5) plus a small JSON / YAML mapping from file keys to LeRobot features.

Mapping (keys in HDF5 may be paths such as "obs/rgb"; a task key may also name an HDF5 root attribute):

    fps: 10                                   # frames per second (or pass --fps)
    robot_type: franka                        # optional
    task: language                            # file key holding the instruction (str, bytes, 1-element array)
    # task_text: "open the drawer"            # ... or one fixed text for every file
    features:
      observation.images.front: rgb           # (T, H, W, 3) uint8, or floats in [0, 1]
      observation.depth.front: depth          # (T, H, W) or (T, H, W, 1) float metres
      observation.state: robot_obs            # (T, D)
      action: actions                         # (T, D), or (T - 1, D): then the last frame is dropped

Files are `*.npz`, `*.h5`, `*.hdf5` under the input folder (recursively), sorted by relative path. A file whose
task is empty or missing has task "" (action-only data), unless unlabelled="drop".
"""

from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import yaml

from dataset_tools.episode import DEPTH_PREFIX, IMAGE_PREFIX, Episode, drop_last_frame_for_actions
from dataset_tools.errors import ConversionError, Filtered, SourceError, reading
from dataset_tools.layouts.base import LayoutOptions, Listing
from dataset_tools.loading import Source
from dataset_tools.sharding import natural_key

EXTENSIONS = (".npz", ".h5", ".hdf5")
_MAPPING_KEYS = {"fps", "robot_type", "task", "task_text", "features"}


@dataclass(frozen=True)
class EpisodeFile(Source):
    """One npz / HDF5 file holding one episode."""


def read_mapping(path: Path) -> dict[str, Any]:
    """Parse and check a mapping file (JSON or YAML); raises `ConversionError` naming the file and the problem."""
    try:
        with reading(path):
            mapping = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (SourceError, yaml.YAMLError) as exc:
        raise ConversionError(f"{path}: cannot read the mapping ({exc})") from exc
    if not isinstance(mapping, dict):
        raise ConversionError(f"{path}: the mapping must be a JSON/YAML object with 'features'")
    unknown = sorted(set(mapping) - _MAPPING_KEYS)
    features = mapping.get("features")
    if unknown:
        raise ConversionError(f"{path}: unknown keys {unknown}; allowed: {sorted(_MAPPING_KEYS)}")
    if not isinstance(features, dict) or not features:
        raise ConversionError(f"{path}: 'features' must map LeRobot feature names to file keys")
    bad = [name for name in features if "/" in name or not isinstance(features[name], str)]
    if bad:
        raise ConversionError(f"{path}: feature names cannot contain '/' and must map to one file key: {bad}")
    if "task" in mapping and "task_text" in mapping:
        raise ConversionError(f"{path}: give either 'task' (a file key) or 'task_text' (a fixed text), not both")
    return mapping


def list_episodes(input_dir: Path, options: LayoutOptions) -> Listing:
    """Every episode file under `input_dir`, sorted; the mapping comes with `options.mapping`.

    Raises:
        ConversionError: no mapping, no frame rate, or no episode files.
    """
    if options.mapping is None:
        raise ConversionError("the generic layout needs --mapping map.json|map.yaml (file keys -> LeRobot features)")
    files = sorted((p for p in input_dir.rglob("*") if p.suffix.lower() in EXTENSIONS and p.is_file()),
                   key=lambda p: natural_key(p.relative_to(input_dir).as_posix())) if input_dir.is_dir() else []
    if not files:
        raise ConversionError(f"{input_dir}: no {'/'.join(EXTENSIONS)} episode files under it")
    fps = options.mapping.get("fps")
    entries: list[Source] = [EpisodeFile(p.relative_to(input_dir).as_posix(), str(p)) for p in files]
    return Listing([*entries], partial(read_file, options=options), int(fps) if fps else 0,
                   robot_type=options.mapping.get("robot_type"))


def read_file(source: EpisodeFile, options: LayoutOptions) -> Episode:
    """Read the mapped keys of one file into an episode (see the module docstring for shapes and units).

    Raises:
        SourceError: unreadable file, a mapped key missing, or an action count that is neither T nor T - 1.
        Filtered: no task with unlabelled="drop".
    """
    assert options.mapping is not None
    path = Path(source.path)
    features: dict[str, str] = dict(options.mapping["features"])
    if not options.actions:
        features = {name: key for name, key in features.items() if name != "action"}
    with reading(path):
        if path.suffix.lower() == ".npz":
            with np.load(path, allow_pickle=False) as npz:
                values = {key: npz[key] for key in {*features.values(), options.mapping.get("task")} - {None}
                          if key in npz.files}
                attributes: dict[str, Any] = {}
        else:
            with h5py.File(path, "r") as h5:
                values = {key: h5[key][()] for key in {*features.values(), options.mapping.get("task")} - {None}
                          if key in h5 and isinstance(h5[key], h5py.Dataset)}
                attributes = dict(h5.attrs)
    missing = sorted({key for key in features.values() if key not in values})
    if missing:
        raise SourceError(path, f"no {missing} in it")
    task = _task(options.mapping, values, attributes, path)
    if not task and options.unlabelled == "drop":
        raise Filtered(path, "no language label (--unlabelled drop)")
    arrays = {name: np.asarray(values[key]) for name, key in features.items() if name != "action"}
    for name, array in arrays.items():
        if name.startswith((IMAGE_PREFIX, DEPTH_PREFIX)) and array.ndim < 3:
            raise SourceError(path, f"{name} ({features[name]}) has shape {array.shape}, expected frames")
    if "action" in features:
        drop_last_frame_for_actions(arrays, np.asarray(values[features["action"]]), path)
    return Episode(source.source_id, source.path, task, arrays)


def _task(mapping: dict[str, Any], values: dict[str, Any], attributes: dict[str, Any], path: Path) -> str:
    if "task_text" in mapping:
        return str(mapping["task_text"])
    key = mapping.get("task")
    if key is None:
        return ""
    value = values.get(key, attributes.get(key, ""))
    value = np.asarray(value).reshape(-1)[0] if np.asarray(value).size == 1 else value
    if isinstance(value, bytes | np.bytes_):
        value = value.decode("utf-8")
    if not isinstance(value, str | np.str_):
        raise SourceError(path, f"task key {key!r} holds {type(value).__name__}, not text")
    return str(value).strip()
