"""VideoGenerator: the condition it builds, its loss falling on a fixed batch, K candidates per row."""

import pytest
import torch

from lerobot_videoglue.models import (
    DiffusionConfig,
    HashedWordTextEncoder,
    VideoGenerator,
    VideoUNetConfig,
    from_diffusion_space,
    to_diffusion_space,
)


def _generator(text_pooling: str = "perceiver", cond_range: str = "unit", frames: int = 2) -> VideoGenerator:
    torch.manual_seed(0)
    return VideoGenerator(VideoUNetConfig.tiny(num_frames=frames, text_pooling=text_pooling),
                          DiffusionConfig(num_train_timesteps=20), HashedWordTextEncoder(dim=32), cond_range)


def test_diffusion_space_maps_unit_range_onto_minus_one_one() -> None:
    frames = torch.tensor([0.0, 0.25, 1.0])
    assert torch.equal(to_diffusion_space(frames), torch.tensor([-1.0, -0.5, 1.0]))
    assert torch.equal(from_diffusion_space(to_diffusion_space(frames)), frames)


@pytest.mark.parametrize(("cond_range", "low"), [("unit", 0.0), ("symmetric", -1.0)])
def test_condition_holds_the_frame_in_its_range_and_text_of_the_pooling(cond_range: str, low: float) -> None:
    current = torch.zeros(2, 3, 8, 8)
    kwargs = _generator(cond_range=cond_range).condition(current, ["open the door", "press"])
    assert torch.all(kwargs["cond_frame"] == low)
    assert kwargs["text"].shape[:2] == kwargs["text_mask"].shape and kwargs["text"].shape[-1] == 32
    vector = _generator("vector").condition(current, ["a", "b"])
    assert vector["text"].shape == (2, 32) and "text_mask" not in vector
    with pytest.raises(ValueError, match="one instruction per row"):
        _generator().condition(current, ["only one"])


def test_text_width_must_match_the_unet() -> None:
    with pytest.raises(ValueError, match="cond_dim"):
        VideoGenerator(VideoUNetConfig.tiny(), DiffusionConfig(), HashedWordTextEncoder(dim=16))


def test_loss_falls_on_a_fixed_batch_and_sample_gives_k_candidates_per_row() -> None:
    gen = _generator()
    current = torch.rand(2, 3, 8, 8, generator=torch.Generator().manual_seed(1))
    target = to_diffusion_space(current[:, :, None].repeat(1, 1, 2, 1, 1))
    texts = ["open the door", "press the button"]
    optimizer = torch.optim.Adam(gen.parameters(), lr=3e-3)
    losses = []
    for step in range(60):
        torch.manual_seed(step)
        loss = gen.loss(current, target, texts)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        losses.append(loss.item())
    assert sum(losses[-10:]) < 0.5 * sum(losses[:10])
    gen.eval()
    samples = gen.sample(current, texts, num_samples=3, steps=4, generator=torch.Generator().manual_seed(0))
    assert samples.shape == (6, 3, 2, 8, 8) and samples.abs().max() <= 1.0
    assert not torch.allclose(samples[0], samples[1])
