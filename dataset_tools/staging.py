"""Write a LeRobotDataset v3 without ever leaving half a dataset at its destination, or losing a finished episode.

Episodes go to a staging folder beside the destination (`<parent>/.<name>.partial/`), each one durable as soon as it
is written (`StagedDataset`); only a complete dataset is moved to the destination. Every episode records where it
came from (a source id: a file path, a task and seed) in `meta/videoglue_sources.json`, so an interrupted run (by
Ctrl-C, SIGTERM, SIGKILL or a full disk) is resumed without duplicating or losing episodes, and a finished dataset
can be appended to.
"""

import copy
import errno
import json
import logging
import os
import shutil
import threading
from collections.abc import Iterable
from pathlib import Path
from types import TracebackType
from typing import Any, Self

from lerobot.configs.video import DepthEncoderConfig, RGBEncoderConfig
from lerobot.datasets.aggregate import aggregate_datasets
from lerobot.datasets.dataset_metadata import LeRobotDatasetMetadata
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from dataset_tools.errors import ConversionError
from dataset_tools.options import VideoEncoding
from lerobot_videoglue.atomic_files import write_json_atomic
from lerobot_videoglue.keys import VIDEO_BACKEND

SOURCES_FILE = Path("meta") / "videoglue_sources.json"
EPISODES_DIR, WRITING_DIR, BASE_DIR, MERGED_DIR, SIDE_DIR = "episodes", ".writing", "base", "merged", "side"
log = logging.getLogger(__name__)
_stop_requested = threading.Event()


def request_stop(signum: int | None = None, frame: object = None) -> None:
    """Ask every `StagedDataset` of this process to stop before its next episode, as after an interrupt: the episodes
    written so far stay resumable. Safe to use as a signal handler (it only sets a flag; an exception raised by the
    handler could land inside the encoder and leave the dataset unfinishable)."""
    _stop_requested.set()


def clear_stop_request() -> None:
    _stop_requested.clear()


def stop_requested() -> bool:
    """Whether `request_stop` was called since the last `clear_stop_request`."""
    return _stop_requested.is_set()


def read_sources(dataset_root: Path) -> list[str]:
    """Source id of every episode of a dataset written by this module, in episode order."""
    path = Path(dataset_root) / SOURCES_FILE
    return list(json.loads(path.read_text())["episodes"]) if path.exists() else []


def staging_path(root: Path) -> Path:
    """Where a dataset for `root` is built before it is moved into place: `<parent>/.<name>.partial`."""
    root = Path(root).resolve()
    return root.parent / f".{root.name}.partial"


def move_into_place(staging: Path, root: Path) -> None:
    """Replace `root` (if any) by the complete dataset at `staging`, dropping LeRobot's empty frame folder."""
    old = root.parent / f".{root.name}.old"
    if root.exists():
        os.replace(root, old)
    os.replace(staging, root)
    images = root / "images"  # LeRobot's frame staging area, empty once every episode is encoded
    if images.is_dir() and not any(p.is_file() for p in images.rglob("*")):
        shutil.rmtree(images)
    if old.exists():
        shutil.rmtree(old)


def rgb_encoder_config(video: VideoEncoding) -> RGBEncoderConfig:
    """LeRobot's encoder config of `video`.

    Raises:
        ConversionError: the codec cannot encode that pixel format here (LeRobot's reason, with the flags).
    """
    try:
        return RGBEncoderConfig(vcodec=video.vcodec, pix_fmt=video.pix_fmt, crf=video.crf)
    except ValueError as exc:
        raise ConversionError(f"--vcodec {video.vcodec} --pix-fmt {video.pix_fmt}: {exc}") from None


class StagedDataset:
    """A LeRobotDataset written as a journal of finished episodes and moved to `root` when the `with` block succeeds.

    Every episode is written as its own one-episode LeRobotDataset under `<staging>/episodes/.writing/`, finalized,
    its files fsync'd, and renamed to `<staging>/episodes/<n>/` in one atomic step: a finished episode survives any
    signal (SIGKILL included) or power loss, a half-written one is never mistaken for finished. When the block
    succeeds, the episodes (after the dataset being appended to, kept as `<staging>/base/`) are merged into one
    dataset with LeRobot's `aggregate_datasets` (one video and data file per episode: merging by re-muxing would cost
    time quadratic in the episodes), the side files written with `write_json` are added, and it replaces `root`.

    Args:
        root: destination folder of the finished dataset.
        repo_id: dataset id stored in the metadata (e.g. "local/mw_demos").
        fps: frames per second of every episode.
        features: LeRobot features dict (without the automatic index/timestamp features).
        overwrite: replace an existing dataset at `root` once the new one is complete.
        resume: continue an interrupted run from its staging folder, or append to the finished dataset at `root`.
        video: how camera images are encoded (`options.VideoEncoding`; None: its default).
        create_kwargs: passed on to `LeRobotDataset.create` (e.g. `robot_type`, `use_videos`).

    On an exception inside the block the finished episodes stay in the staging folder (rerun with `resume=True` to
    go on), `root` is left untouched, and the exception propagates; a full disk becomes a `ConversionError` that says
    so (the episode being written is removed, freeing its space).
    """

    def __init__(
        self,
        root: str | Path,
        repo_id: str,
        fps: int,
        features: dict[str, dict],
        *,
        overwrite: bool = False,
        resume: bool = False,
        video: VideoEncoding | None = None,
        **create_kwargs: Any,
    ) -> None:
        self.root = Path(root).resolve()
        self.staging = staging_path(self.root)
        self.repo_id, self.fps, self.features = repo_id, fps, features
        self.overwrite, self.resume, self.create_kwargs = overwrite, resume, create_kwargs
        # LeRobot's lossless depth encoder, minus x265's per-file banner on stderr.
        self.create_kwargs.setdefault(
            "depth_encoder", DepthEncoderConfig(extra_options={"x265-params": "lossless=1:log-level=error"})
        )
        self.create_kwargs.setdefault("rgb_encoder", rgb_encoder_config(video or VideoEncoding()))
        self.create_kwargs.setdefault("video_backend", VIDEO_BACKEND)
        # Streaming encoding (frames go to the encoder as they are added, no PNG round trip) is faster here. Its queue
        # must be unbounded: when a bounded one is full, LeRobot drops the frame (it was made for live capture).
        self.create_kwargs.setdefault("streaming_encoding", True)
        self.create_kwargs.setdefault("encoder_queue_maxsize", 0)
        if overwrite and resume:
            raise ValueError("choose one of --overwrite (replace the dataset) and --resume (continue or append to it)")
        self.sources: list[str] = []
        self._source_set: set[str] = set()
        self._parts: list[Path] = []
        self._entered = False

    @property
    def episodes_dir(self) -> Path:
        return self.staging / EPISODES_DIR

    @property
    def meta(self) -> LeRobotDatasetMetadata | None:
        """The metadata of the first finished part (the dataset appended to, or the first episode); None before."""
        return LeRobotDatasetMetadata(self.repo_id, root=self._parts[0]) if self._parts else None

    # -- lifecycle ----------------------------------------------------------------------------------------------
    def __enter__(self) -> Self:
        if self.root.exists() and not (self.overwrite or self.resume):
            raise FileExistsError(
                f"{self.root} already exists: pass --overwrite to replace it or --resume to append to it"
            )
        if self.staging.exists() and not self.resume:
            log.info("removing the partial dataset of an earlier run at %s (use --resume to continue it)", self.staging)
            shutil.rmtree(self.staging)
        if self.staging.exists() and not self.episodes_dir.is_dir() and not (self.staging / BASE_DIR).is_dir():
            raise ConversionError(f"{self.staging} was left by an older version of these tools and cannot be resumed; "
                                  "delete it and rerun")
        if self.resume and not self.staging.exists() and self.root.exists():
            log.info("appending to %s: copying it to %s", self.root, self.staging / BASE_DIR)
            self.staging.mkdir(parents=True)
            shutil.copytree(self.root, self.staging / BASE_DIR)
        self.episodes_dir.mkdir(parents=True, exist_ok=True)
        shutil.rmtree(self.episodes_dir / WRITING_DIR, ignore_errors=True)  # an episode a kill interrupted
        base = self.staging / BASE_DIR
        self._parts = ([base] if base.is_dir() else []) + sorted(
            (p for p in self.episodes_dir.iterdir() if p.name.isdigit()), key=lambda p: int(p.name))
        self.sources = [source for part in self._parts for source in read_sources(part)]
        self._source_set = set(self.sources)
        if self.sources:
            log.info("resuming %s with %d episodes already written", self.staging, len(self.sources))
        self._entered = True
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        if exc_type is not None and not self.sources:
            shutil.rmtree(self.staging, ignore_errors=True)  # nothing to resume
            return
        if exc_type is not None:
            log.error("stopped; %d complete episodes kept at %s (rerun with --resume to continue)",
                      len(self.sources), self.staging)
            return
        if not self._parts:
            shutil.rmtree(self.staging, ignore_errors=True)
            return
        merged = self.staging / MERGED_DIR
        shutil.rmtree(merged, ignore_errors=True)
        log.info("merging %d episodes into one dataset", len(self.sources))
        aggregate_datasets([self.repo_id] * len(self._parts), self.repo_id, roots=self._parts, aggr_root=merged,
                           concatenate_videos=False, concatenate_data=False)
        write_json_atomic(merged / SOURCES_FILE, {"episodes": self.sources})
        side = self.staging / SIDE_DIR
        if side.is_dir():
            shutil.copytree(side, merged, dirs_exist_ok=True)
        move_into_place(merged, self.root)
        shutil.rmtree(self.staging)
        log.info("wrote %s (%d episodes)", self.root, len(self.sources))

    # -- writing ------------------------------------------------------------------------------------------------
    def write_json(self, relative_path: str | Path, payload: Any) -> Path:
        """Write a JSON side file of the dataset (it moves to `root` with it); returns its final path."""
        assert self._entered, "use StagedDataset inside a `with` block"
        path = self.staging / SIDE_DIR / relative_path
        path.parent.mkdir(parents=True, exist_ok=True)
        write_json_atomic(path, payload)
        return self.root / relative_path

    def has(self, source_id: str) -> bool:
        """Whether an episode from this source is already in the dataset (skip it when resuming)."""
        return source_id in self._source_set

    def add_episode(self, source_id: str, frames: Iterable[dict[str, Any]]) -> int:
        """Write one episode: every frame dict holds all features plus "task". Returns the number of frames; the
        episode is durable (on disk, renamed into the journal) when this returns.

        If `frames` raises part-way, the partial episode is discarded and the exception propagates.

        Raises:
            ConversionError: the disk filled up (the partial episode is removed, the finished ones are kept).
        """
        assert self._entered, "use StagedDataset inside a `with` block"
        if _stop_requested.is_set():
            raise KeyboardInterrupt(f"stop requested before episode {source_id!r}")
        if self.has(source_id):
            raise ValueError(f"episode source {source_id!r} is already in the dataset")
        writing = self.episodes_dir / WRITING_DIR
        shutil.rmtree(writing, ignore_errors=True)
        try:
            count = self._write_episode(writing, source_id, frames)
        except BaseException as exc:
            shutil.rmtree(writing, ignore_errors=True)
            if _disk_full(exc):
                raise ConversionError(
                    f"the disk is full at {self.staging} ({_free_mb(self.staging)} MB free): {len(self.sources)} "
                    "complete episodes are kept there; free some space and rerun with --resume") from None
            raise
        number = int(self._parts[-1].name) + 1 if self._parts and self._parts[-1].name.isdigit() else 0
        final = self.episodes_dir / f"{number:06d}"
        os.replace(writing, final)
        _fsync_dir(self.episodes_dir)
        self._parts.append(final)
        self.sources.append(source_id)
        self._source_set.add(source_id)
        return count

    def _write_episode(self, folder: Path, source_id: str, frames: Iterable[dict[str, Any]]) -> int:
        """One finalized, fsync'd one-episode dataset at `folder`; the number of frames."""
        dataset = LeRobotDataset.create(self.repo_id, fps=self.fps, features=copy.deepcopy(self.features),
                                        root=folder, **self.create_kwargs)
        count = 0
        try:
            for frame in frames:
                dataset.add_frame(frame)
                count += 1
            if count == 0:
                raise ValueError(f"episode source {source_id!r} has no frames")
            dataset.save_episode()
        except BaseException:
            if dataset.has_pending_frames():
                dataset.clear_episode_buffer()
            dataset.finalize()
            raise
        dataset.finalize()
        write_json_atomic(folder / SOURCES_FILE, {"episodes": [source_id]})
        _fsync_tree(folder)
        return count


def _fsync_dir(folder: Path) -> None:
    fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)


def _fsync_tree(folder: Path) -> None:
    """Flush every file and folder under `folder` to disk (so a rename after it publishes complete data)."""
    for path in sorted(folder.rglob("*"), reverse=True):
        if path.is_file():
            with path.open("rb") as handle:
                os.fsync(handle.fileno())
        elif path.is_dir():
            _fsync_dir(path)
    _fsync_dir(folder)


def _disk_full(exc: BaseException) -> bool:
    """Whether `exc`, or an exception in its chain, is "No space left on device" (LeRobot re-raises it as others)."""
    seen: set[int] = set()
    while exc is not None and id(exc) not in seen:
        if isinstance(exc, OSError) and exc.errno == errno.ENOSPC:
            return True
        seen.add(id(exc))
        exc = exc.__cause__ or exc.__context__
    return False


def _free_mb(folder: Path) -> int:
    return shutil.disk_usage(folder if folder.exists() else folder.parent).free // 2**20
