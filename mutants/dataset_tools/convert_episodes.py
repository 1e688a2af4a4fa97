"""`videoglue-convert-episodes`: language-labelled robot episodes -> a LeRobotDataset v3 (D_l,a and D_a).

Layouts: Bridge V2 raw, CALVIN, AVDC's released data, and a generic npz/HDF5 + mapping layout (`layouts/`).
Output: cameras as video (`observation.images.<camera>`, depth as `observation.depth.<camera>`),
`observation.state`, `action`, and `task` (the instruction; "" for action-only data).

    videoglue-convert-episodes --layout bridge|calvin|avdc|generic --input DIR [--mapping map.json] --root OUT
"""

import argparse
import time
from collections.abc import Sequence
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from dataset_tools.cli import add_output_arguments, frame_size, run
from dataset_tools.episode import Episode, features_of, is_depth, is_image
from dataset_tools.errors import ConversionError, Filtered, SourceError
from dataset_tools.frames import ResizeMode
from dataset_tools.layouts import LAYOUTS, LayoutOptions
from dataset_tools.layouts.generic import read_mapping
from dataset_tools.loading import OnError, Reader, Skipped, Source
from dataset_tools.sharding import select_shard

if TYPE_CHECKING:
    from dataset_tools.writer import ConversionSummary


def convert_episodes(
    layout: str,
    input_dir: str | Path,
    root: str | Path,
    repo_id: str = "local/episodes",
    *,
    options: LayoutOptions | None = None,
    mapping: str | Path | None = None,
    size: tuple[int, int] | None = None,
    resize_mode: ResizeMode = "crop",
    fps: int | None = None,
    on_error: OnError = "fail",
    resume: bool = False,
    overwrite: bool = False,
    shard: tuple[int, int] | None = None,
    workers: int = 0,
) -> "ConversionSummary":
    """Convert the episodes of `input_dir` in `layout` into the LeRobotDataset at `root`.

    Args:
        layout: "bridge", "calvin", "avdc" or "generic".
        input_dir: the layout's top folder (Bridge: any folder above the dated folders; CALVIN: one split folder).
        root: destination folder of the dataset.
        repo_id: dataset id stored in its metadata.
        options: what to read (cameras, actions, unlabelled data, depth, layout specifics); None: defaults.
        mapping: generic layout: the JSON / YAML mapping file (overrides `options.mapping`).
        size: (height, width) pixels of every camera; None keeps each camera's size in the first episode.
        resize_mode: "crop", "pad" or "squash" for images of another size.
        fps: frames per second; None: the layout's rate (Bridge 5, CALVIN 30, AVDC 80, generic: the mapping's).
        on_error, resume, overwrite, workers: see `writer.write_dataset`.
        shard: (I, N) converts the I-th of N contiguous slices of the sorted episodes.

    Raises:
        ConversionError: unknown layout, unreadable layout files, or bad input with on_error="fail".
    """
    from dataset_tools.writer import write_dataset  # LeRobot loads here: reader processes re-import this module

    start = time.perf_counter()
    if layout not in LAYOUTS:
        raise ConversionError(f"unknown layout {layout!r}; choose from {sorted(LAYOUTS)}")
    options = options or LayoutOptions()
    if mapping is not None:
        options = replace(options, mapping=read_mapping(Path(mapping)))
    listing = LAYOUTS[layout](Path(input_dir), options)
    fps = fps or listing.fps
    if not fps:
        raise ConversionError(f"{layout}: no frame rate; pass --fps or put 'fps' in the mapping")
    first = _probe_first(listing.entries, listing.read, on_error)
    features = features_of(first)
    if size is not None:
        features = {name: _resized(feature, size) if is_image(name) or is_depth(name) else feature
                    for name, feature in features.items()}
    mine = select_shard(listing.entries, shard)
    return write_dataset([e for e in mine if not isinstance(e, Skipped)], listing.read, features, fps, root, repo_id,
                         problems=[e for e in mine if isinstance(e, Skipped)], resize_mode=resize_mode,
                         on_error=on_error, resume=resume, overwrite=overwrite, workers=workers,
                         desc=f"videoglue-convert-episodes ({layout})", robot_type=listing.robot_type, started=start)


def _probe_first(entries: Sequence[Source | Skipped], read: Reader, on_error: OnError) -> Episode:
    """The first episode that reads (the same in every shard): it defines the dataset's features."""
    for entry in entries:
        if isinstance(entry, Skipped):
            continue
        try:
            return read(entry)
        except Filtered:
            continue
        except SourceError as exc:
            if on_error == "fail":
                raise ConversionError(f"{exc} (pass --on-error skip to leave such inputs out)") from exc
    raise ConversionError(f"none of the {len(entries)} inputs can be read")


def _resized(feature: dict[str, Any], size: tuple[int, int]) -> dict[str, Any]:
    return {**feature, "shape": (*size, feature["shape"][-1])}


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="videoglue-convert-episodes", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--layout", required=True, choices=sorted(LAYOUTS), help="layout of --input")
    parser.add_argument("--input", required=True, type=Path, help="top folder of the episodes")
    parser.add_argument("--mapping", type=Path, help="generic layout: JSON/YAML mapping of file keys to features")
    parser.add_argument("--cameras", help="comma-separated cameras to keep (Bridge: images0,images1; CALVIN: "
                        "static,gripper; AVDC: camera folders); default: those every episode has")
    parser.add_argument("--no-actions", action="store_true", help="leave actions out and keep every frame "
                        "(an actionless, video-only dataset)")
    parser.add_argument("--unlabelled", choices=("keep", "drop"), help="episodes without a language label: keep "
                        "them with task '' or drop them (default: keep for bridge/generic, drop for calvin's play)")
    parser.add_argument("--no-depth", action="store_true", help="CALVIN: leave the depth cameras out")
    parser.add_argument("--state-key", default="full_state", choices=("full_state", "state"),
                        help="Bridge: obs_dict.pkl key of observation.state (default: %(default)s)")
    parser.add_argument("--calvin-action", default="rel_actions", choices=("rel_actions", "actions"),
                        help="CALVIN: relative or absolute actions (default: %(default)s)")
    parser.add_argument("--calvin-caption", default="ann", choices=("ann", "task"),
                        help="CALVIN: task text from the sentence (ann) or the task id (default: %(default)s)")
    parser.add_argument("--play-len", type=int, default=64, help="CALVIN with --unlabelled keep: frames per "
                        "episode of unannotated play (default: %(default)s)")
    add_output_arguments(parser, default_repo_id="local/episodes")
    args = parser.parse_args(argv)
    options = LayoutOptions(
        cameras=tuple(c.strip() for c in args.cameras.split(",") if c.strip()) if args.cameras else None,
        actions=not args.no_actions, unlabelled=args.unlabelled, depth=not args.no_depth, state_key=args.state_key,
        calvin_action=args.calvin_action, calvin_caption=args.calvin_caption, play_len=args.play_len)

    def convert() -> "ConversionSummary":
        return convert_episodes(
            args.layout, args.input, args.root, args.repo_id, options=options, mapping=args.mapping,
            size=frame_size(args.size), resize_mode=args.resize, fps=args.fps, on_error=args.on_error,
            resume=args.resume, overwrite=args.overwrite, shard=args.shard, workers=args.workers)

    return run("videoglue-convert-episodes", convert, push_to=args.repo_id if args.push_to_hub else None)


if __name__ == "__main__":
    raise SystemExit(main())
