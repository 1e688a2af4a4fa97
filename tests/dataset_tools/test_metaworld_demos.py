"""Meta-World demos -> LeRobotDataset v3: round trip with delta indices, instructions, nothing half-written."""

from pathlib import Path

import numpy as np
import pytest
import torch
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from dataset_tools import expert_rollouts
from dataset_tools.errors import ConversionError
from dataset_tools.expert_rollouts import record_episode
from dataset_tools.metaworld_demos import generate_demos, main
from dataset_tools.options import OutputOptions
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
from lerobot_videoglue.envs.metaworld_tasks import task_descriptions
from lerobot_videoglue.keys import VIDEO_BACKEND

TASK, CAMERAS, SIZE, OFFSETS = "button-press-v3", ["corner2", "corner3"], 64, [0, 4, 8]


def load(root: Path, offsets: list[int] | None = OFFSETS) -> LeRobotDataset:
    meta = LeRobotDataset(f"local/{root.name}", root=root, video_backend=VIDEO_BACKEND).meta
    keys = [k for k in meta.features if k.startswith("observation.")]
    delta = {k: [o / meta.fps for o in offsets] for k in keys} if offsets else None
    return LeRobotDataset(f"local/{root.name}", root=root, video_backend=VIDEO_BACKEND, delta_timestamps=delta,
                          depth_output_unit="m")


@pytest.fixture(scope="module")
def demo_root(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("demos") / "mw"
    report = generate_demos([TASK], 2, OutputOptions(root, "local/mw", size=(SIZE, SIZE)), cameras=CAMERAS,
                            steps_after_success=2)
    assert report.episodes == {TASK: 2} and report.frames > 0
    return root


def test_dataset_round_trips_with_delta_indices_and_matches_the_env(demo_root):
    ds = load(demo_root)
    assert ds.num_episodes == 2
    env = MetaWorldRGBDEnv(TASK, cameras=CAMERAS, image_size=SIZE)
    try:
        frames, solved = record_episode(env, seed=1, steps_after_success=2)
    finally:
        env.close()
    assert solved
    ep = ds.meta.episodes[1]
    start, length = ep["dataset_from_index"], ep["dataset_to_index"] - ep["dataset_from_index"]
    assert length == len(frames)
    for t in (0, length // 2):
        item = ds[start + t]
        for i, offset in enumerate(OFFSETS):
            want = frames[min(t + offset, length - 1)]
            assert bool(item["observation.state_is_pad"][i]) == (t + offset >= length)
            for cam in CAMERAS:
                rgb = item[f"observation.images.{cam}"][i].permute(1, 2, 0).numpy()
                assert np.abs(rgb - want[f"observation.images.{cam}"] / 255.0).mean() < 0.03  # AV1 is lossy
                depth = item[f"observation.depth.{cam}"][i, 0].numpy()
                near = want[f"observation.depth.{cam}"][..., 0] < 5.0
                np.testing.assert_allclose(depth[near], want[f"observation.depth.{cam}"][..., 0][near], rtol=5e-3)
                mask = item[f"observation.object_mask.{cam}"][i, 0].numpy()
                np.testing.assert_array_equal(mask, want[f"observation.object_mask.{cam}"][..., 0])
                np.testing.assert_allclose(item[f"observation.camera_matrix.{cam}"][i].numpy(),
                                           want[f"observation.camera_matrix.{cam}"], rtol=1e-6)
            torch.testing.assert_close(item["observation.state"][i], torch.from_numpy(want["observation.state"]))
        torch.testing.assert_close(item["action"], torch.from_numpy(frames[t]["action"]))


def test_tasks_are_the_meta_world_instructions_and_episodes_succeed(demo_root):
    ds = load(demo_root, offsets=None)
    assert list(ds.meta.tasks.index) == [task_descriptions()[TASK]]
    assert ds[0]["task"] == "Press a button"
    for ep in range(ds.num_episodes):
        last = ds.meta.episodes[ep]["dataset_to_index"] - 1
        assert bool(ds[last]["next.success"])
    assert ds.meta.total_frames == sum(e["length"] for e in ds.meta.episodes)


def test_existing_root_is_refused_without_overwrite(demo_root, caplog):
    assert main(["--tasks", TASK, "--episodes", "1", "--root", str(demo_root), "--size", str(SIZE)]) == 1
    assert f"{demo_root} already exists: pass --overwrite" in caplog.text
    with pytest.raises(ConversionError, match="--overwrite"):
        generate_demos([TASK], 1, OutputOptions(demo_root))


def test_bad_task_name_is_a_usage_error(tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["--tasks", "buton-press-v3", "--episodes", "1", "--root", str(tmp_path / "x")])
    assert "buton-press-v3" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


def test_interrupted_run_leaves_no_dataset_and_resumes_to_the_full_one(tmp_path, monkeypatch):
    root = tmp_path / "mw"
    calls = {"n": 0}
    real = expert_rollouts.record_episode

    def crash_on_second(env, seed, steps_after_success, action_noise):
        calls["n"] += 1
        if calls["n"] == 2:
            raise KeyboardInterrupt
        return real(env, seed, steps_after_success, action_noise)

    monkeypatch.setattr(expert_rollouts, "record_episode", crash_on_second)
    with pytest.raises(KeyboardInterrupt):
        generate_demos(["reach-v3"], 2, OutputOptions(root, size=(32, 32)), steps_after_success=0)
    assert not root.exists()
    monkeypatch.setattr(expert_rollouts, "record_episode", real)
    generate_demos(["reach-v3"], 2, OutputOptions(root, size=(32, 32), resume=True), steps_after_success=0)
    resumed = load(root, offsets=None)
    assert resumed.num_episodes == 2
    fresh_root = tmp_path / "fresh"
    generate_demos(["reach-v3"], 2, OutputOptions(fresh_root, size=(32, 32)), steps_after_success=0)
    fresh = load(fresh_root, offsets=None)
    assert [e["length"] for e in resumed.meta.episodes] == [e["length"] for e in fresh.meta.episodes]
    for i in (0, resumed.meta.total_frames - 1):
        torch.testing.assert_close(resumed[i]["action"], fresh[i]["action"])


def test_push_to_hub_uploads_the_dataset_at_root_under_the_hub_id(demo_root, monkeypatch):
    from dataset_tools.writer import push_to_hub

    pushed = []
    monkeypatch.setattr(LeRobotDataset, "push_to_hub", lambda self, **kw: pushed.append((self.repo_id, self.root)))
    push_to_hub(demo_root, "someone/mw-demos")
    assert pushed == [("someone/mw-demos", demo_root)]


def test_worker_processes_write_the_same_dataset_as_one_process(tmp_path):
    kwargs = {"cameras": ["corner2"], "steps_after_success": 0}
    generate_demos(["reach-v3", "push-v3"], 2, OutputOptions(tmp_path / "one", size=(32, 32)), **kwargs)
    generate_demos(["reach-v3", "push-v3"], 2, OutputOptions(tmp_path / "two", size=(32, 32), workers=2), **kwargs)
    one, two = load(tmp_path / "one", offsets=None), load(tmp_path / "two", offsets=None)
    assert [e["length"] for e in one.meta.episodes] == [e["length"] for e in two.meta.episodes]
    assert list(one.meta.tasks.index) == list(two.meta.tasks.index)
    for i in range(0, one.meta.total_frames, 17):
        torch.testing.assert_close(one[i]["action"], two[i]["action"])
        torch.testing.assert_close(one[i]["observation.state"], two[i]["observation.state"])


def test_action_noise_moves_the_hand_off_the_experts_path_and_records_the_experts_correction():
    """With noise the env executes a perturbed action, yet each recorded action is what the scripted expert
    commands in the recorded state; the same seed gives the same episode, and without noise the executed and
    recorded actions are one."""
    from lerobot_videoglue.envs.metaworld_experts import expert_action

    env = MetaWorldRGBDEnv("reach-v3", cameras=["corner2"], image_size=16)
    try:
        clean, _ = record_episode(env, 3, steps_after_success=0)
        noisy, _ = record_episode(env, 3, steps_after_success=0, action_noise=0.3)
        again, _ = record_episode(env, 3, steps_after_success=0, action_noise=0.3)
        env.reset(seed=3)
        for t, frame in enumerate(noisy[:30]):
            assert np.allclose(frame["action"], expert_action("reach-v3", env.raw_observation))
            hand = np.asarray(env.raw_observation[:3])
            assert np.allclose(hand, frame["observation.state"][:3], atol=1e-6)
            executed = frame["action"].copy()
            executed[:3] = np.clip(executed[:3] + np.random.default_rng(3).normal(0.0, 0.3, (t + 1, 3))[t], -1, 1)
            env.step(executed)
        with pytest.raises(ValueError, match="action_noise"):
            record_episode(env, 3, 0, action_noise=-1.0)
    finally:
        env.close()
    assert all(np.array_equal(a["observation.state"], b["observation.state"]) for a, b in zip(noisy, again))
    drift = max(np.abs(a["observation.state"][:3] - b["observation.state"][:3]).max() for a, b in zip(clean, noisy))
    assert drift > 0.005  # metres: the noise moved the hand


def test_a_crop_records_the_window_of_a_larger_render_in_this_process_and_in_a_worker():
    env = MetaWorldRGBDEnv("reach-v3", cameras=["corner2"], image_size=32)
    try:
        whole, _ = record_episode(env, seed=4, steps_after_success=0)
    finally:
        env.close()
    crop = (0.0, 0.5, 0.5)  # the top-right quarter of the frame at 16 x 16
    with expert_rollouts.ExpertRollouts(["corner2"], 16, steps_after_success=0, crop=crop) as experts:
        ((seed, here, solved),) = list(experts.rollouts("reach-v3", [4]))
    in_worker, _ = expert_rollouts._record_in_worker("reach-v3", ("corner2",), 16, crop, 4, 0, 0.0)
    for worker_env in expert_rollouts._worker_env.values():
        worker_env.close()
    expert_rollouts._worker_env.clear()
    assert seed == 4 and solved and len(here) == len(whole) == len(in_worker)
    for t in (0, len(whole) - 1):
        window = whole[t]["observation.images.corner2"][:16, 16:]
        np.testing.assert_array_equal(here[t]["observation.images.corner2"], window)
        np.testing.assert_array_equal(in_worker[t]["observation.images.corner2"], window)


def test_a_bad_crop_is_a_usage_error_naming_the_flag(tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["--tasks", "reach-v3", "--episodes", "1", "--crop", "0.5,0.5,0.8", "--root", str(tmp_path / "x")])
    assert "`--crop` (top, left, side) = (0.5, 0.5, 0.8)" in capsys.readouterr().err
    assert not (tmp_path / "x").exists()
