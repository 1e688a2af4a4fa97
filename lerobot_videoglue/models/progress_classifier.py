"""GHIL-Glue's progress classifier f(s, g, l) -> logit and the in-batch negative sampler that trains it.

f predicts whether going from the current image s to the subgoal image g makes progress on instruction l.
Architecture (GHIL-Glue `lcgc_progress_vf`): two separate ResNet encoders (ResNet-34 in the paper) for s and for g,
each FiLM-conditioned on the sentence embedding of l after every residual block; their pooled features are
concatenated and go through an MLP [256, 256] (hidden layers: Linear -> dropout 0.1 -> LayerNorm -> SiLU; the last
hidden layer has no activation, as jaxrl_m's `activate_final=False`) and a Linear to one logit. Loss: BCE.

Batches (paper, appendix A): each batch holds positives (s_t, s_{t+k}, l) and three kinds of negatives built from
the same rows: wrong instruction (s, g, l'), reversed direction (g, s, l) and wrong goal image (s, g', l).
By default half the rows are positives and the negatives split 40 / 40 / 20 (the reference code's 50 / 20 / 20 /
10 of the whole batch is the same mix). Partners are drawn among the rows whose instruction (wrong instruction) or
episode (wrong goal) differs, so no negative equals its positive, which a plain permutation cannot promise.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Literal, get_args

import torch
import torch.nn.functional as F
from torch import Tensor, nn

from lerobot_videoglue.models.resnet import ResNet, ResNetConfig

PairKind = Literal["positive", "wrong_instruction", "reversed", "wrong_goal"]
PAIR_KINDS: tuple[PairKind, ...] = get_args(PairKind)
POSITIVE, WRONG_INSTRUCTION, REVERSED, WRONG_GOAL = range(len(PAIR_KINDS))


@dataclass
class ProgressClassifierConfig:
    """encoder: the ResNet used (twice, unshared) for s and g; its `film_dim` is the text width, filled in by the
        model (leave None). GHIL-Glue: ResNet-34, GroupNorm(4), coordinate channels.
    mlp_dims: hidden widths of the head (paper: 256, 256).
    dropout: dropout after each hidden Linear but the last (paper: 0.1).
    """

    encoder: ResNetConfig = field(default_factory=lambda: ResNetConfig(depth=34))
    mlp_dims: tuple[int, ...] = (256, 256)
    dropout: float = 0.1

    def __post_init__(self) -> None:
        self.mlp_dims = tuple(self.mlp_dims)
        if not self.mlp_dims or min(self.mlp_dims) < 1:
            raise ValueError(f"mlp_dims must be a non-empty tuple of positive widths, got {self.mlp_dims}")
        if not 0.0 <= self.dropout < 1.0:
            raise ValueError(f"dropout must be in [0, 1), got {self.dropout}")
        if self.encoder.in_channels != 3:
            raise ValueError(f"the classifier's encoders read one RGB image each: in_channels must be 3, "
                             f"got {self.encoder.in_channels}")


@dataclass
class NegativeSamplingConfig:
    """positive_fraction: share of each batch kept as positives (paper: 0.5).
    negative_fractions: (wrong instruction, reversed, wrong goal) shares of the negatives (paper: 0.4, 0.4, 0.2).
    """

    positive_fraction: float = 0.5
    negative_fractions: tuple[float, float, float] = (0.4, 0.4, 0.2)

    def __post_init__(self) -> None:
        self.negative_fractions = tuple(self.negative_fractions)
        if not 0.0 < self.positive_fraction < 1.0:
            raise ValueError(f"positive_fraction must be in (0, 1), got {self.positive_fraction}")
        if len(self.negative_fractions) != 3 or min(self.negative_fractions) < 0:
            raise ValueError("negative_fractions must be 3 non-negative shares (wrong instruction, reversed, wrong "
                             f"goal), got {self.negative_fractions}")
        if abs(sum(self.negative_fractions) - 1.0) > 1e-6:
            raise ValueError(f"negative_fractions must sum to 1, got {self.negative_fractions}")


class ProgressClassifier(nn.Module):
    """f(s, g, l): obs and goal (B, 3, H, W) in [0, 1], text (B, text_dim) sentence vectors -> (B,) logits."""

    def __init__(self, config: ProgressClassifierConfig, text_dim: int):
        super().__init__()
        if config.encoder.film_dim not in (None, text_dim):
            raise ValueError(f"encoder.film_dim={config.encoder.film_dim} but the text is {text_dim}-d")
        self.config = config
        encoder = replace(config.encoder, film_dim=text_dim)
        self.obs_encoder = ResNet(encoder)
        self.goal_encoder = ResNet(encoder)
        layers: list[nn.Module] = []
        width = 2 * encoder.out_dim
        for i, dim in enumerate(config.mlp_dims):
            layers.append(nn.Linear(width, dim))
            if i + 1 < len(config.mlp_dims):
                layers += [nn.Dropout(config.dropout), nn.LayerNorm(dim), nn.SiLU()]
            width = dim
        layers.append(nn.Linear(width, 1))
        self.head = nn.Sequential(*layers)

    def forward(self, obs: Tensor, goal: Tensor, text: Tensor) -> Tensor:
        features = torch.cat([self.obs_encoder(obs * 2 - 1, text), self.goal_encoder(goal * 2 - 1, text)], dim=-1)
        return self.head(features).squeeze(-1)


@dataclass
class ClassifierBatch:
    """Training tuples built from B rows. obs, goal: (B, 3, H, W); text_index: (B,) long, the row whose
    instruction each tuple uses; labels: (B,) float, 1 for positives; kinds: (B,) long indices into PAIR_KINDS."""

    obs: Tensor
    goal: Tensor
    text_index: Tensor
    labels: Tensor
    kinds: Tensor


def assign_kinds(batch_size: int, config: NegativeSamplingConfig, generator: torch.Generator | None = None) -> Tensor:
    """(B,) long kinds in random order, with counts as close to the configured fractions as integers allow
    (positives round(B * positive_fraction), negatives split by largest remainder; equal remainders, such as
    0.4 and 0.4 from shares 0.1 and 0.6 of 4 negatives, go to the kind listed first)."""
    positives = round(batch_size * config.positive_fraction)
    negatives = batch_size - positives
    exact = torch.tensor(config.negative_fractions, dtype=torch.float64) * negatives
    counts = exact.floor().long()
    leftover = negatives - int(counts.sum())
    if leftover:
        remainders = torch.round(exact - counts, decimals=9)  # binary rounding must not decide a tie
        counts[torch.argsort(remainders, descending=True, stable=True)[:leftover]] += 1
    kinds = torch.cat([torch.full((positives,), POSITIVE)] +
                      [torch.full((int(n),), kind) for kind, n in zip((WRONG_INSTRUCTION, REVERSED, WRONG_GOAL),
                                                                       counts, strict=True)])
    return kinds[torch.randperm(batch_size, generator=generator)]


def sample_partners(keys: Tensor, generator: torch.Generator | None = None) -> Tensor:
    """For each row i, a row j drawn uniformly among those with keys[j] != keys[i]; -1 where there is none.
    keys: (B,) integer ids (instruction or episode). Returns (B,) long."""
    differs = keys[None, :] != keys[:, None]
    has_partner = differs.any(dim=1)
    partners = torch.full_like(keys, -1, dtype=torch.long)
    if has_partner.any():
        weights = differs[has_partner].float()
        partners[has_partner] = torch.multinomial(weights, 1, generator=generator).squeeze(1)
    return partners


def build_classifier_batch(
    obs: Tensor,
    goal: Tensor,
    text_ids: Tensor,
    episode_ids: Tensor,
    config: NegativeSamplingConfig,
    generator: torch.Generator | None = None,
) -> ClassifierBatch:
    """Turn B transitions (obs_i, goal_i, instruction text_ids_i) into positives and negatives.

    obs, goal: (B, 3, H, W) with goal_i ahead of obs_i in episode episode_ids_i; text_ids, episode_ids: (B,) ints.
    Wrong-instruction rows take the instruction of a row with a different instruction, wrong-goal rows the goal
    of a row from another episode; a row with no such partner in the batch becomes a reversed negative instead
    (a batch of one task has no wrong instructions). Draws use `generator` (CPU), or the global RNG.
    """
    b = obs.shape[0]
    if goal.shape != obs.shape or text_ids.shape != (b,) or episode_ids.shape != (b,):
        raise ValueError(f"obs {tuple(obs.shape)}, goal {tuple(goal.shape)}, text_ids {tuple(text_ids.shape)} "
                         f"and episode_ids {tuple(episode_ids.shape)} must describe the same B rows")
    kinds = assign_kinds(b, config, generator)
    text_partner = sample_partners(text_ids.cpu(), generator)
    goal_partner = sample_partners(episode_ids.cpu(), generator)
    kinds[(kinds == WRONG_INSTRUCTION) & (text_partner < 0)] = REVERSED
    kinds[(kinds == WRONG_GOAL) & (goal_partner < 0)] = REVERSED
    rows = torch.arange(b)
    text_index = torch.where(kinds == WRONG_INSTRUCTION, text_partner, rows)
    goal_index = torch.where(kinds == WRONG_GOAL, goal_partner, rows)
    reversed_rows = (kinds == REVERSED).to(obs.device).view(b, 1, 1, 1)
    new_goal = goal[goal_index.to(goal.device)]
    return ClassifierBatch(
        obs=torch.where(reversed_rows, goal, obs),
        goal=torch.where(reversed_rows, obs, new_goal),
        text_index=text_index,
        labels=(kinds == POSITIVE).float(),
        kinds=kinds,
    )


def classifier_loss(logits: Tensor, labels: Tensor, weights: Tensor | None = None) -> Tensor:
    """Mean binary cross-entropy on logits (B,) against labels (B,) in {0, 1}; optional (B,) row weights."""
    losses = F.binary_cross_entropy_with_logits(logits, labels.to(logits.dtype), reduction="none")
    if weights is None:
        return losses.mean()
    weights = weights.to(losses.dtype)
    return (losses * weights).sum() / weights.sum().clamp(min=1.0)
