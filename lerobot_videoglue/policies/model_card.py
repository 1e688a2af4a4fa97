"""What both policies' model cards say the same way: the training data and the command that evaluates the checkpoint
(each policy's own card module adds its method, parts and measured numbers)."""

from typing import Any

from lerobot_videoglue.envs.metaworld_tasks import DEFAULT_CAMERA


def data_text(dataset_meta: Any, repo_id: str | None = None) -> str:
    """One line on the training dataset: id, episodes, frames, rate and its first instructions."""
    if dataset_meta is None:
        return f"`{repo_id}` (not recorded further)." if repo_id else "Not recorded."
    tasks = [str(t) for t in dataset_meta.tasks.index] if dataset_meta.tasks is not None else []
    shown = ", ".join(f"\"{t}\"" for t in tasks[:10]) + (" ..." if len(tasks) > 10 else "")
    return (f"`{repo_id or dataset_meta.repo_id}`: {dataset_meta.total_episodes} episodes, "
            f"{dataset_meta.total_frames} frames at {dataset_meta.fps} fps, {len(tasks)} instructions ({shown}).")


def eval_command(config: Any) -> str:
    """`lerobot-eval` of this checkpoint on the plugin's Meta-World env, with the camera and the image size it read."""
    camera = config.camera if config.camera and not config.camera.startswith("observation.") else DEFAULT_CAMERA
    feature = (config.input_features or {}).get(config.image_key) if config.camera else None
    size = f" --env.image_size={feature.shape[-1]}" if feature is not None else ""
    return (f"lerobot-eval --policy.path={config.repo_id or '<this repo>'} --env.type=metaworld_rgbd "
            f"--env.camera={camera}{size} --eval.n_episodes=25 --eval.batch_size=5")
