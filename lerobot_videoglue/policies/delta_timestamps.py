"""Per-key delta timestamps for the datasets `lerobot-train` builds.

LeRobot 0.6.1 gives every `observation.*` key the one list `observation_delta_indices`, so a policy that needs
eight frames of one camera also decodes eight frames of every other camera and depth video. A policy config that
defines `delta_timestamps(ds_meta) -> dict[key, list[seconds]] | None` gets exactly the offsets it returns instead:
`install()` (called once, by `lerobot_videoglue.plugin`) wraps `lerobot.datasets.factory.resolve_delta_timestamps`
(which `make_dataset` looks up in its module at call time) and defers to that method when the config has it; every
other config goes to LeRobot's function unchanged. Keys left out are read at the current frame only.
"""

from typing import Any

from lerobot.datasets import factory

_lerobot_resolve = factory.resolve_delta_timestamps


def resolve_delta_timestamps(cfg: Any, ds_meta: Any) -> dict[str, list] | None:
    """`cfg.delta_timestamps(ds_meta)` when the config defines it, else LeRobot's `resolve_delta_timestamps`."""
    hook = getattr(cfg, "delta_timestamps", None)
    if callable(hook):
        return hook(ds_meta)
    return _lerobot_resolve(cfg, ds_meta)


def install() -> None:
    """Route LeRobot's dataset factory through `resolve_delta_timestamps` (idempotent)."""
    factory.resolve_delta_timestamps = resolve_delta_timestamps
