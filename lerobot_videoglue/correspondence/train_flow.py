"""`videoglue-train-flow`: RAFT-small trained from scratch on Meta-World renders whose flow is exact.

    videoglue-train-flow --out outputs/flow [--pairs outputs/flow/pairs] [--seeds 4] [--steps 100000]
        [--batch-size 10] [--device cuda] [--init WEIGHTS] [--object-weight 1] [--both-ways] [--convex-upsampling]

It generates the training pairs first where they are missing (`flow_pairs`: every task but `HELD_OUT_TASKS`, the
fixed cameras, perturbed scenes; the held-out tasks' unperturbed scenes for validation), then trains, keeping
`<out>/checkpoint.pt` (model, optimizer, schedule, step, curve) every `--checkpoint-every` steps: rerun the same
command to continue a stopped run. `--both-ways` adds every video played backwards to training and validation (in
`train_both_ways/` and `val_both_ways/`): the backward pairs the plan's forward-backward check asks for. `--init`
starts from a weights file (a fine-tune) instead of random weights. `--convex-upsampling` replaces RAFT-small's
bilinear upsampling of its 1/8-grid flow by RAFT-large's learned convex upsampler (`flow.build_raft`), started as
bilinear upsampling so that `--init` weights without one start close to their output; the weights file holds it, the
learned backend builds the net that way. It writes `<out>/flow_weights.pt` (the model's
state dict in float16, what `make_flow_estimator("learned", weights=...)` loads; copy it to
`correspondence.flow.LEARNED_FLOW_WEIGHTS` to ship it), and `<out>/curve.json` (training loss, and the validation
end-point error on the object and on all moving pixels, at every `--eval-every` steps).

Recipe: RAFT's (Teed & Deng, 2020; its FlyingChairs stage): AdamW at 4e-4 with weight decay 1e-4 on a one-cycle
schedule, batch 10, 12 flow updates, the sequence loss (L1 of every update, weighted 0.8^(N - i)) over the pixels
with a known flow, gradients clipped at 1. One departure, for our scenes: a frame is about 95 % static background,
so the loss averages the moving pixels (flow > 0.5 px) and the static ones separately and adds the two halves; a
plain mean first teaches zero flow everywhere. `--object-weight` adds a third mean, over the object's pixels (what
AVDC tracks; the arm dominates the moving half), with that weight. Augmentation is photometric only (brightness,
contrast and saturation, the same for both frames; the camera never moves, so spatial augmentation would teach
motions the scenes cannot have).
"""

import argparse
import json
import logging
import os
import time
from dataclasses import asdict, dataclass, fields
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn
from tqdm import tqdm

from lerobot_videoglue.atomic_files import replace_atomically, write_json_atomic
from lerobot_videoglue.correspondence.flow import (
    CONVEX_MULTIPLIER,
    MASK_PREDICTOR_PREFIX,
    RAFT_MIN_SIDE,
    build_raft,
    raft_input,
)
from lerobot_videoglue.correspondence.flow_pairs import ScenePairs, generate_pairs, load_scene_pairs
from lerobot_videoglue.envs.metaworld_tasks import AVDC_TASKS, FIXED_CAMERAS, parse_cameras, parse_tasks, task_names

log = logging.getLogger(__name__)

# Validation tasks, never trained on; none of them is one of AVDC's tasks (the oracle run's) or the suite's
# (benchmarks/results/suite/suite.json; a test checks), where the learned flow is used.
HELD_OUT_TASKS: tuple[str, ...] = ("coffee-push-v3", "drawer-open-v3", "lever-pull-v3", "peg-insert-side-v3",
                                   "window-open-v3")
MOVING_PX = 0.5  # a pixel whose true flow is longer than this is "moving" (the loss's second half, the metric)
MAX_FLOW_PX = 400.0  # RAFT's: longer true flows are left out of the loss
WEIGHTS_FILE, CHECKPOINT_FILE, CURVE_FILE = "flow_weights.pt", "checkpoint.pt", "curve.json"
assert not set(HELD_OUT_TASKS) & set(AVDC_TASKS)


@dataclass
class FlowTrainConfig:
    """RAFT's FlyingChairs-stage recipe (see the module docstring); the CPU run sets fewer steps and a smaller batch."""

    steps: int = 100_000
    batch_size: int = 10
    lr: float = 4e-4
    weight_decay: float = 1e-4
    num_flow_updates: int = 12
    gamma: float = 0.8
    grad_clip: float = 1.0
    seed: int = 0
    eval_every: int = 500
    checkpoint_every: int = 250
    eval_pairs: int = 64  # validation pairs (the same ones every time)
    object_weight: float = 0.0  # weight of a third term: the mean error over the visible object pixels (0: off)
    convex_upsampling: bool = False  # RAFT-large's convex upsampler on RAFT-small (RAFT-small's own: bilinear)


def bilinear_upsampling_logits(factor: int = 8, floor: float = 1e-6) -> torch.Tensor:
    """(9 * factor^2,) convex-upsampler logits (before `CONVEX_MULTIPLIER` scales them, in torchvision's order:
    neighbour cell (3 x 3, row-major), then the pixel's row and column inside its cell) whose softmax weights are
    bilinear interpolation between cell centres (pixel-centre convention), `floor` standing in for a zero weight."""
    offset = (torch.arange(factor) + 0.5) / factor - 0.5  # a pixel's position from its cell's centre, in cells
    along = torch.stack([(-offset).clamp(min=0), 1 - offset.abs(), offset.clamp(min=0)])  # (3 neighbours, factor)
    weights = along[:, None, :, None] * along[None, :, None, :]  # (ky, kx, row, column)
    return torch.log(weights.clamp(min=floor)).flatten() / CONVEX_MULTIPLIER


def build_flow_net(convex_upsampling: bool = False) -> nn.Module:
    """torchvision's RAFT-small, randomly initialised (nothing is downloaded); with `convex_upsampling`, its convex
    upsampler starts as bilinear upsampling (`bilinear_upsampling_logits`, the last layer's weights zero), so that
    weights trained without it start close to their output."""
    net = build_raft("small", convex_upsampling=convex_upsampling)
    if convex_upsampling:
        last = net.mask_predictor.conv
        nn.init.zeros_(last.weight)
        with torch.no_grad():
            last.bias.copy_(bilinear_upsampling_logits())
    return net


def load_init(net: nn.Module, path: Path, device: str) -> None:
    """Load `path`'s weights into `net`; a net with a convex upsampler keeps its own when the file has none.

    Raises:
        ValueError: the file holds a convex upsampler the net lacks, or keys that do not fit the net.
    """
    state = {k: v.float() for k, v in torch.load(path, map_location=device, weights_only=True).items()}
    missing, unexpected = net.load_state_dict(state, strict=False)
    if any(k.startswith(MASK_PREDICTOR_PREFIX) for k in unexpected):
        raise ValueError(f"--init {path} has a convex upsampler: train with --convex-upsampling")
    if unexpected or any(not k.startswith(MASK_PREDICTOR_PREFIX) for k in missing):
        raise ValueError(f"--init {path} does not fit RAFT-small: missing {missing}, unexpected {unexpected}")


def sequence_loss(predictions: list[torch.Tensor], target: torch.Tensor, visible: torch.Tensor,
                  gamma: float, object_mask: torch.Tensor | None = None, object_weight: float = 0.0) -> torch.Tensor:
    """RAFT's sequence loss with the moving/static halves averaged separately (see the module docstring), plus
    `object_weight` times the mean over the visible object pixels when `object_mask` is given.

    Args:
        predictions: the N flow updates, each (B, 2, H, W) pixels; target: (B, 2, H, W); visible and object_mask:
            (B, H, W) bool.
    """
    speed = target.norm(dim=1)
    known = visible & (speed < MAX_FLOW_PX)
    parts = [(1.0, known & (speed > MOVING_PX)), (1.0, known & (speed <= MOVING_PX))]
    if object_mask is not None and object_weight:
        parts.append((object_weight, known & object_mask))
    total = target.new_zeros(())
    for i, flow in enumerate(predictions):
        error = (flow - target).abs().sum(dim=1)
        term = sum(weight * error[part].mean() for weight, part in parts if part.any())
        total = total + gamma ** (len(predictions) - 1 - i) * term
    return total


def end_point_errors(flow: np.ndarray, pairs: list[dict[str, np.ndarray]]) -> dict[str, float]:
    """Mean end-point error (px) of predicted flows (N, H, W, 2) on the visible object pixels and on every visible
    moving pixel of `pairs` (each with "flow", "visible", "object_mask")."""
    on_object, on_moving = [], []
    for predicted, pair in zip(flow, pairs, strict=True):
        error = np.linalg.norm(predicted - pair["flow"], axis=-1)
        on_object.append(error[pair["visible"] & pair["object_mask"]])
        on_moving.append(error[pair["visible"] & (np.linalg.norm(pair["flow"], axis=-1) > MOVING_PX)])
    return {"epe_object_px": float(np.concatenate(on_object).mean()),
            "epe_moving_px": float(np.concatenate(on_moving).mean())}


def flatten_pairs(scenes: list[ScenePairs]) -> list[dict[str, np.ndarray]]:
    """Every consecutive pair of every scene: frames (2, H, W, 3), flow (H, W, 2), visible and object_mask (H, W)."""
    return [{"frames": s.frames[i, k:k + 2], "flow": s.flows[i, k], "visible": s.visible[i, k],
             "object_mask": s.object_mask[i, k]}
            for s in scenes for i in range(len(s)) for k in range(s.flows.shape[1])]


def photometric_jitter(frames: torch.Tensor, generator: torch.Generator) -> torch.Tensor:
    """(B, 2, 3, H, W) in [-1, 1]: one random brightness, contrast and saturation per pair, both frames alike."""
    b = frames.shape[0]

    def draw(low: float, high: float) -> torch.Tensor:
        return (low + (high - low) * torch.rand(b, 1, 1, 1, 1, generator=generator)).to(frames.device)

    gray = frames.mean(dim=2, keepdim=True)
    frames = gray + draw(0.6, 1.4) * (frames - gray)  # saturation
    mean = frames.mean(dim=(1, 2, 3, 4), keepdim=True)
    frames = mean + draw(0.7, 1.3) * (frames - mean) + draw(-0.2, 0.2)  # contrast, brightness
    return frames.clamp(-1.0, 1.0)


def batch_tensors(pairs: list[dict[str, np.ndarray]], device: str) -> tuple[torch.Tensor, ...]:
    """Pairs -> frames (B, 2, 3, H, W) in [-1, 1], flow (B, 2, H, W), visible and object_mask (B, H, W) bool."""
    frames = torch.from_numpy(np.stack([p["frames"] for p in pairs])).to(device)
    b, t = frames.shape[:2]
    frames = raft_input(frames.flatten(0, 1)).unflatten(0, (b, t))
    flow = torch.from_numpy(np.stack([p["flow"] for p in pairs])).permute(0, 3, 1, 2).to(device)
    visible = torch.from_numpy(np.stack([p["visible"] for p in pairs])).to(device)
    object_mask = torch.from_numpy(np.stack([p["object_mask"] for p in pairs])).to(device)
    return frames, flow, visible, object_mask


@torch.no_grad()
def predict(net: nn.Module, pairs: list[dict[str, np.ndarray]], num_flow_updates: int, device: str,
            batch_size: int = 8) -> np.ndarray:
    """(N, H, W, 2) flows of the net (eval mode) on `pairs`."""
    was_training = net.training
    net.eval()
    out = []
    for start in range(0, len(pairs), batch_size):
        frames = batch_tensors(pairs[start:start + batch_size], device)[0]
        out.append(net(frames[:, 0], frames[:, 1], num_flow_updates=num_flow_updates)[-1].permute(0, 2, 3, 1).cpu())
    net.train(was_training)
    return torch.cat(out).numpy()


def train_flow(train: list[dict[str, np.ndarray]], val: list[dict[str, np.ndarray]], out: Path,
               config: FlowTrainConfig, device: str = "cpu", about: dict[str, Any] | None = None,
               init: Path | None = None) -> dict[str, Any]:
    """Train (or continue `<out>/checkpoint.pt`) and write the weights and the curve; returns the curve. `about`
    (the data the pairs came from) is recorded in the curve beside the config and the machine. `init`: a weights
    file (`flow_weights.pt`) to start from instead of random weights (a continuing checkpoint wins over it)."""
    out.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(config.seed)
    net = build_flow_net(config.convex_upsampling).to(device).train()
    if init is not None:
        load_init(net, init, device)
    optimizer = torch.optim.AdamW(net.parameters(), lr=config.lr, weight_decay=config.weight_decay, eps=1e-8)
    schedule = torch.optim.lr_scheduler.OneCycleLR(optimizer, config.lr, total_steps=config.steps + 100,
                                                   pct_start=0.05, cycle_momentum=False, anneal_strategy="linear")
    curve: dict[str, Any] = {"config": asdict(config), "data": about or {}, "init": str(init) if init else None,
                             "train": [], "eval": [],
                             "machine": {"cpu_count": os.cpu_count(), "device": device,
                                         "torch_threads": torch.get_num_threads()},
                             "load_average_start": os.getloadavg()}
    step = 0
    checkpoint = out / CHECKPOINT_FILE
    if checkpoint.is_file():
        state = torch.load(checkpoint, map_location=device, weights_only=True)
        net.load_state_dict(state["model"])
        optimizer.load_state_dict(state["optimizer"])
        schedule.load_state_dict(state["schedule"])
        step, curve = int(state["step"]), json.loads(state["curve"])
        log.info("continuing %s from step %d", checkpoint, step)
    val = val[:: max(1, len(val) // config.eval_pairs)][: config.eval_pairs]

    def save(final: bool) -> None:
        weights = {k: v.half() if v.is_floating_point() else v for k, v in net.state_dict().items()}
        _write_atomic(out / WEIGHTS_FILE, weights)
        write_json_atomic(out / CURVE_FILE, curve)
        if not final:
            _write_atomic(checkpoint, {"model": net.state_dict(), "optimizer": optimizer.state_dict(),
                                       "schedule": schedule.state_dict(), "step": step, "curve": json.dumps(curve)})

    bar = tqdm(total=config.steps, initial=step, desc="flow training", unit="step")
    started, losses = time.perf_counter(), []
    while step < config.steps:
        rng = np.random.default_rng([config.seed, step])  # the batch of a step does not depend on a resume
        batch = [train[i] for i in rng.choice(len(train), config.batch_size, replace=False)]
        frames, flow, visible, object_mask = batch_tensors(batch, device)
        frames = photometric_jitter(frames, torch.Generator().manual_seed(int(rng.integers(2**31))))
        predictions = net(frames[:, 0], frames[:, 1], num_flow_updates=config.num_flow_updates)
        loss = sequence_loss(predictions, flow, visible, config.gamma, object_mask, config.object_weight)
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        nn.utils.clip_grad_norm_(net.parameters(), config.grad_clip)
        optimizer.step()
        schedule.step()
        step += 1
        losses.append(loss.item())
        bar.update(1)
        if step % 50 == 0 or step == config.steps:
            curve["train"].append({"step": step, "loss": float(np.mean(losses)),
                                   "seconds": round(time.perf_counter() - started, 1)})
            bar.set_postfix(loss=f"{np.mean(losses):.3f}")
            losses = []
        if step % config.eval_every == 0 or step == config.steps:
            errors = end_point_errors(predict(net, val, config.num_flow_updates, device), val)
            curve["eval"].append({"step": step, **{k: round(v, 4) for k, v in errors.items()}})
            log.info("step %d: validation EPE %.3f px on the object, %.3f px on moving pixels", step,
                     errors["epe_object_px"], errors["epe_moving_px"])
        if step % config.checkpoint_every == 0 or step == config.steps:
            save(final=False)
    bar.close()
    curve["load_average_end"] = os.getloadavg()
    save(final=True)
    return curve


def _write_atomic(path: Path, payload: Any) -> None:
    replace_atomically(path, lambda tmp: torch.save(payload, tmp))


def load_pairs(folder: Path, tasks: list[str], seeds: list[int], cameras: list[str], image_size: int,
               perturb: bool, both_ways: bool = False) -> list[dict]:
    """Generate what is missing under `folder`, then read every task's pairs."""
    paths = generate_pairs(folder, tasks, seeds, image_size=image_size, cameras=cameras, perturb=perturb,
                           both_ways=both_ways)
    return flatten_pairs([load_scene_pairs(p) for p in paths])


def main(argv: list[str] | None = None) -> int:
    defaults = FlowTrainConfig()
    parser = argparse.ArgumentParser(prog="videoglue-train-flow", description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="weights, curve and checkpoint go here")
    parser.add_argument("--pairs", type=Path, help="training pairs folder (default: <out>/pairs)")
    parser.add_argument("--tasks", default="all", help="training tasks, a comma list (default: all but the held-out)")
    parser.add_argument("--seeds", type=int, default=4, help="env seeds per task and camera for training")
    parser.add_argument("--val-seeds", type=int, default=2, help="env seeds per held-out task and camera")
    parser.add_argument("--cameras", default=",".join(FIXED_CAMERAS), help="cameras fixed in the world, a comma list")
    parser.add_argument("--image-size", type=int, default=RAFT_MIN_SIDE, help=f"render size, >= {RAFT_MIN_SIDE}")
    parser.add_argument("--device", default="cuda" if torch.cuda.is_available() else "cpu")
    parser.add_argument("--threads", type=int, help="CPU threads for torch (default: torch's, every core)")
    parser.add_argument("--init", type=Path, help="a flow_weights.pt to start from (default: random weights)")
    parser.add_argument("--both-ways", action="store_true",
                        help="also train and validate on every video played backwards (its own pairs folders)")
    for field in fields(FlowTrainConfig):
        default = getattr(defaults, field.name)
        if isinstance(default, bool):
            parser.add_argument(f"--{field.name.replace('_', '-')}", action=argparse.BooleanOptionalAction,
                                default=default)
        else:
            parser.add_argument(f"--{field.name.replace('_', '-')}", type=type(default), default=default)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    config = FlowTrainConfig(**{f.name: getattr(args, f.name) for f in fields(FlowTrainConfig)})
    try:
        cameras = parse_cameras(args.cameras, "--cameras")
        train_tasks = [t for t in task_names() if t not in HELD_OUT_TASKS] if args.tasks == "all" else parse_tasks(
            args.tasks, "--tasks")
    except ValueError as err:
        parser.error(str(err))
    if not set(cameras) <= set(FIXED_CAMERAS):
        parser.error(f"--cameras: {sorted(set(cameras) - set(FIXED_CAMERAS))} move with the hand; use {FIXED_CAMERAS}")
    if args.image_size < RAFT_MIN_SIDE:
        parser.error(f"--image-size {args.image_size}: RAFT's correlation pyramid needs >= {RAFT_MIN_SIDE} pixels")
    if args.init is not None and not args.init.is_file():
        parser.error(f"--init {args.init}: no such weights file")
    if args.threads:
        torch.set_num_threads(args.threads)
    pairs = args.pairs or args.out / "pairs"
    if set(train_tasks) & set(HELD_OUT_TASKS):
        parser.error(f"--tasks: {sorted(set(train_tasks) & set(HELD_OUT_TASKS))} are held out for validation")
    ways = "_both_ways" if args.both_ways else ""
    train = load_pairs(pairs / f"train{ways}", train_tasks, list(range(args.seeds)), cameras, args.image_size,
                       perturb=True, both_ways=args.both_ways)
    val = load_pairs(pairs / f"val{ways}", list(HELD_OUT_TASKS), list(range(1000, 1000 + args.val_seeds)), cameras,
                     args.image_size, perturb=False, both_ways=args.both_ways)
    log.info("%d training pairs from %d tasks, %d validation pairs from %s", len(train), len(train_tasks),
             len(val), ", ".join(HELD_OUT_TASKS))
    about = {"train_tasks": train_tasks, "train_seeds": args.seeds, "train_pairs": len(train),
             "val_tasks": list(HELD_OUT_TASKS), "val_pairs": len(val), "cameras": cameras,
             "image_size": args.image_size, "both_ways": args.both_ways}
    curve = train_flow(train, val, args.out, config, args.device, about, args.init)
    last = curve["eval"][-1] if curve["eval"] else {}
    print(f"videoglue-train-flow: {config.steps} steps -> {args.out / WEIGHTS_FILE} (validation EPE "
          f"{last.get('epe_object_px', float('nan')):.3f} px on the object)")
    return 0
