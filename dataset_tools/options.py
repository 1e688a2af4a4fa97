"""What every dataset tool writes, as one options object: destination, size, rate, error policy, shard, workers,
video encoding.

`OutputOptions` is shared by `videoglue-metaworld-demos`, `videoglue-convert-videos` and `videoglue-convert-episodes`
(the console scripts build it with `cli.add_output_arguments`), and by the functions behind them. Cheap to import:
no LeRobot, so `--help` and reader processes stay fast.
"""

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Literal, get_args

from dataset_tools.errors import ConversionError
from dataset_tools.frames import RESIZE_MODES, ResizeMode

OnError = Literal["fail", "skip"]
ON_ERROR_CHOICES: tuple[str, ...] = get_args(OnError)
# Reader (or renderer) processes besides the main one, which encodes with its own encoder threads: one core each for
# those two, the rest for workers. Measured on 2 cores: demos with 1 worker are 0.7-0.9x as fast as with none.
DEFAULT_WORKERS = max(0, (os.cpu_count() or 1) - 2)


VCODECS: tuple[str, ...] = ("h264", "hevc", "libsvtav1", "libaom-av1")  # LeRobot 0.6.1's software encoders


@dataclass(frozen=True)
class VideoEncoding:
    """How camera images are encoded into the dataset's videos (the fields of LeRobot's `RGBEncoderConfig`).

    The default, H.264 with full-resolution colour (4:4:4) at CRF 10, keeps small frames faithful: on 64 x 64
    Meta-World frames LeRobot's own default (AV1, 4:2:0, CRF 30) loses detail to colour subsampling, and more bits
    at 4:2:0 do not win it back (`benchmarks/bench_convert.py --part quality` measures PSNR, bytes and speed of each
    setting into `benchmarks/results/bench_convert_quality.json`; docs/datasets.md quotes it). Browsers (the Hub's
    dataset viewer) seldom play 4:4:4 video: `--vcodec libsvtav1 --pix-fmt yuv420p --crf 30` writes LeRobot's
    default instead.

    Attributes:
        vcodec: one of `VCODECS`.
        pix_fmt: pixel format, e.g. "yuv444p" or "yuv420p" (the codec must support it).
        crf: constant rate factor, lower is better and larger (h264/hevc 0-51, AV1 0-63); h264 at 0 with 4:4:4 is
            lossless (frames come back within 2 levels of the source, from the RGB <-> YUV rounding).
    """

    vcodec: str = "h264"
    pix_fmt: str = "yuv444p"
    crf: int = 10

    def __post_init__(self) -> None:
        if self.vcodec not in VCODECS:
            raise ConversionError(f"--vcodec {self.vcodec!r}: choose from {VCODECS}")
        if not 0 <= self.crf <= 63:
            raise ConversionError(f"--crf {self.crf}: must be in [0, 63] (lower is better and larger)")


@dataclass(frozen=True)
class OutputOptions:
    """The dataset a tool writes and how.

    Attributes:
        root: destination folder; it must not exist unless `resume` or `overwrite`.
        repo_id: dataset id stored in the metadata; None: "local/<root folder name>".
        size: (height, width) pixels of every camera; None: each tool's default (converters: the first input's
            size; demos: 128 x 128).
        resize_mode: how images of another size are fitted: "crop", "pad" or "squash" (converters).
        fps: frames per second; None: the input's own rate (converters; the demos are always at Meta-World's rate).
        on_error: "fail" (stop at the first bad input, nothing moved into place) or "skip" (leave it out and list it
            in `meta/videoglue_skipped.json`).
        resume: continue an interrupted run, or append to the dataset at `root`, without duplicating episodes.
        overwrite: replace an existing dataset at `root` once the new one is complete.
        shard: (I, N): write only the I-th (from 0) of N contiguous slices of the sorted inputs.
        workers: reader (demos: renderer) processes besides the main one, which encodes and writes.
        push_to_hub: Hub dataset repo id to upload the finished dataset to (None: no upload).
        video: how camera images are encoded (`VideoEncoding`).
    """

    root: Path
    repo_id: str | None = None
    size: tuple[int, int] | None = None
    resize_mode: ResizeMode = "crop"
    fps: int | None = None
    on_error: OnError = "fail"
    resume: bool = False
    overwrite: bool = False
    shard: tuple[int, int] | None = None
    workers: int = 0
    push_to_hub: str | None = None
    video: VideoEncoding = VideoEncoding()

    def __post_init__(self) -> None:
        object.__setattr__(self, "root", Path(self.root))
        if self.repo_id is None:
            object.__setattr__(self, "repo_id", f"local/{self.root.name}")
        if self.resume and self.overwrite:
            raise ConversionError("choose one of --overwrite (replace the dataset) and --resume (continue or append)")
        if self.size is not None and (len(self.size) != 2 or min(self.size) <= 0):
            raise ConversionError(f"--size {self.size}: give H W or one positive number of pixels")
        if self.resize_mode not in RESIZE_MODES:
            raise ConversionError(f"--resize {self.resize_mode!r}: choose from {RESIZE_MODES}")
        if self.fps is not None and self.fps <= 0:
            raise ConversionError(f"--fps {self.fps}: must be a positive number of frames per second")
        if self.on_error not in ON_ERROR_CHOICES:
            raise ConversionError(f"--on-error {self.on_error!r}: choose from {ON_ERROR_CHOICES}")
        if self.workers < 0:
            raise ConversionError(f"--workers {self.workers}: must be 0 (read in the main process) or more")
        if self.shard is not None and not 0 <= self.shard[0] < self.shard[1]:
            raise ConversionError(f"--shard {self.shard[0]}/{self.shard[1]}: I must be in [0, {self.shard[1]})")

    def check_destination(self) -> None:
        """Refuse an existing `root` (unless resuming or overwriting) before any input is listed or probed.

        Raises:
            ConversionError: one line naming the folder and the two flags that accept it.
        """
        if self.root.exists() and not (self.resume or self.overwrite):
            raise ConversionError(f"{self.root.resolve()} already exists: pass --overwrite to replace it or --resume "
                                  f"to append to it")
