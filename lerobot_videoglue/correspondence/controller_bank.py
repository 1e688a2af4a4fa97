"""One AVDC controller per env of a batch, with its plan budget (pure NumPy).

Each step `step` says which envs need a plan (their first, or a replan their controller asks for, while plans
remain) and gives the others' actions; `take_plan` hands a new plan to an env and returns its action. An env whose
plans are used up without one it could follow holds still. The policy wires imagine -> plan -> this bank.
"""

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from lerobot_videoglue.correspondence.controller import AVDCController, ControllerThresholds
from lerobot_videoglue.correspondence.object_plan import ObjectPlan


@dataclass
class EnvControl:
    """One env's controller (None until its first plan that could be made) and its plan counts."""

    controller: AVDCController | None = None
    plans: int = 0
    failed_plans: int = 0


class ControllerBank:
    """Controllers of a batch of envs.

    Args:
        plan_budget: plans an env may ask for (the first and the replans).
        action_dim: width of the actions (the controller commands dx, dy, dz, gripper).
        tuned: use `ControllerThresholds.tuned()` instead of the reference's thresholds.
    """

    def __init__(self, plan_budget: int, action_dim: int, tuned: bool = False) -> None:
        self.plan_budget, self.action_dim, self.tuned = plan_budget, action_dim, tuned
        self.envs: list[EnvControl] = []

    def reset(self, batch_size: int = 0) -> None:
        """Forget every env; `batch_size` new ones."""
        self.envs = [EnvControl() for _ in range(batch_size)]

    def step(self, hands: Sequence[np.ndarray]) -> tuple[list[np.ndarray | None], list[int]]:
        """(actions, rows needing a plan) for the envs' hand positions (3,) metres; an action is None where a plan
        is needed. A batch of another size starts new envs."""
        if len(self.envs) != len(hands):
            self.reset(len(hands))
        actions: list[np.ndarray | None] = [None] * len(hands)
        need: list[int] = []
        for row, (env, hand) in enumerate(zip(self.envs, hands, strict=True)):
            if env.controller is None:
                if env.plans < self.plan_budget:
                    need.append(row)
                else:  # every plan failed (the object was never found): hold still
                    actions[row] = np.zeros(self.action_dim, np.float32)
                continue
            out = env.controller.step(hand)
            if out.replan_due:
                need.append(row)
            else:
                actions[row] = out.action
        return actions, need

    def take_plan(self, row: int, plan: ObjectPlan | None, hand: np.ndarray, mode: str | None) -> np.ndarray:
        """Give env `row` its new plan (None: it could not be made) and return this step's action; `mode` is the
        grasp/push mode of a new controller (None: decided from its first plan)."""
        env = self.envs[row]
        env.plans += 1
        if plan is None:
            env.failed_plans += 1
        if env.controller is None:
            if plan is None:
                return np.zeros(self.action_dim, np.float32)
            budget = {"max_replans": self.plan_budget - env.plans}
            thresholds = ControllerThresholds.tuned(**budget) if self.tuned else ControllerThresholds(**budget)
            env.controller = AVDCController(thresholds, mode=mode)
            env.controller.set_plan(plan)
            return env.controller.step(hand).action
        return env.controller.replan(plan, hand).action
