"""RESULTS.md's sweep tables: every run of a sweep folder beside its baseline, with what it changes, success per
task and the paired difference on shared episodes."""

import json

import pytest

from benchmarks.oracle_sweeps import differing_settings, sweep_section, sweep_sections


def oracle_run(successes: dict[str, list[bool]], colour: float | None, grasp_shift: float = 0.015) -> dict:
    episodes = [{"task": task, "camera": "corner", "seed": 1005 + i, "success": ok}
                for task, oks in successes.items() for i, ok in enumerate(oks)]
    return {"commit": "abc1234", "tasks": list(successes), "cameras": ["corner"], "seeds": [1005, 1006, 1007, 1008],
            "settings": {"flow": "true", "max_color_change": colour, "thresholds": {"grasp_shift_m": grasp_shift}},
            "episodes": episodes}


def test_each_run_is_paired_with_the_baseline_and_named_by_what_it_changes(tmp_path):
    folder = tmp_path / "avdc_oracle_colour_sweep"
    folder.mkdir()
    base = oracle_run({"assembly-v3": [True, False, False, False], "hammer-v3": [True, True, True, False]}, None)
    checked = oracle_run({"assembly-v3": [True, True, True, False], "hammer-v3": [True, True, True, True]}, 40.0)
    # plans as avdc_oracle.py records them: lost at a frame pair, never lost (None), or no tracking record at all
    checked["episodes"][0]["plans"] = [{"lost_at": 0}, {"lost_at": 2}, {"lost_at": None}, {"step": 40}]
    checked["episodes"][1]["plans"] = [{"lost_at": 0}]
    (folder / "colour_none.json").write_text(json.dumps(base))
    (folder / "colour_40.json").write_text(json.dumps(checked))
    lines = sweep_section(folder, "the colour check", "colour_none.json")
    rows = [line for line in lines if line.startswith("| `")]
    assert rows[0].startswith("| `colour_none.json` | abc1234 | none | 1 / 4 | 3 / 4 | 50.0% [")
    assert rows[0].endswith("| baseline | 0 / 0 |")
    # 8 shared episodes, 3 better and none worse: +37.5 points
    assert rows[1].startswith("| `colour_40.json` | abc1234 | max_color_change = 40.0 | 3 / 4 | 4 / 4 | 87.5% [")
    assert "| +37.5% [" in rows[1] and rows[1].endswith("(n = 8) | 2 / 5 |")
    assert ("| run | commit | changes | assembly | hammer | all | paired - baseline | plans lost at the first pair |"
            in lines)
    with pytest.raises(SystemExit, match="baseline colour_missing.json is missing"):
        sweep_section(folder, "the colour check", "colour_missing.json")
    assert sweep_sections(tmp_path)[0] == "## AVDC's pipeline on dev seeds: sweeps"
    assert sweep_sections(tmp_path / "nothing") == []


def test_settings_and_thresholds_that_differ_are_named_with_the_runs_value():
    base = oracle_run({"t": [True]}, None)
    assert differing_settings(base, base) == {}
    assert differing_settings(oracle_run({"t": [True]}, 40.0, grasp_shift=0.0), base) == {
        "grasp_shift_m": 0.0, "max_color_change": 40.0}


def test_a_run_that_changes_one_more_thing_is_also_paired_with_the_run_it_changes(tmp_path):
    folder = tmp_path / "sweep"
    folder.mkdir()
    base = oracle_run({"hammer-v3": [False, False, False, False]}, None)
    step = oracle_run({"hammer-v3": [True, True, False, False]}, None, grasp_shift=0.0)
    both = oracle_run({"hammer-v3": [True, False, False, False]}, 40.0, grasp_shift=0.0)
    for name, run in (("base.json", base), ("step.json", step), ("both.json", both)):
        (folder / name).write_text(json.dumps(run))
    lines = sweep_section(folder, "two things", "base.json", {"both.json": "step.json", "gone.json": "step.json"})
    pairs = [line for line in lines if line.startswith("- ")]
    # 4 shared episodes: one success lost, none gained: -25 points, its interval across zero
    assert len(pairs) == 1
    assert pairs[0].startswith("- `both.json` - `step.json` (max_color_change = 40.0): -25.0% [")
    assert pairs[0].endswith("(n = 4) (within noise)")
