"""Candidate ranking: the summary's shares and correlations in closed form, and one judged decision on a real state
with a tiny untrained VideoGlue."""

import importlib.util
from pathlib import Path

import numpy as np
import pytest
import torch

from benchmarks import candidate_ranking as cr

FIXTURES = Path(__file__).resolve().parents[1] / "policies" / "videoglue" / "videoglue_fixtures.py"


def _decision(pick: float, random: float, rewards: list[float], logits: list[float] | None = None) -> dict:
    return {"pick": {"progress": pick, "similarity": pick}, "random": {"progress": random, "similarity": random},
            "candidates": [{"reward": r, "ssim": r, "success": 0.0} for r in rewards],
            "logits": logits if logits is not None else list(range(len(rewards)))}


def test_the_pick_beats_random_share_counts_ties_half_and_skips_decisions_whose_candidates_agree():
    decisions = [_decision(2.0, 1.0, [1.0, 2.0]), _decision(1.0, 2.0, [1.0, 2.0]), _decision(2.0, 2.0, [2.0, 1.0]),
                 _decision(3.0, 3.0, [3.0, 3.0])]  # the last: all candidates alike, left out
    share = cr.beats_share(decisions, "progress")
    assert share["share"] == pytest.approx((1 + 0 + 0.5) / 3) and share["decisions"] == 3
    assert share["ci"][0] <= share["share"] <= share["ci"][1]
    assert cr.beats_share([_decision(1.0, 1.0, [1.0, 1.0])], "progress")["share"] is None


def test_rank_correlation_is_one_when_the_logits_order_the_candidates_as_their_quality():
    assert cr.rank_correlation([_decision(0, 0, [0.1, 0.5, 0.9], [1.0, 2.0, 3.0])], "reward") == pytest.approx(1.0)
    assert cr.rank_correlation([_decision(0, 0, [0.1, 0.5, 0.9], [3.0, 2.0, 1.0])], "reward") == pytest.approx(-1.0)
    assert cr.rank_correlation([_decision(0, 0, [0.5, 0.5, 0.5], [3.0, 2.0, 1.0])], "reward") is None


def test_rank_correlation_between_two_qualities_ignores_the_logits():
    decision = _decision(0, 0, [0.1, 0.5, 0.9], [1.0, 2.0, 3.0])
    for candidate, ssim in zip(decision["candidates"], (0.9, 0.2, 0.5), strict=True):
        candidate["ssim"] = ssim
    assert cr.rank_correlation([decision], "reward", by="ssim") == pytest.approx(-0.5)
    for candidate in decision["candidates"]:
        candidate["ssim"] = 0.7
    assert cr.rank_correlation([decision], "reward", by="ssim") is None  # the pictures are alike


def test_similarity_of_the_true_frame_is_perfect_and_a_copy_of_now_is_penalised_where_things_move():
    true = np.zeros((8, 8, 3), np.uint8)
    true[2:5, 2:5] = 200
    region = np.zeros((8, 8), bool)
    region[2:5, 2:5] = True
    assert cr.similarity(true, true, region) == {"ssim": pytest.approx(1.0), "region_mae": 0.0}
    assert cr.similarity(np.zeros_like(true), true, region)["region_mae"] == pytest.approx(200.0)


@pytest.fixture(scope="module")
def tiny_policy():
    spec = importlib.util.spec_from_file_location("videoglue_fixtures", FIXTURES)
    fixtures = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(fixtures)
    from lerobot_videoglue.policies.videoglue.configuration_videoglue import VideoGlueConfig
    from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGluePolicy

    torch.manual_seed(0)
    return VideoGluePolicy(fixtures.tiny_config(VideoGlueConfig, subgoal={"sampling_steps": 2})).eval()


def test_a_decision_judges_every_candidate_from_a_copy_of_the_state_and_puts_it_back(tiny_policy, one_thread):
    from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv

    env = MetaWorldRGBDEnv("reach-v3", cameras=["corner2"], image_size=64)
    try:
        env.reset(seed=cr.RANKING_SEED)
        before = env.sim.data.qpos.copy()
        d = cr.judge_decision(tiny_policy, env, "reach the goal", 2, torch.Generator().manual_seed(0),
                              np.random.default_rng(0))
        assert np.array_equal(env.sim.data.qpos, before)
    finally:
        env.close()
    assert len(d["candidates"]) == 2 and d["pick_index"] == int(np.argmax(d["logits"]))
    assert d["pick"] == {"progress": d["candidates"][d["pick_index"]]["reward"],
                         "similarity": d["candidates"][d["pick_index"]]["ssim"]}
    assert d["best"]["progress"] == max(c["reward"] for c in d["candidates"])
    assert d["best"]["similarity"] == max(c["ssim"] for c in d["candidates"])
    now, true, candidates = d["pictures"]
    assert candidates.shape[0] == 2 and now.shape == true.shape == candidates.shape[1:]
    assert 0 <= d["ssim_to_current"] <= 1 and d["diversity"] >= 0 and set(d["true_subgoal"]) == {"reward", "success"}


def _summary(share: float, ci: list[float]) -> dict:
    return {"decisions": 4, "pick_beats_random": share, "pick_beats_random_ci": ci,
            "decisions_with_differing_progress": 4, "pick_beats_random_similarity": 0.5,
            "pick_beats_random_similarity_ci": [0.2, 0.8], "rank_correlation_logit_progress": 0.1,
            "rank_correlation_logit_similarity": None,
            "mean_progress": {"pick": 2.0, "random": 1.5, "best": 3.0, "true_subgoal": 2.5},
            "mean_similarity": {"pick": 0.9, "random": 0.8, "best": 0.95}, "candidate_diversity": 3.0,
            "candidate_ssim_to_current": 0.92, "logit_spread": 0.5}


@pytest.mark.parametrize(("share", "ci", "verdict"), [(0.8, [0.66, 0.9], "met"), (0.8, [0.45, 0.9], "missed"),
                                                      (0.6, [0.55, 0.7], "missed")])
def test_the_results_section_says_whether_the_pick_goal_is_met(share, ci, verdict):
    from benchmarks.part_results import candidate_section

    result = {"commit": "abc", "k": 8, "seeds": [200, 201], "decision_steps": [0, 20], "tasks": ["push-v3"],
              "model": "m", "horizon": 20, "summary": _summary(share, ci),
              "decisions": [_decision(0, 0, [0.1, 0.5, 0.9]), _decision(0, 0, [0.3, 0.2, 0.1])]}
    text = "\n".join(candidate_section(result))
    assert "similarity with their progress +1.00 (Spearman" in text
    assert "leads to 2.50 against the best candidate's 3.00." in text
    assert f"{share:.0%} [{ci[0]:.0%}, {ci[1]:.0%}] of the 4 decisions" in text and f": {verdict});" in text
    assert "| progress (reward, 0-10) | 2.00 | 1.50 | 3.00 | 2.50 |" in text and "similarity n/a" in text


def test_the_flow_section_states_the_epe_goal_from_the_learned_rows():
    from benchmarks.part_results import flow_section

    row = {"size": "128x128", "setting": "learned", "ms_per_pair": 200.0, "epe_object_px": 0.41,
           "epe_object_median_px": 0.2, "object_within_1px": 0.9, "epe_moving_px": 1.0}
    bench = {"tasks": ["drawer-open-v3"], "seeds": 1, "rows": [row, {**row, "setting": "dis-medium",
                                                                      "epe_object_px": 0.3}]}
    text = "\n".join(flow_section(None, bench))
    assert "EPE < 0.5 px on the object at 128x128: met by `learned` (0.41 px)." in text
    assert "| 128x128 | dis-medium |" in text
    refined = {**bench, "rows": [{**row, "epe_object_px": 0.88}, {**row, "setting": "learned+dis",
                                                                   "epe_object_px": 0.37}]}
    assert ("EPE < 0.5 px on the object at 128x128: missed by `learned` (0.88 px); met by `learned+dis` (0.37 px)."
            in "\n".join(flow_section(None, refined)))
    assert "round trip" not in text
    kept = {**bench, "rows": [{**r, "object_round_trip": share} for r, share in zip(bench["rows"], (0.9, 0.35))]}
    text = "\n".join(flow_section(None, kept))
    header = ("| object pixels < 1 px | object pixels kept by the round trip | EPE moving px |\n"
              "|---|---|---|---|---|---|---|")
    assert header in text
    assert "| 128x128 | learned | 200.0 | 0.41 / 0.20 | 90% | 90% | 1.00 |" in text and "| 35% | 1.00 |" in text
    assert "EPE object px, backward" not in text
    both = {**kept, "rows": [{**r, "epe_object_backward_px": e} for r, e in zip(kept["rows"], (0.52, 1.9))]}
    text = "\n".join(flow_section(None, both))
    assert "| object pixels kept by the round trip | EPE object px, backward | EPE moving px |" in text
    assert "| 128x128 | learned | 200.0 | 0.41 / 0.20 | 90% | 90% | 0.52 | 1.00 |" in text and "| 1.90 | 1.00 |" in text
    assert flow_section(None, None) == []
    config = {"batch_size": 8, "lr": 3e-4, "num_flow_updates": 8, "object_weight": 1.0}
    curve = {"config": config, "init": "a/raft_small_metaworld.pt", "data": {"train_pairs": 7560},
             "eval": [{"step": 500, "epe_object_px": 0.9, "epe_moving_px": 1.2},
                      {"step": 5000, "epe_object_px": 0.6, "epe_moving_px": 0.8}]}
    text = flow_section(curve, None)[2]
    assert text.startswith("`videoglue-train-flow` (RAFT-small fine-tuned from `raft_small_metaworld.pt` on "
                           "exact-flow Meta-World renders (7560 training pairs)): 5000 steps of batch 8 at peak rate "
                           "0.0003, 8 flow updates, the object term weighted 1; validation on the held-out tasks: "
                           "EPE 0.60 px on the object, 0.80 px on all moving pixels"), text
    assert text.endswith("500: 0.90 / 1.20, 5000: 0.60 / 0.80).")
    old = {"config": {"batch_size": 4, "lr": 4e-4, "num_flow_updates": 8}, "eval": curve["eval"]}
    assert flow_section(old, None)[2].startswith("`videoglue-train-flow` (RAFT-small from scratch on exact-flow "
                                                 "Meta-World renders): 5000 steps of batch 4 at peak rate 0.0004, 8 "
                                                 "flow updates; validation")


def test_the_learned_flow_oracle_run_is_compared_on_shared_episodes_with_the_five_point_goal():
    from benchmarks.part_results import oracle_flow_lines

    def run(successes: list[bool], seeds: range) -> dict:
        return {"commit": "abc1234", "summary": {"mean_success": 100.0 * sum(successes) / len(successes)},
                "episodes": [{"task": "t", "camera": "c", "seed": s, "success": ok} for s, ok in zip(seeds, successes,
                                                                                                   strict=True)]}

    learned = run([True, True, False, False], range(4))
    true = run([True, True, True, False, True, True], range(6))  # seeds 4, 5 are not shared
    lines = oracle_flow_lines(learned, {"true flow": true})
    assert lines[0].startswith("`benchmarks/avdc_oracle.py --flow learned`") and "50.0 % over 4 episodes" in lines[0]
    assert lines[0].endswith("(`avdc_oracle_learned_flow.json`; the weights shipped at its commit abc1234).")
    other = oracle_flow_lines({**learned, "settings": {"flow_weights": "mine.pt"}}, {})[0]
    assert other.endswith("weights `mine.pt`).")
    assert lines[1].startswith("- learned - true flow: -25.0% [")
    assert "over 4 shared episodes (goal: within 5%: missed)" in lines[1]
    assert "met" in oracle_flow_lines(learned, {"true flow": learned})[1]
    tuned = {**true, "settings": {"thresholds": {"grasp_shift_m": 0.015, "stall_m": 0.001}}}
    learned_th = {**learned, "settings": {"thresholds": {"grasp_shift_m": 0.0, "stall_m": 0.001}}}
    assert oracle_flow_lines(learned_th, {"true flow": tuned})[1].endswith(
        "(controller thresholds differ: grasp_shift_m).")
    assert "differ" not in oracle_flow_lines(learned_th, {"true flow": learned_th})[1]
    checked = {**tuned, "settings": {**tuned["settings"], "flow": "true", "max_color_change": 40.0}}
    unchecked = {**learned_th, "settings": {**learned_th["settings"], "flow": "learned", "max_color_change": None}}
    assert oracle_flow_lines(unchecked, {"true flow": checked})[1].endswith(
        "(settings differ: max_color_change; controller thresholds differ: grasp_shift_m).")
    stopped = {**learned, "complete": False, "tasks": ["t", "u"], "cameras": ["c"], "seeds": [0, 1, 2, 3]}
    assert "(`avdc_oracle_learned_flow.json`, a partial run: 4 of 8 episodes, to go on with `--resume`; the" in (
        oracle_flow_lines(stopped, {})[0])


def test_the_true_flow_oracle_run_gives_rates_with_intervals_and_the_goals_per_hard_task():
    from benchmarks.part_results import true_flow_section

    def episodes(task: str, successes: int, n: int) -> list[dict]:
        return [{"task": task, "camera": "corner", "seed": s, "success": s < successes} for s in range(n)]

    run = {"commit": "abc", "tasks": ["door-open-v3", "basketball-v3", "assembly-v3"], "cameras": ["corner"],
           "seeds": list(range(10)), "episodes": [*episodes("door-open-v3", 10, 10), *episodes("basketball-v3", 6, 10),
                                                  *episodes("assembly-v3", 5, 10)]}
    text = "\n".join(true_flow_section(run))
    assert "commit abc" in text and "3 tasks x 1 cameras x 10 seeds" in text
    assert "Mean: 70.0% [52.1%, 83.3%] (21 / 30); goal >= 85%: missed." in text  # Wilson's tabled values
    assert "| door-open-v3 | 100.0% [72.2%, 100.0%] (10 / 10) |  |" in text  # not a hard task: no goal
    assert "| basketball-v3 | 60.0% [31.3%, 83.2%] (6 / 10) | >= 60%: met |" in text
    assert "| assembly-v3 | 50.0% [23.7%, 76.3%] (5 / 10) | >= 60%: missed |" in text
    checked = {**run, "settings": {"flow": "true", "max_color_change": 40.0}}
    before = {**run, "commit": "def", "settings": {"flow": "true", "max_color_change": None},
              "episodes": [*episodes("door-open-v3", 10, 10), *episodes("basketball-v3", 3, 10)]}
    text = "\n".join(true_flow_section(checked, {"before.json": before}))
    # 20 shared episodes (assembly only in the newer run), 3 better: +15 points
    assert "Against `before.json` (commit def) on the 20 episodes both hold: +15.0% [" in text
    assert text.rstrip().endswith("(settings differ: max_color_change).")


def test_oracle_subgoal_runs_give_success_per_task_and_over_all_episodes_against_the_goal():
    from benchmarks.part_results import (
        ORACLE_SUBGOALS_CHANGED_FROM,
        ORACLE_SUBGOALS_OF_SUITE_RUNS,
        oracle_subgoals_section,
    )

    def variant(successes: dict[str, list[bool]], steps: int) -> dict:
        return {"train_steps": steps, "episodes": {t: [{"seed": s, "success": ok} for s, ok in enumerate(oks)]
                                                   for t, oks in successes.items()}}

    result = {"commit": "abc", "tasks": ["push-v3", "dial-turn-v3"], "horizon": 20, "subgoal_interval": 20,
              "eval_seeds": [0, 1, 2, 3, 4], "max_steps": 200, "image_size": 64, "episodes": [],
              "variants": {"regression": variant({"push-v3": [True] * 5, "dial-turn-v3": [True] * 4 + [False]}, 15000),
                           "diffusion": variant({"push-v3": [False] * 5, "dial-turn-v3": [True] + [False] * 4}, 5000)}}
    text = "\n".join(oracle_subgoals_section({"oracle_subgoals.json": result}))
    assert "`oracle_subgoals.json` (commit abc)" in text and "training steps: regression 15000, diffusion 5000" in text
    assert "at most 200 steps, 64x64 images;" in text
    assert "| push-v3 | 5 / 5 | 0 / 5 |" in text and "| dial-turn-v3 | 4 / 5 | 1 / 5 |" in text
    # 9 of 10 and 1 of 10, Wilson's tabled intervals
    assert "| all | 90.0% [59.6%, 98.2%] (goal >= 80%: met) | 10.0% [1.8%, 40.4%] (goal >= 80%: missed) |" in text
    # against the tiny config's run, episode by episode on the seeds both ran: regression +3 of 10 over it
    base = {**result, "variants": {"regression": variant({"push-v3": [True, False, True, False, True],
                                                          "dial-turn-v3": [True] * 3 + [False] * 2}, 15000)}}
    lines = oracle_subgoals_section({"oracle_subgoals.json": result, "oracle_subgoals_regression_15k.json": base})
    paired = [line for line in lines if "`oracle_subgoals_regression_15k.json` on the" in line]
    assert [line.split(":")[0] for line in paired] == [
        "regression - `oracle_subgoals_regression_15k.json` on the 10 episodes both ran",
        "diffusion - `oracle_subgoals_regression_15k.json` on the 10 episodes both ran"]
    assert paired[0].split(": ")[1].startswith("+30.0% [") and paired[1].split(": ")[1].startswith("-50.0% [")
    # the second reference (the best 64x64 low level) is paired with every other run too, and not with itself
    best = {**result, "variants": {"state": variant({"push-v3": [True] * 5, "dial-turn-v3": [False] * 5}, 15000)}}
    lines = oracle_subgoals_section({"oracle_subgoals.json": result, "oracle_subgoals_regression_15k.json": base,
                                     "oracle_subgoals_state_nocrop_15k.json": best})
    against_best = [line.split(":")[0] for line in lines if "`oracle_subgoals_state_nocrop_15k.json` on the" in line]
    assert against_best == ["regression - `oracle_subgoals_state_nocrop_15k.json` on the 10 episodes both ran",
                            "diffusion - `oracle_subgoals_state_nocrop_15k.json` on the 10 episodes both ran",
                            "regression - `oracle_subgoals_state_nocrop_15k.json` on the 10 episodes both ran"]
    assert sum("`oracle_subgoals_regression_15k.json` on the" in line for line in lines) == 3  # result's 2, best's 1
    # the 128x128 low level is a reference too; a run on a camera window says which
    windowed = {**result, "crop": [0.3, 0.4, 0.25]}
    lines = oracle_subgoals_section({"oracle_subgoals.json": windowed,
                                     "oracle_subgoals_res128_state_nocrop_15k.json": best})
    assert "64x64 images of the camera window (top, left, side) (0.3, 0.4, 0.25); training" in "\n".join(lines)
    assert sum("`oracle_subgoals_res128_state_nocrop_15k.json` on the 10 episodes" in line for line in lines) == 2
    # a run that changes one thing from another is paired with that run as well (and the other not with itself)
    changed, source = next(iter(ORACLE_SUBGOALS_CHANGED_FROM.items()))
    lines = oracle_subgoals_section({changed: result, source: best, "oracle_subgoals_other.json": best})
    assert [line.split(":")[0] for line in lines if f"`{source}` on the" in line] == [
        f"regression - `{source}` on the 10 episodes both ran", f"diffusion - `{source}` on the 10 episodes both ran"]
    assert not any("`oracle_subgoals_other.json` on the" in line for line in lines)
    # a variant that drives a suite run's checkpoint is paired with that run's own episodes (its generator's
    # subgoals), on the (task, seed) pairs both hold: here push 5 of 5 against 2 of 5 on seeds 0-4, dial 4 against 4
    (name, suite_file), = list(ORACLE_SUBGOALS_OF_SUITE_RUNS.items())[:1]
    suite = {"episodes": [{"task": "push-v3", "seed": s, "success": s < 2} for s in range(10)]
             + [{"task": "dial-turn-v3", "seed": s, "success": s < 4} for s in range(5)]}
    checkpoint = {**result, "variants": {name: result["variants"]["regression"]}}
    lines = oracle_subgoals_section({"oracle_subgoals_x.json": checkpoint}, {suite_file: suite})
    (line,) = [line for line in lines if "with its own generator's subgoals" in line]
    assert line.startswith(f"{name} - the same checkpoint on the suite with its own generator's subgoals "
                           f"(`suite/runs/{suite_file}`) on the 10 episodes both ran: +30.0% [")
    assert not any("its own generator" in line for line in oracle_subgoals_section({"oracle_subgoals_x.json": result},
                                                                                  {suite_file: suite}))


def test_action_agreement_is_the_median_cosine_and_norm_ratio_where_the_expert_moves():
    from benchmarks.oracle_subgoals import MIN_EXPERT_MOTION, action_agreement

    expert = np.array([[1.0, 0.0, 0.0, 1.0], [0.0, 0.6, 0.8, -1.0], [0.0, 0.0, 1.0, 0.0],
                       [0.5 * MIN_EXPERT_MOTION, 0.0, 0.0, 0.0]])  # the last: the expert at its target, not counted
    executed = np.array([[0.5, 0.0, 0.0, -1.0],  # same direction, half as far: cosine 1, ratio 0.5
                         [0.0, -1.2, -1.6, 1.0],  # opposite, twice as far: cosine -1, ratio 2
                         [0.0, 3.0, 0.0, 0.0],  # at right angles, three times: cosine 0, ratio 3
                         [-9.0, 0.0, 0.0, 0.0]])
    assert action_agreement(executed, expert) == {"action_cosine": 0.0, "action_norm_ratio": 2.0}
    assert action_agreement(executed[:1], expert[:1]) == {"action_cosine": 1.0, "action_norm_ratio": 0.5}
    assert action_agreement(executed[3:], expert[3:]) == {"action_cosine": None, "action_norm_ratio": None}


def test_oracle_subgoal_runs_that_recorded_agreement_show_it_per_task():
    from benchmarks.part_results import oracle_subgoals_section

    def eps(cosines: list[float | None], ratios: list[float | None]) -> list[dict]:
        return [{"seed": s, "success": c == 0.5, "action_cosine": c, "action_norm_ratio": r}
                for s, (c, r) in enumerate(zip(cosines, ratios, strict=True))]

    result = {"commit": "abc", "tasks": ["push-v3", "dial-turn-v3"], "horizon": 20, "subgoal_interval": 20,
              "eval_seeds": [0, 1], "max_steps": 200, "image_size": 64, "episodes": [],
              "variants": {"r": {"train_steps": 1, "episodes": {"push-v3": eps([0.5, -0.1], [0.4, 0.2]),
                                                                 "dial-turn-v3": eps([None, 0.3], [None, 1.0])}}}}
    lines = oracle_subgoals_section({"oracle_subgoals.json": result})
    assert "| push-v3 | +0.20 / 0.30 |" in lines and "| dial-turn-v3 | +0.30 / 1.00 |" in lines
    assert "| all | +0.23 / 0.53 |" in lines  # the three episodes that recorded it
    assert "| successful episodes | +0.50 / 0.40 |" in lines and "| failed episodes | +0.10 / 0.60 |" in lines
    without = {**result, "variants": {"r": {"train_steps": 1, "episodes": {
        t: [{"seed": 0, "success": True}] for t in result["tasks"]}}}}
    assert not any("cosine" in line for line in oracle_subgoals_section({"oracle_subgoals.json": without}))


def test_the_flow_section_names_the_convex_upsampler_when_the_curve_trained_one():
    from benchmarks.part_results import flow_section

    curve = {"config": {"batch_size": 8, "lr": 3e-4, "num_flow_updates": 8, "convex_upsampling": True},
             "init": "w/raft_small_metaworld.pt", "data": {"train_pairs": 10, "both_ways": True},
             "eval": [{"step": 5, "epe_object_px": 1.5, "epe_moving_px": 1.2}]}
    text = "\n".join(flow_section(curve, None))
    assert "(RAFT-small with RAFT-large's convex upsampler (`--convex-upsampling`) fine-tuned from " in text
    plain = {**curve, "config": {**curve["config"], "convex_upsampling": False}}
    assert "convex" not in "\n".join(flow_section(plain, None))
