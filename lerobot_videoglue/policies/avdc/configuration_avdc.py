"""`--policy.type=avdc`: AVDC (Ko et al., "Learning to Act from Actionless Videos through Dense Correspondences").

A text-conditioned video diffusion model, trained on actionless videos, imagines the next frames of the task from
the current one; optical flow between the imagined frames, the current depth, the object mask and the camera matrix
give the object's rigid motion, whose 3-D path a grasp/push controller follows, replanning when the arm stalls.
"""

from __future__ import annotations

import logging
import math
import statistics
from dataclasses import dataclass, field
from typing import Any, Literal, get_args

from lerobot.configs import FeatureType, NormalizationMode, PolicyFeature, PreTrainedConfig
from lerobot.optim.optimizers import AdamConfig
from lerobot.utils.constants import ACTION, OBS_STATE

from lerobot_videoglue.correspondence.flow import AVDC_FLOW_OPTIONS, FLOW_BACKENDS
from lerobot_videoglue.correspondence.object_plan import POINT_WEIGHTS
from lerobot_videoglue.envs.metaworld_tasks import ACTION_DIM
from lerobot_videoglue.keys import IMAGE_PREFIX, camera_keys
from lerobot_videoglue.models.diffusion import DiffusionConfig, Sampler, check_sampling
from lerobot_videoglue.models.text import CLIP_DIM, MINILM_DIM, TextEncoderName
from lerobot_videoglue.models.video_generator import CondRange
from lerobot_videoglue.models.video_unet import VideoUNetConfig
from lerobot_videoglue.policies.camera_choice import camera_name, choose_camera, image_key_of
from lerobot_videoglue.policies.normalization import identity_normalization

log = logging.getLogger(__name__)

Variant = Literal["video", "flow", "inverse_dynamics"]
PadFrames = Literal["hold", "mask"]
VIDEO_CHANNELS = 3
FLOW_CHANNELS = 2
TEXT_WIDTHS: dict[str, int] = {"minilm": MINILM_DIM, "clip": CLIP_DIM}


@PreTrainedConfig.register_subclass("avdc")
@dataclass
class AVDCConfig(PreTrainedConfig):
    """AVDC's hyperparameters; paper values (Ko et al. 2024, Meta-World, appendix C) are the defaults.

    Inputs. Training reads the videos of every camera of the dataset (`observation.images.<cam>`; each camera's clip
    is a separate sample, as AVDC trained one model on three cameras) and `task`; it never reads `action` (except
    the inverse-dynamics head of the ID variant). Acting reads, for `camera`, the image, `observation.depth.<cam>`
    (metres), `observation.object_mask.<cam>`, `observation.camera_matrix.<cam>` and the hand position
    `observation.state[:3]` (metres), which `--env.type=metaworld_rgbd` provides. Nothing is normalised.

    Fields:
        camera: the camera the policy acts with (`policies.camera_choice`), by name; None = the dataset's only
            camera (with several: the first in the dataset's order).
            `input_features` declares only this camera's image, so LeRobot's feature check passes on an env that has
            this camera (its depth and masks count as images there).
        image_size: (H, W) pixels of the video model (paper, Meta-World: 128 x 128). Frames are resized to it.
        center_crop: (H, W) centre crop taken from every frame (and, when acting, from depth, mask and camera
            matrix) before resizing; None = none. AVDC's Meta-World model saw the centre 128 x 128 of 320 x 240
            renders: render 240 x 240 and crop 128 x 128 to show a released checkpoint the same view.
        num_frames: frames of a clip, the current one included (paper: 8, i.e. 7 generated).
        frame_stride: dataset frames between consecutive clip frames; None = derived from the training dataset's
            episode lengths (median length - 1 spread over the clip, so a clip from an episode's start spans it to
            the end). AVDC sampled 8 frames evenly from a random start to the episode's end; see the README.
        pad_frames: clip frames past the episode's end are copies of its last frame (LeRobot's padding, flagged by
            `<key>_is_pad`): 'hold' trains on them (the robot stays at the goal, as AVDC's iTHOR model was trained),
            'mask' leaves them out of the loss.
        variant: 'video' (AVDC: imagine RGB frames, flow between them), 'flow' (AVDC (Flow): the U-Net generates
            the flow fields directly, trained on flow the flow backend computes from the dataset's frames) or
            'inverse_dynamics' (AVDC (ID): a head (frame t, frame t + stride) -> action, trained on the dataset's
            actions, acts on the imagined video instead of the correspondence pipeline).
        unet: the denoiser (paper: 128 channels, mult (1, 2, 3, 4, 5), 2 blocks, attention at 8 and 16, heads of 32,
            each frame normalised on its own in attention). `num_frames`, `in_channels` and `cond_dim` are set
            from `num_frames`, `variant` and `text_encoder`.
        diffusion: 100 steps, cosine schedule, v-prediction, min-SNR 5 (paper).
        text_encoder: 'minilm' (default, offline), 'clip' (AVDC: openai/clip-vit-base-patch32; needs the Hub or a
            local copy) or 'hashed' (tests). text_model: the CLIP model id or path (None: the default).
        prompt_map: instruction -> text the model was trained on (AVDC's Meta-World model knows 'door open', not
            LeRobot's 'Open a door with a revolving joint'); instructions not in it are used as they are.
        cond_range: the current frame fed in [0, 1] ('unit', AVDC) or [-1, 1] ('symmetric').
        flow_scale: pixels per unit of the flow variant's diffusion targets (the reference divides flow by 128).
        flow_backend, flow_options: optical flow (`correspondence.flow.make_flow_estimator`): 'dis' (default),
            'farneback', 'raft' (needs flow_options {"weights": PATH}) or 'learned' (RAFT-small trained on
            Meta-World renders, `videoglue-train-flow`); flow_options are passed to the backend (default:
            `AVDC_FLOW_OPTIONS`, DIS tuned for small objects on 4x upsampled frames, the oracle run's choice; left at
            that default with another backend, they become {}, that backend's own defaults).
        fit_solver: rigid-fit preset (`correspondence.rigid.SOLVER_PRESETS`); num_points: object points (500).
        max_color_change: drop a tracked point whose colour changes by more than this (RGB distance; the gripper
            covers it); None: no check (the reference).
        point_weights: how each step's rigid fit counts the points (`plan_object_motion`): None, each point once
            (the reference); 'pixel', each flow pixel they read once, so that many samples of a small object do not
            outweigh the fit's small-motion prior along the viewing ray.
        carry_hidden: tracked points that the plan's checks hide (covered, out of frame) ride along with the fitted
            motion and count again once visible; False drops them for good (the reference).
        grasp_mode: 'grasp', 'push', None to decide from the first plan (vertical motion > 0.1 m: grasp, the paper),
            or 'table' for the reference's per-task table (Meta-World instructions only).
        tuned_controller: the controller values the oracle run chose where they differ from the reference
            (`ControllerThresholds.tuned()`); False keeps the reference's.
        lr, betas, grad_clip_norm: Adam 1e-4, (0.9, 0.99), gradient norm clipped at 1.0 (paper).
        ema_decay, ema_update_every: EMA of the U-Net, 0.999 every 10 steps (paper); sampling uses the EMA weights.
        sampler, sampling_steps: how acting denoises: 'ddpm' with all the diffusion's 100 steps (the paper's
            Meta-World runs), or 'ddim' with fewer (the paper's 10-step DDIM reached 37.5 % instead of 43.1 %).
        guidance_weight: classifier-free text guidance w in eps = (1 + w) eps(text) - w eps(no text); None = off
            (the paper's Meta-World runs).
        num_videos: videos imagined per plan, all in one batched sampler call (AVDC: 1). With K > 1 each is
            turned into a plan and the one with the best `plan_consistency` is kept (beyond the paper; it rewards a
            coherent rigid motion, not progress). Video and flow variants only.
        replan: replan when the hand moved < 1 mm on 15 steps (paper); False gives AVDC (No Replan).
        max_replans: plans after the first (paper: 5).
        action_dim: the action the policy outputs; None = from the data: the dataset's action width for the ID
            variant's head, Meta-World's 4 (dx, dy, dz, gripper: what the grasp/push controller commands) for the
            video and flow variants, which never read the dataset's actions (any width is fine for training).
        camera_view: the training camera's view (its projection, normalised: `policies.camera_view`), recorded
            from the dataset at training when it has a fixed camera matrix (None = unknown, not checked).
        check_view: when acting, refuse an env whose camera matrix is not `camera_view`.
        save_decisions: directory; every plan made while acting writes its pictures there (imagined video as GIF,
            flow, tracked points, projected subgoals) and a line of timings to plans.jsonl.
        id_encoder_depth, id_encoder_width, id_hidden_dim: the ID variant's head, VideoGlue's `InverseDynamicsHead`
            (`models/action_heads.py`): a ResNet-18/34 of that base width over (frame t || frame t + stride), then an
            MLP-ResNet of that width. When acting, the head steers toward imagined frame k for `frame_stride` steps
            (the frames' spacing), then k + 1; a used-up video is replanned while replans remain.
    Training batch size (paper: 16) and steps (60k) are the train config's (`configs/policy/avdc_metaworld.json`).
    """

    camera: str | None = None
    image_size: tuple[int, int] = (128, 128)
    center_crop: tuple[int, int] | None = None
    num_frames: int = 8
    frame_stride: int | None = None
    pad_frames: PadFrames = "hold"
    variant: Variant = "video"
    unet: VideoUNetConfig = field(default_factory=VideoUNetConfig.avdc_metaworld)
    diffusion: DiffusionConfig = field(default_factory=DiffusionConfig)
    text_encoder: TextEncoderName = "minilm"
    text_model: str | None = None
    prompt_map: dict[str, str] = field(default_factory=dict)
    cond_range: CondRange = "unit"
    flow_scale: float = 128.0
    flow_backend: str = "dis"
    flow_options: dict[str, Any] = field(default_factory=lambda: dict(AVDC_FLOW_OPTIONS))
    fit_solver: str = "prior"
    num_points: int = 500
    max_color_change: float | None = None
    point_weights: str | None = None
    carry_hidden: bool = False
    grasp_mode: str | None = None
    tuned_controller: bool = False
    lr: float = 1e-4
    betas: tuple[float, float] = (0.9, 0.99)
    grad_clip_norm: float = 1.0
    ema_decay: float = 0.999
    ema_update_every: int = 10
    sampler: Sampler = "ddpm"
    sampling_steps: int = 100
    guidance_weight: float | None = None
    num_videos: int = 1
    replan: bool = True
    max_replans: int = 5
    action_dim: int | None = None
    camera_view: list[list[float]] | None = None
    check_view: bool = True
    save_decisions: str | None = None
    id_encoder_depth: int = 18
    id_encoder_width: int = 64
    id_hidden_dim: int = 256

    normalization_mapping: dict[str, NormalizationMode] = field(default_factory=identity_normalization)

    def __post_init__(self) -> None:
        super().__post_init__()
        self.image_size = tuple(self.image_size)
        self.betas = tuple(self.betas)
        if self.center_crop is not None:
            self.center_crop = tuple(self.center_crop)
        for name, kind in (("variant", Variant), ("pad_frames", PadFrames), ("text_encoder", TextEncoderName)):
            if getattr(self, name) not in get_args(kind):
                raise ValueError(f"`policy.{name}` must be one of {get_args(kind)}, got {getattr(self, name)!r}")
        if self.num_frames < 2:
            raise ValueError(
                f"`policy.num_frames` counts the current frame and the imagined ones: >= 2, got {self.num_frames}"
            )
        if self.frame_stride is not None and self.frame_stride < 1:
            raise ValueError(f"`policy.frame_stride` must be >= 1 (or None to derive it), got {self.frame_stride}")
        # The U-Net's shape follows from the policy's fields.
        self.unet.num_frames = self.num_frames - 1
        self.unet.in_channels = FLOW_CHANNELS if self.variant == "flow" else VIDEO_CHANNELS
        self.unet.cond_channels = VIDEO_CHANNELS
        self.unet.out_channels = None
        if self.text_encoder in TEXT_WIDTHS and self.text_model is None:
            self.unet.cond_dim = TEXT_WIDTHS[self.text_encoder]
        self.unet.__post_init__()
        factor = self.unet.downsample_factor
        if len(self.image_size) != 2 or any(s < 1 or s % factor for s in self.image_size):
            raise ValueError(
                f"`policy.image_size` {self.image_size} must be (H, W) with both divisible by the U-Net's "
                f"downsampling 2 ** (len(unet.channel_mult) - 1) = {factor}"
            )
        check_sampling(self.sampler, self.sampling_steps, self.diffusion.num_train_timesteps, "policy.")
        if self.max_replans < 0:
            raise ValueError(f"`policy.max_replans` must be >= 0, got {self.max_replans}")
        if self.num_videos < 1 or (self.num_videos > 1 and self.variant == "inverse_dynamics"):
            raise ValueError(f"`policy.num_videos` must be >= 1, and 1 for the inverse_dynamics variant (it follows "
                             f"its video's frames; there is no plan to rank), got {self.num_videos}")
        if self.flow_scale <= 0:
            raise ValueError(f"`policy.flow_scale` must be positive (pixels), got {self.flow_scale}")
        if self.point_weights is not None and self.point_weights not in POINT_WEIGHTS:
            raise ValueError(f"`policy.point_weights` must be None or one of {POINT_WEIGHTS}, got "
                             f"{self.point_weights!r}")
        if self.flow_backend not in FLOW_BACKENDS:
            raise ValueError(f"`policy.flow_backend` must be one of {FLOW_BACKENDS}, got {self.flow_backend!r}")
        if self.flow_backend != "dis" and self.flow_options == AVDC_FLOW_OPTIONS:
            self.flow_options = {}  # the default options tune DIS; another backend starts from its own defaults
        if self.grasp_mode not in (None, "grasp", "push", "table"):
            raise ValueError(f"`policy.grasp_mode` must be 'grasp', 'push', 'table' or None, got {self.grasp_mode!r}")

    # ---- what the dataset must give -------------------------------------------------------------------------

    @property
    def clip_offsets(self) -> list[int]:
        """Frame offsets of a clip: the current frame and `num_frames - 1` more, `frame_stride` apart."""
        if self.frame_stride is None:
            raise ValueError("`policy.frame_stride` is not set yet: it is derived from the training dataset")
        return [k * self.frame_stride for k in range(self.num_frames)]

    @property
    def observation_delta_indices(self) -> list[int] | None:
        """Used by LeRobot only when the plugin's per-key hook (`policies.delta_timestamps`) is not installed."""
        return self.clip_offsets if self.frame_stride is not None else None

    @property
    def action_delta_indices(self) -> list[int] | None:
        return [0] if self.variant == "inverse_dynamics" else None

    @property
    def reward_delta_indices(self) -> None:
        return None

    def delta_timestamps(self, ds_meta: Any) -> dict[str, list[float]] | None:
        """Per-key delta timestamps for LeRobot's dataset (see `policies.delta_timestamps`): the clip offsets for
        every camera video, nothing for depth, masks and state (decoded at the current frame only, never used),
        and the current action for the ID variant. Derives `frame_stride` from the episode lengths when unset."""
        if self.frame_stride is None:
            self.frame_stride = stride_for_episodes(episode_lengths(ds_meta), self.num_frames)
            log.info("avdc: frame_stride derived from the dataset's episode lengths: %d", self.frame_stride)
        out = {key: [o / ds_meta.fps for o in self.clip_offsets] for key in image_keys(ds_meta.features)}
        if self.variant == "inverse_dynamics" and ACTION in ds_meta.features:
            out[ACTION] = [0.0]
        return out or None

    def validate_features(self) -> None:
        """Pick the acting camera, keep only its image in `input_features`, declare the action output."""
        image_key = choose_camera(self.type, self.camera, self.input_features, named_only=True, hint=(
            "Train on a dataset with a camera video (videoglue-convert-videos, videoglue-metaworld-demos) or rename "
            "the dataset's camera key"))
        self.camera = camera_name(image_key)
        feature = self.input_features[image_key]
        self.input_features = {image_key: PolicyFeature(FeatureType.VISUAL, tuple(feature.shape))}
        action = self.output_features.get(ACTION) if self.output_features else None
        if self.variant == "inverse_dynamics":
            if action is None:
                raise ValueError(
                    "the inverse-dynamics variant trains its head on actions, but the dataset has no `action`; "
                    "train it on action-labelled episodes (e.g. videoglue-metaworld-demos)"
                )
            if self.action_dim is None:
                self.action_dim = action.shape[0]
            elif tuple(action.shape) != (self.action_dim,):
                raise ValueError(f"avdc's ID head outputs {self.action_dim}-D actions (`policy.action_dim`), the "
                                 f"data has {tuple(action.shape)}; remove --policy.action_dim to take the data's")
        else:
            if self.action_dim not in (None, ACTION_DIM):
                raise ValueError(f"action_dim={self.action_dim}: the {self.variant} variant's grasp/push controller "
                                 f"commands Meta-World's {ACTION_DIM}-D actions (dx, dy, dz, gripper); remove "
                                 "--policy.action_dim")
            if action is not None and tuple(action.shape) != (ACTION_DIM,):
                log.info("avdc: the dataset's %s actions are not read (the %s variant trains on video); its "
                         "controller acts in %d-D", tuple(action.shape), self.variant, ACTION_DIM)
            self.action_dim = ACTION_DIM
        self.output_features = {ACTION: PolicyFeature(FeatureType.ACTION, (self.action_dim,))}

    @property
    def image_key(self) -> str:
        """The batch key of `camera`'s image, `observation.images.<camera>`."""
        return image_key_of(self.camera)

    def acting_keys(self) -> list[str]:
        """The observation keys acting reads: the camera's image, and for the video and flow variants its depth,
        object mask and camera matrix and the state (hand position)."""
        keys = camera_keys(self.camera)
        if self.variant == "inverse_dynamics":
            return [keys.image]
        return [keys.image, *keys.geometry, OBS_STATE]

    def check_env_features(self, features: dict[str, Any]) -> None:
        """Refuse, when `lerobot-eval` builds the policy, an env that lacks a key acting reads
        (`policies.env_features`).

        Raises:
            ValueError: naming the missing keys, the env's keys and the env that provides them.
        """
        missing = [key for key in self.acting_keys() if key not in features]
        if missing:
            raise ValueError(
                f"avdc acts from {self.acting_keys()}; this env gives {sorted(features)}, without {missing}. "
                f"--env.type=metaworld_rgbd --env.camera={self.camera} provides them (LeRobot's own `metaworld` env "
                "renders RGB only)."
            )

    def get_optimizer_preset(self) -> AdamConfig:
        return AdamConfig(lr=self.lr, betas=self.betas, weight_decay=0.0, grad_clip_norm=self.grad_clip_norm)

    def get_scheduler_preset(self) -> None:
        return None


# Fields renamed to VideoGlue's spelling (one vocabulary for both policies): old -> new (`policies.renamed_fields`).
RENAMED_FIELDS: dict[str, str] = {"resolution": "image_size", "save_plans": "save_decisions",
                                  "guidance": "guidance_weight"}


def image_keys(features: dict) -> list[str]:
    """The camera image keys `observation.images.<cam>` of a feature dict, sorted (depth and masks excluded)."""
    return sorted(k for k in features if k.startswith(IMAGE_PREFIX) and not k.endswith("_is_pad"))


def episode_lengths(ds_meta: Any) -> list[int]:
    """Frames per episode of a LeRobot dataset's metadata."""
    episodes = ds_meta.episodes
    return [int(b) - int(a) for a, b in zip(episodes["dataset_from_index"], episodes["dataset_to_index"], strict=True)]


def stride_for_episodes(lengths: list[int], num_frames: int) -> int:
    """The frame stride that spreads a clip of `num_frames` over a median episode: ceil((median - 1) / (T - 1))."""
    if not lengths:
        raise ValueError("cannot derive `policy.frame_stride`: the dataset has no episodes")
    return max(1, math.ceil((statistics.median(lengths) - 1) / (num_frames - 1)))
