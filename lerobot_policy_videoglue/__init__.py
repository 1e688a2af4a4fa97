"""Discovery shim: LeRobot imports the module named like the distribution; this registers everything."""

import lerobot_videoglue.plugin  # noqa: F401
