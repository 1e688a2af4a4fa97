"""Env plugins: `metaworld_rgbd` (its EnvConfig and gym id are registered by `configuration_metaworld_rgbd`), the
per-camera key scheme (`keys`, importable without LeRobot or a simulator), Meta-World's scripted experts, and oracle
futures (`metaworld_oracle`: the expert rolled forward from the current state, frames kept, the state restored)."""
