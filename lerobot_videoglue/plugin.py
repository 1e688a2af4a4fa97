"""Registers everything this plugin adds to LeRobot: the configuration modules only (cheap); model code is
imported when a policy is built. Imported by the discovery shim `lerobot_policy_videoglue`."""

from lerobot_videoglue.envs import configuration_metaworld_rgbd  # noqa: F401  (--env.type=metaworld_rgbd)
from lerobot_videoglue.policies.avdc import configuration_avdc  # noqa: F401  (--policy.type=avdc)
from lerobot_videoglue.policies.videoglue import configuration_videoglue  # noqa: F401  (--policy.type=videoglue*)
from lerobot_videoglue.torchcodec_notice import shorten_torchcodec_fallback_warning

shorten_torchcodec_fallback_warning()
