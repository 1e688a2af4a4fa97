"""`avdc` through LeRobot's own scripts: lerobot-train on an actionless dataset (with the Hub push mocked), the
Flow variant, a resumed run against an uninterrupted one, then lerobot-eval of the checkpoint on metaworld_rgbd."""

import json
import sys
from pathlib import Path
from types import SimpleNamespace

import huggingface_hub
import pytest
import torch
from huggingface_hub.repocard import RepoCard
from safetensors.torch import load_file

REPO = Path(__file__).resolve().parents[3]
TINY = REPO / "configs" / "policy" / "avdc_tiny.json"
# The tiny CPU config, smaller still for a test: a few-second run of LeRobot's real training loop.
FAST = ["--steps=2", "--batch_size=2", "--num_workers=0", "--save_freq=2", "--log_freq=1",
        "--policy.text_encoder=hashed", "--policy.image_size=[32,32]"]


def run_script(monkeypatch: pytest.MonkeyPatch, module: str, args: list[str]) -> None:
    """Run a LeRobot console script's `main()` in this process with `args` as its command line."""
    import importlib

    monkeypatch.setattr(sys, "argv", [module, *args])
    importlib.import_module(f"lerobot.scripts.{module}").main()


@pytest.fixture
def hub_uploads(monkeypatch: pytest.MonkeyPatch) -> list[dict]:
    """HfApi's repo creation and uploads replaced by a recorder (the reference's recipe: patch the class)."""
    uploads: list[dict] = []

    def create_repo(self, repo_id, **kwargs):
        return SimpleNamespace(repo_id=repo_id)

    def upload_folder(self, repo_id, folder_path, allow_patterns=None, **kwargs):
        files = {p.relative_to(folder_path).as_posix(): p.read_bytes() for p in Path(folder_path).rglob("*")
                 if p.is_file()}
        uploads.append({"repo_id": repo_id, "files": files, "allow_patterns": allow_patterns})
        return SimpleNamespace(repo_url=SimpleNamespace(url=f"https://huggingface.co/{repo_id}"), oid="0")

    monkeypatch.setattr(huggingface_hub.HfApi, "create_repo", create_repo)
    monkeypatch.setattr(huggingface_hub.HfApi, "upload_folder", upload_folder)
    monkeypatch.setattr(RepoCard, "validate", lambda self, repo_type=None: None)
    return uploads


@pytest.fixture(scope="module")
def trained(tmp_path_factory, actionless_dataset) -> Path:
    """A tiny checkpoint trained by lerobot-train on the actionless clips (its own run: no test depends on
    another having run)."""
    out = tmp_path_factory.mktemp("train") / "out"
    with pytest.MonkeyPatch.context() as monkeypatch:
        run_script(monkeypatch, "lerobot_train", [
            f"--config_path={TINY}", "--dataset.repo_id=local/clips", f"--dataset.root={actionless_dataset}",
            f"--output_dir={out}", *FAST, "--policy.push_to_hub=false"])
    return out / "checkpoints" / "last" / "pretrained_model"


def test_lerobot_train_on_actionless_data_checkpoints_and_pushes(monkeypatch, hub_uploads, actionless_dataset,
                                                                  tmp_path):
    out = tmp_path / "out"
    run_script(monkeypatch, "lerobot_train", [
        f"--config_path={TINY}", "--dataset.repo_id=local/clips", f"--dataset.root={actionless_dataset}",
        f"--output_dir={out}", *FAST, "--policy.push_to_hub=true", "--policy.repo_id=user/avdc-tiny",
    ])
    model = out / "checkpoints" / "last" / "pretrained_model"
    config = json.loads((model / "config.json").read_text())
    # No action in the data: the policy declared its own 4-D output, and derived the stride from the episodes.
    assert config["output_features"] == {"action": {"type": "ACTION", "shape": [4]}}
    assert config["input_features"] == {"observation.images.corner2": {"type": "VISUAL", "shape": [3, 64, 64]}}
    assert config["frame_stride"] == 4  # ceil((24 - 1) / 7)
    assert config["unet"]["attention_norm"] == "frame"
    assert [u["repo_id"] for u in hub_uploads] == ["user/avdc-tiny"] * 3
    assert set(hub_uploads[0]["files"]) == {"README.md", "config.json", "model.safetensors", "train_config.json"}
    assert set(hub_uploads[1]["files"]) == {"policy_preprocessor.json",
                                           "policy_preprocessor_step_3_normalizer_processor.safetensors"}
    assert set(hub_uploads[2]["files"]) == {"policy_postprocessor.json",
                                           "policy_postprocessor_step_0_unnormalizer_processor.safetensors"}
    card = hub_uploads[0]["files"]["README.md"].decode()
    assert "Actions from Video Dense Correspondences" in card and "local/clips" in card
    assert "frame stride 4" in card and "final training loss" in card and "one video per plan" in card


def test_flow_variant_trains_on_flow_from_the_dataset_frames(monkeypatch, actionless_dataset, tmp_path):
    out = tmp_path / "flow"
    run_script(monkeypatch, "lerobot_train", [
        f"--config_path={TINY}", "--dataset.repo_id=local/clips", f"--dataset.root={actionless_dataset}",
        f"--output_dir={out}", *FAST, "--policy.variant=flow",
    ])
    config = json.loads((out / "checkpoints" / "last" / "pretrained_model" / "config.json").read_text())
    assert config["variant"] == "flow" and config["unet"]["in_channels"] == 2


def test_lerobot_eval_runs_the_trained_checkpoint_on_metaworld_rgbd(monkeypatch, trained, tmp_path):
    plans = tmp_path / "plans"
    run_script(monkeypatch, "lerobot_eval", [
        f"--policy.path={trained}", "--env.type=metaworld_rgbd", "--env.image_size=64", "--env.task=button-press-v3",
        "--env.episode_length=6", "--eval.n_episodes=1", "--eval.batch_size=1", "--policy.sampler=ddim",
        "--policy.sampling_steps=2",
        f"--policy.save_decisions={plans}", f"--output_dir={tmp_path / 'eval'}",
    ])
    info = json.loads((tmp_path / "eval" / "eval_info.json").read_text())
    assert info["overall"]["n_episodes"] == 1
    records = [json.loads(line) for line in (plans / "plans.jsonl").read_text().splitlines()]
    assert records and records[0]["task"] == "Press a button" and records[0]["sample_s"] > 0


def test_id_variant_trains_its_head_on_the_episodes_actions(monkeypatch, action_dataset, actionless_dataset, tmp_path):
    out = tmp_path / "id"
    small_head = ["--policy.variant=inverse_dynamics", "--policy.id_encoder_width=8", "--policy.id_hidden_dim=16"]
    run_script(monkeypatch, "lerobot_train", [
        f"--config_path={TINY}", "--dataset.repo_id=local/episodes", f"--dataset.root={action_dataset}",
        f"--output_dir={out}", *FAST, *small_head,
    ])
    config = json.loads((out / "checkpoints" / "last" / "pretrained_model" / "config.json").read_text())
    assert config["variant"] == "inverse_dynamics" and config["output_features"]["action"]["shape"] == [4]
    with pytest.raises(ValueError, match="the dataset has no `action`"):
        run_script(monkeypatch, "lerobot_train", [
            f"--config_path={TINY}", "--dataset.repo_id=local/clips", f"--dataset.root={actionless_dataset}",
            f"--output_dir={tmp_path / 'refused'}", *FAST, *small_head,
        ])


def test_two_steps_and_a_resume_to_four_equal_four_steps(monkeypatch, actionless_dataset, tmp_path):
    """`--resume=true` gives the step, the EMA's counters and Adam's per-parameter steps of an uninterrupted run
    (AVDC has no scheduler); the weights keep training from the saved ones."""

    common = [f"--config_path={TINY}", "--dataset.repo_id=local/clips", f"--dataset.root={actionless_dataset}",
              *[flag for flag in FAST if not flag.startswith("--steps")], "--policy.push_to_hub=false", "--seed=3"]
    run_script(monkeypatch, "lerobot_train", [*common, f"--output_dir={tmp_path / 'straight'}", "--steps=4"])
    run_script(monkeypatch, "lerobot_train", [*common, f"--output_dir={tmp_path / 'resumed'}", "--steps=2"])
    config = tmp_path / "resumed" / "checkpoints" / "last" / "pretrained_model" / "train_config.json"
    run_script(monkeypatch, "lerobot_train", [f"--config_path={config}", "--resume=true", "--steps=4"])

    def state(run: str) -> tuple[int, dict, dict]:
        last = tmp_path / run / "checkpoints" / "last"
        step = json.loads((last / "training_state" / "training_step.json").read_text())["step"]
        return (step, load_file(last / "pretrained_model" / "model.safetensors"),
                load_file(last / "training_state" / "optimizer_state.safetensors"))

    (s_step, s_weights, s_adam), (r_step, r_weights, r_adam) = state("straight"), state("resumed")
    assert s_step == r_step == 4 and s_weights.keys() == r_weights.keys() and s_adam.keys() == r_adam.keys()
    counters = [k for k in r_weights if k.endswith((".step", ".num_updates"))]
    assert counters and all(int(s_weights[k]) == int(r_weights[k]) for k in counters)
    adam_steps = [k for k in r_adam if k.endswith("/step")]
    assert adam_steps and all(float(r_adam[k]) == float(s_adam[k]) == 4 for k in adam_steps)
    halfway = load_file(tmp_path / "resumed" / "checkpoints" / "000002" / "pretrained_model" / "model.safetensors")
    assert any(halfway[k].is_floating_point() and not torch.equal(halfway[k], r_weights[k]) for k in halfway)
