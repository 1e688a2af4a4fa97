"""What LeRobot's single `observation_delta_indices` list costs the VideoGlue composite: dataloader samples/s.

LeRobot decodes every offset of the list for every `observation.*` key of the dataset. The composite needs the
current frame, the subgoal 20 ahead, the low level's goals 0..24 and the classifier's positives 16..24; at the
paper's `goal_offset_stride=1` that is all 25 offsets 0..24, at stride 4 (the tiny configs) 7. This benchmark
generates Meta-World demos (RGB video + depth video + mask images, as `videoglue-metaworld-demos` writes them),
a copy without depth and masks (what `lerobot-edit-dataset remove_feature` leaves), and times a shuffled
DataLoader (batch 8, 2 workers, pyav) with each offset list taken from the configs, the lists in alternation.

    python benchmarks/bench_videoglue_loader.py [--episodes 4] [--batches 20] [--rounds 2]
"""

import argparse
import json
import os
import statistics
import tempfile
import time
from pathlib import Path

from bench_convert import dataloader_speed

from lerobot_videoglue.envs.metaworld_tasks import use_default_mujoco_gl

os.environ.setdefault("SVT_LOG", "1")
os.environ.setdefault("HF_HUB_OFFLINE", "1")
use_default_mujoco_gl()


def offset_lists() -> dict[str, tuple[list[int], list[int] | None]]:
    import lerobot_policy_videoglue  # noqa: F401
    from lerobot_videoglue.policies.videoglue.configuration_videoglue import VideoGlueConfig, VideoGlueSubgoalConfig

    lists = {"current frame only": ([0], None)}
    subgoal = VideoGlueSubgoalConfig(device="cpu")
    lists["subgoal generator (susie)"] = (subgoal.observation_delta_indices, None)
    for stride in (4, 2, 1):
        config = VideoGlueConfig(device="cpu", goal_offset_stride=stride)
        lists[f"composite, stride {stride}"] = (config.observation_delta_indices, config.action_delta_indices)
    return lists


def main() -> None:
    from lerobot.datasets.dataset_tools import remove_feature
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from dataset_tools.metaworld_demos import generate_demos
    from dataset_tools.options import OutputOptions
    from lerobot_videoglue.keys import camera_keys

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=4, help="demos per task (2 tasks)")
    parser.add_argument("--image-size", type=int, default=64)
    parser.add_argument("--batches", type=int, default=20, help="batches timed per measurement")
    parser.add_argument("--rounds", type=int, default=2, help="measurements per (dataset, offsets), interleaved")
    parser.add_argument("--out", type=Path, default=Path("benchmarks/results/bench_videoglue_loader.json"))
    args = parser.parse_args()

    lists = offset_lists()
    results: dict[str, dict[str, list[float]]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        demos = Path(tmp) / "demos"
        generate_demos(["button-press-v3", "door-open-v3"], args.episodes,
                       OutputOptions(demos, "local/bench", size=(args.image_size, args.image_size)))
        keys = camera_keys("corner2")
        rgb = Path(tmp) / "rgb"
        remove_feature(LeRobotDataset("local/bench", root=demos, video_backend="pyav"),
                       [keys.depth, keys.object_mask], output_dir=rgb, repo_id="local/bench")
        datasets = {"RGB + depth + mask": demos, "RGB only": rgb}
        load_before = os.getloadavg()
        for _ in range(args.rounds):
            for data_name, root in datasets.items():
                for name, (observation, action) in lists.items():
                    speed = dataloader_speed(root, observation, action, args.batches)["samples_per_s"]
                    results.setdefault(data_name, {}).setdefault(name, []).append(speed)
                    print(f"{data_name:<20} {name:<28} {len(observation):>3} offsets {speed:>7.1f} samples/s",
                          flush=True)
    rows = []
    for data_name, by_list in results.items():
        base = statistics.mean(by_list["current frame only"])
        for name, speeds in by_list.items():
            observation, action = lists[name]
            rows.append({"dataset": data_name, "offsets": name, "observation_offsets": observation,
                         "action_offsets": action, "samples_per_s": speeds,
                         "mean_samples_per_s": round(statistics.mean(speeds), 1),
                         "vs_current_frame": round(statistics.mean(speeds) / base, 3)})
    print(f"\n{'dataset':<20} {'offsets':<28} {'frames':>6} {'samples/s':>10} {'vs 1 frame':>10}")
    for row in rows:
        print(f"{row['dataset']:<20} {row['offsets']:<28} {len(row['observation_offsets']):>6} "
              f"{row['mean_samples_per_s']:>10} {row['vs_current_frame']:>10}")
    for data_name, by_list in results.items():
        ratio = statistics.mean(by_list["composite, stride 4"]) / statistics.mean(by_list["composite, stride 1"])
        print(f"{data_name}: stride 4 is {ratio:.2f}x the samples/s of stride 1")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps({"rows": rows, "cpu_count": os.cpu_count(), "load_before": load_before,
                                    "load_after": os.getloadavg(), "batch_size": 8, "workers": 2,
                                    "image_size": args.image_size, "episodes_per_task": args.episodes,
                                    "when": time.strftime("%Y-%m-%d %H:%M")}, indent=1))


if __name__ == "__main__":
    main()
