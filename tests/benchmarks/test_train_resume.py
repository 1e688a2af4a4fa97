"""A budgeted lerobot-train run that a sitting's end stops resumes from its last checkpoint with what is left of its
budget (`benchmarks.videoglue_runs.train`); a record that does not match the checkpoint starts afresh."""

import json
from pathlib import Path

import pytest

from benchmarks import videoglue_runs
from benchmarks.videoglue_runs import Demos, train

DEMOS = Demos(Path("/nowhere"), "local/none", ("reach-v3",), 1, 32)


def fake_checkpoint(out: Path, step: int) -> None:
    """A checkpoint folder as lerobot-train leaves it (the files `train` reads), `last` pointing at it."""
    folder = out / "checkpoints" / f"{step:06d}"
    (folder / "pretrained_model").mkdir(parents=True)
    (folder / "training_state").mkdir()
    (folder / "training_state" / "training_step.json").write_text(json.dumps({"step": step}))
    for name in ("train_config.json", "model.safetensors"):
        (folder / "pretrained_model" / name).write_text("{}")
    last = out / "checkpoints" / "last"
    last.unlink(missing_ok=True)
    last.symlink_to(folder.name)


class SittingEnds(Exception):
    pass


def output_dir(cmd: list[str], out: Path) -> Path:
    given = [a.split("=", 1)[1] for a in cmd if a.startswith("--output_dir=")]
    return Path(given[0]) if given else out


def test_a_stopped_budgeted_run_resumes_from_its_last_checkpoint_with_the_budget_left(tmp_path, monkeypatch):
    out, calls = tmp_path / "train", []

    def first_sitting(cmd, log, timeout_s=None, cpu_budget_s=None, on_poll=None):
        calls.append((cmd, cpu_budget_s))
        fake_checkpoint(output_dir(cmd, out), 250)
        on_poll(100.0)
        on_poll(130.0)  # a later look at the same checkpoint records nothing new: its seconds are past it
        assert json.loads(out.with_name("train.progress.json").read_text())["cpu_s"] == 100.0
        fake_checkpoint(out, 500)
        on_poll(210.0)
        raise SittingEnds  # killed before the budget ran out: no timing file

    monkeypatch.setattr(videoglue_runs, "run", first_sitting)
    with pytest.raises(SittingEnds):
        train(DEMOS, out, ["--policy.type=act"], 10_000, 16, 0, max_cpu_seconds=2400, save_freq=250)
    assert calls[0][1] == 2400 and "--policy.type=act" in calls[0][0]
    recorded = json.loads(out.with_name("train.progress.json").read_text())
    assert recorded["step"] == 500 and recorded["cpu_s"] == 210.0

    def second_sitting(cmd, log, timeout_s=None, cpu_budget_s=None, on_poll=None):
        calls.append((cmd, cpu_budget_s))
        fake_checkpoint(out, 750)
        on_poll(50.0)
        return True  # the budget ran out

    monkeypatch.setattr(videoglue_runs, "run", second_sitting)
    trained = train(DEMOS, out, ["--policy.type=act"], 10_000, 16, 0, max_cpu_seconds=2400, save_freq=250)
    cmd, left = calls[1]
    assert cmd[1:] == [f"--config_path={out / 'checkpoints' / 'last' / 'pretrained_model' / 'train_config.json'}",
                       "--resume=true"]
    assert left == pytest.approx(2400 - 210) and trained.steps == 750 and not trained.reused
    assert trained.wall_s >= recorded["wall_s"]
    assert json.loads(out.with_name("train.progress.json").read_text())["cpu_s"] == pytest.approx(260.0)
    assert (out / "checkpoints" / "000250").exists()  # resumed in place, nothing removed
    assert train(DEMOS, out, ["--policy.type=act"], 10_000, 16, 0, max_cpu_seconds=2400).reused


def test_a_record_of_another_checkpoint_or_an_unbudgeted_run_starts_afresh(tmp_path, monkeypatch):
    out, calls = tmp_path / "train", []
    fake_checkpoint(out, 500)
    out.with_name("train.progress.json").write_text(json.dumps({"step": 250, "cpu_s": 99.0, "wall_s": 99.0}))

    def fresh(cmd, log, timeout_s=None, cpu_budget_s=None, on_poll=None):
        calls.append((cmd, cpu_budget_s))
        assert not (out / "checkpoints" / "000500").exists()  # the stale run was removed first
        fake_checkpoint(out, 250)
        return True

    monkeypatch.setattr(videoglue_runs, "run", fresh)
    train(DEMOS, out, ["--policy.type=act"], 10_000, 16, 0, max_cpu_seconds=2400, save_freq=250)
    assert calls[0][1] == 2400 and "--resume=true" not in calls[0][0]
    assert not out.with_name("train.progress.json").exists()  # the stale record went with its run
    out.with_name("train.time.json").unlink()  # unfinished, but without a budget nothing resumes
    monkeypatch.setattr(videoglue_runs, "run_script", lambda script, args, log, in_process: fake_checkpoint(out, 2))
    assert train(DEMOS, out, ["--policy.type=act"], 2, 16, 0).steps == 2
    assert not (out / "checkpoints" / "000250").exists()


def test_a_run_stopped_at_a_step_gives_that_checkpoint_with_the_seconds_recorded_there(tmp_path, monkeypatch):
    out, polls = tmp_path / "train", []

    def sitting(cmd, log, timeout_s=None, cpu_budget_s=None, on_poll=None):
        for step, cpu_s in ((250, 100.0), (500, 200.0)):
            fake_checkpoint(output_dir(cmd, out), step)
            polls.append(on_poll(cpu_s))
        fake_checkpoint(out, 750)  # written before the stop took effect
        return True

    monkeypatch.setattr(videoglue_runs, "run", sitting)
    trained = train(DEMOS, out, ["--policy.type=act"], 10_000, 16, 0, max_cpu_seconds=2400, save_freq=250,
                    stop_at_step=500)
    assert polls == [False, True]  # the stop is asked for at step 500, not before
    recorded = json.loads(out.with_name("train.progress.json").read_text())
    at_500 = videoglue_runs.seconds_at(out.with_name("train.progress.json"), 500)
    assert recorded["step"] == 500 and [r["step"] for r in recorded["history"]] == [250] and at_500["cpu_s"] == 200.0
    assert trained.steps == 500 and trained.model == (out / "checkpoints" / "000500" / "pretrained_model").resolve()
    assert trained.wall_s == at_500["wall_s"] and not trained.reused
    again = train(DEMOS, out, ["--policy.type=act"], 10_000, 16, 0, max_cpu_seconds=2400, save_freq=250,
                  stop_at_step=500)
    assert again.reused and again.steps == 500
    assert videoglue_runs.seconds_at(out.with_name("train.progress.json"), 750) is None


def test_a_run_that_went_past_its_stop_in_an_earlier_sitting_gives_the_stops_checkpoint_without_training(
        tmp_path, monkeypatch):
    out = tmp_path / "train"
    for step in (250, 500, 750):
        fake_checkpoint(out, step)
    out.with_name("train.progress.json").write_text(json.dumps(
        {"step": 750, "cpu_s": 300.0, "wall_s": 330.0,
         "history": [{"step": 250, "cpu_s": 100.0, "wall_s": 110.0}, {"step": 500, "cpu_s": 200.0, "wall_s": 220.0}]}))
    monkeypatch.setattr(videoglue_runs, "run", lambda *a, **k: pytest.fail("trained again"))
    trained = train(DEMOS, out, ["--policy.type=act"], 10_000, 16, 0, max_cpu_seconds=2400, save_freq=250,
                    stop_at_step=500)
    assert (trained.steps, trained.wall_s) == (500, 220.0)
    for bad in ({"stop_at_step": 400, "save_freq": 250, "max_cpu_seconds": 1.0},
                {"stop_at_step": 500, "save_freq": 250}):
        with pytest.raises(ValueError, match="stop_at_step"):
            train(DEMOS, out, ["--policy.type=act"], 10_000, 16, 0, **bad)
