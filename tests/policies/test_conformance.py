"""What LeRobot's factory, trainer and evaluator rely on, checked for every policy type this plugin registers: the
class lookup and its `config` annotation, a build from the defaults on generic features (a `front` camera, 4-D
actions), `forward` and `select_action` leaving their input batch as they found it, and the `state_dict=` save path
writing one `model.safetensors` that loads back."""

import copy
import dataclasses
import inspect
import json
from pathlib import Path

import draccus
import pytest
import torch
from lerobot.configs import FeatureType, PolicyFeature, PreTrainedConfig
from lerobot.policies.factory import get_policy_class, make_policy_config

import lerobot_policy_videoglue  # noqa: F401

REPO = Path(__file__).resolve().parents[2]
TYPES = ("videoglue", "videoglue_subgoal", "videoglue_lowlevel", "videoglue_classifier", "avdc")
CAMERA, SIZE = "observation.images.front", 64
INSTRUCTIONS = ["open the drawer", "press the button"]


def _generic_features(config: PreTrainedConfig) -> PreTrainedConfig:
    config.input_features = {CAMERA: PolicyFeature(FeatureType.VISUAL, (3, SIZE, SIZE)),
                             "observation.state": PolicyFeature(FeatureType.STATE, (4,))}
    config.output_features = {"action": PolicyFeature(FeatureType.ACTION, (4,))}
    return config


def _tiny(name: str) -> PreTrainedConfig:
    """The shipped tiny config's policy fields that this type has (hashed text), on generic features."""
    source = "avdc_tiny" if name == "avdc" else "videoglue_susie_tiny"
    fields = json.loads((REPO / "configs" / "policy" / f"{source}.json").read_text())["policy"]
    cls = PreTrainedConfig.get_choice_class(name)
    names = {f.name for f in dataclasses.fields(cls)}
    fields = {k: v for k, v in fields.items() if k in names} | {"text_encoder": "hashed"}
    fields |= {"frame_stride": 4} if name == "avdc" else {"num_candidates": 2} if name == "videoglue" else {}
    return _generic_features(draccus.decode(cls, fields))


def _training_batch(config: PreTrainedConfig) -> dict:
    g = torch.Generator().manual_seed(0)
    frames = len(config.observation_delta_indices) if config.type != "avdc" else config.num_frames
    batch = {CAMERA: torch.rand(2, frames, 3, SIZE, SIZE, generator=g),
             f"{CAMERA}_is_pad": torch.zeros(2, frames, dtype=torch.bool), "task": list(INSTRUCTIONS),
             "episode_index": torch.arange(2), "observation.state": torch.rand(2, 4, generator=g)}
    actions = config.action_delta_indices
    if actions:
        batch["action"] = torch.rand(2, len(actions), 4, generator=g) * 2 - 1
        batch["action_is_pad"] = torch.zeros(2, len(actions), dtype=torch.bool)
    return batch


def _same(a: object, b: object) -> bool:
    if isinstance(a, torch.Tensor):
        return isinstance(b, torch.Tensor) and a.dtype == b.dtype and a.shape == b.shape and torch.equal(a, b)
    if isinstance(a, dict):
        return isinstance(b, dict) and a.keys() == b.keys() and all(_same(a[k], b[k]) for k in a)
    if isinstance(a, (list, tuple)):
        return type(a) is type(b) and len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b, strict=True))
    return a == b


@pytest.mark.parametrize("name", TYPES)
def test_lerobot_finds_each_types_policy_class_and_its_config_annotation(name: str) -> None:
    config_cls, policy_cls = PreTrainedConfig.get_choice_class(name), get_policy_class(name)
    assert policy_cls.name == name and policy_cls.config_class is config_cls
    annotation = inspect.signature(policy_cls.__init__).parameters["config"].annotation
    assert isinstance(annotation, type) and issubclass(config_cls, annotation)  # a class, not a string
    assert type(make_policy_config(name, device="cpu")) is config_cls


@pytest.mark.parametrize("name", TYPES)
def test_each_type_builds_from_its_defaults_on_generic_features(name: str) -> None:
    config = _generic_features(make_policy_config(name, device="cpu", text_encoder="hashed"))
    policy = get_policy_class(name)(config)
    assert sum(p.numel() for p in policy.parameters()) > 1e6  # the paper-scale models
    assert list(config.input_features) == [CAMERA]  # the one camera it reads, chosen without a flag


@pytest.mark.parametrize("name", TYPES)
def test_forward_leaves_its_batch_unchanged_and_a_state_dict_save_loads_back(name: str, tmp_path: Path) -> None:
    torch.manual_seed(0)
    config = _tiny(name)
    policy = get_policy_class(name)(config)
    batch = _training_batch(config)
    before = copy.deepcopy(batch)
    loss, _ = policy.forward(batch)
    loss.backward()
    assert _same(batch, before)
    policy.save_pretrained(tmp_path, state_dict=policy.state_dict())
    files = {p.name for p in tmp_path.iterdir()}
    assert "model.safetensors" in files and not any(f.endswith(".index.json") for f in files)
    loaded = get_policy_class(name).from_pretrained(tmp_path)
    state = loaded.state_dict()
    assert state.keys() == policy.state_dict().keys()
    assert all(torch.equal(state[k], v) for k, v in policy.state_dict().items())


@pytest.mark.parametrize("name", ["videoglue", "videoglue_lowlevel"])
def test_select_action_leaves_its_batch_unchanged(name: str) -> None:
    policy = get_policy_class(name)(_tiny(name)).eval()
    g = torch.Generator().manual_seed(1)
    batch = {CAMERA: torch.rand(2, 3, SIZE, SIZE, generator=g), "observation.state": torch.rand(2, 4, generator=g),
             "task": list(INSTRUCTIONS)}
    if name == "videoglue_lowlevel":
        batch["observation.subgoal"] = torch.rand(2, 3, SIZE, SIZE, generator=g)
    before = copy.deepcopy(batch)
    policy.reset()
    for _ in range(2):
        action = policy.select_action(batch)
        assert action.shape == (2, 4)
    assert _same(batch, before)
