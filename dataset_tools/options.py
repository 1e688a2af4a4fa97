"""What every dataset tool writes, as one options object: destination, size, rate, error policy, shard, workers.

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
