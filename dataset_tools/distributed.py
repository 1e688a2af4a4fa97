"""Run one tool as N shards on datatrove's executors (local processes or Slurm jobs), then merge them into --root.

Shard I of N is the same run with `--shard I/N`, written to `<parent>/.<name>.shards/<I>/`; one more step merges the
shards in order 0..N-1 with LeRobot's `aggregate_datasets` into `--root` (all or nothing, like a single run), with
the source list and the skipped/filtered report of every shard, then removes the shard folders. Empty shards (more
shards than inputs) write nothing and are left out of the merge. datatrove records finished shards: `--resume`
reruns only the shards that did not finish (each resumes its own partial dataset); without it, shards of an
earlier run are removed first. With `local`, the shards run as parallel processes that read their inputs
themselves (`--workers 0` each); with `slurm`, one array job runs the shards and a dependent job merges them.
"""

import json
import logging
import shutil
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

from dataset_tools.errors import ConversionError
from dataset_tools.executors import ExecutorOptions, shards_dir
from dataset_tools.options import OutputOptions
from dataset_tools.summary import SKIPPED_FILE, ConversionSummary, RunSummary

log = logging.getLogger("dataset_tools")


def run_sharded(name: str, work: Callable[[OutputOptions], RunSummary], out: OutputOptions,
                executor: ExecutorOptions) -> ConversionSummary:
    """Run `work` (a tool's conversion, picklable) as `executor.shards` shards, then merge them into `out.root`.

    Returns the summary of the merged dataset (local), or a not-written summary saying what was submitted (Slurm).

    Raises:
        ConversionError: a shard failed, no shard wrote an episode, or --resume on a dataset already merged.
    """
    import dataset_tools.writer  # noqa: F401  (LeRobot, for the merge; imported before the clock starts)
    from dataset_tools.datatrove_steps import ConvertShard, MergeShards, merge_after_shards

    start = time.perf_counter()
    shards = shards_dir(out.root)
    if out.resume and out.root.exists():
        raise ConversionError(f"{out.root.resolve()} is already merged: --resume with --executor continues an "
                              f"interrupted sharded run; to add inputs, convert them to a new dataset")
    logs = Path(executor.logs_dir) if executor.logs_dir else shards / "logs"
    if not out.resume:
        for earlier in (shards, logs / "shards", logs / "merge"):
            if earlier.exists():
                log.info("removing %s of an earlier run (use --resume to continue it)", earlier)
                shutil.rmtree(earlier)
    if executor.kind == "local" and out.workers:
        log.info("--executor local: the %d shards are the parallel processes; each reads its inputs itself "
                 "(--workers 0)", executor.shards)
        out = replace(out, workers=0)
    merge = merge_after_shards(ConvertShard(name, work, out, executor.shards), MergeShards(name, out, executor.shards),
                               executor, logs)
    try:
        merge.run()  # local: runs the shards first; Slurm: submits the shard array and the merge job after it
    except ConversionError:
        raise
    except Exception as exc:  # datatrove re-raises a shard's failure from its worker pool
        raise ConversionError(f"{name}: a shard failed ({type(exc).__name__}: {exc}); see the logs in {logs}, fix "
                              f"the input and rerun with --resume to convert only the unfinished shards") from exc
    if executor.kind == "slurm":
        submitted = (f"submitted {executor.shards} shard jobs and a merge job to Slurm partition "
                     f"{executor.partition}; logs in {logs}")
        return ConversionSummary(out.root.resolve(), written=False, notes=[submitted])
    shutil.rmtree(shards, ignore_errors=True)  # the shard datasets are merged; their logs are no longer needed
    summary = summary_of(out.root)
    summary.seconds = time.perf_counter() - start
    summary.notes.append(f"merged {executor.shards} shards")
    return summary


def summary_of(root: Path) -> ConversionSummary:
    """The summary of a finished dataset at `root` from its metadata (episodes, frames, skipped and filtered)."""
    from dataset_tools.loading import Skipped

    root = Path(root).resolve()
    info = json.loads((root / "meta" / "info.json").read_text())
    report = root / SKIPPED_FILE
    problems = json.loads(report.read_text()) if report.exists() else {"skipped": [], "filtered": []}
    return ConversionSummary(root, episodes=info["total_episodes"], frames=info["total_frames"],
                             skipped=[Skipped(**s) for s in problems["skipped"]],
                             filtered=[Skipped(**s) for s in problems["filtered"]],
                             report=report if report.exists() else None)
