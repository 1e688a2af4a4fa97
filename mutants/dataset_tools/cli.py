"""Command-line options and the run wrapper shared by `videoglue-convert-videos` and `videoglue-convert-episodes`."""

import argparse
import logging
import os
from collections.abc import Callable
from typing import TYPE_CHECKING

from tqdm.contrib.logging import logging_redirect_tqdm

from dataset_tools.errors import ConversionError
from dataset_tools.frames import RESIZE_MODES
from dataset_tools.sharding import parse_shard

if TYPE_CHECKING:
    from dataset_tools.writer import ConversionSummary

log = logging.getLogger("dataset_tools")


def add_output_arguments(parser: argparse.ArgumentParser, default_repo_id: str) -> None:
    """--root, --repo-id, --on-error, --resume/--overwrite, --shard, --workers, --push-to-hub, --size, --resize."""
    out = parser.add_argument_group("output")
    out.add_argument("--root", required=True, help="folder of the dataset to write (must not exist, unless "
                     "--resume or --overwrite)")
    out.add_argument("--repo-id", default=default_repo_id, help="dataset id stored in the metadata and used by "
                     "--push-to-hub (default: %(default)s)")
    out.add_argument("--size", type=int, nargs="+", metavar="PIXELS",
                     help="output frame size: H W, or one number for square frames (default: the first input's)")
    out.add_argument("--resize", choices=RESIZE_MODES, default="crop", help="fit other sizes by centre crop, "
                     "pad or squash (default: %(default)s)")
    out.add_argument("--fps", type=int, help="frames per second of the dataset")
    out.add_argument("--on-error", choices=("fail", "skip"), default="fail", help="fail: stop at the first bad "
                     "input, nothing moved into place; skip: leave it out and list it in meta/videoglue_skipped.json")
    mode = out.add_mutually_exclusive_group()
    mode.add_argument("--resume", action="store_true", help="continue an interrupted run (or append to --root)")
    mode.add_argument("--overwrite", action="store_true", help="replace an existing dataset at --root")
    out.add_argument("--shard", type=parse_shard, metavar="I/N", help="convert only the I-th (from 0) of N "
                     "contiguous slices of the sorted inputs; merge the shards with lerobot-edit-dataset")
    out.add_argument("--workers", type=int, default=max(1, (os.cpu_count() or 2) - 1),
                     help="reader processes decoding while the main process encodes and writes; 0 reads in the "
                     "main process (default: %(default)s, one per CPU core besides the writer's)")
    out.add_argument("--push-to-hub", action="store_true", help="upload the finished dataset as --repo-id")


def frame_size(values: list[int] | None) -> tuple[int, int] | None:
    """--size as (height, width) pixels: one value means square, two mean H W."""
    if values is None:
        return None
    if len(values) not in (1, 2) or min(values) <= 0:
        raise ConversionError(f"--size {' '.join(map(str, values))}: give H W or one positive number")
    return (values[0], values[-1])


def setup_console_output() -> None:
    """INFO logging, and silence what the encoders and `datasets` print for every episode (our tqdm bars stay)."""
    import av
    from datasets.utils.logging import disable_progress_bar

    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    logging.getLogger().setLevel(logging.INFO)  # also when an import already configured the root logger
    os.environ.setdefault("SVT_LOG", "1")  # the AV1 encoder prints its settings for every episode otherwise
    av.logging.set_libav_level(av.logging.ERROR)  # FFmpeg's per-file notes ("moving the moov atom ...")
    disable_progress_bar()  # LeRobot's per-episode `datasets` progress bars would break our own


def run(name: str, convert: Callable[[], "ConversionSummary"], push_to: str | None = None) -> int:
    """Run a conversion with logging and progress bars; print its summary line, or the error and exit 1.

    With `push_to` (a Hub dataset repo id), the finished dataset is then uploaded there.
    """
    setup_console_output()
    try:
        with logging_redirect_tqdm():
            summary = convert()
    except ConversionError as exc:
        log.error("%s", exc)
        return 1
    print(summary.line(name))
    if push_to is not None:
        from dataset_tools.writer import push_to_hub

        push_to_hub(summary.root, push_to)
    return 0
