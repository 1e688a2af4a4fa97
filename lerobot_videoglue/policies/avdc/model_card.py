"""The AVDC section of a pushed checkpoint's model card: the method, the variant, the data, the configuration and
the training loss measured in the run (LeRobot's card template adds the generic parts)."""

from typing import Any

from torch import nn

from lerobot_videoglue.policies.model_card import data_text, eval_command

VARIANT_NAMES = {
    "video": "AVDC: imagined video, then optical flow between its frames",
    "flow": "AVDC (Flow): the flow fields are generated directly",
    "inverse_dynamics": "AVDC (ID): an inverse-dynamics head acts on the imagined video",
}
CARD_TEMPLATE = """
## AVDC

Actions from Video Dense Correspondences (Ko et al., ICLR 2024, arXiv:2310.08576), in LeRobot through the
`lerobot_policy_videoglue` plugin: a text-conditioned video diffusion model trained on actionless videos imagines
the task from the current frame; optical flow between the imagined frames, the current depth and the object mask
give the object's rigid motion, and a grasp/push controller follows its 3-D path, replanning when the arm stalls.

- Variant: {variant}.
- Data: {data}; {actions}.
- Video model: {frames} frames ({imagined} imagined) at {height}x{width}, frame stride {stride}, {params:.2f} M
  parameters, text encoder `{text}`, {steps} diffusion steps ({schedule} schedule, {objective}-prediction).
- Acting: {sampler}-{sampling_steps}, {videos}, flow `{flow}`, rigid fit `{fit}`, {replanning}.
{measured}
Evaluate:
```bash
{evaluate}
```
"""


def model_card_section(policy: nn.Module, dataset_repo_id: str, cfg: Any, dataset_meta: Any) -> str:
    """Markdown describing the method, the data, the configuration and the measured training loss."""
    c = policy.config
    data = data_text(dataset_meta, dataset_repo_id).rstrip(".")
    measured = []
    if cfg is not None:
        measured.append(f"- Training: {cfg.steps} steps, batch size {cfg.batch_size}.")
    if policy._recent_losses:
        recent = list(policy._recent_losses)
        measured.append(f"- Measured: final training loss {sum(recent) / len(recent):.4f} (mean of the last "
                        f"{len(recent)} steps).")
    return CARD_TEMPLATE.format(
        variant=VARIANT_NAMES[c.variant], data=data,
        actions="its actions train the ID head" if c.variant == "inverse_dynamics" else "trained without actions",
        frames=c.num_frames, imagined=c.num_frames - 1, height=c.image_size[0], width=c.image_size[1],
        stride=c.frame_stride, params=sum(p.numel() for p in policy.model.generator.parameters()) / 1e6,
        text=c.text_encoder, steps=c.diffusion.num_train_timesteps, schedule=c.diffusion.schedule,
        objective=c.diffusion.objective, sampler=c.sampler.upper(), sampling_steps=c.sampling_steps,
        flow=c.flow_backend, fit=c.fit_solver,
        videos=(f"{c.num_videos} videos per plan, the most consistent kept" if c.num_videos > 1
                else "one video per plan"),
        replanning=f"replanning up to {c.max_replans} times" if c.replan else "no replanning",
        measured="\n".join(measured) + ("\n" if measured else ""), evaluate=eval_command(c),
    )
