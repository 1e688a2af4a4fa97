"""Registers everything this plugin adds to LeRobot: the configuration modules only (cheap); model code is
imported when a policy is built. Imported by the discovery shim `lerobot_policy_videoglue`, which LeRobot's scripts
import before they parse their command line.

Three things change LeRobot's behaviour, both here and only here:
- `delta_timestamps.install()` routes `lerobot.datasets.factory.resolve_delta_timestamps` through a hook that
  lets a config with a `delta_timestamps(ds_meta)` method (AVDC's and VideoGlue's) choose the frames of each key
  (only the camera it reads, not every depth and mask video); every other policy's config gets LeRobot's result
  unchanged.
- `env_features.install()` routes `lerobot.policies.factory.validate_visual_features_consistency` through a hook
  that first asks a config with `check_env_features(features)` (AVDC's) whether an env has what it acts from, so
  `lerobot-eval` on an env without depth or camera matrix stops at load with the missing keys; LeRobot's own check
  follows unchanged, and nothing changes when the features come from a dataset.
- a command line (flags, `--config_path` JSON or `--policy.path` checkpoint) that spells a field the old way
  (`--policy.subgoal_lr`, AVDC's `--policy.resolution`) stops with the new spelling (`--policy.subgoal.lr`,
  `--policy.image_size`); LeRobot's parser would only say "unrecognized arguments" (`policies.renamed_fields`).
"""

import sys

from lerobot_videoglue.envs import configuration_metaworld_rgbd  # noqa: F401  (--env.type=metaworld_rgbd)
from lerobot_videoglue.policies import delta_timestamps, env_features
from lerobot_videoglue.policies.avdc import configuration_avdc  # --policy.type=avdc
from lerobot_videoglue.policies.renamed_fields import renamed_flags_message
from lerobot_videoglue.policies.videoglue import configuration_videoglue  # --policy.type=videoglue*
from lerobot_videoglue.torchcodec_notice import shorten_torchcodec_fallback_warning

shorten_torchcodec_fallback_warning()
delta_timestamps.install()
env_features.install()
RENAMED_FIELDS_BY_TYPE = {"videoglue": configuration_videoglue.RENAMED_FIELDS,
                          "avdc": configuration_avdc.RENAMED_FIELDS}
if (_renamed := renamed_flags_message(sys.argv[1:], RENAMED_FIELDS_BY_TYPE)) is not None:
    raise SystemExit(_renamed)
