"""Processors of the `avdc` policy: LeRobot's default pipeline (rename, batch, device, normaliser; unnormaliser,
cpu). Nothing is normalised (every feature type maps to IDENTITY): frames stay in [0, 1], depth in metres, the hand
position in metres and the controller's actions in Meta-World's units."""

from typing import Any

import torch
from lerobot.processor import PolicyAction, PolicyProcessorPipeline, make_default_pre_post_processors

from lerobot_videoglue.policies.avdc.configuration_avdc import AVDCConfig

Preprocessor = PolicyProcessorPipeline[dict[str, Any], dict[str, Any]]
Postprocessor = PolicyProcessorPipeline[PolicyAction, PolicyAction]


def make_avdc_pre_post_processors(
    config: AVDCConfig, dataset_stats: dict[str, dict[str, torch.Tensor]] | None = None
) -> tuple[Preprocessor, Postprocessor]:
    """The default pre/post processors, with LeRobot's four step names (what `lerobot-eval` overrides)."""
    return make_default_pre_post_processors(config, dataset_stats)
