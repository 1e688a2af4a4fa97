"""Seconds per AVDC plan and training samples/s, at the tiny CPU config and the paper's Meta-World config.

A plan is: one sampler call (the EMA U-Net, DDIM-10 or DDPM-100, one env), then flow between the 8 frames and the
rigid fits (`plan_object_motion`). Sampling is timed on the policy itself (random weights: the cost does not depend
on them); flow and fits on a true Meta-World video (the scripted expert's future from a reset of button-press-v3,
AVDC's 8 frames, at the model's resolution), since their cost depends on what the video shows. Training samples/s:
the policy's forward + backward + Adam step on clips of the model's size. Rows for a GPU are added when one is
present (the paper reports 10.6 s per video, 0.28 s per flow pair, 1.31 s per action regression on an RTX 3080 Ti).

    PYTHONPATH=. python benchmarks/avdc_plan_time.py [--configs tiny,paper] [--full-ddpm]
        [--out benchmarks/results/avdc_plan_time.json]

Without `--full-ddpm`, the paper config's DDPM-100 time on a CPU is its measured DDIM-10 time per denoising step
times 100 (both samplers run one U-Net forward per step); the JSON says which rows are extrapolated.
"""

import argparse
import json
import os
import statistics
import time
from pathlib import Path
from typing import Any

import numpy as np

from benchmarks.common import REPO, write_result
from lerobot_videoglue.envs.metaworld_tasks import use_default_mujoco_gl

use_default_mujoco_gl()
os.environ.setdefault("HF_HUB_OFFLINE", "1")

TASK = "button-press-v3"


def tiny_config() -> dict[str, Any]:
    policy = json.loads((REPO / "configs" / "policy" / "avdc_tiny.json").read_text())["policy"]
    return {k: v for k, v in policy.items() if k != "type"}


def make_policy(settings: dict[str, Any], device: str) -> Any:
    import draccus
    from lerobot.configs import FeatureType, PolicyFeature

    from lerobot_videoglue.policies.avdc.configuration_avdc import AVDCConfig
    from lerobot_videoglue.policies.avdc.modeling_avdc import AVDCPolicy

    config = draccus.decode(AVDCConfig, {**settings, "device": device, "frame_stride": 4})
    size = config.image_size[0]
    config.input_features = {"observation.images.corner2": PolicyFeature(FeatureType.VISUAL, (3, size, size))}
    return AVDCPolicy(config).to(device).eval()


def oracle_scene(size: int) -> dict[str, Any]:
    """A reset of button-press-v3 at `size` pixels and the expert's future as AVDC's 8 frames."""
    from lerobot_videoglue.envs.metaworld_oracle import avdc_frame_steps, expert_video
    from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
    from lerobot_videoglue.envs.metaworld_tasks import task_descriptions

    env = MetaWorldRGBDEnv(TASK, cameras=["corner2"], image_size=size)
    try:
        obs, _ = env.reset(seed=0)
        video = expert_video(env, avdc_frame_steps)
    finally:
        env.close()
    return {"frames": video.views["rgb"], "depth": obs["depth.corner2"], "mask": obs["object_mask.corner2"] > 0,
            "camera_matrix": obs["camera_matrix.corner2"], "task": task_descriptions()[TASK]}


def time_sampling(policy: Any, scene: dict[str, Any], steps: int, repeats: int) -> list[float]:
    import torch

    c = policy.config
    c.sampling_steps = steps
    c.sampler = "ddpm" if steps == c.diffusion.num_train_timesteps else "ddim"
    current = torch.from_numpy(scene["frames"][0]).permute(2, 0, 1)[None].float().div(255)
    current = torch.nn.functional.interpolate(current, size=c.image_size, mode="bilinear", antialias=True)
    current = current.to(next(policy.parameters()).device)
    times = []
    for _ in range(repeats + 1):  # the first call warms up (text encoder, kernels)
        start = time.perf_counter()
        policy.model.imagine(current, [scene["task"]])
        if current.is_cuda:
            torch.cuda.synchronize()
        times.append(time.perf_counter() - start)
    return times[1:]


def time_plan(policy: Any, scene: dict[str, Any], repeats: int) -> dict[str, float]:
    import cv2

    from lerobot_videoglue.correspondence.object_plan import plan_object_motion
    from lerobot_videoglue.correspondence.rigid import solver_options

    c = policy.config
    frames = np.stack([cv2.resize(f, c.image_size[::-1], interpolation=cv2.INTER_AREA) for f in scene["frames"]])
    runs = []
    for seed in range(repeats):
        plan = plan_object_motion(frames, scene["depth"], scene["mask"], scene["camera_matrix"], policy.flow,
                                  num_points=c.num_points, fit=solver_options(c.fit_solver), rng=seed)
        runs.append(plan.timing.as_dict())
    return {k: statistics.median(r[k] for r in runs) for k in runs[0]}


def time_training(policy: Any, batch_size: int, steps: int) -> float:
    """Samples/s of forward + backward + Adam on random clips of the model's size (first step excluded)."""
    import torch

    c = policy.config
    device = next(policy.parameters()).device
    batch = {"observation.images.corner2": torch.rand(batch_size, c.num_frames, 3, *c.image_size, device=device),
             "task": ["Press a button"] * batch_size}
    policy.train()
    optimizer = torch.optim.Adam(policy.get_optim_params(), lr=1e-4)
    times = []
    for _ in range(steps + 1):
        start = time.perf_counter()
        loss, _ = policy.forward(batch)
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()
        if device.type == "cuda":
            torch.cuda.synchronize()
        times.append(time.perf_counter() - start)
    policy.eval()
    return batch_size / statistics.median(times[1:])


def run_config(name: str, device: str, full_ddpm: bool) -> dict[str, Any]:
    import torch

    from lerobot_videoglue.models.video_unet import count_parameters

    settings = tiny_config() if name == "tiny" else {}
    print(f"[{name} on {device}] building the policy and the oracle scene", flush=True)
    policy = make_policy(settings, device)
    size = policy.config.image_size[0]
    scene = oracle_scene(size)
    cpu_paper = name == "paper" and device == "cpu"
    ddim = time_sampling(policy, scene, 10, repeats=1 if cpu_paper else 3)
    row: dict[str, Any] = {
        "config": name, "device": device, "resolution": size,
        "unet_parameters": count_parameters(policy.model.generator.unet),
        "ddim10_s": statistics.median(ddim),
    }
    if cpu_paper and not full_ddpm:
        row["ddpm100_s"] = row["ddim10_s"] * 10
        row["ddpm100_extrapolated"] = True
    else:
        row["ddpm100_s"] = statistics.median(time_sampling(policy, scene, 100, repeats=1 if cpu_paper else 2))
        row["ddpm100_extrapolated"] = False
    print(f"[{name} on {device}] DDIM-10 {row['ddim10_s']:.2f} s, DDPM-100 {row['ddpm100_s']:.1f} s; flow and fits",
          flush=True)
    plan = time_plan(policy, scene, repeats=3)
    row.update({f"plan_{k}": v for k, v in plan.items()})
    row["total_ddim10_s"] = row["ddim10_s"] + plan["total_s"]
    row["total_ddpm100_s"] = row["ddpm100_s"] + plan["total_s"]
    batch = 8 if name == "tiny" else (16 if device == "cuda" else 2)
    row["train_batch"] = batch
    print(f"[{name} on {device}] training steps at batch {batch}", flush=True)
    row["train_samples_per_s"] = time_training(policy, batch, steps=3 if name == "tiny" or device == "cuda" else 1)
    del policy
    if device == "cuda":
        torch.cuda.empty_cache()
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--configs", default="tiny,paper")
    parser.add_argument("--full-ddpm", action="store_true", help="run the paper config's DDPM-100 on the CPU too")
    parser.add_argument("--threads", type=int, default=1, help="torch threads (on a shared CPU one thread is several "
                        "times faster than two: OpenMP threads spin-wait under contention)")
    parser.add_argument("--out", type=Path, default=Path("benchmarks/results/avdc_plan_time.json"))
    args = parser.parse_args()
    import torch

    import lerobot_policy_videoglue  # noqa: F401

    torch.set_num_threads(args.threads)
    devices = ["cpu"] + (["cuda"] if torch.cuda.is_available() else [])
    load_start = os.getloadavg()
    rows = [run_config(name, device, args.full_ddpm) for device in devices for name in args.configs.split(",")]
    print(f"{'config':<6} {'device':<6} {'size':>4} {'params':>8} {'DDIM-10 s':>10} {'DDPM-100 s':>11} "
          f"{'flow s':>7} {'fit s':>7} {'plan s':>7} {'total D10':>10} {'total D100':>11} {'train smp/s':>12}")
    for r in rows:
        mark = "*" if r["ddpm100_extrapolated"] else " "
        print(f"{r['config']:<6} {r['device']:<6} {r['resolution']:>4} {r['unet_parameters'] / 1e6:>7.2f}M "
              f"{r['ddim10_s']:>10.2f} {r['ddpm100_s']:>10.1f}{mark} {r['plan_flow_s']:>7.3f} {r['plan_fit_s']:>7.3f} "
              f"{r['plan_total_s']:>7.3f} {r['total_ddim10_s']:>10.2f} {r['total_ddpm100_s']:>11.1f} "
              f"{r['train_samples_per_s']:>12.2f}")
    print("* extrapolated: DDIM-10 seconds per step x 100")
    print(f"load {load_start[0]:.1f} -> {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    write_result(args.out, {"rows": rows, "threads": args.threads, "task": TASK}, load_start)


if __name__ == "__main__":
    main()
