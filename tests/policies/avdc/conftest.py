"""Fixtures of the AVDC policy tests: the tiny datasets of `avdc_data`, a fixed torch seed per test."""

from pathlib import Path

import pytest
import torch
from avdc_data import write_dataset

import lerobot_policy_videoglue  # noqa: F401  (registers --policy.type=avdc and --env.type=metaworld_rgbd)


@pytest.fixture(scope="session")
def actionless_dataset(tmp_path_factory) -> Path:
    return write_dataset(tmp_path_factory.mktemp("avdc") / "clips")


@pytest.fixture(scope="session")
def action_dataset(tmp_path_factory) -> Path:
    return write_dataset(tmp_path_factory.mktemp("avdc") / "episodes", actions=True)


@pytest.fixture(autouse=True)
def _seeded() -> None:
    torch.manual_seed(0)
