"""Refusal at load of an env that lacks what a policy acts from.

`lerobot-eval` builds the policy from the env's features (`make_policy(cfg, env_cfg=...)`) and then calls
`validate_visual_features_consistency(cfg, features)`, which `make_policy` looks up in its module at call time.
`install()` (called once, by `lerobot_videoglue.plugin`) wraps it: a config that defines
`check_env_features(features)` (AVDC's: image, depth, object mask, camera matrix and state) is asked first, so a run on
an env without depth stops before its first episode with a message naming the keys; then LeRobot's check runs
unchanged. The hook only asks when the features come from an env (LeRobot marks a config built from a dataset with
`_runtime_dataset_meta`), so training on actionless video stays allowed. LeRobot skips the whole check when
`--rename_map` is given; the policies then name the missing keys at their first step.
"""

from typing import Any

from lerobot.policies import factory

_lerobot_validate = factory.validate_visual_features_consistency


def validate_visual_features_consistency(cfg: Any, features: dict[str, Any]) -> None:
    """`cfg.check_env_features(features)` when the config defines it and `features` are an env's, then LeRobot's
    `validate_visual_features_consistency`."""
    hook = getattr(cfg, "check_env_features", None)
    if callable(hook) and getattr(cfg, "_runtime_dataset_meta", None) is None:
        hook(features)
    _lerobot_validate(cfg, features)


def install() -> None:
    """Route LeRobot's policy factory through `validate_visual_features_consistency` (idempotent)."""
    factory.validate_visual_features_consistency = validate_visual_features_consistency
