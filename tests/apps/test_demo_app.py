"""The main job (`python -m apps.demo`) at its smallest: 1 demo per task, 2 training steps, 1 eval episode of 8
steps per task. The report's files exist and hold what lerobot-train and lerobot-eval measured; the paper scale
builds the paper configs' commands; lerobot-train's log lines are parsed into curves."""

import json
import os

import pytest

from apps import demo
from benchmarks.suite import report as results

SMALLEST = ["--demos", "1", "--steps", "2", "--log-freq", "1", "--eval-episodes", "1", "--episode-length", "8",
            "--train-args", ("--policy.text_encoder=hashed --num_workers=0 --batch_size=4 --policy.num_candidates=2 "
            "--policy.subgoal.sampling_steps=2")]


def test_demo_writes_a_report_holding_the_measured_numbers(tmp_path, monkeypatch):
    for key, default in (("OMP_NUM_THREADS", "1"), ("PYTHONPATH", str(demo.REPO)),
                         ("MUJOCO_GL", demo.MUJOCO_GL_DEFAULT)):
        monkeypatch.setenv(key, os.environ.get(key, default))  # the app sets defaults: keep them in this test
    out = tmp_path / "demo"
    assert demo.main(["--out", str(out), *SMALLEST]) == 0

    for name in ("report.md", "report.json", "loss_curves.png", "demos.png", "train.log", "eval.log"):
        assert (out / name).stat().st_size > 0, name
    report, summary = (out / "report.md").read_text(), json.loads((out / "report.json").read_text())
    info = json.loads((out / "eval" / "eval_info.json").read_text())  # lerobot-eval's own record
    assert sorted(summary["success"]) == sorted(demo.DEFAULT_TASKS)
    for entry in info["per_task"]:
        task, successes = entry["task_group"], entry["metrics"]["successes"]
        measured = summary["success"][task]
        assert (measured["successes"], measured["episodes"]) == (sum(successes), len(successes))
        assert len(successes) == 1
        assert f"| {task} | {sum(successes)} | 1 | {100 * sum(successes) / 1:.0f}% |" in report
        assert measured["videos"] and all((out / v).stat().st_size > 0 for v in measured["videos"])
        assert all(v in report for v in measured["videos"])
    assert (out / summary["decision"]).stat().st_size > 0 and summary["decision"] in report
    assert summary["commit"] == demo.RUN_COMMIT != "unknown" and f"Commit {summary['commit']}." in report
    assert summary["blind"] == {} and "No blind baseline covers these tasks" in report  # 8-step episodes
    section = "\n".join(results.demo_section(summary))  # RESULTS.md reads the report as it is written
    assert all(f"| {task} | {r['successes']} / 1 |" in section for task, r in summary["success"].items())

    # The curves are lerobot-train's logged values: one line per step here, the last one in the report.
    logged = [line.split(" loss:")[1].split()[0] for line in (out / "train.log").read_text().splitlines()
              if " smpl:" in line]
    assert summary["curves"]["step"] == [1, 2] and summary["curves"]["loss"] == [float(x) for x in logged]
    assert f"loss {summary['final_metrics']['loss']:.4g}" in report
    step = json.loads((out / "train" / "checkpoints" / "last" / "training_state" / "training_step.json").read_text())
    assert step["step"] == summary["train_steps"] == 2
    assert [s["stage"] for s in summary["stages"]] == ["demos", "train", "eval"]
    assert all(s["seconds"] > 0 for s in summary["stages"]) and sum(s["seconds"] for s in summary["stages"]) <= \
        summary["total_s"]
    assert all(f"| {s['stage']} | {s['seconds']:.1f} |" in report for s in summary["stages"])


def test_paper_scale_runs_the_paper_configs_on_the_chosen_tasks(capsys):
    assert demo.main(["--scale", "paper", "--tasks", "door-open-v3", "--dry-run"]) == 0
    demos, train, evaluate = capsys.readouterr().out.splitlines()
    assert "--tasks door-open-v3 " in demos and "--size 128" in demos and "--episodes 25" in demos
    assert f"--config_path={demo.REPO / 'configs/policy/videoglue_unipi.json'} " in train and "--steps=100000" in train
    assert "--env.task=door-open-v3 " in evaluate and "--env.image_size=128" in evaluate
    assert "--eval.n_episodes=25" in evaluate and "--env.episode_length=500" in evaluate


def test_unknown_task_is_refused_with_its_name(capsys):
    with pytest.raises(SystemExit):
        demo.main(["--tasks", "door-open-v3,dor-close-v3", "--dry-run"])
    assert "dor-close-v3" in capsys.readouterr().err


def test_training_log_lines_become_curves_numbered_by_log_freq():
    text = ("INFO 2026-12-14 00:44:16 ot_train.py:280 Logs will be saved locally.\n"
            "Training:  50%|#####| 500/1000 [..]INFO 2026 ot_train.py:641 step:500 smpl:8K ep:6 epch:0.76 loss:1.25 "
            "grdn:3.3 lr:1.8e-04 subgoal_loss:0.173 classifier_accuracy:0.5\n"
            "INFO 2026 ot_train.py:641 step:1K smpl:16K ep:12 epch:1.5 loss:0.75 grdn:2e-1 lr:1.0e-05 "
            "subgoal_loss:0.1 classifier_accuracy:0.75\n")
    curves = demo.parse_training_log(text, log_freq=500)
    assert curves == {"step": [500, 1000], "loss": [1.25, 0.75], "subgoal_loss": [0.173, 0.1],
                      "classifier_accuracy": [0.5, 0.75]}


def test_the_default_tasks_are_suite_tasks_and_the_report_shows_their_blind_baselines(tmp_path):
    suite = json.loads((demo.REPO / "benchmarks/results/suite/suite.json").read_text())
    assert set(demo.DEFAULT_TASKS) <= set(suite["tasks"])
    blind = demo.blind_results(list(demo.DEFAULT_TASKS), episodes=5, length=200)
    table = json.loads(demo.BLIND_TABLE.read_text())
    for task in demo.DEFAULT_TASKS:  # counted independently from the committed table, seeds 0-4
        for baseline in ("expert", "still", "constant", "replay-mean", "replay-nearest"):
            wins = sum(e["success"] for e in table["episodes"]
                       if e["task"] == task and e["baseline"] == baseline and e["seed"] < 5)
            assert blind[task][baseline] == wins
    assert demo.blind_results(list(demo.DEFAULT_TASKS), episodes=5, length=500) == {}  # another length
    assert demo.blind_results(list(demo.DEFAULT_TASKS), episodes=30, length=200) == {}  # seeds beyond the table

