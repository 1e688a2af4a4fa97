"""VideoGlue through LeRobot's own entry points: lerobot-train trains the tiny composite (both modes) from the
shipped train configs and lerobot-eval rolls its checkpoint out; parts trained in separate runs are assembled into
one checkpoint that loads after their folders are gone; save/load keeps the actions; the Hub push sends config,
weights, processors and a model card (upload mocked)."""

import json
import shutil
import sys
from pathlib import Path
from types import SimpleNamespace

import huggingface_hub
import pytest
import torch
from lerobot.configs import PreTrainedConfig
from videoglue_fixtures import REPO, camera_batch, tiny_config, tiny_config_fields

import lerobot_policy_videoglue  # noqa: F401
from lerobot_videoglue.policies.videoglue.configuration_videoglue import (
    VideoGlueClassifierConfig,
    VideoGlueLowLevelConfig,
    VideoGlueSubgoalConfig,
)
from lerobot_videoglue.policies.videoglue.modeling_videoglue import (
    VideoGlueClassifierPolicy,
    VideoGlueLowLevelPolicy,
    VideoGluePolicy,
    VideoGlueSubgoalPolicy,
)


def run_main(module, monkeypatch, args: list[str]) -> None:
    """Call a LeRobot console script's main() with these command-line arguments, in this process."""
    monkeypatch.setattr(sys, "argv", [module.__name__, *args])
    module.main()


@pytest.mark.parametrize("mode", ["susie", "unipi"])
def test_tiny_videoglue_trains_with_lerobot_train_and_runs_in_lerobot_eval(mode, toy_dataset, tmp_path, monkeypatch):
    from lerobot.scripts import lerobot_eval, lerobot_train

    repo_id, root = toy_dataset
    out = tmp_path / "train"
    run_main(lerobot_train, monkeypatch, [
        f"--config_path={REPO / f'configs/policy/videoglue_{mode}_tiny.json'}", f"--dataset.repo_id={repo_id}",
        f"--dataset.root={root}", f"--output_dir={out}", "--steps=2", "--policy.text_encoder=hashed",
        "--num_workers=0", "--batch_size=4", "--save_freq=2", "--policy.num_candidates=2",
        "--policy.subgoal.sampling_steps=2"])
    checkpoint = out / "checkpoints" / "last" / "pretrained_model"
    saved = json.loads((checkpoint / "config.json").read_text())
    assert saved["type"] == "videoglue" and saved["mode"] == mode
    metrics = saved["training_metrics"]
    for part in ("subgoal", "lowlevel", "classifier"):  # every part trained, each loss logged on its own
        assert metrics[f"{part}_steps"] == 2 and metrics[f"{part}_loss"] > 0
    evaluation = tmp_path / "eval"
    batch_size = 2 if mode == "susie" else 1
    run_main(lerobot_eval, monkeypatch, [
        f"--policy.path={checkpoint}", "--env.type=metaworld_rgbd", "--env.image_size=64",
        "--env.episode_length=8", f"--eval.n_episodes={batch_size}", f"--eval.batch_size={batch_size}",
        "--eval.use_async_envs=false", f"--output_dir={evaluation}", f"--policy.save_decisions={tmp_path / 'dec'}"])
    info = json.loads((evaluation / "eval_info.json").read_text())
    assert info["overall"]["n_episodes"] == batch_size
    assert min(p.name for p in (tmp_path / "dec").iterdir()) == "decision_000000.png"


def train_one_step(policy, batch_size: int = 4) -> None:
    """One optimiser step on a random batch shaped like lerobot-train's, so the weights differ from an init."""
    c = policy.config
    t = len(c.observation_delta_indices)
    batch = {c.image_key: torch.rand(batch_size, t, 3, 32, 32), "task": ["push the red square right", "lift"] * 2,
             "episode_index": torch.arange(batch_size), "action": torch.rand(batch_size, 4, 4) * 2 - 1}
    optimizer = torch.optim.Adam(policy.get_optim_params(), lr=1e-2)
    loss, _ = policy.forward(batch)
    loss.backward()
    optimizer.step()
    policy.update()


def test_a_composite_of_separately_trained_parts_loads_without_their_folders(tmp_path):
    from lerobot_videoglue.policies.videoglue.assemble import main as assemble_main

    torch.manual_seed(0)
    parts = {"subgoal": (VideoGlueSubgoalConfig, VideoGlueSubgoalPolicy),
             "lowlevel": (VideoGlueLowLevelConfig, VideoGlueLowLevelPolicy),
             "classifier": (VideoGlueClassifierConfig, VideoGlueClassifierPolicy)}
    weights = {}
    for name, (config_cls, policy_cls) in parts.items():
        config = tiny_config(config_cls)
        if name == "subgoal":
            config.output_features = {}  # trained on actionless video
        policy = policy_cls(config, dataset_stats={"action": {"min": -torch.ones(4) * 2, "max": torch.ones(4) * 2}})
        train_one_step(policy)
        policy.save_pretrained(tmp_path / "parts" / name)
        weights[name] = {k: v.clone() for k, v in policy.state_dict().items()}

    out = tmp_path / "assembled"
    assemble_main(["--output_dir", str(out), *(f"--{p}.path={tmp_path / 'parts' / p}" for p in parts),
                   "--text_encoder=hashed", "--device=cpu", "--num_candidates=2", "--subgoal.sampling_steps=2"])
    shutil.rmtree(tmp_path / "parts")
    assert {"config.json", "model.safetensors", "policy_preprocessor.json", "README.md"} <= {
        p.name for p in out.iterdir()}
    saved = json.loads((out / "config.json").read_text())
    assert all(saved[part]["path"] is None for part in parts) and set(saved["part_sources"]) == set(parts)
    assert saved["subgoal"]["unet"]["base_channels"] == 16 and saved["part_sources"]["lowlevel"].endswith("lowlevel")
    assert PreTrainedConfig.from_pretrained(out).trained_parts == ()  # loaded parts stay frozen

    loaded = VideoGluePolicy.from_pretrained(out)
    state = loaded.state_dict()
    assert not any("text" in key and "encoder" in key for key in state)  # embeddings are cached, never saved
    for name, part_weights in weights.items():
        for key, value in part_weights.items():
            assert torch.equal(state[key], value), key
    assert torch.equal(state["lowlevel.action_high"], torch.full((4,), 2.0))
    assert torch.equal(state["lowlevel.action_low"], torch.full((4,), -2.0))
    fresh = VideoGluePolicy(loaded.config)
    assert not torch.equal(fresh.state_dict()["lowlevel.head.score.net.0.weight"],
                           state["lowlevel.head.score.net.0.weight"])

    def actions(policy, seed: int) -> torch.Tensor:
        policy.reset()
        torch.manual_seed(seed)
        return torch.stack([policy.select_action(camera_batch(2)) for _ in range(3)])

    again = VideoGluePolicy.from_pretrained(out)
    assert torch.equal(actions(loaded, 5), actions(again, 5))
    assert not torch.equal(actions(loaded, 5), actions(loaded, 6))


def fake_hub(monkeypatch, uploads: dict[str, dict[str, str]], repo_dir: Path) -> None:
    """Patch HfApi at class level (every LeRobot call site) and the card's online YAML validation; uploaded files
    are copied to repo_dir (the repo as the Hub would hold it) and their text kept in `uploads`, one per commit."""

    def create_repo(self, repo_id, **kwargs):
        return SimpleNamespace(repo_id=repo_id)

    def upload_folder(self, *, repo_id, folder_path, **kwargs):
        commit = {p.relative_to(folder_path).as_posix(): p.read_text(errors="replace")[:20000]
                  for p in Path(folder_path).rglob("*") if p.is_file()}
        uploads[f"commit {len(uploads)}"] = commit
        shutil.copytree(folder_path, repo_dir, dirs_exist_ok=True)
        return SimpleNamespace(repo_url=SimpleNamespace(url=f"https://huggingface.co/{repo_id}"), oid="0")

    monkeypatch.setattr(huggingface_hub.HfApi, "create_repo", create_repo)
    monkeypatch.setattr(huggingface_hub.HfApi, "upload_folder", upload_folder)
    monkeypatch.setattr(huggingface_hub.repocard.RepoCard, "validate", lambda self, repo_type=None: None)


def test_hub_push_sends_weights_processors_and_a_model_card(toy_dataset, monkeypatch, tmp_path):
    from lerobot.configs.default import DatasetConfig
    from lerobot.configs.train import TrainPipelineConfig
    from lerobot.datasets.lerobot_dataset import LeRobotDatasetMetadata
    from lerobot.policies.factory import make_policy, make_pre_post_processors

    from lerobot_videoglue.policies.videoglue.configuration_videoglue import VideoGlueConfig

    repo_id, root = toy_dataset
    meta = LeRobotDatasetMetadata(repo_id, root=root)
    config = tiny_config(VideoGlueConfig, repo_id="someone/videoglue-toy")
    config.input_features = {}
    policy = make_policy(config, ds_meta=meta)
    train_one_step(policy)
    preprocessor, postprocessor = make_pre_post_processors(config, dataset_stats=meta.stats)
    uploads: dict[str, dict[str, str]] = {}
    fake_hub(monkeypatch, uploads, tmp_path / "hub")
    train_config = TrainPipelineConfig(dataset=DatasetConfig(repo_id=repo_id, root=str(root)), policy=config,
                                       steps=1)
    policy.push_model_to_hub(train_config, dataset_meta=meta)
    preprocessor.push_to_hub(config.repo_id)
    postprocessor.push_to_hub(config.repo_id)
    first, pre, post = uploads.values()
    assert {"README.md", "config.json", "model.safetensors", "train_config.json"} <= set(first)
    assert "policy_preprocessor.json" in pre and "policy_postprocessor.json" in post
    card = first["README.md"]
    for text in ("## VideoGlue", "### Method", "samples 8 candidates", "### Training data",
                 f"`{repo_id}`: 4 episodes, 120 frames", "push the red square right", "| lowlevel_loss |",
                 "| classifier_accuracy |", "| subgoal_steps | 1 |"):
        assert text in card, text
    pushed = json.loads(first["config.json"])
    assert pushed["type"] == "videoglue" and pushed["training_metrics"]["lowlevel_steps"] == 1
    assert tiny_config_fields("susie")["num_candidates"] == pushed["num_candidates"]

    downloaded = VideoGluePolicy.from_pretrained(tmp_path / "hub")
    policy.eval()
    for acting in (policy, downloaded):
        acting.reset()
    torch.manual_seed(7)
    before = torch.stack([policy.select_action(camera_batch(2)) for _ in range(2)])
    torch.manual_seed(7)
    assert torch.equal(torch.stack([downloaded.select_action(camera_batch(2)) for _ in range(2)]), before)
