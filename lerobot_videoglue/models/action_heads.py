"""Goal-conditioned low-level action heads: SuSIE's diffusion policy and an inverse-dynamics model.

Both read the current image and a goal image (B, 3, H, W) in [0, 1], stacked on channels (obs || goal, 6 channels,
scaled to [-1, 1]) into one ResNet with coordinate channels (SuSIE's "early goal concat"), and work on actions
normalised to [-1, 1] (the caller normalises).

`DiffusionActionHead` (SuSIE `gc_ddpm_bc`): learnable Fourier features of the diffusion step (32) -> MLP (64, 32),
concatenated with the image features and the flattened noisy chunk of `chunk_size` actions, -> an MLP-ResNet
(3 blocks of width 256: dropout 0.1 -> LayerNorm -> Linear 1024 -> SiLU -> Linear 256, residual) -> SiLU ->
Linear to the chunk's noise. The diffusion itself (20 DDPM steps, cosine schedule, eps-prediction, samples
clipped to the action box) is the shared `GaussianDiffusion`; the head follows its denoiser protocol and encodes
the images once per sampling call (`encode_condition`).

Both goal-conditioned heads optionally read a robot state vector (B, state_dim), normalised by the caller,
concatenated to the image features (`state_dim=0`: images only, as SuSIE).

`RegressionActionHead`: the same encoder and an MLP-ResNet regressing the chunk directly (masked MSE), with the
diffusion head's `loss` / `sample` interface. Not SuSIE's: a measured deviation for small compute
(`benchmarks/lowlevel_fit.py`: on the suite's demos it fits its training actions in far fewer steps); a
deterministic expert's demos are unimodal, which is where a mean-squared error loses nothing.

With `goal_state_dim > 0` the regression head also reads where the goal puts the robot: a linear readout of the
image features predicts the goal frame's state minus the current one (B, goal_state_dim, normalised units), trained
by MSE against the dataset's states (`loss(goal_displacement=...)`), and the prediction joins the MLP-ResNet's input.
At acting time only images are needed. Not SuSIE's: an auxiliary target that makes the features read the goal image
(a low level that ignores its goal still fits on-path demos), measured in `benchmarks/oracle_subgoals.py`.
With `goal_state_from="goal_image"` the prediction comes instead from the goal image alone: a second ResNet (the
encoder's config on 3 channels) and a linear layer read the goal frame's own state (normalised), and the
displacement is that minus the current state, so the reading cannot depend on where the observation is (off the
demos' path the pair's features are unfamiliar, the goal frame is not); it needs the state (`state_dim ==
goal_state_dim`).

`image_dropout` (regression head, training only) zeroes the image features of that share of rows before the action
MLP (the goal-state readout still reads them), so that the MLP learns to act from the state and the goal's
displacement as well: off the demos' path the image features are unfamiliar and the displacement is what is left.
Not SuSIE's; measured in `benchmarks/oracle_subgoals.py`.

`InverseDynamicsHead` (UniPi's low level): the regression head with a chunk of one, (s_t, s_{t+1}) -> a_t, for
plans made of consecutive frames.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any, Literal, get_args

import torch
from torch import Tensor, nn

from lerobot_videoglue.models.diffusion import DiffusionConfig, GaussianDiffusion
from lerobot_videoglue.models.resnet import ResNet, ResNetConfig


def susie_action_diffusion() -> DiffusionConfig:
    """SuSIE's low-level diffusion: 20 steps, cosine schedule, eps-prediction, unweighted MSE, samples clipped to
    [-1, 1] (the normalised action box)."""
    return DiffusionConfig(num_train_timesteps=20, schedule="cosine", objective="eps", min_snr_gamma=None,
                           clip_sample=True, clip_sample_range=1.0)


GoalStateSource = Literal["pair", "goal_image"]
GOAL_STATE_SOURCES: tuple[GoalStateSource, ...] = get_args(GoalStateSource)


def stacked_encoder() -> ResNetConfig:
    """SuSIE's `resnetv1-34-bridge` on obs || goal: ResNet-34, GroupNorm(4), coordinate channels, 6 input channels."""
    return ResNetConfig(depth=34, in_channels=6, coord_channels=True)


@dataclass
class DiffusionActionHeadConfig:
    """encoder: ResNet over obs || goal (in_channels 6). chunk_size: actions predicted per call (SuSIE: 4).
    time_features: learnable Fourier features of the step (32); time_hidden: the MLP's hidden width (64), its
    output is time_features wide. hidden_dim, num_blocks, dropout: the MLP-ResNet (256, 3, 0.1).
    diffusion: the action diffusion (SuSIE: 20 DDPM steps, cosine, eps)."""

    encoder: ResNetConfig = field(default_factory=stacked_encoder)
    chunk_size: int = 4
    time_features: int = 32
    time_hidden: int = 64
    hidden_dim: int = 256
    num_blocks: int = 3
    dropout: float = 0.1
    diffusion: DiffusionConfig = field(default_factory=susie_action_diffusion)

    def __post_init__(self) -> None:
        if self.encoder.in_channels != 6:
            raise ValueError(f"the action head stacks obs and goal: encoder.in_channels must be 6, "
                             f"got {self.encoder.in_channels}")
        for name in ("chunk_size", "time_features", "time_hidden", "hidden_dim", "num_blocks"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1, got {getattr(self, name)}")
        if self.time_features % 2:
            raise ValueError(f"time_features must be even (cos and sin halves), got {self.time_features}")
        if not 0.0 <= self.dropout < 1.0:
            raise ValueError(f"dropout must be in [0, 1), got {self.dropout}")


@dataclass
class InverseDynamicsConfig:
    """encoder: ResNet over s_t || s_{t+1} (in_channels 6); hidden_dim, num_blocks, dropout: the MLP-ResNet."""

    encoder: ResNetConfig = field(default_factory=stacked_encoder)
    hidden_dim: int = 256
    num_blocks: int = 3
    dropout: float = 0.1

    def __post_init__(self) -> None:
        if self.encoder.in_channels != 6:
            raise ValueError(f"inverse dynamics stacks two frames: encoder.in_channels must be 6, "
                             f"got {self.encoder.in_channels}")
        if self.hidden_dim < 1 or self.num_blocks < 1:
            raise ValueError(f"hidden_dim and num_blocks must be >= 1, got {self.hidden_dim}, {self.num_blocks}")
        if not 0.0 <= self.dropout < 1.0:
            raise ValueError(f"dropout must be in [0, 1), got {self.dropout}")


@dataclass
class RegressionActionHeadConfig(InverseDynamicsConfig):
    """The goal-conditioned regression head: `InverseDynamicsConfig`'s encoder and MLP-ResNet, and chunk_size
    actions predicted per call (4, as SuSIE's diffusion head). image_dropout: the share of training rows whose image
    features the action MLP does not see (zeroed; the goal-state readout still reads them), so that it learns to act
    from the state and the goal's displacement too (0: off, as SuSIE; needs a state input)."""

    chunk_size: int = 4
    image_dropout: float = 0.0

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.chunk_size < 1:
            raise ValueError(f"chunk_size must be >= 1, got {self.chunk_size}")
        if not 0.0 <= self.image_dropout < 1.0:
            raise ValueError(f"image_dropout must be in [0, 1), got {self.image_dropout}")


def stack_images(obs: Tensor, goal: Tensor) -> Tensor:
    """(B, 3, H, W) obs and goal in [0, 1] -> (B, 6, H, W) in [-1, 1]."""
    if obs.shape != goal.shape or obs.ndim != 4 or obs.shape[1] != 3:
        raise ValueError(f"obs and goal must both be (B, 3, H, W), got {tuple(obs.shape)} and {tuple(goal.shape)}")
    return torch.cat([obs, goal], dim=1) * 2 - 1


def with_state(features: Tensor, state: Tensor | None, state_dim: int) -> Tensor:
    """Image features (B, F) followed by the state (B, state_dim); the features alone when state_dim is 0."""
    if state_dim == 0:
        if state is not None:
            raise ValueError("this head reads no state (state_dim=0), but a state was given")
        return features
    if state is None or state.shape != (features.shape[0], state_dim):
        got = None if state is None else tuple(state.shape)
        raise ValueError(f"this head reads a state of shape (B={features.shape[0]}, {state_dim}), got {got}")
    return torch.cat([features, state.to(features.dtype)], dim=-1)


def _mean_squared(predicted: Tensor, target: Tensor) -> Tensor:
    return (predicted - target.to(predicted.dtype)).pow(2).mean()


class FourierFeatures(nn.Module):
    """(B, 1) scalars -> (B, dim) [cos(2 pi x W), sin(2 pi x W)] with a learnable (dim / 2,) frequency vector
    W ~ N(0, 0.2^2) (jaxrl_m's learnable Fourier features)."""

    def __init__(self, dim: int):
        super().__init__()
        self.weight = nn.Parameter(torch.randn(dim // 2) * 0.2)

    def forward(self, x: Tensor) -> Tensor:
        angles = 2 * math.pi * x * self.weight
        return torch.cat([angles.cos(), angles.sin()], dim=-1)


class MLPResNetBlock(nn.Module):
    """x + Linear(SiLU(Linear_4x(LayerNorm(dropout(x)))))."""

    def __init__(self, dim: int, dropout: float):
        super().__init__()
        self.net = nn.Sequential(nn.Dropout(dropout), nn.LayerNorm(dim), nn.Linear(dim, 4 * dim), nn.SiLU(),
                                 nn.Linear(4 * dim, dim))

    def forward(self, x: Tensor) -> Tensor:
        return x + self.net(x)


class MLPResNet(nn.Module):
    """(B, in_dim) -> Linear(hidden) -> num_blocks residual blocks -> SiLU -> Linear -> (B, out_dim)."""

    def __init__(self, in_dim: int, out_dim: int, hidden_dim: int, num_blocks: int, dropout: float):
        super().__init__()
        self.net = nn.Sequential(nn.Linear(in_dim, hidden_dim),
                                 *(MLPResNetBlock(hidden_dim, dropout) for _ in range(num_blocks)),
                                 nn.SiLU(), nn.Linear(hidden_dim, out_dim))

    def forward(self, x: Tensor) -> Tensor:
        return self.net(x)


class DiffusionActionHead(nn.Module):
    """Goal-conditioned diffusion over a chunk of normalised actions (B, chunk_size, action_dim) in [-1, 1].

    As a denoiser: forward(x_t (B, chunk, A), t (B,), features (B, F)) -> predicted noise (B, chunk, A), and
    `encode_condition({"obs", "goal"[, "state"]}) -> {"features"}` runs the ResNet once per sampling call.
    """

    def __init__(self, config: DiffusionActionHeadConfig, action_dim: int, state_dim: int = 0):
        super().__init__()
        if action_dim < 1 or state_dim < 0:
            raise ValueError(f"action_dim must be >= 1 and state_dim >= 0, got {action_dim} and {state_dim}")
        self.config = config
        self.action_dim = action_dim
        self.state_dim = state_dim
        c = config
        self.encoder = ResNet(c.encoder)
        self.time_embed = nn.Sequential(FourierFeatures(c.time_features), nn.Linear(c.time_features, c.time_hidden),
                                        nn.SiLU(), nn.Linear(c.time_hidden, c.time_features))
        flat = c.chunk_size * action_dim
        self.score = MLPResNet(self.encoder.out_dim + state_dim + c.time_features + flat, flat, c.hidden_dim,
                               c.num_blocks, c.dropout)
        self.diffusion = GaussianDiffusion(c.diffusion)

    def encode_condition(self, model_kwargs: dict[str, Any]) -> dict[str, Any]:
        """{"obs", "goal"} images (B, 3, H, W) in [0, 1] and the optional "state" (B, state_dim) -> {"features":
        (B, F)}; other entries pass through."""
        kwargs = dict(model_kwargs)
        obs, goal, state = kwargs.pop("obs"), kwargs.pop("goal"), kwargs.pop("state", None)
        return {**kwargs, "features": with_state(self.encoder(stack_images(obs, goal)), state, self.state_dim)}

    def forward(self, x: Tensor, t: Tensor, features: Tensor) -> Tensor:
        b = x.shape[0]
        if x.shape[1:] != (self.config.chunk_size, self.action_dim):
            raise ValueError(f"x must be (B, chunk_size={self.config.chunk_size}, action_dim={self.action_dim}), "
                             f"got {tuple(x.shape)}")
        time = self.time_embed(t.float().view(b, 1))
        out = self.score(torch.cat([features, time, x.reshape(b, -1)], dim=-1))
        return out.view_as(x)

    def loss(self, obs: Tensor, goal: Tensor, actions: Tensor, mask: Tensor | None = None,
             state: Tensor | None = None) -> Tensor:
        """Scalar eps-MSE. obs, goal: (B, 3, H, W) in [0, 1]; actions: (B, chunk, A) normalised to [-1, 1];
        mask: optional (B, chunk) bool, True where the action is real (not padding past the episode's end);
        state: (B, state_dim) when the head reads one."""
        features = self.encode_condition({"obs": obs, "goal": goal, "state": state})
        weights = None if mask is None else mask.unsqueeze(-1)
        return self.diffusion.training_loss(self, actions, features, mask=weights)

    @torch.no_grad()
    def sample(self, obs: Tensor, goal: Tensor, denoiser: nn.Module | None = None,
               generator: torch.Generator | None = None, state: Tensor | None = None) -> Tensor:
        """(B, chunk, A) normalised actions by ancestral DDPM (all diffusion steps); `denoiser` replaces this
        head (pass the EMA copy)."""
        shape = (obs.shape[0], self.config.chunk_size, self.action_dim)
        return self.diffusion.sample(self if denoiser is None else denoiser, shape,
                                     {"obs": obs, "goal": goal, "state": state}, sampler="ddpm", generator=generator)


class RegressionActionHead(nn.Module):
    """(obs, goal) images (B, 3, H, W) in [0, 1] and the optional state (B, state_dim) -> a chunk of normalised
    actions (B, chunk_size, A) by MSE; with `goal_state_dim`, also the goal's state displacement (module doc),
    its MSE weighted by `goal_state_weight` in `loss`, read from the pair's features or, with
    `goal_state_from="goal_image"`, from the goal image alone (`goal_reader`)."""

    def __init__(self, config: InverseDynamicsConfig, action_dim: int, chunk_size: int, state_dim: int = 0,
                 goal_state_dim: int = 0, goal_state_weight: float = 1.0, goal_state_from: GoalStateSource = "pair",
                 image_dropout: float = 0.0):
        super().__init__()
        if action_dim < 1 or chunk_size < 1 or state_dim < 0:
            raise ValueError(f"action_dim and chunk_size must be >= 1 and state_dim >= 0, got {action_dim}, "
                             f"{chunk_size} and {state_dim}")
        if goal_state_dim < 0:
            raise ValueError(f"goal_state_dim must be >= 0, got {goal_state_dim}")
        if goal_state_from not in GOAL_STATE_SOURCES:
            raise ValueError(f"goal_state_from must be one of {GOAL_STATE_SOURCES}, got {goal_state_from!r}")
        reads_goal_image = goal_state_from == "goal_image"
        if reads_goal_image and not 0 < goal_state_dim == state_dim:
            raise ValueError("goal_state_from='goal_image' predicts the goal's own state and subtracts the current "
                             f"one: it needs state_dim == goal_state_dim > 0, got {state_dim} and {goal_state_dim}")
        if image_dropout and not state_dim:
            raise ValueError("image_dropout hides the image features from the action MLP: it needs a state to act "
                             "from (state_dim > 0)")
        self.config = config
        self.action_dim = action_dim
        self.chunk_size = chunk_size
        self.state_dim = state_dim
        self.goal_state_dim = goal_state_dim
        self.goal_state_weight = goal_state_weight
        self.image_dropout = image_dropout
        self.encoder = ResNet(config.encoder)
        self.goal_state = (nn.Linear(self.encoder.out_dim, goal_state_dim)
                           if goal_state_dim and not reads_goal_image else None)
        self.goal_reader = None
        if reads_goal_image:
            reader = ResNet(replace(config.encoder, in_channels=3))
            self.goal_reader = nn.Sequential(reader, nn.Linear(reader.out_dim, goal_state_dim))
        self.mlp = MLPResNet(self.encoder.out_dim + state_dim + goal_state_dim, chunk_size * action_dim,
                             config.hidden_dim, config.num_blocks, config.dropout)

    def chunk_and_goal_state(self, obs: Tensor, goal: Tensor,
                             state: Tensor | None = None) -> tuple[Tensor, Tensor | None]:
        """The chunk (B, chunk_size, A), unclamped, and the predicted goal displacement (B, goal_state_dim) (None
        without `goal_state_dim`)."""
        image = self.encoder(stack_images(obs, goal))
        seen = image  # what the action MLP reads of the images
        if self.training and self.image_dropout:
            seen = image * (torch.rand(image.shape[0], 1, device=image.device) >= self.image_dropout)
        features = with_state(seen, state, self.state_dim)
        displacement = None if self.goal_state is None else self.goal_state(image)
        if self.goal_reader is not None:
            displacement = self.read_goal_state(goal) - state.to(image.dtype)
        if displacement is not None:
            features = torch.cat([features, displacement], dim=-1)
        return self.mlp(features).view(-1, self.chunk_size, self.action_dim), displacement

    def read_goal_state(self, goal: Tensor) -> Tensor:
        """`goal_state_from="goal_image"`: the goal frame's own normalised state (B, goal_state_dim) from its image
        (B, 3, H, W) in [0, 1] alone."""
        if self.goal_reader is None:
            raise ValueError("this head reads no state from the goal image (goal_state_from='pair')")
        return self.goal_reader(goal * 2 - 1)

    def chunk(self, obs: Tensor, goal: Tensor, state: Tensor | None = None) -> Tensor:
        """(B, chunk_size, A), unclamped."""
        return self.chunk_and_goal_state(obs, goal, state)[0]

    def forward(self, obs: Tensor, goal: Tensor, state: Tensor | None = None) -> Tensor:
        return self.chunk(obs, goal, state)

    def loss(self, obs: Tensor, goal: Tensor, actions: Tensor, mask: Tensor | None = None,
             state: Tensor | None = None, goal_displacement: Tensor | None = None) -> Tensor:
        """Scalar MSE. actions: (B, chunk, A) normalised; mask: optional (B, chunk) bool, True where the action
        is real; each row's error is averaged over its real actions, as the diffusion head's; state: (B,
        state_dim) when the head reads one; goal_displacement: (B, goal_state_dim), the goal's state minus the
        current one (normalised), required with `goal_state_dim`, its MSE added with weight `goal_state_weight`."""
        if (goal_displacement is None) != (self.goal_state_dim == 0):
            raise ValueError(f"this head predicts a goal displacement of width {self.goal_state_dim}: pass "
                             "goal_displacement exactly when goal_state_dim > 0")
        chunk, displacement = self.chunk_and_goal_state(obs, goal, state)
        errors = (chunk - actions).pow(2).mean(dim=-1)
        if mask is None:
            loss = errors.mean()
        else:
            weights = mask.to(errors.dtype)
            loss = ((errors * weights).sum(dim=1) / weights.sum(dim=1).clamp(min=1.0)).mean()
        if displacement is None:
            return loss
        return loss + self.goal_state_weight * _mean_squared(displacement, goal_displacement)

    def goal_state_loss(self, obs: Tensor, goal: Tensor, goal_displacement: Tensor) -> Tensor:
        """The readout's weighted MSE alone, for pairs whose actions are unknown (an observation and another
        row's goal): images (B, 3, H, W) in [0, 1], goal_displacement (B, goal_state_dim) normalised."""
        if self.goal_state is None:
            raise ValueError("this head has no goal-state readout of the pair (goal_state_dim=0, or "
                             "goal_state_from='goal_image')")
        predicted = self.goal_state(self.encoder(stack_images(obs, goal)))
        return self.goal_state_weight * _mean_squared(predicted, goal_displacement)

    @torch.no_grad()
    def sample(self, obs: Tensor, goal: Tensor, denoiser: nn.Module | None = None,
               generator: torch.Generator | None = None, state: Tensor | None = None) -> Tensor:
        """(B, chunk, A) normalised actions clamped to [-1, 1]; `denoiser` replaces this head (pass the EMA copy),
        `generator` is unused (the head is deterministic), both as in `DiffusionActionHead.sample`."""
        return (self if denoiser is None else denoiser).chunk(obs, goal, state).clamp(-1.0, 1.0)


class InverseDynamicsHead(RegressionActionHead):
    """(s_t, s_{t+1}) images (B, 3, H, W) in [0, 1] -> a_t (B, action_dim), normalised to [-1, 1]."""

    def __init__(self, config: InverseDynamicsConfig, action_dim: int):
        super().__init__(config, action_dim, chunk_size=1)

    def forward(self, obs: Tensor, next_obs: Tensor) -> Tensor:
        return self.chunk(obs, next_obs)[:, 0]

    def loss(self, obs: Tensor, next_obs: Tensor, action: Tensor, mask: Tensor | None = None) -> Tensor:
        """Scalar MSE. action: (B, A) normalised; mask: optional (B,) bool, True where next_obs is a real frame."""
        errors = (self(obs, next_obs) - action).pow(2).mean(dim=-1)
        if mask is None:
            return errors.mean()
        weights = mask.to(errors.dtype)
        return (errors * weights).sum() / weights.sum().clamp(min=1.0)

    @torch.no_grad()
    def predict(self, obs: Tensor, next_obs: Tensor) -> Tensor:
        """(B, A) normalised actions, clamped to [-1, 1]."""
        return self(obs, next_obs).clamp(-1.0, 1.0)
