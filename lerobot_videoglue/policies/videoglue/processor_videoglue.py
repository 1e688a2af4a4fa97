"""Processors of the VideoGlue policies: LeRobot's default pipeline (rename, batch, device, normalizer; and
unnormalizer, device) with every feature type mapped to IDENTITY. Images reach the policy in [0, 1] and the low
level normalises actions itself, with statistics kept in its weights, so a part keeps its own statistics in any
composite, whatever dataset the composite's run reads."""

from typing import Any

import torch
from lerobot.processor import PolicyAction, PolicyProcessorPipeline, make_default_pre_post_processors

from lerobot_videoglue.policies.videoglue.configuration_videoglue import VideoGlueBaseConfig


def make_videoglue_pre_post_processors(
    config: VideoGlueBaseConfig, dataset_stats: dict[str, dict[str, torch.Tensor]] | None = None
) -> tuple[
    PolicyProcessorPipeline[dict[str, Any], dict[str, Any]], PolicyProcessorPipeline[PolicyAction, PolicyAction]
]:
    return make_default_pre_post_processors(config, dataset_stats)


# LeRobot looks the factory up as make_<type>_pre_post_processors; the parts use the same pipeline.
make_videoglue_subgoal_pre_post_processors = make_videoglue_pre_post_processors
make_videoglue_lowlevel_pre_post_processors = make_videoglue_pre_post_processors
make_videoglue_classifier_pre_post_processors = make_videoglue_pre_post_processors
