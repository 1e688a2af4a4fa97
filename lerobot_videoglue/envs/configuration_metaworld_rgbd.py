"""`--env.type=metaworld_rgbd`: LeRobot EnvConfig for Meta-World v3 with depth, object masks and camera matrices."""

from dataclasses import dataclass, field
from functools import partial

import gymnasium as gym
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.envs.configs import EnvConfig
from lerobot.processor import PolicyProcessorPipeline
from lerobot.utils.constants import ACTION, OBS_STATE

from lerobot_videoglue.envs.metaworld_tasks import (
    DEFAULT_CAMERA,
    MAX_PATH_LENGTH,
    META_WORLD_FPS,
    check_crop,
    parse_cameras,
    parse_tasks,
)
from lerobot_videoglue.keys import camera_keys, env_key

GYM_ID = "lerobot_videoglue/MetaWorldRGBD-v0"
# Registered here, the module forkserver workers import to unpickle `make_metaworld_rgbd`.
if GYM_ID not in gym.registry:
    gym.register(id=GYM_ID, entry_point="lerobot_videoglue.envs.metaworld_rgbd:MetaWorldRGBDEnv")


@EnvConfig.register_subclass("metaworld_rgbd")
@dataclass
class MetaWorldRGBDEnvConfig(EnvConfig):
    """Meta-World v3 single tasks rendered through `mujoco.Renderer`.

    Fields:
        task: one v3 task name or a comma list ("door-open-v3,button-press-v3"); one vector env per task.
        camera: camera name, or a comma list; AVDC used corner, corner2 and corner3.
        image_size: square image side in pixels (AVDC's Meta-World model works at 128).
        episode_length: steps before truncation; Meta-World allows at most 500.
        fast_render: shadows, multisampling and reflections off: 13 ms instead of 140 ms per 128x128 frame.
        fps: simulation rate (Meta-World steps at 80 Hz).
        crop: (top, left, side), fractions of the camera's full frame: the views show that square window at
            `image_size` (rendered at `image_size / side`); None (default) for the full frame.
    Depth reaches the policy as (B, 1, H, W) metres and masks as (B, 1, H, W) in {0, 1}, the shapes LeRobotDataset
    returns for the demo datasets (read them with `--dataset.depth_output_unit=m`).
    """

    task: str = "door-open-v3"
    camera: str = DEFAULT_CAMERA
    image_size: int = 128
    episode_length: int = MAX_PATH_LENGTH
    fast_render: bool = True
    fps: int = META_WORLD_FPS
    crop: list[float] | None = None
    features: dict[str, PolicyFeature] = field(default_factory=dict)
    features_map: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        parse_tasks(self.task, "env.task")
        cameras = parse_cameras(self.camera, "env.camera")
        if self.crop is not None:
            self.crop = list(check_crop(self.crop, "env.crop"))
        if not 1 <= self.episode_length <= MAX_PATH_LENGTH:
            raise ValueError(f"`env.episode_length` must be in [1, {MAX_PATH_LENGTH}] (Meta-World's limit), "
                             f"got {self.episode_length}")
        s = self.image_size
        self.features = {ACTION: PolicyFeature(type=FeatureType.ACTION, shape=(4,)),
                         "agent_pos": PolicyFeature(type=FeatureType.STATE, shape=(4,))}
        self.features_map = {ACTION: ACTION, "agent_pos": OBS_STATE}
        for cam in cameras:
            keys = camera_keys(cam)
            self.features[keys.env_pixels] = PolicyFeature(type=FeatureType.VISUAL, shape=(s, s, 3))
            self.features_map[keys.env_pixels] = keys.image
            for key, feature in ((keys.depth, PolicyFeature(type=FeatureType.VISUAL, shape=(s, s, 1))),
                                 (keys.object_mask, PolicyFeature(type=FeatureType.VISUAL, shape=(s, s, 1))),
                                 (keys.camera_matrix, PolicyFeature(type=FeatureType.STATE, shape=(3, 4)))):
                self.features[env_key(key)] = feature
                self.features_map[env_key(key)] = key

    @property
    def package_name(self) -> str:
        return "lerobot_videoglue"

    @property
    def gym_id(self) -> str:
        return GYM_ID

    @property
    def gym_kwargs(self) -> dict:
        return {"cameras": self.camera, "image_size": self.image_size,
                "episode_length": self.episode_length, "fast_render": self.fast_render, "crop": self.crop}

    def create_envs(self, n_envs: int, use_async_envs: bool = False) -> dict[str, dict[int, gym.vector.VectorEnv]]:
        """{task: {0: VectorEnv of n_envs copies}} for each task of the comma list."""
        if n_envs < 1:
            raise ValueError(f"`n_envs` must be at least 1, got {n_envs}")
        use_async = use_async_envs and n_envs > 1
        out: dict[str, dict[int, gym.vector.VectorEnv]] = {}
        for task in parse_tasks(self.task, "env.task"):
            factories = [partial(make_metaworld_rgbd, task=task, **self.gym_kwargs) for _ in range(n_envs)]
            if use_async:
                vec = gym.vector.AsyncVectorEnv(factories, context="forkserver",
                                                autoreset_mode=gym.vector.AutoresetMode.SAME_STEP)
            else:
                vec = gym.vector.SyncVectorEnv(factories, autoreset_mode=gym.vector.AutoresetMode.SAME_STEP)
            out[task] = {0: vec}
        return out

    def get_env_processors(self) -> tuple[PolicyProcessorPipeline, PolicyProcessorPipeline]:
        from lerobot_videoglue.envs.processor_metaworld_rgbd import AddImageChannelStep

        return PolicyProcessorPipeline(steps=[AddImageChannelStep()]), PolicyProcessorPipeline(steps=[])


def make_metaworld_rgbd(**kwargs) -> gym.Env:
    """Module-level factory (picklable for forkserver workers, which import this package and its gym id)."""
    return gym.make(GYM_ID, disable_env_checker=True, **kwargs)
