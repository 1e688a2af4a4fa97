"""A captioned video clip and how one clip becomes an episode (runs in reader processes: no LeRobot import)."""

from dataclasses import dataclass

from dataset_tools.episode import Episode
from dataset_tools.errors import Filtered
from dataset_tools.frames import ResizeMode
from dataset_tools.loading import Source
from dataset_tools.video_io import read_frames


@dataclass(frozen=True)
class Clip(Source):
    """A video to convert (`path`) with its caption; `source_id` is its path relative to the videos folder."""

    caption: str


def read_clip(clip: Clip, *, key: str, fps: int, size: tuple[int, int], resize_mode: ResizeMode,
              max_frames: int | None, min_frames: int) -> Episode:
    """Decode one clip into an episode {key: (T, H, W, 3) uint8} at `fps`, captioned by `clip.caption`.

    Raises:
        SourceError: unreadable, truncated or empty video.
        Filtered: fewer than `min_frames` frames after resampling.
    """
    frames = read_frames(clip.path, fps=fps, size=size, resize_mode=resize_mode, max_frames=max_frames)
    if len(frames) < min_frames:
        raise Filtered(clip.path, f"{len(frames)} frames at {fps} fps, fewer than --min-frames {min_frames}")
    return Episode(clip.source_id, clip.path, clip.caption, {key: frames})
