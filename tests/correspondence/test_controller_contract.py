"""The controller against the reference's rules (AVDC_experiments `MyPolicy_CL`, anchors.md §2.8 items 7-9), each
threshold on both sides of its boundary: the expected targets and gripper commands are written from the rules
(Meta-World `move`: 20 x the error, clipped to [-1, 1]; gripper +-0.8), never read back from the controller."""

import numpy as np
import pytest
from scenes import look_at, plan_through

from lerobot_videoglue.correspondence.controller import AVDCController, ControllerThresholds, decide_mode

G = np.array([0.0, 0.6, 0.1])  # the grasp point of every hand-made plan
UP = np.array([0.0, 0.0, 1.0])
# Subgoals 0.1 m apart on every leg (farther than every reach distance): the target says which one is current.
STAIRS = plan_through([G, G + [0, 0, 0.1], G + [0, 0.1, 0.1], G + [0.1, 0.1, 0.1], G + [0.1, 0.1, 0.25]])


def move(target: np.ndarray, hand: np.ndarray) -> np.ndarray:
    """Meta-World's `move(hand, to_xyz, p=20)`: the reference's delta-xyz action toward a target."""
    return np.clip(20.0 * (target - hand), -1.0, 1.0)


def expect(out, target: np.ndarray, hand: np.ndarray, gripper: float) -> None:
    assert out.replan_due is False and out.action.dtype == np.float32 and out.action.shape == (4,)
    np.testing.assert_allclose(out.action[:3], move(target, hand), atol=1e-6, rtol=0)
    assert out.action[3] == np.float32(gripper)


def grasped_controller(plan=STAIRS, **thresholds) -> AVDCController:
    """A grasp-mode controller that has just grasped at the plan's grasp point."""
    ctrl = AVDCController(ControllerThresholds(**thresholds), mode="grasp")
    ctrl.set_plan(plan)
    ctrl.step(plan.grasp_point)
    assert ctrl.grasped
    return ctrl


def test_defaults_are_the_reference_values():
    th = ControllerThresholds()
    reference = {"move_gain": 20.0, "approach_height_m": 0.2, "approach_xy_m": 0.02, "descend_m": 0.04,
                 "reach_grasp_m": 0.04, "reach_push_m": 0.12, "close_height_m": 0.08, "gripper_effort": 0.8,
                 "push_lower_m": 0.03, "push_backoff_m": 0.08, "push_direction_min_m": 0.1, "grasp_mode_dz_m": 0.1,
                 "stall_m": 0.001, "plan_timeout": 15, "max_replans": 5}
    assert {name: getattr(th, name) for name in reference} == reference
    # Our additions are off by default (the reference's behaviour); `tuned()` turns on the 3-D backoff, the grasp
    # shift and the closing steps, and changes nothing else.
    assert (th.grasp_shift_m, th.grasp_close_steps, th.push_backoff_3d) == (0.0, 0, False)
    ours = {"push_backoff_3d": True, "grasp_shift_m": 0.015, "grasp_close_steps": 8}
    assert ControllerThresholds.tuned() == ControllerThresholds(**ours)
    assert ControllerThresholds.tuned(stall_m=0.01) == ControllerThresholds(**ours, stall_m=0.01)
    assert ControllerThresholds.tuned(push_backoff_3d=False, grasp_shift_m=0.0, grasp_close_steps=0) == th


def test_thresholds_refuse_a_timeout_below_one_step_and_negative_replans():
    ControllerThresholds(plan_timeout=1, max_replans=0)  # the smallest valid values
    message = "^ControllerThresholds: plan_timeout must be >= 1 and max_replans >= 0$"
    with pytest.raises(ValueError, match=message):
        ControllerThresholds(plan_timeout=0)
    with pytest.raises(ValueError, match=message):
        ControllerThresholds(max_replans=-1)
    with pytest.raises(ValueError, match=r"mode must be one of \('grasp', 'push'\) or None, got 'pull'"):
        AVDCController(mode="pull")
    with pytest.raises(RuntimeError, match=r"^call set_plan\(\) before step\(\)$"):
        AVDCController().step(G)
    with pytest.raises(ValueError, match="^the first plan cannot be None$"):
        AVDCController().set_plan(None)


def test_a_new_controller_has_no_plan_yet():
    ctrl = AVDCController()
    assert ctrl.mode is None and ctrl.grasped is False and ctrl.subgoals == [] and ctrl.plans_made == 0
    assert ctrl.countdown == 15 and ctrl.replans_left == 6
    assert ctrl.grasp.shape == (3,) and not ctrl.grasp.any()


@pytest.mark.parametrize(("dz", "mode"), [(0.1, "push"), (0.1001, "grasp"), (-0.1001, "grasp")])
@pytest.mark.parametrize("step", [1, 2, 4])
def test_grasp_mode_needs_a_vertical_step_over_10cm_between_subgoals_1_and_t_minus_2(dz, mode, step):
    """max |z_{k+1} - z_k| over k = 1..T-3 (the reference's `subgoals[1:-2] - subgoals[2:-1]`), strictly > 0.1 m."""
    z = np.zeros(7)
    z[step + 1:] = dz  # one step, between subgoals `step` and `step + 1`: the first, a middle and the last counted
    assert decide_mode(np.stack([G + [0.0, 0.0, h] for h in z])) == mode


def test_mode_ignores_the_first_and_last_steps_horizontal_motion_and_short_plans():
    first_and_last = np.stack([G, *[G + [0, 0, 0.3]] * 5, G])  # 0.3 m steps between 0-1 and 5-6 only
    assert decide_mode(first_and_last) == "push"
    assert decide_mode(np.stack([G + [0.1 * k, 0.3 * k, 0] for k in range(6)])) == "push"
    assert decide_mode(np.stack([G, G + [0, 0, 0.5], G])) == "push"  # T = 3: no step between 1 and T-2
    steps = np.stack([G + [0, 0, 0.15 * min(k, 2)] for k in range(5)])  # one 0.15 m step between subgoals 1, 2
    assert decide_mode(steps) == "grasp"
    assert decide_mode(steps, ControllerThresholds(grasp_mode_dz_m=0.2)) == "push"


def test_the_controller_decides_the_mode_with_its_own_threshold():
    steps = plan_through([G + [0, 0, 0.15 * min(k, 2)] for k in range(5)])
    for threshold, mode in ((0.1, "grasp"), (0.2, "push")):
        ctrl = AVDCController(ControllerThresholds(grasp_mode_dz_m=threshold))
        ctrl.set_plan(steps)
        assert ctrl.mode == mode


def test_mode_is_decided_by_the_first_plan_and_kept_through_replans():
    slide = plan_through([G + [0.05 * k, 0, 0] for k in range(6)])
    lift = plan_through([G + [0, 0, 0.15 * k] for k in range(6)])
    for first, second, mode in ((slide, lift, "push"), (lift, slide, "grasp")):
        ctrl = AVDCController()
        ctrl.set_plan(first)
        ctrl.replan(second, G)
        assert ctrl.mode == mode


@pytest.mark.parametrize(("offset", "target"), [
    ([0.019, 0.0, 0.15], G),  # within 2 cm in xy (z does not count): descend onto the grasp point
    ([0.0, -0.019, 0.5], G),
    ([0.021, 0.0, 0.15], G + [0, 0, 0.2]),  # farther: go 0.2 m above it
    ([0.015, 0.015, 0.15], G + [0, 0, 0.2]),  # 2.12 cm in xy (Euclidean, not per axis)
    ([0.03, 0.0, 0.19], G + [0, 0, 0.2]),  # errors (-0.03, 0, 0.01): 20 x the error, unclipped
    ([0.01, 0.0, 0.041], G),  # above the 4 cm band: still descending, not grasped
    ([0.01, 0.0, -0.041], G),  # below it too (|dz|)
])
def test_approach_goes_above_the_grasp_then_descends(offset, target):
    ctrl = AVDCController(mode="grasp")
    ctrl.set_plan(STAIRS)
    hand = G + offset
    expect(ctrl.step(hand), target, hand, -0.8 if abs(offset[2]) >= 0.08 else 0.8)
    assert not ctrl.grasped


def test_thresholds_are_inclusive_where_the_reference_compares_strictly():
    """Exactly at a threshold: within 2 cm in xy descends, within 4 cm in z grasps, exactly 8 cm above opens the
    gripper (< 0.08), a subgoal exactly 4 cm (12 cm pushing) away is reached, exactly 1 mm moved is not still."""
    zero = np.zeros(3)  # a grasp point at the origin: the offsets below are exact in floating point
    plan = plan_through([zero, [0.0, 0.0, 0.2], [0.0, 0.2, 0.2]])
    ctrl = AVDCController(mode="grasp")
    ctrl.set_plan(plan)
    expect(ctrl.step([0.02, 0.0, 0.08]), zero, np.array([0.02, 0.0, 0.08]), -0.8)  # descend; open at 8 cm
    assert not ctrl.grasped
    ctrl.step([0.0, 0.0, 0.04])
    assert ctrl.grasped
    for mode, reach, contact in (("grasp", 0.04, zero), ("push", 0.12, np.array([0.0, -0.08, 0.0]))):
        ctrl = AVDCController(mode=mode)
        ctrl.set_plan(plan)
        ctrl.step(contact)
        assert ctrl.grasped
        lowered = [0.0, 0.0, 0.03 if mode == "push" else 0.0]
        hand = zero - lowered + [reach, 0.0, 0.0]  # exactly `reach` from subgoal 0: reached
        expect(ctrl.step(hand), plan.subgoals[1] - lowered, hand, 0.8)
    ctrl = AVDCController(mode="grasp")
    ctrl.set_plan(plan)
    hands = [np.zeros(3), np.array([0.001, 0.0, 0.0])] * 10  # moving back and forth by exactly 1 mm
    assert not any(ctrl.step(hand).replan_due for hand in hands) and ctrl.countdown == 15


def test_float32_hand_positions_are_compared_exactly():
    """Two float32 states (LeRobot's dtype) 0.99999998686 mm apart: still (< 1 mm), though float32 arithmetic
    rounds their distance to exactly 1 mm."""
    a = np.array([-0.42629406, 0.18326601, 0.29926994], np.float32)
    b = np.array([-0.42648694, 0.18243904, 0.29874182], np.float32)
    assert np.linalg.norm(b.astype(np.float64) - a) < 0.001 <= np.linalg.norm(b - a)
    ctrl = AVDCController(mode="grasp")
    ctrl.set_plan(STAIRS)
    ctrl.step(np.r_[a, 0.0])  # (4,) states: xyz + gripper
    ctrl.step(np.r_[b, 1.0])
    assert ctrl.countdown == 14


@pytest.mark.parametrize("dz", [0.039, -0.039, 0.0])
def test_within_4cm_of_the_grasp_height_the_gripper_grasps_and_holds_on(dz):
    ctrl = AVDCController(mode="grasp")
    ctrl.set_plan(STAIRS)
    hand = G + [0.01, 0.0, dz]
    expect(ctrl.step(hand), G, hand, 0.8)  # this step: grasped, still aiming at the grasp point
    assert ctrl.grasped
    high = G + [0.3, 0.3, 0.5]  # grasped: the gripper stays closed wherever the hand is, and no re-approach
    expect(ctrl.step(high), STAIRS.subgoals[0], high, 0.8)


@pytest.mark.parametrize(("dz", "gripper"), [(0.079, 0.8), (-0.079, 0.8), (0.081, -0.8), (-0.081, -0.8)])
def test_gripper_closes_within_8cm_of_the_grasp_height_before_the_grasp(dz, gripper):
    ctrl = AVDCController(mode="grasp")
    ctrl.set_plan(STAIRS)
    hand = G + [0.05, 0.0, dz]  # 5 cm off in xy: approaching, not grasped
    expect(ctrl.step(hand), G + [0, 0, 0.2], hand, gripper)


def test_push_mode_keeps_the_gripper_closed_while_approaching():
    ctrl = AVDCController(mode="push")
    ctrl.set_plan(STAIRS)
    hand = G + [0.3, 0.0, 0.5]
    out = ctrl.step(hand)
    assert out.action[3] == np.float32(0.8) and not ctrl.grasped


def test_large_errors_are_clipped_to_one_on_each_axis():
    ctrl = AVDCController(mode="grasp")
    ctrl.set_plan(STAIRS)
    hand = G + [0.5, -0.5, -0.3]
    np.testing.assert_array_equal(ctrl.step(hand).action[:3], [-1.0, 1.0, 1.0])


@pytest.mark.parametrize(("mode", "reach"), [("grasp", 0.04), ("push", 0.12)])
def test_a_subgoal_counts_as_reached_within_4cm_grasping_or_12cm_pushing(mode, reach):
    """Reached (3-D distance <= the reach): popped, and the next subgoal is this step's target."""
    ctrl = AVDCController(mode=mode)
    ctrl.set_plan(STAIRS)
    if mode == "push":
        ctrl.step(ctrl.grasp)  # at the approach point: contact
    else:
        ctrl.step(G)
    assert ctrl.grasped
    subgoals = list(ctrl.subgoals)
    direction = np.array([1.0, -2.0, 2.0]) / 3.0
    hand = subgoals[0] + 1.001 * reach * direction
    expect(ctrl.step(hand), subgoals[0], hand, 0.8)  # just outside: still the current subgoal
    hand = subgoals[0] + 0.999 * reach * direction
    expect(ctrl.step(hand), subgoals[1], hand, 0.8)  # just inside: the next one, at once
    assert len(ctrl.subgoals) == len(subgoals) - 1


def test_the_last_subgoal_is_held():
    ctrl = grasped_controller()
    for subgoal in STAIRS.subgoals[:-1]:
        ctrl.step(subgoal)
    assert len(ctrl.subgoals) == 1
    last = STAIRS.subgoals[-1]
    for hand in (last, last + [0.01, 0.0, 0.0], last + [0.3, 0.0, 0.0]):
        expect(ctrl.step(hand), last, hand, 0.8)
    assert len(ctrl.subgoals) == 1


def test_push_lowers_every_subgoal_by_3cm_and_keeps_the_approach_at_the_grasp_height():
    ctrl = AVDCController(mode="push")
    ctrl.set_plan(STAIRS)
    np.testing.assert_allclose(ctrl.subgoals, STAIRS.subgoals - [0, 0, 0.03], atol=1e-15)
    assert ctrl.grasp[2] == G[2]
    ctrl.replan(STAIRS, G)  # every plan is lowered (a difference from the reference, which lowers the first only)
    np.testing.assert_allclose(ctrl.subgoals, STAIRS.subgoals - [0, 0, 0.03], atol=1e-15)


def test_push_backs_off_8cm_against_the_first_subgoal_farther_than_10cm_in_xy():
    # xy offsets from the grasp: 0 (no direction), 5 cm, exactly 10 cm (not farther), 14 cm at 45 degrees (the
    # first farther than 10 cm), then straight +y (later, ignored).
    plan = plan_through([G, G + [0.05, 0, 0.2], G + [0.1, 0, 0], G + [0.1, 0.1, 0], G + [0, 0.3, 0]])
    ctrl = AVDCController(mode="push")
    ctrl.set_plan(plan)
    np.testing.assert_allclose(ctrl.grasp, G - 0.08 * np.array([1.0, 1.0, 0.0]) / np.sqrt(2), atol=1e-15)


def test_push_backoff_falls_back_to_the_last_direction_and_to_none():
    near = plan_through([G, G + [0.02, 0, 0], G + [0, 0.05, 0], G + [0, 0.05, 0]])  # none farther than 10 cm
    ctrl = AVDCController(mode="push")
    ctrl.set_plan(near)
    np.testing.assert_allclose(ctrl.grasp, G - [0, 0.08, 0], atol=1e-15)
    zero = np.zeros(3)
    # (In 3-D, with the subgoals not lowered: lowered ones are always 3 cm below the grasp point, a direction.)
    for thresholds in (ControllerThresholds(), ControllerThresholds.tuned(push_lower_m=0.0)):
        # No motion, or under a nanometre: no direction, no backoff (and no division by zero).
        for still in (plan_through([G, G, G]), plan_through([zero, zero + [1e-9, 0, 0]])):
            ctrl = AVDCController(thresholds, mode="push")
            ctrl.set_plan(still)
            np.testing.assert_array_equal(ctrl.grasp, still.grasp_point)


def test_3d_backoff_is_against_the_lowered_subgoals_3d_direction():
    # 3-D offsets from the grasp (subgoals lowered 3 cm): (0, 0, -0.03), then (0.1, 0, -0.03), 10.44 cm: the first
    # farther than 10 cm (in xy it is exactly 10 cm, not farther, and the xy rule takes the next one, +y).
    plan = plan_through([G, G + [0.1, 0, 0], G + [0.1, 0.2, 0]])
    ctrl = AVDCController(ControllerThresholds.tuned(), mode="push")
    ctrl.set_plan(plan)
    direction = np.array([0.1, 0.0, -0.03]) / np.hypot(0.1, 0.03)
    np.testing.assert_allclose(ctrl.grasp, G - 0.08 * direction, atol=1e-15)
    flat = AVDCController(mode="push")
    flat.set_plan(plan)
    expected = G - 0.08 * np.array([0.1, 0.2, 0.0]) / np.hypot(0.1, 0.2)
    np.testing.assert_allclose(flat.grasp, expected, atol=1e-15)
    down = plan_through([G, G - [0, 0, 0.05], G - [0, 0, 0.15]])  # pressing down: back off upward
    ctrl = AVDCController(ControllerThresholds.tuned(), mode="push")
    ctrl.set_plan(down)
    np.testing.assert_allclose(ctrl.grasp, G + [0, 0, 0.08], atol=1e-15)


def test_push_approaches_the_backed_off_point_and_reapproaches_after_every_replan():
    slide = plan_through([G + [0.05 * k, 0, 0] for k in range(6)])  # +x: approach from 8 cm toward -x
    ctrl = AVDCController(mode="push")
    ctrl.set_plan(slide)
    approach = G - [0.08, 0, 0]
    hand = approach + [0.03, 0, 0.1]
    expect(ctrl.step(hand), approach + [0, 0, 0.2], hand, 0.8)
    ctrl.step(approach)
    assert ctrl.grasped
    moved = plan_through([G + [0.1 + 0.05 * k, 0, 0] for k in range(6)])  # the object moved 10 cm
    out = ctrl.replan(moved, approach)
    assert ctrl.grasped is False
    expect(out, G + [0.02, 0, 0.2], approach, 0.8)


def test_grasp_mode_goes_straight_to_the_new_subgoals_after_a_replan():
    ctrl = grasped_controller()
    moved = plan_through([G + [0, 0, 0.1 + 0.1 * k] for k in range(4)])  # the object was lifted 10 cm
    hand = G + [0, 0, 0.005]
    out = ctrl.replan(moved, np.r_[hand, 0.5])  # a (4,) state: xyz + gripper
    assert ctrl.grasped
    expect(out, moved.subgoals[0], hand, 0.8)


def test_a_grasp_shift_moves_the_whole_plan_away_from_the_camera_in_grasp_mode_only():
    eye = np.array([1.2, -0.6, 1.1])
    camera = look_at(eye, G)
    plan = plan_through([G, G + [0, 0, 0.15], G + [0, 0, 0.3]])
    plan = type(plan).from_motions(plan.grasp_point, plan.motions, camera)
    away = (G - eye) * [1, 1, 0] / np.linalg.norm((G - eye)[:2])
    shifted = AVDCController(ControllerThresholds(grasp_shift_m=0.02), mode="grasp")
    shifted.set_plan(plan)
    np.testing.assert_allclose(shifted.grasp, G + 0.02 * away, atol=1e-12)
    np.testing.assert_allclose(shifted.subgoals, plan.subgoals + 0.02 * away, atol=1e-12)
    pushed = AVDCController(ControllerThresholds(grasp_shift_m=0.02), mode="push")
    pushed.set_plan(plan)
    np.testing.assert_allclose(pushed.subgoals, plan.subgoals - [0, 0, 0.03], atol=1e-15)
    unshifted = AVDCController(mode="grasp")
    unshifted.set_plan(plan_through(plan.subgoals))  # no camera matrix needed without a shift
    np.testing.assert_array_equal(unshifted.grasp, G)


def test_grasp_close_steps_hold_still_at_the_grasp_without_counting_as_a_stall():
    ctrl = grasped_controller(grasp_close_steps=2)  # step 1 grasps (the first step never counts as still)
    for _ in range(2):
        expect(ctrl.step(G), G, G, 0.8)  # holding: the grasp point, although subgoal 0 (= G) is reached
        assert ctrl.countdown == 15
    expect(ctrl.step(G), STAIRS.subgoals[1], G, 0.8)  # then on: subgoal 0 reached, popped
    assert ctrl.countdown == 14
    pushing = AVDCController(ControllerThresholds(grasp_close_steps=2), mode="push")
    pushing.set_plan(STAIRS)
    hand = pushing.grasp
    pushing.step(hand)
    # No hold in push mode: lowered subgoal 0 is 8.5 cm away (within 12 cm), so subgoal 1 at once.
    expect(pushing.step(hand), STAIRS.subgoals[1] - [0, 0, 0.03], hand, 0.8)
    assert pushing.countdown == 14


@pytest.mark.parametrize(("step_m", "counts"), [(0.0, True), (0.0009, True), (0.0011, False)])
def test_the_countdown_drops_on_steps_that_move_under_1mm(step_m, counts):
    ctrl = AVDCController(mode="grasp")
    ctrl.set_plan(STAIRS)
    hand = G + [0.3, 0, 0.3]
    ctrl.step(hand)
    assert ctrl.countdown == 15  # the first step has nothing to compare with
    for k in range(1, 15):
        assert not ctrl.step(hand + [step_m * k, 0, 0]).replan_due
        assert ctrl.countdown == (15 - k if counts else 15)
    assert ctrl.step(hand + [step_m * 15, 0, 0]).replan_due == counts


def test_a_due_replan_stays_due_until_it_is_made_and_restarts_the_countdown():
    ctrl = AVDCController(ControllerThresholds(plan_timeout=2), mode="grasp")
    ctrl.set_plan(STAIRS)
    hand = G + [0.3, 0, 0.3]
    assert [ctrl.step(hand).replan_due for _ in range(3)] == [False, False, True]
    assert ctrl.step(hand).replan_due and ctrl.countdown == -1  # still due (countdown <= 0), moving or not
    assert ctrl.step(hand + [0.1, 0, 0]).replan_due
    out = ctrl.replan(None, hand)  # a failed plan: the same subgoals, one plan used, the countdown restarted
    assert ctrl.countdown == 2 and ctrl.plans_made == 2
    expect(out, G + [0, 0, 0.2], hand, -0.8)


def test_replans_are_counted_after_the_first_plan_and_never_below_zero():
    ctrl = AVDCController(ControllerThresholds(max_replans=2))
    assert ctrl.replans_left == 3 and ctrl.countdown == 15 and not ctrl.stalled
    for left in (2, 1, 0, 0):
        ctrl.set_plan(STAIRS)
        assert ctrl.replans_left == left


def test_with_no_replans_left_a_stall_keeps_acting():
    ctrl = AVDCController(ControllerThresholds(plan_timeout=3, max_replans=0), mode="grasp")
    ctrl.set_plan(STAIRS)
    hand = G + [0.3, 0, 0.3]
    outs = [ctrl.step(hand) for _ in range(3)]
    assert not ctrl.stalled and ctrl.countdown == 1
    outs += [ctrl.step(hand) for _ in range(3)]
    assert ctrl.stalled and ctrl.countdown == -2
    for out in outs:
        expect(out, G + [0, 0, 0.2], hand, -0.8)
    replanning = AVDCController(ControllerThresholds(plan_timeout=1, max_replans=1), mode="grasp")
    replanning.set_plan(STAIRS)
    replanning.step(hand)
    assert replanning.step(hand).replan_due and not replanning.stalled  # one replan left: due, not stalled
