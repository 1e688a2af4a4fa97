"""Helpers of the VideoGlue tests: a tiny language-labelled LeRobotDataset (two instructions, a square sliding per
episode; the `toy_dataset` fixture in conftest.py) and tiny VideoGlue configs taken from
configs/policy/videoglue_*_tiny.json with the weight-free hashed text encoder."""

import dataclasses
import json
from pathlib import Path

import numpy as np
import torch

REPO = Path(__file__).resolve().parents[3]
CAMERA = "observation.images.corner2"
SIZE, EPISODE_LENGTH, FPS = 32, 30, 10
INSTRUCTIONS = ("push the red square right", "lift the green square")
PARTS = ("subgoal", "lowlevel", "classifier")


def toy_frame(t: int, episode: int) -> np.ndarray:
    """(SIZE, SIZE, 3) uint8: a square that moves right (even episodes) or up (odd ones) 0.5 px per step."""
    frame = np.full((SIZE, SIZE, 3), 30, np.uint8)
    shift = t // 2 + episode // 2
    x, y = (2 + shift, 12) if episode % 2 == 0 else (12, SIZE - 8 - shift)
    frame[y:y + 6, x:x + 6] = (220, 40, 40) if episode % 2 == 0 else (40, 220, 40)
    return frame


def write_toy_dataset(root: Path) -> tuple[str, Path]:
    """(repo_id, root) of 4 episodes x 30 frames at 10 fps: RGB camera (stored as images), state, action, task."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    import lerobot_policy_videoglue  # noqa: F401

    features = {
        CAMERA: {"dtype": "image", "shape": (SIZE, SIZE, 3), "names": ["height", "width", "channels"]},
        "observation.state": {"dtype": "float32", "shape": (4,), "names": None},
        "action": {"dtype": "float32", "shape": (4,), "names": None},
    }
    dataset = LeRobotDataset.create("local/videoglue_toy", fps=FPS, features=features, root=root, use_videos=False)
    for episode in range(4):
        for t in range(EPISODE_LENGTH):
            action = np.array([0.5, 0.0, 0.0, -1.0] if episode % 2 == 0 else [0.0, 0.0, 0.5, 1.0], np.float32)
            dataset.add_frame({CAMERA: toy_frame(t, episode), "observation.state": np.full(4, t / 30, np.float32),
                               "action": action * (1 - t / 60), "task": INSTRUCTIONS[episode % 2]})
        dataset.save_episode()
    dataset.finalize()
    return "local/videoglue_toy", root


def tiny_config_fields(mode: str) -> dict:
    """The policy section of configs/policy/videoglue_<mode>_tiny.json, with the hashed text encoder."""
    fields = json.loads((REPO / f"configs/policy/videoglue_{mode}_tiny.json").read_text())["policy"]
    fields.pop("type")
    return {**fields, "text_encoder": "hashed"}


def tiny_config(cls, mode: str = "susie", **overrides):
    """A tiny config of type `cls` (only the fields it has) with the toy dataset's camera and action. A part's
    overrides are dicts merged into that part's tiny fields: `subgoal={"sampling_steps": 2}`."""
    import draccus
    from lerobot.configs import FeatureType, PolicyFeature

    names = {f.name for f in dataclasses.fields(cls)}
    fields = tiny_config_fields(mode)
    for key, value in overrides.items():
        fields[key] = {**fields.get(key, {}), **value} if isinstance(value, dict) and key in PARTS else value
    fields = {k: v for k, v in fields.items() if k in names}
    config = draccus.decode(cls, fields)
    config.input_features = {CAMERA: PolicyFeature(FeatureType.VISUAL, (3, SIZE, SIZE))}
    config.output_features = {"action": PolicyFeature(FeatureType.ACTION, (4,))}
    return config


def camera_batch(batch_size: int = 2, size: int = SIZE) -> dict:
    frames = torch.stack([torch.from_numpy(toy_frame(0, e)).permute(2, 0, 1).float() / 255 for e in range(batch_size)])
    if size != SIZE:
        frames = torch.nn.functional.interpolate(frames, size=(size, size))
    return {CAMERA: frames, "task": [INSTRUCTIONS[e % 2] for e in range(batch_size)]}


# A 4-D state whose training range is [0, 2] in every dimension, and the action box [-1, 1].
STATS = {"action": {"min": -torch.ones(4), "max": torch.ones(4)},
         "observation.state": {"min": torch.zeros(4), "max": torch.full((4,), 2.0)}}


def state_config(**lowlevel):
    """The tiny `VideoGlueLowLevelConfig` reading a 4-D `observation.state`, with the `lowlevel` overrides."""
    from lerobot.configs import FeatureType, PolicyFeature

    from lerobot_videoglue.policies.videoglue.configuration_videoglue import VideoGlueLowLevelConfig

    config = tiny_config(VideoGlueLowLevelConfig, lowlevel={"state_input": True, **lowlevel})
    config.input_features["observation.state"] = PolicyFeature(FeatureType.STATE, (4,))
    return config


def acting_batch(state: torch.Tensor) -> dict:
    """Two toy frames, their flipped copy as each row's subgoal, and the state (2, 4)."""
    from lerobot_videoglue.keys import SUBGOAL_KEY

    batch = camera_batch(2)
    return {**batch, SUBGOAL_KEY: batch[next(iter(batch))].flip(0), "observation.state": state}


def train_state_lowlevel(toy_dataset: tuple[str, Path], out: Path, monkeypatch, *options: str) -> Path:
    """Two lerobot-train steps of a `videoglue_lowlevel` with the regression head reading the state (and `options`)
    on the toy dataset; the last checkpoint's pretrained_model folder."""
    import sys

    from lerobot.scripts import lerobot_train

    from benchmarks.videoglue_runs import part_options

    repo_id, root = toy_dataset
    monkeypatch.setattr(sys, "argv", [
        "lerobot-train", *part_options("videoglue_lowlevel"), "--policy.device=cpu", "--policy.push_to_hub=false",
        f"--dataset.repo_id={repo_id}", f"--dataset.root={root}", f"--output_dir={out}", "--steps=2",
        "--policy.text_encoder=hashed", "--num_workers=0", "--batch_size=4", "--save_freq=2",
        "--policy.lowlevel.state_input=true", "--policy.lowlevel.action_head=regression", *options])
    lerobot_train.main()
    return out / "checkpoints" / "last" / "pretrained_model"
