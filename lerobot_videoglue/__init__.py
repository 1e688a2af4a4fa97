"""lerobot-videoglue: VideoGlue and AVDC policies, a Meta-World RGB-D env and dataset tools for LeRobot.

Importing the package registers its configs with LeRobot; model code is imported only when a policy is built.
"""

from lerobot_videoglue import envs  # noqa: F401  (registers --env.type=metaworld_rgbd)

__version__ = "0.1.0"
