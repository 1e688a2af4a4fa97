"""LeRobot's own evaluation loop runs policies on metaworld_rgbd (async envs, env processor, videos) and counts
success the way the env reports it: Meta-World's scripted expert succeeds on every episode, a still arm on none."""

import json

import numpy as np
import torch

from lerobot_videoglue.envs.configuration_metaworld_rgbd import MetaWorldRGBDEnvConfig
from lerobot_videoglue.envs.metaworld_experts import expert_action


def _close(envs: dict) -> None:
    for group in envs.values():
        for vec in group.values():
            vec.close()


def test_lerobot_eval_loop_rolls_out_a_policy_on_two_async_envs(tmp_path):
    from lerobot.configs import FeatureType, PolicyFeature
    from lerobot.envs.factory import make_env, make_env_pre_post_processors
    from lerobot.policies.act.configuration_act import ACTConfig
    from lerobot.policies.factory import make_policy, make_pre_post_processors
    from lerobot.scripts.lerobot_eval import eval_policy_all

    env_cfg = MetaWorldRGBDEnvConfig(task="button-press-v3", camera="corner2", image_size=64, episode_length=8)
    # A built-in policy that reads the RGB camera and the state (it treats every image feature as RGB).
    policy_cfg = ACTConfig(device="cpu", pretrained_backbone_weights=None, push_to_hub=False, chunk_size=4,
                           n_action_steps=4, dim_model=64, dim_feedforward=128, n_encoder_layers=1,
                           n_decoder_layers=1, use_vae=False, input_features={
                               "observation.images.corner2": PolicyFeature(FeatureType.VISUAL, (3, 64, 64)),
                               "observation.state": PolicyFeature(FeatureType.STATE, (4,))})
    envs = make_env(env_cfg, n_envs=2, use_async_envs=True)
    try:
        policy = make_policy(policy_cfg, env_cfg=env_cfg).eval()
        pre, post = make_pre_post_processors(policy_cfg)
        env_pre, env_post = make_env_pre_post_processors(env_cfg=env_cfg, policy_cfg=policy_cfg)
        with torch.no_grad():
            info = eval_policy_all(envs, policy, env_pre, env_post, pre, post, n_episodes=2,
                                   max_episodes_rendered=1, videos_dir=tmp_path / "videos")
    finally:
        _close(envs)
    overall = info["overall"]
    # Eight steps cannot press the button: an untrained policy scores exactly 0.
    assert overall["n_episodes"] == 2 and overall["pc_success"] == 0.0
    assert len(overall["video_paths"]) == 1 and (tmp_path / "videos").exists()
    json.dumps(overall)  # the report LeRobot writes as eval_info.json


def _expert_policy(vec, still: bool):
    """Meta-World's scripted expert acting through LeRobot's loop; it reads each sub-env's 39-D state directly
    (sync vector env), which a real policy never can. `still=True` keeps the arm still instead."""
    from lerobot.policies.act.configuration_act import ACTConfig
    from lerobot.policies.pretrained import PreTrainedPolicy

    class ExpertPolicy(PreTrainedPolicy):
        config_class, name = ACTConfig, "metaworld_expert"

        def __init__(self) -> None:
            super().__init__(ACTConfig(device="cpu", push_to_hub=False, pretrained_backbone_weights=None))

        def select_action(self, batch: dict) -> torch.Tensor:
            assert batch["observation.images.corner2"].shape[1:] == (3, 64, 64)
            actions = [np.zeros(4, np.float32) if still else expert_action(env.unwrapped.task,
                                                                            env.unwrapped.raw_observation)
                       for env in vec.envs]
            return torch.from_numpy(np.stack(actions))

        def reset(self) -> None:
            return None

        forward = predict_action_chunk = get_optim_params = None

    return ExpertPolicy()


def test_lerobot_eval_counts_the_experts_successes_and_none_for_a_still_arm():
    from lerobot.envs.factory import make_env
    from lerobot.processor import PolicyProcessorPipeline
    from lerobot.processor.converters import policy_action_to_transition, transition_to_policy_action
    from lerobot.scripts.lerobot_eval import eval_policy_all

    env_cfg = MetaWorldRGBDEnvConfig(task="button-press-v3", camera="corner2", image_size=64, episode_length=120)
    pre = PolicyProcessorPipeline(steps=[])
    post = PolicyProcessorPipeline(steps=[], to_transition=policy_action_to_transition,
                                   to_output=transition_to_policy_action)
    env_pre, env_post = env_cfg.get_env_processors()
    results = {}
    for still in (False, True):
        envs = make_env(env_cfg, n_envs=2, use_async_envs=False)
        try:
            policy = _expert_policy(envs["button-press-v3"][0], still)
            with torch.no_grad():
                info = eval_policy_all(envs, policy, env_pre, env_post, pre, post, n_episodes=2,
                                       max_episodes_rendered=0, videos_dir=None)
        finally:
            _close(envs)
        results[still] = info["overall"]["pc_success"]
    assert results == {False: 100.0, True: 0.0}
