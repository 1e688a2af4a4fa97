"""Decode video files (mp4, webm, avi, mov, gif) with PyAV, one frame at a time, resampled and resized on the fly.

Only the output frames (already resized, at most `max_frames`) are kept, never the decoded file. Resampling to a
frame rate picks, for every output tick k / fps seconds, the source frame whose timestamp is nearest, so a clip
already at that rate passes through frame for frame (timestamp jitter under half a frame is harmless). A clip
that decodes to noticeably fewer frames (or less time) than its header declares is reported as truncated.
"""

from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from pathlib import Path

import av
import numpy as np

from dataset_tools.errors import SourceError, reading
from dataset_tools.frames import ResizeMode, fit

VIDEO_EXTENSIONS = (".mp4", ".webm", ".avi", ".mov", ".gif")
_TIE_S = 1e-6  # seconds: output ticks this close to the midpoint of two frames take the earlier frame


@dataclass(frozen=True)
class VideoInfo:
    """What the header says: frame size in pixels, frames per second, and the frame count (0 if not declared)."""

    height: int
    width: int
    fps: float
    frames: int


def probe_video(path: str | Path) -> VideoInfo:
    """Read the header of a video file; raises `SourceError` if it cannot be opened or has no video stream."""
    with _open(path) as container:
        stream = _video_stream(container, path)
        return VideoInfo(stream.height, stream.width, _rate(stream), stream.frames or 0)


def read_frames(path: str | Path, *, fps: float | None = None, size: tuple[int, int] | None = None,
                resize_mode: ResizeMode = "crop", max_frames: int | None = None) -> np.ndarray:
    """Decode a clip into (T, H, W, 3) uint8 RGB frames.

    Args:
        path: video file.
        fps: output frames per second (None: every decoded frame).
        size: output (height, width) in pixels (None: the file's size).
        resize_mode: "crop", "pad" or "squash" (see `frames.fit`).
        max_frames: stop decoding after this many output frames.

    Raises:
        SourceError: the file cannot be opened, decoding fails part-way, it is truncated, or it has zero frames.
    """
    frames = []
    for image in iter_frames(path, fps=fps, max_frames=max_frames):
        frames.append(fit(image, size, resize_mode) if size is not None else image)
    if not frames:
        raise SourceError(path, "zero frames")
    return np.stack(frames)


def iter_frames(path: str | Path, *, fps: float | None = None, max_frames: int | None = None) -> Iterator[np.ndarray]:
    """Yield (H, W, 3) uint8 RGB frames of a clip, resampled to `fps` when given; see `read_frames`."""
    with _open(path) as container, reading(path):
        stream = _video_stream(container, path)
        period = 1.0 / _rate(stream)
        decoded = _Decoded(container, stream, path, period)
        timed = decoded if fps is None else _nearest_resample(decoded, fps, period)
        for emitted, (_, image) in enumerate(timed, start=1):
            yield image
            if max_frames is not None and emitted >= max_frames:
                return
        decoded.check_complete()


class _Decoded(Iterable[tuple[float, np.ndarray]]):
    """The decoded frames of a stream as (seconds since the first frame, RGB image), with a truncation check."""

    def __init__(self, container: av.container.InputContainer, stream: av.VideoStream, path: str | Path,
                 period: float) -> None:
        self.container, self.stream, self.path, self.period = container, stream, path, period
        self.count, self.first, self.last = 0, 0.0, 0.0

    def __iter__(self) -> Iterator[tuple[float, np.ndarray]]:
        try:
            for frame in self.container.decode(self.stream):
                time = frame.time if frame.time is not None else self.count * self.period
                if self.count == 0:
                    self.first = time
                self.last = time
                self.count += 1
                yield time - self.first, frame.to_ndarray(format="rgb24")
        except (av.FFmpegError, OSError) as exc:
            raise SourceError(self.path, f"truncated or corrupt: decoding failed after {self.count} frames "
                                         f"({type(exc).__name__}: {exc})") from exc

    def check_complete(self) -> None:
        """Raise `SourceError` if fewer frames, or clearly less time, were decoded than the header declares."""
        declared = self.stream.frames or 0
        if declared and self.count < declared:
            raise SourceError(self.path, f"truncated: decoded {self.count} of the {declared} frames it declares")
        duration = _declared_seconds(self.container, self.stream)
        decoded = (self.last - self.first) + self.period if self.count else 0.0
        if duration and decoded < duration - max(2 * self.period, 0.05 * duration):
            raise SourceError(self.path, f"truncated: decoded {decoded:.2f} s ({self.count} frames) of the "
                                         f"{duration:.2f} s it declares")


def _nearest_resample(frames: Iterable[tuple[float, np.ndarray]], fps: float,
                      period: float) -> Iterator[tuple[float, np.ndarray]]:
    """Output tick k (time k / fps) takes the frame nearest in time, the earlier one on a tie (so doubling the rate
    repeats every frame twice); the last frame lasts one source `period`."""
    tick = 0
    previous: tuple[float, np.ndarray] | None = None
    for time, image in frames:
        if previous is not None:
            boundary = (previous[0] + time) / 2
            while tick / fps <= boundary + _TIE_S:
                yield tick / fps, previous[1]
                tick += 1
        previous = (time, image)
    if previous is not None:
        while tick / fps <= previous[0] + period / 2 + _TIE_S:
            yield tick / fps, previous[1]
            tick += 1


def _open(path: str | Path) -> av.container.InputContainer:
    """Open a video file; raises `SourceError` when FFmpeg cannot (missing, empty, truncated, not a video)."""
    if not Path(path).is_file():
        raise SourceError(path, "no such file")
    try:
        return av.open(str(path))
    except (av.FFmpegError, OSError) as exc:
        raise SourceError(path, f"cannot open it: truncated, corrupt or not a video ({type(exc).__name__}: "
                                f"{exc.strerror if isinstance(exc, OSError) and exc.strerror else exc})") from exc


def _video_stream(container: av.container.InputContainer, path: str | Path) -> av.VideoStream:
    if not container.streams.video:
        raise SourceError(path, "no video stream (truncated or not a video)")
    return container.streams.video[0]


def _rate(stream: av.VideoStream) -> float:
    rate = stream.average_rate or stream.guessed_rate or stream.base_rate
    return float(rate) if rate else 30.0


def _declared_seconds(container: av.container.InputContainer, stream: av.VideoStream) -> float:
    if stream.duration and stream.time_base:
        return float(stream.duration * stream.time_base)
    return container.duration / av.time_base if container.duration else 0.0
