"""The video U-Net's temporal conv under CPU bf16 autocast: autocast's own bf16 Conv3d kernel vs `temporal_conv`
(float32 inside autocast), timed in alternation in one run, with each one's weight-gradient error against float64.

Part 1 times one forward + backward of the (3, 1, 1) conv on the shapes the tiny and AVDC U-Nets give it (and
the T = 2, 64-channel one where oneDNN's bf16 kernel breaks); part 2 one training step (forward + backward) of the
tiny video U-Net at two shapes with autocast's bf16 temporal kernel, with ours, and in plain float32. Each case
reports the fastest of its runs and the ratio of the two (layer: bf16-kernel / ours, above 1: ours is faster;
U-Net: ours / bf16-kernel, the step's cost of the fix).

    python benchmarks/bench_temporal_conv.py [--threads 2] [--repeats 7] \
        [--out benchmarks/results/bench_temporal_conv.json]
"""

import argparse
import os
import platform
import sys
import time
from collections.abc import Callable
from pathlib import Path

import torch

if __package__ in (None, ""):  # run as a script: the repository root makes `benchmarks.common` importable
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from benchmarks.common import print_table, write_result
from lerobot_videoglue.models import video_unet
from lerobot_videoglue.models.video_unet import FactorizedConv3d, VideoUNet, VideoUNetConfig, temporal_conv

LAYER_SHAPES = ((2, 64, 2, 8, 8), (16, 32, 6, 32, 32), (8, 64, 8, 32, 32), (1, 128, 8, 64, 64))


def _fastest_ms(fn: Callable[[], object], repeats: int) -> list[float]:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append((time.perf_counter() - start) * 1000)
    return times


def _layer_case(shape: tuple[int, ...], repeats: int) -> dict[str, object]:
    torch.manual_seed(0)
    conv = FactorizedConv3d(shape[1], shape[1]).temporal
    torch.nn.init.normal_(conv.weight, std=0.1)
    x = torch.randn(*shape)
    conv.double()(x.double()).square().mean().backward()
    exact = conv.weight.grad.clone()
    conv.float()
    ways = {"bf16_kernel": lambda: conv(x), "ours": lambda: temporal_conv(conv, x)}

    def step(way: str) -> torch.Tensor:
        conv.zero_grad()
        with torch.autocast("cpu", dtype=torch.bfloat16):
            y = ways[way]()
        y.float().square().mean().backward()
        return conv.weight.grad

    row: dict[str, object] = {"shape": "x".join(map(str, shape))}
    times: dict[str, list[float]] = {way: [] for way in ways}
    for way in ways:
        grad = step(way).double()
        error = float((grad - exact).norm() / exact.norm()) if torch.isfinite(grad).all() else float("inf")
        row[f"{way}_grad_error"] = float(f"{error:.3g}")
    for _ in range(repeats):
        for way in ways:
            times[way] += _fastest_ms(lambda w=way: step(w), 1)
    row.update({f"{way}_ms": round(min(t), 3) for way, t in times.items()})
    row["ratio"] = round(min(times["bf16_kernel"]) / min(times["ours"]), 3)
    return row


UNET_CASES = ((6, 32, 16), (7, 64, 4))  # (frames, image side, batch): the tiny UniPi plan, an AVDC-like clip


def _unet_case(frames: int, size: int, batch: int, repeats: int) -> dict[str, object]:
    """One training step of the tiny U-Net, three ways in alternation: bf16 autocast with autocast's own bf16
    temporal kernel (the broken one, timed for its cost only), bf16 autocast with `temporal_conv` (ours), fp32."""
    torch.manual_seed(0)
    config = VideoUNetConfig.tiny(num_frames=frames, cond_drop_prob=0.0)
    model = VideoUNet(config).train()
    g = torch.Generator().manual_seed(0)
    inputs = {"x": torch.randn(batch, config.in_channels, frames, size, size, generator=g),
              "t": torch.full((batch,), 50),
              "cond_frame": torch.randn(batch, config.cond_channels, size, size, generator=g),
              "text": torch.randn(batch, 5, config.cond_dim, generator=g)}
    ours = video_unet.temporal_conv
    ways = {"bf16_kernel": (True, lambda conv, x: conv(x)), "ours": (True, ours), "fp32": (False, ours)}

    def step(way: str) -> None:
        autocast, temporal = ways[way]
        video_unet.temporal_conv = temporal  # FactorizedConv3d.forward looks it up in the module at call time
        try:
            model.zero_grad()
            with torch.autocast("cpu", dtype=torch.bfloat16, enabled=autocast):
                out = model(**inputs)
            out.float().square().mean().backward()
        finally:
            video_unet.temporal_conv = ours

    times: dict[str, list[float]] = {way: [] for way in ways}
    for way in ways:
        step(way)
    for _ in range(repeats):
        for way in ways:
            times[way] += _fastest_ms(lambda w=way: step(w), 1)
    row: dict[str, object] = {"case": f"T={frames} {size}x{size} B={batch}"}
    row.update({f"{way}_ms": round(min(t), 1) for way, t in times.items()})
    row["ours_over_bf16_kernel"] = round(min(times["ours"]) / min(times["bf16_kernel"]), 3)
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--out", type=Path, default=Path("benchmarks/results/bench_temporal_conv.json"))
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    load = os.getloadavg()
    layers = [_layer_case(shape, args.repeats) for shape in LAYER_SHAPES]
    print_table("temporal conv, forward + backward under bf16 autocast (ms, fastest run)",
                [("shape", "shape", 18), ("bf16 kernel", "bf16_kernel_ms", 12), ("ours", "ours_ms", 8),
                 ("ratio", "ratio", 6), ("bf16 grad err", "bf16_kernel_grad_error", 14),
                 ("ours grad err", "ours_grad_error", 14)], layers)
    unet = [_unet_case(*case, args.repeats) for case in UNET_CASES]
    print_table("tiny U-Net training step (ms, fastest run)",
                [("case", "case", 20), ("bf16 kernel", "bf16_kernel_ms", 12), ("ours", "ours_ms", 8),
                 ("fp32", "fp32_ms", 8), ("ours / bf16 kernel", "ours_over_bf16_kernel", 20)], unet)
    environment = {"torch": torch.__version__, "python": platform.python_version(), "threads": args.threads,
                   "cpu_capability": torch.backends.cpu.get_cpu_capability(), "machine": platform.machine(),
                   "commit": os.popen("git rev-parse --short HEAD").read().strip()}
    write_result(args.out, {"environment": environment, "layers": layers, "unet_steps": unet}, load)


if __name__ == "__main__":
    main()
