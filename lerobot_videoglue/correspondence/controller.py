"""AVDC's Meta-World controller: a state machine that follows a plan's 3-D subgoals with grasp or push primitives.

No simulator inside: it reads the hand position each step and returns Meta-World's action (dx, dy, dz, gripper)
in [-1, 1], and whether a new plan is due. Per plan (the reference, `MyPolicy_CL`):
    1. go to the grasp point + `approach_height_m` until the hand is within `approach_xy_m` of it in xy;
    2. descend until within `descend_m` of its height; 3. "grasp" (close in grasp mode);
    4. go to the subgoals in turn, each one reached within `reach_grasp_m` (grasp) or `reach_push_m` (push),
       holding the last.
Grasp vs push is decided once, from the first plan (a vertical step between consecutive subgoals 1..T-2 larger
than `grasp_mode_dz_m` means grasp) unless given (a per-task table is more reliable with noisy flow). In push
mode the subgoals are lowered by `push_lower_m` (push with the wrist) and the approach point moves `push_backoff_m`
back, against the direction to the first subgoal farther than `push_direction_min_m`, then it re-approaches after
every replan; in grasp mode it keeps holding and goes straight to the new subgoals. The hand moves toward a target
by `move_gain * (target - hand)`, clipped to [-1, 1] (Meta-World's `move`). Gripper: +`gripper_effort` (closed)
once grasped, in push mode, or within `close_height_m` of the grasp height; -`gripper_effort` otherwise.
Replanning: a countdown starts at `plan_timeout` with each plan and drops on every step where the hand moved less
than `stall_m`; at zero a replan is due while any of the `max_replans` remain.

Differences from the reference: the push lowering is applied to every plan (the reference lowers the first plan's
subgoals only); optional, and on in `ControllerThresholds.tuned()`: `grasp_shift_m` moves a grasp point horizontally
away from the camera (the medoid of the visible surface sits on the near side of round objects),
`grasp_close_steps` holds the hand at the grasp point while the gripper closes, and `push_backoff_3d`.
"""

from dataclasses import dataclass
from typing import Literal, get_args

import numpy as np

from lerobot_videoglue.correspondence.object_plan import ObjectPlan

Mode = Literal["grasp", "push"]
MODES: tuple[str, ...] = get_args(Mode)


@dataclass(frozen=True)
class ControllerThresholds:
    """The controller's constants (metres unless noted), defaults from the reference (AVDC `MyPolicy_CL`)."""

    move_gain: float = 20.0  # Meta-World `move(p=20)`: action = gain * (target - hand), clipped to [-1, 1]
    approach_height_m: float = 0.2
    approach_xy_m: float = 0.02
    descend_m: float = 0.04
    reach_grasp_m: float = 0.04
    reach_push_m: float = 0.12
    close_height_m: float = 0.08
    gripper_effort: float = 0.8
    push_lower_m: float = 0.03
    push_backoff_m: float = 0.08
    push_direction_min_m: float = 0.1
    grasp_mode_dz_m: float = 0.1
    grasp_shift_m: float = 0.0
    grasp_close_steps: int = 0  # grasp mode: steps to hold still with the gripper closing before moving on
    push_backoff_3d: bool = False  # back off against the 3-D direction of motion (reference: its xy direction)
    stall_m: float = 0.001
    plan_timeout: int = 15  # steps
    max_replans: int = 5  # plans after the first

    @classmethod
    def tuned(cls, **overrides: object) -> "ControllerThresholds":
        """The values the oracle run chose where they differ from the reference.

        - `push_backoff_3d`: the push approach backs off against the motion's 3-D direction (button-press-topdown
          presses down, so the motion's xy direction is noise: 97% success on the oracle run, 0 of 3 episodes with
          the xy backoff and true flow).
        - `grasp_shift_m` 0.015 and `grasp_close_steps` 8: the grasp point (the medoid of the visible surface, on
          the camera's side of the object) moves 1.5 cm away from the camera, and the hand holds still there for 8
          steps while the gripper closes. Chosen with true flow on dev seeds 1005-1014 (basketball, shelf-place,
          hammer, assembly x 3 cameras, 120 episodes each): closing steps 0 / 4 / 8 at a 1.5 cm shift gave 70.8 /
          77.5 / 79.2%, a shift of 1 / 1.5 / 2 cm with 8 steps 76.7 / 79.2 / 71.7%
          (`benchmarks/results/avdc_oracle_grasp_sweep/`, with the reference's grasp, no shift and no wait).
        """
        return cls(**{"push_backoff_3d": True, "grasp_shift_m": 0.015, "grasp_close_steps": 8, **overrides})

    def __post_init__(self) -> None:
        if self.plan_timeout < 1 or self.max_replans < 0:
            raise ValueError("ControllerThresholds: plan_timeout must be >= 1 and max_replans >= 0")


def decide_mode(subgoals: np.ndarray, thresholds: ControllerThresholds = ControllerThresholds()) -> Mode:
    """The reference's rule: grasp if a vertical step between consecutive subgoals 1..T-2 exceeds the threshold."""
    z = np.asarray(subgoals)[:, 2]
    steps = np.abs(np.diff(z[1:-1]))
    return "grasp" if steps.size and steps.max() > thresholds.grasp_mode_dz_m else "push"


@dataclass(frozen=True)
class ControlStep:
    """One step's output: the (4,) action in [-1, 1] (None when a replan is due), and whether a replan is due."""

    action: np.ndarray | None
    replan_due: bool


class AVDCController:
    """Follows `ObjectPlan`s. Use: `set_plan(plan)`, then per step `out = step(hand)`; when `out.replan_due`,
    make a new plan and call `replan(new_plan, hand)` for this step's action.

    Args:
        thresholds: the constants.
        mode: "grasp" or "push"; None decides from the first plan (`decide_mode`).
    """

    def __init__(self, thresholds: ControllerThresholds = ControllerThresholds(), mode: Mode | None = None) -> None:
        if mode is not None and mode not in MODES:
            raise ValueError(f"mode must be one of {MODES} or None, got {mode!r}")
        self.thresholds = thresholds
        self.mode: Mode | None = mode
        self.plans_made = 0
        self.grasped = False
        self.countdown = thresholds.plan_timeout
        self.grasp = np.zeros(3)
        self.subgoals: list[np.ndarray] = []
        self._last_hand: np.ndarray | None = None
        self._hold = 0

    @property
    def replans_left(self) -> int:
        return max(self.thresholds.max_replans + 1 - self.plans_made, 0)

    @property
    def stalled(self) -> bool:
        """The countdown ran out with no replans left."""
        return self.countdown <= 0 and self.replans_left == 0

    def set_plan(self, plan: ObjectPlan | None) -> None:
        """Take a new plan (the first, or a replan). None keeps the current subgoals (a plan that failed) but still
        uses up one plan and restarts the countdown."""
        th = self.thresholds
        self.plans_made += 1
        self.countdown = th.plan_timeout
        if plan is None:
            if not self.subgoals:
                raise ValueError("the first plan cannot be None")
            return
        if self.mode is None:
            self.mode = decide_mode(plan.subgoals, th)
        if self.mode == "grasp" and th.grasp_shift_m:
            plan = plan.with_grasp_point(plan.grasp_point + th.grasp_shift_m * plan.away_from_camera())
        subgoals = plan.subgoals
        self.grasp = subgoals[0].copy()
        if self.mode == "push":
            subgoals = subgoals - np.array([0.0, 0.0, th.push_lower_m])
            self.grasped = False
            dims = 3 if th.push_backoff_3d else 2
            direction = np.zeros(dims)
            for s in subgoals:
                offset = s[:dims] - self.grasp[:dims]
                norm = np.linalg.norm(offset)
                if norm > 1e-9:
                    direction = offset / norm
                if norm > th.push_direction_min_m:
                    break
            self.grasp[:dims] -= th.push_backoff_m * direction
        self.subgoals = [s for s in subgoals]

    def step(self, hand_position: np.ndarray) -> ControlStep:
        """Read this step's hand position (3,) (or the (4,) state: xyz + gripper) and act, or ask for a replan."""
        hand = np.asarray(hand_position, np.float64)[:3]
        if not self.subgoals:
            raise RuntimeError("call set_plan() before step()")
        moved = np.inf if self._last_hand is None else np.linalg.norm(hand - self._last_hand)
        if moved < self.thresholds.stall_m and self._hold == 0:  # holding still to grasp is not a stall
            self.countdown -= 1
        self._last_hand = hand
        if self.countdown <= 0 and self.replans_left > 0:
            return ControlStep(None, True)
        return ControlStep(self._action(hand), False)

    def replan(self, plan: ObjectPlan | None, hand_position: np.ndarray) -> ControlStep:
        """Take the new plan and return this step's action (the countdown already counted this step)."""
        self.set_plan(plan)
        return ControlStep(self._action(np.asarray(hand_position, np.float64)[:3]), False)

    def _target(self, hand: np.ndarray) -> np.ndarray:
        th = self.thresholds
        if not self.grasped and np.linalg.norm(hand[:2] - self.grasp[:2]) > th.approach_xy_m:
            return self.grasp + np.array([0.0, 0.0, th.approach_height_m])
        if not self.grasped and abs(hand[2] - self.grasp[2]) > th.descend_m:
            return self.grasp
        if not self.grasped:
            self.grasped = True
            self._hold = th.grasp_close_steps if self.mode == "grasp" else 0
            return self.grasp
        if self._hold > 0:
            self._hold -= 1
            return self.grasp
        reach = th.reach_push_m if self.mode == "push" else th.reach_grasp_m
        if np.linalg.norm(hand - self.subgoals[0]) > reach:
            return self.subgoals[0]
        if len(self.subgoals) > 1:
            self.subgoals.pop(0)
        return self.subgoals[0]

    def _action(self, hand: np.ndarray) -> np.ndarray:
        th = self.thresholds
        target = self._target(hand)
        move = np.clip(th.move_gain * (target - hand), -1.0, 1.0)
        close = self.grasped or self.mode == "push" or abs(hand[2] - self.grasp[2]) < th.close_height_m
        return np.r_[move, th.gripper_effort if close else -th.gripper_effort].astype(np.float32)
