"""Read a converted dataset back through LeRobotDataset: per episode its source, task, length and arrays."""

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from lerobot.datasets.lerobot_dataset import LeRobotDataset

from dataset_tools.staging import read_sources
from lerobot_videoglue.keys import VIDEO_BACKEND


@dataclass
class ReadEpisode:
    source: str
    task: str
    length: int
    arrays: dict[str, np.ndarray]  # feature -> (T, ...); video frames as (T, H, W, C) in [0, 255]
    video_keys: frozenset[str]  # the lossy features, compared within codec noise


def read_back(root: Path, repo_id: str = "local/test") -> tuple[LeRobotDataset, list[ReadEpisode]]:
    ds = LeRobotDataset(repo_id, root=root, video_backend=VIDEO_BACKEND, depth_output_unit="m")
    sources = read_sources(root)
    keys = [k for k, ft in ds.meta.features.items()
            if k.startswith(("observation.", "action")) and ft["dtype"] != "string"]
    per_episode: dict[int, dict] = {}
    for index in range(len(ds)):
        item = ds[index]
        episode = per_episode.setdefault(int(item["episode_index"]), {"task": item["task"], "arrays": {}})
        assert episode["task"] == item["task"], "one task per episode"
        for key in keys:
            value = item[key].numpy()
            if ds.meta.features[key]["dtype"] == "video":
                value = value.transpose(1, 2, 0) * (1.0 if key in ds.meta.depth_keys else 255.0)
            episode["arrays"].setdefault(key, []).append(value)
    episodes = []
    for number in sorted(per_episode):
        arrays = {k: np.stack(v) for k, v in per_episode[number]["arrays"].items()}
        episodes.append(ReadEpisode(sources[number] if sources else "", per_episode[number]["task"],
                                    len(next(iter(arrays.values()))), arrays, frozenset(ds.meta.video_keys)))
    return ds, episodes


def same_episodes(a: list[ReadEpisode], b: list[ReadEpisode], atol: float = 3.0) -> bool:
    """Same tasks, lengths, frames within codec noise (`atol` on [0, 255] video keys) and exactly equal values of
    every other feature, in the same order."""
    if [(e.task, e.length) for e in a] != [(e.task, e.length) for e in b]:
        return False

    def same(key: str, x: np.ndarray, y: np.ndarray) -> bool:
        return bool(np.allclose(x, y, atol=atol)) if key in a[0].video_keys else np.array_equal(x, y)

    return all(x.arrays.keys() == y.arrays.keys() and all(same(k, x.arrays[k], y.arrays[k]) for k in x.arrays)
               for x, y in zip(a, b, strict=True))
