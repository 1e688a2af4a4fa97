"""LeRobot's own evaluation loop runs a policy on metaworld_rgbd (async envs, env processor, videos, success)."""

import json

import torch


def test_lerobot_eval_loop_rolls_out_a_policy_on_two_async_envs(tmp_path):
    from lerobot.configs import FeatureType, PolicyFeature
    from lerobot.envs.factory import make_env, make_env_pre_post_processors
    from lerobot.policies.act.configuration_act import ACTConfig
    from lerobot.policies.factory import make_policy, make_pre_post_processors
    from lerobot.scripts.lerobot_eval import eval_policy_all

    from lerobot_videoglue.envs.configuration_metaworld_rgbd import MetaWorldRGBDEnvConfig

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
        for group in envs.values():
            for vec in group.values():
                vec.close()
    overall = info["overall"]
    assert overall["n_episodes"] == 2 and 0.0 <= overall["pc_success"] <= 100.0
    assert len(overall["video_paths"]) == 1 and (tmp_path / "videos").exists()
    json.dumps(overall)  # the report LeRobot writes as eval_info.json
