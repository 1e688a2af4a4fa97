"""The VideoGlue benchmarks: their `--smoke` modes run every code path through LeRobot's scripts and write the
result JSON; the ranking's metrics and distractors are checked on images and logits with known answers."""

import argparse
import json

import cv2
import numpy as np
import pytest
import torch
from torchvision.transforms.functional import gaussian_blur

from benchmarks import classifier_ranking, oracle_subgoals, videoglue_ablation
from benchmarks.videoglue_runs import (
    add_part_benchmark_arguments,
    benchmark_tasks,
    make_demos,
    part_options,
    set_run_environment,
)

TASKS = "door-open-v3,button-press-v3"


@pytest.fixture(scope="module")
def demos_folder(tmp_path_factory):
    """One tiny demo dataset (2 tasks x 1 episode, 64 x 64) shared by the three smoke runs."""
    set_run_environment()
    work = tmp_path_factory.mktemp("bench") / "demos_smoke"
    make_demos(work, TASKS.split(","), 1, 64, in_process=True)
    return work


def test_classifier_ranking_smoke_scores_both_augmentations(demos_folder, tmp_path):
    out = tmp_path / "ranking.json"
    classifier_ranking.main(["--smoke", "--tasks", TASKS, "--demos", str(demos_folder), "--work", str(tmp_path),
                             "--out", str(out)])
    result = json.loads(out.read_text())
    assert result["queries"] > 0 and len(result["load_average_start"]) == 3 and result["cpu_count"] >= 1
    for name in ("desync", "sync"):
        metrics = result["variants"][name]
        assert 0.0 <= metrics["top1"] <= 1.0 and 0.0 <= metrics["auc"] <= 1.0
        assert set(metrics["true_beats"]) == set(classifier_ranking.DISTRACTORS) and metrics["train_steps"] == 2


def test_oracle_subgoals_smoke_runs_both_low_levels(demos_folder, tmp_path):
    out = tmp_path / "oracle.json"
    oracle_subgoals.main(["--smoke", "--tasks", TASKS, "--demos", str(demos_folder), "--work", str(tmp_path),
                          "--out", str(out)])
    result = json.loads(out.read_text())
    for name in ("desync", "sync"):
        episodes = result["variants"][name]["episodes"]
        assert set(episodes) == set(TASKS.split(",")) and all(len(e) == 1 for e in episodes.values())
        assert all(0 < e[0]["steps"] <= 25 for e in episodes.values())
    desync = result["variants"]["desync"]["episodes"]
    assert result["episodes"] == [{"task": t, "seed": e["seed"], "success": e["success"]} for t in TASKS.split(",")
                                  for e in desync[t]]
    # --models drives checkpoints trained elsewhere (here the sync one) without training, named as given
    given = tmp_path / "given.json"
    trained = tmp_path / "train_sync" / "checkpoints" / "last" / "pretrained_model"
    oracle_subgoals.main(["--smoke", "--tasks", TASKS, "--models", f"mine={trained}", "--out", str(given),
                          "--pictures", str(tmp_path / "pictures"), "--first-seed", "1000"])
    again = json.loads(given.read_text())
    for task, (episode,) in again["variants"]["mine"]["episodes"].items():
        outcome = "success" if episode["success"] else "failure"
        assert episode["seed"] == 1000
        picture = cv2.imread(str(tmp_path / "pictures" / "mine" / f"{task}_seed1000_{outcome}.png"))
        assert picture.shape[0] == 2 * (again["image_size"] + 2) + 2  # frames above subgoals
    assert list(again["variants"]) == ["mine"] and again["variants"]["mine"]["train_steps"] == 2
    assert again["commit"] and again["cpu_count"] > 0
    assert again["steps"] is None and again["train_episodes_per_task"] is None  # not this run's training
    assert [e["task"] for e in again["episodes"]] == TASKS.split(",")
    with pytest.raises(SystemExit, match="expected name="):
        oracle_subgoals.main(["--smoke", "--tasks", TASKS, "--models", str(trained), "--out", str(given)])


def test_an_episode_picture_puts_each_decisions_frame_above_its_subgoal_and_the_last_frame_at_the_end():
    h, w, pad = 6, 8, 2
    frames = [np.full((h, w, 3), 10 * (i + 1), np.uint8) for i in range(3)]
    goals = [torch.full((1, 3, h, w), 0.8) for _ in range(3)]
    last = np.full((h, w, 3), 123, np.uint8)
    sheet = oracle_subgoals.episode_picture(list(zip(frames, goals, strict=True)), last)
    columns = 4  # three decisions and the last frame

    def tile(row: int, col: int) -> np.ndarray:
        x = sheet.shape[1] - (columns - col) * (w + pad)
        y = pad + row * (h + pad)
        return sheet[y:y + h, x:x + w]

    assert sheet.shape[0] == 2 * (h + pad) + pad
    for col in range(3):
        assert (tile(0, col) == 10 * (col + 1)).all() and (tile(1, col) == 204).all()
    assert (tile(0, 3) == 123).all() and (tile(1, 3) == 255).all()  # no subgoal after the last frame


def test_videoglue_ablation_smoke_fills_its_rows(demos_folder, tmp_path):
    # the rows that share the full combination, and the baseline (each row costs a lerobot-eval)
    rows = ["videoglue", "no_filtering", "K=16", "lerobot_diffusion"]
    out = tmp_path / "ablation.json"
    videoglue_ablation.main(["--smoke", "--variants", ",".join(rows), "--demos", str(demos_folder), "--work",
                             str(tmp_path), "--out", str(out)])
    result = json.loads(out.read_text())
    assert list(result["table"]) == rows
    (seed,) = result["per_seed"].values()
    assert all(set(s) == set(videoglue_ablation.SMOKE.tasks) for s in seed["success"].values())
    assert seed["train_wall_s"]["lerobot_diffusion_steps"] == 2
    assert set(seed["train_steps"]) == {"subgoal", "lowlevel_desync_true", "classifier_desync_true"}


def test_ranking_metrics_count_strict_wins_and_pairwise_order():
    # row 0: the true pair wins; row 1: it ties the best distractor (not a win); row 2: it loses to two.
    logits = np.array([[5.0, 1, 2, 3, 4, 0, -1, -2],
                       [4.0, 4, 0, 0, 0, 0, 0, 0],
                       [1.0, 2, 3, 0, 0, 0, 0, 0]])
    metrics = classifier_ranking.ranking_metrics(logits)
    assert metrics["top1"] == pytest.approx(1 / 3)
    assert metrics["true_beats"]["other_task"] == pytest.approx(1 / 3)  # column 1: 1 < 5, 4 = 4, 2 > 1
    assert metrics["true_beats"]["reversed"] == pytest.approx(2 / 3)  # column 2: 2 < 5, 0 < 4, 3 > 1
    # AUC by hand: 3 positives x 21 negatives; pairs won count 1, ties 1/2
    positives, negatives = logits[:, 0], logits[:, 1:].ravel()
    expected = ((positives[:, None] > negatives).sum() + 0.5 * (positives[:, None] == negatives).sum()) / 63
    assert metrics["auc"] == pytest.approx(expected)


def test_distractors_corrupt_the_subgoal_where_they_should():
    red = torch.zeros(3, 16, 16)
    red[0] = 1.0
    green = torch.zeros(3, 16, 16)
    green[1] = 1.0
    assert torch.allclose(classifier_ranking.colour_shift(red), green, atol=1e-5)  # a third of a turn
    image = torch.rand(3, 64, 64)
    # torchvision's Gaussian blur with the same kernel (4 sigma + 1 taps, sigma 1.5 px at 64 px) away from the border
    reference = gaussian_blur(image, kernel_size=7, sigma=1.5)
    assert torch.allclose(classifier_ranking.blur(image)[:, 4:-4, 4:-4], reference[:, 4:-4, 4:-4], atol=1e-5)
    cut = classifier_ranking.cutout(image, np.array([10.0, 20.0]))  # (u, v): column 10, row 20
    changed = (cut != image).any(dim=0).nonzero()
    assert (cut[:, 12:28, 2:18] == 0.5).all() and changed[:, 0].min() >= 12 and changed[:, 1].max() < 18
    pasted = classifier_ranking.second_gripper(image, np.array([10.0, 20.0]))
    assert torch.equal(pasted[:, 12:28, 23:39], image[:, 12:28, 2:18])  # copied a third of the width to the right
    assert torch.equal(pasted[:, 12:28, 2:18], image[:, 12:28, 2:18])


def test_part_options_take_only_that_parts_fields_of_the_tiny_config():
    lowlevel = part_options("videoglue_lowlevel")
    assert lowlevel[0] == "--policy.type=videoglue_lowlevel" and "--policy.mode=susie" in lowlevel
    assert any(o.startswith("--policy.lowlevel=") and '"diffusion_head"' in o for o in lowlevel)
    others = ("--policy.subgoal", "--policy.classifier", "--policy.num_candidates", "--policy.device")
    assert not any(o.startswith(others) for o in lowlevel)
    assert any(o.startswith("--policy.subgoal=") and '"video_frames": 6' in o
               for o in part_options("videoglue_subgoal", "videoglue_unipi_tiny"))
    with pytest.raises(ValueError, match="policy_type"):
        part_options("videoglue")


def test_ablation_links_the_other_benchmarks_parts_or_names_the_missing_one(tmp_path):
    oracle = tmp_path / "oracle"
    for variant in ("desync", "sync"):
        (oracle / f"train_{variant}").mkdir(parents=True)
        (oracle / f"train_{variant}.time.json").write_text('{"wall_s": 1.0}')
        (oracle / f"train_{variant}.log").write_text("")
    linked = videoglue_ablation.link_parts(tmp_path / "seed", oracle, None)
    assert len(linked) == 2
    assert (tmp_path / "seed" / "lowlevel_desync_false").resolve() == (oracle / "train_sync").resolve()
    assert (tmp_path / "seed" / "lowlevel_desync_true.time.json").read_text() == '{"wall_s": 1.0}'
    with pytest.raises(FileNotFoundError, match="classifier-from"):
        videoglue_ablation.link_parts(tmp_path / "seed", None, tmp_path / "nothing")


@pytest.mark.parametrize("minimum", [3, 5])
def test_benchmark_tasks_needs_the_minimum_the_arguments_were_built_with(minimum, capsys):
    parser = argparse.ArgumentParser(prog="bench")
    add_part_benchmark_arguments(parser, "bench", "part", min_tasks=minimum)
    parser.add_argument("--smoke", action="store_true")
    names = [f"task-{i}" for i in range(minimum)]
    assert benchmark_tasks(parser, parser.parse_args(["--tasks", ",".join(names)])) == names
    assert benchmark_tasks(parser, parser.parse_args(["--tasks", ",".join(names), "--smoke"])) == names[:2]
    with pytest.raises(SystemExit):
        benchmark_tasks(parser, parser.parse_args(["--tasks", ",".join(names[1:])]))
    assert f"bench: error: --tasks: the benchmark needs >= {minimum} tasks" in capsys.readouterr().err
