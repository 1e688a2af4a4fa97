"""The three dataset tools share their flags and behave alike on ordinary mistakes: an existing --root, a bad --shard,
an empty shard; `videoglue-metaworld-demos --help` loads neither LeRobot nor Meta-World; LeRobot's torchcodec
fallback is one line."""

import argparse
import subprocess
import sys

import pytest
from convert_fakes import frames, write_video

from dataset_tools import convert_episodes, convert_videos, metaworld_demos
from dataset_tools.convert_videos import convert_videos as convert_videos_fn
from dataset_tools.errors import ConversionError
from dataset_tools.metaworld_demos import generate_demos
from dataset_tools.options import OutputOptions
from lerobot_videoglue.torchcodec_notice import SHORT_NOTICE

TOOLS = {"videoglue-convert-videos": convert_videos, "videoglue-convert-episodes": convert_episodes,
         "videoglue-metaworld-demos": metaworld_demos}
SHARED = {"--root", "--repo-id", "--size", "--resume", "--overwrite", "--shard", "--workers", "--push-to-hub",
          "--executor", "--shards", "--logs-dir", "--partition", "--time", "--cpus-per-task", "--mem-per-cpu-gb"}
READING = {"--resize", "--fps", "--on-error"}  # only the tools that read inputs


def flags(parser: argparse.ArgumentParser) -> dict[str, argparse.Action]:
    return {option: action for action in parser._actions for option in action.option_strings}


def test_the_three_tools_share_their_output_flags_and_every_flag_has_help():
    for name, tool in TOOLS.items():
        parser = tool.build_parser()
        options = flags(parser)
        assert SHARED <= set(options), name
        assert (READING <= set(options)) == (tool is not metaworld_demos), name
        assert options["--workers"].default is None and options["--push-to-hub"].metavar == "REPO", name
        undocumented = sorted(o for o, a in options.items() if o not in ("-h", "--help") and not (a.help or "").strip())
        assert undocumented == [], name


def test_an_existing_root_is_refused_in_one_line_before_the_input_is_looked_at(tmp_path, caplog):
    root = tmp_path / "existing"
    root.mkdir()
    missing = str(tmp_path / "no_such_input")
    runs = {convert_videos: ["--videos", missing], convert_episodes: ["--layout", "avdc", "--input", missing],
            metaworld_demos: ["--tasks", "reach-v3", "--episodes", "1"]}
    for tool, argv in runs.items():
        caplog.clear()
        assert tool.main([*argv, "--root", str(root)]) == 1
        errors = [r.getMessage() for r in caplog.records if r.levelname == "ERROR"]
        assert errors == [f"{root} already exists: pass --overwrite to replace it or --resume to append to it"]


def test_a_shard_index_out_of_range_says_where_it_must_be(capsys):
    with pytest.raises(SystemExit):
        convert_videos.main(["--videos", "v", "--root", "r", "--shard", "4/4"])
    assert "--shard 4/4: I must be in [0, 4)" in capsys.readouterr().err


def test_an_empty_shard_writes_nothing_and_says_so(tmp_path):
    write_video(tmp_path / "clips" / "a.mp4", frames(3, 16, 32))
    (tmp_path / "clips" / "a.txt").write_text("wave")
    summary = convert_videos_fn(tmp_path / "clips", OutputOptions(tmp_path / "out", shard=(0, 2)))
    assert summary.line("x") == "x: nothing written [shard 0/2 has no inputs (1 inputs in all)]"
    report = generate_demos(["reach-v3"], 1, OutputOptions(tmp_path / "demos", shard=(0, 2)))
    assert report.line("x") == "x: nothing written [shard 0/2 has no inputs (1 inputs in all)]"
    assert not (tmp_path / "out").exists() and not (tmp_path / "demos").exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["clips"]


def test_demos_help_loads_neither_lerobot_nor_metaworld():
    code = ("import sys\nfrom dataset_tools.metaworld_demos import main\ntry:\n    main(['--help'])\n"
            "except SystemExit:\n    pass\n"
            "print(sorted({m.split('.')[0] for m in sys.modules} & {'lerobot', 'metaworld', 'mujoco', 'torch'}))")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "--push-to-hub REPO" in run.stdout and run.stdout.strip().splitlines()[-1] == "[]"


def test_lerobots_torchcodec_fallback_warning_is_one_line_once_the_plugin_is_imported(caplog):
    from lerobot.utils.import_utils import get_safe_default_video_backend

    import lerobot_policy_videoglue  # noqa: F401

    backend = get_safe_default_video_backend()
    warnings = [r.getMessage() for r in caplog.records if r.name == "lerobot.utils.import_utils"]
    if backend == "torchcodec":  # FFmpeg's libraries are installed here: nothing to shorten
        assert warnings == []
    else:
        assert warnings == [SHORT_NOTICE]


def test_the_slurm_executor_runs_n_shard_jobs_then_one_merge_job_that_depends_on_them(tmp_path):
    from datatrove.executor.slurm import SlurmPipelineExecutor

    from dataset_tools.datatrove_steps import ConvertShard, MergeShards, merge_after_shards
    from dataset_tools.executors import ExecutorOptions

    with pytest.raises(ConversionError, match="--executor slurm needs --partition"):
        ExecutorOptions("slurm", 8)
    out = OutputOptions(tmp_path / "data")
    options = ExecutorOptions("slurm", 8, partition="cpu", time="01:00:00", cpus_per_task=6)
    merge = merge_after_shards(ConvertShard("tool", print, out, 8), MergeShards("tool", out, 8), options,
                               tmp_path / "logs")
    shards = merge.depends
    assert isinstance(merge, SlurmPipelineExecutor) and isinstance(shards, SlurmPipelineExecutor)
    assert (shards.world_size, merge.world_size) == (8, 1)
    assert (shards.partition, shards.time, shards.cpus_per_task) == ("cpu", "01:00:00", 6)
    assert isinstance(shards.pipeline[0], ConvertShard) and isinstance(merge.pipeline[0], MergeShards)
