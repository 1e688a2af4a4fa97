"""AVDC policy behaviour without LeRobot's scripts: what training reads, the per-env planning and replanning when
acting, errors that name the missing key, save/load, and the per-key delta timestamps."""

from types import SimpleNamespace

import numpy as np
import pytest
import torch
from avdc_data import CAMERA, SIZE, clip_frames
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.datasets import factory
from lerobot.policies.act.configuration_act import ACTConfig

from lerobot_videoglue.camera import projection_matrix
from lerobot_videoglue.keys import STATE_KEY, camera_keys
from lerobot_videoglue.models.video_unet import VideoUNetConfig
from lerobot_videoglue.policies.avdc.configuration_avdc import AVDCConfig, stride_for_episodes
from lerobot_videoglue.policies.avdc.modeling_avdc import AVDCPolicy

KEYS = camera_keys(CAMERA)


def tiny_config(**overrides) -> AVDCConfig:
    settings = {
        "device": "cpu", "text_encoder": "hashed", "image_size": (32, 32), "frame_stride": 4, "sampler": "ddim",
        "sampling_steps": 2,
        "unet": VideoUNetConfig.tiny(attention_norm="frame"),
        "input_features": {KEYS.image: PolicyFeature(FeatureType.VISUAL, (3, SIZE, SIZE))},
    }
    return AVDCConfig(**(settings | overrides))


class ActionlessBatch(dict):
    """A training batch that fails the test if anything reads its `action`."""

    def __getitem__(self, key):
        if key == "action":
            raise AssertionError("forward read batch['action']")
        return super().__getitem__(key)

    def get(self, key, default=None):
        if key == "action":
            raise AssertionError("forward read batch['action']")
        return super().get(key, default)


def training_batch(pad_from: int = 8) -> ActionlessBatch:
    """Two clips of 8 frames (stride 4 of the sliding square), frames from `pad_from` on flagged as padding."""
    clips = np.stack([clip_frames(32, seed)[::4] for seed in (0, 1)])
    is_pad = torch.zeros(2, 8, dtype=torch.bool)
    is_pad[:, pad_from:] = True
    return ActionlessBatch({
        KEYS.image: torch.from_numpy(clips).permute(0, 1, 4, 2, 3).float() / 255.0,
        f"{KEYS.image}_is_pad": is_pad, "task": ["Press a button", "Press a button"], "action": None,
    })


def observation(batch_size: int = 2, hands: np.ndarray | None = None, mask: bool = True) -> dict:
    """What metaworld_rgbd gives the policy: a camera 1.2 m above a flat table looking down, the square as the
    object."""
    proj = projection_matrix(np.array([0.0, 0.0, 1.2]), np.eye(3), 45.0, SIZE, SIZE)
    object_mask = torch.zeros(batch_size, 1, SIZE, SIZE)
    if mask:
        object_mask[:, :, 20:36, 8:24] = 1.0
    image = torch.from_numpy(clip_frames(1, 0)[0]).permute(2, 0, 1).float() / 255.0
    hands = np.zeros((batch_size, 3)) if hands is None else hands
    return {
        KEYS.image: image.expand(batch_size, -1, -1, -1).clone(),
        KEYS.depth: torch.full((batch_size, 1, SIZE, SIZE), 1.2),
        KEYS.object_mask: object_mask,
        KEYS.camera_matrix: torch.from_numpy(proj).float().expand(batch_size, -1, -1).clone(),
        STATE_KEY: torch.cat([torch.from_numpy(hands).float(), torch.zeros(batch_size, 1)], dim=1),
        "task": ["Press a button"] * batch_size,
    }


def record_imagine_calls(policy: AVDCPolicy) -> list[int]:
    """Count the rows of every sampler call the policy makes."""
    calls: list[int] = []
    imagine = policy.model.imagine

    def counting(current, tasks):
        calls.append(len(tasks))
        return imagine(current, tasks)

    policy.model.imagine = counting
    return calls


def test_forward_trains_on_clips_without_reading_the_action() -> None:
    policy = AVDCPolicy(tiny_config())
    loss, info = policy.forward(training_batch())
    loss.backward()
    assert torch.isfinite(loss) and info["video_loss"] == pytest.approx(loss.item())
    assert all(p.grad is not None for p in policy.model.generator.unet.parameters())


@pytest.mark.parametrize(("pad_frames", "changes"), [("mask", False), ("hold", True)])
def test_padded_frames_count_only_when_held(pad_frames: str, changes: bool) -> None:
    policy = AVDCPolicy(tiny_config(pad_frames=pad_frames))
    batch = training_batch(pad_from=5)
    torch.manual_seed(1)
    first, _ = policy.forward(batch)
    altered = training_batch(pad_from=5)
    altered[KEYS.image][:, 5:] = torch.rand_like(altered[KEYS.image][:, 5:])
    torch.manual_seed(1)
    second, _ = policy.forward(altered)
    assert (abs(first.item() - second.item()) > 1e-6) == changes


def test_flow_targets_are_the_frames_motion_in_model_pixels() -> None:
    policy = AVDCPolicy(tiny_config(variant="flow"))
    frames, _, _ = policy.clips(training_batch())
    flows = policy.flow_targets(frames)  # (N, 2, 7, 32, 32), pixels at 32x32
    assert flows.shape == (2, 2, 7, 32, 32)
    # The square moves 4 pixels (one stride) per clip frame at 64x64: 2 pixels right at 32x32.
    inside = flows[0, :, 0, 12:16, 6:10].reshape(2, -1).median(dim=1).values
    assert inside[0].item() == pytest.approx(2.0, abs=0.3) and abs(inside[1].item()) < 0.3


def test_missing_depth_mask_or_camera_matrix_names_the_key() -> None:
    policy = AVDCPolicy(tiny_config())
    for key in KEYS.geometry:
        obs = observation()
        del obs[key]
        with pytest.raises(KeyError, match=key.replace(".", r"\.")):
            policy.select_action(obs)


def test_features_are_checked_and_the_action_is_declared() -> None:
    config = tiny_config()
    AVDCPolicy(config)
    assert config.output_features["action"].shape == (4,) and config.camera == CAMERA
    with pytest.raises(ValueError, match=r"avdc needs an RGB camera \(observation.images.<camera>.*or rename the "):
        AVDCPolicy(tiny_config(input_features={STATE_KEY: PolicyFeature(FeatureType.STATE, (4,))}))
    with pytest.raises(ValueError, match="divisible"):
        tiny_config(image_size=(30, 32))


def test_any_lerobot_dataset_needs_no_flag_beyond_the_camera(caplog) -> None:
    """6-D actions, cameras `front` and `top`, no depth: the video variant trains (it never reads actions) and its
    controller acts in 4-D; the ID variant's head takes the data's width; the chosen camera is logged."""
    features = {"observation.images.front": PolicyFeature(FeatureType.VISUAL, (3, SIZE, SIZE)),
                "observation.images.top": PolicyFeature(FeatureType.VISUAL, (3, SIZE, SIZE)),
                STATE_KEY: PolicyFeature(FeatureType.STATE, (6,))}
    six = {"action": PolicyFeature(FeatureType.ACTION, (6,))}
    with caplog.at_level("INFO"):
        video = tiny_config(input_features=dict(features), output_features=dict(six))
        video.validate_features()
    assert video.camera == "front" and video.action_dim == 4 and video.output_features["action"].shape == (4,)
    assert "reading observation.images.front" in caplog.text and "(6,) actions are not read" in caplog.text
    head = tiny_config(variant="inverse_dynamics", frame_stride=2, input_features=dict(features),
                       output_features=dict(six))
    head.validate_features()
    assert head.action_dim == 6 and head.output_features["action"].shape == (6,)
    with pytest.raises(ValueError, match="commands Meta-World's 4-D actions"):
        tiny_config(action_dim=6, input_features=dict(features), output_features=dict(six)).validate_features()
    with pytest.raises(ValueError, match="ID head outputs 5-D actions"):
        tiny_config(variant="inverse_dynamics", frame_stride=2, action_dim=5, input_features=dict(features),
                    output_features=dict(six)).validate_features()


def test_predict_action_chunk_leaves_the_controllers_where_they_were() -> None:
    torch.manual_seed(0)
    policy = AVDCPolicy(tiny_config())
    policy.select_action(observation())  # plans, then steps each controller once

    def progress() -> list[tuple[int, str]]:  # each env's plan count and its controller's every field
        return [(env.plans, repr(vars(env.controller))) for env in policy.controllers.envs]

    before = progress()
    chunk = policy.predict_action_chunk(observation())
    assert chunk.shape == (2, 1, 4) and progress() == before
    assert torch.equal(policy.predict_action_chunk(observation()), chunk)  # the same step, asked again
    assert torch.equal(policy.select_action(observation()), chunk[:, 0])  # and the step select_action then takes


def test_every_env_gets_a_plan_in_one_sampler_call_and_replans_on_its_own() -> None:
    policy = AVDCPolicy(tiny_config())
    calls = record_imagine_calls(policy)
    hands = np.zeros((2, 3))
    for step in range(20):
        hands[1] = [0.01 * step, 0.0, 0.0]  # env 1 moves, env 0 is stuck
        actions = policy.select_action(observation(hands=hands.copy()))
        assert actions.shape == (2, 4) and actions.abs().max() <= 1.0
    # Both envs planned together first; env 0 stalled for 15 steps and replanned alone.
    assert calls == [2, 1]
    assert [r["row"] for r in policy.plan_log.records] == [0, 1, 0]


def test_without_replanning_an_env_keeps_its_first_plan() -> None:
    policy = AVDCPolicy(tiny_config(replan=False))
    calls = record_imagine_calls(policy)
    for _ in range(20):
        policy.select_action(observation(batch_size=1))
    assert calls == [1]


def test_an_env_that_never_sees_its_object_holds_still_within_its_plan_budget() -> None:
    policy = AVDCPolicy(tiny_config(max_replans=2))
    calls = record_imagine_calls(policy)
    for _ in range(5):
        actions = policy.select_action(observation(batch_size=1, mask=False))
        assert torch.equal(actions, torch.zeros(1, 4))
    assert calls == [1, 1, 1] and all("failed" in r for r in policy.plan_log.records)


def test_saved_and_loaded_policy_gives_the_same_actions(tmp_path) -> None:
    policy = AVDCPolicy(tiny_config())
    policy.save_pretrained(tmp_path)
    loaded = AVDCPolicy.from_pretrained(tmp_path)
    actions = []
    for p in (policy.eval(), loaded):
        torch.manual_seed(3)
        actions.append(torch.stack([p.select_action(observation(batch_size=1)) for _ in range(3)]))
    assert torch.equal(actions[0], actions[1]) and actions[0].abs().sum() > 0


def test_delta_timestamps_ask_for_the_camera_clips_only_and_derive_the_stride() -> None:
    features = {KEYS.image: {}, "observation.images.corner3": {}, KEYS.depth: {}, KEYS.object_mask: {},
                STATE_KEY: {}, "action": {}}
    meta = SimpleNamespace(features=features, fps=80,
                           episodes={"dataset_from_index": [0, 100, 180], "dataset_to_index": [100, 180, 330]})
    config = tiny_config(frame_stride=None)
    timestamps = factory.resolve_delta_timestamps(config, meta)  # LeRobot's name, routed to the config's hook
    assert config.frame_stride == stride_for_episodes([100, 80, 150], 8) == 15  # ceil((median 100 - 1) / 7)
    offsets = [k * 15 / 80 for k in range(8)]
    assert timestamps == {KEYS.image: offsets, "observation.images.corner3": offsets}
    assert tiny_config(variant="inverse_dynamics", frame_stride=15).delta_timestamps(meta)["action"] == [0.0]
    # Other policies keep LeRobot's behaviour: every observation key gets the same list.
    act = factory.resolve_delta_timestamps(ACTConfig(chunk_size=2, n_action_steps=2), meta)
    assert set(act) == {"action"}


def test_id_variant_steers_to_each_imagined_frame_for_a_stride_then_replans() -> None:
    policy = AVDCPolicy(tiny_config(variant="inverse_dynamics", frame_stride=2, max_replans=1, id_encoder_width=8,
                                    id_hidden_dim=16,
                                    output_features={"action": PolicyFeature(FeatureType.ACTION, (4,))}))
    calls = record_imagine_calls(policy)
    goals = []
    predict = policy.model.inverse_dynamics.predict

    def recording(obs, goal):
        goals.append(policy._videos[0].frame)
        return predict(obs, goal)

    policy.model.inverse_dynamics.predict = recording
    only_the_image = {KEYS.image: observation(batch_size=1)[KEYS.image], "task": ["Press a button"]}
    for _ in range(30):
        actions = policy.select_action(only_the_image)
        assert actions.shape == (1, 4) and actions.abs().max() <= 1.0
    # 7 imagined frames, 2 steps each; the used-up video is replanned once (max_replans=1), then the last frame holds.
    assert calls == [1, 1]
    assert goals[:16] == [0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 0, 0]


@pytest.mark.parametrize("tuned", [False, True])
def test_controller_takes_the_reference_or_the_oracle_tuned_thresholds(tuned: bool) -> None:
    policy = AVDCPolicy(tiny_config(tuned_controller=tuned, max_replans=3))
    policy.select_action(observation(batch_size=1))
    thresholds = policy.controllers.envs[0].controller.thresholds
    assert thresholds.push_backoff_3d == tuned and thresholds.max_replans == 3


def test_one_sampler_rule_for_both_policies_ddpm_runs_every_step_fewer_steps_need_ddim():
    from lerobot_videoglue.policies.videoglue.configuration_videoglue import SubgoalConfig, VideoGlueSubgoalConfig

    assert AVDCConfig().sampler == "ddpm" and AVDCConfig().sampling_steps == 100  # the paper's acting
    with pytest.raises(ValueError, match="policy.sampler='ddpm' runs all 100 steps; for policy.sampling_steps=10 set "
                                         "policy.sampler=ddim"):
        AVDCConfig(sampling_steps=10)
    assert AVDCConfig(sampler="ddim", sampling_steps=10).sampling_steps == 10
    with pytest.raises(ValueError, match="subgoal.sampler='ddpm' runs all 100 steps"):
        VideoGlueSubgoalConfig(subgoal=SubgoalConfig(sampler="ddpm", sampling_steps=50))
    with pytest.raises(ValueError, match="must be in \\[1, diffusion.num_train_timesteps=100\\], got 0"):
        AVDCConfig(sampler="ddim", sampling_steps=0)


def test_flow_options_follow_the_flow_backend_and_unknown_backends_are_refused():
    from lerobot_videoglue.correspondence.flow import AVDC_FLOW_OPTIONS

    assert AVDCConfig().flow_options == AVDC_FLOW_OPTIONS  # DIS tuned for small objects
    assert AVDCConfig(flow_backend="learned").flow_options == {}  # the DIS tuning would not fit RAFT
    assert AVDCConfig(flow_backend="raft", flow_options={"weights": "w.pt"}).flow_options == {"weights": "w.pt"}
    assert AVDCConfig(flow_options={"preset": "fast"}).flow_options == {"preset": "fast"}
    refined = AVDCPolicy(tiny_config(flow_backend="learned", flow_options={"refine": "dis"}))
    assert refined.flow.name == "learned+dis"  # the shipped weights, refined by DIS at every pair
    with pytest.raises(ValueError, match=r"`policy.flow_backend` must be one of \('dis', 'farneback', 'raft', "
                                         r"'learned'\), got 'gmflow'"):
        AVDCConfig(flow_backend="gmflow")


@pytest.mark.parametrize(("point_weights", "carry_hidden"), [(None, False), ("pixel", True)])
def test_point_weights_and_carried_points_reach_the_plan_and_unknown_weights_are_refused(
    monkeypatch, point_weights, carry_hidden
) -> None:
    from lerobot_videoglue.policies.avdc import modeling_avdc

    seen = []
    monkeypatch.setattr(modeling_avdc, "plan_object_motion", lambda *args, **kwargs: seen.append(
        (kwargs["point_weights"], kwargs["carry_hidden"])) or "plan")
    policy = AVDCPolicy(tiny_config(variant="flow", point_weights=point_weights, carry_hidden=carry_hidden))
    obs = modeling_avdc._Observation(torch.zeros(3, 32, 32), np.ones((32, 32)), np.ones((32, 32), bool),
                                     np.eye(3, 4), np.zeros(3), "task")
    assert policy._plan_video(obs, torch.zeros(3, 32, 32), torch.zeros(2, 7, 32, 32), seed=0)[0] == "plan"
    assert seen == [(point_weights, carry_hidden)]
    assert AVDCConfig().carry_hidden is False  # the reference drops hidden points
    with pytest.raises(ValueError, match=r"`policy.point_weights` must be None or one of \('pixel',\), got 'px'"):
        AVDCConfig(point_weights="px")


def test_k_videos_come_from_one_sampler_call_and_the_most_consistent_plan_is_kept() -> None:
    """Flow variant, 3 imagined flows per env: one moves the object as one rigid piece 1 px right per step, the
    others tear it (a different random flow per pixel). Every env keeps the rigid one, wherever it sits."""
    policy = AVDCPolicy(tiny_config(variant="flow", num_videos=3))
    calls: list[int] = []
    rigid = torch.zeros(2, 7, 32, 32)
    rigid[0] = 1.0

    def imagine(current, tasks):
        calls.append(len(tasks))
        torn = torch.randn(len(tasks), 2, 7, 32, 32, generator=torch.Generator().manual_seed(0)) * 3
        torn[1::3] = rigid  # env 0's video 1, env 1's video 1
        return torn

    policy.model.imagine = imagine
    policy.select_action(observation())
    assert calls == [6]
    assert [(r["row"], r["video"]) for r in policy.plan_log.records] == [(0, 1), (1, 1)]
    assert all(r["consistency"][1][0] == 1.0 > max(r["consistency"][0][0], r["consistency"][2][0])
               for r in policy.plan_log.records)
    with pytest.raises(ValueError, match="num_videos"):
        tiny_config(variant="inverse_dynamics", num_videos=2)
    with pytest.raises(ValueError, match="num_videos"):
        tiny_config(num_videos=0)
