"""Meta-World's scripted experts rolled out in the `metaworld_rgbd` env, in this process or in worker processes.

Each episode is a list of frames holding the dataset's observation features (see `metaworld_demos.demo_features`),
the expert's `action`, `next.reward` and `next.success`. Workers are spawned processes that each own their env
(and so their own GL context); results come back in the order the seeds were given, so a run with workers writes
the same dataset as a run without.
"""

import multiprocessing
from collections import deque
from collections.abc import Iterator, Sequence
from concurrent.futures import Future, ProcessPoolExecutor
from types import TracebackType
from typing import Any, Self

import numpy as np

from lerobot_videoglue.envs.metaworld_experts import expert_action
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
from lerobot_videoglue.envs.metaworld_tasks import Crop
from lerobot_videoglue.keys import STATE_KEY, camera_keys, env_key

Frame = dict[str, Any]
Rollout = tuple[int, list[Frame], bool]  # seed, frames, solved


def frame_from_observation(obs: dict[str, Any], cameras: Sequence[str]) -> Frame:
    """Env observation -> the dataset's observation features for one frame (no action, no task yet)."""
    frame: Frame = {STATE_KEY: obs["agent_pos"].astype(np.float32)}
    for cam in cameras:
        keys = camera_keys(cam)
        frame[keys.image] = obs["pixels"][cam]
        frame[keys.depth] = obs[env_key(keys.depth)][..., None]
        frame[keys.object_mask] = obs[env_key(keys.object_mask)][..., None].astype(np.uint16)
        frame[keys.camera_matrix] = obs[env_key(keys.camera_matrix)]
    return frame


def record_episode(env: MetaWorldRGBDEnv, seed: int, steps_after_success: int,
                   action_noise: float = 0.0) -> tuple[list[Frame], bool]:
    """Roll out the expert from `reset(seed)` (`record_from`, its noise drawn from a generator seeded by `seed`)."""
    if action_noise < 0:
        raise ValueError(f"action_noise must be >= 0, got {action_noise}")
    obs, _ = env.reset(seed=seed)
    return record_from(env, obs, env._max_episode_steps, steps_after_success, action_noise, np.random.default_rng(seed))


def record_from(env: MetaWorldRGBDEnv, obs: dict[str, Any], max_steps: int, steps_after_success: int,
                action_noise: float = 0.0, rng: np.random.Generator | None = None) -> tuple[list[Frame], bool]:
    """Roll out the expert from the env's current state, whose observation is `obs`; frame t holds the observation
    before action t.

    With `action_noise` > 0 the env executes the expert's action plus Gaussian noise of that standard deviation on
    the hand's x, y, z (clipped to [-1, 1]; the gripper's command is the expert's), drawn from `rng`, while `action`
    records the expert's own action: the demos then show the expert correcting the drift the noise causes, states a
    learner that errs will visit (DART, Laskey et al. 2017). The episode ends `steps_after_success` steps after the
    task is first solved, or after `max_steps` steps. Returns the frames and whether the task was solved.
    """
    if action_noise > 0 and rng is None:
        raise ValueError("action_noise > 0 needs the generator its noise is drawn from (rng)")
    frames: list[Frame] = []
    solved_at: int | None = None
    for t in range(max_steps):
        action = expert_action(env.task, env.raw_observation)
        frame = frame_from_observation(obs, env.cameras)
        executed = action.copy()
        if action_noise > 0:
            executed[:3] = np.clip(action[:3] + rng.normal(0.0, action_noise, 3), -1.0, 1.0)
        obs, reward, _, _, info = env.step(executed)
        solved_at = t if solved_at is None and info["is_success"] else solved_at
        frame.update({"action": action, "next.reward": np.array([reward], np.float32),
                      "next.success": np.array([solved_at is not None])})
        frames.append(frame)
        if solved_at is not None and t - solved_at >= steps_after_success:
            break
    return frames, solved_at is not None


_worker_env: dict[tuple[str, tuple[str, ...], int, Crop | None], MetaWorldRGBDEnv] = {}


def _record_in_worker(
    task: str, cameras: tuple[str, ...], image_size: int, crop: Crop | None, seed: int, steps_after_success: int,
    action_noise: float,
) -> tuple[list[Frame], bool]:
    """Runs in a worker process: reuse that process's env for the task, or replace it by one for a new task."""
    key = (task, cameras, image_size, crop)
    if key not in _worker_env:
        for env in _worker_env.values():
            env.close()
        _worker_env.clear()
        _worker_env[key] = MetaWorldRGBDEnv(task, cameras=cameras, image_size=image_size, crop=crop)
    return record_episode(_worker_env[key], seed, steps_after_success, action_noise)


class ExpertRollouts:
    """Expert episodes for lists of seeds, from `workers` spawned processes (0: in this process).

    Use as a context manager; `rollouts(task, seeds)` yields (seed, frames, solved) in seed order and keeps at most
    two episodes per worker in flight. Closing the generator early cancels the episodes not yet started.
    """

    def __init__(self, cameras: Sequence[str], image_size: int, steps_after_success: int, workers: int = 0,
                 action_noise: float = 0.0, crop: Crop | None = None) -> None:
        if workers < 0:
            raise ValueError(f"`workers` must be >= 0, got {workers}")
        self.cameras, self.image_size, self.crop = tuple(cameras), image_size, crop
        self.steps_after_success, self.workers = steps_after_success, workers
        self.action_noise = action_noise
        self._pool: ProcessPoolExecutor | None = None

    def __enter__(self) -> Self:
        if self.workers > 0:
            self._pool = ProcessPoolExecutor(self.workers, mp_context=multiprocessing.get_context("spawn"))
        return self

    def __exit__(
        self, exc_type: type[BaseException] | None, exc: BaseException | None, tb: TracebackType | None
    ) -> None:
        if self._pool is not None:
            self._pool.shutdown(cancel_futures=True)
            self._pool = None

    def rollouts(self, task: str, seeds: Sequence[int]) -> Iterator[Rollout]:
        if self._pool is None:
            env = MetaWorldRGBDEnv(task, cameras=self.cameras, image_size=self.image_size, crop=self.crop)
            try:
                for seed in seeds:
                    yield seed, *record_episode(env, seed, self.steps_after_success, self.action_noise)
            finally:
                env.close()
            return
        pending: deque[tuple[int, Future]] = deque()
        todo = iter(seeds)
        try:
            while True:
                while len(pending) < 2 * self.workers and (seed := next(todo, None)) is not None:
                    future = self._pool.submit(_record_in_worker, task, self.cameras, self.image_size, self.crop,
                                               seed, self.steps_after_success, self.action_noise)
                    pending.append((seed, future))
                if not pending:
                    return
                seed, future = pending.popleft()
                yield seed, *future.result()
        finally:
            for _, future in pending:
                future.cancel()
