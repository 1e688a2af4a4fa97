"""VideoGlue's acting and wiring without LeRobot's scripts: the argmax candidate, per-env subgoal timers, uniform
temporal ensembling, oracle subgoals, resizing a 480x480 camera, de-synchronized augmentation, and the errors that
name what is wrong with the inputs."""

import pytest
import torch
from videoglue_fixtures import CAMERA, SIZE, camera_batch, tiny_config

import lerobot_policy_videoglue  # noqa: F401
from lerobot_videoglue.keys import SUBGOAL_KEY
from lerobot_videoglue.models.progress_classifier import build_classifier_batch
from lerobot_videoglue.policies.videoglue import parts
from lerobot_videoglue.policies.videoglue.acting import ChunkEnsembler, ChunkQueue, select_candidates
from lerobot_videoglue.policies.videoglue.configuration_videoglue import (
    VideoGlueClassifierConfig,
    VideoGlueConfig,
    VideoGlueLowLevelConfig,
    VideoGlueSubgoalConfig,
)
from lerobot_videoglue.policies.videoglue.frames import FrameWindow
from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGluePolicy


@pytest.fixture(scope="module")
def policy() -> VideoGluePolicy:
    torch.manual_seed(0)
    return VideoGluePolicy(tiny_config(VideoGlueConfig, num_candidates=4, subgoal={"sampling_steps": 2})).eval()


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
    config = tiny_config(VideoGlueConfig, filter_subgoals=False, subgoal={"sampling_steps": 2})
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
                                         subgoal={"sampling_steps": 2})).eval()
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
        low = VideoGluePolicy(tiny_config(VideoGlueConfig, lowlevel={"desync_aug": desync},
                                          classifier={"desync_aug": desync}))
        for part in (low.lowlevel, low.classifier):
            torch.manual_seed(0)
            obs, goal = part.augment(images, images.clone())
            assert torch.equal(obs, goal) != desync
            assert not torch.equal(obs, images)  # augmented either way


def test_frame_window_draws_goals_among_the_decoded_offsets():
    frames = torch.arange(5.0).view(1, 5, 1, 1, 1).expand(64, 5, 3, 2, 2)
    pad = torch.zeros(64, 5, dtype=torch.bool)
    pad[:2, 1:] = True
    pad[2, 4] = True  # only the farthest offset is past the end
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
    with pytest.raises(ValueError, match="needs the dataset's `action`.*--policy.lowlevel.path"):
        config.validate_features()
    config = tiny_config(VideoGlueSubgoalConfig, subgoal={"image_size": None})
    config.input_features = {CAMERA: PolicyFeature(FeatureType.VISUAL, (3, 30, 30))}
    with pytest.raises(ValueError, match=r"divisible by 2 \*\* \(len\(subgoal.unet.channel_mult\) - 1\) = 4"):
        config.validate_features()
    config = tiny_config(VideoGlueClassifierConfig)
    with pytest.raises(ValueError, match="empty task"):
        config.validate_dataset(["", " "])
    tiny_config(VideoGlueLowLevelConfig).validate_dataset([""])  # the low level reads no instruction
    subgoal_only = tiny_config(VideoGlueSubgoalConfig)
    subgoal_only.output_features = {}
    subgoal_only.validate_features()  # actionless video is fine for the generator


def window_for(config, batch_size: int = 6) -> FrameWindow:
    """Frames whose pixels equal their offset / 100, at the config's decoded offsets."""
    offsets = config.observation_delta_indices
    frames = torch.tensor(offsets, dtype=torch.float32).view(1, -1, 1, 1, 1) / 100
    return FrameWindow(frames.expand(batch_size, -1, 3, SIZE, SIZE).clone(), None, offsets)


def test_each_part_trains_on_the_frames_its_paper_prescribes(monkeypatch):
    config = tiny_config(VideoGlueConfig, lowlevel={"desync_aug": False})
    policy = VideoGluePolicy(config)
    window = window_for(config)
    seen = {}
    monkeypatch.setattr(policy.subgoal.generator, "loss", lambda current, target, texts: seen.update(
        current=current, target=target) or target.sum() * 0)
    policy.subgoal.loss(window, ["a"] * 6)
    assert torch.allclose(seen["current"], torch.zeros(6, 3, 32, 32))
    assert seen["target"].shape == (6, 3, 1, 32, 32) and torch.allclose(seen["target"], torch.full_like(
        seen["target"], 0.2 * 2 - 1))  # the frame subgoal.horizon = 20 ahead, in [-1, 1]

    monkeypatch.setattr(policy.lowlevel, "augment", lambda obs, goal: (obs, goal))
    monkeypatch.setattr(policy.lowlevel.head, "loss", lambda obs, goal, actions, mask, state: seen.update(
        goal=goal, actions=actions, mask=mask, state=state) or actions.sum() * 0)
    actions = torch.tensor([[-2.0, 0.0, 2.0, 1.0]]).repeat(6, 4, 1)
    pad = torch.zeros(6, 4, dtype=torch.bool)
    pad[:, 3] = True
    policy.lowlevel.action_low.fill_(-2.0)
    policy.lowlevel.action_high.fill_(2.0)
    policy.lowlevel.loss(window, actions, pad, config.strided(config.lowlevel.goal_range))
    goal_offsets = {round(v * 100) for v in seen["goal"][:, 0, 0, 0].tolist()}
    assert goal_offsets <= {0, 4, 8, 12, 16, 20, 24}
    assert torch.equal(seen["actions"][0, 0], torch.tensor([-1.0, 0.0, 1.0, 0.5]))  # min-max to [-1, 1]
    assert torch.equal(seen["mask"], ~pad) and seen["state"] is None  # the paper's low level reads no state
    assert torch.allclose(policy.lowlevel.unnormalize(seen["actions"]), actions)

    monkeypatch.setattr(policy.classifier, "augment", lambda obs, goal: (obs, goal))
    texts = ["open the door", "press the button", "open the door", "press the button", "a", "b"]
    built = {}

    def build(obs, goal, text_ids, episode_ids, negatives):
        batch = build_classifier_batch(obs, goal, text_ids, episode_ids, negatives)
        batch.text_index = torch.tensor([1, 0, 3, 2, 5, 4])
        built.update(batch=batch, text_ids=text_ids)
        return batch

    monkeypatch.setattr(parts, "build_classifier_batch", build)
    policy.classifier.model.register_forward_hook(
        lambda module, args, out: seen.update(obs=args[0], goal=args[1], text=args[2]))
    policy.classifier.loss(window, texts, torch.arange(6), config.strided(config.classifier.goal_range))
    assert built["text_ids"].tolist() == [0, 1, 0, 1, 2, 3]  # equal instructions share an id
    frames = {round(v * 100) for v in torch.cat([seen["obs"], seen["goal"]])[:, 0, 0, 0].tolist()}
    assert frames <= {0, 16, 20, 24} and 0 in frames
    swapped = [texts[i] for i in (1, 0, 3, 2, 5, 4)]
    assert torch.equal(seen["text"], policy.classifier.text_vectors(swapped, torch.device("cpu")))


def test_acting_uses_the_ema_weights_that_follow_training():
    torch.manual_seed(0)
    policy = VideoGluePolicy(tiny_config(VideoGlueConfig, num_candidates=2, subgoal={"sampling_steps": 2}))
    t = len(policy.config.observation_delta_indices)
    batch = {CAMERA: torch.rand(4, t, 3, SIZE, SIZE), "task": ["a", "b", "a", "b"],
             "episode_index": torch.arange(4), "action": torch.rand(4, 4, 4) * 2 - 1}
    optimizer = torch.optim.SGD(policy.get_optim_params(), lr=0.1)
    policy.train()
    policy.forward(batch)[0].backward()
    optimizer.step()
    policy.update()  # the first EMA update copies the weights
    for online, ema in ((policy.lowlevel.head, policy.lowlevel.ema.model), (policy.subgoal.generator.unet,
                                                                         policy.subgoal.ema.model)):
        assert all(torch.equal(a, b) for a, b in zip(online.parameters(), ema.parameters(), strict=True))
    policy.eval()
    obs, goal = camera_batch(2)[CAMERA], camera_batch(2)[CAMERA].flip(-1)

    def act() -> torch.Tensor:
        torch.manual_seed(0)
        return torch.cat([policy.lowlevel.act_chunk(obs, goal).flatten(),
                          policy.subgoal.sample(obs, ["a", "b"], 1).flatten()])

    before = act()
    with torch.no_grad():
        for p in [*policy.lowlevel.head.parameters(), *policy.subgoal.generator.unet.parameters()]:
            p.mul_(0.5)
    assert torch.equal(act(), before)  # the online weights do not act
    with torch.no_grad():
        next(policy.lowlevel.ema.model.score.parameters()).mul_(0.5)
        next(policy.subgoal.ema.model.out.parameters()).add_(0.1)
    changed = act()
    half = policy.lowlevel.act_chunk(obs, goal).numel()
    assert not torch.equal(changed[:half], before[:half]) and not torch.equal(changed[half:], before[half:])


def test_unipi_parts_train_on_the_video_and_consecutive_frames(monkeypatch):
    config = tiny_config(VideoGlueConfig, mode="unipi", lowlevel={"desync_aug": False})
    policy = VideoGluePolicy(config)
    window = window_for(config)
    window.is_pad[:2, 2:] = True  # rows 0 and 1: frame +1 is the last of their episodes
    window.is_pad[0, 1:] = True  # row 0 is the episode's last frame
    seen = {}
    monkeypatch.setattr(policy.subgoal.generator, "loss", lambda current, target, texts: seen.update(
        target=target) or target.sum() * 0)
    policy.subgoal.loss(window, ["a"] * 6)
    assert seen["target"].shape == (6, 3, 5, 32, 32)  # video_frames 6 = the current frame + 5 generated
    assert torch.allclose(seen["target"][0, 0, :, 0, 0], torch.tensor([1.0, 2, 3, 4, 5]) / 100 * 2 - 1)

    monkeypatch.setattr(policy.lowlevel, "augment", lambda obs, goal: (obs, goal))
    monkeypatch.setattr(policy.lowlevel.head, "loss", lambda obs, nxt, action, mask: seen.update(
        obs=obs, nxt=nxt, action=action, mask=mask) or action.sum() * 0)
    policy.lowlevel.loss(window, torch.zeros(6, 1, 4), None, [])
    assert torch.allclose(seen["obs"], torch.zeros_like(seen["obs"])) and torch.allclose(seen["nxt"], torch.full_like(
        seen["nxt"], 0.01))
    assert seen["action"].shape == (6, 4) and seen["mask"].tolist() == [False] + [True] * 5

    monkeypatch.setattr(parts, "classifier_loss", lambda logits, labels, weights: seen.update(
        weights=weights) or logits.sum() * 0)
    policy.classifier.loss(window, ["a", "b"] * 3, torch.arange(6), config.strided(config.classifier.goal_range))
    assert seen["weights"].tolist() == [0.0] + [1.0] * 5  # a pair at the episode's last frame has no direction


def test_ranked_candidates_grid_orders_by_score_and_frames_the_chosen():
    import numpy as np

    from lerobot_videoglue.viz import CHOSEN_COLOUR, ranked_candidates_grid

    shades = np.linspace(0.1, 0.9, 3)
    candidates = np.stack([np.full((3, 3, 8, 8), s) for s in shades])[None, :, 0]  # (1, K=3, 3, 8, 8)
    grid = ranked_candidates_grid(np.zeros((1, 3, 8, 8)), candidates, np.array([[0.0, 2.0, 1.0]]), [1], min_tile=96)
    tile, pad = 96, 2
    tiles = [grid[pad + 40:pad + 56, pad + c * (tile + pad) + 40: pad + c * (tile + pad) + 56] for c in range(4)]
    assert [int(t.mean()) for t in tiles[1:]] == [round(shades[k] * 255) for k in (1, 2, 0)]  # best score first
    chosen_left_edge = grid[pad + 50, pad + 1 * (tile + pad)]
    assert tuple(chosen_left_edge) == CHOSEN_COLOUR
    assert tuple(grid[pad + 50, pad + 2 * (tile + pad)]) != CHOSEN_COLOUR


def test_the_regression_low_level_trains_acts_and_round_trips(tmp_path):
    """`lowlevel.action_head=regression`: LeRobot decodes its own chunk (regression_head.chunk_size), its loss
    falls on a fixed batch, it acts with the EMA copy, deterministically, and a saved policy acts the same."""
    from lerobot_videoglue.models.action_heads import RegressionActionHead
    from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGlueLowLevelPolicy

    torch.manual_seed(0)
    config = tiny_config(VideoGlueLowLevelConfig, lowlevel={"action_head": "regression",
                                                            "regression_head": {"chunk_size": 3}})
    policy = VideoGlueLowLevelPolicy(config)
    assert isinstance(policy.lowlevel.head, RegressionActionHead)
    assert config.action_delta_indices == [0, 1, 2] and config.lowlevel.chunk_size == 3
    t = len(config.observation_delta_indices)
    batch = {CAMERA: torch.rand(4, t, 3, SIZE, SIZE), "action": torch.rand(4, 3, 4) * 2 - 1}
    for group in (groups := policy.get_optim_params()):
        group["lr"] = 3e-3
    optimizer = torch.optim.Adam(groups)
    policy.train()
    losses = []
    for _ in range(40):
        loss = policy.forward(batch)[0]
        losses.append(loss.item())
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        policy.update()
    assert sum(losses[-5:]) < 0.5 * sum(losses[:5]), losses
    policy.eval()
    acting = {CAMERA: camera_batch(2)[CAMERA], SUBGOAL_KEY: camera_batch(2)[CAMERA].flip(-1)}
    chunk = policy.predict_action_chunk(acting)
    assert chunk.shape == (2, 3, 4) and torch.equal(policy.predict_action_chunk(acting), chunk)
    with torch.no_grad():
        policy.lowlevel.head.mlp.net[-1].bias.add_(1.0)  # the online weights do not act
    assert torch.equal(policy.predict_action_chunk(acting), chunk)
    policy.save_pretrained(tmp_path)
    loaded = VideoGlueLowLevelPolicy.from_pretrained(tmp_path).eval()
    assert loaded.config.lowlevel.action_head == "regression"
    assert torch.allclose(loaded.predict_action_chunk(acting), chunk, atol=1e-6)


def test_an_unknown_low_level_head_is_refused_by_name():
    from lerobot_videoglue.policies.videoglue.configuration_videoglue import LowLevelConfig

    with pytest.raises(ValueError, match="lowlevel.action_head must be one of"):
        LowLevelConfig(action_head="flow").check("susie")
