"""Subgoal sampling speed: K candidates in one batched call vs K sequential calls, and ms per U-Net forward.

Part 1 draws K = 8 candidates for B = 1 conditioning input with DDIM-10 from the same model in the same process,
once as `sample(num_samples=8)` (8 rows per U-Net call) and once as 8 calls of `sample(num_samples=1)`; the two
are timed in alternation. Each case reports the fastest of its timed runs (the machine may be shared: other load
only ever adds time) and the median; the speedup uses the fastest runs. Part 2 times one U-Net forward of the
tiny config and of AVDC's Meta-World config (B = 1, T = 7), and of the tiny image model at B = 1, 2, 4, 8 (timed
in alternation) with a fitted cost model ms(B) = fixed + per_row * B, which bounds what batching K candidates
gains. Each row records peak memory, measured in one extra untimed run: on CPU the process's peak resident set
while it ran (sampled every 2 ms, MiB), on CUDA `torch.cuda.max_memory_allocated` (MiB). CUDA rows are added when
a GPU is visible (fp32 and bf16 autocast).

    python benchmarks/bench_sampling.py [--threads 2] [--repeats 7] [--skip-avdc-cpu] \
        [--out benchmarks/results/bench_sampling.json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager, nullcontext
from pathlib import Path

import torch

if __package__ in (None, ""):  # run as a script: the repository root makes `benchmarks.common` importable
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from benchmarks.common import print_table
from lerobot_videoglue.models.diffusion import GaussianDiffusion
from lerobot_videoglue.models.video_unet import VideoUNet, VideoUNetConfig, count_parameters

PAGE_MIB = os.sysconf("SC_PAGE_SIZE") / 2**20


def _rss_mib() -> float:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * PAGE_MIB


@contextmanager
def peak_memory(device: torch.device) -> Iterator[dict[str, float]]:
    """Yields a dict that holds 'peak_mib' once the block exits."""
    result: dict[str, float] = {}
    if device.type == "cuda":
        torch.cuda.synchronize(device)
        torch.cuda.reset_peak_memory_stats(device)
        yield result
        torch.cuda.synchronize(device)
        result["peak_mib"] = torch.cuda.max_memory_allocated(device) / 2**20
        return
    peak = [_rss_mib()]
    stop = threading.Event()

    def poll() -> None:
        while not stop.is_set():
            peak[0] = max(peak[0], _rss_mib())
            time.sleep(0.002)

    thread = threading.Thread(target=poll, daemon=True)
    thread.start()
    yield result
    stop.set()
    thread.join()
    result["peak_mib"] = max(peak[0], _rss_mib())


def _timed(fn: Callable[[], object], device: torch.device) -> float:
    if device.type == "cuda":
        torch.cuda.synchronize(device)
    start = time.perf_counter()
    fn()
    if device.type == "cuda":
        torch.cuda.synchronize(device)
    return (time.perf_counter() - start) * 1000


def _conditioning(config: VideoUNetConfig, b: int, size: int, device: torch.device) -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(0)
    length = 8
    return {
        "cond_frame": (torch.rand(b, config.cond_channels, size, size, generator=g) * 2 - 1).to(device),
        "text": torch.randn(b, length, config.cond_dim, generator=g).to(device),
        "text_mask": torch.ones(b, length, dtype=torch.bool, device=device),
    }


def _forward_inputs(
    config: VideoUNetConfig, b: int, size: int, device: torch.device
) -> tuple[torch.Tensor, torch.Tensor, dict[str, torch.Tensor]]:
    """(x_t, t, conditioning) for one U-Net forward of b rows at noise level t = 50."""
    g = torch.Generator().manual_seed(0)
    x = torch.randn(b, config.in_channels, config.num_frames, size, size, generator=g).to(device)
    return x, torch.full((b,), 50, device=device), _conditioning(config, b, size, device)


def bench_k_candidates(
    name: str,
    config: VideoUNetConfig,
    size: int,
    device: torch.device,
    repeats: int,
    k: int = 8,
    steps: int = 10,
    guidance: float | None = None,
    autocast: bool = False,
) -> dict[str, object]:
    model = VideoUNet(config).to(device).eval()
    diffusion = GaussianDiffusion().to(device)
    cond = _conditioning(config, 1, size, device)
    shape = (1, config.in_channels, config.num_frames, size, size)
    amp = torch.autocast(device.type, dtype=torch.bfloat16) if autocast else nullcontext()

    def batched() -> torch.Tensor:
        with amp:
            return diffusion.sample(model, shape, cond, steps=steps, num_samples=k, guidance_weight=guidance)

    def sequential() -> list[torch.Tensor]:
        with amp:
            return [diffusion.sample(model, shape, cond, steps=steps, guidance_weight=guidance) for _ in range(k)]

    batched()
    sequential()
    times: dict[str, list[float]] = {"batched": [], "sequential": []}
    memory: dict[str, float] = {}
    for _ in range(repeats):
        for label, fn in (("batched", batched), ("sequential", sequential)):
            times[label].append(_timed(fn, device))
    # Peak memory in separate runs: the resident-set poller's thread would otherwise share the GIL with timed runs.
    for label, fn in (("batched", batched), ("sequential", sequential)):
        with peak_memory(device) as mem:
            fn()
        memory[label] = mem["peak_mib"]
    batched_ms, sequential_ms = min(times["batched"]), min(times["sequential"])
    return {
        "case": name,
        "device": device.type,
        "dtype": "bf16-autocast" if autocast else "fp32",
        "frames": config.num_frames,
        "size": size,
        "k": k,
        "ddim_steps": steps,
        "guidance": guidance,
        "params": count_parameters(model),
        "batched_ms": round(batched_ms, 2),
        "sequential_ms": round(sequential_ms, 2),
        "speedup": round(sequential_ms / batched_ms, 2),
        "batched_median_ms": round(statistics.median(times["batched"]), 2),
        "sequential_median_ms": round(statistics.median(times["sequential"]), 2),
        "median_speedup": round(statistics.median(times["sequential"]) / statistics.median(times["batched"]), 2),
        "batched_peak_mib": round(memory["batched"], 1),
        "sequential_peak_mib": round(memory["sequential"], 1),
        "batched_runs_ms": [round(t, 2) for t in times["batched"]],
        "sequential_runs_ms": [round(t, 2) for t in times["sequential"]],
    }


def bench_forward(
    name: str,
    config: VideoUNetConfig,
    size: int,
    batch: int,
    device: torch.device,
    repeats: int,
    autocast: bool = False,
) -> dict[str, object]:
    model = VideoUNet(config).to(device).eval()
    x, t, cond = _forward_inputs(config, batch, size, device)
    amp = torch.autocast(device.type, dtype=torch.bfloat16) if autocast else nullcontext()

    def forward() -> torch.Tensor:
        with torch.no_grad(), amp:
            return model(x, t, **cond)

    forward()
    times = [_timed(forward, device) for _ in range(repeats)]
    with peak_memory(device) as mem:  # separate run: the poller thread stays out of the timings
        forward()
    return {
        "case": name,
        "device": device.type,
        "dtype": "bf16-autocast" if autocast else "fp32",
        "batch": batch,
        "frames": config.num_frames,
        "size": size,
        "params": count_parameters(model),
        "ms_per_forward": round(min(times), 2),
        "median_ms_per_forward": round(statistics.median(times), 2),
        "peak_mib": round(mem["peak_mib"], 1),
        "runs_ms": [round(t, 2) for t in times],
    }


def bench_batch_sweep(
    name: str,
    config: VideoUNetConfig,
    size: int,
    device: torch.device,
    repeats: int,
    batches: tuple[int, ...] = (1, 2, 4, 8),
) -> dict[str, object]:
    """Fastest forward time of one model at each batch size B, the sizes timed in alternation (so that load drifting
    on a shared machine hits all of them alike), and a least-squares fit ms(B) = fixed + per_row * B. Batching K
    candidates only saves the fixed part (per-call overhead), so k * ms(1) / ms(k) is the speedup a batched
    K-candidate sampler can reach over k sequential ones."""
    model = VideoUNet(config).to(device).eval()
    inputs = {b: _forward_inputs(config, b, size, device) for b in batches}

    def forward(b: int) -> Callable[[], torch.Tensor]:
        x, t, cond = inputs[b]
        return lambda: model(x, t, **cond)

    times: dict[int, list[float]] = {b: [] for b in batches}
    with torch.no_grad():
        for b in batches:
            forward(b)()
        for _ in range(repeats):
            for b in batches:
                times[b].append(_timed(forward(b), device))
    fastest = [min(times[b]) for b in batches]
    mean_b, mean_t = statistics.fmean(batches), statistics.fmean(fastest)
    per_row = sum((b - mean_b) * (t - mean_t) for b, t in zip(batches, fastest, strict=True)) / sum(
        (b - mean_b) ** 2 for b in batches
    )
    k = batches[-1]
    return {
        "case": name,
        "device": device.type,
        "size": size,
        "ms_by_batch": {b: round(t, 2) for b, t in zip(batches, fastest, strict=True)},
        "median_ms_by_batch": {b: round(statistics.median(times[b]), 2) for b in batches},
        "fixed_ms": round(mean_t - per_row * mean_b, 2),
        "per_row_ms": round(per_row, 2),
        "rows": k,
        "forward_speedup": round(k * fastest[0] / fastest[-1], 2),
    }


def print_tables(sampling: list[dict], forwards: list[dict], cost_model: dict) -> None:
    for rows in (sampling, forwards):
        for r in rows:
            r["hw"] = f"{r['size']}x{r['size']}"
    print_table(
        "K candidates, B=1, DDIM-10: one batched call vs K sequential calls (fastest run, ms)",
        [
            ("case", "case", 24),
            ("dev", "device", 5),
            ("dtype", "dtype", 13),
            ("T", "frames", 3),
            ("HxW", "hw", 7),
            ("batched", "batched_ms", 9),
            ("sequential", "sequential_ms", 10),
            ("speedup", "speedup", 7),
            ("median sp.", "median_speedup", 10),
            ("peak MiB b", "batched_peak_mib", 10),
            ("peak MiB s", "sequential_peak_mib", 10),
        ],
        sampling,
    )
    print_table(
        "One U-Net forward (ms)",
        [
            ("config", "case", 24),
            ("dev", "device", 5),
            ("dtype", "dtype", 13),
            ("params", "params", 11),
            ("B", "batch", 3),
            ("T", "frames", 3),
            ("HxW", "hw", 7),
            ("fastest", "ms_per_forward", 9),
            ("median", "median_ms_per_forward", 9),
            ("peak MiB", "peak_mib", 9),
        ],
        forwards,
    )
    print(
        f"\nCost model of one {cost_model['case']} forward on {cost_model['device']} (fastest ms by batch size "
        f"{cost_model['ms_by_batch']}): ms(B) = {cost_model['fixed_ms']} + {cost_model['per_row_ms']} * B; one "
        f"forward of {cost_model['rows']} rows is {cost_model['forward_speedup']}x faster than {cost_model['rows']} "
        "forwards of 1 row"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, default=2, help="torch intra-op threads on CPU")
    parser.add_argument("--repeats", type=int, default=7, help="timed runs per case (after one warm-up)")
    parser.add_argument("--avdc-repeats", type=int, default=3, help="timed AVDC forwards on CPU")
    parser.add_argument("--skip-avdc-cpu", action="store_true", help="skip the ~200M-parameter forward on CPU")
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "results" / "bench_sampling.json")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    load_at_start = os.getloadavg()

    cpu = torch.device("cpu")
    tiny_image = VideoUNetConfig.tiny(num_frames=1)
    tiny_video = VideoUNetConfig.tiny(num_frames=7)
    avdc = VideoUNetConfig.avdc_metaworld(num_frames=7)
    sampling = [
        bench_k_candidates("tiny T=1 (SuSIE mode)", tiny_image, 32, cpu, args.repeats),
        bench_k_candidates("tiny T=1 + CFG w=1", tiny_image, 32, cpu, args.repeats, guidance=1.0),
        bench_k_candidates("tiny T=7 (AVDC mode)", tiny_video, 32, cpu, args.repeats),
    ]
    cost_model = bench_batch_sweep("tiny T=1", tiny_image, 32, cpu, args.repeats * 4)
    forwards = [bench_forward("tiny T=7", tiny_video, 32, 1, cpu, args.repeats * 4)]
    if not args.skip_avdc_cpu:
        forwards.append(bench_forward("AVDC Meta-World T=7", avdc, 128, 1, cpu, args.avdc_repeats))

    if torch.cuda.is_available():
        gpu = torch.device("cuda")
        sampling += [
            bench_k_candidates("tiny T=1 (SuSIE mode)", tiny_image, 32, gpu, args.repeats),
            bench_k_candidates("AVDC Meta-World T=7", avdc, 128, gpu, args.repeats),
            bench_k_candidates("AVDC Meta-World T=7", avdc, 128, gpu, args.repeats, autocast=True),
        ]
        for autocast in (False, True):
            forwards += [
                bench_forward("tiny T=7", tiny_video, 32, 1, gpu, args.repeats * 4, autocast),
                bench_forward("AVDC Meta-World T=7", avdc, 128, 1, gpu, args.repeats * 4, autocast),
                bench_forward("AVDC Meta-World T=7", avdc, 128, 8, gpu, args.repeats, autocast),
            ]

    print_tables(sampling, forwards, cost_model)
    environment = {
        "torch": torch.__version__,
        "python": platform.python_version(),
        "cpu": platform.processor() or platform.machine(),
        "cpu_count": os.cpu_count(),
        "threads": args.threads,
        "load_average_at_start": load_at_start,
        "load_average_at_end": os.getloadavg(),
        "gpu": torch.cuda.get_device_name() if torch.cuda.is_available() else None,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(
        json.dumps(
            {"environment": environment, "sampling": sampling, "forward": forwards, "cpu_cost_model": cost_model},
            indent=1,
        )
    )
    print(f"\nwrote {args.out}")


if __name__ == "__main__":
    main()
