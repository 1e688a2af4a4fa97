"""The AVDC controller's decisions on hand-made plans: grasp vs push, push offsets, the approach / descend / grasp /
follow phases with their thresholds, the gripper command, and the replanning countdown with its limit."""

import numpy as np
import pytest
from scenes import plan_through

from lerobot_videoglue.correspondence.controller import AVDCController, ControllerThresholds, decide_mode

TH = ControllerThresholds()


GRASP = np.array([0.0, 0.7, 0.1])
LIFT = plan_through([GRASP + [0, 0, dz] for dz in (0, 0.02, 0.05, 0.17, 0.25, 0.27, 0.28, 0.28)])
SLIDE = plan_through([GRASP + [dx, 0, 0] for dx in (0, 0.03, 0.06, 0.09, 0.12, 0.15, 0.18, 0.2)])


def test_mode_is_grasp_when_a_vertical_step_exceeds_10cm():
    assert decide_mode(LIFT.subgoals) == "grasp"  # the 0.12 m step between subgoals 2 and 3
    assert decide_mode(SLIDE.subgoals) == "push"
    # Steps at the ends are ignored (subgoals 1..T-2 only), as in the reference.
    ends = plan_through([GRASP, GRASP + [0, 0, 0.15], *[GRASP + [0, 0, 0.15]] * 5, GRASP + [0, 0, 0.3]])
    assert decide_mode(ends.subgoals) == "push"
    ctrl = AVDCController()
    ctrl.set_plan(LIFT)
    assert ctrl.mode == "grasp"
    forced = AVDCController(mode="push")
    forced.set_plan(LIFT)
    assert forced.mode == "push"


def test_push_lowers_subgoals_and_backs_off_against_the_motion():
    ctrl = AVDCController()
    ctrl.set_plan(SLIDE)
    np.testing.assert_allclose(ctrl.subgoals[-1], SLIDE.subgoals[-1] - [0, 0, TH.push_lower_m])
    # The first subgoal more than 0.1 m away is +x: approach from -x, 8 cm back, at the grasp height.
    np.testing.assert_allclose(ctrl.grasp, GRASP - [TH.push_backoff_m, 0, 0])
    assert ctrl.subgoals[0][2] == pytest.approx(GRASP[2] - TH.push_lower_m)


def test_grasp_mode_approaches_descends_grasps_then_follows_subgoals():
    ctrl = AVDCController(mode="grasp")
    ctrl.set_plan(LIFT)
    far = GRASP + [0.1, 0.0, 0.3]
    action = ctrl.step(far).action
    # Above the grasp (+0.2 m): gain 20 on the error, clipped to [-1, 1]; gripper open while high.
    np.testing.assert_allclose(action[:3], np.clip(20 * (GRASP + [0, 0, 0.2] - far), -1, 1), atol=1e-6)
    assert action[3] == -TH.gripper_effort
    above = GRASP + [0.015, 0.0, 0.15]  # within 2 cm in xy: descend to the grasp point
    np.testing.assert_allclose(ctrl.step(above).action[:3], np.clip(20 * (GRASP - above), -1, 1), atol=1e-6)
    near = GRASP + [0.015, 0.0, 0.07]  # within 8 cm of the grasp height: the gripper closes while descending
    assert ctrl.step(near).action[3] == TH.gripper_effort and not ctrl.grasped
    at = GRASP + [0.0, 0.0, 0.03]  # within 4 cm: grasped
    ctrl.step(at)
    assert ctrl.grasped
    # Then subgoals: each reached within 4 cm in grasp mode, popped, the last one held.
    out = ctrl.step(GRASP + [0.0, 0.0, 0.005])
    assert len(ctrl.subgoals) == 7 and out.action[2] > 0 and out.action[3] == TH.gripper_effort
    for hand in ctrl.subgoals[:]:
        ctrl.step(hand)
    assert len(ctrl.subgoals) == 1
    np.testing.assert_allclose(ctrl.subgoals[0], LIFT.subgoals[-1])


def test_push_mode_reaches_subgoals_within_12cm_and_keeps_the_gripper_closed():
    ctrl = AVDCController(mode="push")
    ctrl.set_plan(SLIDE)
    ctrl.step(ctrl.grasp + [0, 0, 0.01])  # at the approach point: "grasped" (contact) at once
    assert ctrl.grasped
    target = ctrl.subgoals[0]
    out = ctrl.step(target + [0.11, 0, 0])  # 11 cm from subgoal 0: reached, popped
    assert out.action[3] == TH.gripper_effort
    assert len(ctrl.subgoals) == 7


def test_replan_is_due_after_15_still_steps_and_at_most_5_times():
    ctrl = AVDCController(mode="push")
    ctrl.set_plan(SLIDE)
    hand = GRASP + [0.3, 0, 0.3]
    assert not ctrl.step(hand).replan_due  # the first step only sets the reference position
    for replan in range(TH.max_replans):
        outs = [ctrl.step(hand) for _ in range(TH.plan_timeout)]
        assert [o.replan_due for o in outs] == [False] * (TH.plan_timeout - 1) + [True], replan
        assert outs[-1].action is None
        out = ctrl.replan(SLIDE, hand)
        assert not out.replan_due and out.action is not None
    assert ctrl.replans_left == 0 and not ctrl.stalled
    outs = [ctrl.step(hand) for _ in range(3 * TH.plan_timeout)]
    assert not any(o.replan_due for o in outs) and ctrl.stalled


def test_moving_does_not_reset_the_countdown():
    ctrl = AVDCController(mode="push")
    ctrl.set_plan(SLIDE)
    hand = GRASP + [0.3, 0, 0.3]
    ctrl.step(hand)
    for _ in range(10):  # 10 still steps
        ctrl.step(hand)
    for k in range(20):  # moving 5 mm a step: the countdown holds at 5
        assert not ctrl.step(hand + [0, 0, 0.005 * (k + 1)]).replan_due
    hand = hand + [0, 0, 0.2]
    outs = [ctrl.step(hand) for _ in range(6)]
    assert [o.replan_due for o in outs] == [False] * 5 + [True]
    assert ctrl.countdown == 0


def test_a_failed_replan_keeps_the_subgoals_but_uses_up_a_plan():
    ctrl = AVDCController(mode="grasp")
    ctrl.set_plan(LIFT)
    before = [s.copy() for s in ctrl.subgoals]
    ctrl.replan(None, GRASP)
    assert ctrl.replans_left == TH.max_replans - 1
    np.testing.assert_allclose(ctrl.subgoals, before)
    with pytest.raises(ValueError, match="first plan"):
        AVDCController().set_plan(None)
