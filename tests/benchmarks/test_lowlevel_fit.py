"""benchmarks/lowlevel_fit.py: its in-memory batches are the ones LeRobot's dataset gives for the same delta
timestamps (frames, actions, both padding masks, the state and the instruction), each task's last demo is held
out, and a short run of both heads writes its curve."""

import json

import pytest
import torch
from small_demos import CAMERA, FPS, LENGTHS

from benchmarks import lowlevel_fit
from benchmarks.part_results import lowlevel_fit_section, lowlevel_variants_section


def test_in_memory_batches_equal_lerobots_for_the_same_delta_timestamps(small_demos_root):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    demos = lowlevel_fit.load_demos(small_demos_root)
    frames, actions = [0, 4, 8], [0, 1, 2]
    reference = LeRobotDataset("local/fit", root=small_demos_root, delta_timestamps={
        CAMERA: [o / FPS for o in frames], "action": [o / FPS for o in actions]})
    rows = torch.arange(len(reference))
    ours = lowlevel_fit.lerobot_batch(demos, rows, frames, actions)
    for row in rows.tolist():
        item = reference[row]
        assert torch.allclose(ours[CAMERA][row], item[CAMERA], atol=1 / 255 / 2)
        assert torch.equal(ours["action"][row], item["action"])
        assert torch.equal(ours[f"{CAMERA}_is_pad"][row], item[f"{CAMERA}_is_pad"])
        assert torch.equal(ours["action_is_pad"][row], item["action_is_pad"])
        assert torch.equal(ours["observation.state"][row], item["observation.state"])
        assert ours["task"][row] == item["task"]
    assert ours["action_is_pad"].any() and ours[f"{CAMERA}_is_pad"].any()


def test_in_memory_states_at_offsets_equal_lerobots(small_demos_root):
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    demos = lowlevel_fit.load_demos(small_demos_root)
    offsets = [0, 4, 8]
    reference = LeRobotDataset("local/fit", root=small_demos_root, delta_timestamps={
        "observation.state": [o / FPS for o in offsets]})
    rows = torch.arange(len(reference))
    ours = lowlevel_fit.lerobot_batch(demos, rows, [0], [0], state_offsets=offsets)
    assert ours["observation.state"].shape == (len(rows), 3, demos.states.shape[1])
    for row in rows.tolist():
        item = reference[row]
        assert torch.equal(ours["observation.state"][row], item["observation.state"])
        assert torch.equal(ours["observation.state_is_pad"][row], item["observation.state_is_pad"])
    assert ours["observation.state_is_pad"].any()


def test_each_tasks_last_demo_is_held_out(small_demos_root):
    demos = lowlevel_fit.load_demos(small_demos_root)
    train, held = lowlevel_fit.split(demos)
    assert sorted(demos.episode[held].unique().tolist()) == [2, 3]
    assert sorted(demos.episode[train].unique().tolist()) == [0, 1]
    assert len(train) + len(held) == sum(LENGTHS)


def test_a_short_run_writes_each_heads_curve(small_demos_root, tmp_path, one_thread):
    out = tmp_path / "fit.json"
    lowlevel_fit.main(["--steps", "2", "--eval-every", "1", "--batch-size", "4", "--demos", str(small_demos_root),
                       "--out", str(out), "--work", str(tmp_path / "models"), "--set", "lowlevel.desync_aug=false"])
    result = json.loads(out.read_text())
    assert result["commit"] and result["cpu_count"] > 0
    assert [run["head"] for run in result["runs"]] == ["diffusion", "regression"]
    for run in result["runs"]:
        assert [point["step"] for point in run["curve"]] == [1, 2]
        fit = run["curve"][-1]["fit"]
        assert set(fit) == {"train", "held_out"} and set(fit["train"]) == {"true", "current", "other", "mean"}
        assert all(len(errors) == 4 for errors in fit["held_out"].values())
        assert run["lowlevel"]["action_head"] == run["head"] and run["lowlevel"]["desync_aug"] is False
        assert (tmp_path / "models" / run["head"] / "model.safetensors").is_file()
    table = lowlevel_fit_section({**result, "commit": "abc"})
    assert [line.split(" | ")[:2] for line in table if line.startswith(("| diffusion", "| regr"))] == [
        ["| diffusion", "1"], ["| diffusion", "2"], ["| regression", "1"], ["| regression", "2"]]
    assert table[0] == "## VideoGlue's low level" and "`lowlevel_fit.json` (`benchmarks/lowlevel_fit.py`" in table[2]
    assert result["overrides"] == ["lowlevel.desync_aug=false"] and "with `lowlevel.desync_aug=false`;" in table[2]
    run = result["runs"][1]
    run["curve"] = [{**run["curve"][0], "step": step} for step in (2500, 5000, 7500)]
    rows = [line.split(" | ") for line in lowlevel_variants_section({"sync": result})
            if line.startswith("| `sync`")]  # every 5000 steps and the last
    assert [row[1:5:3] for row in rows] == [["diffusion", "2"], ["regression", "5000"], ["regression", "7500"]]
    assert rows[0][2] == f"`lowlevel.desync_aug=false`, demos `{small_demos_root}`" and rows[0][3] == result["commit"]
    on_suite = {"s": {**result, "demos": lowlevel_fit.SUITE_DEMOS}}
    suite = [line.split(" | ")[2] for line in lowlevel_variants_section(on_suite) if line.startswith("| `s`")]
    assert suite[0] == "`lowlevel.desync_aug=false`"
    later = lowlevel_fit_section({**result, "commit": "abc"}, "lowlevel_fit_longer.json", heading=False)
    assert later[0].startswith("`lowlevel_fit_longer.json` (`benchmarks/lowlevel_fit.py`, commit abc)")


def test_fit_counts_only_real_actions_and_the_mean_is_the_mean_of_real_actions(small_demos_root, monkeypatch):
    """A head that always samples 0: its error per dimension is the mean square of the real (not padded) normalised
    actions of each frame's chunk, for every goal; `mean` is their variance. Computed here frame by frame."""
    demos = lowlevel_fit.load_demos(small_demos_root)
    policy = lowlevel_fit.make_policy("regression", demos, seed=0)
    lowlevel = policy.lowlevel
    monkeypatch.setattr(lowlevel.head, "sample", lambda obs, goal, **_: torch.zeros(len(obs), 4, 4))
    rows = torch.arange(len(demos.episode))
    fit = lowlevel_fit.fit(policy, demos, rows, seed=0)
    real = torch.stack([lowlevel.normalize(demos.actions[t]) for row in rows.tolist()
                        for t in range(row, min(row + 4, int(demos.last[row]) + 1))])
    for goal in lowlevel_fit.GOALS:
        assert fit[goal] == pytest.approx(real.pow(2).mean(0).tolist(), abs=1e-5)
    assert fit["mean"] == pytest.approx(real.var(0, unbiased=False).tolist(), abs=1e-5)


def _train(demos, rows, steps: int, resume) -> tuple[dict, list]:
    """A fresh regression head (seed 0) trained `steps` steps on `rows`, evaluated every 2 steps by its loss only."""
    policy = lowlevel_fit.make_policy("regression", demos, seed=0)
    curve = lowlevel_fit.train_part(policy, demos, rows, steps, 2, 4, 0, lambda trained: {}, "regression",
                                    resume=resume)
    return policy.state_dict(), curve


def test_a_stopped_training_resumes_to_the_weights_and_curve_of_an_uninterrupted_one(small_demos_root, tmp_path,
                                                                                     one_thread):
    """Stopped after 2 of 6 steps, then run again to 4 and to 6 (the schedule, optimiser, EMA and both random
    generators come back): the weights (with the EMA's) and the losses equal one 6-step run's exactly."""
    demos = lowlevel_fit.load_demos(small_demos_root)
    rows = lowlevel_fit.split(demos)[0]
    whole, whole_curve = _train(demos, rows, 6, None)
    state = tmp_path / f"regression{lowlevel_fit.RESUME_SUFFIX}"
    _train(demos, rows, 2, state)
    _, to_four = _train(demos, rows, 4, state)
    resumed, curve = _train(demos, rows, 6, state)
    assert [p["step"] for p in to_four] == [2, 4] and [p["step"] for p in curve] == [2, 4, 6]
    assert [p["loss"] for p in curve] == [p["loss"] for p in whole_curve]
    assert all(p["commit"] == lowlevel_fit.RUN_COMMIT for p in curve)
    assert any(key.startswith("lowlevel.ema.") for key in whole)
    for key, value in whole.items():
        assert torch.equal(resumed[key], value), key
    again, again_curve = _train(demos, rows, 6, state)  # finished: nothing more to train, the same head back
    assert again_curve == curve and all(torch.equal(again[key], value) for key, value in whole.items())
    with pytest.raises(ValueError, match="already trained 6 steps, more than the 4 asked for"):
        _train(demos, rows, 4, state)
    with pytest.raises(ValueError, match=r"regression\.training\.pt: the training state of other settings"):
        lowlevel_fit.train_part(lowlevel_fit.make_policy("regression", demos, seed=0), demos, rows[1:], 6, 2, 4, 0,
                                lambda trained: {}, "regression", resume=state)
