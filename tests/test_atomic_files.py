"""Files that are never half-written: the whole new file or the earlier one, and no temporary file left behind."""

import json
from pathlib import Path

import pytest

from lerobot_videoglue.atomic_files import replace_atomically, write_json_atomic, write_text_atomic


def test_a_write_lands_whole_in_a_new_folder_through_a_temporary_file_with_the_targets_extension(tmp_path):
    seen: list[Path] = []

    def write(tmp: Path) -> None:
        seen.append(tmp)
        assert not (tmp_path / "new" / "plot.png").exists()  # nothing at the target while writing
        tmp.write_bytes(b"png")

    assert replace_atomically(tmp_path / "new" / "plot.png", write) == tmp_path / "new" / "plot.png"
    assert seen[0].parent == tmp_path / "new" and seen[0].suffix == ".png" and seen[0].name.startswith(".")
    assert (tmp_path / "new" / "plot.png").read_bytes() == b"png"
    assert [p.name for p in (tmp_path / "new").iterdir()] == ["plot.png"]


def test_a_writer_that_fails_half_way_leaves_the_earlier_file_and_no_temporary_one(tmp_path):
    path = write_text_atomic(tmp_path / "report.md", "earlier")

    def fails(tmp: Path) -> None:
        tmp.write_text("half")
        raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        replace_atomically(path, fails)
    assert path.read_text() == "earlier" and [p.name for p in tmp_path.iterdir()] == ["report.md"]


def test_json_is_indented_by_default_and_on_one_line_when_asked(tmp_path):
    payload = {"step": 250, "cpu_s": [1.5, 2]}
    indented = write_json_atomic(tmp_path / "a.json", payload)
    one_line = write_json_atomic(tmp_path / "b.json", payload, indent=None)
    assert indented.read_text() == json.dumps(payload, indent=1) and one_line.read_text() == json.dumps(payload)
    assert json.loads(one_line.read_text()) == payload
