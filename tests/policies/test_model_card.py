"""The model-card lines both policies share: the training data and the evaluation command of the checkpoint."""

from types import SimpleNamespace

import pandas as pd
from lerobot.configs import FeatureType, PolicyFeature

from lerobot_videoglue.policies.avdc.configuration_avdc import AVDCConfig
from lerobot_videoglue.policies.model_card import data_text, eval_command
from lerobot_videoglue.policies.videoglue.configuration_videoglue import VideoGlueConfig


def test_the_data_line_names_the_dataset_its_size_and_instructions():
    meta = SimpleNamespace(repo_id="local/mw", total_episodes=4, total_frames=120, fps=80,
                           tasks=pd.DataFrame(index=["open the door", "push the puck"]))
    assert data_text(meta) == ('`local/mw`: 4 episodes, 120 frames at 80 fps, 2 instructions ("open the door", '
                               '"push the puck").')
    assert data_text(None, "local/mw") == "`local/mw` (not recorded further)."


def test_both_policies_are_evaluated_on_the_camera_and_size_they_read():
    image = {"observation.images.corner3": PolicyFeature(FeatureType.VISUAL, (3, 64, 64))}
    videoglue = VideoGlueConfig(device="cpu", camera="corner3", input_features=dict(image))
    avdc = AVDCConfig(device="cpu", camera="corner3", input_features=dict(image))
    for config in (videoglue, avdc):
        assert eval_command(config) == ("lerobot-eval --policy.path=<this repo> --env.type=metaworld_rgbd "
                                        "--env.camera=corner3 --env.image_size=64 --eval.n_episodes=25 "
                                        "--eval.batch_size=5")
