"""Optical flow between consecutive frames of a video, behind one interface.

A `FlowEstimator` maps frames (T, H, W, 3) uint8 RGB to flows (T-1, H, W, 2) float32 in pixels: flows[k][v, u]
is where pixel (u, v) of frame k moves in frame k+1, as (du, dv) with u to the right and v down.

Backends (`make_flow_estimator(name, **options)`):
    "dis"        OpenCV's DIS (default), a preset plus optional overrides of its parameters.
    "farneback"  OpenCV's Farneback.
    "raft"       torchvision's RAFT (small or large); needs a weights file, since nothing is downloaded here.
    "learned"    RAFT-small trained from scratch on Meta-World renders with exact flow (`videoglue-train-flow`);
                 loads the shipped `LEARNED_FLOW_WEIGHTS` unless given `weights` (upsampled bilinearly, or with
                 RAFT's convex upsampler when the weights hold one: `build_raft`); `refine="dis"` starts DIS
                 (the AVDC policy's settings) from its flow, at full resolution (`dis_refinement`).
Every backend takes `upsample`: the AVDC trick of computing flow on frames resized by that factor (the reference
resized its 128x128 / 320x240 frames to 640x480 for GMFlow), then resizing the flow back and scaling it.
`rigid_flow` computes the true flow of a scene of rigid bodies from depth and their motions (diagnostics, tests,
the learned backend's training data), `visible_after_motion` which of its pixels the next frame still shows.
"""

from collections.abc import Callable
from dataclasses import dataclass
from itertools import pairwise
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal, Protocol, get_args, runtime_checkable

import cv2
import numpy as np

from lerobot_videoglue.camera import backproject, project

if TYPE_CHECKING:
    import torch

FlowBackend = Literal["dis", "farneback", "raft", "learned"]
FLOW_BACKENDS: tuple[str, ...] = get_args(FlowBackend)
DEFAULT_FLOW_BACKEND: FlowBackend = "dis"
RAFT_MIN_SIDE = 128
RAFT_SMALL_HIDDEN = 96  # RAFT-small's update block hidden state: what a convex upsampler reads
CONVEX_HIDDEN = 256  # RAFT-large's mask predictor width (torchvision's `_raft`)
CONVEX_MULTIPLIER = 0.25  # RAFT's scaling of the mask predictor's logits (it damps that branch's gradients)
MASK_PREDICTOR_PREFIX = "mask_predictor."  # state dict keys of a convex upsampler
LEARNED_FLOW_WEIGHTS = Path(__file__).parent / "weights" / "raft_small_metaworld.pt"
DISPreset = Literal["ultrafast", "fast", "medium"]
_DIS_PRESETS = {
    "ultrafast": cv2.DISOPTICAL_FLOW_PRESET_ULTRAFAST,
    "fast": cv2.DISOPTICAL_FLOW_PRESET_FAST,
    "medium": cv2.DISOPTICAL_FLOW_PRESET_MEDIUM,
}
# DIS tuned for small, fast objects (the oracle run's choice, benchmarks/avdc_oracle.py "dis-tuned"): small dense
# patches, refined down to full resolution; the AVDC policy's default flow, on frames upsampled 4x.
DIS_SMALL_OBJECTS: dict[str, int] = {"patch_size": 4, "patch_stride": 1, "finest_scale": 0,
                                     "gradient_descent_iterations": 50}
AVDC_FLOW_OPTIONS: dict[str, Any] = {"preset": "medium", "upsample": 4.0, **DIS_SMALL_OBJECTS}
FlowRefinement = Literal["dis"]
PairRefinement = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]  # frames a, b and a flow -> a better flow


@runtime_checkable
class FlowEstimator(Protocol):
    """Frames (T, H, W, 3) uint8 RGB, T >= 2 -> flows (T-1, H, W, 2) float32, pixels (see the module docstring)."""

    name: str

    def __call__(self, frames: np.ndarray) -> np.ndarray: ...


def check_frames(frames: np.ndarray) -> np.ndarray:
    """Validate a (T, H, W, 3) uint8 video with T >= 2 and return it as a contiguous array."""
    frames = np.asarray(frames)
    if frames.ndim != 4 or frames.shape[-1] != 3 or frames.shape[0] < 2:
        raise ValueError(f"flow needs frames of shape (T >= 2, H, W, 3), got {frames.shape}")
    if frames.dtype != np.uint8:
        raise ValueError(f"flow needs uint8 RGB frames, got {frames.dtype}")
    return np.ascontiguousarray(frames)


def resize_flow(flow: np.ndarray, size_hw: tuple[int, int]) -> np.ndarray:
    """Resize a flow field (H, W, 2) or a stack (T, H, W, 2) to `size_hw` and scale its vectors to the new pixels."""
    if flow.ndim == 4:
        return np.stack([resize_flow(f, size_hw) for f in flow])
    h, w = flow.shape[:2]
    h2, w2 = size_hw
    if (h, w) == (h2, w2):
        return flow.astype(np.float32, copy=False)
    resized = cv2.resize(flow, (w2, h2), interpolation=cv2.INTER_LINEAR)
    return (resized * np.array([w2 / w, h2 / h])).astype(np.float32)


@dataclass
class _PairwiseFlow:
    """A flow backend that runs one frame pair at a time, on frames optionally upsampled by `upsample`."""

    name: str
    pair: Callable[[np.ndarray, np.ndarray], np.ndarray]  # two (H, W, 3) uint8 frames -> (H, W, 2) float32
    upsample: float = 1.0

    def __call__(self, frames: np.ndarray) -> np.ndarray:
        frames = check_frames(frames)
        h, w = frames.shape[1:3]
        if self.upsample != 1.0:
            size = (round(w * self.upsample), round(h * self.upsample))
            frames = np.stack([cv2.resize(f, size, interpolation=cv2.INTER_LINEAR) for f in frames])
        flows = np.stack([self.pair(a, b) for a, b in pairwise(frames)])
        return resize_flow(flows, (h, w))


def dis_flow(
    preset: DISPreset = "medium", upsample: float = 1.0, patch_size: int | None = None, patch_stride: int | None = None,
    finest_scale: int | None = None, gradient_descent_iterations: int | None = None,
    variational_refinement_iterations: int | None = None,
) -> FlowEstimator:
    """OpenCV DIS flow: a preset ('ultrafast', 'fast', 'medium'), each parameter given overriding the preset's.

    Args:
        upsample: compute flow on frames resized by this factor (>= 1 helps small, fast objects).
        patch_size, patch_stride: pixels (of the upsampled frame); smaller follows small objects.
        finest_scale: the pyramid level where refinement stops (0 = full resolution).
        gradient_descent_iterations, variational_refinement_iterations: per-level iteration counts.
    """
    if upsample <= 0:
        raise ValueError(f"`upsample` must be positive, got {upsample}")
    dis = _dis(preset, patch_size=patch_size, patch_stride=patch_stride, finest_scale=finest_scale,
               gradient_descent_iterations=gradient_descent_iterations,
               variational_refinement_iterations=variational_refinement_iterations)

    def pair(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        gray_a, gray_b = (cv2.cvtColor(x, cv2.COLOR_RGB2GRAY) for x in (a, b))
        return dis.calc(gray_a, gray_b, None)  # float32

    return _PairwiseFlow(f"dis-{preset}", pair, upsample)


def _dis(preset: DISPreset, **overrides: int | None) -> "cv2.DISOpticalFlow":
    """OpenCV's DIS with a preset, each override given (a `dis_flow` parameter name) replacing the preset's."""
    if preset not in _DIS_PRESETS:
        raise ValueError(f"DIS preset must be one of {sorted(_DIS_PRESETS)}, got {preset!r}")
    dis = cv2.DISOpticalFlow_create(_DIS_PRESETS[preset])
    for name, value in overrides.items():
        if value is not None:
            getattr(dis, "set" + name.title().replace("_", ""))(int(value))
    return dis


def dis_refinement(upsample: float = AVDC_FLOW_OPTIONS["upsample"]) -> PairRefinement:
    """A refinement `(a, b, flow) -> flow` of one pair's flow ((H, W, 3) uint8 frames, (H, W, 2) float32 pixels):
    DIS with the AVDC policy's settings (`AVDC_FLOW_OPTIONS`: on frames resized by `upsample`, patches refined down
    to full resolution) started from `flow` instead of from zero. A flow network's output is smooth over its coarse
    grid; DIS's patches at every pixel put the edges of small objects back, and the start carries DIS past motions
    its pyramid loses from zero."""
    if upsample <= 0:
        raise ValueError(f"`upsample` must be positive, got {upsample}")
    dis = _dis(AVDC_FLOW_OPTIONS["preset"], **DIS_SMALL_OBJECTS)

    def refine(a: np.ndarray, b: np.ndarray, flow: np.ndarray) -> np.ndarray:
        h, w = a.shape[:2]
        big_h, big_w = round(h * upsample), round(w * upsample)
        gray_a, gray_b = (cv2.resize(cv2.cvtColor(x, cv2.COLOR_RGB2GRAY), (big_w, big_h),
                                     interpolation=cv2.INTER_LINEAR) for x in (a, b))
        start = np.ascontiguousarray(resize_flow(flow, (big_h, big_w)))
        return resize_flow(dis.calc(gray_a, gray_b, start), (h, w))

    return refine


_REFINEMENTS: dict[str, Callable[[], PairRefinement]] = {"dis": dis_refinement}


def farneback_flow(
    upsample: float = 1.0, pyr_scale: float = 0.5, levels: int = 3, winsize: int = 15, iterations: int = 3,
    poly_n: int = 5, poly_sigma: float = 1.2,
) -> FlowEstimator:
    """OpenCV Farneback flow with its usual parameters (winsize in pixels of the upsampled frame)."""
    if upsample <= 0:
        raise ValueError(f"`upsample` must be positive, got {upsample}")

    def pair(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        gray_a, gray_b = (cv2.cvtColor(x, cv2.COLOR_RGB2GRAY) for x in (a, b))
        return cv2.calcOpticalFlowFarneback(gray_a, gray_b, None, pyr_scale, levels, winsize, iterations, poly_n,
                                            poly_sigma, 0)  # float32

    return _PairwiseFlow("farneback", pair, upsample)


def raft_flow(
    weights: str | Path | None = None, model: Literal["small", "large"] = "small", upsample: float = 1.0,
    num_flow_updates: int = 12, device: str = "cpu", refine: FlowRefinement | None = None,
) -> FlowEstimator:
    """torchvision RAFT with weights from a local file (a state dict, e.g. torchvision's `raft_small` weights file).

    Frames smaller than 128 pixels are resized up to it (RAFT's correlation pyramid needs that much), then padded
    to a multiple of 8 by repeating the last row and column. Weights saved from GPU tensors load on the CPU first;
    RAFT-small weights with a convex upsampler (`MASK_PREDICTOR_PREFIX` keys) build the net with it.
    Nothing is downloaded: without `weights` this raises. `refine="dis"`: each pair's flow, at the frames' own size,
    is the start of `dis_refinement`.

    Raises:
        ValueError: no weights given, an unknown model or refinement.
        FileNotFoundError: the weights file does not exist.
    """
    if refine is not None and refine not in _REFINEMENTS:
        raise ValueError(f"flow refinement must be one of {sorted(_REFINEMENTS)} or None, got {refine!r}")
    if weights is None:
        raise ValueError(
            "the 'raft' flow backend needs `weights`: a local file with torchvision's RAFT state dict "
            "(torchvision.models.optical_flow.Raft_Small_Weights / Raft_Large_Weights); nothing can be downloaded "
            "here. Use the 'dis' backend otherwise."
        )
    if model not in ("small", "large"):
        raise ValueError(f"RAFT model must be 'small' or 'large', got {model!r}")
    path = Path(weights)
    if not path.is_file():
        raise FileNotFoundError(f"RAFT weights file not found: {path}")
    import torch

    state = torch.load(path, map_location="cpu", weights_only=True)
    net = build_raft(model, convex_upsampling=any(k.startswith(MASK_PREDICTOR_PREFIX) for k in state))
    net.load_state_dict(state)
    net = net.eval().to(device)
    refinement = _REFINEMENTS[refine]() if refine is not None else None

    def pair(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        h, w = a.shape[:2]
        scale = max(1.0, RAFT_MIN_SIDE / min(h, w))  # RAFT's correlation pyramid needs >= 128 pixels
        size = (round(w * scale), round(h * scale))
        big_a, big_b = (cv2.resize(x, size, interpolation=cv2.INTER_LINEAR) if scale > 1.0 else x for x in (a, b))
        x = raft_input(torch.from_numpy(np.stack([big_a, big_b])).to(device))
        x = torch.nn.functional.pad(x, (0, -size[0] % 8, 0, -size[1] % 8), mode="replicate")
        with torch.inference_mode():
            flow = net(x[:1], x[1:], num_flow_updates=num_flow_updates)[-1][0]
        flow = resize_flow(flow[:, :size[1], :size[0]].permute(1, 2, 0).cpu().numpy(), (h, w))  # float32
        return refinement(a, b, flow) if refinement is not None else flow

    name = f"raft-{model}" if refine is None else f"raft-{model}+{refine}"
    return _PairwiseFlow(name, pair, upsample)


def build_raft(model: Literal["small", "large"] = "small", convex_upsampling: bool = False) -> "torch.nn.Module":
    """torchvision's RAFT, randomly initialised (nothing is downloaded). Both predict flow on the 1/8 grid; RAFT-large
    upsamples it with its learned convex upsampler (a mask predictor on the update block's hidden state choosing, for
    each pixel, weights over the 3 x 3 cells around its own), RAFT-small bilinearly, or with `convex_upsampling`
    through the same upsampler as RAFT-large's (torchvision's `MaskPredictor`, 256 wide, on RAFT-small's 96-channel
    hidden state). A state dict with `MASK_PREDICTOR_PREFIX` keys is a RAFT-small with that upsampler."""
    from torchvision.models import optical_flow
    from torchvision.models.optical_flow.raft import MaskPredictor

    if model == "large":
        return optical_flow.raft_large(weights=None)
    mask_predictor = MaskPredictor(in_channels=RAFT_SMALL_HIDDEN, hidden_size=CONVEX_HIDDEN,
                                   multiplier=CONVEX_MULTIPLIER)
    return optical_flow.raft_small(weights=None, mask_predictor=mask_predictor if convex_upsampling else None)


def raft_input(frames: "torch.Tensor") -> "torch.Tensor":
    """(N, H, W, 3) uint8 RGB -> (N, 3, H, W) float32 in [-1, 1], what RAFT takes (inference and training)."""
    return frames.permute(0, 3, 1, 2).float() / 127.5 - 1.0


def learned_flow(
    weights: str | Path | None = None, upsample: float = 1.0, num_flow_updates: int = 12, device: str = "cpu",
    refine: FlowRefinement | None = None,
) -> FlowEstimator:
    """RAFT-small with the weights `videoglue-train-flow` wrote (default: the shipped `LEARNED_FLOW_WEIGHTS`);
    `refine="dis"` starts DIS from its flow at every pair (`dis_refinement`).

    Raises:
        FileNotFoundError: no weights file (neither given nor shipped), with how to train one.
    """
    path = Path(weights) if weights is not None else LEARNED_FLOW_WEIGHTS
    if not path.is_file():
        raise FileNotFoundError(f"learned flow weights not found at {path}: train them with `videoglue-train-flow "
                                "--out DIR` and pass weights=DIR/flow_weights.pt")
    estimator = raft_flow(path, "small", upsample, num_flow_updates, device, refine)
    estimator.name = "learned" if refine is None else f"learned+{refine}"
    return estimator


_FACTORIES: dict[str, Callable[..., FlowEstimator]] = {
    "dis": dis_flow, "farneback": farneback_flow, "raft": raft_flow, "learned": learned_flow,
}


def make_flow_estimator(name: str = DEFAULT_FLOW_BACKEND, **options: object) -> FlowEstimator:
    """The flow backend `name` ('dis', 'farneback', 'raft' or 'learned') built with its keyword options (see each
    factory).

    Raises:
        ValueError: unknown backend (lists the valid names) or option.
    """
    if name not in _FACTORIES:
        raise ValueError(f"unknown flow backend {name!r}; valid: {', '.join(FLOW_BACKENDS)}")
    try:
        return _FACTORIES[name](**options)
    except TypeError as err:
        raise ValueError(f"flow backend {name!r}: {err}") from err


def rigid_flow(
    depth: np.ndarray, camera_matrix: np.ndarray, labels: np.ndarray, rotations: np.ndarray, translations: np.ndarray
) -> np.ndarray:
    """The true flow (H, W, 2) of a scene of rigid parts: pixel -> 3-D point (depth) -> its part's motion -> pixel.

    Args:
        depth: (H, W) planar depth, metres.
        camera_matrix: (3, 4) world-to-pixel projection of this image.
        labels: (H, W) int, the index of each pixel's part in `rotations`/`translations`, or -1 for static pixels.
        rotations, translations: (K, 3, 3) and (K, 3): part k moves world points X to R_k X + t_k.
    Returns:
        (H, W, 2) float32 flow in pixels, zero on static pixels. Occlusions are not modelled: a pixel's flow is
        where its surface point goes, visible or not (`rigid_flow_and_depth` gives what `visible_after_motion`
        needs to tell).
    """
    return rigid_flow_and_depth(depth, camera_matrix, labels, rotations, translations)[0]


def rigid_flow_and_depth(
    depth: np.ndarray, camera_matrix: np.ndarray, labels: np.ndarray, rotations: np.ndarray, translations: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """`rigid_flow`, and the planar depth (H, W) float32 metres of every pixel's surface point after its motion
    (a static pixel keeps its depth)."""
    h, w = depth.shape
    flow = np.zeros((h, w, 2), np.float32)
    moved_depth = depth.astype(np.float32, copy=True)
    v, u = np.nonzero(labels >= 0)
    if len(u) == 0:
        return flow, moved_depth
    pixels = np.stack([u, v], 1).astype(np.float64)
    points = backproject(camera_matrix, pixels, depth[v, u])
    k = labels[v, u]
    moved = np.einsum("nij,nj->ni", rotations[k], points) + translations[k]
    landed, landed_depth = project(camera_matrix, moved)
    flow[v, u] = landed - pixels
    moved_depth[v, u] = landed_depth
    return flow, moved_depth


def visible_after_motion(
    flow: np.ndarray, moved_depth: np.ndarray, next_depth: np.ndarray, tolerance_m: float = 0.01,
    relative: float = 0.02,
) -> np.ndarray:
    """(H, W) bool: the pixels whose surface point is seen in the next frame where the flow puts it.

    A pixel counts when its flow lands inside the frame (nearest pixel) and the next frame's depth there matches
    the point's moved depth within `tolerance_m + relative * depth`; otherwise the point left the frame or is
    hidden behind something (the arm passing in front of the object), and a flow loss or error must skip it.

    Args:
        flow: (H, W, 2) pixels; moved_depth: (H, W) metres, both from `rigid_flow_and_depth`.
        next_depth: (H, W) planar depth of the next frame, metres.
    """
    h, w = moved_depth.shape
    v, u = np.mgrid[0:h, 0:w]
    lu, lv = np.rint(u + flow[..., 0]).astype(np.int64), np.rint(v + flow[..., 1]).astype(np.int64)
    inside = (lu >= 0) & (lu < w) & (lv >= 0) & (lv < h)
    seen = next_depth[np.clip(lv, 0, h - 1), np.clip(lu, 0, w - 1)]
    return inside & (np.abs(seen - moved_depth) <= tolerance_m + relative * np.abs(moved_depth))
