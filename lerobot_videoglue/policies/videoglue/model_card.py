"""The VideoGlue section of a pushed checkpoint's model card: the method, the parts and where they came from, the
training data, and the numbers measured while training (LeRobot's card template adds the generic parts)."""

from typing import Any

from torch import nn

from lerobot_videoglue.policies.model_card import data_text, eval_command

PAPER = "[GHIL-Glue / Video Glue](https://arxiv.org/abs/2410.20018) (Hatch et al., 2024)"
PART_ROLES = {
    "subgoal": "subgoal generator",
    "lowlevel": "low-level policy",
    "classifier": "progress classifier",
}


def method_text(config: Any) -> str:
    """What this checkpoint does, from its config."""
    lines = []
    if config.type == "videoglue":
        subgoal = (f"an image subgoal {config.subgoal.horizon} steps ahead" if config.mode == "susie"
                   else f"a {config.subgoal.video_frames}-frame video plan")
        ranking = (f"samples {config.num_candidates} candidates in one batched call, ranks them with the "
                   "progress classifier f(s, g, l) and follows the best" if config.filter_subgoals
                   else "follows one unranked sample (subgoal filtering off)")
        head = "diffusion policy" if config.lowlevel.action_head == "diffusion" else "regression policy (MSE)"
        low = (f"a goal-conditioned {head} (chunks of {config.lowlevel.chunk_size}, uniform temporal ensembling)"
               if config.mode == "susie"
               else "inverse dynamics between consecutive frames, open loop")
        lines.append(f"Hierarchical policy after {PAPER}, mode `{config.mode}`: every "
                     f"{config.resolved_subgoal_interval} steps it generates {subgoal} from the current image and "
                     f"the instruction, {ranking}; {low} turns the subgoal into actions.")
    else:
        lines.append(f"The {PART_ROLES[config.trained_parts[0]]} of a VideoGlue policy ({PAPER}), mode "
                     f"`{config.mode}`; plug it into `--policy.type=videoglue` with "
                     f"`--policy.{config.trained_parts[0]}.path=<this repo>`.")
    switches = []
    if "lowlevel" in config.held_parts:
        switches.append(f"de-synchronized augmentation for the low level: {config.lowlevel.desync_aug}")
    if "classifier" in config.held_parts:
        switches.append(f"for the classifier: {config.classifier.desync_aug}")
    if switches:
        lines.append("Augmentation (random resized crop + colour jitter): " + "; ".join(switches) + ".")
    lines.append(f"Text encoder: `{config.text_encoder}` (frozen, not part of the weights). Camera: "
                 f"`{config.camera}`.")
    return "\n\n".join(lines)


def parts_table(policy: nn.Module, config: Any) -> str:
    rows = ["| part | parameters | image size | trained in this run | source |", "|---|---|---|---|---|"]
    sources = getattr(config, "part_sources", {})
    for part, role in PART_ROLES.items():
        module = getattr(policy, part, None)
        if module is None:
            continue
        count = sum(p.numel() for p in module.training_parameters())
        size = "x".join(str(v) for v in module.image_size)
        trained = "yes" if part in config.trained_parts else "no (frozen)"
        rows.append(f"| {role} | {count / 1e6:.2f} M | {size} | {trained} | {sources.get(part, 'this run')} |")
    return "\n".join(rows)


def metrics_text(metrics: dict[str, float]) -> str:
    if not metrics:
        return "No training step was recorded."
    intro = ("Running means (weight 0.05 per step) of what the training steps logged; `<part>_steps` counts the "
             "steps each part trained (in the run that trained it).")
    rows = [intro, "", "| metric | value |", "|---|---|"]
    rows += [f"| {name} | {value:.0f} |" if name.endswith("_steps") else f"| {name} | {value:.4f} |"
             for name, value in sorted(metrics.items())]
    return "\n".join(rows)


def videoglue_card_section(policy: nn.Module, config: Any, dataset_meta: Any) -> str:
    """Markdown appended to LeRobot's model card."""
    return "\n".join([
        "", "## VideoGlue", "", "### Method", "", method_text(config), "",
        "### Parts", "", parts_table(policy, config), "",
        "### Training data", "", data_text(dataset_meta), "",
        "### Measured while training", "", metrics_text(config.training_metrics), "",
        "### Evaluate", "",
        "```bash",
        eval_command(config),
        "```", "",
    ])
