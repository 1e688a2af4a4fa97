"""Configs of the VideoGlue (GHIL-Glue) policy: the composite `videoglue` and its three trainable parts.

Types (each `lerobot-train --policy.type=<type>`):
    videoglue_subgoal     the language-conditioned subgoal generator: an image `subgoal.horizon` steps ahead
                          (mode 'susie', SuSIE) or a `subgoal.video_frames`-frame video (mode 'unipi', UniPi).
                          Needs a camera and `task`; no actions (trains on actionless video).
    videoglue_lowlevel    the goal-conditioned low level: SuSIE's diffusion policy over chunks of actions ('susie')
                          or inverse dynamics between consecutive frames ('unipi'). Needs a camera and actions.
    videoglue_classifier  the progress classifier f(s, g, l) that ranks candidate subgoals. Needs a camera and
                          language-labelled episodes.
    videoglue             all three: trains every part that is not loaded frozen from its `path`, acts by
                          generating `num_candidates` subgoals, keeping the classifier's best, and following it.

Each part has one nested config (`SubgoalConfig`, `LowLevelConfig`, `ClassifierConfig`: `--policy.subgoal.lr`,
`--policy.classifier.path`); a type holds the configs of its parts in fields named like them, so a part trained
alone is the composite's part of the same config, and a part loaded from a `path` brings its config into the
composite when the policy is built (`VideoGlueConfig.embed_part`). The flat names of earlier versions are in
`RENAMED_FIELDS`. Defaults are the papers' values; the `configs/policy/*_tiny.json` train configs hold CPU-sized ones.

Frames decoded for training: with the plugin's delta-timestamps hook (`policies.delta_timestamps`, installed by
`lerobot_videoglue.plugin`) only the camera the policy reads is decoded, at the union of its training parts' offsets:
offset 0, `subgoal.horizon` (or 0..`subgoal.video_frames` - 1), the low level's goal offsets 0..24 and the
classifier's positives 16..24, all 25 offsets 0..24 at the paper's `goal_offset_stride=1` (without the hook, LeRobot
decodes that list for every `observation.*` key). Goals and positives are drawn uniformly among the decoded offsets,
so `goal_offset_stride=4` (the tiny configs) trains on the goals {0, 4, ..., 24} and the positives {16, 20, 24} with 7
decoded frames instead of 25 (`benchmarks/bench_videoglue_loader.py` measures the loader at each stride).

Other deviations from the papers, all forced by running offline on our data: the subgoal generator is the project's
pixel-space video U-Net (AVDC's recipe: v-prediction, cosine, min-SNR 5) instead of SuSIE's latent InstructPix2Pix
or DynamiCrafter, with text guidance only (SuSIE's context-guidance weight needs a U-Net that can drop its image
condition); the text is MiniLM instead of MUSE; actions are min-max normalised to [-1, 1] inside the low level
(GHIL-Glue used raw CALVIN actions, already in [-1, 1]); UniPi's low level is a regression inverse-dynamics model.
"""

import dataclasses
import logging
from dataclasses import dataclass, field
from typing import Any, ClassVar, Literal, get_args

from lerobot.configs import FeatureType, NormalizationMode, PolicyFeature, PreTrainedConfig
from lerobot.optim import AdamWConfig, CosineDecayWithWarmupSchedulerConfig
from lerobot.utils.constants import ACTION, OBS_STATE
from lerobot.utils.feature_utils import dataset_to_policy_features

from lerobot_videoglue.augment import AugmentConfig
from lerobot_videoglue.models.action_heads import (
    GOAL_STATE_SOURCES,
    DiffusionActionHeadConfig,
    GoalStateSource,
    InverseDynamicsConfig,
    RegressionActionHeadConfig,
)
from lerobot_videoglue.models.diffusion import DiffusionConfig, Sampler, check_sampling
from lerobot_videoglue.models.progress_classifier import NegativeSamplingConfig, ProgressClassifierConfig
from lerobot_videoglue.models.text import TextEncoderName
from lerobot_videoglue.models.video_generator import CondRange
from lerobot_videoglue.models.video_unet import VideoUNetConfig
from lerobot_videoglue.policies.camera_choice import camera_name, choose_camera, image_key_of, rgb_cameras
from lerobot_videoglue.policies.normalization import identity_normalization

log = logging.getLogger(__name__)

Mode = Literal["susie", "unipi"]
MODES: tuple[Mode, ...] = get_args(Mode)
Part = Literal["subgoal", "lowlevel", "classifier"]
PARTS: tuple[Part, ...] = get_args(Part)
ActionNormalization = Literal["min_max", "none"]
ACTION_NORMALIZATIONS: tuple[ActionNormalization, ...] = get_args(ActionNormalization)
ActionHead = Literal["diffusion", "regression"]
ACTION_HEADS: tuple[ActionHead, ...] = get_args(ActionHead)
PART_TYPES: dict[Part, str] = {"subgoal": "videoglue_subgoal", "lowlevel": "videoglue_lowlevel",
                               "classifier": "videoglue_classifier"}


def paper_unet() -> VideoUNetConfig:
    """The subgoal U-Net at paper scale: AVDC's Meta-World U-Net (128 channels, 5 levels, 128x128 frames);
    `num_frames` and `cond_dim` are set from the mode and the text encoder."""
    return VideoUNetConfig.avdc_metaworld(num_frames=1)


def _check_size(name: str, size: tuple[int, int] | None) -> tuple[int, int] | None:
    if size is None:
        return None
    size = tuple(size)
    if len(size) != 2 or min(size) < 1:
        raise ValueError(f"{name} must be (height, width) in pixels, got {size}")
    return size


def strided(low_high: tuple[int, int], stride: int) -> list[int]:
    """Every `stride`-th offset of an inclusive (low, high) range."""
    low, high = low_high
    return list(range(low, high + 1, stride))


def _check_range(name: str, low_high: tuple[int, int], minimum: int) -> tuple[int, int]:
    low_high = tuple(low_high)
    if len(low_high) != 2 or low_high[0] < minimum or low_high[1] < low_high[0]:
        raise ValueError(f"{name} must be (low, high) frame offsets with {minimum} <= low <= high, got {low_high}")
    return low_high


@dataclass
class SubgoalConfig:
    """The subgoal generator (`VideoGenerator`: the project's video U-Net + Gaussian diffusion + frozen text);
    `--policy.subgoal.<field>`.

    horizon: frames between the current image and the generated subgoal in mode 'susie' (SuSIE: 20).
    video_frames: frames of a generated plan in mode 'unipi', the current one included (UniPi: 16), so the U-Net
        predicts `video_frames - 1` consecutive future frames.
    image_size: (H, W) the generator works at; None = the camera's size. H and W must be divisible by the U-Net's
        downsampling 2 ** (len(channel_mult) - 1).
    unet: the denoiser (`num_frames` and `cond_dim` follow from the mode and the text encoder).
    diffusion: schedule and objective (AVDC's: 100 steps, cosine, v-prediction, min-SNR 5).
    cond_range: the current frame enters the U-Net in [-1, 1] ('symmetric') or [0, 1] ('unit', AVDC).
    ema_decay: EMA of the U-Net's weights, used for sampling (SuSIE: 0.999).
    sampler, sampling_steps: DDIM with 50 steps (SuSIE, GHIL-Glue), or 'ddpm' with all the diffusion's steps.
    guidance_weight: classifier-free text guidance w in eps = (1 + w) eps(text) - w eps(no text); SuSIE's prompt
        weight 7.5 in the eps_u + s (eps_c - eps_u) convention is w = 6.5. None = no guidance (half the cost).
    lr, weight_decay: AdamW (SuSIE: 1e-4, 0.01).
    path: composite only: a `videoglue_subgoal` checkpoint (folder or Hub repo) to use instead of training one.
    """

    horizon: int = 20
    video_frames: int = 16
    image_size: tuple[int, int] | None = None
    unet: VideoUNetConfig = field(default_factory=paper_unet)
    diffusion: DiffusionConfig = field(default_factory=DiffusionConfig)
    cond_range: CondRange = "symmetric"
    ema_decay: float = 0.999
    sampler: Sampler = "ddim"
    sampling_steps: int = 50
    guidance_weight: float | None = 6.5
    lr: float = 1e-4
    weight_decay: float = 0.01
    path: str | None = None

    def check(self, mode: Mode) -> None:
        if self.horizon < 1:
            raise ValueError(f"subgoal.horizon must be >= 1 frame, got {self.horizon}")
        if self.video_frames < 2:
            raise ValueError(f"subgoal.video_frames must be >= 2 (the current frame and at least one more), "
                             f"got {self.video_frames}")
        self.image_size = _check_size("subgoal.image_size", self.image_size)
        self.unet.num_frames = 1 if mode == "susie" else self.video_frames - 1
        check_sampling(self.sampler, self.sampling_steps, self.diffusion.num_train_timesteps, "subgoal.")
        if not 0.0 <= self.ema_decay < 1.0:
            raise ValueError(f"subgoal.ema_decay must be in [0, 1), got {self.ema_decay}")

    def offsets(self, mode: Mode) -> list[int]:
        """The frame offsets its training reads: the current frame and the subgoal, or the whole plan."""
        return [0, self.horizon] if mode == "susie" else list(range(self.video_frames))


@dataclass
class LowLevelConfig:
    """The goal-conditioned low level; `--policy.lowlevel.<field>`.

    image_size: (H, W) the low level works at; None = the camera's size.
    action_head: mode 'susie''s head: 'diffusion' (SuSIE's diffusion policy, `diffusion_head`) or 'regression'
        (`regression_head`: the same encoder regressing the chunk by MSE; a deviation for small compute, see
        `RegressionActionHead`).
    diffusion_head: SuSIE's diffusion policy: ResNet-34 on obs || goal with coordinate channels, MLP-ResNet
        denoiser over a chunk of 4 actions, 20 DDPM steps, cosine, eps-prediction.
    regression_head: the regression head's encoder, MLP-ResNet and chunk, and `image_dropout` (the share of
        training rows whose image features its action MLP does not see, so that it acts from the state and the
        goal's displacement too; 0, as SuSIE has no such thing; needs `state_input`).
    inverse_dynamics: (s_t, s_{t+1}) -> a_t (mode 'unipi').
    goal_range: (low, high) frames ahead of the observation its goal is drawn from, uniformly, both ends included
        (SuSIE: 0..24). Goals past the episode's end are its last frame (hindsight).
    desync_aug: independent augmentation draws for the observation and the goal (GHIL-Glue: true); false = one
        draw shared by both (SuSIE).
    augment: crop and colour jitter (SuSIE / GHIL-Glue appendix B).
    ema_decay: EMA of the head's weights, used for acting (SuSIE: target update rate 0.002).
    temporal_ensembling: act with the uniform average of the overlapping chunks predicted at every step (SuSIE);
        false = execute each chunk open loop.
    action_dim: action width, filled from the dataset (or the env at eval).
    state_input: mode 'susie''s head also reads the robot state `observation.state` (Meta-World: hand xyz and
        gripper), min-max normalised like the actions with the training data's statistics, beside the image
        features. SuSIE's low level reads images only (false); true is a deviation, measured in
        `benchmarks/lowlevel_fit.py`.
    state_dim: the state's width, filled from the dataset when `state_input` is on.
    goal_state_weight: > 0: the regression head also predicts, from the images, the goal frame's state minus the
        current one (normalised) and reads its prediction, trained by MSE with this weight against the dataset's
        `observation.state` at the goal's offset (so training decodes the state at every goal offset); needs
        `state_input` and the regression head. 0 (SuSIE): off. A deviation that makes the low level read its goal,
        measured in `benchmarks/oracle_subgoals.py`.
    goal_state_other_goals: with `goal_state_weight`, the readout also learns from each observation paired with
        another row's goal frame (another moment, episode or task; the state displacement is still exact), so that
        it reads where a goal puts the hand off the demos' paths too; one more encoder pass per step. False: only
        the demos' own (observation, goal) pairs.
    goal_state_from: with `goal_state_weight`, what predicts the goal's state: 'pair' (a readout of the stacked
        observation and goal's features predicts the displacement) or 'goal_image' (a second ResNet of the goal
        image alone reads the goal frame's own state; the displacement is that minus the current state, so it does
        not depend on the observation; every goal is then already "another" goal, and `goal_state_other_goals` is
        refused). A deviation, measured in `benchmarks/oracle_subgoals.py`.
    action_normalization: 'min_max' maps each action dimension to [-1, 1] with the training data's min and max,
        kept inside the model (so a part keeps its statistics wherever it is plugged in); 'none' uses raw actions.
    lr, weight_decay: AdamW (SuSIE: Adam, 3e-4).
    path: composite only: a `videoglue_lowlevel` checkpoint (folder or Hub repo) to use instead of training one.
    """

    image_size: tuple[int, int] | None = None
    action_head: ActionHead = "diffusion"
    diffusion_head: DiffusionActionHeadConfig = field(default_factory=DiffusionActionHeadConfig)
    regression_head: RegressionActionHeadConfig = field(default_factory=RegressionActionHeadConfig)
    inverse_dynamics: InverseDynamicsConfig = field(default_factory=InverseDynamicsConfig)
    goal_range: tuple[int, int] = (0, 24)
    desync_aug: bool = True
    augment: AugmentConfig = field(default_factory=AugmentConfig)
    ema_decay: float = 0.998
    temporal_ensembling: bool = True
    action_dim: int | None = None
    state_input: bool = False
    state_dim: int | None = None
    goal_state_weight: float = 0.0
    goal_state_other_goals: bool = False
    goal_state_from: GoalStateSource = "pair"
    action_normalization: ActionNormalization = "min_max"
    lr: float = 3e-4
    weight_decay: float = 0.0
    path: str | None = None

    def check(self, mode: Mode) -> None:
        self.image_size = _check_size("lowlevel.image_size", self.image_size)
        self.goal_range = _check_range("lowlevel.goal_range", self.goal_range, 0)
        if self.action_head not in ACTION_HEADS:
            raise ValueError(f"lowlevel.action_head must be one of {ACTION_HEADS}, got {self.action_head!r}")
        if self.action_normalization not in ACTION_NORMALIZATIONS:
            raise ValueError(f"lowlevel.action_normalization must be one of {ACTION_NORMALIZATIONS}, "
                             f"got {self.action_normalization!r}")
        if not 0.0 <= self.ema_decay < 1.0:
            raise ValueError(f"lowlevel.ema_decay must be in [0, 1), got {self.ema_decay}")
        if self.state_input and mode != "susie":
            raise ValueError("lowlevel.state_input feeds the state to mode 'susie''s action head; mode 'unipi''s "
                             "inverse dynamics reads two frames only (set --policy.lowlevel.state_input=false)")
        if self.goal_state_weight < 0:
            raise ValueError(f"lowlevel.goal_state_weight must be >= 0, got {self.goal_state_weight}")
        if self.goal_state_weight and not (self.state_input and self.action_head == "regression"):
            raise ValueError("lowlevel.goal_state_weight > 0 trains the regression head to predict the goal's state: "
                             "set --policy.lowlevel.state_input=true and --policy.lowlevel.action_head=regression "
                             "(or lowlevel.goal_state_weight=0)")
        if self.goal_state_other_goals and not self.goal_state_weight:
            raise ValueError("lowlevel.goal_state_other_goals trains the goal-state readout: set "
                             "--policy.lowlevel.goal_state_weight > 0")
        if self.regression_head.image_dropout and not (self.state_input and self.action_head == "regression"):
            raise ValueError("lowlevel.regression_head.image_dropout hides the image features from the regression "
                             "head's action MLP, which then acts from the state: set "
                             "--policy.lowlevel.state_input=true and --policy.lowlevel.action_head=regression "
                             "(or image_dropout=0)")
        if self.goal_state_from not in GOAL_STATE_SOURCES:
            raise ValueError(f"lowlevel.goal_state_from must be one of {GOAL_STATE_SOURCES}, "
                             f"got {self.goal_state_from!r}")
        if self.goal_state_from == "goal_image" and not self.goal_state_weight:
            raise ValueError("lowlevel.goal_state_from='goal_image' chooses what predicts the goal's state: set "
                             "--policy.lowlevel.goal_state_weight > 0")
        if self.goal_state_from == "goal_image" and self.goal_state_other_goals:
            raise ValueError("lowlevel.goal_state_from='goal_image' reads the goal image alone, so every goal is "
                             "already another observation's: set --policy.lowlevel.goal_state_other_goals=false")

    def offsets(self, mode: Mode, stride: int) -> list[int]:
        """Frame offsets its training reads: the observation and its goals (susie) or the next frame (unipi)."""
        return sorted({0, *strided(self.goal_range, stride)}) if mode == "susie" else [0, 1]

    @property
    def chunk_size(self) -> int:
        """Actions per chunk of mode 'susie''s head (`action_head`)."""
        head = self.diffusion_head if self.action_head == "diffusion" else self.regression_head
        return head.chunk_size

    def action_offsets(self, mode: Mode) -> list[int]:
        return list(range(self.chunk_size)) if mode == "susie" else [0]


@dataclass
class ClassifierConfig:
    """The progress classifier f(s, g, l); `--policy.classifier.<field>`.

    image_size: (H, W) it works at; None = the camera's size.
    model: two FiLM ResNet-34 encoders, MLP 256-256 with LayerNorm and dropout 0.1 (GHIL-Glue).
    goal_range: positives (s_t, s_{t+k}, l) with k uniform in this range, both ends included (16..24).
    negatives: 50% positives; negatives 40% wrong instruction, 40% reversed, 20% wrong goal.
    desync_aug: independent augmentation draws for s and g (GHIL-Glue: true).
    augment: crop and colour jitter (GHIL-Glue appendix B).
    lr, weight_decay: AdamW (GHIL-Glue: Adam, 3e-4).
    path: composite only: a `videoglue_classifier` checkpoint (folder or Hub repo) to use instead of training one.
    """

    image_size: tuple[int, int] | None = None
    model: ProgressClassifierConfig = field(default_factory=ProgressClassifierConfig)
    goal_range: tuple[int, int] = (16, 24)
    negatives: NegativeSamplingConfig = field(default_factory=NegativeSamplingConfig)
    desync_aug: bool = True
    augment: AugmentConfig = field(default_factory=AugmentConfig)
    lr: float = 3e-4
    weight_decay: float = 0.0
    path: str | None = None

    def check(self, mode: Mode) -> None:
        self.image_size = _check_size("classifier.image_size", self.image_size)
        self.goal_range = _check_range("classifier.goal_range", self.goal_range, 1)

    def offsets(self, mode: Mode, stride: int) -> list[int]:
        """Frame offsets its training reads: the observation and the positives' goals."""
        return [0, *strided(self.goal_range, stride)]


PartConfig = SubgoalConfig | LowLevelConfig | ClassifierConfig
PART_CONFIGS: dict[Part, type] = {"subgoal": SubgoalConfig, "lowlevel": LowLevelConfig, "classifier": ClassifierConfig}


@dataclass
class VideoGlueBaseConfig(PreTrainedConfig):
    """Fields every VideoGlue type shares (not a registered type itself). Each type holds the configs of its parts
    in fields named like the part (`subgoal`, `lowlevel`, `classifier`; `held_parts` lists them).

    mode: 'susie' (image subgoals, diffusion low level) or 'unipi' (video plans, inverse dynamics).
    camera: the RGB camera the policy reads, by name as in AVDC and `--env.camera` (`corner2` reads
        `observation.images.corner2`), or a dataset's unnamed camera by its full key (LeRobot's `observation.image`);
        None = the first RGB camera of the dataset (depth and masks are never read). Every other input feature is
        dropped from `input_features`.
    text_encoder: frozen sentence encoder for the instructions: 'minilm' (default, ships in a PyPI wheel, works
        offline), 'clip' (needs the Hub), 'hashed' (weight-free, for tests). Embeddings are cached per string and
        not saved with the weights.
    goal_offset_stride: the low level's goals and the classifier's positives are drawn from every
        `goal_offset_stride`-th offset of their ranges (1 = every offset, the paper); larger strides decode fewer
        frames per sample (see the module docstring).
    warmup_steps, decay_steps: learning-rate schedule, linear warm-up then cosine decay to 0 (GHIL-Glue: 2000
        warm-up steps; LeRobot scales both down when `--steps` is shorter than `decay_steps`).
    grad_clip_norm: clipping of the global gradient norm over all trained parameters (LeRobot clips once per step).
    camera_view: the training camera's view (its projection, normalised: `policies.camera_view`), recorded from
        the dataset at training when the dataset has a fixed camera matrix (None = unknown, not checked).
    check_view: when acting, refuse an env whose camera matrix is not `camera_view` or is missing.
    training_metrics: filled while training: a running mean (weight 0.05 per step) of every value a step logged
        (`subgoal_loss`, `lowlevel_loss`, `classifier_loss`, `classifier_accuracy`, ...) and `<part>_steps`; saved
        with the checkpoint, carried along when a part is plugged into a composite, shown in the model card.
    """

    held_parts: ClassVar[tuple[Part, ...]] = ()

    mode: Mode = "susie"
    camera: str | None = None
    text_encoder: TextEncoderName = "minilm"
    goal_offset_stride: int = 1
    warmup_steps: int = 2000
    decay_steps: int = 1_000_000
    grad_clip_norm: float = 10.0
    camera_view: list[list[float]] | None = None
    check_view: bool = True
    training_metrics: dict[str, float] = field(default_factory=dict)

    normalization_mapping: dict[str, NormalizationMode] = field(default_factory=identity_normalization)

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.mode not in MODES:
            raise ValueError(f"mode must be one of {MODES}, got {self.mode!r}")
        if self.goal_offset_stride < 1:
            raise ValueError(f"goal_offset_stride must be >= 1, got {self.goal_offset_stride}")
        for part in self.held_parts:
            self.part(part).check(self.mode)

    def part(self, part: Part) -> PartConfig:
        """The config of one of `held_parts`."""
        return getattr(self, part)

    # ------------------------------------------------------------------ offsets each part decodes
    def part_offsets(self, part: Part) -> list[int]:
        config = self.part(part)
        if part == "subgoal":
            return config.offsets(self.mode)
        return config.offsets(self.mode, self.goal_offset_stride)

    def strided(self, low_high: tuple[int, int]) -> list[int]:
        """Every `goal_offset_stride`-th offset of an inclusive (low, high) range."""
        return strided(low_high, self.goal_offset_stride)

    # ------------------------------------------------------------------ what trains
    @property
    def trained_parts(self) -> tuple[Part, ...]:
        """The parts this config trains (a part type trains its own part)."""
        return self.held_parts

    @property
    def observation_delta_indices(self) -> list[int]:
        return sorted({offset for part in self.trained_parts for offset in self.part_offsets(part)})

    @property
    def action_delta_indices(self) -> list[int] | None:
        return self.lowlevel.action_offsets(self.mode) if "lowlevel" in self.trained_parts else None

    @property
    def state_delta_indices(self) -> list[int] | None:
        """The state's offsets when the trained low level learns the goal's state (`lowlevel.goal_state_weight`):
        the camera's; None: the current state only."""
        if "lowlevel" in self.trained_parts and self.lowlevel.goal_state_weight > 0:
            return self.observation_delta_indices
        return None

    @property
    def reward_delta_indices(self) -> None:
        return None

    @property
    def base_lr(self) -> float:
        """The lr of the first trained part (LeRobot logs the first parameter group's lr)."""
        return self.part(self.trained_parts[0]).lr if self.trained_parts else 0.0

    def get_optimizer_preset(self) -> AdamWConfig:
        """AdamW; each part's parameter group carries its own lr and weight decay (`get_optim_params`)."""
        return AdamWConfig(lr=self.base_lr, weight_decay=0.0, grad_clip_norm=self.grad_clip_norm)

    def get_scheduler_preset(self) -> CosineDecayWithWarmupSchedulerConfig:
        """Linear warm-up, then cosine decay to 0; the schedule multiplies every group's own lr."""
        return CosineDecayWithWarmupSchedulerConfig(num_warmup_steps=self.warmup_steps,
                                                    num_decay_steps=self.decay_steps, peak_lr=1.0, decay_lr=0.0)

    # ------------------------------------------------------------------ features
    @property
    def image_key(self) -> str:
        """The batch key of `camera`: `observation.images.<camera>`, or `camera` itself when it is a full key."""
        if self.camera is None:
            raise ValueError(f"{self.type}: no camera chosen yet (validate_features picks the dataset's first)")
        return image_key_of(self.camera)

    def validate_features(self) -> None:
        """Pick the camera (every other input is dropped but the state, when the low level reads it), resolve
        image sizes, the action and state widths, and reject inputs the trained parts cannot use, naming what is
        missing and what to change."""
        features = dict(self.input_features or {})
        self._select_camera()
        camera_size = tuple(self.input_features[self.image_key].shape[1:])
        for part in self.held_parts:
            if self.part(part).image_size is None:
                self.part(part).image_size = camera_size
        if "subgoal" in self.held_parts:
            factor = self.subgoal.unet.downsample_factor
            h, w = self.subgoal.image_size
            if h % factor or w % factor:
                raise ValueError(
                    f"the subgoal generator works at {h}x{w} ({self.image_key} is "
                    f"{camera_size[0]}x{camera_size[1]}), which its U-Net cannot downsample "
                    f"{len(self.subgoal.unet.channel_mult) - 1} times: H and W must be divisible by "
                    f"2 ** (len(subgoal.unet.channel_mult) - 1) = {factor}. Set --policy.subgoal.image_size to a "
                    f"multiple of {factor} (e.g. [{h - h % factor or factor},{w - w % factor or factor}]) or "
                    "use fewer U-Net levels."
                )
        if "lowlevel" in self.held_parts:
            self._resolve_action()
            self._resolve_state(features)

    def delta_timestamps(self, ds_meta: Any) -> dict[str, list[float]]:
        """Per-key delta timestamps for LeRobot's dataset (`policies.delta_timestamps`): the trained parts' frame
        offsets for the one camera the policy reads (chosen here when `camera` is unset, as
        `validate_features` would), the low level's action chunk, the state at `state_delta_indices` when set;
        every other key (other cameras, depth, masks, the state otherwise) at the current frame only."""
        if self.camera is None:
            cameras = rgb_cameras(dataset_to_policy_features(ds_meta.features))
            self.camera = camera_name(cameras[0]) if cameras else None
        out = {}
        if self.camera is not None:
            out[self.image_key] = [offset / ds_meta.fps for offset in self.observation_delta_indices]
        if self.action_delta_indices is not None and ACTION in ds_meta.features:
            out[ACTION] = [offset / ds_meta.fps for offset in self.action_delta_indices]
        if self.state_delta_indices is not None and OBS_STATE in ds_meta.features:
            out[OBS_STATE] = [offset / ds_meta.fps for offset in self.state_delta_indices]
        return out

    def _select_camera(self) -> None:
        features = self.input_features or {}
        key = choose_camera(self.type, self.camera, features)
        self.camera = camera_name(key)
        self.input_features = {key: features[key]}

    def _resolve_action(self) -> None:
        action = (self.output_features or {}).get(ACTION)
        lowlevel = self.lowlevel
        if action is None:
            if "lowlevel" in self.trained_parts:
                raise ValueError(
                    f"{self.type} trains a low-level policy, which needs the dataset's `action`; this dataset "
                    "has none (actionless video). Train the subgoal generator (--policy.type=videoglue_subgoal) "
                    "or the classifier on it, or plug in a low level trained on action data with "
                    "--policy.lowlevel.path."
                )
            if lowlevel.action_dim is not None:  # declare what the trained low level outputs
                self.output_features = {ACTION: PolicyFeature(FeatureType.ACTION, (lowlevel.action_dim,))}
            return
        lowlevel.action_dim = vector_width(ACTION, action, lowlevel.action_dim)

    def _resolve_state(self, features: dict[str, PolicyFeature]) -> None:
        """With `lowlevel.state_input`, keep `observation.state` among the inputs and fill `lowlevel.state_dim`."""
        lowlevel = self.lowlevel
        if not lowlevel.state_input:
            return
        state = features.get(OBS_STATE)
        if state is None:
            if "lowlevel" in self.trained_parts or lowlevel.state_dim is None:
                raise ValueError(f"lowlevel.state_input reads {OBS_STATE}, which the dataset or env lacks "
                                 f"(inputs: {sorted(features)}); set --policy.lowlevel.state_input=false")
            state = PolicyFeature(FeatureType.STATE, (lowlevel.state_dim,))
        lowlevel.state_dim = vector_width(OBS_STATE, state, lowlevel.state_dim)
        self.input_features[OBS_STATE] = state

    def validate_dataset(self, tasks: list[str]) -> None:
        """Reject a training dataset whose episodes carry no instruction when a trained part reads `task`."""
        readers = [p for p in self.trained_parts if p in ("subgoal", "classifier")]
        if readers and not any(task.strip() for task in tasks):
            raise ValueError(
                f"{self.type} trains the {' and '.join(readers)}, which read the instruction `task`, but every "
                "episode of the dataset has an empty task. Use language-labelled episodes (converters: --captions "
                "for videos, instructions for episodes)."
            )


def vector_width(key: str, feature: PolicyFeature, known: int | None) -> int:
    """The width of the vector feature `key`, which must equal the width the low level already has (None: not
    yet known)."""
    if len(feature.shape) != 1:
        raise ValueError(f"{key} must be a vector, got shape {feature.shape}")
    if known is not None and known != feature.shape[0]:
        raise ValueError(f"the low level was built for a {known}-D {key} but the dataset or env has "
                         f"{feature.shape[0]}-D")
    return feature.shape[0]


class PartTypeMixin:
    """A part type trains its own part (its one `held_parts`) and never loads one from `path` (only the composite
    does)."""

    def __post_init__(self) -> None:
        super().__post_init__()
        (part,) = self.held_parts
        if self.part(part).path is not None:
            raise ValueError(f"{part}.path plugs a trained {part} into --policy.type=videoglue; "
                             f"{self.type} trains its {part} itself (remove --policy.{part}.path)")


@PreTrainedConfig.register_subclass("videoglue_subgoal")
@dataclass
class VideoGlueSubgoalConfig(PartTypeMixin, VideoGlueBaseConfig):
    """The subgoal generator alone (see `SubgoalConfig`); trains on (actionless) language-labelled video."""

    held_parts: ClassVar[tuple[Part, ...]] = ("subgoal",)
    subgoal: SubgoalConfig = field(default_factory=SubgoalConfig)


@PreTrainedConfig.register_subclass("videoglue_lowlevel")
@dataclass
class VideoGlueLowLevelConfig(PartTypeMixin, VideoGlueBaseConfig):
    """The low level alone (see `LowLevelConfig`); trains on episodes with actions (instructions unused). As a
    policy it acts towards a given goal image, `batch["observation.subgoal"]` (B, 3, H, W) in [0, 1]."""

    held_parts: ClassVar[tuple[Part, ...]] = ("lowlevel",)
    lowlevel: LowLevelConfig = field(default_factory=LowLevelConfig)


@PreTrainedConfig.register_subclass("videoglue_classifier")
@dataclass
class VideoGlueClassifierConfig(PartTypeMixin, VideoGlueBaseConfig):
    """The progress classifier alone (see `ClassifierConfig`); trains on language-labelled episodes."""

    held_parts: ClassVar[tuple[Part, ...]] = ("classifier",)
    classifier: ClassifierConfig = field(default_factory=ClassifierConfig)


@PreTrainedConfig.register_subclass("videoglue")
@dataclass
class VideoGlueConfig(VideoGlueBaseConfig):
    """VideoGlue: filtered subgoals for a goal-conditioned low level (GHIL-Glue, Hatch et al. 2024).

    Acting: every `subgoal_interval` steps per env (and at reset) the generator samples `num_candidates` subgoals
    for every env that needs one in one batched call, the classifier scores them, the argmax goes to the low
    level; mode 'susie' then predicts a chunk at every step and averages the overlapping chunks, mode 'unipi'
    turns the chosen video into actions by inverse dynamics between consecutive frames and runs them open loop.

    subgoal, lowlevel, classifier: the parts' configs. A part's `path` names a part trained elsewhere (local folder
        or Hub repo of a `videoglue_<part>` checkpoint): the policy replaces that part's config by the
        checkpoint's and copies its weights in, then clears the path (recorded in `part_sources`), so the
        composite's checkpoint holds it.
    freeze_loaded_parts: parts loaded from a path are not trained (true) or fine-tuned (false).
    frozen_parts: parts that are not trained; their losses are not computed.
    num_candidates: K subgoals sampled per decision (GHIL-Glue: 8).
    filter_subgoals: rank the K candidates with the classifier (true); false = follow one unranked sample (the
        "-{subgoal filtering}" ablation; only one candidate is generated).
    subgoal_interval: env steps between high-level decisions; None = `subgoal.horizon` in 'susie' (20) and
        `subgoal.video_frames - 1` (the plan's length) in 'unipi'.
    save_decisions: a folder; every decision writes a PNG of the current frame and the K candidates ranked by
        score, the chosen one framed (None = off).
    part_sources: where each embedded part came from (filled in; shown in the model card).
    """

    held_parts: ClassVar[tuple[Part, ...]] = PARTS
    subgoal: SubgoalConfig = field(default_factory=SubgoalConfig)
    lowlevel: LowLevelConfig = field(default_factory=LowLevelConfig)
    classifier: ClassifierConfig = field(default_factory=ClassifierConfig)
    freeze_loaded_parts: bool = True
    frozen_parts: list[str] = field(default_factory=list)
    num_candidates: int = 8
    filter_subgoals: bool = True
    subgoal_interval: int | None = None
    save_decisions: str | None = None
    part_sources: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        for part in self.frozen_parts:
            if part not in PARTS:
                raise ValueError(f"frozen_parts holds {part!r}; parts are {PARTS}")
        if self.num_candidates < 1:
            raise ValueError(f"num_candidates must be >= 1, got {self.num_candidates}")
        if self.subgoal_interval is not None and self.subgoal_interval < 1:
            raise ValueError(f"subgoal_interval must be >= 1 step, got {self.subgoal_interval}")
        super().__post_init__()
        if self.mode == "unipi" and self.resolved_subgoal_interval > self.subgoal.video_frames - 1:
            raise ValueError(f"subgoal_interval={self.subgoal_interval} is longer than the plan "
                             f"(subgoal.video_frames - 1 = {self.subgoal.video_frames - 1} steps)")

    def embed_part(self, part: Part, loaded: VideoGlueBaseConfig) -> None:
        """Take `part`'s config (and its training metrics) from `loaded`, the config of the `videoglue_<part>`
        checkpoint at `<part>.path`, which stays set until the policy has copied the weights.

        Raises:
            ValueError: `loaded` is another type, or was trained with another mode or text encoder.
        """
        path, expected = self.part(part).path, PART_TYPES[part]
        if loaded.type != expected:
            raise ValueError(f"{part}.path={path!r} holds a {loaded.type!r} checkpoint; expected {expected!r}")
        for name in ("mode", "text_encoder"):
            if getattr(loaded, name) != getattr(self, name):
                raise ValueError(
                    f"the {part} at {path!r} was trained with {name}={getattr(loaded, name)!r} but this policy uses "
                    f"{name}={getattr(self, name)!r}; set --policy.{name}={getattr(loaded, name)}"
                )
        setattr(self, part, dataclasses.replace(loaded.part(part), path=path))
        if self.camera_view is None and self.camera in (None, loaded.camera):
            self.camera_view = loaded.camera_view
        self.training_metrics.update({k: v for k, v in loaded.training_metrics.items() if k.startswith(f"{part}_")})

    @property
    def trained_parts(self) -> tuple[Part, ...]:
        """Every part not in `frozen_parts` and not loaded (still or already) from a path to stay frozen."""
        loaded = {p for p in PARTS if self.part(p).path is not None or p in self.part_sources}
        return tuple(p for p in PARTS if p not in self.frozen_parts
                     and not (self.freeze_loaded_parts and p in loaded))

    @property
    def resolved_subgoal_interval(self) -> int:
        if self.subgoal_interval is not None:
            return self.subgoal_interval
        return self.subgoal.horizon if self.mode == "susie" else self.subgoal.video_frames - 1

    @property
    def candidates_per_decision(self) -> int:
        """Subgoals generated per decision: K with filtering, 1 without (a random pick of K is one sample)."""
        return self.num_candidates if self.filter_subgoals else 1


# Field names of the VideoGlue configs before the parts became nested configs (and the camera was named as in
# AVDC), and their new spelling.
_OLD_SPECIAL: dict[tuple[Part, str], str] = {
    ("subgoal", "video_frames"): "video_frames", ("lowlevel", "desync_aug"): "desync_policy_aug",
    ("classifier", "desync_aug"): "desync_classifier_aug", ("lowlevel", "temporal_ensembling"): "temporal_ensembling",
    ("lowlevel", "action_dim"): "action_dim", ("lowlevel", "action_normalization"): "action_normalization",
}
_NESTED_ONLY: set[tuple[Part, str]] = {  # added after the flat spellings were gone
    ("lowlevel", "action_head"), ("lowlevel", "regression_head"), ("lowlevel", "state_input"),
    ("lowlevel", "state_dim"), ("lowlevel", "goal_state_weight"),
    ("lowlevel", "goal_state_other_goals"), ("lowlevel", "goal_state_from")}
RENAMED_FIELDS: dict[str, str] = {
    _OLD_SPECIAL.get((part, f.name), f"{part}_{f.name}"): f"{part}.{f.name}"
    for part, cls in PART_CONFIGS.items() for f in dataclasses.fields(cls) if (part, f.name) not in _NESTED_ONLY
} | {"camera_key": "camera"}  # AVDC's word for the same field
