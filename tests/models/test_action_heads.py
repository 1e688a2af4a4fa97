"""The low-level heads: the diffusion head memorises a fixed batch and samples it back, inverse dynamics fits it,
the regression head learns to read its goal image, padded actions do not count, and the head follows the
diffusion core's denoiser protocol."""

import dataclasses
import math
import re

import pytest
import torch
from torch import nn

from lerobot_videoglue.models.action_heads import (
    DiffusionActionHead,
    DiffusionActionHeadConfig,
    FourierFeatures,
    InverseDynamicsConfig,
    InverseDynamicsHead,
    MLPResNetBlock,
    RegressionActionHead,
    RegressionActionHeadConfig,
    stack_images,
    stacked_encoder,
    susie_action_diffusion,
    with_state,
)
from lerobot_videoglue.models.resnet import ResNetConfig

SMALL = ResNetConfig(depth=18, in_channels=6, base_width=8, norm_groups=4)


def fixed_batch(b: int = 4, chunk: int = 4, dim: int = 3):
    generator = torch.Generator().manual_seed(0)
    obs = torch.rand(b, 3, 32, 32, generator=generator)
    goal = torch.rand(b, 3, 32, 32, generator=generator)
    actions = torch.rand(b, chunk, dim, generator=generator) * 1.6 - 0.8
    return obs, goal, actions


def test_diffusion_head_overfits_a_fixed_batch_and_samples_it_back():
    torch.manual_seed(0)
    obs, goal, actions = fixed_batch()
    head = DiffusionActionHead(DiffusionActionHeadConfig(encoder=SMALL, hidden_dim=128, num_blocks=2, dropout=0.0), 3)
    optimizer = torch.optim.Adam(head.parameters(), lr=1e-3)
    losses = []
    for _ in range(300):  # each step sees the batch 4 times (4 noise levels per sample)
        loss = head.loss(obs.repeat(4, 1, 1, 1), goal.repeat(4, 1, 1, 1), actions.repeat(4, 1, 1))
        losses.append(loss.item())
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    assert sum(losses[-50:]) < 0.2 * sum(losses[:50])
    head.eval()
    samples = head.sample(obs, goal, generator=torch.Generator().manual_seed(1))
    assert samples.shape == actions.shape and samples.abs().max() <= 1.0
    assert (samples - actions).abs().mean() < 0.1, (samples - actions).abs().mean()


def test_loss_counts_only_the_actions_that_are_not_padding():
    obs, goal, actions = fixed_batch()
    head = DiffusionActionHead(DiffusionActionHeadConfig(encoder=SMALL, hidden_dim=32, num_blocks=1), 3).eval()
    real = torch.ones(4, 4, dtype=torch.bool)
    real[:, 2:] = False
    real[0] = True
    torch.manual_seed(3)
    loss = head.loss(obs, goal, actions, real)
    torch.manual_seed(3)  # the same timesteps and noise, drawn in the same order
    t = torch.randint(0, head.diffusion.num_timesteps, (4,))
    noise = torch.randn_like(actions)
    with torch.no_grad():
        features = head.encode_condition({"obs": obs, "goal": goal})["features"]
        error = (head(head.diffusion.q_sample(actions, t, noise), t, features) - noise) ** 2
    weights = real.unsqueeze(-1).expand_as(error).float()
    expected = ((error * weights).flatten(1).sum(1) / weights.flatten(1).sum(1)).mean()
    assert torch.allclose(loss, expected, atol=1e-6)


def test_diffusion_head_encodes_images_once_per_sampling_call():
    obs, goal, _ = fixed_batch(b=2)
    head = DiffusionActionHead(DiffusionActionHeadConfig(encoder=SMALL, hidden_dim=32, num_blocks=1), 3).eval()
    calls = []
    head.encoder.register_forward_hook(lambda *_: calls.append(1))
    head.sample(obs, goal)
    assert len(calls) == 1 and head.config.diffusion.num_train_timesteps == 20
    stacked = stack_images(obs, goal)
    assert stacked.shape == (2, 6, 32, 32) and stacked.min() >= -1 and torch.allclose(stacked[:, 3:], goal * 2 - 1)


def test_inverse_dynamics_fits_a_fixed_batch():
    torch.manual_seed(0)
    obs, nxt, actions = fixed_batch()
    head = InverseDynamicsHead(InverseDynamicsConfig(encoder=SMALL, hidden_dim=64, num_blocks=1, dropout=0.0), 3)
    optimizer = torch.optim.Adam(head.parameters(), lr=2e-3)
    for _ in range(150):
        loss = head.loss(obs, nxt, actions[:, 0])
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    head.eval()
    assert (head.predict(obs, nxt) - actions[:, 0]).abs().max() < 0.05
    masked = head.loss(obs, nxt, actions[:, 0] + torch.tensor([[0.0], [0.0], [5.0], [5.0]]),
                       torch.tensor([True, True, False, False]))
    assert masked < 0.01


def square_goals(n: int, generator: torch.Generator) -> tuple[torch.Tensor, torch.Tensor]:
    """Goal images (n, 3, 32, 32) of a white 6x6 square on black at a random place, and its centre (n, 2) in
    [-1, 1] image coordinates (x, y)."""
    corners = torch.randint(0, 27, (n, 2), generator=generator)
    images = torch.zeros(n, 3, 32, 32)
    for image, (x, y) in zip(images, corners.tolist(), strict=True):
        image[:, y:y + 6, x:x + 6] = 1.0
    return images, (corners.float() + 2.5) / 15.5 - 1


def test_regression_head_learns_to_read_its_goal():
    """The chunk to predict is the goal square's centre, the observation is noise: only a head that reads the
    goal image gets below the error of predicting the mean, and its predictions follow the goal on new images."""
    torch.manual_seed(0)
    generator = torch.Generator().manual_seed(0)
    config = RegressionActionHeadConfig(encoder=SMALL, hidden_dim=64, num_blocks=1, dropout=0.0, chunk_size=3)
    head = RegressionActionHead(config, action_dim=2, chunk_size=3)
    optimizer = torch.optim.Adam(head.parameters(), lr=2e-3)
    for _ in range(300):
        goal, centre = square_goals(32, generator)
        loss = head.loss(torch.rand(32, 3, 32, 32, generator=generator), goal, centre[:, None].expand(-1, 3, -1))
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    head.eval()
    goal, centre = square_goals(64, generator)
    predicted = head.sample(torch.rand(64, 3, 32, 32, generator=generator), goal)
    assert predicted.shape == (64, 3, 2) and predicted.abs().max() <= 1.0
    error = (predicted - centre[:, None]).pow(2).mean()
    mean_error = (centre - centre.mean(0)).pow(2).mean()
    assert error < 0.1 * mean_error, (error, mean_error)


def test_regression_loss_is_the_mean_over_each_rows_real_actions():
    obs, goal, actions = fixed_batch()
    config = RegressionActionHeadConfig(encoder=SMALL, hidden_dim=32, num_blocks=1, chunk_size=4)
    head = RegressionActionHead(config, action_dim=3, chunk_size=4).eval()
    real = torch.ones(4, 4, dtype=torch.bool)
    real[1:, 2:] = False
    with torch.no_grad():
        error = (head(obs, goal) - actions).pow(2).mean(-1)
        expected = torch.stack([error[0].mean()] + [error[i, :2].mean() for i in range(1, 4)]).mean()
        moved = actions.clone()
        moved[1:, 2:] += 7.0  # padding: whatever it holds does not count
        assert torch.allclose(head.loss(obs, goal, moved, real), expected, atol=1e-6)
        assert torch.allclose(head.loss(obs, goal, actions), error.mean(), atol=1e-6)


def test_regression_head_samples_with_the_given_copy_clamped_to_the_action_box():
    obs, goal, _ = fixed_batch(b=2)
    config = RegressionActionHeadConfig(encoder=SMALL, hidden_dim=32, num_blocks=1, chunk_size=2)
    head, copy = (RegressionActionHead(config, action_dim=3, chunk_size=2).eval() for _ in range(2))
    with torch.no_grad():
        copy.mlp.net[-1].bias.fill_(5.0)
        copy.mlp.net[-1].weight.zero_()
        assert torch.equal(head.sample(obs, goal, denoiser=copy), torch.ones(2, 2, 3))
        assert torch.equal(head.sample(obs, goal), head(obs, goal).clamp(-1, 1))


def test_a_head_with_a_state_learns_actions_that_only_the_state_explains():
    """The chunk to predict is the state itself, the images are noise: with state_dim the regression head gets far
    below the error of predicting the mean; the diffusion head's condition carries the state."""
    torch.manual_seed(0)
    generator = torch.Generator().manual_seed(0)
    config = RegressionActionHeadConfig(encoder=SMALL, hidden_dim=64, num_blocks=1, dropout=0.0, chunk_size=2)
    head = RegressionActionHead(config, action_dim=3, chunk_size=2, state_dim=3)
    optimizer = torch.optim.Adam(head.parameters(), lr=2e-3)
    for _ in range(200):
        state = torch.rand(32, 3, generator=generator) * 2 - 1
        images = torch.rand(2, 32, 3, 32, 32, generator=generator)
        loss = head.loss(images[0], images[1], state[:, None].expand(-1, 2, -1), state=state)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    head.eval()
    state = torch.rand(64, 3, generator=generator) * 2 - 1
    images = torch.rand(2, 64, 3, 32, 32, generator=generator)
    error = (head.sample(images[0], images[1], state=state) - state[:, None]).pow(2).mean()
    assert error < 0.05 * state.var(0, unbiased=False).mean(), error
    diffusion = DiffusionActionHead(DiffusionActionHeadConfig(encoder=SMALL, hidden_dim=32, num_blocks=1), 3,
                                    state_dim=3).eval()
    condition = diffusion.encode_condition({"obs": images[0, :2], "goal": images[1, :2], "state": state[:2]})
    assert torch.equal(condition["features"][:, -3:], state[:2])
    assert diffusion.sample(images[0, :2], images[1, :2], state=state[:2]).shape == (2, 4, 3)


def test_a_head_refuses_a_missing_or_unexpected_state():
    obs, goal, actions = fixed_batch(b=2)
    config = RegressionActionHeadConfig(encoder=SMALL, hidden_dim=32, num_blocks=1, chunk_size=4)
    with_state = RegressionActionHead(config, action_dim=3, chunk_size=4, state_dim=2)
    without = RegressionActionHead(config, action_dim=3, chunk_size=4)
    for head, state, message in ((with_state, None, "got None"), (with_state, torch.zeros(2, 3), r"got \(2, 3\)"),
                                 (without, torch.zeros(2, 2), "reads no state")):
        with pytest.raises(ValueError, match=message):
            head.loss(obs, goal, actions, state=state)


def test_the_head_configs_and_heads_refuse_bad_sizes_by_name():
    bad_diffusion = [({"encoder": ResNetConfig(depth=18, in_channels=3)}, "in_channels must be 6"),
                     ({"chunk_size": 0}, "chunk_size must be >= 1"), ({"time_features": 0}, "time_features"),
                     ({"time_hidden": 0}, "time_hidden"), ({"hidden_dim": 0}, "hidden_dim"),
                     ({"num_blocks": 0}, "num_blocks"), ({"time_features": 6 + 1}, "even"),
                     ({"dropout": 1.0}, "dropout"), ({"dropout": -0.1}, "dropout")]
    for fields, message in bad_diffusion:
        with pytest.raises(ValueError, match=message):
            DiffusionActionHeadConfig(**fields)
    bad_regression = [({"encoder": ResNetConfig(depth=18, in_channels=3)}, "in_channels must be 6"),
                      ({"hidden_dim": 0}, "hidden_dim"), ({"num_blocks": 0}, "num_blocks"),
                      ({"dropout": 1.0}, "dropout"), ({"dropout": -0.1}, "dropout"), ({"chunk_size": 0}, "chunk_size")]
    for fields, message in bad_regression:
        with pytest.raises(ValueError, match=message):
            RegressionActionHeadConfig(**fields)
        if "chunk_size" not in fields:
            with pytest.raises(ValueError, match=message):
                InverseDynamicsConfig(**fields)
    small = DiffusionActionHeadConfig(encoder=SMALL, hidden_dim=8, num_blocks=1)
    regression = RegressionActionHeadConfig(encoder=SMALL, hidden_dim=8, num_blocks=1)
    for make in (lambda a, s: DiffusionActionHead(small, a, state_dim=s),
                 lambda a, s: RegressionActionHead(regression, a, chunk_size=2, state_dim=s)):
        assert make(1, 0).action_dim == 1  # one action dimension is fine
        for action_dim, state_dim in ((0, 0), (1, -1)):
            with pytest.raises(ValueError, match=r"action_dim (and chunk_size )?must be >= 1 and state_dim >= 0"):
                make(action_dim, state_dim)
    with pytest.raises(ValueError, match="chunk_size must be >= 1"):
        RegressionActionHead(regression, 2, chunk_size=0)
    with pytest.raises(ValueError, match="chunk_size must be >= 1"):
        RegressionActionHead(regression, 2, chunk_size=0, state_dim=1)
    assert RegressionActionHead(regression, 2, chunk_size=1).config is regression


def test_the_action_diffusion_is_susies_and_the_step_features_are_fourier():
    assert dataclasses.asdict(susie_action_diffusion()) == {
        "num_train_timesteps": 20, "schedule": "cosine", "objective": "eps", "min_snr_gamma": None,
        "clip_sample": True, "clip_sample_range": 1.0}
    torch.manual_seed(0)
    features = FourierFeatures(20000)
    assert abs(features.weight.std().item() - 0.2) < 0.005 and features.weight.shape == (10000,)
    x = torch.tensor([[0.0], [0.5], [3.0]])
    angles = 2 * math.pi * x * features.weight
    assert torch.allclose(features(x), torch.cat([angles.cos(), angles.sin()], dim=1))
    head = DiffusionActionHead(DiffusionActionHeadConfig(encoder=SMALL, hidden_dim=8, num_blocks=1), 2)
    assert [type(m) for m in head.time_embed] == [FourierFeatures, torch.nn.Linear, torch.nn.SiLU, torch.nn.Linear]


def test_a_row_with_one_real_action_counts_that_action_alone():
    obs, goal, actions = fixed_batch(b=2)
    config = RegressionActionHeadConfig(encoder=SMALL, hidden_dim=32, num_blocks=1, chunk_size=4)
    head = RegressionActionHead(config, action_dim=3, chunk_size=4).eval()
    real = torch.zeros(2, 4, dtype=torch.bool)
    real[:, 0] = True
    with torch.no_grad():
        error = (head(obs, goal) - actions).pow(2).mean(-1)
        assert torch.allclose(head.loss(obs, goal, actions, real), error[:, 0].mean(), atol=1e-6)
    inverse = InverseDynamicsHead(InverseDynamicsConfig(encoder=SMALL, hidden_dim=32, num_blocks=1), 3).eval()
    with torch.no_grad():
        per_row = (inverse(obs, goal) - actions[:, 0]).pow(2).mean(-1)
        assert inverse.chunk(obs, goal).shape == (2, 1, 3)
        for mask in (torch.tensor([True, True]), torch.tensor([False, True])):
            expected = per_row[mask].mean()
            assert torch.allclose(inverse.loss(obs, goal, actions[:, 0], mask), expected, atol=1e-6)


def test_the_regression_heads_forward_reads_the_state():
    obs, goal, _ = fixed_batch(b=2)
    config = RegressionActionHeadConfig(encoder=SMALL, hidden_dim=32, num_blocks=1, chunk_size=2)
    head = RegressionActionHead(config, action_dim=3, chunk_size=2, state_dim=2).eval()
    state = torch.tensor([[0.5, -0.5], [1.0, 0.0]])
    with torch.no_grad():
        assert torch.equal(head(obs, goal, state), head.chunk(obs, goal, state))
        assert not torch.allclose(head(obs, goal, state), head(obs, goal, -state))


def test_stacking_refuses_unlike_or_non_rgb_images_naming_both_shapes():
    assert stack_images(torch.zeros(2, 3, 8, 8), torch.ones(2, 3, 8, 8)).shape == (2, 6, 8, 8)
    for obs, goal in ((torch.zeros(2, 3, 8, 8), torch.zeros(2, 3, 16, 16)),  # same rank and channels, other size
                      (torch.zeros(2, 4, 8, 8), torch.zeros(2, 4, 8, 8))):  # alike, but not RGB
        message = rf"^obs and goal must both be \(B, 3, H, W\), got {re.escape(str(tuple(obs.shape)))} and " \
                  rf"{re.escape(str(tuple(goal.shape)))}$"
        with pytest.raises(ValueError, match=message):
            stack_images(obs, goal)


def test_the_stacked_encoder_is_susies_resnet34_with_coordinate_channels():
    config = stacked_encoder()
    assert (config.depth, config.in_channels, config.coord_channels) == (34, 6, True)
    assert config.coord_channels is True


def test_the_state_keeps_the_features_dtype_and_errors_name_the_batch():
    features = torch.zeros(2, 5)
    joined = with_state(features, torch.ones(2, 3, dtype=torch.float64), state_dim=3)
    assert joined.dtype == torch.float32 and torch.equal(joined[:, 5:], torch.ones(2, 3))
    with pytest.raises(ValueError, match=r"^this head reads a state of shape \(B=2, 3\), got \(2, 4\)$"):
        with_state(features, torch.ones(2, 4), state_dim=3)
    with pytest.raises(ValueError, match=r"^this head reads no state \(state_dim=0\), but a state was given$"):
        with_state(features, torch.ones(2, 3), state_dim=0)


def test_the_diffusion_denoiser_names_the_chunk_it_expects():
    head = DiffusionActionHead(DiffusionActionHeadConfig(encoder=SMALL, hidden_dim=8, num_blocks=1), 3)
    message = r"^x must be \(B, chunk_size=4, action_dim=3\), got \(2, 3, 3\)$"
    with pytest.raises(ValueError, match=message):
        head(torch.zeros(2, 3, 3), torch.zeros(2), torch.zeros(2, head.encoder.out_dim))


def test_sizes_of_one_are_allowed():
    assert InverseDynamicsConfig(encoder=SMALL, hidden_dim=1, num_blocks=1).hidden_dim == 1
    assert RegressionActionHeadConfig(encoder=SMALL, hidden_dim=8, chunk_size=1).chunk_size == 1


def test_a_residual_block_is_x_plus_linear_silu_linear_of_the_normed_dropped_input():
    torch.manual_seed(0)
    block = MLPResNetBlock(6, dropout=0.5)
    dropout, norm, up, _, down = block.net
    assert [type(m) for m in block.net] == [nn.Dropout, nn.LayerNorm, nn.Linear, nn.SiLU, nn.Linear]
    assert (up.in_features, up.out_features, down.out_features, dropout.p) == (6, 24, 6, 0.5)
    x = torch.randn(8, 6)
    expected = x + down(torch.nn.functional.silu(up(norm(x))))
    assert torch.allclose(block.eval()(x), expected, atol=1e-6)
    assert not torch.allclose(block.train()(x), expected, atol=1e-3)  # training drops inputs


@pytest.mark.parametrize("goal_state_from", ["pair", "goal_image"])
def test_a_goal_state_head_learns_the_displacement_only_the_goal_image_explains(goal_state_from):
    """The goal square's centre is where the goal puts the robot, the observation is noise: trained on the
    displacement, the readout gets far below the error of predicting the mean, on new images. 'pair': the
    displacement is the centre itself (no state); 'goal_image': the current state is random and the displacement is
    the centre minus it, and the reader of the goal image alone learns the centre, whatever the state."""
    torch.manual_seed(0)
    generator = torch.Generator().manual_seed(0)
    reads_goal_image = goal_state_from == "goal_image"
    config = RegressionActionHeadConfig(encoder=SMALL, hidden_dim=32, num_blocks=1, dropout=0.0, chunk_size=1)
    head = RegressionActionHead(config, action_dim=1, chunk_size=1, state_dim=2 if reads_goal_image else 0,
                                goal_state_dim=2, goal_state_weight=1.0, goal_state_from=goal_state_from)
    optimizer = torch.optim.Adam(head.parameters(), lr=2e-3)
    for _ in range(300):
        goal, centre = square_goals(32, generator)
        state = torch.rand(32, 2, generator=generator) * 2 - 1 if reads_goal_image else None
        loss = head.loss(torch.rand(32, 3, 32, 32, generator=generator), goal, torch.zeros(32, 1, 1), state=state,
                         goal_displacement=centre if state is None else centre - state)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
    head.eval()
    goal, centre = square_goals(64, generator)
    with torch.no_grad():
        if reads_goal_image:
            read = head.read_goal_state(goal)
        else:
            read = head.chunk_and_goal_state(torch.rand(64, 3, 32, 32, generator=generator), goal)[1]
    error = (read - centre).pow(2).mean()
    assert error < 0.1 * (centre - centre.mean(0)).pow(2).mean(), error


def test_the_goal_state_loss_adds_its_weighted_error_and_the_mlp_reads_the_prediction():
    obs, goal, actions = fixed_batch(chunk=2)
    config = RegressionActionHeadConfig(encoder=SMALL, hidden_dim=32, num_blocks=1, dropout=0.0, chunk_size=2)
    head = RegressionActionHead(config, action_dim=3, chunk_size=2, state_dim=2, goal_state_dim=2,
                                goal_state_weight=0.5).eval()
    state, target = torch.rand(4, 2) * 2 - 1, torch.rand(4, 2) * 2 - 1
    with torch.no_grad():
        chunk, displacement = head.chunk_and_goal_state(obs, goal, state)
        assert displacement.shape == (4, 2) and torch.equal(head(obs, goal, state), chunk)
        expected = (chunk - actions).pow(2).mean() + 0.5 * (displacement - target).pow(2).mean()
        assert torch.allclose(head.loss(obs, goal, actions, state=state, goal_displacement=target), expected,
                              atol=1e-6)
        head.goal_state.bias.add_(3.0)  # the readout's prediction is an input of the action MLP
        assert not torch.allclose(head(obs, goal, state), chunk)
    without = RegressionActionHead(config, action_dim=3, chunk_size=2)
    assert without.goal_state is None and without.chunk_and_goal_state(obs, goal)[1] is None
    for model, extra in ((head, {}), (without, {"goal_displacement": target})):
        with pytest.raises(ValueError, match="pass goal_displacement exactly when goal_state_dim > 0"):
            model.loss(obs, goal, actions, state=state if model is head else None, **extra)
    with pytest.raises(ValueError, match="goal_state_dim must be >= 0"):
        RegressionActionHead(config, action_dim=3, chunk_size=2, goal_state_dim=-1)
    with torch.no_grad():  # the readout alone, for pairs without actions: its weighted error
        readout = head.goal_state(head.encoder(stack_images(obs, goal)))
        assert torch.allclose(head.goal_state_loss(obs, goal, target), 0.5 * (readout - target).pow(2).mean())
        assert head.goal_state_loss(obs, goal, target.double()).dtype == torch.float32  # the target is cast
        default = RegressionActionHead(config, action_dim=3, chunk_size=2, state_dim=2, goal_state_dim=2).eval()
        readout = default.goal_state(default.encoder(stack_images(obs, goal)))
        assert torch.allclose(default.goal_state_loss(obs, goal, target), (readout - target).pow(2).mean())  # 1.0
    with pytest.raises(ValueError, match="no goal-state readout"):
        without.goal_state_loss(obs, goal, target)


def test_a_goal_image_readers_displacement_is_its_reading_minus_the_state_and_ignores_the_observation():
    obs, goal, actions = fixed_batch(chunk=2)
    config = RegressionActionHeadConfig(encoder=SMALL, hidden_dim=32, num_blocks=1, dropout=0.0, chunk_size=2)
    head = RegressionActionHead(config, action_dim=3, chunk_size=2, state_dim=2, goal_state_dim=2,
                                goal_state_weight=0.5, goal_state_from="goal_image").eval()
    assert head.goal_state is None and head.goal_reader[0].config.in_channels == 3
    state, target = torch.rand(4, 2) * 2 - 1, torch.rand(4, 2) * 2 - 1
    with torch.no_grad():
        chunk, displacement = head.chunk_and_goal_state(obs, goal, state)
        assert torch.allclose(displacement, head.read_goal_state(goal) - state)
        assert torch.allclose(head.chunk_and_goal_state(torch.rand(4, 3, 32, 32), goal, state)[1], displacement)
        assert torch.allclose(head.read_goal_state(goal), head.goal_reader(goal * 2 - 1))
        expected = (chunk - actions).pow(2).mean() + 0.5 * (displacement - target).pow(2).mean()
        assert torch.allclose(head.loss(obs, goal, actions, state=state, goal_displacement=target), expected,
                              atol=1e-6)
        head.goal_reader[1].bias.add_(3.0)  # the reading is an input of the action MLP
        assert not torch.allclose(head(obs, goal, state), chunk)
    with pytest.raises(ValueError, match=r"^this head has no goal-state readout of the pair \(goal_state_dim=0, or "
                       r"goal_state_from='goal_image'\)$"):
        head.goal_state_loss(obs, goal, target)
    with torch.no_grad():  # a float64 state is read as the images' dtype
        assert head.chunk_and_goal_state(obs, goal, state.double())[1].dtype == torch.float32
    with pytest.raises(ValueError, match=r"reads a state of shape \(B=4, 2\), got None"):
        head.chunk_and_goal_state(obs, goal)
    pair = RegressionActionHead(config, action_dim=3, chunk_size=2, state_dim=2, goal_state_dim=2)
    with pytest.raises(ValueError, match=r"^this head reads no state from the goal image \(goal_state_from='pair'\)$"):
        pair.read_goal_state(goal)
    RegressionActionHead(config, action_dim=3, chunk_size=2, state_dim=1, goal_state_dim=1,
                         goal_state_from="goal_image")  # the smallest state it can read
    for state_dim, goal_state_dim in ((0, 2), (2, 0), (3, 2), (0, 0)):
        with pytest.raises(ValueError, match=r"^goal_state_from='goal_image' predicts the goal's own state and "
                           r"subtracts the current one: it needs state_dim == goal_state_dim > 0, got "):
            RegressionActionHead(config, action_dim=3, chunk_size=2, state_dim=state_dim,
                                 goal_state_dim=goal_state_dim, goal_state_from="goal_image")
    with pytest.raises(ValueError, match=r"goal_state_from must be one of \('pair', 'goal_image'\), got 'obs'"):
        RegressionActionHead(config, action_dim=3, chunk_size=2, goal_state_from="obs")


def test_image_dropout_hides_a_share_of_rows_image_features_from_the_mlp_in_training_only():
    config = RegressionActionHeadConfig(encoder=SMALL, hidden_dim=32, num_blocks=1, dropout=0.0, chunk_size=2,
                                        image_dropout=0.25)
    head = RegressionActionHead(config, action_dim=3, chunk_size=2, state_dim=2, goal_state_dim=2,
                                goal_state_weight=1.0, image_dropout=0.25)
    seen = []
    head.mlp.register_forward_pre_hook(lambda module, args: seen.append(args[0].detach()))
    obs, goal = torch.rand(48, 3, 32, 32), torch.rand(48, 3, 32, 32)  # 48 rows: not the encoder's width
    state = torch.rand(48, 2) * 2 - 1
    torch.manual_seed(0)
    _, displacement = head.chunk_and_goal_state(obs, goal, state)
    width = head.encoder.out_dim
    assert width != 48
    hidden = (seen[0][:, :width] == 0).all(dim=1)
    torch.manual_seed(0)
    assert torch.equal(hidden, torch.rand(48) < 0.25)  # the rows of the first draw below the share
    assert 4 <= int(hidden.sum()) <= 20  # about a quarter of the rows
    assert torch.equal(seen[0][:, width:width + 2], state) and torch.equal(seen[0][:, width + 2:], displacement)
    head.eval()
    _, kept = head.chunk_and_goal_state(obs, goal, state)
    assert not (seen[1][:, :width] == 0).all(dim=1).any() and torch.allclose(kept, displacement, atol=1e-6)
    assert torch.allclose(seen[1][~hidden], seen[0][~hidden], atol=1e-6)  # the other rows are untouched
    with pytest.raises(ValueError, match=r"^image_dropout hides the image features from the action MLP: it needs a "
                       r"state to act from \(state_dim > 0\)$"):
        RegressionActionHead(config, action_dim=3, chunk_size=2, image_dropout=0.5)
    with pytest.raises(ValueError, match=r"image_dropout must be in \[0, 1\), got 1.0"):
        RegressionActionHeadConfig(image_dropout=1.0)
