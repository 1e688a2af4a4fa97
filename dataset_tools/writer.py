"""The one writing path of both converters: episodes from a reader -> a LeRobotDataset v3, all or nothing.

`write_dataset` stages the dataset with `StagedDataset` (moved into place only when the run succeeds, resumable
when it does not), reads episodes in worker processes (`dataset_tools.loading`), and handles bad input with
`on_error`: "fail" stops at the first problem before anything is moved into place; "skip" leaves the input out,
logs it and lists it in `meta/videoglue_skipped.json` of the dataset. Inputs filtered by an option are listed there
too but never fail a run. It returns a `ConversionSummary` whose `line()` is the closing summary.
"""

import logging
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from lerobot.datasets.lerobot_dataset import LeRobotDataset
from tqdm import tqdm

from dataset_tools.episode import lerobot_frames
from dataset_tools.errors import ConversionError
from dataset_tools.loading import Reader, Skipped, Source, iter_loaded
from dataset_tools.options import OnError, OutputOptions
from dataset_tools.staging import StagedDataset
from dataset_tools.summary import SKIPPED_FILE, ConversionSummary
from lerobot_videoglue.keys import VIDEO_BACKEND

_AUTOMATIC = ("timestamp", "frame_index", "episode_index", "index", "task_index")
# Smallest (height, width) pixels LeRobot's encoders take. Measured: SVT-AV1 (colour) kills the whole process with a
# floating point exception below 25 px of width and refuses under 4 px of height; x265 (depth) refuses 8 px.
MIN_COLOUR_SIZE, MIN_DEPTH_SIZE = (8, 32), (16, 16)
log = logging.getLogger(__name__)


def write_dataset(
    sources: Sequence[Source],
    read: Reader,
    features: dict[str, dict[str, Any]],
    fps: int,
    out: OutputOptions,
    *,
    problems: Sequence[Skipped] = (),
    desc: str = "convert",
    robot_type: str | None = None,
    started: float | None = None,
    notes: Sequence[str] = (),
) -> ConversionSummary:
    """Convert `sources` with `read` into the dataset at `root`; see the module docstring.

    Args:
        sources: inputs in dataset order (already sliced to this shard).
        read: picklable function Source -> Episode (run in `out.workers` reader processes when > 0).
        features: LeRobot features of every episode (from `episode.features_of` on a probed episode).
        fps: frames per second of the dataset.
        out: destination, resize mode, error policy, resume/overwrite and reader processes.
        problems: bad inputs found while listing (e.g. a video without a caption), handled like read errors.
        desc: name shown on the progress bar and in the summary.
        robot_type: stored in the dataset's info.
        started: `time.perf_counter()` when the caller began (listing, probing), for the summary's seconds.
        notes: how the input was read (e.g. "cameras as episodes"), shown in the summary line.

    Raises:
        ConversionError: bad input with on_error="fail", resumed options that differ from the staged dataset's,
            or nothing to write.
    """
    start = time.perf_counter() if started is None else started
    _check_video_sizes(features)
    summary = ConversionSummary(out.root.resolve(), notes=list(notes))
    bad = [problem for problem in problems if not problem.filtered]
    if bad and out.on_error == "fail":
        listed = "\n".join(f"  {p.path}: {p.reason}" for p in bad[:20])
        more = f"\n  ... and {len(bad) - 20} more" if len(bad) > 20 else ""
        raise ConversionError(f"{len(bad)} bad inputs, nothing written (pass --on-error skip to leave them out):\n"
                              f"{listed}{more}")
    for problem in problems:
        _handle(problem, summary, out.on_error)
    with StagedDataset(out.root, out.repo_id, fps, features, overwrite=out.overwrite,
                       resume=out.resume, video=out.video, robot_type=robot_type) as staged:
        _check_same_dataset(staged, features, fps)
        todo = [source for source in sources if not staged.has(source.source_id)]
        summary.already_present = len(sources) - len(todo)
        log.info("%d inputs to convert (%d already in the dataset, %d problems found while listing) with %d reader "
                 "processes", len(todo), summary.already_present, len(problems), out.workers)
        with tqdm(total=len(todo), desc=desc, unit="episode") as bar:
            for _, result in iter_loaded(todo, read, features, out.resize_mode, out.workers):
                if isinstance(result, Skipped):
                    _handle(result, summary, out.on_error)
                else:
                    summary.frames += staged.add_episode(result.source_id, lerobot_frames(result))
                    summary.episodes += 1
                bar.update()
                bar.set_postfix(frames=summary.frames, skipped=len(summary.skipped), refresh=False)
        if not staged.sources:
            raise ConversionError(f"no episode to write to {summary.root}: {len(sources)} inputs, "
                                  f"{len(summary.skipped)} skipped, {len(summary.filtered)} filtered")
        summary.report = staged.write_json(SKIPPED_FILE, {
            "skipped": [vars(s) for s in summary.skipped], "filtered": [vars(s) for s in summary.filtered]})
    summary.seconds = time.perf_counter() - start
    return summary


def push_to_hub(root: str | Path, repo_id: str) -> None:
    """Upload the finished dataset at `root` to the Hugging Face Hub as `repo_id` (tagged v3.0 by LeRobot)."""
    LeRobotDataset(repo_id, root=root, video_backend=VIDEO_BACKEND).push_to_hub()


def _check_video_sizes(features: dict[str, dict[str, Any]]) -> None:
    for name, feature in features.items():
        if feature["dtype"] != "video":
            continue
        depth = feature.get("info", {}).get("is_depth_map", False)
        low_h, low_w = MIN_DEPTH_SIZE if depth else MIN_COLOUR_SIZE
        height, width = feature["shape"][:2]
        if height < low_h or width < low_w:
            raise ConversionError(f"{name}: {height} x {width} px frames are smaller than the {low_h} x {low_w} px "
                                  f"LeRobot's {'depth' if depth else 'AV1'} video encoder takes; pass a larger --size")


def _handle(skipped: Skipped, summary: ConversionSummary, on_error: OnError) -> None:
    if skipped.filtered:
        log.info("filtered %s: %s", skipped.path, skipped.reason)
        summary.filtered.append(skipped)
        return
    if on_error == "fail":
        raise ConversionError(f"{skipped.path}: {skipped.reason} (pass --on-error skip to leave such inputs out; "
                              f"rerun with --resume after fixing it to keep the episodes already converted)")
    log.warning("skipped %s: %s", skipped.path, skipped.reason)
    summary.skipped.append(skipped)


def _check_same_dataset(staged: StagedDataset, features: dict[str, dict[str, Any]], fps: int) -> None:
    """A resumed or appended dataset must have the features and fps this run would write."""
    meta = staged.meta
    if meta is None:  # nothing written yet
        return
    have = {key: (ft["dtype"], tuple(ft["shape"])) for key, ft in meta.features.items() if key not in _AUTOMATIC}
    want = {key: (ft["dtype"], tuple(ft["shape"])) for key, ft in features.items()}
    if have != want or meta.fps != fps:
        raise ConversionError(
            f"{staged.staging if staged.staging.exists() else staged.root} was written with other options: it has "
            f"fps {meta.fps} and features {have}, this run would write fps {fps} and features {want}; "
            f"rerun with the original options, or without --resume (and with --overwrite) to start again")

