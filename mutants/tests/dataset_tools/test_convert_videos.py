"""videoglue-convert-videos: captioned clips -> LeRobotDataset v3, exactly, all or nothing, resumable, shardable."""

import json
import shutil
from pathlib import Path

import pytest
from convert_fakes import frame_ids, frames, truncate, write_video
from convert_readback import read_back, same_episodes
from lerobot.datasets.dataset_tools import merge_datasets
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from dataset_tools import convert_videos as cli
from dataset_tools import writer
from dataset_tools.convert_videos import convert_videos
from dataset_tools.errors import ConversionError
from dataset_tools.options import OutputOptions

KEY = "observation.images.main"
# name -> (frames, seed, caption, (height, width)); one clip is wider and gets centre-cropped to 32 x 32.
CLIPS = {"a.mp4": (7, 0, 'pick up the "red" cup, then stop', (32, 32)), "b.webm": (9, 1, "push é left", (32, 32)),
         "sub/c10.avi": (5, 2, "open", (32, 48)), "sub/c9.mov": (6, 3, "close", (32, 32)),
         "e.gif": (4, 4, "wave", (32, 32))}
ORDER = ["a.mp4", "b.webm", "e.gif", "sub/c9.mov", "sub/c10.avi"]  # natural order of the relative paths


def make_clips(folder: Path, captions: dict[str, str] | None = None) -> tuple[Path, Path]:
    for name, (n, seed, _, size) in CLIPS.items():
        write_video(folder / name, frames(n, *size, seed=seed), fps=10)
    rows = captions if captions is not None else {name: clip[2] for name, clip in CLIPS.items()}
    manifest = folder.parent / f"{folder.name}.csv"
    manifest.write_text("path,caption\n" + "".join('{},"{}"\n'.format(p, c.replace('"', '""'))
                                                   for p, c in rows.items()), encoding="utf-8")
    return folder, manifest


@pytest.fixture(scope="module")
def clips(tmp_path_factory) -> tuple[Path, Path]:
    return make_clips(tmp_path_factory.mktemp("videos") / "clips")


@pytest.fixture(scope="module")
def converted(clips, tmp_path_factory):
    videos, manifest = clips
    root = tmp_path_factory.mktemp("out") / "clips"
    summary = convert_videos(videos, OutputOptions(root, "local/test"), captions=manifest)
    return root, summary, read_back(root)


def test_every_clip_becomes_one_episode_with_every_frame_and_its_exact_caption(converted):
    root, summary, (ds, episodes) = converted
    assert [e.source for e in episodes] == ORDER
    assert [e.task for e in episodes] == [CLIPS[name][2] for name in ORDER]
    assert [e.length for e in episodes] == [CLIPS[name][0] for name in ORDER]
    assert set(ds.meta.features) - {"timestamp", "frame_index", "episode_index", "index", "task_index"} == {KEY}
    assert ds.meta.fps == 10 and ds.meta.features[KEY]["shape"] == (32, 32, 3)
    for name, episode in zip(ORDER, episodes, strict=True):
        n, seed = CLIPS[name][:2]
        if not name.endswith(".gif"):  # GIF's palette merges test colours; its frame count is checked above
            assert frame_ids(episode.arrays[KEY], n, seed) == list(range(n)), name
    assert (summary.episodes, summary.frames, summary.skipped) == (5, 31, [])
    assert json.loads((root / "meta" / "videoglue_skipped.json").read_text()) == {"skipped": [], "filtered": []}


def test_resampling_max_frames_and_min_frames(clips, tmp_path):
    videos, manifest = clips
    summary = convert_videos(videos, OutputOptions(tmp_path / "out", fps=5, size=(16, 32), resize_mode="pad"),
                             captions=manifest, max_frames=4, min_frames=3)
    _, episodes = read_back(tmp_path / "out")
    # 10 fps -> 5 fps keeps every other frame; at most 4; e.gif (4 -> 2 frames) is filtered out, not an error
    assert [(e.source, e.length) for e in episodes] == [("a.mp4", 4), ("b.webm", 4), ("sub/c9.mov", 3),
                                                        ("sub/c10.avi", 3)]
    assert frame_ids(episodes[0].arrays[KEY][:, :, 10:22], 7) == [0, 2, 4, 6]  # inside the black side bands
    assert [s.source_id for s in summary.filtered] == ["e.gif"] and not summary.skipped


def test_a_truncated_video_fails_the_run_with_its_path_or_is_skipped_and_reported(tmp_path):
    videos, manifest = make_clips(tmp_path / "clips")
    truncate(videos / "b.webm", keep=0.4)
    root = tmp_path / "out"
    with pytest.raises(ConversionError, match="b.webm: .*truncated"):
        convert_videos(videos, OutputOptions(root, "local/test"), captions=manifest)
    assert not root.exists()
    summary = convert_videos(videos, OutputOptions(root, "local/test", on_error="skip", overwrite=True),
                             captions=manifest)
    report = json.loads((root / "meta" / "videoglue_skipped.json").read_text())
    assert [s["source_id"] for s in report["skipped"]] == ["b.webm"] and "truncated" in report["skipped"][0]["reason"]
    assert summary.episodes == 4 and LeRobotDataset("local/test", root=root).meta.total_episodes == 4
    assert "1 skipped" in summary.line("x")


def test_a_missing_caption_fails_before_anything_is_written(tmp_path):
    videos, manifest = make_clips(tmp_path / "clips", {n: c[2] for n, c in CLIPS.items() if n != "sub/c9.mov"})
    root = tmp_path / "out"
    with pytest.raises(ConversionError, match=r"sub/c9.mov: no caption for it in .*clips.csv"):
        convert_videos(videos, OutputOptions(root, "local/test"), captions=manifest)
    assert not root.exists() and not (tmp_path / ".out.partial").exists()
    summary = convert_videos(videos, OutputOptions(root, "local/test", on_error="skip"), captions=manifest)
    assert [s.source_id for s in summary.skipped] == ["sub/c9.mov"] and summary.episodes == 4


def test_an_interrupted_run_resumed_equals_an_uninterrupted_one(clips, converted, tmp_path, monkeypatch):
    videos, manifest = clips
    root = tmp_path / "out"
    real_frames, calls = writer.lerobot_frames, []

    def interrupted_in_the_third_episode(episode):
        calls.append(episode.source_id)
        for t, frame in enumerate(real_frames(episode)):
            if len(calls) == 3 and t == 2:
                raise KeyboardInterrupt
            yield frame

    monkeypatch.setattr(writer, "lerobot_frames", interrupted_in_the_third_episode)
    with pytest.raises(KeyboardInterrupt):
        convert_videos(videos, OutputOptions(root, "local/test"), captions=manifest)
    assert not root.exists() and (tmp_path / ".out.partial").exists()
    monkeypatch.setattr(writer, "lerobot_frames", real_frames)
    summary = convert_videos(videos, OutputOptions(root, "local/test", resume=True), captions=manifest)
    assert (summary.already_present, summary.episodes) == (2, 3)
    _, resumed = read_back(root)
    _, uninterrupted = converted[2]
    assert [e.source for e in resumed] == ORDER and same_episodes(resumed, uninterrupted)
    with pytest.raises(ConversionError, match="was written with other options"):
        convert_videos(videos, OutputOptions(root, "local/test", resume=True, size=(16, 32)), captions=manifest)


def test_two_shards_merged_with_lerobot_equal_one_unsharded_run(clips, converted, tmp_path):
    videos, manifest = clips
    shards = [tmp_path / f"shard{i}" for i in range(2)]
    for i, root in enumerate(shards):  # shard 0 decodes in two reader processes
        convert_videos(videos, OutputOptions(root, f"local/shard{i}", shard=(i, 2), workers=2 * (1 - i)),
                       captions=manifest)
    assert [len(LeRobotDataset(f"local/shard{i}", root=r).meta.episodes) for i, r in enumerate(shards)] == [2, 3]
    merge_datasets([LeRobotDataset(f"local/shard{i}", root=r) for i, r in enumerate(shards)],
                   output_repo_id="local/merged", output_dir=tmp_path / "merged")
    _, merged = read_back(tmp_path / "merged", "local/merged")
    _, unsharded = converted[2]
    assert same_episodes(merged, unsharded)


def test_datatrove_local_executor_with_two_shards_merges_to_an_unsharded_run(clips, converted, tmp_path, capsys):
    videos, manifest = clips
    root = tmp_path / "merged"
    assert cli.main(["--videos", str(videos), "--captions", str(manifest), "--root", str(root), "--repo-id",
                     "local/merged", "--executor", "local", "--shards", "2"]) == 0
    line = capsys.readouterr().out.strip().splitlines()[-1]
    assert line.startswith("videoglue-convert-videos: 5 episodes, 31 frames") and "[merged 2 shards]" in line
    _, merged = read_back(root, "local/merged")
    _, unsharded = converted[2]
    assert [e.source for e in merged] == ORDER and same_episodes(merged, unsharded)
    assert not (tmp_path / ".merged.shards").exists() and not (tmp_path / ".merged.partial").exists()


def test_a_failing_shard_stops_the_sharded_run_and_resume_finishes_it_after_the_fix(tmp_path, caplog):
    videos, manifest = make_clips(tmp_path / "clips")
    truncate(videos / "sub/c9.mov", keep=0.4)
    root = tmp_path / "merged"
    argv = ["--videos", str(videos), "--captions", str(manifest), "--root", str(root), "--executor", "local",
            "--shards", "2"]
    assert cli.main(argv) == 1
    assert "sub/c9.mov: " in caplog.text and not root.exists()
    (videos / "sub/c9.mov").unlink()
    manifest.write_text("".join(line + "\n" for line in manifest.read_text().splitlines() if "c9.mov" not in line))
    assert cli.main([*argv, "--resume"]) == 0
    _, merged = read_back(root)
    assert [e.source for e in merged] == [name for name in ORDER if name != "sub/c9.mov"]


def test_the_console_script_prints_the_summary_and_reports_bad_input(clips, tmp_path, capsys, caplog):
    videos, manifest = clips
    root = tmp_path / "out"
    assert cli.main(["--videos", str(videos), "--captions", str(manifest), "--root", str(root),
                     "--shard", "1/2", "--workers", "0", "--size", "16", "40"]) == 0
    line = capsys.readouterr().out.strip().splitlines()[-1]
    assert line.startswith("videoglue-convert-videos: 3 episodes, 15 frames, 0 skipped") and "frames/s" in line
    assert LeRobotDataset("local/out", root=root).meta.features[KEY]["shape"] == (16, 40, 3)
    shutil.rmtree(root)
    assert cli.main(["--videos", str(videos), "--root", str(root), "--workers", "0"]) == 1  # no sidecar captions
    assert cli.main(["--videos", str(videos), "--captions", str(manifest), "--root", str(root), "--size", "16"]) == 1
    assert "smaller than the 8 x 32 px" in caplog.text and not root.exists()
