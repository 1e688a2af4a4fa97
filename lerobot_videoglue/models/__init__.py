"""The shared generative and vision core (pure PyTorch, no LeRobot): video U-Net, diffusion, text, Perceiver, ResNet.

Importing this package does not import `transformers`; the text encoders load it when constructed.
"""

from lerobot_videoglue.models.diffusion import EMA, DiffusionConfig, GaussianDiffusion
from lerobot_videoglue.models.perceiver import PerceiverResampler
from lerobot_videoglue.models.resnet import ResNet, ResNetConfig
from lerobot_videoglue.models.text import (
    CLIPTextEncoder,
    HashedWordTextEncoder,
    MiniLMTextEncoder,
    TextEmbedding,
    TextEncoder,
    make_text_encoder,
)
from lerobot_videoglue.models.video_generator import VideoGenerator, from_diffusion_space, to_diffusion_space
from lerobot_videoglue.models.video_unet import VideoUNet, VideoUNetConfig, count_parameters

__all__ = [
    "EMA",
    "CLIPTextEncoder",
    "DiffusionConfig",
    "GaussianDiffusion",
    "HashedWordTextEncoder",
    "MiniLMTextEncoder",
    "PerceiverResampler",
    "ResNet",
    "ResNetConfig",
    "TextEmbedding",
    "TextEncoder",
    "VideoGenerator",
    "VideoUNet",
    "VideoUNetConfig",
    "count_parameters",
    "from_diffusion_space",
    "make_text_encoder",
    "to_diffusion_space",
]
