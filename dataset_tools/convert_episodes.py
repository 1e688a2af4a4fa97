"""`videoglue-convert-episodes`: language-labelled robot episodes -> a LeRobotDataset v3 (D_l,a and D_a).

Layouts (`layouts/`): Bridge V2 raw recordings, BridgeData's numpy format (AVDC's Bridge data), CALVIN, AVDC's
Meta-World and iTHOR data as released, RLDS (Open-X-Embodiment TFRecord shards), and a generic npz/HDF5 + mapping
layout. A tree of another shape is refused
with what was expected. Output: cameras as video (`observation.images.<camera>`, depth as
`observation.depth.<camera>`), `observation.state`, `action`, and `task` (the instruction; "" for action-only data).

    videoglue-convert-episodes --layout LAYOUT --input DIR [--mapping map.json] --root OUT
"""

import argparse
import time
from collections.abc import Sequence
from dataclasses import replace
from functools import partial
from pathlib import Path
from typing import Any

from dataset_tools.cli import add_output_arguments, run
from dataset_tools.episode import Episode, features_of, is_depth, is_image
from dataset_tools.errors import ConversionError, Filtered, SourceError
from dataset_tools.layouts import LAYOUTS, LayoutOptions
from dataset_tools.layouts.base import (
    CALVIN_ACTION_CHOICES,
    CALVIN_CAPTION_CHOICES,
    CAMERAS_AS_CHOICES,
    STATE_KEY_CHOICES,
    UNLABELLED_CHOICES,
)
from dataset_tools.layouts.generic import read_mapping
from dataset_tools.loading import Reader, Skipped, Source
from dataset_tools.options import OnError, OutputOptions
from dataset_tools.sharding import select_shard
from dataset_tools.summary import ConversionSummary, empty_shard

_CAMERA_FOLDER_LAYOUTS = ("avdc",)  # layouts whose camera folders can hold their own rollouts (--cameras-as)


def convert_episodes(
    layout: str,
    input_dir: str | Path,
    out: OutputOptions,
    *,
    options: LayoutOptions | None = None,
    mapping: str | Path | None = None,
) -> ConversionSummary:
    """Convert the episodes of `input_dir` in `layout` into the LeRobotDataset at `out.root`.

    Args:
        layout: one of `LAYOUTS` ("bridge", "bridge-numpy", "calvin", "avdc", "avdc-thor", "rlds", "generic").
        input_dir: the layout's top folder (Bridge: any folder above the trajectories; CALVIN: one split folder).
        out: destination and writing options. `out.size` (height, width) applies to every camera (None keeps each
            camera's size in the first episode); `out.fps` defaults to the layout's rate (Bridge 5, CALVIN 30, AVDC
            Meta-World 80, iTHOR 1 frame per step, RLDS: known datasets' rates, generic: the mapping's).
        options: what to read (cameras, actions, unlabelled data, depth, layout specifics); None: defaults.
        mapping: generic layout: the JSON / YAML mapping file (overrides `options.mapping`).

    Raises:
        ConversionError: an existing destination (checked first), unknown layout, a tree without the layout's shape,
            unreadable layout files, or bad input with `out.on_error` "fail".
    """
    out.check_destination()
    from dataset_tools.writer import write_dataset  # LeRobot loads here: reader processes re-import this module

    start = time.perf_counter()  # the summary's frames/s counts listing, probing and writing, not LeRobot's import
    if layout not in LAYOUTS:
        raise ConversionError(f"unknown layout {layout!r}; choose from {sorted(LAYOUTS)}")
    options = options or LayoutOptions()
    if options.cameras_as == "episodes" and layout not in _CAMERA_FOLDER_LAYOUTS:
        raise ConversionError(f"--cameras-as episodes applies to --layout {'/'.join(_CAMERA_FOLDER_LAYOUTS)} (camera "
                              f"folders that hold their own rollouts); in {layout} every camera sees the same episode")
    if mapping is not None:
        options = replace(options, mapping=read_mapping(Path(mapping)))
    listing = LAYOUTS[layout](Path(input_dir), options)
    fps = out.fps or listing.fps
    if not fps:
        where = " or put 'fps' in the mapping" if layout == "generic" else ""
        raise ConversionError(f"{layout}: the input records no frame rate; pass --fps{where}")
    mine = select_shard(listing.entries, out.shard)
    if not mine:
        return empty_shard(out.root, out.shard, len(listing.entries))
    features = features_of(_probe_first(listing.entries, listing.read, out.on_error))
    if out.size is not None:
        features = {name: _resized(feature, out.size) if is_image(name) or is_depth(name) else feature
                    for name, feature in features.items()}
    return write_dataset([e for e in mine if not isinstance(e, Skipped)], listing.read, features, fps, out,
                         problems=[e for e in mine if isinstance(e, Skipped)],
                         desc=f"videoglue-convert-episodes ({layout})", robot_type=listing.robot_type, started=start,
                         notes=listing.notes)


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


def build_parser() -> argparse.ArgumentParser:
    """The command line of `videoglue-convert-episodes` (every flag with its help text)."""
    parser = argparse.ArgumentParser(prog="videoglue-convert-episodes", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--layout", required=True, choices=sorted(LAYOUTS), help="layout of --input")
    parser.add_argument("--input", required=True, type=Path, help="top folder of the episodes")
    parser.add_argument("--mapping", type=Path, help="generic layout: JSON/YAML mapping of file keys to features")
    parser.add_argument("--cameras", help="comma-separated cameras to keep (Bridge: images0,images1; CALVIN: "
                        "static,gripper; AVDC: camera folders); default: those every episode has")
    parser.add_argument("--cameras-as", choices=CAMERAS_AS_CHOICES, default="views", help="AVDC: the camera folders "
                        "of a task show the same episodes (views: a video per camera) or hold their own rollouts "
                        "(episodes: one episode per camera folder and episode, video observation.images.main) "
                        "(default: %(default)s)")
    parser.add_argument("--no-actions", action="store_true", help="leave actions out and keep every frame "
                        "(an actionless, video-only dataset)")
    parser.add_argument("--unlabelled", choices=UNLABELLED_CHOICES, help="episodes without a language label: keep "
                        "them with task '' or drop them (default: keep for bridge/generic, drop for calvin's play)")
    parser.add_argument("--no-depth", action="store_true", help="CALVIN: leave the depth cameras out")
    parser.add_argument("--state-key", default="full_state", choices=STATE_KEY_CHOICES,
                        help="Bridge: obs_dict.pkl key of observation.state (default: %(default)s)")
    parser.add_argument("--calvin-action", default="rel_actions", choices=CALVIN_ACTION_CHOICES,
                        help="CALVIN: relative or absolute actions (default: %(default)s)")
    parser.add_argument("--calvin-caption", default="ann", choices=CALVIN_CAPTION_CHOICES,
                        help="CALVIN: task text from the sentence (ann) or the task id (default: %(default)s)")
    parser.add_argument("--play-len", type=int, default=64, help="CALVIN with --unlabelled keep: frames per "
                        "episode of unannotated play (default: %(default)s)")
    parser.add_argument("--allow-pickle", action="store_true", help="unpickle with plain pickle the files that the "
                        "restricted reader refuses (classes beyond plain data and NumPy arrays); this RUNS CODE "
                        "stored in them: only for files you trust")
    add_output_arguments(parser)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    options = LayoutOptions(
        cameras=tuple(c.strip() for c in args.cameras.split(",") if c.strip()) if args.cameras else None,
        actions=not args.no_actions, unlabelled=args.unlabelled, depth=not args.no_depth, state_key=args.state_key,
        calvin_action=args.calvin_action, calvin_caption=args.calvin_caption, play_len=args.play_len,
        cameras_as=args.cameras_as, allow_pickle=args.allow_pickle)
    work = partial(convert_episodes, args.layout, args.input, options=options, mapping=args.mapping)
    return run("videoglue-convert-episodes", work, args)


if __name__ == "__main__":
    raise SystemExit(main())
