"""Captions from CSV / JSON / JSONL manifests, sidecar files and Something-Something v2 labels, with problems."""

import json

import pytest

from dataset_tools.captions import list_clips
from dataset_tools.clips import Clip
from dataset_tools.errors import ConversionError
from dataset_tools.loading import Skipped


def touch_videos(folder, *names):
    for name in names:
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        (folder / name).write_bytes(b"")
    return folder


def captions_of(entries):
    return {e.source_id: e.caption for e in entries if isinstance(e, Clip)}


@pytest.mark.parametrize("kind", ["csv", "json", "json-list", "jsonl"])
def test_manifests_map_paths_or_ids_to_exact_captions(tmp_path, kind):
    videos = touch_videos(tmp_path / "clips", "a.mp4", "sub/b10.webm", "sub/b2.webm")
    rows = [("a.mp4", 'pick "the" cup, then place it'), ("sub/b10.webm", "push é"), ("b2", "pull")]
    manifest = tmp_path / f"captions.{kind.split('-')[0]}"
    if kind == "csv":
        lines = ["path,caption"] + ['{},"{}"'.format(p, c.replace('"', '""')) for p, c in rows]
        manifest.write_text("\n".join(lines) + "\n", encoding="utf-8")
    elif kind == "json":
        manifest.write_text(json.dumps(dict(rows)), encoding="utf-8")
    elif kind == "json-list":
        manifest.write_text(json.dumps([{"path": p, "caption": c} for p, c in rows]), encoding="utf-8")
    else:
        manifest.write_text("\n".join(json.dumps({"id": p, "caption": c}) for p, c in rows), encoding="utf-8")
    entries = list_clips(videos, manifest)
    assert [e.source_id for e in entries] == ["a.mp4", "sub/b2.webm", "sub/b10.webm"]  # natural order
    assert captions_of(entries) == {"a.mp4": 'pick "the" cup, then place it', "sub/b10.webm": "push é",
                                    "sub/b2.webm": "pull"}


def test_a_video_without_caption_and_a_caption_without_video_are_problems(tmp_path):
    videos = touch_videos(tmp_path / "clips", "a.mp4", "b.mp4")
    manifest = tmp_path / "captions.csv"
    manifest.write_text("path,caption\na.mp4,lift\nghost.mp4,fly\n")
    problems = {e.source_id: e.reason for e in list_clips(videos, manifest) if isinstance(e, Skipped)}
    assert "no caption" in problems["b.mp4"] and "captions.csv" in problems["b.mp4"]
    assert "no such video" in problems["ghost.mp4"]


def test_sidecar_text_files_caption_their_video(tmp_path):
    videos = touch_videos(tmp_path / "clips", "a.mp4", "b.gif", "c.avi")
    (videos / "a.txt").write_text("open the door\n")
    (videos / "b.txt").write_text("   \n")
    entries = {e.source_id: e for e in list_clips(videos)}
    assert entries["a.mp4"].caption == "open the door"
    assert entries["b.gif"].reason == "empty caption" and "c.txt is missing" in entries["c.avi"].reason


def ssv2_labels(folder):
    """An SSv2 labels folder as released: labels.json (template -> index as a string), train/validation lists with
    string ids, test.json with ids only."""
    folder.mkdir()
    (folder / "labels.json").write_text(json.dumps({"Pushing something from left to right": "93",
                                                    "Putting something on something": "112",
                                                    "Moving something up": "64"}))
    (folder / "train.json").write_text(json.dumps([
        {"id": "1", "label": "pushing a pen from left to right", "template": "Pushing [something] from left to right",
         "placeholders": ["a pen"]},
        {"id": "9", "label": "moving a box up", "template": "Moving [something] up", "placeholders": ["a box"]}]))
    (folder / "validation.json").write_text(json.dumps([
        {"id": "2", "label": "putting a cup on a box", "template": "Putting [something] on [something]",
         "placeholders": ["a cup", "a box"]}]))
    (folder / "test.json").write_text(json.dumps([{"id": "3"}]))
    return folder


def test_ssv2_labels_as_released_caption_by_label_or_template_and_list_test_clips_as_unlabelled(tmp_path):
    videos = touch_videos(tmp_path / "20bn-something-something-v2", "1.webm", "2.webm", "3.webm")
    labels = ssv2_labels(tmp_path / "labels")
    by_label = list_clips(videos, labels)
    assert captions_of(by_label) == {"1.webm": "pushing a pen from left to right", "2.webm": "putting a cup on a box"}
    problems = {e.source_id: e for e in by_label if isinstance(e, Skipped)}
    assert problems["3.webm"].filtered and "unlabelled" in problems["3.webm"].reason  # test.json: ids only
    absent = problems["labels (1 clips)"]  # 9.webm is listed but not here: a subset converts, counted once
    assert absent.filtered and "1 clips the labels list are not under" in absent.reason
    by_template = list_clips(videos, labels, caption_by="template", templates=["putting something on something"])
    assert captions_of(by_template) == {"2.webm": "Putting something on something"}
    assert captions_of(list_clips(videos, labels / "validation.json")) == {"2.webm": "putting a cup on a box"}


def test_ssv2_clips_in_subfolders_a_subset_and_unlabelled_files_are_each_accounted_for(tmp_path):
    videos = touch_videos(tmp_path / "clips", "part1/1.webm", "part2/2.webm", "extra.webm", "77.webm")
    labels = ssv2_labels(tmp_path / "labels")
    entries = {e.source_id: e for e in list_clips(videos, labels)}
    assert captions_of(list(entries.values())) == {"part1/1.webm": "pushing a pen from left to right",
                                                   "part2/2.webm": "putting a cup on a box"}  # found in subfolders
    for name in ("extra.webm", "77.webm"):  # present but no id of the labels: problems, never silently dropped
        assert not entries[name].filtered and "no id of any labels file" in entries[name].reason
    absent = entries["labels (2 clips)"]  # 9 (train) and 3 (test) are listed but absent: one filtered count
    assert absent.filtered and "2 clips the labels list are not under" in absent.reason
    assert len(entries) == 5
    by_template = {e.source_id: e for e in list_clips(videos, labels, templates=["moving something up"])}
    assert by_template["part1/1.webm"].filtered and "not chosen" in by_template["part1/1.webm"].reason


def test_ssv2_videos_that_match_no_id_are_refused_with_an_example_of_each(tmp_path):
    videos = touch_videos(tmp_path / "clips", "a.webm", "b.webm")
    with pytest.raises(ConversionError, match=r"none of its 2 videos \(e.g. a.webm\) is an id of .*labels \(4 ids, "
                                              r"e.g. '1'\); --videos must hold SSv2's <id>.webm clips"):
        list_clips(videos, ssv2_labels(tmp_path / "labels"))


def test_ssv2_template_index_alone_and_unknown_templates_are_errors(tmp_path):
    videos = touch_videos(tmp_path / "videos", "1.webm")
    labels = ssv2_labels(tmp_path / "labels")
    with pytest.raises(ConversionError, match="labels.json: only the template index"):
        list_clips(videos, labels / "labels.json")
    with pytest.raises(ConversionError, match="'putting something onto something' is not a template .*close ones: "
                                              r"\['putting something on something'"):
        list_clips(videos, labels, templates=["Putting something onto something"])
    (labels / "extra.json").write_text(json.dumps({"clips": 3}))
    with pytest.raises(ConversionError, match="extra.json: not a Something-Something v2 labels file; expected "
                                              "labels.json"):
        list_clips(videos, labels)


def test_unreadable_captions_stop_before_anything_is_converted(tmp_path):
    videos = touch_videos(tmp_path / "clips", "a.mp4")
    bad = tmp_path / "captions.csv"
    bad.write_text("file,text_wrong\na.mp4,x\n")
    with pytest.raises(ConversionError, match="captions.csv: row 1"):
        list_clips(videos, bad)
    with pytest.raises(ConversionError, match="no such captions"):
        list_clips(videos, tmp_path / "missing.json")
