"""`videoglue-convert-videos`: captioned actionless videos -> a LeRobotDataset v3 (the D_l of the papers).

One episode per clip, one video feature (`observation.images.<camera>`), no action, `task` = the caption. Captions
come from a CSV / JSON / JSONL manifest, sidecar `.txt` files or Something-Something v2 labels (`captions.py`).

    videoglue-convert-videos --videos clips/ --captions captions.csv --root data/clips --repo-id local/clips
"""

import argparse
import time
from collections.abc import Iterable, Sequence
from functools import partial
from pathlib import Path
from typing import TYPE_CHECKING

from dataset_tools.captions import CaptionBy, list_clips
from dataset_tools.cli import add_output_arguments, frame_size, run
from dataset_tools.clips import Clip, read_clip
from dataset_tools.episode import IMAGE_NAMES, IMAGE_PREFIX
from dataset_tools.errors import ConversionError, SourceError
from dataset_tools.frames import ResizeMode
from dataset_tools.loading import OnError, Skipped
from dataset_tools.sharding import select_shard
from dataset_tools.video_io import probe_video

if TYPE_CHECKING:
    from dataset_tools.writer import ConversionSummary


def convert_videos(
    videos: str | Path,
    root: str | Path,
    repo_id: str = "local/videos",
    *,
    captions: str | Path | None = None,
    caption_by: CaptionBy = "label",
    templates: Iterable[str] = (),
    camera: str = "main",
    size: tuple[int, int] | None = None,
    resize_mode: ResizeMode = "crop",
    fps: int | None = None,
    max_frames: int | None = None,
    min_frames: int = 1,
    on_error: OnError = "fail",
    resume: bool = False,
    overwrite: bool = False,
    shard: tuple[int, int] | None = None,
    workers: int = 0,
) -> "ConversionSummary":
    """Convert a folder of captioned videos into the LeRobotDataset at `root`.

    Args:
        videos: folder of mp4 / webm / avi / mov / gif files (searched recursively).
        root: destination folder of the dataset.
        repo_id: dataset id stored in its metadata.
        captions: manifest (CSV / JSON / JSONL), SSv2 labels folder or file; None for sidecar `.txt` files.
        caption_by: SSv2: caption by "label" or "template".
        templates: SSv2: keep only these templates.
        camera: the video feature is `observation.images.<camera>`.
        size: output (height, width) pixels; None: the size of the first clip (in sorted order, over all shards).
        resize_mode: "crop", "pad" or "squash" for clips of another size or aspect.
        fps: output frame rate; None: the first clip's rate, rounded. Clips at other rates are resampled.
        max_frames: keep at most the first `max_frames` frames (after resampling) of each clip.
        min_frames: leave out (as filtered) clips with fewer frames.
        on_error, resume, overwrite, workers: see `writer.write_dataset`.
        shard: (I, N) converts the I-th of N contiguous slices of the sorted clips.

    Raises:
        ConversionError: no videos, unreadable captions, or bad input with on_error="fail".
    """
    from dataset_tools.writer import write_dataset  # LeRobot loads here: reader processes re-import this module

    start = time.perf_counter()
    videos = Path(videos)
    entries = list_clips(videos, Path(captions) if captions is not None else None, caption_by=caption_by,
                         templates=templates)
    clips = [e for e in entries if isinstance(e, Clip)]
    if not clips:
        raise ConversionError(f"{videos}: no captioned videos ({len(entries)} problems, e.g. "
                              f"{entries[0].path}: {entries[0].reason})" if entries else f"{videos}: no videos")
    probed_size, probed_fps = _probe_first(clips, on_error)
    size = size or probed_size
    fps = fps or max(1, round(probed_fps))
    key = f"{IMAGE_PREFIX}{camera}"
    features = {key: {"dtype": "video", "shape": (*size, 3), "names": IMAGE_NAMES}}
    read = partial(read_clip, key=key, fps=fps, size=size, resize_mode=resize_mode, max_frames=max_frames,
                   min_frames=min_frames)
    mine = select_shard(entries, shard)
    return write_dataset([e for e in mine if isinstance(e, Clip)], read, features, fps, root, repo_id,
                         problems=[e for e in mine if isinstance(e, Skipped)], resize_mode=resize_mode,
                         on_error=on_error, resume=resume, overwrite=overwrite, workers=workers,
                         desc="videoglue-convert-videos", started=start)


def _probe_first(clips: Sequence[Clip], on_error: OnError) -> tuple[tuple[int, int], float]:
    """(height, width) and fps of the first clip whose header reads (the same clip in every shard)."""
    for clip in clips:
        try:
            info = probe_video(clip.path)
        except SourceError as exc:
            if on_error == "fail":
                raise ConversionError(f"{exc} (pass --on-error skip to leave such inputs out)") from exc
            continue
        return (info.height, info.width), info.fps
    raise ConversionError(f"none of the {len(clips)} videos can be opened")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="videoglue-convert-videos", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--videos", required=True, type=Path, help="folder of mp4/webm/avi/mov/gif videos")
    parser.add_argument("--captions", type=Path, help="CSV/JSON/JSONL manifest (path or id -> caption), or a "
                        "Something-Something v2 labels folder/file; default: sidecar .txt files")
    parser.add_argument("--caption-by", choices=("label", "template"), default="label",
                        help="Something-Something v2: caption by label or by template (default: %(default)s)")
    parser.add_argument("--template", action="append", default=[], dest="templates",
                        help="Something-Something v2: keep only this template (repeatable)")
    parser.add_argument("--templates-file", type=Path, help="Something-Something v2: keep only the templates "
                        "listed in this file, one per line")
    parser.add_argument("--camera", default="main", help="the video feature is observation.images.CAMERA "
                        "(default: %(default)s)")
    parser.add_argument("--max-frames", type=int, help="keep at most this many frames of each clip")
    parser.add_argument("--min-frames", type=int, default=1, help="leave out clips with fewer frames")
    add_output_arguments(parser, default_repo_id="local/videos")
    args = parser.parse_args(argv)

    def convert() -> "ConversionSummary":
        templates = list(args.templates)
        if args.templates_file is not None:
            if not args.templates_file.is_file():
                raise ConversionError(f"{args.templates_file}: no such templates file")
            templates += [line.strip() for line in args.templates_file.read_text().splitlines() if line.strip()]
        return convert_videos(
            args.videos, args.root, args.repo_id, captions=args.captions, caption_by=args.caption_by,
            templates=templates, camera=args.camera, size=frame_size(args.size), resize_mode=args.resize,
            fps=args.fps, max_frames=args.max_frames, min_frames=args.min_frames, on_error=args.on_error,
            resume=args.resume, overwrite=args.overwrite, shard=args.shard, workers=args.workers)

    return run("videoglue-convert-videos", convert, push_to=args.repo_id if args.push_to_hub else None)


if __name__ == "__main__":
    raise SystemExit(main())
