"""lerobot-videoglue: VideoGlue and AVDC policies, a Meta-World RGB-D env and dataset tools for LeRobot.

Importing this package is cheap (no LeRobot, torch or simulator): dataset reader processes import parts of it.
`lerobot_videoglue.plugin` registers the configs with LeRobot; LeRobot's plugin discovery imports it through the
distribution's shim package `lerobot_policy_videoglue` (from Python: `import lerobot_policy_videoglue`).
"""

__version__ = "0.1.0"
