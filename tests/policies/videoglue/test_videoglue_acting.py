"""VideoGlue's acting and wiring without LeRobot's scripts: the argmax candidate, per-env subgoal timers, uniform
temporal ensembling, oracle subgoals, resizing a 480x480 camera, de-synchronized augmentation, and the errors that
name what is wrong with the inputs."""

import pytest
import torch
from conftest import CAMERA, SIZE, camera_batch, tiny_config

import lerobot_policy_videoglue  # noqa: F401
from lerobot_videoglue.policies.videoglue.acting import ChunkEnsembler, ChunkQueue, select_candidates
from lerobot_videoglue.policies.videoglue.configuration_videoglue import (
    VideoGlueClassifierConfig,
    VideoGlueConfig,
    VideoGlueLowLevelConfig,
    VideoGlueSubgoalConfig,
)
from lerobot_videoglue.policies.videoglue.frames import FrameWindow
from lerobot_videoglue.policies.videoglue.modeling_videoglue import SUBGOAL_KEY, VideoGluePolicy


@pytest.fixture(scope="module")
def policy() -> VideoGluePolicy:
    torch.manual_seed(0)
    return VideoGluePolicy(tiny_config(VideoGlueConfig, num_candidates=4, subgoal_sampling_steps=2)).eval()


def test_select_candidates_takes_each_rows_argmax():
    candidates = torch.arange(2 * 3).view(2, 3, 1).float()
    chosen, index = select_candidates(candidates, torch.tensor([[0.1, 0.9, -1.0], [2.0, 0.0, 1.0]]))
    assert index.tolist() == [1, 0] and chosen.squeeze(1).tolist() == [1.0, 3.0]
    assert select_candidates(candidates, None)[1].tolist() == [0, 0]


def test_the_chosen_subgoal_is_the_candidate_the_classifier_scores_highest(policy, monkeypatch):
    scores = torch.tensor([0.0, 3.0, 1.0, -2.0, 5.0, 0.0, 0.0, 4.0])  # row 0: best is 1, row 1: best is 0

    def fake_score(obs, goals, texts):
        assert obs.shape[0] == goals.shape[0] == len(texts) == 8  # 2 envs x K=4 candidates, one call
        return scores

    monkeypatch.setattr(policy.classifier, "score", fake_score)
    policy.reset()
    torch.manual_seed(1)
    policy.select_action(camera_batch(2))
    decision = policy.last_decision
    assert decision.candidates.shape == (2, 4, 3, 1, 32, 32) and decision.chosen.tolist() == [1, 0]
    assert torch.equal(policy._subgoals[0], decision.candidates[0, 1, :, 0])
    assert torch.equal(policy._subgoals[1], decision.candidates[1, 0, :, 0])


def test_each_env_gets_a_new_subgoal_on_its_own_timer(policy):
    policy.reset()
    batch = camera_batch(2)
    decided = []
    for step in range(policy.config.resolved_subgoal_interval + 3):
        policy.last_decision = None
        if step == 2:
            policy.reset(rows=torch.tensor([False, True]))  # env 1 starts a new episode alone
        policy.select_action(dict(batch))
        decided.append(None if policy.last_decision is None else policy.last_decision.rows.tolist())
    interval = policy.config.resolved_subgoal_interval
    assert decided[0] == [0, 1] and decided[2] == [1] and decided[interval] == [0]
    assert all(d is None for i, d in enumerate(decided) if i not in (0, 2, interval, interval + 2))
    assert decided[interval + 2] == [1]


def test_filtering_off_generates_one_candidate_and_skips_the_classifier(monkeypatch):
    config = tiny_config(VideoGlueConfig, filter_subgoals=False, subgoal_sampling_steps=2)
    policy = VideoGluePolicy(config).eval()
    monkeypatch.setattr(policy.classifier, "score", lambda *a: pytest.fail("the classifier must not run"))
    policy.select_action(camera_batch(1))
    assert policy.last_decision.candidates.shape[1] == 1 and policy.last_decision.scores is None


def test_uniform_temporal_ensembling_averages_the_overlapping_chunks():
    ensembler = ChunkEnsembler()
    chunks = [torch.tensor([[[10.0 * s + i] for i in range(4)]]) for s in range(6)]  # (1, C=4, A=1)
    actions = [ensembler.step(c).item() for c in chunks]
    # step t averages chunk s's entry t - s for every s in t-3..t
    expected = [sum(10 * s + (t - s) for s in range(max(0, t - 3), t + 1)) / (min(t, 3) + 1) for t in range(6)]
    assert actions == pytest.approx(expected)
    ensembler.reset(torch.tensor([True]))
    assert ensembler.step(chunks[0]).item() == 0.0


def test_open_loop_chunks_run_to_the_end_per_row():
    queue = ChunkQueue()
    rows = queue.rows_needing_chunk(2, 3, torch.device("cpu"))
    out = [queue.step(torch.arange(6.0).view(2, 3, 1), rows).squeeze(1).tolist()]
    for _ in range(3):
        rows = queue.rows_needing_chunk(2, 3, torch.device("cpu"))
        out.append(queue.step(torch.full((int(rows.sum()), 3, 1), 9.0) if rows.any() else None, rows)
                   .squeeze(1).tolist())
    assert out == [[0.0, 3.0], [1.0, 4.0], [2.0, 5.0], [9.0, 9.0]]


def test_oracle_subgoals_drive_the_low_level_without_generating(policy, monkeypatch):
    monkeypatch.setattr(policy.subgoal, "sample", lambda *a, **k: pytest.fail("no generation with a given subgoal"))
    policy.reset()
    batch = camera_batch(2)
    batch[SUBGOAL_KEY] = batch[CAMERA].flip(-1)
    action = policy.select_action(batch)
    assert action.shape == (2, 4) and torch.isfinite(action).all()


def test_a_480x480_camera_is_resized_to_the_models_sizes(policy):
    """LeRobot's own Meta-World env gives observation.image at 480x480 (renamed with --rename_map)."""
    policy.reset()
    action = policy.select_action(camera_batch(1, size=480))
    assert action.shape == (1, 4) and policy.last_decision.candidates.shape[-2:] == (32, 32)
    with pytest.raises(KeyError, match="rename_map"):
        policy.select_action({"observation.image": torch.rand(1, 3, 480, 480), "task": ["x"]})


def test_unipi_plans_are_turned_into_actions_by_inverse_dynamics():
    torch.manual_seed(0)
    policy = VideoGluePolicy(tiny_config(VideoGlueConfig, mode="unipi", num_candidates=2,
                                         subgoal_sampling_steps=2)).eval()
    interval = policy.config.resolved_subgoal_interval
    batch = camera_batch(2)
    actions = [policy.select_action(dict(batch))]
    plan, decision = policy._plans.clone(), policy.last_decision
    actions += [policy.select_action(dict(batch)) for _ in range(interval - 1)]
    assert plan.shape == (2, interval, 4) and decision.candidates.shape[3] == interval
    assert all(torch.equal(a, plan[:, i]) for i, a in enumerate(actions))  # open loop along the plan
    video = decision.candidates[torch.arange(2), decision.chosen]  # (2, 3, T, h, w)
    first = policy.lowlevel.act_inverse(batch[CAMERA], video[:, :, 0])
    later = policy.lowlevel.act_inverse(video[:, :, 1], video[:, :, 2])
    assert torch.allclose(plan[:, 0], first) and torch.allclose(plan[:, 2], later)
    policy.last_decision = None
    policy.select_action(dict(batch))
    assert policy.last_decision is not None  # the plan is used up: a new one


def test_desynchronized_augmentation_differs_only_when_enabled():
    images = torch.rand(4, 3, SIZE, SIZE)
    for desync in (False, True):
        low = VideoGluePolicy(tiny_config(VideoGlueConfig, desync_policy_aug=desync,
                                          desync_classifier_aug=desync))
        for part in (low.lowlevel, low.classifier):
            torch.manual_seed(0)
            obs, goal = part.augment(images, images.clone())
            assert torch.equal(obs, goal) != desync
            assert not torch.equal(obs, images)  # augmented either way


def test_frame_window_draws_goals_among_the_decoded_offsets():
    frames = torch.arange(5.0).view(1, 5, 1, 1, 1).expand(64, 5, 3, 2, 2)
    pad = torch.zeros(64, 5, dtype=torch.bool)
    pad[:2, 1:] = True
    window = FrameWindow(frames, pad, [0, 4, 8, 12, 20])
    goal, offsets = window.random_among([4, 8, 12], torch.Generator().manual_seed(0))
    assert set(offsets.tolist()) == {4, 8, 12}
    assert torch.equal(goal[:, 0, 0, 0], torch.tensor([0, 4, 8, 12, 20]).index_select(
        0, torch.tensor([{4: 1, 8: 2, 12: 3}[o] for o in offsets.tolist()])).float() / 4)
    assert window.at_episode_end().tolist() == [True, True] + [False] * 62
    with pytest.raises(ValueError, match="not among the decoded offsets"):
        window.at(16)


def test_delta_indices_hold_what_the_trained_parts_read():
    paper = VideoGlueConfig(device="cpu")
    assert paper.observation_delta_indices == list(range(25)) and paper.action_delta_indices == [0, 1, 2, 3]
    tiny = tiny_config(VideoGlueConfig)
    assert tiny.observation_delta_indices == [0, 4, 8, 12, 16, 20, 24]
    assert VideoGlueSubgoalConfig(device="cpu").observation_delta_indices == [0, 20]
    assert VideoGlueSubgoalConfig(device="cpu").action_delta_indices is None
    assert VideoGlueClassifierConfig(device="cpu", goal_offset_stride=4).observation_delta_indices == [0, 16, 20, 24]
    assert VideoGlueLowLevelConfig(device="cpu", mode="unipi").observation_delta_indices == [0, 1]
    assert VideoGlueConfig(device="cpu", frozen_parts=["lowlevel"]).action_delta_indices is None


def test_validate_features_names_what_is_missing():
    from lerobot.configs import FeatureType, PolicyFeature

    config = tiny_config(VideoGlueConfig)
    config.input_features = {"observation.depth.corner2": PolicyFeature(FeatureType.VISUAL, (1, 32, 32)),
                             "observation.state": PolicyFeature(FeatureType.STATE, (4,))}
    with pytest.raises(ValueError, match=r"needs an RGB camera \(observation.images.<camera>"):
        config.validate_features()
    config = tiny_config(VideoGlueConfig)
    config.output_features = {}
    with pytest.raises(ValueError, match="needs the dataset's `action`.*--policy.lowlevel_path"):
        config.validate_features()
    config = tiny_config(VideoGlueSubgoalConfig, subgoal_image_size=None)
    config.input_features = {CAMERA: PolicyFeature(FeatureType.VISUAL, (3, 30, 30))}
    with pytest.raises(ValueError, match=r"divisible by 2 \*\* \(len\(subgoal_unet.channel_mult\) - 1\) = 4"):
        config.validate_features()
    config = tiny_config(VideoGlueClassifierConfig)
    with pytest.raises(ValueError, match="empty task"):
        config.validate_dataset(["", " "])
    tiny_config(VideoGlueLowLevelConfig).validate_dataset([""])  # the low level reads no instruction
    subgoal_only = tiny_config(VideoGlueSubgoalConfig)
    subgoal_only.output_features = {}
    subgoal_only.validate_features()  # actionless video is fine for the generator
