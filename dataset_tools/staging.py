"""Write a LeRobotDataset v3 without ever leaving half a dataset at its destination.

Episodes go to a staging folder beside the destination (`<parent>/.<name>.partial/`); only a complete dataset is
moved to the destination. Every episode records where it came from (a source id: a file path, a task and seed) in
`meta/videoglue_sources.json`, so an interrupted run can be resumed without duplicating or losing episodes, and a
finished dataset can be appended to.
"""

import inspect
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
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from dataset_tools.errors import ConversionError
from dataset_tools.options import VideoEncoding
from lerobot_videoglue.envs.keys import VIDEO_BACKEND

SOURCES_FILE = Path("meta") / "videoglue_sources.json"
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


def write_json_atomic(path: Path, payload: Any) -> None:
    """Write `payload` as JSON to `path` through a temporary file, so `path` is never half-written."""
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(json.dumps(payload, indent=1))
    os.replace(tmp, path)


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
    """A LeRobotDataset written under a staging folder and moved to `root` when the `with` block succeeds.

    Args:
        root: destination folder of the finished dataset.
        repo_id: dataset id stored in the metadata (e.g. "local/mw_demos").
        fps: frames per second of every episode.
        features: LeRobot features dict (without the automatic index/timestamp features).
        overwrite: replace an existing dataset at `root` once the new one is complete.
        resume: continue an interrupted run from its staging folder, or append to the finished dataset at `root`.
        video: how camera images are encoded (`options.VideoEncoding`; None: its default).
        create_kwargs: passed on to `LeRobotDataset.create` (e.g. `robot_type`, `use_videos`), and those it also
            takes (e.g. `streaming_encoding`) to `LeRobotDataset.resume`.

    On an exception inside the block the staging folder is finalized and kept (rerun with `resume=True` to go on),
    `root` is left untouched, and the exception propagates.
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
        self.dataset: LeRobotDataset | None = None
        self.sources: list[str] = []
        self._source_set: set[str] = set()

    # -- lifecycle ----------------------------------------------------------------------------------------------
    def __enter__(self) -> Self:
        if self.root.exists() and not (self.overwrite or self.resume):
            raise FileExistsError(
                f"{self.root} already exists: pass --overwrite to replace it or --resume to append to it"
            )
        if self.staging.exists() and not self.resume:
            log.info("removing the partial dataset of an earlier run at %s (use --resume to continue it)", self.staging)
            shutil.rmtree(self.staging)
        if self.resume and not self.staging.exists() and self.root.exists():
            log.info("appending to %s: copying it to %s", self.root, self.staging)
            shutil.copytree(self.root, self.staging)
        self.root.parent.mkdir(parents=True, exist_ok=True)
        if self.staging.exists():
            self.sources = read_sources(self.staging)
            self._source_set = set(self.sources)
            self.dataset = LeRobotDataset.resume(self.repo_id, root=self.staging, **self._resume_kwargs())
            if self.dataset.meta.total_episodes != len(self.sources):
                raise RuntimeError(
                    f"{self.staging} holds {self.dataset.meta.total_episodes} episodes but "
                    f"{SOURCES_FILE} lists {len(self.sources)}: it cannot be resumed safely; delete it and rerun"
                )
            log.info("resuming %s with %d episodes already written", self.staging, len(self.sources))
        else:
            self.dataset = LeRobotDataset.create(
                self.repo_id, fps=self.fps, features=self.features, root=self.staging, **self.create_kwargs
            )
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        assert self.dataset is not None
        if self.dataset.has_pending_frames():
            self.dataset.clear_episode_buffer()
        self.dataset.finalize()
        if exc_type is not None and not self.sources:
            shutil.rmtree(self.staging)  # nothing to resume
            return
        if exc_type is not None:
            log.error("stopped; %d complete episodes kept at %s (rerun with --resume to continue)",
                      len(self.sources), self.staging)
            return
        move_into_place(self.staging, self.root)
        log.info("wrote %s (%d episodes)", self.root, len(self.sources))

    def _resume_kwargs(self) -> dict[str, Any]:
        """The create_kwargs that `LeRobotDataset.resume` also takes (writer settings such as streaming_encoding)."""
        accepted = inspect.signature(LeRobotDataset.resume).parameters
        return {key: value for key, value in self.create_kwargs.items() if key in accepted}

    # -- writing ------------------------------------------------------------------------------------------------
    def write_json(self, relative_path: str | Path, payload: Any) -> Path:
        """Write a JSON side file into the staged dataset (it moves to `root` with it); returns its final path."""
        assert self.dataset is not None, "use StagedDataset inside a `with` block"
        write_json_atomic(self.staging / relative_path, payload)
        return self.root / relative_path

    def has(self, source_id: str) -> bool:
        """Whether an episode from this source is already in the dataset (skip it when resuming)."""
        return source_id in self._source_set

    def add_episode(self, source_id: str, frames: Iterable[dict[str, Any]]) -> int:
        """Write one episode: every frame dict holds all features plus "task". Returns the number of frames.

        If `frames` raises part-way, the partial episode is discarded and the exception propagates.
        """
        assert self.dataset is not None, "use StagedDataset inside a `with` block"
        if _stop_requested.is_set():
            raise KeyboardInterrupt(f"stop requested before episode {source_id!r}")
        if self.has(source_id):
            raise ValueError(f"episode source {source_id!r} is already in the dataset")
        count = 0
        try:
            for frame in frames:
                self.dataset.add_frame(frame)
                count += 1
        except BaseException:
            if self.dataset.has_pending_frames():
                self.dataset.clear_episode_buffer()
            raise
        if count == 0:
            raise ValueError(f"episode source {source_id!r} has no frames")
        self.dataset.save_episode()
        self.sources.append(source_id)
        self._source_set.add(source_id)
        write_json_atomic(self.staging / SOURCES_FILE, {"episodes": self.sources})
        return count
