"""Test helper: move a model's weights off their initialisation (zero-initialised output layers and identity-
initialised temporal layers would hide whether an input or a condition reaches the output)."""

import torch


def randomize_weights(model: torch.nn.Module, seed: int = 0, std: float = 0.05) -> torch.nn.Module:
    """Add N(0, std^2) noise from a fixed seed to every parameter, in place; returns the model."""
    g = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for p in model.parameters():
            p.add_(torch.randn(p.shape, generator=g) * std)
    return model
