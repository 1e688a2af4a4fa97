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

from dataset_tools.captions import CAPTION_BY_CHOICES, CaptionBy, list_clips
from dataset_tools.cli import add_output_arguments, run
from dataset_tools.clips import Clip, read_clip
from dataset_tools.errors import ConversionError, SourceError
from dataset_tools.loading import Skipped
from dataset_tools.options import OnError, OutputOptions
from dataset_tools.sharding import select_shard
from dataset_tools.summary import ConversionSummary, empty_shard
from dataset_tools.video_io import probe_video
from lerobot_videoglue.keys import MAIN_CAMERA, camera_features, camera_keys


def convert_videos(
    videos: str | Path,
    out: OutputOptions,
    *,
    captions: str | Path | None = None,
    caption_by: CaptionBy = "label",
    templates: Iterable[str] = (),
    camera: str = MAIN_CAMERA,
    max_frames: int | None = None,
    min_frames: int = 1,
) -> ConversionSummary:
    """Convert a folder of captioned videos into the LeRobotDataset at `out.root`.

    Args:
        videos: folder of mp4 / webm / avi / mov / gif files (searched recursively).
        out: destination and writing options. `out.size` defaults to the size of the first clip (in sorted order,
            over all shards), `out.fps` to its rate, rounded (clips at other rates are resampled).
        captions: manifest (CSV / JSON / JSONL), SSv2 labels folder or file; None for sidecar `.txt` files.
        caption_by: SSv2: caption by "label" or "template".
        templates: SSv2: keep only these templates.
        camera: the video feature is `observation.images.<camera>`.
        max_frames: keep at most the first `max_frames` frames (after resampling) of each clip.
        min_frames: leave out (as filtered) clips with fewer frames.

    Raises:
        ConversionError: an existing destination (checked first), no videos, unreadable captions, or bad input with
            `out.on_error` "fail".
    """
    out.check_destination()
    from dataset_tools.writer import write_dataset  # LeRobot loads here: reader processes re-import this module

    start = time.perf_counter()  # the summary's frames/s counts listing, probing and writing, not LeRobot's import
    videos = Path(videos)
    entries = list_clips(videos, Path(captions) if captions is not None else None, caption_by=caption_by,
                         templates=templates)
    clips = [e for e in entries if isinstance(e, Clip)]
    if not clips:
        raise ConversionError(f"{videos}: no captioned videos ({len(entries)} problems, e.g. "
                              f"{entries[0].path}: {entries[0].reason})" if entries else f"{videos}: no videos")
    mine = select_shard(entries, out.shard)
    if not mine:
        return empty_shard(out.root, out.shard, len(entries))
    probed_size, probed_fps = _probe_first(clips, out.on_error)
    size = out.size or probed_size
    fps = out.fps or max(1, round(probed_fps))
    key = camera_keys(camera).image
    read = partial(read_clip, key=key, fps=fps, size=size, resize_mode=out.resize_mode, max_frames=max_frames,
                   min_frames=min_frames)
    features = camera_features(camera, *size, streams=("image",))
    return write_dataset([e for e in mine if isinstance(e, Clip)], read, features, fps, out,
                         problems=[e for e in mine if isinstance(e, Skipped)], desc="videoglue-convert-videos",
                         started=start)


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


def build_parser() -> argparse.ArgumentParser:
    """The command line of `videoglue-convert-videos` (every flag with its help text)."""
    parser = argparse.ArgumentParser(prog="videoglue-convert-videos", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--videos", required=True, type=Path, help="folder of mp4/webm/avi/mov/gif videos")
    parser.add_argument("--captions", type=Path, help="CSV/JSON/JSONL manifest (path or id -> caption), or a "
                        "Something-Something v2 labels folder/file; default: sidecar .txt files")
    parser.add_argument("--caption-by", choices=CAPTION_BY_CHOICES, default="label",
                        help="Something-Something v2: caption by label or by template (default: %(default)s)")
    parser.add_argument("--template", action="append", default=[], dest="templates",
                        help="Something-Something v2: keep only this template (repeatable)")
    parser.add_argument("--templates-file", type=Path, help="Something-Something v2: keep only the templates "
                        "listed in this file, one per line")
    parser.add_argument("--camera", default=MAIN_CAMERA, help="the video feature is observation.images.CAMERA "
                        "(default: %(default)s)")
    parser.add_argument("--max-frames", type=int, help="keep at most this many frames of each clip")
    parser.add_argument("--min-frames", type=int, default=1, help="leave out clips with fewer frames "
                        "(default: %(default)s)")
    add_output_arguments(parser)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    templates = list(args.templates)
    if args.templates_file is not None:
        if not args.templates_file.is_file():
            parser.error(f"{args.templates_file}: no such templates file")
        templates += [line.strip() for line in args.templates_file.read_text().splitlines() if line.strip()]
    work = partial(convert_videos, args.videos, captions=args.captions, caption_by=args.caption_by,
                   templates=tuple(templates), camera=args.camera, max_frames=args.max_frames,
                   min_frames=args.min_frames)
    return run("videoglue-convert-videos", work, args)


if __name__ == "__main__":
    raise SystemExit(main())
