"""The `avdc` policy: LeRobot glue around AVDC's method.

`AVDCModel` holds the method's learned parts: the video (or flow) generator, its EMA and, for the ID variant, the
inverse-dynamics head. `AVDCPolicy` feeds it LeRobot batches: in training, clips of `num_frames` frames of every
camera (the diffusion loss; never `action`, except for the ID head); when acting, one batched sampler call for every
env that needs a plan, then the correspondence pipeline (`lerobot_videoglue.correspondence`: flow, object motion,
3-D subgoals) and one grasp/push controller per env, which asks for a replan when the hand stalls.
"""

import copy
import logging
import time
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import torch
from einops import rearrange
from lerobot.policies.pretrained import PreTrainedPolicy
from lerobot.utils.constants import OBS_STATE
from torch import Tensor, nn

from lerobot_videoglue.correspondence.controller_bank import ControllerBank
from lerobot_videoglue.correspondence.flow import FlowEstimator, make_flow_estimator
from lerobot_videoglue.correspondence.object_plan import ObjectPlan, plan_consistency, plan_object_motion
from lerobot_videoglue.correspondence.rigid import solver_options
from lerobot_videoglue.envs.metaworld_tasks import AVDC_MODES, task_descriptions
from lerobot_videoglue.keys import camera_keys
from lerobot_videoglue.models.diffusion import EMA
from lerobot_videoglue.models.text import LazyTextEncoder
from lerobot_videoglue.models.video_generator import VideoGenerator, from_diffusion_space, to_diffusion_space
from lerobot_videoglue.policies.avdc.configuration_avdc import VIDEO_CHANNELS, AVDCConfig, image_keys
from lerobot_videoglue.policies.avdc.frames import (
    center_crop,
    crop_box,
    crop_camera_matrix,
    to_resolution,
    to_uint8_video,
)
from lerobot_videoglue.policies.avdc.model_card import model_card_section
from lerobot_videoglue.policies.avdc.plan_pictures import PlanLog, save_plan_pictures
from lerobot_videoglue.policies.camera_view import check_view, training_view

log = logging.getLogger(__name__)


class AVDCModel(nn.Module):
    """The learned parts: `generator` (U-Net + diffusion + frozen text encoder), `ema` (the U-Net's EMA copy, used
    for sampling) and, for the ID variant, `inverse_dynamics` (frame t, frame t + stride) -> action."""

    def __init__(self, config: AVDCConfig):
        super().__init__()
        self.config = config
        text_options: dict[str, Any] = {}
        if config.text_encoder == "hashed":
            text_options["dim"] = config.unet.cond_dim
        elif config.text_encoder == "clip" and config.text_model is not None:
            text_options["model_name"] = config.text_model
        text = LazyTextEncoder(config.text_encoder, config.unet.cond_dim, **text_options)
        self.generator = VideoGenerator(config.unet, config.diffusion, text, config.cond_range)
        self.ema = EMA(self.generator.unet, decay=config.ema_decay, update_every=config.ema_update_every)
        self.inverse_dynamics: nn.Module | None = None
        if config.variant == "inverse_dynamics":
            self.inverse_dynamics = inverse_dynamics_head(config)

    def prompts(self, tasks: list[str]) -> list[str]:
        """The texts the model is conditioned on: each instruction, or its `prompt_map` replacement."""
        return [self.config.prompt_map.get(t, t) for t in tasks]

    def loss(self, current: Tensor, target: Tensor, tasks: list[str], mask: Tensor | None = None) -> Tensor:
        """Diffusion loss. current (N, 3, h, w) in [0, 1]; target (N, C, T-1, h, w) in diffusion space."""
        return self.generator.loss(current, target, self.prompts(tasks), mask=mask)

    @torch.no_grad()
    def imagine(self, current: Tensor, tasks: list[str]) -> Tensor:
        """The EMA model's future for N rows in one sampler call: video (N, 3, T-1, h, w) in [0, 1], or for the
        flow variant flows (N, 2, T-1, h, w) in pixels of the model's resolution."""
        c = self.config
        out = self.generator.sample(
            current, self.prompts(tasks), sampler=c.sampler, steps=c.sampling_steps,
            guidance_weight=c.guidance_weight, denoiser=self.ema.model,
        )
        return out * c.flow_scale if c.variant == "flow" else from_diffusion_space(out)


def inverse_dynamics_head(config: AVDCConfig) -> nn.Module:
    """The ID variant's head: VideoGlue's `InverseDynamicsHead` (the project's one inverse-dynamics model)."""
    from lerobot_videoglue.models.action_heads import InverseDynamicsConfig, InverseDynamicsHead
    from lerobot_videoglue.models.resnet import ResNetConfig

    encoder = ResNetConfig(depth=config.id_encoder_depth, in_channels=2 * VIDEO_CHANNELS,
                           base_width=config.id_encoder_width)
    return InverseDynamicsHead(InverseDynamicsConfig(encoder=encoder, hidden_dim=config.id_hidden_dim),
                               config.action_dim)


@dataclass
class _VideoState:
    """What one env carries between steps in the ID variant: its imagined video (T-1, 3, h, w), how many it asked
    for, the frame it steers toward and the steps spent on it."""

    plans: int = 0
    video: Tensor | None = None
    frame: int = 0
    steps_on_frame: int = 0


@dataclass
class _Observation:
    """One env's observation for planning, cropped like the frames: image (3, H, W) in [0, 1], depth (H, W) metres,
    mask (H, W) bool, camera matrix (3, 4) of that image, hand (3,) metres."""

    image: Tensor
    depth: np.ndarray
    mask: np.ndarray
    camera_matrix: np.ndarray
    hand: np.ndarray
    task: str


class AVDCPolicy(PreTrainedPolicy):
    """AVDC in LeRobot's factory (`--policy.type=avdc`); see `AVDCConfig` for what it reads and its fields."""

    config_class = AVDCConfig
    name = "avdc"

    def __init__(self, config: AVDCConfig, dataset_stats: Any = None, dataset_meta: Any = None, **kwargs: Any):
        super().__init__(config)
        config.validate_features()
        if config.camera_view is None:
            config.camera_view = training_view(dataset_meta, config.camera,
                                               *config.input_features[camera_keys(config.camera).image].shape[1:])
        self.config = config
        self.model = AVDCModel(config)
        self._flow: FlowEstimator | None = None
        self.plan_log = PlanLog(Path(config.save_decisions) if config.save_decisions else None)
        self.controllers = ControllerBank(self._plan_budget, config.action_dim, tuned=config.tuned_controller)
        self._videos: list[_VideoState] = []
        self._recent_losses: deque[float] = deque(maxlen=100)  # for the model card

    # ---- training ---------------------------------------------------------------------------------------

    def get_optim_params(self) -> list[nn.Parameter]:
        """The trainable parameters (the EMA copy is frozen and updated in `update`)."""
        return [p for p in self.parameters() if p.requires_grad]

    def update(self) -> None:
        """Called by lerobot-train after every optimiser step: advance the EMA."""
        self.model.ema.update(self.model.generator.unet)

    @property
    def flow(self) -> FlowEstimator:
        if self._flow is None:
            self._flow = make_flow_estimator(self.config.flow_backend, **self.config.flow_options)
        return self._flow

    def clips(self, batch: dict[str, Any]) -> tuple[Tensor, Tensor, list[str]]:
        """Every camera's clip as its own sample: frames (N, T, 3, h, w) in [0, 1] at the model's resolution,
        is_pad (N, T) bool, and the N instructions."""
        c = self.config
        keys = [k for k in image_keys(batch) if isinstance(batch[k], Tensor) and batch[k].ndim == 5]
        if not keys:
            raise ValueError(
                "avdc's forward needs clips (B, T, 3, H, W) of a camera: train it with lerobot-train, which reads "
                f"the frames its config asks for; the batch has {sorted(k for k in batch if k.startswith('obs'))}"
            )
        frames = torch.cat([batch[k] for k in keys])
        if frames.shape[1] != c.num_frames:
            raise ValueError(f"clips have {frames.shape[1]} frames, `policy.num_frames` is {c.num_frames}")
        is_pad = torch.cat([
            batch.get(f"{k}_is_pad", torch.zeros(frames.shape[:2], dtype=torch.bool)) for k in keys
        ]).to(frames.device)
        tasks = list(batch["task"]) * len(keys)
        return to_resolution(frames, c.center_crop, c.image_size), is_pad, tasks

    def flow_targets(self, frames: Tensor) -> Tensor:
        """Flow between consecutive frames (N, T, 3, h, w) by the flow backend -> (N, 2, T-1, h, w) pixels."""
        flows = [torch.from_numpy(self.flow(to_uint8_video(clip))) for clip in frames]
        return rearrange(torch.stack(flows), "n t h w c -> n c t h w").to(frames.device)

    def forward(self, batch: dict[str, Any]) -> tuple[Tensor, dict[str, float]]:
        """The diffusion loss on every camera's clip (the video, or for the flow variant the flows computed from
        the frames, scaled by 1 / `flow_scale`). Only the ID variant's head reads `action`."""
        frames, is_pad, tasks = self.clips(batch)
        current = frames[:, 0]
        if self.config.variant == "flow":
            target = self.flow_targets(frames) / self.config.flow_scale
        else:
            target = to_diffusion_space(rearrange(frames[:, 1:], "n t c h w -> n c t h w"))
        mask = None
        if self.config.pad_frames == "mask":
            mask = rearrange((~is_pad[:, 1:]).float(), "n t -> n 1 t 1 1")
        loss = self.model.loss(current, target, tasks, mask)
        info = {f"{self.config.variant}_loss": loss.item(), "padded_frames": is_pad[:, 1:].float().mean().item()}
        if self.model.inverse_dynamics is not None:
            # (frame t, frame t + stride) -> the action at t, for every camera's clip; padded goals left out.
            action = batch["action"][:, 0].repeat(frames.shape[0] // batch["action"].shape[0], 1)
            id_loss = self.model.inverse_dynamics.loss(current, frames[:, 1], action, mask=~is_pad[:, 1])
            info["inverse_dynamics_loss"] = id_loss.item()
            loss = loss + id_loss
        self._recent_losses.append(loss.item())
        return loss, info

    def generate_model_card(self, dataset_repo_id: str, model_type: str, license: str | None,
                            tags: list[str] | None, cfg: Any = None, dataset_meta: Any = None) -> Any:
        """LeRobot's model card plus what AVDC is, what it was trained on and the training numbers measured."""
        card = super().generate_model_card(dataset_repo_id, model_type, license, tags, cfg=cfg,
                                           dataset_meta=dataset_meta)
        card.text += model_card_section(self, dataset_repo_id, cfg, dataset_meta)
        return card

    # ---- acting -------------------------------------------------------------------------------------------

    def reset(self) -> None:
        """Forget every env's plan and controller (LeRobot calls this before each batch of rollouts)."""
        self.controllers.reset()
        self._videos = []

    def predict_action_chunk(self, batch: dict[str, Any], **kwargs: Any) -> Tensor:
        """The action `select_action` would take now, as a chunk of length 1: (B, 1, action_dim). Every env's plan,
        controller and plan count are left as they were (as LeRobot's policies leave their action queues alone
        here): a plan it had to make is logged and then dropped, so the next `select_action` plans again."""
        saved = copy.deepcopy((self.controllers.envs, self._videos))
        try:
            return self.select_action(batch)[:, None]
        finally:
            self.controllers.envs, self._videos = saved

    @torch.no_grad()
    def select_action(self, batch: dict[str, Any], **kwargs: Any) -> Tensor:
        """(B, action_dim) actions: each env's controller follows its plan; envs without one (the first step) or
        whose controller asks for a replan get a new plan from one batched sampler call."""
        if self.config.variant == "inverse_dynamics":
            return self._select_action_inverse_dynamics(batch)
        observations = self._observations(batch)
        actions, need = self.controllers.step([obs.hand for obs in observations])
        if need:
            for row, plan in zip(need, self._plan([observations[i] for i in need], need), strict=True):
                actions[row] = self.controllers.take_plan(row, plan, observations[row].hand,
                                                          self._mode(observations[row].task))
        return torch.from_numpy(np.stack(actions)).to(batch[self.config.image_key].device)

    def _select_action_inverse_dynamics(self, batch: dict[str, Any]) -> Tensor:
        """AVDC (ID): the head steers each env toward its imagined frame k, `frame_stride` steps per frame; envs
        without a video, or whose video is used up while replans remain, get one from one batched sampler call."""
        c = self.config
        key = self.config.image_key
        if key not in batch:
            raise KeyError(f"the inverse-dynamics variant acts from {key}, which the observation lacks")
        check_view(c.camera_view, c.check_view, batch, c.camera)
        current = to_resolution(center_crop(batch[key], c.center_crop), None, c.image_size)
        tasks = list(batch.get("task") or [""] * current.shape[0])
        if len(self._videos) != current.shape[0]:
            self._videos = [_VideoState() for _ in range(current.shape[0])]
        frames = c.num_frames - 1
        need = [i for i, env in enumerate(self._videos)
                if (env.video is None or env.frame >= frames) and env.plans < self._plan_budget]
        if need:
            start = time.perf_counter()
            videos = self.model.imagine(current[need], [tasks[i] for i in need])
            sample_s = (time.perf_counter() - start) / len(need)
            for i, video in zip(need, videos, strict=True):
                env = self._videos[i]
                env.video = rearrange(video, "c t h w -> t c h w")
                env.frame = env.steps_on_frame = 0
                env.plans += 1
                self.plan_log.add({"row": i, "task": tasks[i], "sample_s": round(sample_s, 4),
                                   "plan_total_s": round(sample_s, 4)})
        goals = torch.stack([env.video[min(env.frame, frames - 1)] for env in self._videos])
        actions = self.model.inverse_dynamics.predict(current, goals)
        for env in self._videos:
            env.steps_on_frame += 1
            if env.steps_on_frame >= c.frame_stride:
                env.frame, env.steps_on_frame = env.frame + 1, 0
        return actions

    @property
    def _plan_budget(self) -> int:
        """Plans an env may ask for: the first and `max_replans` more (only the first without replanning)."""
        return 1 + (self.config.max_replans if self.config.replan else 0)

    def _observations(self, batch: dict[str, Any]) -> list[_Observation]:
        """Per-env observations from a LeRobot batch; a missing key raises a KeyError naming it."""
        keys = camera_keys(self.config.camera)
        check_view(self.config.camera_view, self.config.check_view, batch, self.config.camera)
        wanted = self.config.acting_keys()
        missing = [k for k in wanted if k not in batch]
        if missing:
            raise KeyError(
                f"avdc acts from {wanted} but the observation lacks {missing}. Evaluate on an env that provides "
                f"them for camera {self.config.camera!r} (--env.type=metaworld_rgbd --env.camera={self.config.camera}),"
                " or map the env's keys with --rename_map."
            )
        image = batch[keys.image]
        top, left, _, _ = crop_box(image.shape[-2], image.shape[-1], self.config.center_crop)
        images = center_crop(image, self.config.center_crop)
        depth = center_crop(batch[keys.depth], self.config.center_crop).float().cpu().numpy()
        mask = center_crop(batch[keys.object_mask], self.config.center_crop).float().cpu().numpy() > 0.5
        matrices = batch[keys.camera_matrix].double().cpu().numpy()
        hands = batch[OBS_STATE][:, :3].double().cpu().numpy()
        tasks = list(batch.get("task") or [""] * image.shape[0])
        return [
            _Observation(images[i], depth[i].reshape(depth.shape[-2:]), mask[i].reshape(mask.shape[-2:]),
                         crop_camera_matrix(matrices[i], top, left), hands[i], tasks[i])
            for i in range(image.shape[0])
        ]

    def _plan(self, observations: list[_Observation], rows: list[int]) -> list[ObjectPlan | None]:
        """New plans for the given envs: `num_videos` videos per env in one batched sampler call, the
        correspondence pipeline on each, and per env the plan with the best `plan_consistency`. A plan that cannot
        be made (no object pixels in the mask) is None."""
        c = self.config
        k = c.num_videos
        current = to_resolution(torch.stack([o.image for o in observations]), None, c.image_size)
        start = time.perf_counter()
        tasks = [o.task for o in observations for _ in range(k)]
        future = self.model.imagine(current.repeat_interleave(k, dim=0), tasks)
        sample_s = (time.perf_counter() - start) / len(observations)
        plans: list[ObjectPlan | None] = []
        for i, (obs, row, now) in enumerate(zip(observations, rows, current, strict=True)):
            seed = int(torch.randint(0, 2**31 - 1, ()))  # the same points for every video: the videos are compared
            record: dict[str, Any] = {"row": row, "task": obs.task, "sample_s": round(sample_s, 4)}
            try:
                made = [self._plan_video(obs, now, imagined, seed) for imagined in future[i * k:(i + 1) * k]]
            except ValueError as err:  # the object is not visible: no points to track
                plans.append(None)
                self.plan_log.add({**record, "failed": str(err)})
                continue
            scores = [plan_consistency(plan) for plan, _ in made]
            best = max(range(k), key=scores.__getitem__)
            plan, frames = made[best]
            plans.append(plan)
            timing = plan.timing.as_dict()
            total = sample_s + sum(p.timing.total_s for p, _ in made)
            if k > 1:
                record |= {"video": best, "consistency": [[round(v, 4) for v in score] for score in scores]}
            index = self.plan_log.add({**record, **timing, "plan_total_s": round(total, 4),
                                       "lost_at": plan.lost_at, "displacement_m": round(plan.displacement_m, 4)})
            if self.plan_log.directory is not None:
                save_plan_pictures(self.plan_log.directory / f"plan_{index:04d}_env{row}", frames, plan)
        return plans

    def _plan_video(self, obs: _Observation, now: Tensor, imagined: Tensor,
                    seed: int) -> tuple[ObjectPlan, np.ndarray]:
        """The plan from one imagined video (3, T-1, h, w) in [0, 1] (flows (2, T-1, h, w) for the flow
        variant) that starts at `now` (3, h, w), and the frames it was made from (T, h, w, 3) uint8."""
        c = self.config
        frames = to_uint8_video(now[None]) if c.variant == "flow" else to_uint8_video(
            torch.cat([now[None], rearrange(imagined, "c t h w -> t c h w")]))
        flow = rearrange(imagined, "c t h w -> t h w c").cpu().numpy() if c.variant == "flow" else self.flow
        plan = plan_object_motion(frames, obs.depth, obs.mask, obs.camera_matrix, flow, num_points=c.num_points,
                                  fit=solver_options(c.fit_solver), rng=seed, max_color_change=c.max_color_change,
                                  point_weights=c.point_weights, carry_hidden=c.carry_hidden)
        return plan, frames

    def _mode(self, task: str) -> str | None:
        """The controller's grasp/push mode for an instruction (None: decided from the first plan)."""
        if self.config.grasp_mode != "table":
            return self.config.grasp_mode
        names = {text: name for name, text in task_descriptions().items()}
        if names.get(task) not in AVDC_MODES:
            raise ValueError(f"`policy.grasp_mode='table'` knows the AVDC Meta-World tasks only, not {task!r}")
        return AVDC_MODES[names[task]]
