"""Oracle futures: Meta-World's scripted expert rolled forward from the env's current state, frames kept at chosen
steps, and the state put back, so that a policy can be fed the true future instead of an imagined one.

    video = expert_video(env, avdc_frame_steps)            # AVDC: the current frame, 6 evenly spaced, the last
    video = expert_video(env, [20], views=("rgb",))        # VideoGlue: the frame 20 steps ahead
    video.views["rgb"]   # (K, H, W, 3) uint8, at the steps in video.steps (0 = the current state)

The rollout runs without rendering (about 0.7 ms a step), keeps a `snapshot` of every state, and renders only the
chosen ones. The env is restored bit-exactly afterwards (`MetaWorldRGBDEnv.snapshot`/`restore`), including its step
counter: the rollout may run up to `max_steps` steps whatever the episode has used.
"""

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from typing import Literal, get_args

import numpy as np

from lerobot_videoglue.correspondence.flow import rigid_flow_and_depth, visible_after_motion
from lerobot_videoglue.envs.metaworld_experts import expert_action
from lerobot_videoglue.envs.metaworld_rgbd import MAX_PATH_LENGTH, MetaWorldRGBDEnv

View = Literal["rgb", "depth", "mask", "segmentation"]
VIEWS: tuple[str, ...] = get_args(View)
FrameSteps = Sequence[int] | Callable[[int], Sequence[int]]


def avdc_frame_steps(length: int, num_frames: int = 8) -> list[int]:
    """AVDC's frames of a video of `length` states: [int(i * L / (n - 1)) for i < n - 1] + [L - 1] (the reference's
    `sample_n_frames`, which its video model is trained to produce)."""
    if length < 1 or num_frames < 2:
        raise ValueError(f"need length >= 1 and num_frames >= 2, got {length} and {num_frames}")
    return [int(i * length / (num_frames - 1)) for i in range(num_frames - 1)] + [length - 1]


@dataclass
class ExpertVideo:
    """Frames of an expert rollout from the env's state at the call.

    Attributes:
        steps: (K,) expert steps from the start state to each kept frame (0 is the start state itself).
        views: per requested view, (K, H, W, 3) uint8 "rgb", (K, H, W) float32 "depth" (metres), uint8 "mask",
            int32 "segmentation" (geom id per pixel, -1 elsewhere).
        camera_matrix: (3, 4) world-to-pixel projection of the frames (the camera does not move).
        length: states in the rollout, L = expert steps taken + 1.
        success_step: the first step after which the task was solved, or None.
        body_poses: (K, nbody, 3, 4) world pose [R | p] of every body at each kept frame (with `poses=True`).
        geom_bodies: (ngeom,) the body of each geom (with `poses=True`).
    """

    steps: np.ndarray
    views: dict[str, np.ndarray]
    camera_matrix: np.ndarray
    length: int
    success_step: int | None
    body_poses: np.ndarray | None = None
    geom_bodies: np.ndarray | None = None

    @property
    def success(self) -> bool:
        return self.success_step is not None

    def true_flows(self, backward: bool = False) -> np.ndarray:
        """(K-1, H, W, 2) true flow between consecutive kept frames, from depth, segmentation and body poses:
        entry k is the flow from frame k to k+1, or with `backward` from frame k+1 back to frame k.

        Every rendered body moves rigidly (arm, fingers, the object); static geoms have zero flow. Needs a video
        made with views "depth" and "segmentation" and `poses=True`.
        """
        if not backward:
            return self.true_flows_and_visibility()[0]
        return self.reversed().true_flows()[::-1]

    def reversed(self) -> "ExpertVideo":
        """The same video played backwards: kept frames, views and body poses in reverse order (its flow from frame
        k to k+1 is this video's backward flow from frame K-1-k to K-2-k)."""
        return replace(self, steps=self.steps[::-1], views={k: v[::-1] for k, v in self.views.items()},
                       body_poses=None if self.body_poses is None else self.body_poses[::-1])

    def true_flows_and_visibility(self) -> tuple[np.ndarray, np.ndarray]:
        """`true_flows`, and (K-1, H, W) bool: which pixels the next kept frame still shows where their flow lands
        (`visible_after_motion`: inside the frame, not hidden by another surface)."""
        if self.body_poses is None or self.geom_bodies is None or not {"depth", "segmentation"} <= set(self.views):
            raise ValueError("true_flows needs views 'depth' and 'segmentation' and poses=True")
        flows, visible = [], []
        for k in range(len(self.steps) - 1):
            r0, p0 = self.body_poses[k, :, :, :3], self.body_poses[k, :, :, 3]
            r1, p1 = self.body_poses[k + 1, :, :, :3], self.body_poses[k + 1, :, :, 3]
            rotations = r1 @ r0.transpose(0, 2, 1)
            translations = p1 - np.einsum("bij,bj->bi", rotations, p0)
            seg = self.views["segmentation"][k]
            labels = np.where(seg >= 0, self.geom_bodies[np.maximum(seg, 0)], -1)
            flow, moved_depth = rigid_flow_and_depth(self.views["depth"][k], self.camera_matrix, labels, rotations,
                                                     translations)
            flows.append(flow)
            visible.append(visible_after_motion(flow, moved_depth, self.views["depth"][k + 1]))
        return np.stack(flows), np.stack(visible)


def expert_video(
    env: MetaWorldRGBDEnv, frame_steps: FrameSteps, camera: str | None = None,
    views: Sequence[View] = ("rgb",), poses: bool = False, max_steps: int = MAX_PATH_LENGTH,
    steps_after_success: int = 10,
) -> ExpertVideo:
    """Roll the scripted expert forward from the env's current state, keep frames, restore the state.

    Args:
        env: a reset `MetaWorldRGBDEnv`; it is left exactly as it was.
        frame_steps: the expert steps to keep (0 = now), or a function of the rollout length L (states) that
            returns them (e.g. `avdc_frame_steps`). Steps past the rollout's end are refused.
        camera: one of the env's cameras (default: its first).
        views: what to render per kept frame (see `ExpertVideo.views`).
        poses: also record every body's pose per kept frame (for `ExpertVideo.true_flows`).
        max_steps: the longest rollout; steps_after_success: steps kept after the task is first solved.
    """
    camera = env.cameras[0] if camera is None else camera
    if camera not in env.cameras:
        raise ValueError(f"camera {camera!r} is not one of the env's cameras {env.cameras}")
    unknown = [v for v in views if v not in VIEWS]
    if unknown or not views:
        raise ValueError(f"views must be a non-empty subset of {VIEWS}, got {list(views)}")
    start = env.snapshot()
    states = [start]
    success_step = None
    try:
        env.sim.curr_path_length = 0  # Meta-World refuses to step past 500 steps in an episode
        for step in range(1, max_steps + 1):
            _, solved = env.step_without_render(expert_action(env.task, env.raw_observation))
            states.append(env.snapshot())
            if solved and success_step is None:
                success_step = step
            if success_step is not None and step - success_step >= steps_after_success:
                break
        length = len(states)
        chosen = np.asarray(frame_steps(length) if callable(frame_steps) else frame_steps, dtype=np.int64)
        if chosen.ndim != 1 or len(chosen) == 0 or chosen.min() < 0 or chosen.max() >= length:
            raise ValueError(f"frame steps {chosen.tolist()} are outside the rollout's {length} states")
        rendered: dict[str, list[np.ndarray]] = {v: [] for v in views}
        body_poses = []
        for step in chosen:
            env.restore(states[int(step)])
            out = env.render_camera(camera)
            for v in views:
                rendered[v].append(out[v])
            if poses:
                data = env.sim.data
                body_poses.append(np.concatenate([data.xmat.reshape(-1, 3, 3), data.xpos[:, :, None]], axis=2))
        camera_matrix = out["camera_matrix"]
    finally:
        env.restore(start)
    return ExpertVideo(
        steps=chosen, views={v: np.stack(frames) for v, frames in rendered.items()},
        camera_matrix=camera_matrix.astype(np.float64), length=length, success_step=success_step,
        body_poses=np.stack(body_poses) if poses else None,
        geom_bodies=np.asarray(env.sim.model.geom_bodyid, dtype=np.int64).copy() if poses else None,
    )
