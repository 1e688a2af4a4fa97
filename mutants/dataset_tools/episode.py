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
from lerobot_videoglue.envs.keys import DEPTH_PREFIX, IMAGE_PREFIX, camera_features, camera_stream_of_key


from mutmut.mutation.trampoline import wrap_in_trampoline as _mutmut_mutated, MutantDict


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
mutants_x_is_image__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_is_image__mutmut)
def is_image(name: str) -> bool:
    return name.startswith(IMAGE_PREFIX)


def x_is_image__mutmut_orig(name: str) -> bool:
    return name.startswith(IMAGE_PREFIX)


def x_is_image__mutmut_1(name: str) -> bool:
    return name.startswith(None)

mutants_x_is_image__mutmut['_mutmut_orig'] = x_is_image__mutmut_orig # type: ignore # mutmut generated
mutants_x_is_image__mutmut['x_is_image__mutmut_1'] = x_is_image__mutmut_1 # type: ignore # mutmut generated
mutants_x_is_depth__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_is_depth__mutmut)
def is_depth(name: str) -> bool:
    return name.startswith(DEPTH_PREFIX)


def x_is_depth__mutmut_orig(name: str) -> bool:
    return name.startswith(DEPTH_PREFIX)


def x_is_depth__mutmut_1(name: str) -> bool:
    return name.startswith(None)

mutants_x_is_depth__mutmut['_mutmut_orig'] = x_is_depth__mutmut_orig # type: ignore # mutmut generated
mutants_x_is_depth__mutmut['x_is_depth__mutmut_1'] = x_is_depth__mutmut_1 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_drop_last_frame_for_actions__mutmut)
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


def x_drop_last_frame_for_actions__mutmut_orig(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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


def x_drop_last_frame_for_actions__mutmut_1(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = None
    if len(frames) != 1:
        raise SourceError(path, f"streams have different frame counts {_lengths(arrays)}")
    (n,) = frames
    if len(action) == n - 1:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_2(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = {len(a) for a in arrays.values()}
    if len(frames) == 1:
        raise SourceError(path, f"streams have different frame counts {_lengths(arrays)}")
    (n,) = frames
    if len(action) == n - 1:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_3(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = {len(a) for a in arrays.values()}
    if len(frames) != 2:
        raise SourceError(path, f"streams have different frame counts {_lengths(arrays)}")
    (n,) = frames
    if len(action) == n - 1:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_4(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = {len(a) for a in arrays.values()}
    if len(frames) != 1:
        raise SourceError(None, f"streams have different frame counts {_lengths(arrays)}")
    (n,) = frames
    if len(action) == n - 1:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_5(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = {len(a) for a in arrays.values()}
    if len(frames) != 1:
        raise SourceError(path, None)
    (n,) = frames
    if len(action) == n - 1:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_6(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = {len(a) for a in arrays.values()}
    if len(frames) != 1:
        raise SourceError(f"streams have different frame counts {_lengths(arrays)}")
    (n,) = frames
    if len(action) == n - 1:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_7(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = {len(a) for a in arrays.values()}
    if len(frames) != 1:
        raise SourceError(path, )
    (n,) = frames
    if len(action) == n - 1:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_8(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = {len(a) for a in arrays.values()}
    if len(frames) != 1:
        raise SourceError(path, f"streams have different frame counts {_lengths(None)}")
    (n,) = frames
    if len(action) == n - 1:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_9(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = {len(a) for a in arrays.values()}
    if len(frames) != 1:
        raise SourceError(path, f"streams have different frame counts {_lengths(arrays)}")
    (n,) = None
    if len(action) == n - 1:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_10(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = {len(a) for a in arrays.values()}
    if len(frames) != 1:
        raise SourceError(path, f"streams have different frame counts {_lengths(arrays)}")
    (n,) = frames
    if len(action) != n - 1:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_11(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = {len(a) for a in arrays.values()}
    if len(frames) != 1:
        raise SourceError(path, f"streams have different frame counts {_lengths(arrays)}")
    (n,) = frames
    if len(action) == n + 1:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_12(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
    """Add `action` to `arrays` in place, pairing frame t with action t.

    Recorded robot data has one action per transition: N frames, N - 1 actions. The final frame has no action and
    is dropped, so the episode has N - 1 frames. Raises `SourceError` unless the counts are N and N - 1 (or N and N).
    """
    frames = {len(a) for a in arrays.values()}
    if len(frames) != 1:
        raise SourceError(path, f"streams have different frame counts {_lengths(arrays)}")
    (n,) = frames
    if len(action) == n - 2:
        for key in arrays:
            arrays[key] = arrays[key][:-1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_13(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
            arrays[key] = None
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_14(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
            arrays[key] = arrays[key][:+1]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_15(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
            arrays[key] = arrays[key][:-2]
    elif len(action) != n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_16(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
    elif len(action) == n:
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_17(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
        raise SourceError(None, f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_18(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
        raise SourceError(path, None)
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_19(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
        raise SourceError(f"{n} frames but {len(action)} actions (expected {n - 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_20(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
        raise SourceError(path, )
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_21(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n + 1}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_22(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
        raise SourceError(path, f"{n} frames but {len(action)} actions (expected {n - 2}: one per transition)")
    arrays["action"] = action


def x_drop_last_frame_for_actions__mutmut_23(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
    arrays["action"] = None


def x_drop_last_frame_for_actions__mutmut_24(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
    arrays["XXactionXX"] = action


def x_drop_last_frame_for_actions__mutmut_25(arrays: dict[str, np.ndarray], action: np.ndarray, path: str | Path) -> None:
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
    arrays["ACTION"] = action

mutants_x_drop_last_frame_for_actions__mutmut['_mutmut_orig'] = x_drop_last_frame_for_actions__mutmut_orig # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_1'] = x_drop_last_frame_for_actions__mutmut_1 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_2'] = x_drop_last_frame_for_actions__mutmut_2 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_3'] = x_drop_last_frame_for_actions__mutmut_3 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_4'] = x_drop_last_frame_for_actions__mutmut_4 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_5'] = x_drop_last_frame_for_actions__mutmut_5 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_6'] = x_drop_last_frame_for_actions__mutmut_6 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_7'] = x_drop_last_frame_for_actions__mutmut_7 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_8'] = x_drop_last_frame_for_actions__mutmut_8 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_9'] = x_drop_last_frame_for_actions__mutmut_9 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_10'] = x_drop_last_frame_for_actions__mutmut_10 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_11'] = x_drop_last_frame_for_actions__mutmut_11 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_12'] = x_drop_last_frame_for_actions__mutmut_12 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_13'] = x_drop_last_frame_for_actions__mutmut_13 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_14'] = x_drop_last_frame_for_actions__mutmut_14 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_15'] = x_drop_last_frame_for_actions__mutmut_15 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_16'] = x_drop_last_frame_for_actions__mutmut_16 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_17'] = x_drop_last_frame_for_actions__mutmut_17 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_18'] = x_drop_last_frame_for_actions__mutmut_18 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_19'] = x_drop_last_frame_for_actions__mutmut_19 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_20'] = x_drop_last_frame_for_actions__mutmut_20 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_21'] = x_drop_last_frame_for_actions__mutmut_21 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_22'] = x_drop_last_frame_for_actions__mutmut_22 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_23'] = x_drop_last_frame_for_actions__mutmut_23 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_24'] = x_drop_last_frame_for_actions__mutmut_24 # type: ignore # mutmut generated
mutants_x_drop_last_frame_for_actions__mutmut['x_drop_last_frame_for_actions__mutmut_25'] = x_drop_last_frame_for_actions__mutmut_25 # type: ignore # mutmut generated
mutants_x_features_of__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_features_of__mutmut)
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


def x_features_of__mutmut_orig(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_1(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = None
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_2(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) and is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_3(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(None) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_4(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(None):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_5(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = None
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_6(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(None)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_7(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features = camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_8(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features &= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_9(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(None, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_10(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=None)
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_11(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(*array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_12(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_13(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], )
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_14(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[2:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_15(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:4], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_16(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = None
    return features


def x_features_of__mutmut_17(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"XXdtypeXX": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_18(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"DTYPE": "float32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_19(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "XXfloat32XX", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_20(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "FLOAT32", "shape": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_21(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "XXshapeXX": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_22(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "SHAPE": tuple(array.shape[1:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_23(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) and (1,), "names": None}
    return features


def x_features_of__mutmut_24(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(None) or (1,), "names": None}
    return features


def x_features_of__mutmut_25(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[2:]) or (1,), "names": None}
    return features


def x_features_of__mutmut_26(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (2,), "names": None}
    return features


def x_features_of__mutmut_27(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "XXnamesXX": None}
    return features


def x_features_of__mutmut_28(episode: Episode) -> dict[str, dict[str, Any]]:
    """LeRobot features dict for the arrays of `episode` (images and depth as video, the rest float32)."""
    features: dict[str, dict[str, Any]] = {}
    for name, array in episode.arrays.items():
        if is_image(name) or is_depth(name):
            camera, stream = camera_stream_of_key(name)
            features |= camera_features(camera, *array.shape[1:3], streams=(stream,))
        else:
            features[name] = {"dtype": "float32", "shape": tuple(array.shape[1:]) or (1,), "NAMES": None}
    return features

mutants_x_features_of__mutmut['_mutmut_orig'] = x_features_of__mutmut_orig # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_1'] = x_features_of__mutmut_1 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_2'] = x_features_of__mutmut_2 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_3'] = x_features_of__mutmut_3 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_4'] = x_features_of__mutmut_4 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_5'] = x_features_of__mutmut_5 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_6'] = x_features_of__mutmut_6 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_7'] = x_features_of__mutmut_7 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_8'] = x_features_of__mutmut_8 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_9'] = x_features_of__mutmut_9 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_10'] = x_features_of__mutmut_10 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_11'] = x_features_of__mutmut_11 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_12'] = x_features_of__mutmut_12 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_13'] = x_features_of__mutmut_13 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_14'] = x_features_of__mutmut_14 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_15'] = x_features_of__mutmut_15 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_16'] = x_features_of__mutmut_16 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_17'] = x_features_of__mutmut_17 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_18'] = x_features_of__mutmut_18 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_19'] = x_features_of__mutmut_19 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_20'] = x_features_of__mutmut_20 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_21'] = x_features_of__mutmut_21 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_22'] = x_features_of__mutmut_22 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_23'] = x_features_of__mutmut_23 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_24'] = x_features_of__mutmut_24 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_25'] = x_features_of__mutmut_25 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_26'] = x_features_of__mutmut_26 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_27'] = x_features_of__mutmut_27 # type: ignore # mutmut generated
mutants_x_features_of__mutmut['x_features_of__mutmut_28'] = x_features_of__mutmut_28 # type: ignore # mutmut generated
mutants_x_conform__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_conform__mutmut)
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


def x_conform__mutmut_orig(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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


def x_conform__mutmut_1(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = None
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


def x_conform__mutmut_2(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = None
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


def x_conform__mutmut_3(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(None), sorted(set(episode.arrays) - set(features))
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


def x_conform__mutmut_4(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(features) + set(episode.arrays)), sorted(set(episode.arrays) - set(features))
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


def x_conform__mutmut_5(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(None) - set(episode.arrays)), sorted(set(episode.arrays) - set(features))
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


def x_conform__mutmut_6(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(features) - set(None)), sorted(set(episode.arrays) - set(features))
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


def x_conform__mutmut_7(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(features) - set(episode.arrays)), sorted(None)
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


def x_conform__mutmut_8(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(features) - set(episode.arrays)), sorted(set(episode.arrays) + set(features))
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


def x_conform__mutmut_9(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(features) - set(episode.arrays)), sorted(set(None) - set(features))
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


def x_conform__mutmut_10(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(features) - set(episode.arrays)), sorted(set(episode.arrays) - set(None))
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


def x_conform__mutmut_11(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(features) - set(episode.arrays)), sorted(set(episode.arrays) - set(features))
    if missing and extra:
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


def x_conform__mutmut_12(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(features) - set(episode.arrays)), sorted(set(episode.arrays) - set(features))
    if missing or extra:
        raise SourceError(None, f"streams differ from the dataset's: missing {missing}, unexpected {extra}")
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


def x_conform__mutmut_13(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(features) - set(episode.arrays)), sorted(set(episode.arrays) - set(features))
    if missing or extra:
        raise SourceError(path, None)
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


def x_conform__mutmut_14(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(features) - set(episode.arrays)), sorted(set(episode.arrays) - set(features))
    if missing or extra:
        raise SourceError(f"streams differ from the dataset's: missing {missing}, unexpected {extra}")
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


def x_conform__mutmut_15(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
    """Make `episode` match `features`: resize images and depth, cast numbers to float32, check everything else.

    Raises:
        SourceError: missing or extra streams, zero frames, streams of different lengths, a numeric shape that
            differs from the dataset's, images that are not (T, H, W, 3), or NaN / infinite values.
        Filtered: a single frame (LeRobot cannot store it next to longer episodes).
    """
    path = episode.path
    missing, extra = sorted(set(features) - set(episode.arrays)), sorted(set(episode.arrays) - set(features))
    if missing or extra:
        raise SourceError(path, )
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


def x_conform__mutmut_16(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    lengths = None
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


def x_conform__mutmut_17(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    if len(lengths) == 1:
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


def x_conform__mutmut_18(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    if len(lengths) != 2:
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


def x_conform__mutmut_19(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise SourceError(None, f"streams have different frame counts {_lengths(episode.arrays)}")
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


def x_conform__mutmut_20(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise SourceError(path, None)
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


def x_conform__mutmut_21(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise SourceError(f"streams have different frame counts {_lengths(episode.arrays)}")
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


def x_conform__mutmut_22(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise SourceError(path, )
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


def x_conform__mutmut_23(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise SourceError(path, f"streams have different frame counts {_lengths(None)}")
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


def x_conform__mutmut_24(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    if lengths != {0}:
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


def x_conform__mutmut_25(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    if lengths == {1}:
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


def x_conform__mutmut_26(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise SourceError(None, "zero frames")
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


def x_conform__mutmut_27(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise SourceError(path, None)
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


def x_conform__mutmut_28(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise SourceError("zero frames")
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


def x_conform__mutmut_29(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise SourceError(path, )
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


def x_conform__mutmut_30(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise SourceError(path, "XXzero framesXX")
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


def x_conform__mutmut_31(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise SourceError(path, "ZERO FRAMES")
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


def x_conform__mutmut_32(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    if lengths != {1}:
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


def x_conform__mutmut_33(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    if lengths == {2}:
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


def x_conform__mutmut_34(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise Filtered(None, "a single frame: LeRobot 0.6.1 cannot finalize a dataset that mixes one-frame episodes "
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


def x_conform__mutmut_35(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise Filtered(path, None)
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


def x_conform__mutmut_36(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise Filtered("a single frame: LeRobot 0.6.1 cannot finalize a dataset that mixes one-frame episodes "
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


def x_conform__mutmut_37(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise Filtered(path, )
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


def x_conform__mutmut_38(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise Filtered(path, "XXa single frame: LeRobot 0.6.1 cannot finalize a dataset that mixes one-frame episodes XX"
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


def x_conform__mutmut_39(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise Filtered(path, "a single frame: lerobot 0.6.1 cannot finalize a dataset that mixes one-frame episodes "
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


def x_conform__mutmut_40(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        raise Filtered(path, "A SINGLE FRAME: LEROBOT 0.6.1 CANNOT FINALIZE A DATASET THAT MIXES ONE-FRAME EPISODES "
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


def x_conform__mutmut_41(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                             "XXwith longer ones (their image stats have another shape)XX")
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


def x_conform__mutmut_42(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                             "WITH LONGER ONES (THEIR IMAGE STATS HAVE ANOTHER SHAPE)")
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


def x_conform__mutmut_43(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    arrays = None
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


def x_conform__mutmut_44(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        array = None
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


def x_conform__mutmut_45(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        if is_image(None):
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


def x_conform__mutmut_46(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = None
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


def x_conform__mutmut_47(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(None, feature["shape"][:2], resize_mode)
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


def x_conform__mutmut_48(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(array, name, path), None, resize_mode)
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


def x_conform__mutmut_49(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(array, name, path), feature["shape"][:2], None)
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


def x_conform__mutmut_50(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(feature["shape"][:2], resize_mode)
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


def x_conform__mutmut_51(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(array, name, path), resize_mode)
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


def x_conform__mutmut_52(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(array, name, path), feature["shape"][:2], )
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


def x_conform__mutmut_53(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(None, name, path), feature["shape"][:2], resize_mode)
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


def x_conform__mutmut_54(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(array, None, path), feature["shape"][:2], resize_mode)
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


def x_conform__mutmut_55(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(array, name, None), feature["shape"][:2], resize_mode)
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


def x_conform__mutmut_56(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(name, path), feature["shape"][:2], resize_mode)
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


def x_conform__mutmut_57(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(array, path), feature["shape"][:2], resize_mode)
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


def x_conform__mutmut_58(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(array, name, ), feature["shape"][:2], resize_mode)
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


def x_conform__mutmut_59(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(array, name, path), feature["XXshapeXX"][:2], resize_mode)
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


def x_conform__mutmut_60(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(array, name, path), feature["SHAPE"][:2], resize_mode)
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


def x_conform__mutmut_61(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(_as_uint8_rgb(array, name, path), feature["shape"][:3], resize_mode)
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


def x_conform__mutmut_62(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
        elif is_depth(None):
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


def x_conform__mutmut_63(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if (array.ndim == 3 or (array.ndim == 4 and array.shape[-1] == 1)):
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


def x_conform__mutmut_64(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if not (array.ndim == 3 and (array.ndim == 4 and array.shape[-1] == 1)):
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


def x_conform__mutmut_65(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if not (array.ndim != 3 or (array.ndim == 4 and array.shape[-1] == 1)):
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


def x_conform__mutmut_66(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if not (array.ndim == 4 or (array.ndim == 4 and array.shape[-1] == 1)):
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


def x_conform__mutmut_67(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if not (array.ndim == 3 or (array.ndim == 4 or array.shape[-1] == 1)):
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


def x_conform__mutmut_68(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if not (array.ndim == 3 or (array.ndim != 4 and array.shape[-1] == 1)):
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


def x_conform__mutmut_69(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if not (array.ndim == 3 or (array.ndim == 5 and array.shape[-1] == 1)):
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


def x_conform__mutmut_70(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if not (array.ndim == 3 or (array.ndim == 4 and array.shape[+1] == 1)):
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


def x_conform__mutmut_71(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if not (array.ndim == 3 or (array.ndim == 4 and array.shape[-2] == 1)):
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


def x_conform__mutmut_72(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if not (array.ndim == 3 or (array.ndim == 4 and array.shape[-1] != 1)):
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


def x_conform__mutmut_73(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if not (array.ndim == 3 or (array.ndim == 4 and array.shape[-1] == 2)):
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


def x_conform__mutmut_74(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                raise SourceError(None, f"{name} has shape {array.shape}, expected (T, H, W) or (T, H, W, 1) metres")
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


def x_conform__mutmut_75(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                raise SourceError(path, None)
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


def x_conform__mutmut_76(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                raise SourceError(f"{name} has shape {array.shape}, expected (T, H, W) or (T, H, W, 1) metres")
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


def x_conform__mutmut_77(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                raise SourceError(path, )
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


def x_conform__mutmut_78(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            depth = None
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


def x_conform__mutmut_79(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            depth = _as_float32(array, name, path).reshape(*array.shape[:3], None)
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


def x_conform__mutmut_80(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            depth = _as_float32(array, name, path).reshape(1)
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


def x_conform__mutmut_81(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            depth = _as_float32(array, name, path).reshape(*array.shape[:3], )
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


def x_conform__mutmut_82(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            depth = _as_float32(None, name, path).reshape(*array.shape[:3], 1)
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


def x_conform__mutmut_83(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            depth = _as_float32(array, None, path).reshape(*array.shape[:3], 1)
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


def x_conform__mutmut_84(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            depth = _as_float32(array, name, None).reshape(*array.shape[:3], 1)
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


def x_conform__mutmut_85(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            depth = _as_float32(name, path).reshape(*array.shape[:3], 1)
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


def x_conform__mutmut_86(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            depth = _as_float32(array, path).reshape(*array.shape[:3], 1)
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


def x_conform__mutmut_87(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            depth = _as_float32(array, name, ).reshape(*array.shape[:3], 1)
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


def x_conform__mutmut_88(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            depth = _as_float32(array, name, path).reshape(*array.shape[:4], 1)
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


def x_conform__mutmut_89(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            depth = _as_float32(array, name, path).reshape(*array.shape[:3], 2)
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


def x_conform__mutmut_90(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if np.issubdtype(None, np.integer):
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


def x_conform__mutmut_91(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if np.issubdtype(array.dtype, None):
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


def x_conform__mutmut_92(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if np.issubdtype(np.integer):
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


def x_conform__mutmut_93(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if np.issubdtype(array.dtype, ):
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


def x_conform__mutmut_94(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                depth = 1000.0  # integer depth is millimetres (LeRobot's convention)
            arrays[name] = fit_stack(depth, feature["shape"][:2], resize_mode, depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_95(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                depth *= 1000.0  # integer depth is millimetres (LeRobot's convention)
            arrays[name] = fit_stack(depth, feature["shape"][:2], resize_mode, depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_96(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                depth /= 1001.0  # integer depth is millimetres (LeRobot's convention)
            arrays[name] = fit_stack(depth, feature["shape"][:2], resize_mode, depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_97(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = None
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_98(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(None, feature["shape"][:2], resize_mode, depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_99(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(depth, None, resize_mode, depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_100(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(depth, feature["shape"][:2], None, depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_101(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(depth, feature["shape"][:2], resize_mode, depth=None)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_102(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(feature["shape"][:2], resize_mode, depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_103(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(depth, resize_mode, depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_104(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(depth, feature["shape"][:2], depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_105(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(depth, feature["shape"][:2], resize_mode, )
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_106(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(depth, feature["XXshapeXX"][:2], resize_mode, depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_107(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(depth, feature["SHAPE"][:2], resize_mode, depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_108(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(depth, feature["shape"][:3], resize_mode, depth=True)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_109(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = fit_stack(depth, feature["shape"][:2], resize_mode, depth=False)
        else:
            values = _as_float32(array, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_110(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = None
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_111(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = _as_float32(None, name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_112(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = _as_float32(array, None, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_113(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = _as_float32(array, name, None)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_114(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = _as_float32(name, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_115(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = _as_float32(array, path)
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_116(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = _as_float32(array, name, )
            shape = tuple(feature["shape"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_117(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            shape = None
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_118(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            shape = tuple(None)
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_119(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            shape = tuple(feature["XXshapeXX"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_120(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            shape = tuple(feature["SHAPE"])
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_121(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = None
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_122(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = values.reshape(len(values), 1) if (values.ndim == 1 and shape == (1,)) and False else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_123(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = values.reshape(len(values), 1) if (values.ndim == 1 and shape == (1,)) or True else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_124(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = values.reshape(None, 1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_125(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = values.reshape(len(values), None) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_126(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = values.reshape(1) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_127(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = values.reshape(len(values), ) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_128(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = values.reshape(len(values), 2) if values.ndim == 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_129(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = values.reshape(len(values), 1) if values.ndim == 1 or shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_130(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = values.reshape(len(values), 1) if values.ndim != 1 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_131(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = values.reshape(len(values), 1) if values.ndim == 2 and shape == (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_132(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape != (1,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_133(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            values = values.reshape(len(values), 1) if values.ndim == 1 and shape == (2,) else values
            if values.shape[1:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_134(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if values.shape[2:] != shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_135(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            if values.shape[1:] == shape:
                raise SourceError(path, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_136(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                raise SourceError(None, f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_137(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                raise SourceError(path, None)
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_138(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                raise SourceError(f"{name} has shape {values.shape[1:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_139(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                raise SourceError(path, )
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_140(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
                raise SourceError(path, f"{name} has shape {values.shape[2:]} per frame, the dataset has {shape}")
            arrays[name] = values
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_141(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
            arrays[name] = None
    return Episode(episode.source_id, path, episode.task, arrays)


def x_conform__mutmut_142(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    return Episode(None, path, episode.task, arrays)


def x_conform__mutmut_143(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    return Episode(episode.source_id, None, episode.task, arrays)


def x_conform__mutmut_144(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    return Episode(episode.source_id, path, None, arrays)


def x_conform__mutmut_145(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    return Episode(episode.source_id, path, episode.task, None)


def x_conform__mutmut_146(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    return Episode(path, episode.task, arrays)


def x_conform__mutmut_147(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    return Episode(episode.source_id, episode.task, arrays)


def x_conform__mutmut_148(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    return Episode(episode.source_id, path, arrays)


def x_conform__mutmut_149(episode: Episode, features: dict[str, dict[str, Any]], resize_mode: ResizeMode) -> Episode:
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
    return Episode(episode.source_id, path, episode.task, )

mutants_x_conform__mutmut['_mutmut_orig'] = x_conform__mutmut_orig # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_1'] = x_conform__mutmut_1 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_2'] = x_conform__mutmut_2 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_3'] = x_conform__mutmut_3 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_4'] = x_conform__mutmut_4 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_5'] = x_conform__mutmut_5 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_6'] = x_conform__mutmut_6 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_7'] = x_conform__mutmut_7 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_8'] = x_conform__mutmut_8 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_9'] = x_conform__mutmut_9 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_10'] = x_conform__mutmut_10 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_11'] = x_conform__mutmut_11 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_12'] = x_conform__mutmut_12 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_13'] = x_conform__mutmut_13 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_14'] = x_conform__mutmut_14 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_15'] = x_conform__mutmut_15 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_16'] = x_conform__mutmut_16 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_17'] = x_conform__mutmut_17 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_18'] = x_conform__mutmut_18 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_19'] = x_conform__mutmut_19 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_20'] = x_conform__mutmut_20 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_21'] = x_conform__mutmut_21 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_22'] = x_conform__mutmut_22 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_23'] = x_conform__mutmut_23 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_24'] = x_conform__mutmut_24 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_25'] = x_conform__mutmut_25 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_26'] = x_conform__mutmut_26 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_27'] = x_conform__mutmut_27 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_28'] = x_conform__mutmut_28 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_29'] = x_conform__mutmut_29 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_30'] = x_conform__mutmut_30 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_31'] = x_conform__mutmut_31 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_32'] = x_conform__mutmut_32 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_33'] = x_conform__mutmut_33 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_34'] = x_conform__mutmut_34 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_35'] = x_conform__mutmut_35 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_36'] = x_conform__mutmut_36 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_37'] = x_conform__mutmut_37 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_38'] = x_conform__mutmut_38 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_39'] = x_conform__mutmut_39 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_40'] = x_conform__mutmut_40 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_41'] = x_conform__mutmut_41 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_42'] = x_conform__mutmut_42 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_43'] = x_conform__mutmut_43 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_44'] = x_conform__mutmut_44 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_45'] = x_conform__mutmut_45 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_46'] = x_conform__mutmut_46 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_47'] = x_conform__mutmut_47 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_48'] = x_conform__mutmut_48 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_49'] = x_conform__mutmut_49 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_50'] = x_conform__mutmut_50 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_51'] = x_conform__mutmut_51 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_52'] = x_conform__mutmut_52 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_53'] = x_conform__mutmut_53 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_54'] = x_conform__mutmut_54 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_55'] = x_conform__mutmut_55 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_56'] = x_conform__mutmut_56 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_57'] = x_conform__mutmut_57 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_58'] = x_conform__mutmut_58 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_59'] = x_conform__mutmut_59 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_60'] = x_conform__mutmut_60 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_61'] = x_conform__mutmut_61 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_62'] = x_conform__mutmut_62 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_63'] = x_conform__mutmut_63 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_64'] = x_conform__mutmut_64 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_65'] = x_conform__mutmut_65 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_66'] = x_conform__mutmut_66 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_67'] = x_conform__mutmut_67 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_68'] = x_conform__mutmut_68 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_69'] = x_conform__mutmut_69 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_70'] = x_conform__mutmut_70 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_71'] = x_conform__mutmut_71 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_72'] = x_conform__mutmut_72 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_73'] = x_conform__mutmut_73 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_74'] = x_conform__mutmut_74 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_75'] = x_conform__mutmut_75 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_76'] = x_conform__mutmut_76 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_77'] = x_conform__mutmut_77 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_78'] = x_conform__mutmut_78 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_79'] = x_conform__mutmut_79 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_80'] = x_conform__mutmut_80 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_81'] = x_conform__mutmut_81 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_82'] = x_conform__mutmut_82 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_83'] = x_conform__mutmut_83 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_84'] = x_conform__mutmut_84 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_85'] = x_conform__mutmut_85 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_86'] = x_conform__mutmut_86 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_87'] = x_conform__mutmut_87 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_88'] = x_conform__mutmut_88 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_89'] = x_conform__mutmut_89 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_90'] = x_conform__mutmut_90 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_91'] = x_conform__mutmut_91 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_92'] = x_conform__mutmut_92 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_93'] = x_conform__mutmut_93 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_94'] = x_conform__mutmut_94 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_95'] = x_conform__mutmut_95 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_96'] = x_conform__mutmut_96 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_97'] = x_conform__mutmut_97 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_98'] = x_conform__mutmut_98 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_99'] = x_conform__mutmut_99 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_100'] = x_conform__mutmut_100 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_101'] = x_conform__mutmut_101 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_102'] = x_conform__mutmut_102 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_103'] = x_conform__mutmut_103 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_104'] = x_conform__mutmut_104 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_105'] = x_conform__mutmut_105 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_106'] = x_conform__mutmut_106 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_107'] = x_conform__mutmut_107 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_108'] = x_conform__mutmut_108 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_109'] = x_conform__mutmut_109 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_110'] = x_conform__mutmut_110 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_111'] = x_conform__mutmut_111 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_112'] = x_conform__mutmut_112 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_113'] = x_conform__mutmut_113 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_114'] = x_conform__mutmut_114 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_115'] = x_conform__mutmut_115 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_116'] = x_conform__mutmut_116 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_117'] = x_conform__mutmut_117 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_118'] = x_conform__mutmut_118 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_119'] = x_conform__mutmut_119 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_120'] = x_conform__mutmut_120 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_121'] = x_conform__mutmut_121 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_122'] = x_conform__mutmut_122 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_123'] = x_conform__mutmut_123 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_124'] = x_conform__mutmut_124 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_125'] = x_conform__mutmut_125 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_126'] = x_conform__mutmut_126 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_127'] = x_conform__mutmut_127 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_128'] = x_conform__mutmut_128 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_129'] = x_conform__mutmut_129 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_130'] = x_conform__mutmut_130 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_131'] = x_conform__mutmut_131 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_132'] = x_conform__mutmut_132 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_133'] = x_conform__mutmut_133 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_134'] = x_conform__mutmut_134 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_135'] = x_conform__mutmut_135 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_136'] = x_conform__mutmut_136 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_137'] = x_conform__mutmut_137 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_138'] = x_conform__mutmut_138 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_139'] = x_conform__mutmut_139 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_140'] = x_conform__mutmut_140 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_141'] = x_conform__mutmut_141 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_142'] = x_conform__mutmut_142 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_143'] = x_conform__mutmut_143 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_144'] = x_conform__mutmut_144 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_145'] = x_conform__mutmut_145 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_146'] = x_conform__mutmut_146 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_147'] = x_conform__mutmut_147 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_148'] = x_conform__mutmut_148 # type: ignore # mutmut generated
mutants_x_conform__mutmut['x_conform__mutmut_149'] = x_conform__mutmut_149 # type: ignore # mutmut generated
mutants_x_lerobot_frames__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x_lerobot_frames__mutmut)
def lerobot_frames(episode: Episode) -> Iterator[dict[str, Any]]:
    """The frames of a conformed episode as dicts for `LeRobotDataset.add_frame` (features plus "task")."""
    for t in range(episode.length):
        frame: dict[str, Any] = {name: array[t] for name, array in episode.arrays.items()}
        frame["task"] = episode.task
        yield frame


def x_lerobot_frames__mutmut_orig(episode: Episode) -> Iterator[dict[str, Any]]:
    """The frames of a conformed episode as dicts for `LeRobotDataset.add_frame` (features plus "task")."""
    for t in range(episode.length):
        frame: dict[str, Any] = {name: array[t] for name, array in episode.arrays.items()}
        frame["task"] = episode.task
        yield frame


def x_lerobot_frames__mutmut_1(episode: Episode) -> Iterator[dict[str, Any]]:
    """The frames of a conformed episode as dicts for `LeRobotDataset.add_frame` (features plus "task")."""
    for t in range(None):
        frame: dict[str, Any] = {name: array[t] for name, array in episode.arrays.items()}
        frame["task"] = episode.task
        yield frame


def x_lerobot_frames__mutmut_2(episode: Episode) -> Iterator[dict[str, Any]]:
    """The frames of a conformed episode as dicts for `LeRobotDataset.add_frame` (features plus "task")."""
    for t in range(episode.length):
        frame: dict[str, Any] = None
        frame["task"] = episode.task
        yield frame


def x_lerobot_frames__mutmut_3(episode: Episode) -> Iterator[dict[str, Any]]:
    """The frames of a conformed episode as dicts for `LeRobotDataset.add_frame` (features plus "task")."""
    for t in range(episode.length):
        frame: dict[str, Any] = {name: array[t] for name, array in episode.arrays.items()}
        frame["task"] = None
        yield frame


def x_lerobot_frames__mutmut_4(episode: Episode) -> Iterator[dict[str, Any]]:
    """The frames of a conformed episode as dicts for `LeRobotDataset.add_frame` (features plus "task")."""
    for t in range(episode.length):
        frame: dict[str, Any] = {name: array[t] for name, array in episode.arrays.items()}
        frame["XXtaskXX"] = episode.task
        yield frame


def x_lerobot_frames__mutmut_5(episode: Episode) -> Iterator[dict[str, Any]]:
    """The frames of a conformed episode as dicts for `LeRobotDataset.add_frame` (features plus "task")."""
    for t in range(episode.length):
        frame: dict[str, Any] = {name: array[t] for name, array in episode.arrays.items()}
        frame["TASK"] = episode.task
        yield frame

mutants_x_lerobot_frames__mutmut['_mutmut_orig'] = x_lerobot_frames__mutmut_orig # type: ignore # mutmut generated
mutants_x_lerobot_frames__mutmut['x_lerobot_frames__mutmut_1'] = x_lerobot_frames__mutmut_1 # type: ignore # mutmut generated
mutants_x_lerobot_frames__mutmut['x_lerobot_frames__mutmut_2'] = x_lerobot_frames__mutmut_2 # type: ignore # mutmut generated
mutants_x_lerobot_frames__mutmut['x_lerobot_frames__mutmut_3'] = x_lerobot_frames__mutmut_3 # type: ignore # mutmut generated
mutants_x_lerobot_frames__mutmut['x_lerobot_frames__mutmut_4'] = x_lerobot_frames__mutmut_4 # type: ignore # mutmut generated
mutants_x_lerobot_frames__mutmut['x_lerobot_frames__mutmut_5'] = x_lerobot_frames__mutmut_5 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x__as_uint8_rgb__mutmut)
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


def x__as_uint8_rgb__mutmut_orig(array: np.ndarray, name: str, path: str) -> np.ndarray:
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


def x__as_uint8_rgb__mutmut_1(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 and array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_2(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim == 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_3(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 5 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_4(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[+1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_5(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-2] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_6(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] == 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_7(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 4:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_8(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(None, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_9(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, None)
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_10(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_11(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, )
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_12(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype != np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_13(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(None, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_14(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, None):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_15(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_16(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, ):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_17(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = None
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_18(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(None, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_19(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, None, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_20(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, None)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_21(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_22(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_23(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, )
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_24(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 and values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_25(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() <= 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_26(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 1.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_27(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() >= 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_28(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 2.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_29(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(None, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_30(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, None)
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_31(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_32(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, )
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_33(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(None)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_34(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(None).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_35(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values / 255.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_36(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 256.0).astype(np.uint8)
    raise SourceError(path, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_37(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(None, f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_38(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, None)


def x__as_uint8_rgb__mutmut_39(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(f"{name} has dtype {array.dtype}; colour frames must be uint8 or floats in [0, 1]")


def x__as_uint8_rgb__mutmut_40(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if array.ndim != 4 or array.shape[-1] != 3:
        raise SourceError(path, f"{name} has shape {array.shape}, expected (T, H, W, 3) colour frames")
    if array.dtype == np.uint8:
        return array
    if np.issubdtype(array.dtype, np.floating):
        values = _as_float32(array, name, path)
        if values.min() < 0.0 or values.max() > 1.0:
            raise SourceError(path, f"{name} is float but outside [0, 1]; store colour as uint8 or floats in [0, 1]")
        return np.round(values * 255.0).astype(np.uint8)
    raise SourceError(path, )

mutants_x__as_uint8_rgb__mutmut['_mutmut_orig'] = x__as_uint8_rgb__mutmut_orig # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_1'] = x__as_uint8_rgb__mutmut_1 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_2'] = x__as_uint8_rgb__mutmut_2 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_3'] = x__as_uint8_rgb__mutmut_3 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_4'] = x__as_uint8_rgb__mutmut_4 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_5'] = x__as_uint8_rgb__mutmut_5 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_6'] = x__as_uint8_rgb__mutmut_6 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_7'] = x__as_uint8_rgb__mutmut_7 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_8'] = x__as_uint8_rgb__mutmut_8 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_9'] = x__as_uint8_rgb__mutmut_9 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_10'] = x__as_uint8_rgb__mutmut_10 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_11'] = x__as_uint8_rgb__mutmut_11 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_12'] = x__as_uint8_rgb__mutmut_12 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_13'] = x__as_uint8_rgb__mutmut_13 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_14'] = x__as_uint8_rgb__mutmut_14 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_15'] = x__as_uint8_rgb__mutmut_15 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_16'] = x__as_uint8_rgb__mutmut_16 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_17'] = x__as_uint8_rgb__mutmut_17 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_18'] = x__as_uint8_rgb__mutmut_18 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_19'] = x__as_uint8_rgb__mutmut_19 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_20'] = x__as_uint8_rgb__mutmut_20 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_21'] = x__as_uint8_rgb__mutmut_21 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_22'] = x__as_uint8_rgb__mutmut_22 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_23'] = x__as_uint8_rgb__mutmut_23 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_24'] = x__as_uint8_rgb__mutmut_24 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_25'] = x__as_uint8_rgb__mutmut_25 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_26'] = x__as_uint8_rgb__mutmut_26 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_27'] = x__as_uint8_rgb__mutmut_27 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_28'] = x__as_uint8_rgb__mutmut_28 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_29'] = x__as_uint8_rgb__mutmut_29 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_30'] = x__as_uint8_rgb__mutmut_30 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_31'] = x__as_uint8_rgb__mutmut_31 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_32'] = x__as_uint8_rgb__mutmut_32 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_33'] = x__as_uint8_rgb__mutmut_33 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_34'] = x__as_uint8_rgb__mutmut_34 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_35'] = x__as_uint8_rgb__mutmut_35 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_36'] = x__as_uint8_rgb__mutmut_36 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_37'] = x__as_uint8_rgb__mutmut_37 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_38'] = x__as_uint8_rgb__mutmut_38 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_39'] = x__as_uint8_rgb__mutmut_39 # type: ignore # mutmut generated
mutants_x__as_uint8_rgb__mutmut['x__as_uint8_rgb__mutmut_40'] = x__as_uint8_rgb__mutmut_40 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut: MutantDict = {}  # type: ignore


@_mutmut_mutated(mutants_x__as_float32__mutmut)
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


def x__as_float32__mutmut_orig(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_1(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_2(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) and array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_3(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(None, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_4(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, None) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_5(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_6(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, ) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_7(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype != np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_8(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(None, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_9(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, None)
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_10(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_11(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, )
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_12(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = None
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_13(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(None, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_14(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=None)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_15(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_16(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, )
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_17(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = None
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_18(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_19(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=None)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_20(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(None).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_21(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(None, -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_22(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), None)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_23(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(-1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_24(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), )).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_25(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), +1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_26(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -2)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_27(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=2)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_28(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = None
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_29(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(None)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_30(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(None, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_31(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, None)
    return values


def x__as_float32__mutmut_32(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_33(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, )
    return values


def x__as_float32__mutmut_34(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}" - (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_35(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:11].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_36(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if (len(frames) > 10) and False else ""))
    return values


def x__as_float32__mutmut_37(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if (len(frames) > 10) or True else ""))
    return values


def x__as_float32__mutmut_38(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) + 10} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_39(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 11} more" if len(frames) > 10 else ""))
    return values


def x__as_float32__mutmut_40(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) >= 10 else ""))
    return values


def x__as_float32__mutmut_41(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 11 else ""))
    return values


def x__as_float32__mutmut_42(array: np.ndarray, name: str, path: str) -> np.ndarray:
    if not (np.issubdtype(array.dtype, np.number) or array.dtype == np.bool_):
        raise SourceError(path, f"{name} has non-numeric dtype {array.dtype}")
    values = np.asarray(array, dtype=np.float32)
    bad = ~np.isfinite(values.reshape(len(values), -1)).all(axis=1)
    if bad.any():
        frames = np.flatnonzero(bad)
        raise SourceError(path, f"NaN or infinite values in {name} at frames {frames[:10].tolist()}"
                          + (f" and {len(frames) - 10} more" if len(frames) > 10 else "XXXX"))
    return values

mutants_x__as_float32__mutmut['_mutmut_orig'] = x__as_float32__mutmut_orig # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_1'] = x__as_float32__mutmut_1 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_2'] = x__as_float32__mutmut_2 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_3'] = x__as_float32__mutmut_3 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_4'] = x__as_float32__mutmut_4 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_5'] = x__as_float32__mutmut_5 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_6'] = x__as_float32__mutmut_6 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_7'] = x__as_float32__mutmut_7 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_8'] = x__as_float32__mutmut_8 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_9'] = x__as_float32__mutmut_9 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_10'] = x__as_float32__mutmut_10 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_11'] = x__as_float32__mutmut_11 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_12'] = x__as_float32__mutmut_12 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_13'] = x__as_float32__mutmut_13 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_14'] = x__as_float32__mutmut_14 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_15'] = x__as_float32__mutmut_15 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_16'] = x__as_float32__mutmut_16 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_17'] = x__as_float32__mutmut_17 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_18'] = x__as_float32__mutmut_18 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_19'] = x__as_float32__mutmut_19 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_20'] = x__as_float32__mutmut_20 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_21'] = x__as_float32__mutmut_21 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_22'] = x__as_float32__mutmut_22 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_23'] = x__as_float32__mutmut_23 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_24'] = x__as_float32__mutmut_24 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_25'] = x__as_float32__mutmut_25 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_26'] = x__as_float32__mutmut_26 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_27'] = x__as_float32__mutmut_27 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_28'] = x__as_float32__mutmut_28 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_29'] = x__as_float32__mutmut_29 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_30'] = x__as_float32__mutmut_30 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_31'] = x__as_float32__mutmut_31 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_32'] = x__as_float32__mutmut_32 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_33'] = x__as_float32__mutmut_33 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_34'] = x__as_float32__mutmut_34 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_35'] = x__as_float32__mutmut_35 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_36'] = x__as_float32__mutmut_36 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_37'] = x__as_float32__mutmut_37 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_38'] = x__as_float32__mutmut_38 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_39'] = x__as_float32__mutmut_39 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_40'] = x__as_float32__mutmut_40 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_41'] = x__as_float32__mutmut_41 # type: ignore # mutmut generated
mutants_x__as_float32__mutmut['x__as_float32__mutmut_42'] = x__as_float32__mutmut_42 # type: ignore # mutmut generated


def _lengths(arrays: dict[str, np.ndarray]) -> dict[str, int]:
    return {name: len(a) for name, a in arrays.items()}
