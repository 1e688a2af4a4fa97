"""Where the subgoal generator's grain comes from: the sampler, its settings, or an undertrained model.

The tiny config's subgoal generator (`configs/policy/videoglue_susie_tiny.json`) trains on the suite's demos in
memory through `VideoGlueSubgoalPolicy.forward` (`lowlevel_fit.train_part`: the loss, EMA and optimiser that
`lerobot-train` uses), each task's last demo held out. Every `--eval-every` steps it samples K candidates for
`EVAL_FRAMES` fixed held-out frames at each DDIM step count of `--sampling-steps`, with the EMA weights (as it acts),
and scores them against the true frame `horizon` steps ahead, at the generator's resolution:

- roughness: the mean absolute difference of vertically adjacent pixels (in [0, 1]), beside the true frames' own
  (a sample noisier than a camera frame scores above it);
- PSNR (dB) and SSIM against the true future frame (`benchmarks.image_metrics`);
- diversity: the mean absolute difference between two candidates of one frame (0-255);
- beside them, the same scores of the current frame itself taken as the prediction (`copy_current`): a generator
  that predicts the future beats it, one that copies its input does not.

A sampler that converges gets cleaner with more steps on a trained model (the diffusion core's tests check it
against diffusers and an exact denoiser); if more steps make samples rougher only early in training and not later,
the grain is the model's.

    PYTHONPATH=. python benchmarks/generator_quality.py [--steps 8000] [--eval-every 2000]
        [--sampling-steps 5,10,20,50] [--candidates 4] [--demos outputs/suite/cpu/demos/demos]
        [--out benchmarks/results/generator_quality.json] [--work outputs/bench/generator_quality]
"""

import argparse
import os
import time
from collections.abc import Sequence
from dataclasses import asdict
from typing import Any

import numpy as np
import torch

from benchmarks.common import print_table, write_result
from benchmarks.image_metrics import psnr, ssim
from benchmarks.lowlevel_fit import (
    RESUME_SUFFIX,
    Demos,
    add_training_arguments,
    lerobot_batch,
    load_demos,
    make_part_policy,
    split,
    start_run,
    train_part,
)

EVAL_FRAMES = 24  # fixed held-out frames the samples are scored on


def roughness(images: np.ndarray) -> float:
    """Mean absolute difference of vertically adjacent pixels of (..., H, W, C) images in [0, 255], in [0, 1]."""
    x = images.astype(np.float64) / 255.0
    return float(np.abs(np.diff(x, axis=-3)).mean())


def diversity(candidates: np.ndarray) -> float:
    """Mean absolute difference (0-255) over every pair of the K candidates (K, H, W, C) of one frame; 0 for K < 2."""
    k = len(candidates)
    x = candidates.astype(np.float64)
    pairs = [np.abs(x[i] - x[j]).mean() for i in range(k) for j in range(i + 1, k)]
    return float(np.mean(pairs)) if pairs else 0.0


def to_uint8(images: torch.Tensor) -> np.ndarray:
    """(..., 3, H, W) in [0, 1] -> (..., H, W, 3) uint8."""
    return (images.clamp(0, 1) * 255).round().to(torch.uint8).movedim(-3, -1).numpy()


def score(candidates: np.ndarray, truth: np.ndarray) -> dict[str, float]:
    """Candidates (N, K, H, W, 3) and true future frames (N, H, W, 3), uint8: every metric, averaged."""
    return {"roughness": roughness(candidates),
            "psnr_db": float(np.mean([psnr(c, t) for cs, t in zip(candidates, truth, strict=True) for c in cs])),
            "ssim": float(np.mean([ssim(c, t) for cs, t in zip(candidates, truth, strict=True) for c in cs])),
            "diversity": float(np.mean([diversity(cs) for cs in candidates]))}


def held_out_pairs(policy: Any, demos: Demos, rows: torch.Tensor) -> tuple[dict[str, Any], np.ndarray]:
    """The rows' batch (current frames at offset 0 and `horizon`, tasks) and their true future frames (N, h, w, 3)
    uint8 at the generator's resolution."""
    from lerobot_videoglue.policies.resize import resize

    part = policy.subgoal
    batch = lerobot_batch(demos, rows, [0, part.config.horizon], [0])
    return batch, to_uint8(resize(batch[demos.camera_key][:, 1], part.image_size))


def copy_current(policy: Any, demos: Demos, rows: torch.Tensor) -> dict[str, float]:
    """The scores of each current frame taken as its own prediction (one candidate), at the generator's resolution."""
    from lerobot_videoglue.policies.resize import resize

    batch, truth = held_out_pairs(policy, demos, rows)
    current = to_uint8(resize(batch[demos.camera_key][:, 0], policy.subgoal.image_size))
    return score(current[:, None], truth)


def sample_quality(policy: Any, demos: Demos, rows: torch.Tensor, sampling_steps: Sequence[int], candidates: int,
                   seed: int) -> dict[str, Any]:
    """The candidates' metrics at each DDIM step count, and the true future frames' roughness."""
    part = policy.subgoal
    batch, truth = held_out_pairs(policy, demos, rows)
    frames = batch[demos.camera_key]
    out: dict[str, Any] = {"true_roughness": roughness(truth), "by_sampling_steps": {}}
    default = part.config.sampling_steps
    try:
        for steps in sampling_steps:
            part.config.sampling_steps = steps
            generator = torch.Generator().manual_seed(seed)
            samples = part.sample(frames[:, 0], batch["task"], candidates, generator=generator)  # (N, K, 3, 1, h, w)
            out["by_sampling_steps"][str(steps)] = score(to_uint8(samples[:, :, :, 0]), truth)
    finally:
        part.config.sampling_steps = default
    return out


def eval_rows(demos: Demos, held: torch.Tensor, horizon: int, count: int) -> torch.Tensor:
    """`count` held-out rows, evenly spread, whose frame `horizon` steps ahead is in the same episode."""
    usable = held[held + horizon <= demos.last[held]]
    if len(usable) == 0:
        raise SystemExit(f"no held-out frame has one {horizon} steps ahead in its episode: longer demos needed")
    return usable[torch.linspace(0, len(usable) - 1, min(count, len(usable))).round().long()]


def main(argv: Sequence[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sampling-steps", default="5,10,20,50", help="DDIM step counts, comma list")
    parser.add_argument("--candidates", type=int, default=4, help="K samples per frame")
    add_training_arguments(parser, "generator_quality", 8000, 2000, "subgoal.lr=0.001")
    args = parser.parse_args(argv)
    sampling_steps = [int(s) for s in args.sampling_steps.split(",")]
    start_run()

    load_start, t0 = os.getloadavg(), time.perf_counter()
    demos = load_demos(args.demos)
    train_rows, held_rows = split(demos)
    policy = make_part_policy("videoglue_subgoal", demos, args.seed, args.overrides)
    rows = eval_rows(demos, held_rows, policy.subgoal.config.horizon, EVAL_FRAMES)

    def evaluate(trained: Any) -> dict[str, Any]:
        return sample_quality(trained, demos, rows, sampling_steps, args.candidates, args.seed)

    curve = train_part(policy, demos, train_rows, args.steps, args.eval_every, args.batch_size, args.seed, evaluate,
                       "subgoal", resume=args.work / f"subgoal{RESUME_SUFFIX}")
    policy.save_pretrained(args.work / "subgoal")
    table = [{"step": point["step"], "loss": f"{point['loss']:.3f}", "ddim": steps,
              **{k: f"{v:.3f}" for k, v in metrics.items()}, "true": f"{point['true_roughness']:.3f}"}
             for point in curve for steps, metrics in point["by_sampling_steps"].items()]
    baseline = copy_current(policy, demos, rows)
    table.append({"step": "copy", "loss": "-", "ddim": "-", **{k: f"{v:.3f}" for k, v in baseline.items()},
                  "true": table[-1]["true"] if table else "-"})
    print_table("subgoal candidates against the true future frame (held-out demos; copy: the current frame)",
                [("step", "step", 6), ("loss", "loss", 7), ("DDIM", "ddim", 5), ("rough", "roughness", 7),
                 ("true rough", "true", 11), ("PSNR", "psnr_db", 7), ("SSIM", "ssim", 6),
                 ("diversity", "diversity", 10)], table)
    result = {"demos": str(args.demos), "episodes": int(demos.episode.unique().numel()),
              "eval_frames": len(rows), "candidates": args.candidates, "sampling_steps": sampling_steps,
              "steps": args.steps, "batch_size": args.batch_size, "seed": args.seed, "overrides": args.overrides,
              "subgoal": asdict(policy.config.subgoal), "copy_current": baseline,
              "curve": curve, "model": str(args.work / "subgoal"),
              "total_wall_s": round(time.perf_counter() - t0, 1)}
    write_result(args.out, result, load_start)
    return result


if __name__ == "__main__":
    main()
