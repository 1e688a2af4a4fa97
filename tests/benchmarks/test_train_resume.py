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
