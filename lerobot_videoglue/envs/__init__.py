"""Env plugins: `metaworld_rgbd` (its EnvConfig and gym id are registered by `configuration_metaworld_rgbd`), the
per-camera key scheme (`keys`, importable without LeRobot or a simulator) and Meta-World's scripted experts. The
oracle futures (the expert rolled forward from the current state) are `lerobot_videoglue.envs.metaworld_oracle`."""
