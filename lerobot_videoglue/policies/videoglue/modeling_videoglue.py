"""VideoGlue (GHIL-Glue) in LeRobot: the policies of the three trainable parts and the composite that acts.

Training. Every policy's `forward` computes the loss of each part it trains on one batch (the camera at the
config's `observation_delta_indices`, `task`, `action` for the low level) and logs each part's loss on its own;
the total is their sum (the parts share no parameters). `update()` steps the EMA copies after every optimiser step.

Acting (`VideoGluePolicy.select_action`, batch (B, ...) of B envs). Each env row has its own step counter; a row
whose counter hits a multiple of `subgoal_interval` (every row right after `reset()`) gets a new subgoal: the
generator samples K candidates for all such rows in one batched call, the classifier scores every candidate
against the row's frame and instruction, and the argmax is kept. Mode 'susie' then predicts a chunk of actions
towards the subgoal at every step and executes the uniform average of the overlapping chunks; mode 'unipi' turns
the chosen video into actions by inverse dynamics between consecutive frames (the current frame first) and runs
them open loop. A batch that carries `observation.subgoal` (B, 3, H, W) in [0, 1] drives the low level with that
subgoal instead (oracle subgoals; in 'unipi' it is the next frame).
"""

import logging
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch
from huggingface_hub import ModelCard, ModelCardData
from lerobot.configs import PreTrainedConfig
from lerobot.policies.factory import get_policy_class
from lerobot.policies.pretrained import PreTrainedPolicy
from lerobot.utils.constants import ACTION, OBS_STATE
from torch import Tensor, nn

from lerobot_videoglue.keys import SUBGOAL_KEY
from lerobot_videoglue.policies.camera_view import check_view, training_view
from lerobot_videoglue.policies.checkpoint_path import checkpoint_path_problem
from lerobot_videoglue.policies.resize import resize
from lerobot_videoglue.policies.videoglue.acting import ChunkEnsembler, ChunkQueue, select_candidates
from lerobot_videoglue.policies.videoglue.configuration_videoglue import (
    PART_TYPES,
    PARTS,
    Part,
    VideoGlueBaseConfig,
    VideoGlueClassifierConfig,
    VideoGlueConfig,
    VideoGlueLowLevelConfig,
    VideoGlueSubgoalConfig,
)
from lerobot_videoglue.policies.videoglue.frames import FrameWindow
from lerobot_videoglue.policies.videoglue.model_card import videoglue_card_section
from lerobot_videoglue.policies.videoglue.parts import ClassifierPart, LowLevelPart, SubgoalPart, shared_text_encoder
from lerobot_videoglue.viz import ranked_candidates_grid, save_image

logger = logging.getLogger(__name__)

METRIC_WEIGHT = 0.05  # running-mean weight of the latest training step in config.training_metrics


@dataclass
class Decision:
    """One high-level decision for N env rows: the frames (N, 3, H, W), the K candidates (N, K, 3, T, h, w) in
    [0, 1], their classifier logits (N, K) (None without filtering) and the chosen indices (N,)."""

    rows: Tensor
    current: Tensor
    candidates: Tensor
    scores: Tensor | None
    chosen: Tensor
    seconds: float


class VideoGluePolicyMixin:
    """What the four VideoGlue policies share: setup, the training loss of the parts they train, optimiser
    groups, EMA updates, frozen parts and the model card. Parts live in attributes named like the part."""

    config: VideoGlueBaseConfig

    def _setup(self, dataset_meta: Any) -> None:
        c = self.config
        c.validate_features()
        if dataset_meta is not None:
            c.validate_dataset([str(task) for task in dataset_meta.tasks.index])
        if c.camera_view is None:
            c.camera_view = training_view(dataset_meta, c.camera, *c.input_features[c.image_key].shape[1:])
        self.text_encoder = shared_text_encoder(self.config.text_encoder)

    def parts(self) -> dict[Part, nn.Module]:
        return {part: getattr(self, part) for part in PARTS if hasattr(self, part)}

    def frozen(self) -> list[Part]:
        return [part for part in self.parts() if part not in self.config.trained_parts]

    def _freeze(self) -> None:
        for part in self.frozen():
            self.parts()[part].requires_grad_(False).eval()

    def train(self, mode: bool = True) -> nn.Module:
        """Frozen parts stay in eval mode (no dropout, no condition dropout) while the others train."""
        nn.Module.train(self, mode)
        for part in self.frozen():
            self.parts()[part].eval()
        return self

    def camera(self, batch: dict[str, Any]) -> Tensor:
        key = self.config.image_key
        if key not in batch:
            images = [k for k in batch if k.startswith("observation.") and not k.endswith("_is_pad")]
            raise KeyError(
                f"the policy reads the camera {key!r}, which this batch lacks (it has {images}). For another "
                f"camera name pass e.g. --rename_map='{{\"observation.image\": \"{key}\"}}' to lerobot-eval."
            )
        return batch[key]

    def acting_camera(self, batch: dict[str, Any]) -> Tensor:
        """The camera frames (B, 3, H, W) of an env batch, once its view is checked against the training view
        (`policies.camera_view`)."""
        check_view(self.config.camera_view, self.config.check_view, batch, self.config.camera)
        return self.camera(batch)

    @staticmethod
    def texts(batch: dict[str, Any], batch_size: int) -> list[str]:
        texts = batch.get("task")
        if texts is None:
            raise KeyError("the batch has no `task` (one instruction per row); LeRobot's datasets and envs provide it")
        texts = [texts] * batch_size if isinstance(texts, str) else list(texts)
        if len(texts) != batch_size:
            raise ValueError(f"{len(texts)} instructions for {batch_size} rows")
        return texts

    def forward(self, batch: dict[str, Any], reduction: str = "mean") -> tuple[Tensor, dict[str, float]]:
        """The summed loss of the trained parts and {<part>_loss, classifier_accuracy, ...} for logging."""
        if reduction != "mean":
            raise NotImplementedError("VideoGlue policies compute batch-level losses (no per-sample weighting)")
        c = self.config
        if not c.trained_parts:
            raise RuntimeError(f"every part is frozen (frozen_parts={list(self.frozen())}): nothing to train; "
                               "set --policy.frozen_parts='[]' or --policy.freeze_loaded_parts=false")
        key = c.image_key
        window = FrameWindow(self.camera(batch), batch.get(f"{key}_is_pad"), c.observation_delta_indices, key)
        losses, logs = [], {}
        texts = None
        if "subgoal" in c.trained_parts or "classifier" in c.trained_parts:
            texts = self.texts(batch, window.batch_size)
        if "subgoal" in c.trained_parts:
            loss, part_logs = self.subgoal.loss(window, texts)
            losses.append(loss)
            logs.update(part_logs)
        if "lowlevel" in c.trained_parts:
            actions = batch.get(ACTION)
            if actions is None:
                raise KeyError("the low level trains on `action`, which this batch lacks")
            loss, part_logs = self.lowlevel.loss(window, actions, batch.get(f"{ACTION}_is_pad"),
                                                 c.strided(c.lowlevel.goal_range), batch.get(OBS_STATE))
            losses.append(loss)
            logs.update(part_logs)
        if "classifier" in c.trained_parts:
            loss, part_logs = self.classifier.loss(window, texts, batch.get("episode_index"),
                                                   c.strided(c.classifier.goal_range))
            losses.append(loss)
            logs.update(part_logs)
        self._record(logs)
        return torch.stack(losses).sum(), logs

    def _record(self, logs: dict[str, float]) -> None:
        """Running means of the logged values and step counts, in `config.training_metrics` (saved)."""
        metrics = self.config.training_metrics
        for part in self.config.trained_parts:
            metrics[f"{part}_steps"] = metrics.get(f"{part}_steps", 0.0) + 1
        for name, value in logs.items():
            previous = metrics.get(name, value)
            metrics[name] = previous + METRIC_WEIGHT * (value - previous)

    def get_optim_params(self) -> list[dict[str, Any]]:
        """One AdamW group per trained part, with that part's lr and weight decay; EMA copies and frozen parts
        are left out."""
        c = self.config
        groups = [{"params": [p for p in self.parts()[part].training_parameters() if p.requires_grad],
                   "lr": c.part(part).lr, "weight_decay": c.part(part).weight_decay} for part in c.trained_parts]
        if not groups:
            raise RuntimeError("every part is frozen: nothing to optimise")
        return groups

    def update(self) -> None:
        """After every optimiser step: the EMA copies follow the trained weights."""
        for part in self.config.trained_parts:
            self.parts()[part].update_ema()

    def generate_model_card(self, dataset_repo_id: str, model_type: str, license: str | None,
                            tags: list[str] | None, cfg: Any = None, dataset_meta: Any = None) -> Any:
        tags = sorted({*(tags or []), "videoglue", "ghil-glue", "hierarchical-policy"})
        card = super().generate_model_card(dataset_repo_id, model_type, license, tags, cfg=cfg,
                                           dataset_meta=dataset_meta)
        card.text += videoglue_card_section(self, self.config, dataset_meta)
        return card

    def write_model_card(self, path: Path, dataset_meta: Any = None) -> Path:
        """Write a model card without the Hub's metadata validation (offline), for checkpoints not pushed by
        lerobot-train (videoglue-assemble)."""
        data = ModelCardData(license=self.config.license or "apache-2.0", library_name="lerobot",
                             pipeline_tag="robotics", model_name=self.config.type,
                             tags=["robotics", "lerobot", self.config.type, "videoglue"])
        body = f"# {self.config.type}\n" + videoglue_card_section(self, self.config, dataset_meta)
        ModelCard(f"---\n{data.to_yaml()}\n---\n{body}").save(path)
        return path


class PartOnlyMixin:
    """For the generator and the classifier alone: they keep no acting state and do not act."""

    config: VideoGlueBaseConfig

    def _not_acting(self) -> NotImplementedError:
        part = self.config.trained_parts[0]
        return NotImplementedError(
            f"a {self.config.type} checkpoint holds the {part} only and does not act; assemble a policy with "
            f"videoglue-assemble or --policy.type=videoglue --policy.{part}.path=<this checkpoint> (README, VideoGlue)"
        )

    def reset(self) -> None:
        """Nothing to reset."""

    def select_action(self, batch: dict[str, Tensor], **kwargs: Any) -> Tensor:
        raise self._not_acting()

    def predict_action_chunk(self, batch: dict[str, Tensor], **kwargs: Any) -> Tensor:
        raise self._not_acting()


class VideoGlueSubgoalPolicy(PartOnlyMixin, VideoGluePolicyMixin, PreTrainedPolicy):
    """The subgoal generator on its own (`--policy.type=videoglue_subgoal`). `sample_subgoals` draws candidates."""

    config_class = VideoGlueSubgoalConfig
    name = "videoglue_subgoal"

    def __init__(self, config: VideoGlueSubgoalConfig, dataset_stats: dict | None = None,
                 dataset_meta: Any = None, **kwargs: Any):
        super().__init__(config)
        self._setup(dataset_meta)
        self.subgoal = SubgoalPart(config.subgoal, config.mode, self.text_encoder)

    def sample_subgoals(self, current: Tensor, texts: list[str], num_samples: int) -> Tensor:
        """(B, K, 3, T, h, w) candidates in [0, 1] for frames (B, 3, H, W) in [0, 1] and B instructions."""
        return self.subgoal.sample(current, texts, num_samples)


class VideoGlueClassifierPolicy(PartOnlyMixin, VideoGluePolicyMixin, PreTrainedPolicy):
    """The progress classifier on its own (`--policy.type=videoglue_classifier`); `score` ranks subgoals."""

    config_class = VideoGlueClassifierConfig
    name = "videoglue_classifier"

    def __init__(self, config: VideoGlueClassifierConfig, dataset_stats: dict | None = None,
                 dataset_meta: Any = None, **kwargs: Any):
        super().__init__(config)
        self._setup(dataset_meta)
        self.classifier = ClassifierPart(config.classifier, config.mode, self.text_encoder)

    def score(self, obs: Tensor, goals: Tensor, texts: list[str]) -> Tensor:
        """(N,) progress logits of frames (N, 3, H, W) towards goals (N, 3, h, w), both in [0, 1]."""
        return self.classifier.score(obs, goals, texts)


class LowLevelActing:
    """Turns (frame, goal) into one action per env step with the low level: in 'susie' a chunk per step,
    uniformly ensembled (or executed open loop), in 'unipi' inverse dynamics towards the goal as the next frame."""

    def __init__(self, lowlevel: LowLevelPart):
        self.lowlevel = lowlevel
        self.ensembler = ChunkEnsembler()
        self.queue = ChunkQueue()

    def reset(self, rows: Tensor | None = None) -> None:
        self.ensembler.reset(rows)
        self.queue.reset(rows)

    def chunk(self, obs: Tensor, goals: Tensor, state: Tensor | None = None) -> Tensor:
        if self.lowlevel.mode == "susie":
            return self.lowlevel.act_chunk(obs, goals, state)
        return self.lowlevel.act_inverse(obs, goals).unsqueeze(1)

    def step(self, obs: Tensor, goals: Tensor, state: Tensor | None = None) -> Tensor:
        """(B, A) actions in env units for frames and goals (B, 3, H, W) in [0, 1] and, for a low level that
        reads it, the robot state (B, S)."""
        if self.lowlevel.mode == "unipi":
            return self.lowlevel.act_inverse(obs, goals)
        if self.lowlevel.config.temporal_ensembling:
            return self.ensembler.step(self.lowlevel.act_chunk(obs, goals, state))
        rows = self.queue.rows_needing_chunk(obs.shape[0], self.lowlevel.config.chunk_size,
                                             obs.device)
        new = None
        if rows.any():
            new = self.lowlevel.act_chunk(obs[rows], goals[rows], None if state is None else state[rows])
        return self.queue.step(new, rows)


class VideoGlueLowLevelPolicy(VideoGluePolicyMixin, PreTrainedPolicy):
    """The low level on its own (`--policy.type=videoglue_lowlevel`). It acts towards the goal image a caller puts
    in `batch["observation.subgoal"]` (B, 3, H, W) in [0, 1] (oracle-subgoal experiments)."""

    config_class = VideoGlueLowLevelConfig
    name = "videoglue_lowlevel"

    def __init__(self, config: VideoGlueLowLevelConfig, dataset_stats: dict | None = None,
                 dataset_meta: Any = None, **kwargs: Any):
        super().__init__(config)
        self._setup(dataset_meta)
        stats = dataset_stats or {}
        self.lowlevel = LowLevelPart(config.lowlevel, config.mode, stats.get(ACTION), stats.get(OBS_STATE))
        self.acting = LowLevelActing(self.lowlevel)

    def goals(self, batch: dict[str, Tensor]) -> Tensor:
        if SUBGOAL_KEY not in batch:
            raise KeyError(f"{self.name} acts towards a given goal image, batch[{SUBGOAL_KEY!r}] (B, 3, H, W) in "
                           "[0, 1]; to act from instructions, assemble --policy.type=videoglue")
        return batch[SUBGOAL_KEY]

    def reset(self, rows: Tensor | None = None) -> None:
        """Forget the ensembled chunks of every row, or of the rows where the (B,) bool mask is True."""
        self.acting.reset(rows)

    @torch.no_grad()
    def select_action(self, batch: dict[str, Tensor], **kwargs: Any) -> Tensor:
        return self.acting.step(self.acting_camera(batch), self.goals(batch), batch.get(OBS_STATE))

    @torch.no_grad()
    def predict_action_chunk(self, batch: dict[str, Tensor], **kwargs: Any) -> Tensor:
        return self.acting.chunk(self.acting_camera(batch), self.goals(batch), batch.get(OBS_STATE))


def load_part(part: Part, config: VideoGlueConfig) -> PreTrainedPolicy:
    """The `videoglue_<part>` policy at `config.<part>.path`, its config embedded into `config` (`embed_part`).

    Raises:
        ValueError: the path holds no checkpoint of that part type, or one of another mode or text encoder; the
            message names the path and what it holds.
    """
    path = config.part(part).path
    problem = checkpoint_path_problem(path)
    if problem is not None:
        raise ValueError(f"{part}.path={path!r}: {problem}")
    try:
        part_config = PreTrainedConfig.from_pretrained(path)
    except (OSError, ValueError) as exc:
        raise ValueError(f"{part}.path={path!r}: not a LeRobot checkpoint folder or Hub repo ({exc})") from exc
    config.embed_part(part, part_config)
    part_config.device = config.device
    return get_policy_class(PART_TYPES[part]).from_pretrained(path, config=part_config)


class VideoGluePolicy(VideoGluePolicyMixin, PreTrainedPolicy):
    """VideoGlue: subgoal generator + progress classifier + low level (`--policy.type=videoglue`)."""

    config_class = VideoGlueConfig
    name = "videoglue"

    def __init__(self, config: VideoGlueConfig, dataset_stats: dict | None = None, dataset_meta: Any = None,
                 **kwargs: Any):
        super().__init__(config)
        loaded = {part: load_part(part, config) for part in PARTS if config.part(part).path is not None}
        self._setup(dataset_meta)
        self.subgoal = SubgoalPart(config.subgoal, config.mode, self.text_encoder)
        stats = dataset_stats or {}
        self.lowlevel = LowLevelPart(config.lowlevel, config.mode, stats.get(ACTION), stats.get(OBS_STATE))
        self.classifier = ClassifierPart(config.classifier, config.mode, self.text_encoder)
        self._copy_weights(loaded)
        self._freeze()
        self.acting = LowLevelActing(self.lowlevel)
        self.last_decision: Decision | None = None
        self._decisions_saved = 0
        self.reset()

    def _copy_weights(self, loaded: dict[Part, PreTrainedPolicy]) -> None:
        """Copy the weights of the parts loaded from their `path`, then clear the paths (recorded in
        `part_sources`): from now on the parts live in this policy's checkpoint."""
        c = self.config
        for part, policy in loaded.items():
            self.parts()[part].load_state_dict(policy.parts()[part].state_dict())
            c.part_sources[part] = str(c.part(part).path)
            c.part(part).path = None
            state = "fine-tuned" if part in c.trained_parts else "frozen"
            logger.info(f"videoglue: the {part} comes from {c.part_sources[part]} ({state})")

    # ------------------------------------------------------------------ acting
    def reset(self, rows: Tensor | None = None) -> None:
        """Start new episodes: every row (LeRobot's call, once per batch of envs), or the rows where the (B,) bool
        mask `rows` is True. Their next step makes a new high-level decision."""
        if rows is None:
            self._steps: Tensor | None = None
            self._subgoals: Tensor | None = None
            self._plans: Tensor | None = None
        elif self._steps is not None:
            self._steps[rows.to(self._steps.device)] = 0
        self.acting.reset(rows)

    def _ensure_state(self, batch_size: int, device: torch.device) -> None:
        if self._steps is None or self._steps.shape[0] != batch_size:
            self.reset()
            self._steps = torch.zeros(batch_size, dtype=torch.long, device=device)

    def sample_and_score(self, current: Tensor, texts: list[str], k: int, score: bool = True,
                         generator: torch.Generator | None = None) -> tuple[Tensor, Tensor | None]:
        """K candidates per row of `current` (N, 3, H, W) in [0, 1] in one sampler call, (N, K, 3, T, h, w), and the
        classifier's logits (N, K) of their last frames in one call (None when `score` is False)."""
        candidates = self.subgoal.sample(current, texts, k, generator=generator)
        if not score:
            return candidates, None
        last = candidates[:, :, :, -1].flatten(0, 1)
        logits = self.classifier.score(current.repeat_interleave(k, dim=0), last, [t for t in texts for _ in range(k)])
        return candidates, logits.view(-1, k)

    def _decide(self, current: Tensor, texts: list[str], rows: Tensor) -> Tensor:
        """K candidates for the N rows in one sampler call, scored in one classifier call; returns the chosen
        (N, 3, T, h, w) in [0, 1]."""
        c = self.config
        start = time.perf_counter()
        k = c.candidates_per_decision
        candidates, scores = self.sample_and_score(current, texts, k, score=c.filter_subgoals and k > 1)
        chosen, index = select_candidates(candidates, scores)
        self.last_decision = Decision(rows, current, candidates, scores, index, time.perf_counter() - start)
        if c.save_decisions:
            self._save_decision(self.last_decision, texts)
        return chosen

    def _save_decision(self, decision: Decision, texts: list[str]) -> None:
        last = decision.candidates[:, :, :, -1]
        current = resize(decision.current, last.shape[-2:])
        scores = None if decision.scores is None else decision.scores.float().cpu().numpy()
        labels = [f"env {int(r)}: {t[:40]}" for r, t in zip(decision.rows.tolist(), texts, strict=True)]
        grid = ranked_candidates_grid(current.float().cpu().numpy(), last.float().cpu().numpy(), scores,
                                      decision.chosen.tolist(), labels)
        save_image(Path(self.config.save_decisions) / f"decision_{self._decisions_saved:06d}.png", grid)
        self._decisions_saved += 1

    def _update_plans(self, obs: Tensor, texts: list[str]) -> None:
        """New subgoals (susie) or plans (unipi) for the rows whose counter is at a multiple of the interval."""
        c = self.config
        due = self._steps % c.resolved_subgoal_interval == 0
        if not due.any():
            return
        rows = due.nonzero().squeeze(1)
        chosen = self._decide(obs[due], [texts[i] for i in rows.tolist()], rows)
        if c.mode == "susie":
            if self._subgoals is None:
                self._subgoals = torch.zeros(obs.shape[0], *chosen.shape[1:2], *chosen.shape[3:], device=obs.device)
            self._subgoals[due] = chosen[:, :, 0]
            return
        frames = torch.cat([resize(obs[due], chosen.shape[-2:]).unsqueeze(2), chosen], dim=2)
        n, _, t = frames.shape[:3]
        before = frames[:, :, :-1].transpose(1, 2).flatten(0, 1)
        after = frames[:, :, 1:].transpose(1, 2).flatten(0, 1)
        actions = self.lowlevel.act_inverse(before, after).view(n, t - 1, -1)
        if self._plans is None:
            self._plans = torch.zeros(obs.shape[0], *actions.shape[1:], device=obs.device)
        self._plans[due] = actions

    @torch.no_grad()
    def select_action(self, batch: dict[str, Tensor], **kwargs: Any) -> Tensor:
        """(B, A) actions in env units for a batch of B env observations (see the module docstring)."""
        obs = self.acting_camera(batch)
        self._ensure_state(obs.shape[0], obs.device)
        state = batch.get(OBS_STATE)
        if SUBGOAL_KEY in batch:
            action = self.acting.step(obs, batch[SUBGOAL_KEY], state)
        else:
            self._update_plans(obs, self.texts(batch, obs.shape[0]))
            if self.config.mode == "susie":
                action = self.acting.step(obs, self._subgoals, state)
            else:
                step = self._steps % self.config.resolved_subgoal_interval
                action = self._plans[torch.arange(obs.shape[0], device=obs.device), step]
        self._steps += 1
        return action

    @torch.no_grad()
    def predict_action_chunk(self, batch: dict[str, Tensor], **kwargs: Any) -> Tensor:
        """The low level's chunk towards the current subgoals (susie, (B, chunk, A)) or the plan's action for the
        current step (unipi, (B, 1, A)); makes the decisions that are due, without advancing the step counters."""
        obs = self.acting_camera(batch)
        self._ensure_state(obs.shape[0], obs.device)
        state = batch.get(OBS_STATE)
        if SUBGOAL_KEY in batch:
            return self.acting.chunk(obs, batch[SUBGOAL_KEY], state)
        self._update_plans(obs, self.texts(batch, obs.shape[0]))
        if self.config.mode == "susie":
            return self.acting.chunk(obs, self._subgoals, state)
        step = self._steps % self.config.resolved_subgoal_interval
        return self._plans[torch.arange(obs.shape[0], device=obs.device), step].unsqueeze(1)
