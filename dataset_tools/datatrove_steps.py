"""datatrove pipeline steps of a sharded run (see `distributed`): convert shard `rank`, then merge the shards."""

import json
import logging
import os
import shutil
import signal
from collections.abc import Callable
from pathlib import Path

import multiprocess
from datatrove.executor import LocalPipelineExecutor
from datatrove.executor.base import PipelineExecutor
from datatrove.executor.slurm import SlurmPipelineExecutor
from datatrove.pipeline.base import PipelineStep

from dataset_tools.errors import ConversionError
from dataset_tools.executors import ExecutorOptions, python_environment, shard_options, shards_dir
from dataset_tools.options import OutputOptions
from dataset_tools.summary import SKIPPED_FILE, RunSummary

log = logging.getLogger("dataset_tools")


class ConvertShard(PipelineStep):
    """Runs the tool's `work` with `--shard rank/world_size` into that shard's folder."""

    name = "convert shard"
    type = "videoglue"

    def __init__(self, tool: str, work: Callable[[OutputOptions], RunSummary], out: OutputOptions, shards: int) -> None:
        super().__init__()
        self.tool, self.work, self.out, self.shards = tool, work, out, shards

    def run(self, data: object = None, rank: int = 0, world_size: int = 1) -> None:
        if world_size != self.shards:
            raise ConversionError(f"the executor runs {world_size} tasks, the shards were planned for {self.shards}")
        from dataset_tools.staging import clear_stop_request, request_stop, stop_requested

        # When one shard fails, datatrove's local pool terminates the others (SIGTERM): they stop before their next
        # episode, as after an interrupt, so each partial dataset is finalized and --resume can continue it.
        clear_stop_request()
        previous = signal.signal(signal.SIGTERM, request_stop)
        try:
            summary = self.work(shard_options(self.out, rank, world_size))
        finally:
            signal.signal(signal.SIGTERM, previous)
            if stop_requested():
                # Then end as the SIGTERM asked: a worker that went back to the pool's task queue would wait forever
                # on a queue lock held by a sibling the pool has already terminated (the pool then waits on it).
                signal.signal(signal.SIGTERM, signal.SIG_DFL)
                os.kill(os.getpid(), signal.SIGTERM)
        log.info("%s", summary.line(f"{self.tool} shard {rank}/{world_size}"))


class MergeShards(PipelineStep):
    """Merges the shards that wrote a dataset, in order, into `out.root` (see `merge_shards`)."""

    name = "merge shards"
    type = "videoglue"

    def __init__(self, tool: str, out: OutputOptions, shards: int) -> None:
        super().__init__()
        self.tool, self.out, self.shards = tool, out, shards

    def run(self, data: object = None, rank: int = 0, world_size: int = 1) -> None:
        merge_shards(self.out, self.shards)


def merge_shards(out: OutputOptions, count: int) -> None:
    """Merge shards 0..count-1 of `out.root` (those that wrote a dataset) into `out.root`, then delete them.

    The merged dataset is built beside `out.root` and moved into place when complete; its source list and its
    skipped/filtered report are those of the shards, in order. With `out.push_to_hub`, it is then uploaded.

    Raises:
        ConversionError: no shard wrote a dataset.
    """
    from lerobot.datasets.aggregate import aggregate_datasets

    from dataset_tools.staging import SOURCES_FILE, move_into_place, read_sources, staging_path
    from dataset_tools.writer import push_to_hub
    from lerobot_videoglue.atomic_files import write_json_atomic

    shards = [shard_options(out, rank, count) for rank in range(count)]
    written = [shard for shard in shards if (shard.root / "meta" / "info.json").is_file()]
    if not written:
        raise ConversionError(f"none of the {count} shards in {shards_dir(out.root)} wrote a dataset")
    staging = staging_path(out.root)
    if staging.exists():
        shutil.rmtree(staging)
    aggregate_datasets([shard.repo_id for shard in written], out.repo_id, roots=[shard.root for shard in written],
                       aggr_root=staging, concatenate_videos=False, concatenate_data=False)  # as each shard has it
    write_json_atomic(staging / SOURCES_FILE, {"episodes": [s for shard in written for s in read_sources(shard.root)]})
    reports = [_report(shard.root) for shard in written]
    write_json_atomic(staging / SKIPPED_FILE, {kind: [entry for report in reports for entry in report[kind]]
                                               for kind in ("skipped", "filtered")})
    move_into_place(staging, out.root.resolve())
    for shard in written:
        shutil.rmtree(shard.root)
    log.info("merged %d shards (%d empty) into %s", len(written), count - len(written), out.root)
    if out.push_to_hub is not None:
        push_to_hub(out.root, out.push_to_hub)


def merge_after_shards(convert: ConvertShard, merge: MergeShards, options: ExecutorOptions,
                       logs: Path) -> PipelineExecutor:
    """The datatrove executor of the merge, depending on the executor of the shards (running it runs both)."""
    if options.kind == "local":
        # Shard processes fork from a server process that imported LeRobot once (forking this process, which runs
        # threads, can deadlock the children; spawning them would import LeRobot in each). datatrove also starts a
        # multiprocess Manager with the default context, so that default is the forkserver too (a forked Manager of
        # a process with threads hung in the test suite).
        multiprocess.get_context("forkserver").set_forkserver_preload(["dataset_tools.writer"])
        multiprocess.set_start_method("forkserver", force=True)
        workers = min(options.shards, os.cpu_count() or 1)
        shards = LocalPipelineExecutor([convert], tasks=options.shards, workers=workers,
                                       logging_dir=str(logs / "shards"), start_method="forkserver")
        return LocalPipelineExecutor([merge], tasks=1, logging_dir=str(logs / "merge"), depends=shards)
    common = {"partition": options.partition, "time": options.time, "cpus_per_task": options.cpus_per_task,
              "mem_per_cpu_gb": options.mem_per_cpu_gb, "venv_path": python_environment()}
    shards = SlurmPipelineExecutor([convert], tasks=options.shards, logging_dir=str(logs / "shards"),
                                   job_name=f"{convert.tool}-shards", **common)
    return SlurmPipelineExecutor([merge], tasks=1, logging_dir=str(logs / "merge"), job_name=f"{convert.tool}-merge",
                                 depends=shards, **common)


def _report(root: Path) -> dict[str, list[dict]]:
    path = root / SKIPPED_FILE
    return json.loads(path.read_text()) if path.is_file() else {"skipped": [], "filtered": []}
