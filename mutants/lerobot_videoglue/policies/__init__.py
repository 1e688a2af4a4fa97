"""LeRobot policies of this plugin: `videoglue` (with its trainable parts) and `avdc`."""
