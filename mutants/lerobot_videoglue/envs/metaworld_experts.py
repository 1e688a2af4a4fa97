"""Meta-World's scripted expert policies, shared by the demo generator and the oracle evaluations.

The experts read the 39-D Meta-World state vector (`MetaWorldRGBDEnv.raw_observation`) and return a (4,) action.
The door-open and door-close experts edit that array in place, so `expert_action` hands them a copy.
"""

from functools import cache
from typing import Any

import numpy as np


@cache
def expert_policy(task: str) -> Any:
    """Meta-World's scripted expert for a v3 task (stateless; an object with `get_action(obs39) -> (4,)`)."""
    from metaworld.policies import ENV_POLICY_MAP

    return ENV_POLICY_MAP[task]()


def expert_action(task: str, raw_observation: np.ndarray) -> np.ndarray:
    """The expert's (4,) float32 action in [-1, 1] for a 39-D state (the state is not modified)."""
    action = expert_policy(task).get_action(np.array(raw_observation, copy=True))
    return np.clip(action, -1.0, 1.0).astype(np.float32)
