"""AVDC's clips in LeRobot: how close fixed-stride sampling comes to the paper's, and dataloader samples/s.

Part 1 (sampling). AVDC draws a random start u in an episode of N frames and takes 8 frames evenly from u to the
last frame: p_k = u + floor(k (N - 1 - u) / 7) for k < 7, p_7 = N - 1. LeRobot reads fixed offsets: q_k =
min(u + k s, N - 1) (past the end LeRobot repeats the last frame and flags it `_is_pad`). For the episode lengths of
a dataset and strides around the derived one (`stride_for_episodes`: ceil((median N - 1) / 7)), over every start
u of every episode: the share of clips ending on the episode's last frame (the goal; the paper: all), the mean
|p_k - q_k| in frames and relative to the frames left, the share of padded frames, and the clip's span against the
paper's.

Part 2 (speed). Samples/s of a shuffled DataLoader over a Meta-World demo dataset (RGB video, depth video, masks,
state, one camera), reading what AVDC needs: the policy's per-key delta timestamps (8 frames of the camera only)
against LeRobot's default (the same 8 offsets for every `observation.*` key: depth video decoded 8 times too).
Both run in alternation in one process.

    PYTHONPATH=. python benchmarks/avdc_frame_sampling.py [--episodes 3] [--samples 120] [--workers 0]
        [--out benchmarks/results/avdc_frame_sampling.json]
"""

import argparse
import os
import statistics
import tempfile
import time
from pathlib import Path

import numpy as np

from benchmarks.common import write_result
from lerobot_videoglue.envs.metaworld_tasks import use_default_mujoco_gl

use_default_mujoco_gl()
os.environ.setdefault("HF_HUB_OFFLINE", "1")
os.environ.setdefault("SVT_LOG", "1")

TASKS = ["button-press-v3", "door-open-v3"]
FRAMES = 8


def paper_indices(length: int, start: int, frames: int = FRAMES) -> np.ndarray:
    """AVDC's SequentialDatasetv2: `frames` indices evenly from `start` to the episode's last frame."""
    remaining = length - start
    idx = [start + int(k * (remaining - 1) / (frames - 1)) for k in range(frames - 1)]
    return np.array([*idx, length - 1])


def stride_indices(length: int, start: int, stride: int, frames: int = FRAMES) -> np.ndarray:
    """LeRobot's delta indices k * stride from `start`, clamped to the episode (copy padding)."""
    return np.minimum(start + stride * np.arange(frames), length - 1)


def compare_sampling(lengths: list[int], stride: int) -> dict[str, float]:
    """Fixed-stride clips against AVDC's, averaged over every start of every episode."""
    ends, errors, relative, padded, spans = [], [], [], [], []
    for n in lengths:
        for u in range(n):
            p, q = paper_indices(n, u), stride_indices(n, u, stride)
            ends.append(q[-1] == n - 1)
            errors.append(np.abs(p - q).mean())
            relative.append(np.abs(p - q).mean() / max(n - 1 - u, 1))
            padded.append(np.mean(u + stride * np.arange(FRAMES) > n - 1))
            spans.append((q[-1] - u) / max(n - 1 - u, 1))
    return {
        "stride": stride,
        "ends_on_last_frame": float(np.mean(ends)),
        "mean_index_error_frames": float(np.mean(errors)),
        "mean_index_error_of_remaining": float(np.mean(relative)),
        "padded_frames": float(np.mean(padded)),
        "span_vs_paper": float(np.mean(spans)),
    }


def make_demos(root: Path, episodes: int, size: int) -> None:
    from dataset_tools.metaworld_demos import generate_demos
    from dataset_tools.options import OutputOptions

    generate_demos(TASKS, episodes, OutputOptions(root, "local/avdc_bench", size=(size, size)), cameras=["corner2"],
                   steps_after_success=10)


def dataloader_rate(root: Path, delta: dict[str, list[float]], samples: int, workers: int, seed: int) -> float:
    """Samples/s of a shuffled DataLoader (batch 8) reading `delta`, the first batch (worker start) excluded."""
    import torch
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset("local/avdc_bench", root=root, delta_timestamps=delta, video_backend="pyav",
                        return_uint8=True, depth_output_unit="m")
    loader = torch.utils.data.DataLoader(ds, batch_size=8, shuffle=True, num_workers=workers,
                                         generator=torch.Generator().manual_seed(seed))
    it = iter(loader)
    next(it)
    start, count = time.perf_counter(), 0
    while count < samples:
        count += len(next(it)["index"])
    return count / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=3, help="demo episodes per task")
    parser.add_argument("--size", type=int, default=64)
    parser.add_argument("--samples", type=int, default=120, help="samples timed per reading and round")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--workers", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("benchmarks/results/avdc_frame_sampling.json"))
    args = parser.parse_args()

    from lerobot.datasets.dataset_metadata import LeRobotDatasetMetadata
    from lerobot.datasets.factory import resolve_delta_timestamps

    import lerobot_policy_videoglue  # noqa: F401  (installs the per-key delta timestamps)
    from lerobot_videoglue.policies.avdc.configuration_avdc import AVDCConfig, episode_lengths, stride_for_episodes

    load_start = os.getloadavg()
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp) / "demos"
        make_demos(root, args.episodes, args.size)
        meta = LeRobotDatasetMetadata("local/avdc_bench", root=root)
        lengths = episode_lengths(meta)
        stride = stride_for_episodes(lengths, FRAMES)
        sampling = [compare_sampling(lengths, s) for s in sorted({max(1, stride // 2), stride, 2 * stride})]

        policy = AVDCConfig(frame_stride=stride)
        per_key = resolve_delta_timestamps(policy, meta)  # the plugin's hook: camera clips only
        offsets = [k * stride / meta.fps for k in range(FRAMES)]
        every_key = {k: offsets for k in meta.features if k.startswith("observation.")}  # LeRobot's default
        rates: dict[str, list[float]] = {"per_key": [], "every_key": []}
        for r in range(args.rounds):
            for name, delta in (("per_key", per_key), ("every_key", every_key)):
                rates[name].append(dataloader_rate(root, delta, args.samples, args.workers, seed=r))
    result = {
        "episode_lengths": {"min": min(lengths), "median": statistics.median(lengths), "max": max(lengths),
                            "episodes": len(lengths)},
        "derived_stride": stride, "sampling": sampling,
        "dataloader_samples_per_s": {k: {"median": statistics.median(v), "runs": v} for k, v in rates.items()},
        "decoded_keys": {"per_key": sorted(per_key), "every_key": sorted(every_key)},
        "workers": args.workers,
    }
    print(f"episodes {len(lengths)}, lengths {min(lengths)}-{max(lengths)} (median {statistics.median(lengths)}), "
          f"derived stride {stride}")
    print(f"{'stride':>6} {'ends on last':>13} {'|p-q| frames':>13} {'|p-q| / left':>13} {'padded':>8} {'span':>6}")
    for row in sampling:
        print(f"{row['stride']:>6} {row['ends_on_last_frame']:>12.0%} {row['mean_index_error_frames']:>13.1f} "
              f"{row['mean_index_error_of_remaining']:>12.0%} {row['padded_frames']:>7.0%} "
              f"{row['span_vs_paper']:>6.2f}")
    for name, v in rates.items():
        print(f"dataloader {name:<9}: {statistics.median(v):6.1f} samples/s (runs {[round(x, 1) for x in v]})")
    speedup = statistics.median(rates["per_key"]) / statistics.median(rates["every_key"])
    print(f"speed-up of per-key reading: {speedup:.2f}x"
          f"; load {load_start[0]:.1f} -> {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    write_result(args.out, result, load_start)


if __name__ == "__main__":
    main()
