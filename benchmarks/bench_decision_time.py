"""Seconds per VideoGlue high-level decision at K = 8: the K candidates generated in one sampler call and scored by
the progress classifier in one call, for the tiny and the paper configs of both modes (susie: one subgoal image,
unipi: a video plan), on the CPU and, when CUDA is present, on the GPU.

The policy is built from the config with random weights (the cost does not depend on them) and a random frame of
the env's size (tiny: 64, paper: 128 pixels); `select_action` after a reset makes one decision for one env, whose
generation + scoring time the policy records itself (`policy.last_decision.seconds`); the whole first step (the
decision, the low level's action and, in unipi, inverse dynamics over the chosen plan) is reported beside it.
The first call of each row warms up (text embedding, kernels) and is not counted (except in the extrapolated rows).

    PYTHONPATH=. python benchmarks/bench_decision_time.py [--rows susie/tiny,unipi/tiny,susie/paper,unipi/paper]
        [--repeats 3] [--smoke] [--out benchmarks/results/bench_decision_time.json]

On the CPU the paper configs' 50 DDIM steps would take minutes to hours per decision: there each decision is
timed with 1 and 2 sampling steps and extrapolated linearly to the config's steps (every DDIM step is one U-Net
forward over the K candidates; what does not depend on the steps, scoring included, is the intercept); the JSON
marks those rows. `--smoke`: the tiny configs, the weight-free hashed text encoder, one repeat (for the tests).
"""

import argparse
import json
import os
import statistics
import time
from pathlib import Path
from typing import Any

from benchmarks.common import REPO, print_table, write_result

CAMERA = "observation.images.corner2"
K = 8
IMAGE_SIZE = {"tiny": 64, "paper": 128}  # what apps/demo.py renders at each scale
INSTRUCTION = "open the door"
COLUMNS = [("mode", "mode", 6), ("config", "config", 6), ("device", "device", 6), ("image", "image", 5),
           ("generator params", "generator_params", 16), ("DDIM steps", "sampling_steps", 10),
           ("decision s", "decision_s_cell", 12), ("first step s", "first_step_s_cell", 13)]


def config_fields(mode: str, config: str) -> dict[str, Any]:
    """The policy section of configs/policy/videoglue_<mode>[_tiny].json, without its type."""
    name = f"videoglue_{mode}{'_tiny' if config == 'tiny' else ''}.json"
    fields = json.loads((REPO / "configs" / "policy" / name).read_text())["policy"]
    fields.pop("type")
    return fields


def make_policy(fields: dict[str, Any], size: int, device: str) -> Any:
    """A VideoGluePolicy with random weights reading one (3, size, size) camera and acting in 4 dimensions."""
    import draccus
    from lerobot.configs import FeatureType, PolicyFeature

    from lerobot_videoglue.policies.videoglue.configuration_videoglue import VideoGlueConfig
    from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGluePolicy

    config = draccus.decode(VideoGlueConfig, {**fields, "device": device, "num_candidates": K})
    config.input_features = {CAMERA: PolicyFeature(FeatureType.VISUAL, (3, size, size))}
    config.output_features = {"action": PolicyFeature(FeatureType.ACTION, (4,))}
    return VideoGluePolicy(config).to(device).eval()


def time_decisions(policy: Any, size: int, steps: int, repeats: int, warmup: bool = True
                   ) -> tuple[list[float], list[float]]:
    """(decision seconds, whole first-step seconds) of `repeats` decisions with `steps` sampling steps, after one
    uncounted decision if `warmup` (without it, the instruction is embedded beforehand)."""
    import torch

    policy.config.subgoal.sampling_steps = steps
    device = next(policy.parameters()).device
    batch = {CAMERA: torch.rand(1, 3, size, size, device=device), "task": [INSTRUCTION]}
    if not warmup:
        policy.text_encoder.encode([INSTRUCTION], device)
    decisions, first_steps = [], []
    for _ in range(repeats + int(warmup)):
        policy.reset()
        start = time.perf_counter()
        policy.select_action(batch)
        if device.type == "cuda":
            torch.cuda.synchronize()
        first_steps.append(time.perf_counter() - start)
        decisions.append(policy.last_decision.seconds)
    return decisions[int(warmup):], first_steps[int(warmup):]


def run_row(mode: str, config: str, device: str, repeats: int, smoke: bool) -> dict[str, Any]:
    import torch

    from lerobot_videoglue.models.video_unet import count_parameters

    fields = config_fields(mode, config)
    if smoke:
        fields["text_encoder"] = "hashed"
    size = IMAGE_SIZE[config]
    print(f"[{mode} {config} on {device}] building the policy", flush=True)
    policy = make_policy(fields, size, device)
    steps = policy.config.subgoal.sampling_steps
    row: dict[str, Any] = {"mode": mode, "config": config, "device": device, "image": size, "k": K,
                           "generator_params": count_parameters(policy.subgoal), "sampling_steps": steps}
    if config == "paper" and device == "cpu":
        # No warm-up decision here: one costs as much as a measured one (minutes in unipi).
        (d1, f1), (d2, f2) = (time_decisions(policy, size, n, repeats=1, warmup=False) for n in (1, 2))
        per_step, per_step_first = d2[0] - d1[0], f2[0] - f1[0]
        row.update(decision_s=d1[0] + (steps - 1) * per_step, first_step_s=f1[0] + (steps - 1) * per_step_first,
                   seconds_per_sampling_step=per_step, measured_steps=[1, 2], measured_decision_s=[d1[0], d2[0]],
                   extrapolated=True)
    else:
        decisions, first_steps = time_decisions(policy, size, steps, repeats)
        row.update(decision_s=statistics.median(decisions), first_step_s=statistics.median(first_steps),
                   decision_runs_s=decisions, extrapolated=False)
    mark = "*" if row["extrapolated"] else ""
    row["decision_s_cell"] = f"{row['decision_s']:.3g}{mark}"
    row["first_step_s_cell"] = f"{row['first_step_s']:.3g}{mark}"
    print(f"[{mode} {config} on {device}] {row['decision_s']:.3g} s per decision", flush=True)
    del policy
    if device == "cuda":
        torch.cuda.empty_cache()
    return row


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", default="susie/tiny,unipi/tiny,susie/paper,unipi/paper",
                        help="comma list of mode/config (configs: tiny, paper)")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1, help="torch threads on the CPU (one is faster on a shared "
                        "2-core machine: PyTorch's threads spin-wait under contention)")
    parser.add_argument("--smoke", action="store_true", help="the tiny rows only, hashed text, one repeat")
    parser.add_argument("--out", type=Path, default=Path("benchmarks/results/bench_decision_time.json"))
    args = parser.parse_args(argv)
    os.environ.setdefault("HF_HUB_OFFLINE", "1")
    import torch

    import lerobot_policy_videoglue  # noqa: F401

    torch.set_num_threads(args.threads)
    wanted = [tuple(row.split("/")) for row in args.rows.split(",")]
    if args.smoke:
        wanted = [(mode, config) for mode, config in wanted if config == "tiny"]
    repeats = 1 if args.smoke else args.repeats
    devices = ["cpu"] + (["cuda"] if torch.cuda.is_available() else [])
    load_start = os.getloadavg()
    rows = [run_row(mode, config, device, repeats, args.smoke) for device in devices for mode, config in wanted]
    print_table(f"Seconds per high-level decision, K = {K} (generation + scoring), one env", COLUMNS, rows)
    print("* extrapolated from 1 and 2 sampling steps to the config's steps")
    print(f"load {load_start[0]:.1f} -> {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores, {args.threads} thread(s)")
    for row in rows:
        del row["decision_s_cell"], row["first_step_s_cell"]
    write_result(args.out, {"rows": rows, "k": K, "threads": args.threads, "smoke": args.smoke,
                            "gpu": torch.cuda.get_device_name() if torch.cuda.is_available() else None}, load_start)


if __name__ == "__main__":
    main()
