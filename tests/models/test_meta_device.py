"""The models build their own tensors on their input's device: each runs on PyTorch's `meta` device (shapes only, no
data), where a tensor made on the CPU instead stops the op with "not on the expected device". On the CPU alone a
forgotten `device=` cannot be seen; on a GPU it is a crash, so it is checked here."""

import pytest
import torch

from lerobot_videoglue.augment import augment_pair
from lerobot_videoglue.models.diffusion import DiffusionConfig, GaussianDiffusion
from lerobot_videoglue.models.perceiver import PerceiverResampler
from lerobot_videoglue.models.resnet import coordinate_channels
from lerobot_videoglue.models.video_unet import VideoUNet, VideoUNetConfig, timestep_embedding

META = torch.device("meta")


def test_coordinate_channels_and_timestep_embeddings_are_made_on_the_input_device():
    assert coordinate_channels(torch.empty(2, 3, 8, 8, device=META)).device == META
    assert timestep_embedding(torch.zeros(3, device=META), 16).device == META


def test_the_video_unet_trains_and_denoises_on_the_input_device():
    """Training mode draws the condition dropout on the input's device; temporal attention embeds frame positions."""
    model = VideoUNet(VideoUNetConfig.tiny(num_frames=2, temporal_attention=True)).to(META)
    inputs = {"x": torch.empty(2, 3, 2, 8, 8, device=META), "t": torch.zeros(2, dtype=torch.long, device=META),
              "cond_frame": torch.empty(2, 3, 8, 8, device=META), "text": torch.empty(2, 5, 32, device=META),
              "text_mask": torch.ones(2, 5, dtype=torch.bool, device=META)}
    assert model.train()(**inputs).device == META
    assert model.eval()(**inputs).device == META


@pytest.mark.parametrize("min_snr_gamma", [5.0, None])  # None: every timestep weighs 1
def test_the_diffusion_loss_draws_its_timesteps_and_weights_on_the_data_device(min_snr_gamma):
    diffusion = GaussianDiffusion(DiffusionConfig(num_train_timesteps=10, min_snr_gamma=min_snr_gamma)).to(META)
    model = VideoUNet(VideoUNetConfig.tiny(num_frames=1)).to(META)
    kwargs = {"cond_frame": torch.empty(2, 3, 8, 8, device=META), "text": torch.empty(2, 5, 32, device=META),
              "text_mask": torch.ones(2, 5, dtype=torch.bool, device=META)}
    assert diffusion.training_loss(model, torch.empty(2, 3, 1, 8, 8, device=META), kwargs).device == META


def test_the_perceiver_pools_an_unmasked_sequence_on_its_device():
    pool = PerceiverResampler(32, 32, depth=1, num_latents=4, num_mean_latents=2, heads=2, dim_head=8).to(META)
    assert pool(torch.empty(2, 5, 32, device=META), None).device == META


def test_augmentation_parameters_follow_the_images_device():
    obs, goal = augment_pair(torch.empty(2, 3, 16, 16, device=META), torch.empty(2, 3, 16, 16, device=META),
                             desync=True)
    assert obs.device == goal.device == META


def test_the_regression_heads_image_dropout_is_drawn_on_the_features_device():
    from lerobot_videoglue.models.action_heads import RegressionActionHead, RegressionActionHeadConfig
    from lerobot_videoglue.models.resnet import ResNetConfig

    config = RegressionActionHeadConfig(encoder=ResNetConfig(depth=18, in_channels=6, base_width=8, norm_groups=4),
                                        hidden_dim=16, num_blocks=1, dropout=0.0, chunk_size=2, image_dropout=0.5)
    head = RegressionActionHead(config, action_dim=3, chunk_size=2, state_dim=2, image_dropout=0.5).to(META).train()
    images = torch.empty(4, 3, 16, 16, device=META)
    assert head.chunk(images, images, torch.empty(4, 2, device=META)).device == META
