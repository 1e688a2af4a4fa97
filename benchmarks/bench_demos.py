"""Demo-generation throughput: frames/s of `generate_demos` at 128x128 with one and three cameras, rendering in
the writing process (workers 0) or in worker processes.

All settings run in the same process, one after the other, on the same tasks and seeds. Frames/s counts dataset
frames (one per env step, all cameras together), wall time from the first env (or worker start) to the dataset in
place.

    python benchmarks/bench_demos.py [--episodes 3] [--workers 0,1] [--out benchmarks/results/bench_demos.json]
"""

import argparse
import json
import os
import tempfile
from pathlib import Path

from lerobot_videoglue.envs.metaworld_tasks import use_default_mujoco_gl

use_default_mujoco_gl()
os.environ.setdefault("SVT_LOG", "1")


def main() -> None:
    from dataset_tools.metaworld_demos import generate_demos
    from dataset_tools.options import OutputOptions

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default="button-press-v3,door-open-v3")
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--image-size", type=int, default=128)
    parser.add_argument("--workers", default="0,1", help="comma list of worker-process counts to compare")
    parser.add_argument("--out", type=Path, default=Path("benchmarks/results/bench_demos.json"))
    args = parser.parse_args()
    rows = []
    settings = [
        (cams, int(w)) for cams in (["corner2"], ["corner", "corner2", "corner3"]) for w in args.workers.split(",")
    ]
    for cameras, workers in settings:
        with tempfile.TemporaryDirectory() as tmp:
            out = OutputOptions(Path(tmp) / "ds", size=(args.image_size, args.image_size), workers=workers)
            r = generate_demos(args.tasks.split(","), args.episodes, out, cameras=cameras)
        rows.append(
            {
                "cameras": len(cameras),
                "workers": workers,
                "episodes": sum(r.episodes.values()),
                "frames": r.frames,
                "seconds": round(r.seconds, 2),
                "frames_per_s": round(r.frames_per_s, 1),
                "camera_frames_per_s": round(r.frames_per_s * len(cameras), 1),
            }
        )
    print(
        f"{'cameras':>8} {'workers':>8} {'episodes':>9} {'frames':>7} {'seconds':>8} {'frames/s':>9} "
        f"{'cam-frames/s':>13}"
    )
    for row in rows:
        print(
            f"{row['cameras']:>8} {row['workers']:>8} {row['episodes']:>9} {row['frames']:>7} {row['seconds']:>8} "
            f"{row['frames_per_s']:>9} {row['camera_frames_per_s']:>13}"
        )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(
        json.dumps(
            {"image_size": args.image_size, "tasks": args.tasks, "rows": rows, "cpu_count": os.cpu_count()}, indent=1
        )
    )


if __name__ == "__main__":
    main()
