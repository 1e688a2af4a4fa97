"""How a sharded run is set up: the executor's options, where the shards live, each shard's output options."""

import sys
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Literal, get_args

from dataset_tools.errors import ConversionError
from dataset_tools.options import OutputOptions

ExecutorKind = Literal["local", "slurm"]
EXECUTORS: tuple[str, ...] = get_args(ExecutorKind)


@dataclass(frozen=True)
class ExecutorOptions:
    """How to run the shards.

    Attributes:
        kind: "local" (processes on this machine) or "slurm" (an array job of `shards` jobs).
        shards: number of shards N.
        logs_dir: datatrove's logs and completion marks; None: `<parent>/.<name>.shards/logs`.
        partition, time, cpus_per_task, mem_per_cpu_gb: Slurm job settings (time as HH:MM:SS per shard).
    """

    kind: ExecutorKind
    shards: int
    logs_dir: str | None = None
    partition: str | None = None
    time: str = "04:00:00"
    cpus_per_task: int = 4
    mem_per_cpu_gb: int = 2

    def __post_init__(self) -> None:
        if self.kind not in EXECUTORS:
            raise ConversionError(f"--executor {self.kind!r}: choose from {EXECUTORS}")
        if self.shards < 1:
            raise ConversionError(f"--shards {self.shards}: give at least 1 shard")
        if self.kind == "slurm" and not self.partition:
            raise ConversionError("--executor slurm needs --partition (see `sinfo --format=%R`)")


def shards_dir(root: Path) -> Path:
    """The folder holding the shards (and by default datatrove's logs) of a sharded run into `root`."""
    root = Path(root).resolve()
    return root.parent / f".{root.name}.shards"


def shard_options(out: OutputOptions, rank: int, shards: int) -> OutputOptions:
    """The options of shard `rank` of `shards`: its own folder and id, no upload (the merged dataset is uploaded)."""
    return replace(out, root=shards_dir(out.root) / f"{rank:05d}", repo_id=f"{out.repo_id}-shard{rank:05d}",
                   shard=(rank, shards), overwrite=False, push_to_hub=None)


def python_environment() -> str | None:
    """The `activate` script of the running virtual environment, for Slurm jobs (None outside a venv)."""
    activate = Path(sys.prefix) / "bin" / "activate"
    return str(activate) if sys.prefix != sys.base_prefix and activate.is_file() else None
