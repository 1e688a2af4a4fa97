"""Tiny datasets for the AVDC policy tests: a textured square sliding across a 64x64 camera, one instruction per
episode, with or without actions (the dataset an actionless video converter writes has none)."""

from pathlib import Path

import numpy as np

CAMERA = "corner2"
SIZE = 64
FPS = 80
TASKS = ("Press a button", "Open a door with a revolving joint")


def clip_frames(length: int, seed: int, size: int = SIZE) -> np.ndarray:
    """(length, size, size, 3) uint8: a textured 16-pixel square moving 1 pixel per frame over a grey background."""
    rng = np.random.default_rng(seed)
    texture = rng.integers(0, 255, (16, 16, 3), dtype=np.uint8)
    frames = np.full((length, size, size, 3), 90, np.uint8)
    for t in range(length):
        x, y = 8 + t, 20 + seed * 4
        frames[t, y : y + 16, x : x + 16] = texture
    return frames


def write_dataset(root: Path, episodes: int = 2, length: int = 24, actions: bool = False) -> Path:
    """A LeRobotDataset v3 with `observation.images.corner2` (video), `task` and, with `actions`, a 4-D action."""
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    features = {f"observation.images.{CAMERA}": {"dtype": "video", "shape": (SIZE, SIZE, 3),
                                                 "names": ["height", "width", "channels"]}}
    if actions:
        features["action"] = {"dtype": "float32", "shape": (4,), "names": ["dx", "dy", "dz", "gripper"]}
    ds = LeRobotDataset.create(f"local/{root.name}", FPS, features, root=root, use_videos=True)
    for e in range(episodes):
        for t, image in enumerate(clip_frames(length, e)):
            frame = {f"observation.images.{CAMERA}": image, "task": TASKS[e % len(TASKS)]}
            if actions:
                frame["action"] = np.array([1.0, 0.0, 0.0, -1.0 + 0.1 * t], np.float32)
            ds.add_frame(frame)
        ds.save_episode()
    ds.finalize()
    return root
