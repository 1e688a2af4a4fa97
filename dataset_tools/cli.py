"""The command-line conventions of the three dataset tools: one argument helper for what they write and how they
run (`--root`, `--repo-id`, `--size`, ..., `--executor`), and one run wrapper (logging, the summary line, one-line
errors, the Hub upload).

Importing this module is cheap (no LeRobot), so every tool answers `--help` at once.
"""

import argparse
import logging
import os
import signal
from collections.abc import Callable

from tqdm.contrib.logging import logging_redirect_tqdm

from dataset_tools.distributed import run_sharded
from dataset_tools.errors import ConversionError
from dataset_tools.executors import EXECUTORS, ExecutorOptions
from dataset_tools.frames import RESIZE_MODES
from dataset_tools.options import DEFAULT_WORKERS, ON_ERROR_CHOICES, VCODECS, OutputOptions, VideoEncoding
from dataset_tools.sharding import parse_shard
from dataset_tools.summary import RunSummary
from lerobot_videoglue.torchcodec_notice import shorten_torchcodec_fallback_warning

log = logging.getLogger("dataset_tools")


def add_output_arguments(parser: argparse.ArgumentParser, *, reads_inputs: bool = True) -> None:
    """Add the shared flags: --root, --repo-id, --size, --resume/--overwrite, --shard, --workers, --push-to-hub,
    --vcodec/--pix-fmt/--crf, the executor flags, and, for tools that read inputs (`reads_inputs`), --resize, --fps
    and --on-error."""
    out = parser.add_argument_group("output")
    out.add_argument("--root", required=True, help="folder of the dataset to write (must not exist, unless "
                     "--resume or --overwrite)")
    out.add_argument("--repo-id", help="dataset id stored in the metadata (default: local/<root folder name>)")
    out.add_argument("--size", type=int, nargs="+", metavar="PIXELS", help="frame size: H W, or one number for "
                     "square frames (default: " + ("the first input's" if reads_inputs else "128") + ")")
    if reads_inputs:
        out.add_argument("--resize", choices=RESIZE_MODES, default="crop", help="fit other sizes by centre crop, "
                         "pad or squash (default: %(default)s)")
        out.add_argument("--fps", type=int, help="frames per second of the dataset (default: the input's rate)")
        out.add_argument("--on-error", choices=ON_ERROR_CHOICES, default="fail", help="fail: stop at the first bad "
                         "input, nothing moved into place; skip: leave it out and list it in "
                         "meta/videoglue_skipped.json (default: %(default)s)")
    mode = out.add_mutually_exclusive_group()
    mode.add_argument("--resume", action="store_true", help="continue an interrupted run (or append to --root)")
    mode.add_argument("--overwrite", action="store_true", help="replace an existing dataset at --root")
    out.add_argument("--shard", type=_shard, metavar="I/N", help="write only the I-th (from 0) of N contiguous "
                     "slices of the sorted inputs; merge the shards with lerobot-edit-dataset, or use --executor")
    out.add_argument("--workers", type=int, metavar="N", help="processes reading inputs while the main one encodes "
                     f"and writes; 0 reads in the main process (default: CPU cores - 2, here {DEFAULT_WORKERS}; "
                     "with --executor local: 0, the shards run in parallel)")
    out.add_argument("--push-to-hub", metavar="REPO", help="upload the finished dataset to this Hub dataset repo")
    video = VideoEncoding()
    out.add_argument("--vcodec", choices=VCODECS, default=video.vcodec, help="video codec of the camera images "
                     "(default: %(default)s; LeRobot's own default is libsvtav1)")
    out.add_argument("--pix-fmt", default=video.pix_fmt, help="pixel format (default: %(default)s, full colour "
                     "resolution; yuv420p for browsers)")
    out.add_argument("--crf", type=int, default=video.crf, help="constant rate factor, lower is better and larger "
                     "(default: %(default)s)")
    run = parser.add_argument_group("many processes or machines (datatrove)")
    run.add_argument("--executor", choices=EXECUTORS, help="write --shards shards with datatrove's local or Slurm "
                     "executor, then merge them into --root")
    run.add_argument("--shards", type=int, default=1, help="number of shards for --executor (default: %(default)s)")
    run.add_argument("--logs-dir", help="datatrove's logs and completion marks (default: beside --root)")
    run.add_argument("--partition", help="Slurm partition (--executor slurm)")
    run.add_argument("--time", default="04:00:00", help="Slurm time limit per shard (default: %(default)s)")
    run.add_argument("--cpus-per-task", type=int, default=4, help="Slurm CPUs per shard (default: %(default)s)")
    run.add_argument("--mem-per-cpu-gb", type=int, default=2, help="Slurm memory per CPU (default: %(default)s)")


def output_options(args: argparse.Namespace) -> OutputOptions:
    """The `OutputOptions` of parsed arguments (see `add_output_arguments`).

    Raises:
        ConversionError: a bad --size (not H W or one positive number) or another invalid value.
    """
    workers = args.workers
    if workers is None:
        workers = 0 if args.executor == "local" else DEFAULT_WORKERS
    return OutputOptions(
        root=args.root, repo_id=args.repo_id, size=_frame_size(args.size),
        resize_mode=getattr(args, "resize", "crop"), fps=getattr(args, "fps", None),
        on_error=getattr(args, "on_error", "fail"), resume=args.resume, overwrite=args.overwrite, shard=args.shard,
        workers=workers, push_to_hub=args.push_to_hub,
        video=VideoEncoding(vcodec=args.vcodec, pix_fmt=args.pix_fmt, crf=args.crf))


def executor_options(args: argparse.Namespace) -> ExecutorOptions | None:
    """The executor settings of parsed arguments; None without --executor.

    Raises:
        ConversionError: --shards without --executor, or --shard with it (the executor makes the shards).
    """
    if args.executor is None:
        if args.shards != 1:
            raise ConversionError(f"--shards {args.shards} needs --executor local|slurm")
        return None
    if args.shard is not None:
        raise ConversionError("--executor makes the shards itself (--shards N): drop --shard")
    return ExecutorOptions(args.executor, args.shards, args.logs_dir, args.partition, args.time, args.cpus_per_task,
                           args.mem_per_cpu_gb)


def setup_console_output() -> None:
    """INFO logging, and silence what the encoders and `datasets` print for every episode (our tqdm bars stay)."""
    import av
    from datasets.utils.logging import disable_progress_bar

    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    logging.getLogger().setLevel(logging.INFO)  # also when an import already configured the root logger
    os.environ.setdefault("SVT_LOG", "1")  # the AV1 encoder prints its settings for every episode otherwise
    av.logging.set_libav_level(av.logging.ERROR)  # FFmpeg's per-file notes ("moving the moov atom ...")
    disable_progress_bar()  # LeRobot's per-episode `datasets` progress bars would break our own
    shorten_torchcodec_fallback_warning()


def run(name: str, work: Callable[[OutputOptions], RunSummary], args: argparse.Namespace) -> int:
    """Run a tool's `work` on the parsed output options, in this process or sharded by an executor.

    Prints the summary line and uploads the dataset with --push-to-hub; on bad input or options it logs one line and
    returns 1 (the destination is checked before anything is listed or probed).
    """
    setup_console_output()
    try:
        out = output_options(args)
        executor = executor_options(args)
        out.check_destination()
        with logging_redirect_tqdm():
            if executor is not None:
                print(run_sharded(name, work, out, executor).line(name))
                return 0
            summary = _work_until_terminated(work, out)
    except ConversionError as exc:
        log.error("%s", exc)
        return 1
    except KeyboardInterrupt:
        from dataset_tools.staging import stop_requested

        if not stop_requested():
            raise  # Ctrl-C: Python's own message and exit status
        log.error("stopped by SIGTERM; the complete episodes are kept: rerun with --resume to continue")
        return 128 + signal.SIGTERM
    print(summary.line(name))
    if out.push_to_hub is not None and summary.written:
        from dataset_tools.writer import push_to_hub

        push_to_hub(summary.root, out.push_to_hub)
    return 0


def _work_until_terminated(work: Callable[[OutputOptions], RunSummary], out: OutputOptions) -> RunSummary:
    """`work(out)` with SIGTERM (what `timeout`, `docker stop` and Slurm send) handled like Ctrl-C: the run stops
    before its next episode, the staged dataset is finalized and `--resume` continues it."""
    from dataset_tools.staging import clear_stop_request, request_stop  # LeRobot: not for --help

    clear_stop_request()
    previous = signal.signal(signal.SIGTERM, request_stop)
    try:
        return work(out)
    finally:
        signal.signal(signal.SIGTERM, previous)


def _shard(spec: str) -> tuple[int, int]:
    try:
        return parse_shard(spec)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from exc


def _frame_size(values: list[int] | None) -> tuple[int, int] | None:
    """--size as (height, width) pixels: one value means square, two mean H W."""
    if values is None:
        return None
    if len(values) not in (1, 2) or min(values) <= 0:
        raise ConversionError(f"--size {' '.join(map(str, values))}: give H W or one positive number of pixels")
    return (values[0], values[-1])
