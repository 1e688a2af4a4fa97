"""One oracle episode end to end: the expert's true future frames -> DIS flow -> object plan -> controller, in the
real env (button-press-v3), through the benchmark's command line, its table and its JSON; the simulator's true flow
planning a few-pixel object's motion."""

import json

import numpy as np
import pytest

from benchmarks.avdc_oracle import COLOUR_CHECK_RGB, OracleSettings, colour_check, episode_jobs, main, make_plan
from lerobot_videoglue.envs.metaworld_experts import expert_action
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv


def test_oracle_episode_of_button_press_succeeds(tmp_path, capsys):
    out = tmp_path / "oracle.json"
    main(["--tasks", "button-press-v3", "--cameras", "corner2", "--seeds", "1", "--first-seed", "2",
          "--json", str(out)])
    assert capsys.readouterr().out.strip().splitlines()[-1] == "mean success: 100.0%"
    (episode,) = json.loads(out.read_text())["episodes"]
    assert episode["success"] and episode["reason"] is None and episode["steps"] < 500
    assert {"task", "camera", "seed", "steps", "replans", "plans"} <= set(episode)
    first = episode["plans"][0]
    assert first["expert_success"] and first["points_left"] > 0
    assert {"rollout_s", "flow_s", "tracking_s", "fit_s", "total_s"} <= set(first["timing"])


def planned_object_error_m(env: MetaWorldRGBDEnv, settings: OracleSettings, camera: str = "corner2") -> float:
    """How far the object's centre, moved by the first plan's motions, ends from where the expert leaves it."""
    start, before = env.snapshot(), env.object_position()
    solved_at = None
    for step in range(1, 501):  # the rollout `expert_video` makes: until 10 steps after success
        _, solved = env.step_without_render(expert_action(env.task, env.raw_observation))
        solved_at = step if solved and solved_at is None else solved_at
        if solved_at is not None and step - solved_at >= 10:
            break
    after = env.object_position()
    env.restore(start)
    plan, _, _ = make_plan(env, camera, settings, None, np.random.default_rng(0))
    centre = before.copy()
    for m in plan.motions:
        centre = m[:3, :3] @ centre + m[:3, 3]
    return float(np.linalg.norm(centre - after))


def test_true_flow_plans_a_ball_of_ten_pixels_within_centimetres():
    """basketball-v3's ball covers about 10 pixels of corner2's 128x128 image. Reading the true flow at the pixel a
    point falls in, and dropping points the true backward flow does not bring back, plans its 0.3 m flight to within
    3 cm; bilinear reads across its edge (a blend of the ball's and the background's motion) without the check
    miss by several times that."""
    env = MetaWorldRGBDEnv("basketball-v3", cameras="corner2", image_size=128)
    exact, blended = [], []
    for seed in (1000, 1001, 1002):
        env.reset(seed=seed)
        exact.append(planned_object_error_m(env, OracleSettings(flow="true")))
        blended.append(planned_object_error_m(env, OracleSettings(flow="true", flow_lookup="bilinear",
                                                                  consistency_px=None)))
    env.close()
    assert np.mean(exact) < 0.03 and np.mean(blended) > 2 * np.mean(exact), (exact, blended)


def test_the_colour_check_drops_nut_points_hidden_behind_the_static_peg():
    """assembly-v3 from corner3: as the nut goes down over the peg, points on its far side project onto the red peg,
    read the static peg's zero flow, and pass the forward-backward check (the peg's flow is zero both ways); the
    plan then stops centimetres short of the peg. Their colour changes from the nut's to the peg's, and dropping
    them plans the nut onto the peg."""
    env = MetaWorldRGBDEnv("assembly-v3", cameras="corner3", image_size=128)
    checked, unchecked = [], []
    for seed in (1001, 1003):  # dev seeds on which the plan without the check stopped short
        env.reset(seed=seed)
        checked.append(planned_object_error_m(env, OracleSettings(flow="true", max_color_change=COLOUR_CHECK_RGB),
                                              "corner3"))
        unchecked.append(planned_object_error_m(env, OracleSettings(flow="true", max_color_change=None), "corner3"))
    env.close()
    assert max(checked) < 0.02 and min(unchecked) > 2 * max(checked), (checked, unchecked)


def test_resume_runs_only_the_missing_episodes_and_refuses_other_options_or_commits(tmp_path, monkeypatch):
    from benchmarks import avdc_oracle

    out = tmp_path / "oracle.json"
    options = ["--tasks", "button-press-v3", "--cameras", "corner2", "--seeds", "2", "--first-seed", "2",
               "--flow", "true", "--json", str(out)]
    full = main(options)
    assert full["complete"] and [s["episodes"] for s in full["sittings"]] == [2]
    written = json.loads(out.read_text())
    partial = {**written, "episodes": written["episodes"][:1], "complete": False}  # as if stopped after one
    out.write_text(json.dumps(partial))
    ran = []
    job = avdc_oracle._episode_job
    monkeypatch.setattr(avdc_oracle, "_episode_job", lambda j: ran.append(j[:3]) or job(j))
    resumed = main([*options, "--resume"])
    assert ran == [("button-press-v3", "corner2", 3)] and resumed["complete"]
    assert [e["seed"] for e in resumed["episodes"]] == [2, 3]
    assert [(e["success"], e["steps"]) for e in resumed["episodes"]] == [(e["success"], e["steps"])
                                                                          for e in full["episodes"]]
    assert [s["episodes"] for s in resumed["sittings"]] == [2, 1]
    assert resumed["wall_s"] >= full["wall_s"]
    with pytest.raises(SystemExit):  # argparse's error: "--save-every must be >= 1"
        main([*options, "--save-every", "0"])
    with pytest.raises(SystemExit, match="ran other seeds"):
        main([*options[:5], "3", *options[6:], "--resume"])
    out.write_text(json.dumps({**partial, "commit": "0000000"}))
    with pytest.raises(SystemExit, match="written at commit 0000000"):
        main([*options, "--resume"])


def test_the_colour_check_is_on_by_default_only_for_the_true_flow():
    assert colour_check(None, "true") == COLOUR_CHECK_RGB and colour_check(None, "dis") is None
    assert colour_check(0.0, "true") is None and colour_check(25.0, "learned") == 25.0


def test_the_dis_refinement_refines_the_learned_flow_only(capsys):
    assert OracleSettings(flow="learned", flow_refine="dis").flow_estimator().name == "learned+dis"
    assert OracleSettings(flow="learned").flow_estimator().name == "learned"
    with pytest.raises(SystemExit):
        main(["--flow", "dis", "--flow-refine", "dis"])
    assert "--flow-refine refines the learned flow: it needs --flow learned, got --flow dis" in capsys.readouterr().err


def test_point_weights_go_from_the_command_line_to_every_plan_and_the_json(tmp_path, monkeypatch):
    from benchmarks import avdc_oracle

    seen = []
    plan = avdc_oracle.plan_object_motion
    monkeypatch.setattr(avdc_oracle, "plan_object_motion",
                        lambda *args, **kwargs: seen.append(kwargs["point_weights"]) or plan(*args, **kwargs))
    out = tmp_path / "oracle.json"
    main(["--tasks", "button-press-v3", "--cameras", "corner2", "--seeds", "1", "--first-seed", "2",
          "--flow", "true", "--point-weights", "pixel", "--json", str(out)])
    assert json.loads(out.read_text())["settings"]["point_weights"] == "pixel"
    assert seen and set(seen) == {"pixel"}


def test_the_oracle_and_the_avdc_policy_name_their_shared_plan_options_alike_with_the_references_defaults():
    """A setting that the oracle's sweeps measure is the policy's field of the same name and default, so that a
    measured setting carries over to `--policy.<name>` unchanged."""
    from lerobot_videoglue.policies.avdc.configuration_avdc import AVDCConfig

    shared = {"num_points": 500, "max_color_change": None, "point_weights": None, "carry_hidden": False}
    assert {name: getattr(OracleSettings(), name) for name in shared} == shared
    assert {name: getattr(AVDCConfig(), name) for name in shared} == shared


def test_jobs_go_seed_by_seed_so_a_stopped_run_is_the_whole_protocol_on_fewer_seeds(tmp_path):
    settings = OracleSettings()
    jobs = episode_jobs(["a-v3", "b-v3"], ["corner", "corner2"], range(3, 5), settings, (tmp_path, 4))
    assert [j[:3] for j in jobs] == [("a-v3", "corner", 3), ("a-v3", "corner2", 3), ("b-v3", "corner", 3),
                                     ("b-v3", "corner2", 3), ("a-v3", "corner", 4), ("a-v3", "corner2", 4),
                                     ("b-v3", "corner", 4), ("b-v3", "corner2", 4)]
    assert [j[4] for j in jobs] == [str(tmp_path)] * 4 + [None] * 4  # pictures for seeds before 4
    assert all(j[3] is settings for j in jobs) and episode_jobs(["a-v3"], ["corner"], range(1), settings)[0][4] is None
