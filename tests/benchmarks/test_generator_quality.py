"""benchmarks/generator_quality.py: its grain and diversity measures in closed form, the held-out frames it scores,
a short run that writes each evaluation's metrics per DDIM step count and leaves the config as it was, and the
current frame's own scores as the prediction to beat."""

import json

import numpy as np
import pytest

from benchmarks import generator_quality as gq


def test_roughness_is_the_mean_step_between_vertically_adjacent_pixels():
    rows = np.zeros((4, 3, 3), np.uint8)
    rows[1::2] = 51  # alternate rows 0 and 51: every vertical step is 51 / 255 = 0.2
    assert gq.roughness(rows) == pytest.approx(0.2)
    assert gq.roughness(rows.transpose(1, 0, 2)) == pytest.approx(0.0)  # horizontal stripes only: no vertical step
    assert gq.roughness(np.stack([rows, np.zeros_like(rows)])) == pytest.approx(0.1)  # averaged over images


def test_diversity_is_the_mean_difference_over_every_pair_of_candidates():
    candidates = np.stack([np.full((2, 2, 3), v, np.uint8) for v in (0, 10, 40)])
    assert gq.diversity(candidates) == pytest.approx((10 + 40 + 30) / 3)
    assert gq.diversity(candidates[:1]) == 0.0


def test_score_pairs_each_candidate_with_its_own_frames_future():
    truth = np.stack([np.full((16, 16, 3), v, np.uint8) for v in (0, 200)])
    candidates = np.stack([np.stack([t, t]) for t in truth])  # both candidates of each frame are its true future
    scores = gq.score(candidates, truth)
    assert scores["psnr_db"] == float("inf") and scores["ssim"] == pytest.approx(1.0)
    assert scores["diversity"] == 0.0 and scores["roughness"] == 0.0
    assert gq.score(candidates[::-1], truth)["psnr_db"] < 10  # swapped: each frame scored against the other's


def test_eval_rows_keep_the_future_inside_the_episode(small_demos_root):
    from benchmarks.lowlevel_fit import load_demos, split

    demos = load_demos(small_demos_root)
    _, held = split(demos)
    rows = gq.eval_rows(demos, held, horizon=4, count=3)
    assert len(rows) == 3 and bool((rows + 4 <= demos.last[rows]).all()) and set(rows.tolist()) <= set(held.tolist())
    with pytest.raises(SystemExit, match="20 steps ahead"):
        gq.eval_rows(demos, held, horizon=20, count=3)


def test_a_short_run_writes_metrics_per_sampling_steps(small_demos_root, tmp_path, one_thread):
    out = tmp_path / "quality.json"
    gq.main(["--steps", "2", "--eval-every", "1", "--batch-size", "4", "--sampling-steps", "2,3",
             "--candidates", "2", "--demos", str(small_demos_root), "--out", str(out), "--work", str(tmp_path / "m"),
             "--set", "subgoal.horizon=2"])
    result = json.loads(out.read_text())
    assert result["commit"] and [p["step"] for p in result["curve"]] == [1, 2]
    for point in result["curve"]:
        assert set(point["by_sampling_steps"]) == {"2", "3"} and 0 <= point["true_roughness"] <= 1
        for metrics in point["by_sampling_steps"].values():
            assert set(metrics) == {"roughness", "psnr_db", "ssim", "diversity"} and metrics["diversity"] > 0
    assert result["subgoal"]["sampling_steps"] == 10 and result["subgoal"]["horizon"] == 2  # the config restored
    assert (tmp_path / "m" / "subgoal" / "model.safetensors").is_file() and result["copy_current"]["diversity"] == 0.0
    assert result["eval_frames"] == 10 + 4  # the held-out frames with one 2 steps ahead: of 12 and of 6


def test_copying_the_current_frame_is_scored_against_the_frame_horizon_steps_later(small_demos_root, one_thread):
    from benchmarks.image_metrics import psnr
    from benchmarks.lowlevel_fit import load_demos, make_part_policy, split
    from lerobot_videoglue.policies.resize import resize

    demos = load_demos(small_demos_root)
    policy = make_part_policy("videoglue_subgoal", demos, 0, ["subgoal.horizon=2"])
    rows = gq.eval_rows(demos, split(demos)[1], horizon=2, count=3)
    frames = demos.frames.float() / 255  # (N, 3, H, W), rows in dataset order
    size = policy.subgoal.image_size
    current, future = (gq.to_uint8(resize(frames[r], size)) for r in (rows, rows + 2))
    baseline = gq.copy_current(policy, demos, rows)
    assert baseline["psnr_db"] == pytest.approx(np.mean([psnr(c, f) for c, f in zip(current, future, strict=True)]))
    assert baseline["diversity"] == 0.0 and baseline["roughness"] == pytest.approx(gq.roughness(current))


def test_the_results_section_lists_every_evaluation_beside_the_copy_of_the_current_frame():
    from benchmarks.part_results import generator_quality_section

    metrics = {"roughness": 0.04, "psnr_db": 30.0, "ssim": 0.9, "diversity": 3.0}
    result = {"commit": "abc", "subgoal": {"image_size": [32, 32], "horizon": 20}, "episodes": 60,
              "candidates": 4, "eval_frames": 24,
              "curve": [{"step": s, "true_roughness": 0.035, "by_sampling_steps": {"5": metrics, "50": metrics}}
                        for s in (2000, 4000)],
              "copy_current": {**metrics, "psnr_db": 33.3, "diversity": 0.0}}
    text = "\n".join(generator_quality_section(result))
    assert text.count("| 30.0 | 0.900 | 3.0 |") == 4 and "| 4000 | 50 | 0.040 (0.035) |" in text
    assert "| the current frame as the prediction | - | 0.040 | 33.3 | 0.900 | - |" in text
