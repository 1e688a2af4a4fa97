"""One episode as every reader returns it, and how it becomes LeRobot features and frames.

An `Episode` is a task string plus arrays that share their first axis (time, T frames), keyed by LeRobot feature
name. The name says what an array is:
- `observation.images.<camera>`: colour video, (T, H, W, 3) uint8.
- `observation.depth.<camera>`: depth video, (T, H, W, 1) float32 metres (integer input is read as millimetres),
  stored as a 12-bit depth video.
- anything else (`observation.state`, `action`, ...): numbers, (T, D...) stored as float32.

`features_of` derives the LeRobot features dict from an episode; `conform` makes another episode match those
features (resizing images, checking shapes, lengths and NaN) and raises `SourceError` naming the file otherwise.
"""

from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from dataset_tools.errors import Filtered, SourceError
from dataset_tools.frames import ResizeMode, fit_stack
from lerobot_videoglue.keys import DEPTH_PREFIX, IMAGE_PREFIX, camera_features, camera_stream_of_key


@dataclass
class Episode:
    """An episode read from one source.

    Attributes:
        source_id: stable id of the source (relative path, segment), recorded in the dataset for `--resume`.
        path: the file or folder it was read from (named in error messages).
        task: instruction or caption; "" for data without a language label.
        arrays: feature name -> (T, ...) array (see the module docstring for dtypes and units).
    """

    source_id: str
    path: str
    task: str
    arrays: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def length(self) -> int:
        """Number of frames T."""
        return len(next(iter(self.arrays.values()))) if self.arrays else 0


def is_image(name: str) -> bool:
    return name.startswith(IMAGE_PREFIX)


def is_depth(name: str) -> bool:
    return name.startswith(DEPTH_PREFIX)


def drop_last_frame_for_actions(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = {len(a) for a in arrays.values()}
    if len(frames) != 1:
        raise SourceError(path, f"streams have different frame counts {_lengths(arrays)}")
    (n,) = frames
    if len(action) == n - 1:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def features_of(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def conform(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(features) - set(episode.arrays)), sorted(set(episode.arrays) - set(features))
    if missing or extra:
        raise SourceError(path, f"streams differ from the dataset's: missing {missing}, unexpected {extra}")
    lengths = {len(a) for a in episode.arrays.values()}
    if len(lengths) != 1:
        raise SourceError(path, f"streams have different frame counts {_lengths(episode.arrays)}")
    if lengths == {0}:
        raise SourceError(path, "zero frames")
    if lengths == {1}:
        raise Filtered(path, "a single frame: LeRobot 0.6.1 cannot finalize a dataset that mixes one-frame episodes "
                             "with longer ones (their image stats have another shape)")
    arrays = {}
    for name, feature in features.items():
        array = episode.arrays[name]
        if is_image(name):
            arrays[name] = fit_stack(_as_uint8_rgb(array, name, path), feature["shape"][:2], resize_mode)
        elif is_depth(name):
            if not (array.ndim == 3 or (array.ndim == 4 and array.shape[-1] == 1)):
                raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W) or (T, H, W, 1) metres")
            depth = _as_float32(array, name, path).reshape(*array.shape[:3], 1)
            if np.issubdtype(array.dtype, np.integer):
                depth /= 1000.0  # integer depth is millimetres (LeRobot's convention)
            arrays[name] = fit_stack(depth, feature["shape"][:2], resize_mode, depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def lerobot_frames(episode: Episode) -> Iterator[dict[str, Any]]:
    """The frames of a conformed episode as dicts for `LeRobotDataset.add_frame` (features plus "task")."""
    for t in range(episode.length):
        frame: dict[str, Any] = {name: array[t] for name, array in episode.arrays.items()}
        frame["task"] = episode.task
        yield frame


def _as_uint8_rgb(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def _as_float32(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def _lengths(arrays: dict[str, np.ndarray]) -> dict[str, int]:
    return {name: len(a) for name, a in arrays.items()}
