"""The three parts of VideoGlue as modules: each builds its model from its part config (`SubgoalConfig`,
`LowLevelConfig`, `ClassifierConfig`) and the policy's mode, computes its training loss on a `FrameWindow`, and
exposes what acting needs. Every part policy and the composite hold them under the same attribute names
(`subgoal`, `lowlevel`, `classifier`), so a part's weights move between their checkpoints by state-dict prefix.

Images enter every method in [0, 1] at any size; each part resizes them to its own `image_size`.
"""

import functools
from collections.abc import Iterator, Sequence
from typing import Any

import torch
from torch import Tensor, nn

from lerobot_videoglue.augment import augment_pair
from lerobot_videoglue.models.action_heads import DiffusionActionHead, InverseDynamicsHead, RegressionActionHead
from lerobot_videoglue.models.diffusion import EMA
from lerobot_videoglue.models.progress_classifier import (
    PAIR_KINDS,
    POSITIVE,
    ProgressClassifier,
    build_classifier_batch,
    classifier_loss,
)
from lerobot_videoglue.models.text import TextEncoder, make_text_encoder
from lerobot_videoglue.models.video_generator import VideoGenerator, from_diffusion_space, to_diffusion_space
from lerobot_videoglue.policies.resize import resize
from lerobot_videoglue.policies.videoglue.configuration_videoglue import (
    ClassifierConfig,
    LowLevelConfig,
    Mode,
    SubgoalConfig,
)
from lerobot_videoglue.policies.videoglue.frames import FrameWindow

Logs = dict[str, float]


@functools.cache
def shared_text_encoder(name: str) -> TextEncoder:
    """One frozen encoder (and its cache of embeddings) per name and process, shared by every part and policy."""
    return make_text_encoder(name)


def index_texts(texts: Sequence[str]) -> Tensor:
    """(B,) long ids, equal where the strings are equal."""
    ids: dict[str, int] = {}
    return torch.tensor([ids.setdefault(t, len(ids)) for t in texts])


def min_max(width: int, stats: dict[str, Any] | None) -> tuple[Tensor, Tensor]:
    """(width,) low and high of a feature from its statistics ({"min", "max"}), or -1 and 1 without them."""
    if stats is None:
        return -torch.ones(width), torch.ones(width)
    return (torch.as_tensor(stats["min"], dtype=torch.float32).reshape(width),
            torch.as_tensor(stats["max"], dtype=torch.float32).reshape(width))


def to_unit_box(values: Tensor, low: Tensor, high: Tensor) -> Tensor:
    """2 (v - low) / (high - low) - 1, clamped to [-1, 1]."""
    span = (high - low).clamp(min=1e-8)
    return (2 * (values - low) / span - 1).clamp(-1.0, 1.0)


class PartModule(nn.Module):
    """What every part shares: its part config, the policy's mode, the image size it works at, the module the
    optimiser trains (`trained`) and, when it has one, the EMA copy that follows it (`ema`)."""

    part: str
    config: SubgoalConfig | LowLevelConfig | ClassifierConfig
    mode: Mode

    @property
    def image_size(self) -> tuple[int, int]:
        return tuple(self.config.image_size)

    def training_parameters(self) -> Iterator[nn.Parameter]:
        return self.trained.parameters()

    def update_ema(self) -> None:
        """After an optimiser step (the classifier keeps no EMA: GHIL-Glue scores with the trained weights)."""
        ema = getattr(self, "ema", None)
        if ema is not None:
            ema.update(self.trained)


class SubgoalPart(PartModule):
    """The subgoal generator: an image `horizon` ahead (susie) or the next `video_frames - 1` frames (unipi),
    given the current frame and the instruction; sampled with the EMA weights."""

    def __init__(self, config: SubgoalConfig, mode: Mode, text_encoder: TextEncoder):
        super().__init__()
        if config.unet.text_pooling != "none":
            config.unet.cond_dim = text_encoder.dim
        self.config, self.mode = config, mode
        self.generator = VideoGenerator(config.unet, config.diffusion, text_encoder, config.cond_range)
        self.ema = EMA(self.generator.unet, decay=config.ema_decay, update_every=1)

    part = "subgoal"

    @property
    def trained(self) -> nn.Module:
        return self.generator.unet

    def loss(self, window: FrameWindow, texts: Sequence[str]) -> tuple[Tensor, Logs]:
        c = self.config
        current = resize(window.at(0), self.image_size)
        if self.mode == "susie":
            target = resize(window.at(c.horizon), self.image_size).unsqueeze(2)
        else:
            future = window.span(range(1, c.video_frames))
            b, t = future.shape[:2]
            target = resize(future.flatten(0, 1), self.image_size).unflatten(0, (b, t)).transpose(1, 2)
        loss = self.generator.loss(current, to_diffusion_space(target), texts)
        return loss, {"subgoal_loss": loss.item()}

    @torch.no_grad()
    def sample(self, current: Tensor, texts: Sequence[str], num_samples: int,
               generator: torch.Generator | None = None) -> Tensor:
        """K = num_samples candidates per row in one batched sampler call: (B, K, 3, T, h, w) in [0, 1], T = 1
        (susie) or video_frames - 1 (unipi), at the generator's image size."""
        c = self.config
        samples = self.generator.sample(resize(current, self.image_size), texts, num_samples=num_samples,
                                        sampler=c.sampler, steps=c.sampling_steps,
                                        guidance_weight=c.guidance_weight, denoiser=self.ema.model,
                                        generator=generator)
        return from_diffusion_space(samples).unflatten(0, (current.shape[0], num_samples))


class LowLevelPart(PartModule):
    """The goal-conditioned low level with its action normalisation: SuSIE's diffusion head (or the regression
    head, `action_head`) over chunks (susie) or inverse dynamics (unipi); acts with the EMA weights.

    action_low, action_high: (A,) buffers, the training actions' per-dimension min and max ('min_max'; saved with
    the weights) or -1 and 1 ('none'); normalised = 2 (a - low) / (high - low) - 1.
    state_low, state_high: (S,) buffers with `state_input`, the training states' min and max, the same way.
    """

    def __init__(self, config: LowLevelConfig, mode: Mode, action_stats: dict[str, Any] | None = None,
                 state_stats: dict[str, Any] | None = None):
        super().__init__()
        if config.action_dim is None:
            raise ValueError("the low level needs lowlevel.action_dim: train it on a dataset with `action`")
        if config.state_input and config.state_dim is None:
            raise ValueError("lowlevel.state_input needs lowlevel.state_dim: train it on a dataset with "
                             "`observation.state`")
        self.config, self.mode = config, mode
        dim = config.action_dim
        state_dim = config.state_dim if config.state_input else 0
        if mode == "susie" and config.action_head == "diffusion":
            self.head: nn.Module = DiffusionActionHead(config.diffusion_head, dim, state_dim)
        elif mode == "susie":
            self.head = RegressionActionHead(config.regression_head, dim, config.regression_head.chunk_size,
                                             state_dim, state_dim if config.goal_state_weight else 0,
                                             config.goal_state_weight, config.goal_state_from,
                                             config.regression_head.image_dropout)
        else:
            self.head = InverseDynamicsHead(config.inverse_dynamics, dim)
        self.ema = EMA(self.head, decay=config.ema_decay, update_every=1)
        for name, width, stats in (("action", dim, action_stats), ("state", state_dim, state_stats)):
            if width:
                low, high = min_max(width, stats if config.action_normalization == "min_max" else None)
                self.register_buffer(f"{name}_low", low)
                self.register_buffer(f"{name}_high", high)

    part = "lowlevel"

    @property
    def trained(self) -> nn.Module:
        return self.head

    def normalize(self, actions: Tensor) -> Tensor:
        return to_unit_box(actions, self.action_low, self.action_high)

    def normalize_state(self, state: Tensor | None) -> Tensor | None:
        """(B, S) normalised states for a head that reads them (None otherwise); a missing state raises a
        KeyError naming `observation.state`."""
        if not self.config.state_input:
            return None
        if state is None:
            raise KeyError("the low level reads observation.state (lowlevel.state_input), which the batch lacks")
        return to_unit_box(state.float(), self.state_low, self.state_high)

    def unnormalize(self, actions: Tensor) -> Tensor:
        return (actions + 1) / 2 * (self.action_high - self.action_low) + self.action_low

    def augment(self, obs: Tensor, goal: Tensor) -> tuple[Tensor, Tensor]:
        c = self.config
        return augment_pair(resize(obs, self.image_size), resize(goal, self.image_size), c.augment, desync=c.desync_aug)

    def training_states(self, window: FrameWindow, state: Tensor | None,
                        drawn: Tensor) -> tuple[Tensor | None, Tensor | None]:
        """The normalised current state (B, S) the head reads (None without `state_input`) and, with
        `goal_state_weight`, the goal's normalised state minus it (B, S), from a state (B, S) at offset 0 or
        (B, T, S) at the window's offsets; `drawn` (B,) are the goals' offsets."""
        needs_goal = self.config.goal_state_weight > 0
        if state is not None and state.ndim == 3:
            if state.shape[1] != len(window.offsets):
                raise ValueError(f"observation.state must be (B, T={len(window.offsets)}, S) at the camera's offsets "
                                 f"{window.offsets}, got {tuple(state.shape)}")
            columns = torch.tensor([window.column(int(o)) for o in drawn], device=state.device)
            goal_state = state[torch.arange(state.shape[0], device=state.device), columns]
            state = state[:, window.column(0)]
        elif needs_goal:
            raise ValueError("lowlevel.goal_state_weight learns the goal's state: the batch needs observation.state "
                             f"(B, T, S) at the camera's offsets {window.offsets} (lerobot-train decodes them from "
                             "the config's delta_timestamps)")
        current = self.normalize_state(state)
        if not needs_goal:
            return current, None
        return current, self.normalize_state(goal_state) - current

    def loss(self, window: FrameWindow, actions: Tensor, action_is_pad: Tensor | None,
             goal_offsets: Sequence[int], state: Tensor | None = None) -> tuple[Tensor, Logs]:
        """actions: (B, chunk, A) from offset 0 on (susie) or (B, 1, A) (unipi); goal_offsets: the decoded offsets
        susie draws goals from; state: (B, S) at offset 0, or (B, T, S) at the window's offsets (with
        `goal_state_weight`), read with `state_input`."""
        if self.mode == "susie":
            goal, drawn = window.random_among(goal_offsets)
            obs, goal = self.augment(window.at(0), goal)
            mask = None if action_is_pad is None else ~action_is_pad.bool()
            current, displacement = self.training_states(window, state, drawn)
            extra = {} if displacement is None else {"goal_displacement": displacement}
            loss = self.head.loss(obs, goal, self.normalize(actions), mask, state=current, **extra)
            if self.config.goal_state_other_goals:
                other = torch.roll(torch.arange(goal.shape[0], device=goal.device), 1)
                loss = loss + self.head.goal_state_loss(obs, goal[other], (displacement + current)[other] - current)
        else:
            obs, nxt = self.augment(window.at(0), window.at(1))
            loss = self.head.loss(obs, nxt, self.normalize(actions[:, 0]), ~window.padded(1))
        return loss, {"lowlevel_loss": loss.item()}

    @torch.no_grad()
    def act_chunk(self, obs: Tensor, goal: Tensor, state: Tensor | None = None) -> Tensor:
        """Mode susie: (B, chunk, A) actions in env units towards goal images (B, 3, h, w) in [0, 1], from the
        robot states (B, S) in env units with `state_input`."""
        obs, goal = resize(obs, self.image_size), resize(goal, self.image_size)
        return self.unnormalize(self.head.sample(obs, goal, denoiser=self.ema.model,
                                                 state=self.normalize_state(state)))

    @torch.no_grad()
    def act_inverse(self, obs: Tensor, next_obs: Tensor) -> Tensor:
        """Mode unipi: (B, A) actions in env units taking frames obs to next_obs (B, 3, h, w) in [0, 1]."""
        return self.unnormalize(self.ema.model.predict(resize(obs, self.image_size), resize(next_obs, self.image_size)))


class ClassifierPart(PartModule):
    """The progress classifier f(s, g, l), trained with in-batch negatives."""

    def __init__(self, config: ClassifierConfig, mode: Mode, text_encoder: TextEncoder):
        super().__init__()
        self.config, self.mode = config, mode
        self.text_encoder = text_encoder
        self.model = ProgressClassifier(config.model, text_encoder.dim)

    part = "classifier"

    @property
    def trained(self) -> nn.Module:
        return self.model

    def augment(self, obs: Tensor, goal: Tensor) -> tuple[Tensor, Tensor]:
        return augment_pair(obs, goal, self.config.augment, desync=self.config.desync_aug)

    def text_vectors(self, texts: Sequence[str], device: torch.device) -> Tensor:
        return self.text_encoder.encode(list(texts), device=device).pooled

    def loss(self, window: FrameWindow, texts: Sequence[str], episode_ids: Tensor | None,
             goal_offsets: Sequence[int]) -> tuple[Tensor, Logs]:
        """Positives (s_t, s_{t+k}, l), k drawn from `goal_offsets`, and in-batch negatives. Rows sampled at an
        episode's last frame carry no direction (every goal is the frame itself) and are not counted."""
        c = self.config
        obs = resize(window.at(0), self.image_size)
        goal, _ = window.random_among(goal_offsets)
        goal = resize(goal, self.image_size)
        episodes = torch.arange(window.batch_size) if episode_ids is None else episode_ids.cpu()
        batch = build_classifier_batch(obs, goal, index_texts(texts), episodes, c.negatives)
        obs, goal = self.augment(batch.obs, batch.goal)
        text = self.text_vectors([texts[i] for i in batch.text_index.tolist()], obs.device)
        logits = self.model(obs, goal, text)
        weights = (~window.at_episode_end()).float()
        labels = batch.labels.to(logits.device)
        loss = classifier_loss(logits, labels, weights)
        correct = ((logits > 0).float() == labels).float()
        logs = {"classifier_loss": loss.item(),
                "classifier_accuracy": float((correct * weights).sum() / weights.sum().clamp(min=1.0))}
        for kind, name in enumerate(PAIR_KINDS):
            if kind != POSITIVE:
                logs[f"classifier_frac_{name}"] = float((batch.kinds == kind).float().mean())
        return loss, logs

    @torch.no_grad()
    def score(self, obs: Tensor, goals: Tensor, texts: Sequence[str]) -> Tensor:
        """(N,) progress logits of obs (N, 3, H, W) towards goals (N, 3, h, w), both in [0, 1], for N strings."""
        obs, goals = resize(obs, self.image_size), resize(goals, self.image_size)
        return self.model(obs, goals, self.text_vectors(texts, obs.device))
