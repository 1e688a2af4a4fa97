"""`lerobot-train --resume=true` continues a VideoGlue run where it stopped: 2 steps then a resume to 4 give the
step counter, both EMAs' counters, Adam's per-parameter step and the scheduler's position of an uninterrupted 4-step
run, and the weights and their EMA copies keep training from the saved ones."""

import json
import sys
from pathlib import Path

import pytest
import torch
from safetensors.torch import load_file
from videoglue_fixtures import REPO

import lerobot_policy_videoglue  # noqa: F401


def _train(monkeypatch: pytest.MonkeyPatch, args: list[str]) -> None:
    from lerobot.scripts import lerobot_train

    monkeypatch.setattr(sys, "argv", ["lerobot-train", *args])
    lerobot_train.main()


def _state(run: Path) -> tuple[int, dict[str, torch.Tensor], dict, dict]:
    last = run / "checkpoints" / "last"
    step = json.loads((last / "training_state" / "training_step.json").read_text())["step"]
    weights = load_file(last / "pretrained_model" / "model.safetensors")
    optimizer = load_file(last / "training_state" / "optimizer_state.safetensors")
    scheduler = json.loads((last / "training_state" / "scheduler_state.json").read_text())
    return step, weights, optimizer, scheduler


def test_two_steps_and_a_resume_to_four_equal_four_steps(toy_dataset, tmp_path, monkeypatch):
    repo_id, root = toy_dataset
    common = [f"--config_path={REPO / 'configs/policy/videoglue_susie_tiny.json'}", f"--dataset.repo_id={repo_id}",
              f"--dataset.root={root}", "--policy.text_encoder=hashed", "--num_workers=0", "--batch_size=4",
              "--save_freq=2", "--seed=7"]
    _train(monkeypatch, [*common, f"--output_dir={tmp_path / 'straight'}", "--steps=4"])
    _train(monkeypatch, [*common, f"--output_dir={tmp_path / 'resumed'}", "--steps=2"])
    config = tmp_path / "resumed" / "checkpoints" / "last" / "pretrained_model" / "train_config.json"
    _train(monkeypatch, [f"--config_path={config}", "--resume=true", "--steps=4"])
    straight, resumed = _state(tmp_path / "straight"), _state(tmp_path / "resumed")
    assert straight[0] == resumed[0] == 4
    assert straight[1].keys() == resumed[1].keys() and straight[2].keys() == resumed[2].keys()
    counters = [k for k in resumed[1] if k.endswith((".step", ".num_updates"))]
    assert len(counters) == 4  # the generator's and the low level's EMA (the classifier keeps none)
    for counter in counters:
        assert int(straight[1][counter]) == int(resumed[1][counter]) == 4, counter  # restored, then stepped twice
    adam_steps = [k for k in resumed[2] if k.endswith("/step")]
    assert adam_steps and all(float(resumed[2][k]) == float(straight[2][k]) == 4 for k in adam_steps)
    assert straight[3]["last_epoch"] == resumed[3]["last_epoch"] == 4
    halfway = load_file(tmp_path / "resumed" / "checkpoints" / "000002" / "pretrained_model" / "model.safetensors")
    moved = [k for k in halfway if halfway[k].is_floating_point() and not torch.equal(halfway[k], resumed[1][k])]
    assert any(".ema." in k for k in moved) and any(".ema." not in k for k in moved)  # both kept training
