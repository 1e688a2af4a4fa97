"""The progress classifier's contract beyond learning: config checks at their boundaries, the head's layout, the
input scaling, reproducible draws from the caller's generator, partner row 0, and the loss's weighting."""

import re

import pytest
import torch
import torch.nn.functional as F
from torch import nn

from lerobot_videoglue.models.progress_classifier import (
    WRONG_INSTRUCTION,
    NegativeSamplingConfig,
    ProgressClassifier,
    ProgressClassifierConfig,
    assign_kinds,
    build_classifier_batch,
    classifier_loss,
    sample_partners,
)
from lerobot_videoglue.models.resnet import ResNetConfig

SMALL = ResNetConfig(depth=18, base_width=8)


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"positive_fraction": 0.0}, "positive_fraction must be in (0, 1), got 0.0"),
    ({"positive_fraction": 1.0}, "positive_fraction must be in (0, 1), got 1.0"),
    ({"negative_fractions": (0.5, 0.5)},
     "negative_fractions must be 3 non-negative shares (wrong instruction, reversed, wrong goal), got (0.5, 0.5)"),
    ({"negative_fractions": (0.6, 0.6, -0.2)}, ("negative_fractions must be 3 non-negative shares (wrong instruction, "
                                                "reversed, wrong goal), got (0.6, 0.6, -0.2)")),
    ({"negative_fractions": (0.4, 0.4, 0.2 + 2e-6)}, "negative_fractions must sum to 1, got (0.4, 0.4, 0.200002)"),
])
def test_negative_sampling_config_refuses_bad_fractions_by_name(kwargs, message):
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        NegativeSamplingConfig(**kwargs)


def test_negative_sampling_config_accepts_its_boundaries():
    NegativeSamplingConfig(positive_fraction=0.01, negative_fractions=(0.0, 1.0, 0.0))
    NegativeSamplingConfig(positive_fraction=0.99, negative_fractions=(0.4, 0.4, 0.2 + 5e-7))


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"mlp_dims": ()}, "mlp_dims must be a non-empty tuple of positive widths, got ()"),
    ({"mlp_dims": (8, 0)}, "mlp_dims must be a non-empty tuple of positive widths, got (8, 0)"),
    ({"dropout": 1.0}, "dropout must be in [0, 1), got 1.0"),
    ({"dropout": -0.1}, "dropout must be in [0, 1), got -0.1"),
    ({"encoder": ResNetConfig(depth=18, in_channels=6)},
     "the classifier's encoders read one RGB image each: in_channels must be 3, got 6"),
])
def test_classifier_config_refuses_bad_fields_by_name(kwargs, message):
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        ProgressClassifierConfig(**{"encoder": SMALL, **kwargs})


def test_head_has_dropout_norm_and_activation_between_hidden_layers_only():
    config = ProgressClassifierConfig(encoder=SMALL, mlp_dims=(1, 16, 8), dropout=0.0)
    model = ProgressClassifier(config, text_dim=5)
    assert model.config is config
    kinds = [type(m) for m in model.head]
    assert kinds == [nn.Linear, nn.Dropout, nn.LayerNorm, nn.SiLU, nn.Linear, nn.Dropout, nn.LayerNorm, nn.SiLU,
                     nn.Linear, nn.Linear]
    assert [m.out_features for m in model.head if isinstance(m, nn.Linear)] == [1, 16, 8, 1]
    with pytest.raises(ValueError, match=r"^encoder.film_dim=4 but the text is 5-d$"):
        ProgressClassifier(ProgressClassifierConfig(encoder=ResNetConfig(depth=18, base_width=8, film_dim=4)), 5)


def test_forward_feeds_both_encoders_images_in_minus_one_to_one():
    torch.manual_seed(0)
    model = ProgressClassifier(ProgressClassifierConfig(encoder=SMALL, mlp_dims=(8,)), text_dim=5).eval()
    obs, goal, text = torch.rand(2, 3, 32, 32), torch.rand(2, 3, 32, 32), torch.randn(2, 5)
    with torch.no_grad():
        features = torch.cat([model.obs_encoder(obs * 2 - 1, text), model.goal_encoder(goal * 2 - 1, text)], dim=1)
        assert torch.allclose(model(obs, goal, text), model.head(features)[:, 0], atol=1e-6)


def test_draws_come_from_the_callers_generator_only():
    obs, goal = torch.rand(16, 3, 4, 4), torch.rand(16, 3, 4, 4)
    texts, episodes = torch.arange(16) % 4, torch.arange(16) // 2
    batches = []
    for global_seed in (1, 2):
        torch.manual_seed(global_seed)  # the global RNG must not matter
        batches.append(build_classifier_batch(obs, goal, texts, episodes, NegativeSamplingConfig(),
                                              torch.Generator().manual_seed(7)))
    first, second = batches
    for field in ("obs", "goal", "text_index", "labels", "kinds"):
        assert torch.equal(getattr(first, field), getattr(second, field)), field


def test_row_zero_is_a_valid_partner():
    """Only row 0 has another instruction: every wrong-instruction negative must take row 0's instruction."""
    texts = torch.tensor([5] + [1] * 15)
    config = NegativeSamplingConfig(positive_fraction=0.25, negative_fractions=(1.0, 0.0, 0.0))
    batch = build_classifier_batch(torch.rand(16, 3, 4, 4), torch.rand(16, 3, 4, 4), texts, torch.arange(16), config,
                                   torch.Generator().manual_seed(0))
    wrong = (batch.kinds == WRONG_INSTRUCTION) & (torch.arange(16) != 0)
    assert wrong.sum() >= 10 and (batch.text_index[wrong] == 0).all()


@pytest.mark.parametrize("bad", ["goal", "text_ids", "episode_ids"])
def test_batch_builder_names_every_shape(bad):
    args = {"obs": torch.rand(4, 3, 4, 4), "goal": torch.rand(4, 3, 4, 4), "text_ids": torch.zeros(4, dtype=torch.long),
            "episode_ids": torch.arange(4)}
    args[bad] = torch.rand(3, 3, 4, 4) if bad == "goal" else torch.zeros(3, dtype=torch.long)
    shapes = {k: tuple(v.shape) for k, v in args.items()}
    message = (f"obs {shapes['obs']}, goal {shapes['goal']}, text_ids {shapes['text_ids']} and episode_ids "
               f"{shapes['episode_ids']} must describe the same B rows")
    with pytest.raises(ValueError, match="^" + re.escape(message) + "$"):
        build_classifier_batch(**args, config=NegativeSamplingConfig())


def test_weighted_loss_divides_by_the_weight_sum_even_below_two():
    logits, labels = torch.tensor([0.3, -1.2, 2.0]), torch.tensor([1, 0, 1])
    weights = torch.tensor([0.0, 1.0, 0.0])
    expected = F.binary_cross_entropy_with_logits(torch.tensor(-1.2), torch.tensor(0.0))
    assert torch.allclose(classifier_loss(logits, labels, weights), expected)
    assert torch.allclose(classifier_loss(logits, labels, torch.tensor([0.0, 0.5, 0.0])), expected * 0.5)


def test_partners_are_long_and_the_loss_keeps_the_logits_dtype():
    assert sample_partners(torch.tensor([0, 1, 1], dtype=torch.int32)).dtype == torch.long
    logits, labels = torch.tensor([0.3, -1.2]), torch.tensor([1.0, 0.0])
    assert classifier_loss(logits, labels, torch.tensor([1.0, 2.0], dtype=torch.float64)).dtype == torch.float32


def test_equal_remainders_go_to_the_kind_listed_first():
    # 4 negatives at (0.1, 0.3, 0.6): 0.4 / 1.2 / 2.4 -> floors 0 / 1 / 2, one left, remainders 0.4 / 0.2 / 0.4 tie
    config = NegativeSamplingConfig(positive_fraction=0.5, negative_fractions=(0.1, 0.3, 0.6))
    assert torch.bincount(assign_kinds(8, config), minlength=4).tolist() == [4, 1, 1, 2]
    # 28 negatives at (0.7, 0.2, 0.1): 19.6 / 5.6 / 2.8 -> two left: 0.8 first, then the tie 0.6 / 0.6 to the first
    config = NegativeSamplingConfig(positive_fraction=0.5, negative_fractions=(0.7, 0.2, 0.1))
    assert torch.bincount(assign_kinds(56, config), minlength=4).tolist() == [28, 20, 5, 3]
