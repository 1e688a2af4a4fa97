"""Conversion throughput of both converters, dataloader speed on what they wrote, and the camera videos' quality
per encoder setting.

Part 1 writes synthetic inputs with the real layouts and realistic frame sizes (clips 240 x 320 h264 at 12 fps ->
128 x 128; Bridge 480 x 640 JPEGs -> 128 x 128; CALVIN npz frames 200 x 200 + 84 x 84 with both depth cameras,
native sizes; AVDC 3 cameras of 128 x 128 PNGs; generic npz 128 x 128) and converts each with 0, 1 and 2 reader
processes (0: the main process reads and encodes; otherwise readers decode while it encodes). frames/s counts
dataset frames (every camera of a frame together), wall time from listing to the dataset in place, reader start-up
included.

Part 2 reads two results the way `lerobot-train` does, with the policies' delta indices: AVDC on the clips
(`observation.*` offsets 0..7: the current frame and 7 future ones, no action) and VideoGlue on the Bridge episodes
(`observation.*` offsets [0, 16, 20, 24]: current frame, subgoal horizon 20 and the classifier's k in [16, 24];
`action` offsets 0..3: SuSIE's chunk of 4), through a shuffled `torch.utils.data.DataLoader` (batch 8, 2 workers).

Part 3 (`--part quality`) writes 64 x 64 and 128 x 128 frames of four Meta-World expert episodes (corner2) through the
converters' writer with each setting of `QUALITY_SETTINGS` (codec, pixel format, CRF) and measures the decoded frames'
PSNR against the originals (all frames, and the worst frame), bytes per frame, encoding and decoding speed: the
evidence behind the converters' default encoding (`dataset_tools.options.VideoEncoding`).

    python -m benchmarks.bench_convert [--scale 1] [--out benchmarks/results/bench_convert.json]
    python -m benchmarks.bench_convert --part quality
"""

import argparse
import json
import os
import pickle
import tempfile
import time
from pathlib import Path

import numpy as np

from benchmarks.common import print_table, write_result
from benchmarks.image_metrics import psnr

os.environ.setdefault("SVT_LOG", "1")
os.environ.setdefault("HF_HUB_OFFLINE", "1")


def scene(t: int, height: int, width: int, seed: int) -> np.ndarray:
    """A smooth moving scene (two drifting blobs on a gradient), (height, width, 3) uint8."""
    y, x = np.mgrid[0:height, 0:width].astype(np.float32)
    image = np.stack([x / width * 160 + 40, y / height * 160 + 40, np.full_like(x, 90.0 + 10 * seed)], axis=-1)
    for k, (speed, radius) in enumerate(((3.0, 0.18), (-2.0, 0.12))):
        cx = (width * (0.3 + 0.4 * k) + speed * t * width / 100) % width
        cy = height * (0.4 + 0.2 * np.sin(0.1 * t + k + seed))
        mask = (x - cx) ** 2 + (y - cy) ** 2 < (radius * min(height, width)) ** 2
        image[mask] = (220, 60 + 100 * k, 40)
    return image.astype(np.uint8)


def make_clips(folder: Path, count: int, length: int) -> None:
    import av

    folder.mkdir(parents=True)
    for i in range(count):
        with av.open(str(folder / f"{i:05d}.mp4"), "w") as container:
            stream = container.add_stream("libx264", rate=12)
            stream.height, stream.width, stream.pix_fmt = 240, 320, "yuv420p"
            for t in range(length):
                frame = av.VideoFrame.from_ndarray(scene(t, 240, 320, i), format="rgb24")
                container.mux(stream.encode(frame))
            container.mux(stream.encode())
        (folder / f"{i:05d}.txt").write_text(f"moving something number {i}")


def make_bridge(root: Path, count: int, length: int) -> None:
    import cv2

    for i in range(count):
        traj = root / "toykitchen" / "task" / "2022-01-05_12-00-00" / "raw" / "traj_group0" / f"traj{i}"
        (traj / "images0").mkdir(parents=True)
        for t in range(length):
            cv2.imwrite(str(traj / "images0" / f"im_{t}.jpg"), scene(t, 480, 640, i)[..., ::-1])
        state = np.random.default_rng(i).normal(size=(length, 7))
        (traj / "obs_dict.pkl").write_bytes(pickle.dumps({"full_state": state, "state": state}))
        (traj / "policy_out.pkl").write_bytes(pickle.dumps([{"actions": a} for a in state[1:] - state[:-1]]))
        (traj / "lang.txt").write_text(f"put the spoon in pot {i}\nconfidence: 1\n")


def make_calvin(split: Path, segments: int, length: int) -> None:
    split.mkdir(parents=True)
    total = segments * length
    for t in range(total):
        np.savez(
            split / f"episode_{t:07d}.npz",
            rgb_static=scene(t, 200, 200, 0),
            rgb_gripper=scene(t, 84, 84, 1),
            depth_static=np.full((200, 200), 1.0 + 0.001 * t, np.float32),
            depth_gripper=np.full((84, 84), 0.2 + 0.001 * t, np.float32),
            actions=np.zeros(7),
            rel_actions=np.zeros(7),
            robot_obs=np.zeros(15),
            scene_obs=np.zeros(24),
        )
    np.save(split / "ep_start_end_ids.npy", np.array([[0, total - 1]]))
    (split / "lang_annotations").mkdir()
    spans = [(s * length, (s + 1) * length - 1) for s in range(segments)]
    np.save(
        split / "lang_annotations" / "auto_lang_ann.npy",
        {
            "language": {"ann": [f"open the drawer {s}" for s in range(segments)], "task": ["open_drawer"] * segments},
            "info": {"indx": spans, "episodes": []},
        },
        allow_pickle=True,
    )


def make_avdc(root: Path, episodes: int, length: int) -> None:
    """AVDC's released Meta-World layout: frames 00.png ..., each episode folder's action.pkl the camera's list."""
    import cv2

    for camera in ("corner", "corner2", "corner3"):
        actions = [[np.zeros(4) for _ in range(length - 1)] for _ in range(episodes)]
        for e in range(episodes):
            folder = root / "door-open" / camera / f"{e:03d}"
            folder.mkdir(parents=True)
            for t in range(length):
                cv2.imwrite(str(folder / f"{t:02d}.png"), scene(t, 128, 128, e)[..., ::-1])
            (folder / "action.pkl").write_bytes(pickle.dumps(actions))


def make_generic(folder: Path, count: int, length: int) -> Path:
    folder.mkdir(parents=True)
    for i in range(count):
        np.savez(
            folder / f"ep{i}.npz",
            rgb=np.stack([scene(t, 128, 128, i) for t in range(length)]),
            state=np.zeros((length, 8), np.float32),
            actions=np.zeros((length, 7), np.float32),
            language=np.array(f"stack the cups {i}"),
        )
    mapping = folder.parent / "map.json"
    mapping.write_text(
        json.dumps(
            {
                "fps": 10,
                "task": "language",
                "features": {"observation.images.front": "rgb", "observation.state": "state", "action": "actions"},
            }
        )
    )
    return mapping


def dataloader_speed(root: Path, observation: list[int], action: list[int] | None, batches: int) -> dict:
    import torch
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    from lerobot_videoglue.keys import VIDEO_BACKEND

    meta = LeRobotDataset("local/bench", root=root, video_backend=VIDEO_BACKEND).meta
    delta = {k: [o / meta.fps for o in observation] for k in meta.features if k.startswith("observation.")}
    if action is not None:
        delta["action"] = [o / meta.fps for o in action]
    ds = LeRobotDataset("local/bench", root=root, video_backend=VIDEO_BACKEND, delta_timestamps=delta)
    loader = torch.utils.data.DataLoader(
        ds, batch_size=8, shuffle=True, num_workers=2, generator=torch.Generator().manual_seed(0)
    )
    iterator = iter(loader)
    batch = next(iterator)  # worker start-up and first decode are not counted
    start, samples = time.perf_counter(), 0
    for _ in range(batches):
        try:
            batch = next(iterator)
        except StopIteration:
            iterator = iter(loader)
            batch = next(iterator)
        samples += len(batch["index"])
    seconds = time.perf_counter() - start
    shapes = {k: list(v.shape) for k, v in batch.items() if hasattr(v, "shape") and k.startswith(("obs", "act"))}
    return {
        "samples": samples,
        "seconds": round(seconds, 2),
        "samples_per_s": round(samples / seconds, 1),
        "observation_offsets": observation,
        "action_offsets": action,
        "batch_shapes": shapes,
    }


# ---------------------------------------------------------------------------------------------------- video quality
QUALITY_SETTINGS: tuple[tuple[str, str, int, dict], ...] = (
    ("libsvtav1", "yuv420p", 30, {}),  # LeRobot 0.6.1's default
    ("libsvtav1", "yuv420p", 10, {}),
    ("h264", "yuv420p", 18, {}),
    ("h264", "yuv444p", 18, {}),
    ("h264", "yuv444p", 12, {}),
    ("h264", "yuv444p", 10, {}),  # the converters' default (`dataset_tools.options.VideoEncoding`)
    ("h264", "yuv444p", 8, {}),
    ("hevc", "yuv444p", 12, {}),
    ("libaom-av1", "yuv444p", 20, {"cpu-used": "8"}),
    ("libaom-av1", "yuv444p", 30, {"cpu-used": "8"}),
)


def metaworld_frames(size: int, tasks: tuple[str, ...], steps: int) -> list[np.ndarray]:
    """Camera frames (size, size, 3) uint8 of Meta-World's scripted experts (corner2), `steps` per task."""
    from lerobot_videoglue.envs.metaworld_experts import expert_action
    from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv

    frames = []
    for task in tasks:
        env = MetaWorldRGBDEnv(task, cameras=("corner2",), image_size=size)
        try:
            obs, _ = env.reset(seed=0)
            for _ in range(steps):
                frames.append(obs["pixels"]["corner2"])
                obs, *_ = env.step(expert_action(task, env.raw_observation))
        finally:
            env.close()
    return frames


def decoded_frames(root: Path, key: str) -> np.ndarray:
    """Every frame of a dataset's videos of `key`, in file order, (N, H, W, 3) uint8 (PyAV, as LeRobot reads)."""
    from dataset_tools.video_io import read_frames

    return np.concatenate([read_frames(path) for path in sorted((root / "videos" / key).rglob("*.mp4"))])


def video_quality(sizes: tuple[int, ...], steps: int) -> list[dict]:
    """Write Meta-World expert frames through the converters' writer (`StagedDataset`, 4 episodes) with each encoder
    setting of `QUALITY_SETTINGS`, and measure PSNR of the decoded frames against the originals, bytes per frame and
    encoding time."""
    from lerobot.configs.video import RGBEncoderConfig

    from dataset_tools.staging import StagedDataset

    key = "observation.images.corner2"
    tasks = ("push-v3", "door-open-v3", "drawer-close-v3", "button-press-v3")
    rows = []
    for size in sizes:
        frames = metaworld_frames(size, tasks, steps)
        features = {key: {"dtype": "video", "shape": (size, size, 3), "names": ["height", "width", "channels"]}}
        for vcodec, pix_fmt, crf, extra in QUALITY_SETTINGS:
            with tempfile.TemporaryDirectory() as tmp:
                root = Path(tmp) / "ds"
                start = time.perf_counter()
                encoder = RGBEncoderConfig(vcodec=vcodec, pix_fmt=pix_fmt, crf=crf, extra_options=extra)
                with StagedDataset(root, "local/quality", 80, features, rgb_encoder=encoder) as staged:
                    for episode in range(len(tasks)):
                        staged.add_episode(f"episode-{episode}", ({key: frame, "task": "t"} for frame in
                                                                  frames[episode * steps:(episode + 1) * steps]))
                seconds = time.perf_counter() - start
                decode_start = time.perf_counter()
                decoded = decoded_frames(root, key)
                decode_s = time.perf_counter() - decode_start
                size_bytes = sum(p.stat().st_size for p in (root / "videos").rglob("*.mp4"))
            rows.append({"size": size, "vcodec": vcodec, "pix_fmt": pix_fmt, "crf": crf, "options": extra,
                         "psnr_db": round(psnr(decoded, np.stack(frames)), 2),
                         "min_frame_psnr_db": round(min(psnr(d, f) for d, f in zip(decoded, frames, strict=True)), 2),
                         "bytes_per_frame": round(size_bytes / len(frames), 1), "encode_s": round(seconds, 2),
                         "decode_frames_per_s": round(len(frames) / decode_s, 1)})
            print(rows[-1], flush=True)
    return rows


def main() -> None:
    from dataset_tools.convert_episodes import convert_episodes
    from dataset_tools.convert_videos import convert_videos
    from dataset_tools.layouts import LayoutOptions
    from dataset_tools.options import OutputOptions

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scale", type=float, default=1.0, help="multiply the number of clips and episodes")
    parser.add_argument("--batches", type=int, default=30, help="dataloader batches timed per dataset")
    parser.add_argument("--out", type=Path, default=Path("benchmarks/results/bench_convert.json"))
    parser.add_argument("--part", choices=("throughput", "quality"), default="throughput",
                        help="throughput: parts 1 and 2; quality: part 3 (writes --quality-out)")
    parser.add_argument("--quality-out", type=Path, default=Path("benchmarks/results/bench_convert_quality.json"))
    parser.add_argument("--quality-steps", type=int, default=60, help="frames per task of the quality part")
    args = parser.parse_args()
    if args.part == "quality":
        load = os.getloadavg()
        rows = video_quality((64, 128), args.quality_steps)
        print_table("camera video encoding (4 Meta-World expert episodes, corner2)", [
            ("size", "size", 5), ("vcodec", "vcodec", 10), ("pix_fmt", "pix_fmt", 8), ("crf", "crf", 4),
            ("PSNR dB", "psnr_db", 8), ("worst frame", "min_frame_psnr_db", 11),
            ("bytes/frame", "bytes_per_frame", 11), ("encode s", "encode_s", 8),
            ("decode fps", "decode_frames_per_s", 10)], rows)
        write_result(args.quality_out, {"rows": rows, "frames_per_task": args.quality_steps}, load)
        return

    load = os.getloadavg()

    def n(count: int) -> int:
        return max(2, round(count * args.scale))

    rows, loaders = [], {}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        inputs_start = time.perf_counter()
        make_clips(tmp / "clips", n(16), 36)
        make_bridge(tmp / "bridge", n(6), 30)
        make_calvin(tmp / "calvin" / "training", n(4), 64)
        make_avdc(tmp / "avdc", n(4), 40)
        mapping = make_generic(tmp / "generic", n(6), 40)
        print(f"inputs written in {time.perf_counter() - inputs_start:.0f} s")
        jobs = {
            "videos (240x320 mp4 -> 128x128)": lambda root, w: convert_videos(
                tmp / "clips", OutputOptions(root, "local/bench", size=(128, 128), workers=w)
            ),
            "bridge (480x640 jpg -> 128x128)": lambda root, w: convert_episodes(
                "bridge", tmp / "bridge", OutputOptions(root, "local/bench", size=(128, 128), resize_mode="squash",
                                                        workers=w)
            ),
            "calvin (200x200 + 84x84, 2 depth)": lambda root, w: convert_episodes(
                "calvin", tmp / "calvin" / "training", OutputOptions(root, "local/bench", workers=w)
            ),
            "avdc (3 cameras 128x128 png)": lambda root, w: convert_episodes(
                "avdc", tmp / "avdc", OutputOptions(root, "local/bench", workers=w)
            ),
            "generic (npz 128x128)": lambda root, w: convert_episodes(
                "generic", tmp / "generic", OutputOptions(root, "local/bench", workers=w), mapping=mapping,
                options=LayoutOptions()
            ),
        }
        for name, job in jobs.items():
            for workers in (0, 1, 2):
                root = tmp / "out" / f"{name.split()[0]}-{workers}"
                summary = job(root, workers)
                rows.append(
                    {
                        "converter": name,
                        "workers": workers,
                        "episodes": summary.episodes,
                        "frames": summary.frames,
                        "seconds": round(summary.seconds, 2),
                        "frames_per_s": round(summary.frames_per_s, 1),
                    }
                )
                print(
                    f"{name:<36} workers={workers}: {summary.episodes} episodes, {summary.frames} frames, "
                    f"{summary.seconds:.1f} s, {summary.frames_per_s:.1f} frames/s",
                    flush=True,
                )
        loaders["avdc on videos"] = dataloader_speed(tmp / "out" / "videos-2", list(range(8)), None, args.batches)
        loaders["videoglue on bridge"] = dataloader_speed(
            tmp / "out" / "bridge-2", [0, 16, 20, 24], list(range(4)), args.batches
        )
    print(f"\n{'converter':<36} {'workers':>7} {'episodes':>8} {'frames':>7} {'seconds':>8} {'frames/s':>9}")
    for row in rows:
        print(
            f"{row['converter']:<36} {row['workers']:>7} {row['episodes']:>8} {row['frames']:>7} "
            f"{row['seconds']:>8} {row['frames_per_s']:>9}"
        )
    print(f"\n{'dataloader (batch 8, 2 workers)':<36} {'obs offsets':>16} {'action':>8} {'samples/s':>10}")
    for name, result in loaders.items():
        print(
            f"{name:<36} {result['observation_offsets']!s:>16} {result['action_offsets']!s:>8} "
            f"{result['samples_per_s']:>10}"
        )
    write_result(args.out, {"rows": rows, "dataloader": loaders, "scale": args.scale}, load)


if __name__ == "__main__":
    main()
