"""From a video of the task (generated or true) to the object's 3-D path: AVDC's plan.

Points sampled in the first frame's object mask are lifted to 3-D with the first frame's depth; a grasp point is
the medoid of the samples with the median depth around it. The points are moved along the flow of each frame pair
(bilinear lookup), the object's rigid motion is fitted to where they land, correspondences that disagree with it
are dropped for good, and the fitted motion moves the 3-D points (whose projections start the next step, as in
the reference) and, chained, the grasp point: one 3-D subgoal per frame.

Resolutions: the video (h, w) may differ from the depth/mask/camera-matrix image (H, W) (a 64x64 or 128x128
generated video, the env's image at its own size). Points are sampled and lifted at (H, W) and tracked at (h, w)
through `camera.resize_pixels` / `camera.resize_camera_matrix`.
"""

import time
from dataclasses import asdict, dataclass, field, replace
from typing import Literal, get_args

import numpy as np

from lerobot_videoglue.camera import backproject, camera_center, project, resize_camera_matrix, resize_pixels
from lerobot_videoglue.correspondence.flow import FlowEstimator
from lerobot_videoglue.correspondence.points import Lookup, bilinear, inside, medoid, sample_mask, warp
from lerobot_videoglue.correspondence.rigid import FitOptions, RigidFit, fit_object_motion

PointWeights = Literal["pixel"]  # `plan_object_motion(point_weights=...)`
POINT_WEIGHTS: tuple[str, ...] = get_args(PointWeights)
CONSISTENCY_PX = 1.0  # the forward-backward check's tolerance, video pixels (`plan_object_motion`'s default)
CONSISTENCY_SLOPE = 0.05  # the tolerance grows by this share of a point's displacement


def round_trip_consistent(uv: np.ndarray, landed: np.ndarray, backward_flow: np.ndarray, consistency_px: float,
                          lookup: Lookup = "bilinear") -> np.ndarray:
    """(N,) bool: points at `uv` (N, 2) that the forward flow sent to `landed` (N, 2) and that `backward_flow`
    (h, w, 2), read at `landed`, brings back within `consistency_px` + `CONSISTENCY_SLOPE` x displacement pixels."""
    miss = np.linalg.norm(warp(backward_flow, landed, lookup) - uv, axis=1)
    return miss <= consistency_px + CONSISTENCY_SLOPE * np.linalg.norm(landed - uv, axis=1)


def pixel_share_weights(uv: np.ndarray) -> np.ndarray:
    """(N,) weights of points at `uv` (N, 2) pixels: 1 / the number of the points in the same pixel, so that the
    points in one pixel weigh 1 together."""
    _, inverse, counts = np.unique(np.floor(uv).astype(np.int64), axis=0, return_inverse=True, return_counts=True)
    return 1.0 / counts[inverse.ravel()]


@dataclass
class PlanTiming:
    """Seconds spent on one plan: flow, sampling and tracking points, rigid fits, and all of it."""

    flow_s: float = 0.0
    tracking_s: float = 0.0
    fit_s: float = 0.0
    total_s: float = 0.0

    def as_dict(self) -> dict[str, float]:
        return {k: round(v, 5) for k, v in asdict(self).items()}


@dataclass
class ObjectPlan:
    """The object's planned motion: a grasp point and one rigid motion per frame pair.

    Attributes:
        grasp_point: (3,) world point on the object to grasp or push, metres.
        motions: (T-1, 4, 4) world-frame rigid motion from frame k to k+1 (identity after tracking was lost).
        camera_matrix: (3, 4) projection of the video's frames (h, w); `None` for a plan built by hand.
        grasp_pixel: (2,) the grasp point in the first video frame, pixels.
        points_world: (N, 3) the sampled object points in the first frame, metres.
        tracks: (T, N, 2) where each point is in each video frame (the fitted motion's projection), pixels;
            NaN once a point was dropped (an outlier, or hidden without `carry_hidden`).
        fits: the T-1 per-step `RigidFit`s (`None` for steps after tracking was lost).
        lost_at: the first frame pair whose fit failed (too few points visible), or None.
        timing: seconds per stage.
        flows: (T-1, h, w, 2) the flows the plan used (for pictures), pixels.
    """

    grasp_point: np.ndarray
    motions: np.ndarray
    camera_matrix: np.ndarray | None = None
    grasp_pixel: np.ndarray | None = None
    points_world: np.ndarray | None = None
    tracks: np.ndarray | None = None
    fits: list[RigidFit | None] = field(default_factory=list)
    lost_at: int | None = None
    timing: PlanTiming = field(default_factory=PlanTiming)
    flows: np.ndarray | None = None

    @classmethod
    def from_motions(cls, grasp_point: np.ndarray, motions: np.ndarray,
                     camera_matrix: np.ndarray | None = None) -> "ObjectPlan":
        """A plan from a grasp point (3,) and per-step motions (T-1, 4, 4) only (tests, hand-made plans)."""
        return cls(np.asarray(grasp_point, np.float64), np.asarray(motions, np.float64), camera_matrix)

    @property
    def num_frames(self) -> int:
        return len(self.motions) + 1

    @property
    def subgoals(self) -> np.ndarray:
        """(T, 3) world points: subgoal 0 is the grasp point, subgoal k+1 = motion k applied to subgoal k."""
        points = [self.grasp_point]
        for m in self.motions:
            points.append(m[:3, :3] @ points[-1] + m[:3, 3])
        return np.stack(points)

    @property
    def displacement_m(self) -> float:
        """The farthest any subgoal gets from the grasp point, metres (0 when the plan found no motion)."""
        return float(np.linalg.norm(self.subgoals - self.grasp_point, axis=1).max())

    def with_grasp_point(self, grasp_point: np.ndarray) -> "ObjectPlan":
        """The same object motion applied to another grasp point (e.g. shifted from the visible surface)."""
        return replace(self, grasp_point=np.asarray(grasp_point, np.float64))

    def away_from_camera(self) -> np.ndarray:
        """(3,) unit horizontal direction from the camera to the grasp point (for shifting a grasp behind the
        visible surface toward the object's centre)."""
        if self.camera_matrix is None:
            raise ValueError("this plan has no camera matrix")
        d = self.grasp_point - camera_center(self.camera_matrix)
        d[2] = 0.0
        return d / max(np.linalg.norm(d), 1e-9)


def plan_consistency(plan: ObjectPlan) -> tuple[float, float]:
    """How well a plan's video holds together as one rigid object, for ranking plans from several imagined videos
    of the same moment (higher is better, compared as a tuple): the share of the sampled points still tracked at
    the last frame (0 when tracking was lost), then the negated mean reprojection error of the fitted steps
    (pixels). A video in which the object does not move scores perfectly too: the score rewards coherence, not
    progress."""
    if plan.tracks is None:
        raise ValueError("plan_consistency needs a plan from plan_object_motion (it has no tracks)")
    tracked = float(np.isfinite(plan.tracks[-1, :, 0]).mean())
    errors = [f.reprojection_px for f in plan.fits if f is not None]
    return tracked, -float(np.mean(errors)) if errors else -np.inf


def plan_object_motion(
    frames: np.ndarray, depth: np.ndarray, mask: np.ndarray, camera_matrix: np.ndarray,
    flow: FlowEstimator | np.ndarray, *, num_points: int = 500, fit: FitOptions | None = None,
    rng: np.random.Generator | int | None = 0, grasp_radius_px: float = 5.0, max_color_change: float | None = None,
    consistency_px: float | None = CONSISTENCY_PX, backward_flows: np.ndarray | None = None, carry_hidden: bool = False,
    keep_flows: bool = True, flow_lookup: Lookup = "bilinear", point_weights: PointWeights | None = None,
) -> ObjectPlan:
    """AVDC's object plan from a video.

    Args:
        frames: (T, h, w, 3) uint8 video whose first frame is the current observation. With precomputed flows,
            (1, h, w, 3) (the current frame alone) is enough.
        depth: (H, W) the first frame's planar depth, metres.
        mask: (H, W) bool, the object part to grasp or push.
        camera_matrix: (3, 4) world-to-pixel projection of the (H, W) image.
        flow: a `FlowEstimator`, or precomputed flows (T-1, h, w, 2) in video pixels.
        num_points: points sampled from the mask (with replacement, sub-pixel jitter); the reference uses 500.
        fit: rigid-fit options (default `FitOptions()`).
        rng: random generator or seed for sampling and RANSAC.
        grasp_radius_px: the grasp depth is the median depth of samples within this many (H, W) pixels of the
            medoid.
        max_color_change: drop a point for good when its colour in a frame differs from its first-frame colour by
            more than this (Euclidean RGB distance, 0-441): the point is covered, typically by the gripper, and
            the flow there moves the occluder. None: no check (the reference). Needs all T frames.
        consistency_px: forward-backward check: a point whose forward flow, followed back by the backward flow,
            misses its start by more than this many video pixels (+5% of the displacement) is dropped for good
            (it was covered, typically by the arm passing in front, and the flow there follows the occluder).
            Backward flows come from the estimator run on the reversed video, or from `backward_flows`; None:
            no check (the reference).
        backward_flows: (T-1, h, w, 2) precomputed flows from frame k+1 back to frame k, pixels.
        carry_hidden: points that fail those checks (or leave the image) are left out of that step's fit but ride
            along with the fitted motion, to be used again when they are visible again; a step with too few
            visible points repeats the previous step's motion (`lost_at` is the first such step). False (the
            default, as the reference): they are dropped for good and the plan stops at the first step it cannot
            fit (on the oracle run, 15 of 18 easy episodes vs 14 of 18 carrying them).
        keep_flows: store the flows in the plan (for pictures).
        flow_lookup: how a point reads the flow where it is: "bilinear" (the reference; estimated flows are smooth)
            or "nearest" (the flow of the pixel it falls in: for the simulator's exact flow, which jumps at body
            edges, so that a point on a few-pixel object reads that object's motion, not a blend with the
            background's).
        point_weights: how each step's fit weighs the points against its small-motion prior. None: every point
            counts once (the reference). "pixel": every video pixel whose flow the points read counts once
            (`pixel_share_weights`): `num_points` samples of a small mask read the same flow pixels many times
            over, and counted each time they outweigh the prior, so that the poorly seen motion along the viewing
            ray follows the flow's noise.
    Returns:
        `ObjectPlan` with T-1 motions; its `subgoals` are the T 3-D subgoals.
    Raises:
        ValueError: shapes that do not fit together, or an empty mask.
    """
    t_start = time.perf_counter()
    rng = rng if isinstance(rng, np.random.Generator) else np.random.default_rng(rng)
    frames = np.asarray(frames)
    depth = np.asarray(depth, dtype=np.float64)
    mask = np.asarray(mask).astype(bool)
    proj = np.asarray(camera_matrix, dtype=np.float64)
    if frames.ndim != 4 or frames.shape[-1] != 3:
        raise ValueError(f"frames must be (T, h, w, 3), got {frames.shape}")
    if depth.ndim != 2 or mask.shape != depth.shape:
        raise ValueError(f"depth and mask must both be (H, W), got {depth.shape} and {mask.shape}")
    if proj.shape != (3, 4):
        raise ValueError(f"camera_matrix must be (3, 4), got {proj.shape}")
    if point_weights is not None and point_weights not in POINT_WEIGHTS:
        raise ValueError(f"point_weights must be None or one of {POINT_WEIGHTS}, got {point_weights!r}")
    video_hw, image_hw = frames.shape[1:3], depth.shape
    timing = PlanTiming()

    t0 = time.perf_counter()
    flows = np.asarray(flow(frames) if isinstance(flow, FlowEstimator) else flow, dtype=np.float32)
    if consistency_px is not None and backward_flows is None and isinstance(flow, FlowEstimator):
        backward_flows = flow(frames[::-1])[::-1]
    timing.flow_s = time.perf_counter() - t0
    if flows.ndim != 4 or flows.shape[1:] != (*video_hw, 2) or len(flows) < 1:
        raise ValueError(f"flows must be (T-1, {video_hw[0]}, {video_hw[1]}, 2) for the frames, got {flows.shape}")
    if len(frames) > 1 and len(flows) != len(frames) - 1:
        raise ValueError(f"{len(flows)} flows for {len(frames)} frames (need T-1)")
    if backward_flows is not None and np.shape(backward_flows) != flows.shape:
        raise ValueError(f"backward flows {np.shape(backward_flows)} must match the flows {flows.shape}")
    check_back = consistency_px is not None and backward_flows is not None

    t0 = time.perf_counter()
    samples = sample_mask(mask, num_points, rng)
    # Bilinear depth over object pixels only (plain bilinear lookup mixes in the background at the mask's edge).
    weight = bilinear(mask.astype(np.float64), samples)
    sample_depth = bilinear(np.where(mask, depth, 0.0), samples) / np.maximum(weight, 1e-9)
    points = backproject(proj, samples, sample_depth)
    center = samples[medoid(samples)]
    near = np.linalg.norm(samples - center, axis=1) < grasp_radius_px
    grasp_point = backproject(proj, center, np.median(sample_depth[near]))[0]
    video_proj = resize_camera_matrix(proj, image_hw, video_hw)
    timing.tracking_s += time.perf_counter() - t0

    steps = len(flows)
    motions = np.tile(np.eye(4), (steps, 1, 1))
    tracks = np.full((steps + 1, num_points, 2), np.nan)
    alive = np.arange(num_points)
    uv = resize_pixels(samples, image_hw, video_hw)
    tracks[0] = uv
    check_color = max_color_change is not None and len(frames) == steps + 1
    colors = bilinear(frames[0], uv) if check_color else None
    current = points
    fits: list[RigidFit | None] = [None] * steps
    lost_at = None
    previous = np.eye(4)
    for k in range(steps):
        t0 = time.perf_counter()
        landed = warp(flows[k], uv, flow_lookup)
        visible = inside(landed, video_hw)
        if check_back:
            visible &= round_trip_consistent(uv, landed, backward_flows[k], consistency_px, flow_lookup)
        if check_color:
            visible &= np.linalg.norm(bilinear(frames[k + 1], landed) - colors, axis=1) <= max_color_change
        timing.tracking_s += time.perf_counter() - t0
        t0 = time.perf_counter()
        try:
            weights = pixel_share_weights(uv[visible]) if point_weights == "pixel" else None
            step_fit = fit_object_motion(current[visible], landed[visible], video_proj, options=fit, rng=rng,
                                         weights=weights)
            motion = step_fit.matrix
        except ValueError:
            step_fit = None
            if not carry_hidden:
                timing.fit_s += time.perf_counter() - t0
                lost_at = k
                break
            lost_at = k if lost_at is None else lost_at
            motion = previous  # too few points to see: the object keeps moving as it did
        timing.fit_s += time.perf_counter() - t0
        t0 = time.perf_counter()
        # Outliers among the visible points go for good; hidden points go too, or ride along with the object.
        keep = np.ones(len(current), bool) if carry_hidden else visible.copy()
        if step_fit is not None:
            keep[visible] = step_fit.inliers
        motions[k], fits[k], previous = motion, step_fit, motion
        current = current[keep] @ motion[:3, :3].T + motion[:3, 3]
        alive = alive[keep]
        if check_color:
            colors = colors[keep]
        uv = project(video_proj, current)[0]
        tracks[k + 1, alive] = uv
        timing.tracking_s += time.perf_counter() - t0
    timing.total_s = time.perf_counter() - t_start
    return ObjectPlan(
        grasp_point=grasp_point, motions=motions, camera_matrix=video_proj,
        grasp_pixel=resize_pixels(center[None], image_hw, video_hw)[0], points_world=points, tracks=tracks,
        fits=fits, lost_at=lost_at, timing=timing, flows=flows if keep_flows else None,
    )
