"""CALVIN split folders (`task_ABC_D/training`, `.../validation`) -> episodes, one per language-annotated segment.

Layout: `episode_XXXXXXX.npz` per frame (`rgb_static` (200, 200, 3), `rgb_gripper` (84, 84, 3) uint8,
`depth_static`, `depth_gripper` float metres, `actions` (7,) absolute, `rel_actions` (7,) relative in [-1, 1],
`robot_obs` (15,)), `lang_annotations/auto_lang_ann.npy` (a pickled dict: `language.ann` sentences,
`language.task` task ids, `info.indx` (start, end) frame ids, both inclusive) and `ep_start_end_ids.npy`
(inclusive (start, end) of every recorded play sequence).

Each annotation is one episode (segments overlap in CALVIN, so a frame can be in several). With
`unlabelled="keep"` the play frames that no annotation covers become episodes too, cut into `play_len` frames,
with task "". Features: `observation.images.{static,gripper}`, `observation.depth.{static,gripper}`,
`observation.state` = robot_obs, `action` = rel_actions (or actions). CALVIN is recorded at 30 Hz.
"""

from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np

from dataset_tools.episode import Episode
from dataset_tools.errors import ConversionError, SourceError, reading
from dataset_tools.layouts.base import LayoutOptions, Listing
from dataset_tools.loading import Skipped, Source
from dataset_tools.safe_pickle import load_npy
from lerobot_videoglue.keys import STATE_KEY, camera_keys

CALVIN_FPS = 30
CAMERAS = ("static", "gripper")
ANNOTATIONS = Path("lang_annotations") / "auto_lang_ann.npy"


@dataclass(frozen=True)
class CalvinSegment(Source):
    """Frames `start`..`end` (inclusive) of a split folder `path`, with their task ("" for play)."""

    start: int
    end: int
    task: str


def list_episodes(input_dir: Path, options: LayoutOptions) -> Listing:
    """The annotated segments of a CALVIN split folder (and its unannotated play, if kept), sorted by start frame.

    Raises:
        ConversionError: not a split folder, unknown cameras, or annotation files that cannot be read.
    """
    if not any(input_dir.glob("episode_*.npz")):
        splits = [p.name for p in input_dir.iterdir() if (p / "ep_start_end_ids.npy").is_file()] \
            if input_dir.is_dir() else []
        hint = f"; convert one split, e.g. --input {input_dir / splits[0]}" if splits else ""
        raise ConversionError(f"{input_dir}: no episode_*.npz frames{hint}")
    unknown = sorted(set(options.cameras or ()) - set(CAMERAS))
    if unknown:
        raise ConversionError(f"unknown CALVIN cameras {unknown}; choose from {list(CAMERAS)}")
    keep_play = (options.unlabelled or "drop") == "keep"
    annotated = _annotations(input_dir, options.calvin_caption, required=not keep_play,
                             allow_pickle=options.allow_pickle)
    segments = [CalvinSegment(f"{start:07d}-{end:07d}/ann{i}", str(input_dir), start, end, task)
                for i, (start, end, task) in enumerate(annotated)]
    if keep_play:
        covered = [(start, end) for start, end, _ in annotated]
        segments += [CalvinSegment(f"{start:07d}-{end:07d}/play", str(input_dir), start, end, "")
                     for start, end in _play_segments(_sequences(input_dir), covered, options.play_len)]
    entries: list[Source | Skipped] = sorted(segments, key=lambda s: (s.start, s.end, s.source_id))
    return Listing(entries, partial(read_segment, options=options), CALVIN_FPS, robot_type="franka")


def read_segment(segment: CalvinSegment, options: LayoutOptions) -> Episode:
    """Stack the frame files of a segment into {observation.images.<camera>: (T, H, W, 3) uint8,
    observation.depth.<camera>: (T, H, W, 1) float32 m, observation.state: (T, 15), action: (T, 7)}.

    Raises:
        SourceError: a frame file missing, unreadable or without a needed key.
    """
    cameras = options.cameras or CAMERAS
    keys = {camera_keys(c).image: f"rgb_{c}" for c in cameras}
    if options.depth:
        keys |= {camera_keys(c).depth: f"depth_{c}" for c in cameras}
    keys[STATE_KEY] = "robot_obs"
    if options.actions:
        keys["action"] = options.calvin_action
    frames = [_frame(Path(segment.path) / f"episode_{i:07d}.npz", keys.values())
              for i in range(segment.start, segment.end + 1)]
    arrays = {name: np.stack([frame[key] for frame in frames]) for name, key in keys.items()}
    return Episode(segment.source_id, segment.path, segment.task, arrays)


def _frame(path: Path, keys: Any) -> dict[str, np.ndarray]:
    if not path.is_file():
        raise SourceError(path, "frame file missing")
    with reading(path), np.load(path) as npz:
        missing = [key for key in keys if key not in npz.files]
        if missing:
            raise SourceError(path, f"no {missing} in it (keys: {sorted(npz.files)})")
        return {key: npz[key] for key in keys}


def _annotations(split: Path, caption: str, *, required: bool, allow_pickle: bool) -> list[tuple[int, int, str]]:
    """(start, end, text) of every language annotation of a split folder (a pickled dict in a `.npy`, read by the
    restricted unpickler unless `allow_pickle`)."""
    path = split / ANNOTATIONS
    if not path.is_file():
        if required:
            raise ConversionError(f"{path}: missing; pass --unlabelled keep to convert the unannotated play")
        return []
    try:
        data = load_npy(path, allow_pickle=allow_pickle)
    except SourceError as exc:
        raise ConversionError(str(exc)) from exc
    try:
        data = data.item()
        texts, spans = data["language"][caption], data["info"]["indx"]
    except (TypeError, AttributeError, KeyError, ValueError) as exc:
        raise ConversionError(f"{path}: not a CALVIN annotation dict with language.{caption} and info.indx "
                              f"({exc})") from exc
    if len(texts) != len(spans):
        raise ConversionError(f"{path}: {len(texts)} language.{caption} entries for {len(spans)} info.indx spans")
    return [(int(start), int(end), str(text)) for (start, end), text in zip(spans, texts, strict=True)]


def _sequences(split: Path) -> list[tuple[int, int]]:
    path = split / "ep_start_end_ids.npy"
    try:
        with reading(path):
            ids = np.load(path)
    except SourceError as exc:
        raise ConversionError(str(exc)) from exc
    if ids.ndim != 2 or ids.shape[1] != 2:
        raise ConversionError(f"{path}: shape {ids.shape}, expected (N, 2) start/end frame ids")
    return sorted((int(start), int(end)) for start, end in ids)


def _play_segments(sequences: list[tuple[int, int]], covered: list[tuple[int, int]],
                   length: int) -> list[tuple[int, int]]:
    """Runs of frames inside `sequences` that no `covered` span includes, cut into pieces of at most `length`."""
    segments = []
    for seq_start, seq_end in sequences:
        inside = np.zeros(seq_end - seq_start + 1, dtype=bool)
        for start, end in covered:
            lo, hi = max(start, seq_start), min(end, seq_end)
            if lo <= hi:
                inside[lo - seq_start:hi - seq_start + 1] = True
        free = np.flatnonzero(~inside) + seq_start
        runs = np.split(free, np.flatnonzero(np.diff(free) != 1) + 1) if len(free) else []
        for run in runs:
            for piece in range(0, len(run), length):
                chunk = run[piece:piece + length]
                segments.append((int(chunk[0]), int(chunk[-1])))
    return segments
