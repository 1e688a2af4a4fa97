"""The Meta-World suite: blind baselines (their maths, the env loop's success rule, the demos they replay), the rule
that picks the suite, the intervals (against SciPy), and RESULTS.md generated from the JSONs with a --check."""

import json
from pathlib import Path

import numpy as np
import pytest
from lerobot.datasets.lerobot_dataset import LeRobotDataset
from scipy import stats

from benchmarks.suite import blind, report, run
from benchmarks.suite import protocol as p
from benchmarks.suite.stats import paired_difference, wilson
from benchmarks.suite.tasks import select_suite, success_rates
from dataset_tools.expert_rollouts import record_episode
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
from lerobot_videoglue.envs.metaworld_tasks import AVDC_TASKS, task_names


@pytest.mark.parametrize(("k", "n"), [(0, 10), (3, 10), (10, 10), (1, 30), (29, 30), (17, 25)])
def test_wilson_interval_equals_scipy(k: int, n: int) -> None:
    reference = stats.binomtest(k, n).proportion_ci(method="wilson")
    rate = wilson(k, n)
    assert rate.rate == k / n
    assert rate.low == pytest.approx(reference.low, abs=1e-12) and rate.high == pytest.approx(reference.high, abs=1e-12)
    with pytest.raises(ValueError, match="0 <= successes <= n"):
        wilson(n + 1, n)


def test_paired_difference_equals_scipy_paired_t_interval() -> None:
    rng = np.random.default_rng(0)
    a, b = rng.random(30).round(), rng.random(30).round()
    reference = stats.ttest_rel(a, b).confidence_interval(0.95)
    d = paired_difference(a.tolist(), b.tolist())
    assert d.mean == pytest.approx(float(np.mean(a - b))) and d.n == 30
    assert (d.low, d.high) == pytest.approx((reference.low, reference.high), abs=1e-12)
    same = paired_difference([1.0, 0.0, 1.0], [0.0, -1.0, 0.0])
    assert (same.low, same.mean, same.high) == (1.0, 1.0, 1.0)  # constant differences: no spread


def _demo(seed: int, actions: list[list[float]], pixel: int = 0) -> blind.Demo:
    return blind.Demo(seed, np.array(actions, np.float32), np.full((4, 4, 3), pixel, np.uint8))


def test_mean_sequence_averages_the_demos_still_running() -> None:
    demos = [_demo(0, [[1, 0, 0, 0], [3, 0, 0, 0]]), _demo(1, [[3, 2, 0, 0]]), _demo(2, [[2, 1, 0, 1]] * 3)]
    mean = blind.mean_sequence(demos)
    assert mean.shape == (3, 4)
    assert np.allclose(mean[0], [2, 1, 0, 1 / 3]) and np.allclose(mean[1], [2.5, 0.5, 0, 0.5])
    assert np.allclose(mean[2], [2, 1, 0, 1])  # only the longest demo is still running


def test_nearest_demo_is_the_smallest_pixel_distance_and_replay_ends_in_zeros() -> None:
    demos = [_demo(0, [[1, 1, 1, 1]], pixel=10), _demo(1, [[2, 2, 2, 2]], pixel=200), _demo(2, [[3] * 4], pixel=120)]
    assert blind.nearest_demo(np.full((4, 4, 3), 150, np.uint8), demos).seed == 2
    assert blind.nearest_demo(np.zeros((4, 4, 3), np.uint8), demos).seed == 0  # no uint8 wrap-around
    act = blind.replay(np.array([[1, 2, 3, 4]], np.float32))
    assert act(0).tolist() == [1, 2, 3, 4] and act(1).tolist() == [0, 0, 0, 0]


def test_constant_grid_is_every_hand_direction_with_both_gripper_states() -> None:
    grid = {tuple(a) for a in blind.constant_grid()}
    assert len(grid) == 3 ** 3 * 2 and (0.0, 1.0, -1.0, 1.0) in grid and (0.0, 0.0, 0.0, -1.0) in grid


class ScriptedEnv:
    """Succeeds at step `at` (1-based) with reward 1 per step; records the seeds it was reset with."""

    def __init__(self, at: int | None) -> None:
        self.at, self.seeds, self.t = at, [], 0

    def reset_without_render(self, seed: int) -> None:
        self.seeds.append(seed)
        self.t = 0

    def step_without_render(self, action: np.ndarray) -> tuple[float, bool]:
        self.t += 1
        return 1.0, self.t == self.at


def test_an_episode_succeeds_at_its_first_success_and_stops_there() -> None:
    env = ScriptedEnv(at=7)
    assert blind.run_episode(env, 3, lambda t: np.zeros(4), 20) == (True, 7, 7.0) and env.seeds == [3]
    assert blind.run_episode(ScriptedEnv(at=21), 0, lambda t: np.zeros(4), 20) == (False, 20, 20.0)
    assert blind.run_episode(ScriptedEnv(at=20), 0, lambda t: np.zeros(4), 20)[0]  # the last step counts


def test_demos_are_the_ones_the_demo_generator_keeps() -> None:
    env = MetaWorldRGBDEnv("reach-v3", cameras=[p.CAMERA], image_size=p.IMAGE_SIZE, episode_length=120)
    try:
        demos = blind.collect_demos(env, 2, 120)
        recorded = [record_episode(env, demo.seed, p.STEPS_AFTER_SUCCESS) for demo in demos]
    finally:
        env.close()
    assert [d.seed for d in demos] == [p.DEMO_SEED, p.DEMO_SEED + 1]
    for demo, (frames, solved) in zip(demos, recorded, strict=True):
        assert solved and np.array_equal(demo.actions, np.stack([f["action"] for f in frames]))
        assert np.array_equal(demo.first_image, frames[0][f"observation.images.{p.CAMERA}"])


def _blind_table(rates: dict[str, dict[str, int]], n: int = 20) -> dict:
    """A complete blind.json: `rates[task][baseline]` successes of n seeds (missing tasks: expert 0)."""
    episodes = []
    for task in task_names():
        for baseline in p.BASELINES:
            wins = rates.get(task, {}).get(baseline, 0)
            episodes += [{"task": task, "baseline": baseline, "seed": s, "success": s < wins} for s in range(n)]
    return {"complete": True, "episodes": episodes}


def test_the_suite_is_where_the_expert_succeeds_and_no_blind_policy_does_avdc_tasks_first() -> None:
    passing = {"expert": 19, "still": 0, "constant": 2, "replay-mean": 1, "replay-nearest": 20}  # 95 %, 10 %: in
    table = {t: passing for t in ("window-open-v3", "push-v3", "reach-v3", "hammer-v3", "door-open-v3",
                                  "assembly-v3", "sweep-v3")}
    table["pick-place-v3"] = {**passing, "expert": 18}  # 90 %: out
    table["drawer-open-v3"] = {**passing, "constant": 3}  # 15 %: out
    suite = select_suite(_blind_table(table))
    assert suite.qualifying == sorted(suite.qualifying, key=lambda t: (t not in AVDC_TASKS,
                                                                       AVDC_TASKS.index(t) if t in AVDC_TASKS else t))
    assert suite.tasks == ["door-open-v3", "hammer-v3", "assembly-v3", "push-v3", "reach-v3", "sweep-v3"]
    assert "window-open-v3" in suite.qualifying and "pick-place-v3" not in suite.qualifying
    assert "drawer-open-v3" not in suite.qualifying and suite.rule == p.RULE
    assert success_rates(_blind_table(table)["episodes"])["door-open-v3"]["expert"] == 0.95
    with pytest.raises(ValueError, match="only 2 tasks pass"):
        select_suite(_blind_table({"push-v3": passing, "reach-v3": passing}))
    with pytest.raises(ValueError, match="not complete"):
        select_suite({**_blind_table(table), "complete": False})


def test_the_blind_smoke_run_writes_every_baseline_and_resumes(tmp_path: Path) -> None:
    out = tmp_path / "blind.json"
    blind.main(["--smoke", "--tasks", "reach-v3", "--workers", "1", "--out", str(out)])
    first = json.loads(out.read_text())
    assert {(e["baseline"], e["seed"]) for e in first["episodes"]} == {(b, s) for b in p.BASELINES for s in (0, 1)}
    assert all(e["success"] for e in first["episodes"] if e["baseline"] == "expert") and not first["complete"]
    with pytest.raises(SystemExit, match="exists: pass --resume"):
        blind.main(["--smoke", "--tasks", "reach-v3", "--workers", "1", "--out", str(out)])
    blind.main(["--smoke", "--tasks", "reach-v3,door-open-v3", "--workers", "1", "--resume", "--out", str(out)])
    both = json.loads(out.read_text())
    assert [t["task"] for t in both["tasks"]] == ["door-open-v3", "reach-v3"]
    assert [e for e in both["episodes"] if e["task"] == "reach-v3"] == first["episodes"]  # kept, not rerun
    with pytest.raises(SystemExit, match="another config"):
        blind.main(["--tasks", "reach-v3", "--workers", "1", "--resume", "--out", str(out)])  # not the smoke's


def _write_results(root: Path, runs: list[dict]) -> None:
    table = _blind_table({t: {"expert": 20, "constant": 1 if t == "push-v3" else 0}
                          for t in ("door-open-v3", "hammer-v3", "assembly-v3", "push-v3", "reach-v3", "sweep-v3")})
    table.update(config={"eval_seeds": list(range(20)), "camera": "corner2", "image_size": 64, "episode_length": 200,
                         "demo_seed": 100, "demos_per_task": 10}, commit="abc1234", seconds=600.0,
                 machine={"cpu_count": 2, "processor": "x86_64"}, load_average_start=[1.0], load_average_end=[2.0])
    (root / "runs").mkdir(parents=True)
    (root / "blind.json").write_text(json.dumps(table))
    (root / "suite.json").write_text(json.dumps(select_suite(table).__dict__))
    for i, entry in enumerate(runs):
        (root / "runs" / f"{i}.json").write_text(json.dumps(entry))


def _run(policy: str, seed: int, wins: int) -> dict:
    episodes = [{"task": "push-v3", "seed": s, "success": s < wins} for s in range(10)]
    return {"policy": policy, "training_seed": seed, "budget": "cpu", "commit": "abc1234", "episodes": episodes}


def test_results_md_pools_seeds_beside_blind_baselines_and_check_catches_drift(tmp_path: Path) -> None:
    runs = [_run("videoglue-susie", 0, 6), _run("videoglue-susie", 1, 8), _run("videoglue-susie-k1", 0, 2),
            _run("videoglue-unipi", 0, 3)]
    runs[3]["episodes"] = runs[3]["episodes"][:5]  # another episode set: its own baseline rows
    _write_results(tmp_path / "suite", runs)
    out = tmp_path / "RESULTS.md"
    assert report.main(["--results", str(tmp_path / "suite"), "--out", str(out), "--check"]) == 1  # not written yet
    assert report.main(["--results", str(tmp_path / "suite"), "--out", str(out)]) == 0
    assert report.main(["--results", str(tmp_path / "suite"), "--out", str(out), "--check"]) == 0
    text = out.read_text()
    susie = next(line for line in text.splitlines() if line.startswith("| videoglue-susie |"))
    assert f"| 2 | cpu | ?, ? | {'- | ' * 3}70% [" in susie  # 14 of 20 on push-v3, over both training seeds
    same = stats.binomtest(1, 10).proportion_ci(method="wilson")  # constant: seed 0 of 0..9 succeeds
    constant = [line for line in text.splitlines() if line.startswith("| *constant* |")]
    assert len(constant) == 2 and f"10% [{same.low:.0%}, {same.high:.0%}]" in constant[0]  # one per episode set
    lines = text.splitlines()
    row = {name: lines.index(next(line for line in lines if line.startswith(f"| {name} |")))
           for name in ("videoglue-susie", "videoglue-susie-k1", "videoglue-unipi")}
    assert lines.index(constant[0]) < row["videoglue-susie"] < row["videoglue-susie-k1"]  # same episodes: one block
    assert row["videoglue-susie-k1"] < lines.index(constant[1]) < row["videoglue-unipi"]
    k1 = next(line for line in text.splitlines() if line.startswith("- videoglue-susie - videoglue-susie-k1:"))
    assert "+40.0% [" in k1 and k1.endswith("over 10 episodes, training seeds 0")  # the seed both ran: 0.6 - 0.2
    assert (tmp_path / "suite" / "success.png").stat().st_size > 0
    out.write_text(text.replace("70%", "71%"))
    assert report.main(["--results", str(tmp_path / "suite"), "--out", str(out), "--check"]) == 1


@pytest.mark.parametrize(("total_s", "verdict"), [(1199.0, "within"), (1201.0, "over")])
def test_the_demo_section_weighs_its_wall_time_against_the_budget_beside_the_blind_baselines(
        tmp_path: Path, total_s: float, verdict: str) -> None:
    blind = {"episodes": 5, **{b: i for i, b in enumerate(p.BASELINES)}}
    demo = {"argv": "--out outputs/demo", "scale": "tiny", "mode": "unipi", "train_steps": 500, "commit": "abc1234",
            "cpu_count": 2, "load_average_start": [0.1, 0, 0], "load_average_end": [1.9, 0, 0], "total_s": total_s,
            "stages": [{"stage": "train", "seconds": 600.4}], "success": {"push-v3": {"successes": 3, "episodes": 5}},
            "blind": {"push-v3": blind}}
    text = "\n".join(report.demo_section(demo))
    assert f"**{total_s / 60:.1f} minutes**, {verdict} the 20-minute budget (train 600 s)" in text
    assert "| push-v3 | 3 / 5 | 0 / 5 | 1 / 5 | 2 / 5 | 3 / 5 | 4 / 5 |" in text  # expert, still, ... in order
    assert "commit abc1234, 2 cores, load average 0.1 -> 1.9" in text
    _write_results(tmp_path / "suite", [_run("videoglue-susie", 0, 6)])
    (tmp_path / "suite" / "demo_tiny.json").write_text(json.dumps(demo))
    out = tmp_path / "RESULTS.md"
    assert report.main(["--results", str(tmp_path / "suite"), "--out", str(out)]) == 0
    assert "## The main job (`make demo`)" in out.read_text()


def test_an_eval_only_variant_pairs_with_its_base_only_where_both_acted_with_one_checkpoint() -> None:
    trained, again = {"steps": 1250, "wall_s": 2504.4}, {"steps": 1250, "wall_s": 2364.3}
    base, variant = _run("avdc", 0, 6), _run("avdc-k4", 0, 2)
    base["training"], variant["training"] = {**trained, "reused": False}, {**trained, "reused": True}
    assert report.same_checkpoint_or_own(base, variant) and report.same_checkpoint_or_own(variant, base)
    variant["training"] = {**again, "reused": True}  # the base was retrained since: another checkpoint
    assert not report.same_checkpoint_or_own(base, variant)
    base["training"], variant["training"] = {**trained, "reused": False}, {**again, "reused": False}
    assert report.same_checkpoint_or_own(base, variant)  # a variant that trains: paired by training seed
    stale = _run("avdc-k4", 1, 2)
    stale["training"] = {**again, "reused": True}
    base_1 = {**_run("avdc", 1, 6), "training": {**trained, "reused": False}}
    lines = report.runs_section([{**base, "training": {**trained, "reused": False}}, base_1,
                                 {**variant, "training": {**trained, "reused": True}}, stale],
                                {"tasks": ["push-v3"]}, {"episodes": []})
    paired = next(line for line in lines if line.startswith("- avdc - avdc-k4:"))
    assert "+40.0% [" in paired and paired.endswith("training seeds 0")  # seed 1's variant used another checkpoint


def test_a_run_json_without_the_interface_fields_is_refused(tmp_path: Path) -> None:
    _write_results(tmp_path / "suite", [{"policy": "videoglue-susie", "episodes": []}])
    with pytest.raises(SystemExit, match=r"0.json: no \['training_seed', 'budget', 'commit'\]"):
        report.load_results(tmp_path / "suite")
    (tmp_path / "suite" / "runs" / "0.json").write_text(json.dumps(_run("my-policy", 0, 1)))
    with pytest.raises(SystemExit, match="policy 'my-policy' is none of"):
        report.load_results(tmp_path / "suite")


def test_the_committed_results_md_is_what_the_committed_jsons_give() -> None:
    assert report.main(["--check"]) == 0, "run python -m benchmarks.suite.report and commit benchmarks/RESULTS.md"


@pytest.mark.parametrize("suffix", ["sync", "reg", "goalstate"])
def test_videoglue_training_variants_set_the_fields_they_name(suffix: str) -> None:
    """Each training variant's options parse into VideoGlue's config as lerobot-train would parse them (draccus),
    and every field they name takes the value they give."""
    import draccus

    from lerobot_videoglue.policies.videoglue.configuration_videoglue import VideoGlueConfig

    options = run.VARIANTS[suffix].train_options
    config = draccus.parse(VideoGlueConfig, args=[o.replace("--policy.", "--", 1) for o in options])
    for option in options:
        path, value = option.removeprefix("--policy.").split("=")
        field = config
        for name in path.split("."):
            field = getattr(field, name)
        assert str(list(field) if isinstance(field, tuple) else field).replace(" ", "").lower() == value.lower(), option


def test_policy_names_resolve_to_their_training_and_variants_share_it() -> None:
    spec, trained = run.resolve("videoglue-unipi-k1")
    assert trained == "videoglue-unipi" and spec.eval_options == ("--policy.filter_subgoals=false",)
    spec, trained = run.resolve("videoglue-susie-sync")
    assert trained == "videoglue-susie-sync" and "--policy.lowlevel.desync_aug=false" in spec.train_options
    spec, trained = run.resolve("videoglue-susie-reg")
    assert trained == "videoglue-susie-reg" and spec.train_options[-1] == "--policy.lowlevel.action_head=regression"
    spec, trained = run.resolve("videoglue-susie-goalstate")  # a training of its own, every option of the low level
    assert trained == "videoglue-susie-goalstate" and spec.train_options[1:] == run.GOAL_READING_LOWLEVEL
    assert run.resolve("avdc")[0].dataset == "video"
    spec, trained = run.resolve("avdc-tuned")
    assert trained == "avdc" and spec.dataset == "video" and spec.eval_options == ("--policy.tuned_controller=true",)
    spec, trained = run.resolve("avdc-k4")
    assert trained == "avdc" and spec.eval_options == ("--policy.num_videos=4",)
    spec, trained = run.resolve("act-window")
    assert trained == "act-window" and spec.crop == p.WORKSPACE_CROP
    assert spec.train_options == run.POLICIES["act"].train_options
    assert run.resolve("avdc-window")[0].dataset == "video" and run.resolve("avdc")[0].crop is None
    spec, trained = run.resolve("videoglue-susie-reg-window")  # stacked: both trainings' options, the window
    assert trained == "videoglue-susie-reg-window" and spec.crop == p.WORKSPACE_CROP
    assert spec.train_options == run.resolve("videoglue-susie-reg")[0].train_options
    spec, trained = run.resolve("videoglue-susie-window-k1")  # an eval-only variant on top acts with its checkpoint
    assert trained == "videoglue-susie-window" and spec.crop == p.WORKSPACE_CROP
    assert spec.eval_options == ("--policy.filter_subgoals=false",)
    with pytest.raises(SystemExit, match="one of"):
        run.resolve("avdc-window-reg")  # -reg is VideoGlue's
    for bad in ("avdc-k1", "videoglue-susie-k4", "videoglue-susie-tuned", "videoglue-susie-k9", "pi0"):
        with pytest.raises(SystemExit, match="one of"):
            run.resolve(bad)


def test_a_smoke_run_writes_the_run_interface_and_a_variant_reuses_the_training(tmp_path: Path, monkeypatch) -> None:
    commands, run_script = [], run.run_script
    monkeypatch.setattr(run, "run_script", lambda name, args, *rest: (commands.append((name, args)),
                                                                      run_script(name, args, *rest))[1])
    outs = {}
    for policy in ("videoglue-susie", "videoglue-susie-k1", "diffusion", "diffusion-window"):
        outs[policy] = json.loads(run.main(["--policy", policy, "--training-seed", "0", "--smoke", "--work",
                                            str(tmp_path), "--out", str(tmp_path / f"{policy}.json")]).read_text())
    for policy, result in outs.items():
        assert {"policy", "training_seed", "budget", "commit", "episodes"} <= set(result) and result["policy"] == policy
        assert result["episodes"] == [{"task": "reach-v3", "seed": 0, "success": result["episodes"][0]["success"]}]
        assert result["training"]["samples"] == result["training"]["steps"] * result["budget"]["batch_size"]
    assert outs["videoglue-susie-k1"]["training"]["reused"] and not outs["diffusion"]["training"]["reused"]
    assert outs["videoglue-susie-k1"]["config"]["eval_options"] == ["--policy.filter_subgoals=false"]
    assert outs["diffusion-window"]["config"]["crop"] == list(p.WORKSPACE_CROP)
    assert outs["diffusion"]["config"]["crop"] is None
    assert not outs["diffusion-window"]["training"]["reused"]  # its own demos and training
    window_demos = LeRobotDataset("local/demos_window", root=tmp_path / "smoke" / "demos_window" / "demos")
    whole_demos = LeRobotDataset("local/demos", root=tmp_path / "smoke" / "demos" / "demos")
    assert window_demos.meta.total_frames == whole_demos.meta.total_frames  # the same episodes, another view
    window = f"--env.crop={list(p.WORKSPACE_CROP)}"
    cropped = [args for name, args in commands if name == "lerobot-eval" and window in args]
    assert len(cropped) == 1 and any("diffusion-window_seed0" in a for a in cropped[0])  # only the window run's


def test_matched_steps_are_the_committed_runs_and_must_fall_on_a_checkpoint(tmp_path: Path, monkeypatch) -> None:
    committed = json.loads((run.RUNS / "videoglue-susie_seed0.json").read_text())["training"]["steps"]
    assert run.matched_steps("videoglue-susie", 0) == committed
    monkeypatch.setattr(run, "RUNS", tmp_path)
    (tmp_path / "act_seed1.json").write_text(json.dumps({"training": {"steps": 260}}))
    with pytest.raises(SystemExit, match="260 steps, not a multiple of 250"):
        run.matched_steps("act", 1)
    with pytest.raises(SystemExit, match="no committed run"):
        run.matched_steps("act", 2)


def test_the_window_variants_crop_is_the_committed_workspace_crop() -> None:
    committed = json.loads(Path("benchmarks/results/workspace_crop.json").read_text())
    suite = report.load_results()[1]
    assert list(p.WORKSPACE_CROP) == committed["crop"] and set(committed["tasks"]) == set(suite["tasks"])


def test_the_learned_flow_is_validated_on_tasks_outside_the_suite_and_avdcs() -> None:
    """The flow network's held-out tasks are never trained on, so they must not be where AVDC is measured."""
    from lerobot_videoglue.correspondence.train_flow import HELD_OUT_TASKS

    _, suite, _ = report.load_results()
    assert suite is not None and not set(HELD_OUT_TASKS) & (set(suite["tasks"]) | set(AVDC_TASKS))
