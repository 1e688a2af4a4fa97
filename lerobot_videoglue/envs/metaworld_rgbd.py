"""Meta-World v3 as a gymnasium env with RGB, metric depth, the task object's mask and the camera matrix.

Observation (for every camera `<cam>` of the env):
    pixels[<cam>]          (H, W, 3) uint8 RGB, upright.
    depth.<cam>            (H, W) float32, planar depth in metres (background is MuJoCo's far plane).
    object_mask.<cam>      (H, W) uint8, 1 on the task object's geoms (MuJoCo segmentation, chosen by name: the
                           part to grasp or push for AVDC's tasks, `MASK_GEOMS`, else the object's bodies).
    camera_matrix.<cam>    (3, 4) float32 world-to-pixel projection, consistent with the upright image.
    agent_pos              (4,) float32 hand xyz (metres) and gripper opening.
With `crop`, every view is a window of a larger render (more pixels on the workspace at the same image size), and
the camera matrix is the window's.
LeRobot's `preprocess_observation` turns these into `observation.images.<cam>`, `observation.depth.<cam>`,
`observation.object_mask.<cam>`, `observation.camera_matrix.<cam>` and `observation.state`.

The Meta-World env is built lazily on first `reset`, inside the worker process of an AsyncVectorEnv, so each
worker owns its own GL context.
"""

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from lerobot_videoglue.camera import crop_camera_matrix, projection_matrix
from lerobot_videoglue.envs.metaworld_tasks import (
    DEFAULT_CAMERA,
    MASK_GEOMS,
    MAX_PATH_LENGTH,
    META_WORLD_FPS,
    OBJECT_BODIES,
    UPSIDE_DOWN_CAMERAS,
    crop_window,
    parse_cameras,
    parse_tasks,
    task_descriptions,
    use_default_mujoco_gl,
)
from lerobot_videoglue.keys import camera_keys, env_key

use_default_mujoco_gl()


class MetaWorldRGBDEnv(gym.Env):
    """One Meta-World v3 task rendered from one or more cameras with depth and object masks.

    Args:
        task: a v3 task name, e.g. "door-open-v3".
        cameras: camera names (a list or a comma string); the first one is what `render()` returns.
        image_size: square image side in pixels.
        episode_length: steps before truncation (at most 500, Meta-World's limit).
        fast_render: no shadows, no multisampling, no reflections (about 10x faster on a CPU renderer).
        crop: (top, left, side), fractions of the camera's full upright frame: the views are the square window
            of that side whose top-left corner is there, rendered at `image_size` (the frame is rendered at
            `image_size / side`); None for the full frame.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": META_WORLD_FPS}

    def __init__(
        self,
        task: str = "door-open-v3",
        cameras: Sequence[str] | str = (DEFAULT_CAMERA,),
        image_size: int = 128,
        episode_length: int = MAX_PATH_LENGTH,
        fast_render: bool = True,
        render_mode: str = "rgb_array",
        crop: Sequence[float] | None = None,
    ) -> None:
        super().__init__()
        (self.task,) = parse_tasks(task)
        self.cameras = parse_cameras(cameras if isinstance(cameras, str) else ",".join(cameras), "cameras")
        if not 16 <= image_size <= 1024:
            raise ValueError(f"`image_size` must be in [16, 1024] pixels, got {image_size}")
        if not 1 <= episode_length <= MAX_PATH_LENGTH:
            raise ValueError(
                f"`episode_length` must be in [1, {MAX_PATH_LENGTH}] (Meta-World's limit), got {episode_length}"
            )
        self.task_description = task_descriptions()[self.task]
        self.image_size = image_size
        self.crop = None if crop is None else tuple(float(v) for v in crop)
        self.render_size, self.crop_offset = crop_window(image_size, self.crop)
        self.fast_render = fast_render
        self.render_mode = render_mode
        self._max_episode_steps = episode_length
        self._sim = None
        self._renderer = None
        self._object_geoms: np.ndarray | None = None
        self._raw_obs: np.ndarray | None = None
        self._last_frame: np.ndarray | None = None
        self._steps = 0

        h = w = image_size
        spaces_by_key: dict[str, spaces.Space] = {
            "pixels": spaces.Dict({c: spaces.Box(0, 255, (h, w, 3), np.uint8) for c in self.cameras}),
            "agent_pos": spaces.Box(-np.inf, np.inf, (4,), np.float32),
        }
        for cam in self.cameras:
            keys = camera_keys(cam)
            spaces_by_key[env_key(keys.depth)] = spaces.Box(0.0, np.inf, (h, w), np.float32)
            spaces_by_key[env_key(keys.object_mask)] = spaces.Box(0, 1, (h, w), np.uint8)
            spaces_by_key[env_key(keys.camera_matrix)] = spaces.Box(-np.inf, np.inf, (3, 4), np.float32)
        self.observation_space = spaces.Dict(spaces_by_key)
        self.action_space = spaces.Box(-1.0, 1.0, (4,), np.float32)

    # -- simulator ------------------------------------------------------------------------------------------
    def _ensure_sim(self) -> None:
        if self._sim is not None:
            return
        import metaworld
        import mujoco

        benchmark = metaworld.MT1(self.task, seed=42)
        sim = benchmark.train_classes[self.task](render_mode="rgb_array")
        sim.set_task(benchmark.train_tasks[0])
        sim._freeze_rand_vec = False  # a new object placement at every reset ...
        sim.seeded_rand_vec = True  # ... drawn from the seed given to reset
        if self.fast_render:
            sim.model.vis.quality.shadowsize = 0
            sim.model.vis.quality.offsamples = 0
        self._sim = sim
        frame = sim.model.vis.global_  # the offscreen buffer (Meta-World's: 640 x 480) must hold the render
        frame.offwidth, frame.offheight = max(frame.offwidth, self.render_size), max(frame.offheight, self.render_size)
        self._renderer = mujoco.Renderer(sim.model, self.render_size, self.render_size)
        self._object_geoms = object_geom_ids(sim.model, OBJECT_BODIES[self.task])
        if self.task in MASK_GEOMS:
            self._object_geoms = select_geoms(sim.model, self._object_geoms, MASK_GEOMS[self.task])

    @property
    def sim(self) -> Any:
        """The underlying Meta-World env (built on first access)."""
        self._ensure_sim()
        return self._sim

    @property
    def raw_observation(self) -> np.ndarray:
        """The last 39-D Meta-World state vector (what the scripted expert policies read)."""
        if self._raw_obs is None:
            raise RuntimeError("call reset() before reading raw_observation")
        return self._raw_obs

    def object_position(self) -> np.ndarray:
        """(3,) world position of the task object in metres, as Meta-World reports it."""
        return np.array(self.sim._get_pos_objects()[:3], dtype=np.float64)  # a copy: the state moves on

    # -- rendering ------------------------------------------------------------------------------------------
    def render_camera(self, camera: str) -> dict[str, np.ndarray]:
        """One camera's views of the current state.

        Returns:
            rgb (H, W, 3) uint8, depth (H, W) float32 metres, mask (H, W) uint8 (the object mask),
            segmentation (H, W) int32 (the geom id of each pixel, -1 where no geom) and camera_matrix (3, 4)
            float32, all in the returned (upright) orientation.
        """
        import mujoco

        self._ensure_sim()
        r, model, data = self._renderer, self._sim.model, self._sim.data
        r.update_scene(data, camera=camera)
        if self.fast_render:
            r.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
        rgb = r.render()
        r.enable_depth_rendering()
        depth = r.render()
        r.disable_depth_rendering()
        r.enable_segmentation_rendering()
        seg = r.render()
        r.disable_segmentation_rendering()
        geom_ids = np.where(seg[..., 1] == int(mujoco.mjtObj.mjOBJ_GEOM), seg[..., 0], -1).astype(np.int32)
        mask = np.isin(geom_ids, self._object_geoms)

        cam_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera)
        flip = camera in UPSIDE_DOWN_CAMERAS
        proj = projection_matrix(
            data.cam_xpos[cam_id], data.cam_xmat[cam_id], float(model.cam_fovy[cam_id]),
            self.render_size, self.render_size, rotate_180=flip,
        )
        images = {
            "rgb": rgb, "depth": depth.astype(np.float32), "mask": mask.astype(np.uint8), "segmentation": geom_ids,
        }
        if flip:
            images = {k: np.flip(v, (0, 1)) for k, v in images.items()}
        (top, left), n = self.crop_offset, self.image_size
        images = {k: np.ascontiguousarray(v[top:top + n, left:left + n]) for k, v in images.items()}
        return {**images, "camera_matrix": crop_camera_matrix(proj, top, left).astype(np.float32)}

    def _observation(self) -> dict[str, Any]:
        obs: dict[str, Any] = {"pixels": {}, "agent_pos": self._raw_obs[:4].astype(np.float32)}
        for cam in self.cameras:
            views, keys = self.render_camera(cam), camera_keys(cam)
            obs["pixels"][cam] = views["rgb"]
            obs[env_key(keys.depth)] = views["depth"]
            obs[env_key(keys.object_mask)] = views["mask"]
            obs[env_key(keys.camera_matrix)] = views["camera_matrix"]
        self._last_frame = obs["pixels"][self.cameras[0]]
        return obs

    def render(self) -> np.ndarray:
        """The first camera's last RGB frame (H, W, 3) uint8."""
        if self._last_frame is None:
            self._ensure_sim()
            return self.render_camera(self.cameras[0])["rgb"]
        return self._last_frame

    # -- gym API --------------------------------------------------------------------------------------------
    def reset(self, seed: int | None = None, options: dict | None = None) -> tuple[dict[str, Any], dict[str, Any]]:
        super().reset(seed=seed)
        self.reset_without_render(seed)
        return self._observation(), {"is_success": False}

    def reset_without_render(self, seed: int | None = None) -> None:
        """`reset(seed)`'s new episode (the same initial state) without rendering it; `raw_observation` holds it."""
        self._ensure_sim()
        if seed is not None:
            self._sim.seed(seed)
        self._raw_obs, _ = self._sim.reset()
        self._steps = 0
        self._last_frame = None

    def step(self, action: np.ndarray) -> tuple[dict[str, Any], float, bool, bool, dict[str, Any]]:
        reward, success = self.step_without_render(action)
        truncated = self._steps >= self._max_episode_steps and not success
        info = {"is_success": success, "task": self.task}
        return self._observation(), reward, success, truncated, info

    def step_without_render(self, action: np.ndarray) -> tuple[float, bool]:
        """Advance the simulator one step without rendering (rendering is ~95% of a step's time on a CPU).

        `raw_observation` holds the new 39-D state. Returns the reward and whether the task is solved.
        """
        if self._raw_obs is None:
            raise RuntimeError("call reset() before step()")
        action = np.asarray(action, dtype=np.float32)
        if action.shape != (4,):
            raise ValueError(f"action must have shape (4,) (dx, dy, dz, gripper), got {action.shape}")
        self._raw_obs, reward, _, _, sim_info = self._sim.step(np.clip(action, -1.0, 1.0))
        self._steps += 1
        return float(reward), bool(sim_info.get("success", 0.0))

    def snapshot(self) -> "SimSnapshot":
        """The complete simulator state, for `restore` to replay from bit-exactly.

        Meta-World's own `get_env_state` copies qpos/qvel only (the mocap, and so the hand, diverges on replay);
        this copies MuJoCo's full integration state plus the env's step counters and the previous-frame part of
        the observation.
        """
        import mujoco

        if self._raw_obs is None:
            raise RuntimeError("call reset() before snapshot()")
        model, data, sim = self._sim.model, self._sim.data, self._sim
        physics = np.empty(mujoco.mj_stateSize(model, mujoco.mjtState.mjSTATE_INTEGRATION))
        mujoco.mj_getState(model, data, physics, mujoco.mjtState.mjSTATE_INTEGRATION)
        last_stable = sim._last_stable_obs
        return SimSnapshot(
            physics=physics, path_length=int(sim.curr_path_length), prev_obs=np.array(sim._prev_obs, copy=True),
            last_stable_obs=None if last_stable is None else np.array(last_stable, copy=True),
            raw_obs=self._raw_obs.copy(), steps=self._steps,
        )

    def restore(self, snapshot: "SimSnapshot") -> None:
        """Put the simulator back in a `snapshot()`'s state (the next steps replay it bit-exactly)."""
        import mujoco

        self._ensure_sim()
        model, data, sim = self._sim.model, self._sim.data, self._sim
        mujoco.mj_setState(model, data, snapshot.physics, mujoco.mjtState.mjSTATE_INTEGRATION)
        mujoco.mj_forward(model, data)
        sim.curr_path_length = snapshot.path_length
        sim._prev_obs = snapshot.prev_obs.copy()
        sim._last_stable_obs = None if snapshot.last_stable_obs is None else snapshot.last_stable_obs.copy()
        self._raw_obs = snapshot.raw_obs.copy()
        self._steps = snapshot.steps
        self._last_frame = None

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if self._sim is not None:
            self._sim.close()
            self._sim = None


@dataclass(frozen=True)
class SimSnapshot:
    """A `MetaWorldRGBDEnv` state: MuJoCo's `mjSTATE_INTEGRATION` vector and the env's Python-side state."""

    physics: np.ndarray
    path_length: int
    prev_obs: np.ndarray
    last_stable_obs: np.ndarray | None
    raw_obs: np.ndarray
    steps: int


def select_geoms(model: Any, geoms: np.ndarray, names: Sequence[str]) -> np.ndarray:
    """The geoms among `geoms` that match `names`: a geom name, a mesh name, or "<body>#<k>" (the body's k-th geom).

    Raises:
        ValueError: a name that matches none of the visible (group 0-2) geoms, listing what is there.
    """
    import mujoco

    obj = mujoco.mjtObj

    def labels(g: int) -> set[str]:
        body = int(model.geom_bodyid[g])
        out = {f"{mujoco.mj_id2name(model, obj.mjOBJ_BODY, body)}#{g - model.body_geomadr[body]}"}
        if (name := mujoco.mj_id2name(model, obj.mjOBJ_GEOM, g)) is not None:
            out.add(name)
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH:
            out.add(mujoco.mj_id2name(model, obj.mjOBJ_MESH, int(model.geom_dataid[g])))
        return out

    visible = [int(g) for g in geoms if model.geom_group[g] <= 2]
    found = {g: labels(g) for g in visible}
    chosen = []
    for name in names:
        matches = [g for g, lab in found.items() if name in lab]
        if not matches:
            listed = [sorted(v) for v in found.values()]
            raise ValueError(f"mask geom {name!r} is not among the object's visible geoms: {listed}")
        chosen.extend(matches)
    return np.array(sorted(set(chosen)), dtype=np.int64)


def object_geom_ids(model: Any, body_names: Sequence[str]) -> np.ndarray:
    """Ids of every geom in the subtrees of the named bodies.

    Raises:
        ValueError: if a body name is not in the model (names the body and lists the model's bodies).
    """
    import mujoco

    roots = []
    for name in body_names:
        body_id = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)
        if body_id < 0:
            names = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, i) for i in range(model.nbody)]
            raise ValueError(f"object body {name!r} is not in the Meta-World model; bodies: {names}")
        roots.append(body_id)
    in_subtree = np.zeros(model.nbody, dtype=bool)
    for body in range(model.nbody):
        b = body
        while b > 0 and b not in roots:
            b = model.body_parentid[b]
        in_subtree[body] = b in roots
    return np.flatnonzero(in_subtree[model.geom_bodyid])
