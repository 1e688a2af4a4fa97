"""A small LeRobotDataset of demos for the in-memory benchmarks (`lowlevel_fit`, `generator_quality`): 4 episodes
whose frame t of episode e has every pixel 10 e + t, whose action is (e, t, -t, 1) and state (t, e)."""

from pathlib import Path

import numpy as np

FPS, SIZE = 10, 16
CAMERA = "observation.images.front"
LENGTHS = (8, 5, 12, 6)  # episodes 0 and 2 are task "a", 1 and 3 task "b"


def write_small_demos(root: Path) -> Path:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    features = {CAMERA: {"dtype": "image", "shape": (SIZE, SIZE, 3), "names": ["height", "width", "channels"]},
                "action": {"dtype": "float32", "shape": (4,), "names": None},
                "observation.state": {"dtype": "float32", "shape": (2,), "names": None}}
    dataset = LeRobotDataset.create("local/fit", fps=FPS, features=features, root=root, use_videos=False)
    for episode, length in enumerate(LENGTHS):
        for t in range(length):
            dataset.add_frame({CAMERA: np.full((SIZE, SIZE, 3), 10 * episode + t, np.uint8),
                               "action": np.array([episode, t, -t, 1], np.float32),
                               "observation.state": np.array([t, episode], np.float32), "task": "ab"[episode % 2]})
        dataset.save_episode()
    dataset.finalize()
    return root
