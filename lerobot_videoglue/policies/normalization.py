"""The normalisation both policies declare to LeRobot: none in its processors (each model scales its own inputs:
images to [-1, 1] inside the networks, actions by the statistics the low level keeps in its weights)."""

from lerobot.configs import NormalizationMode


def identity_normalization() -> dict[str, NormalizationMode]:
    """A fresh mapping in which VISUAL, STATE and ACTION features pass LeRobot's normaliser unchanged."""
    return {"VISUAL": NormalizationMode.IDENTITY, "STATE": NormalizationMode.IDENTITY,
            "ACTION": NormalizationMode.IDENTITY}
