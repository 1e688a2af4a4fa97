"""The README's main job on the embedded default: Meta-World expert demos for two tasks and a contact sheet.

    python -m lerobot_videoglue.quickstart --out outputs/demo

writes `<out>/metaworld` (a LeRobotDataset v3) and `<out>/contact_sheet.png` (one row per episode, frames read
back from the dataset with LeRobot's loader).
"""

import argparse
import logging
import os
from pathlib import Path

import numpy as np

DEFAULT_TASKS = ("button-press-v3", "door-open-v3")
log = logging.getLogger("videoglue-quickstart")


def contact_sheet_from_dataset(root: Path, camera: str, frames_per_episode: int = 6) -> np.ndarray:
    """One row per episode of frames evenly spaced in time, read through LeRobotDataset; (H, W, 3) uint8."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from lerobot_videoglue.viz import image_grid

    ds = LeRobotDataset(f"local/{root.name}", root=root, video_backend="pyav")
    rows, labels = [], []
    for ep in ds.meta.episodes:
        start, stop = ep["dataset_from_index"], ep["dataset_to_index"]
        picks = np.linspace(start, stop - 1, frames_per_episode).round().astype(int)
        items = [ds[int(i)] for i in picks]
        rows.append([item[f"observation.images.{camera}"].numpy() for item in items])
        labels.append(f"{items[0]['task']} ({stop - start} frames)")
    return image_grid(rows, labels)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="videoglue-quickstart", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("outputs/demo"))
    parser.add_argument("--tasks", default=",".join(DEFAULT_TASKS))
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--camera", default="corner2")
    parser.add_argument("--image-size", type=int, default=128)
    args = parser.parse_args(argv)
    os.environ.setdefault("MUJOCO_GL", "egl")

    from dataset_tools.cli import setup_console_output
    from dataset_tools.metaworld_demos import generate_demos
    from dataset_tools.options import OutputOptions
    from lerobot_videoglue.envs.metaworld_tasks import parse_tasks
    from lerobot_videoglue.viz import save_image

    setup_console_output()
    root = args.out / "metaworld"
    out = OutputOptions(root, "local/metaworld", size=(args.image_size, args.image_size), overwrite=root.exists())
    report = generate_demos(parse_tasks(args.tasks, "--tasks"), args.episodes, out, cameras=[args.camera])
    log.info("demos: %d frames in %.1f s (%.1f frames/s), dropped seeds %s", report.frames, report.seconds,
             report.frames_per_s, report.dropped)
    sheet = save_image(args.out / "contact_sheet.png", contact_sheet_from_dataset(root, args.camera))
    log.info("dataset: %s | contact sheet: %s", root, sheet)


if __name__ == "__main__":
    main()
