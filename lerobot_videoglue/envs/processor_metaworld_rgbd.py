"""Env processor for `metaworld_rgbd`: give depth and masks the channel axis LeRobotDataset gives them."""

from dataclasses import dataclass

from lerobot.configs import PipelineFeatureType, PolicyFeature
from lerobot.processor import ObservationProcessorStep, ProcessorStepRegistry

from lerobot_videoglue.keys import PER_PIXEL_PREFIXES


@dataclass
@ProcessorStepRegistry.register(name="videoglue_add_image_channel")
class AddImageChannelStep(ObservationProcessorStep):
    """(B, H, W) depth (metres) and object masks ({0, 1}) -> (B, 1, H, W) float32, like the dataset returns them."""

    def observation(self, observation: dict) -> dict:
        out = dict(observation)
        for key, value in observation.items():
            if key.startswith(PER_PIXEL_PREFIXES) and not key.endswith("_is_pad") and value.ndim == 3:
                out[key] = value.unsqueeze(1).float()
        return out

    def transform_features(
        self, features: dict[PipelineFeatureType, dict[str, PolicyFeature]]
    ) -> dict[PipelineFeatureType, dict[str, PolicyFeature]]:
        return features
