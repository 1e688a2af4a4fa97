"""AVDC's action pipeline driven by oracle videos (the true future) on Meta-World v3: the ceiling that AVDC's
geometry and controller set for any video model put in front of them.

At each plan (the first and every replan) the scripted expert is rolled forward from a copy of the simulator state
until success + 10 steps or 500 steps; 8 frames are kept as AVDC's video model would produce them (the current one,
6 evenly spaced, the last); the state is restored; flow -> object plan -> controller act in the real env. Protocol
of the paper: 11 tasks x cameras corner, corner2, corner3 x seeds 0..24, success within 500 steps.

    python benchmarks/avdc_oracle.py [--tasks door-open-v3,...] [--cameras corner2] [--seeds 25] [--workers 2]
        [--flow dis|dis-tuned|farneback|learned|true] [--flow-weights PATH] [--flow-refine dis]
        [--solver prior|reference|pnp|pnp-prior] [--image-size 128] [--video-size 128] [--upsample 4]
        [--json PATH] [--pictures DIR --picture-seeds 0] [--flow-lookup bilinear|nearest] [--compare PATH] [--resume]
        [--save-every 25]

`--flow true` tracks with the simulator's true flow (depth, segmentation and body poses): a diagnostic that
separates flow error from geometry and control error. Its forward-backward check uses the true backward flow, and
points read it at the pixel they fall in (the true flow jumps at body edges; a few-pixel object such as
basketball's ball has almost no pixel whose bilinear neighbours are all on it). With the true flow, points whose
colour changes by more than `--max-color-change` are dropped (hidden behind a static occluder, a point reads its
zero flow, which passes the forward-backward check). Prints a task x camera table whose
last line is `mean success: <percent>%` and writes every episode (success, steps, replans, failure reason, per-plan
timing) to the JSON, every `--save-every` episodes while it runs (`complete` says whether all are in; `sittings`
lists each sitting's commit, episodes and wall time): `--resume` goes on with such a partial run, refused unless
its options and commit are this run's. `--compare PATH` checks that this run's episodes equal those of an earlier
JSON.
"""

import argparse
import json
import multiprocessing
import os
import sys
import time
from collections.abc import Iterator
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, get_args

import cv2
import numpy as np

from lerobot_videoglue.envs.metaworld_tasks import use_default_mujoco_gl

use_default_mujoco_gl()

if __package__ in (None, ""):  # run as a script: the repository root makes `benchmarks.common` importable
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.common import RUN_COMMIT, write_result
from lerobot_videoglue.correspondence.controller import AVDCController, ControllerThresholds
from lerobot_videoglue.correspondence.flow import DIS_SMALL_OBJECTS, FlowRefinement, make_flow_estimator, resize_flow
from lerobot_videoglue.correspondence.object_plan import (
    CONSISTENCY_PX,
    POINT_WEIGHTS,
    ObjectPlan,
    plan_object_motion,
)
from lerobot_videoglue.correspondence.points import LOOKUPS, Lookup
from lerobot_videoglue.correspondence.rigid import SOLVER_PRESETS, solver_options
from lerobot_videoglue.envs.metaworld_oracle import avdc_frame_steps, expert_video
from lerobot_videoglue.envs.metaworld_rgbd import MAX_PATH_LENGTH, MetaWorldRGBDEnv
from lerobot_videoglue.envs.metaworld_tasks import AVDC_MODES, AVDC_TASKS, parse_cameras, parse_tasks

CAMERAS = ("corner", "corner2", "corner3")
EASY_TASKS = ("door-open-v3", "door-close-v3", "button-press-v3", "handle-press-v3", "faucet-close-v3")
FLOWS = ("dis", "dis-tuned", "farneback", "learned", "true")
REASONS = ("no object motion found", "grasp missed", "stalled", "timeout")
# `--flow true`'s colour check (OracleSettings.max_color_change), chosen on dev seeds (docs/avdc.md): a point hidden
# behind a static occluder (the peg, the shelf) reads the occluder's zero flow, which passes the forward-backward
# check, but shows the occluder's colour. Estimated flows drift, so their points change colour anyway: no check.
COLOUR_CHECK_RGB = 80.0
LIFT_M = 0.02  # in grasp mode, an object never lifted this much was not grasped


@dataclass(frozen=True)
class OracleSettings:
    """One configuration of the oracle run (every episode is a function of these, the task, camera and seed)."""

    image_size: int = 128  # the env's render size: depth, mask, camera matrix
    video_size: int | None = None  # the oracle frames resized to this (a video model's size); None: image_size
    flow: str = "dis"  # "dis" (medium preset), "dis-tuned", "farneback", "learned", "true" (the simulator's)
    flow_weights: str | None = None  # the learned flow's weights file (None: the shipped ones)
    flow_refine: str | None = None  # the learned flow refined by DIS started from it ("dis"; `flow.dis_refinement`)
    upsample: float = 4.0  # flow computed on frames resized by this factor
    solver: str = "prior"
    mode_table: bool = True  # grasp/push from AVDC's per-task table (else from the first plan)
    num_points: int = 500
    max_color_change: float | None = None  # drop points whose colour changes by more (RGB); None: no check
    carry_hidden: bool = False  # hidden points ride along with the object (else: dropped, as the reference)
    point_weights: str | None = None  # "pixel": each flow pixel counts once in the fits; None: each point (reference)
    consistency_px: float | None = CONSISTENCY_PX  # forward-backward check (None: off); true flow: the true backward
    flow_lookup: Lookup | None = None  # None: nearest for the true flow, bilinear otherwise
    min_motion_m: float = 0.0  # a plan whose subgoals move less than this counts as no plan
    thresholds: ControllerThresholds = field(default_factory=ControllerThresholds.tuned)

    def flow_estimator(self) -> Any:
        if self.flow == "dis":
            return make_flow_estimator("dis", preset="medium", upsample=self.upsample)
        if self.flow == "dis-tuned":
            return make_flow_estimator("dis", preset="medium", upsample=self.upsample, **DIS_SMALL_OBJECTS)
        if self.flow == "farneback":
            return make_flow_estimator("farneback", upsample=self.upsample)
        if self.flow == "learned":  # trained on 128x128 renders: no upsampling
            return make_flow_estimator("learned", weights=self.flow_weights, refine=self.flow_refine)
        return None

    @property
    def lookup(self) -> Lookup:
        """How points read the flow: the setting, else nearest for the simulator's flow (exact, with jumps at body
        edges that bilinear lookup blends) and bilinear for an estimator's (smooth)."""
        return self.flow_lookup or ("nearest" if self.flow == "true" else "bilinear")


Job = tuple[str, str, int, OracleSettings, str | None]  # task, camera, seed, settings, pictures folder or None


def _resize_frames(frames: np.ndarray, size: int) -> np.ndarray:
    if frames.shape[1] == size:
        return frames
    return np.stack([cv2.resize(f, (size, size), interpolation=cv2.INTER_AREA) for f in frames])


def make_plan(env: MetaWorldRGBDEnv, camera: str, settings: OracleSettings, estimator: Any,
              rng: np.random.Generator) -> tuple[ObjectPlan | None, dict[str, Any], np.ndarray]:
    """One oracle plan from the env's current state -> (plan or None, its record for the JSON, video frames)."""
    true_flow = settings.flow == "true"
    t0 = time.perf_counter()
    views = ("rgb", "depth", "mask", "segmentation") if true_flow else ("rgb", "depth", "mask")
    video = expert_video(env, avdc_frame_steps, camera, views=views, poses=true_flow)
    rollout_s = time.perf_counter() - t0
    size = settings.video_size or settings.image_size
    frames = _resize_frames(video.views["rgb"], size)
    flow = resize_flow(video.true_flows(), (size, size)) if true_flow else estimator
    backward = (resize_flow(video.true_flows(backward=True), (size, size))
                if true_flow and settings.consistency_px is not None else None)
    record: dict[str, Any] = {"expert_length": video.length, "expert_success": video.success}
    try:
        plan = plan_object_motion(
            frames, video.views["depth"][0], video.views["mask"][0], video.camera_matrix, flow,
            num_points=settings.num_points, fit=solver_options(settings.solver), rng=rng,
            max_color_change=settings.max_color_change, carry_hidden=settings.carry_hidden,
            consistency_px=settings.consistency_px, backward_flows=backward, flow_lookup=settings.lookup,
            point_weights=settings.point_weights,
        )
    except ValueError as err:  # an empty mask (the object hidden) is the only error a valid video can raise
        record.update(error=str(err), timing={"rollout_s": round(rollout_s, 4)})
        return None, record, frames
    alive = ~np.isnan(plan.tracks[-1, :, 0])
    record.update(
        displacement_m=round(plan.displacement_m, 4), points_left=int(alive.sum()), lost_at=plan.lost_at,
        timing={"rollout_s": round(rollout_s, 4), **plan.timing.as_dict(),
                "plan_s": round(rollout_s + plan.timing.total_s, 4)},
    )
    return (plan if plan.displacement_m >= settings.min_motion_m else None), record, frames


def run_episode(env: MetaWorldRGBDEnv, camera: str, seed: int, settings: OracleSettings,
                pictures: Path | None = None) -> dict[str, Any]:
    """One oracle episode of `env.task` from `reset(seed)`; returns its JSON record (and saves pictures)."""
    t_start = time.perf_counter()
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    estimator = settings.flow_estimator()
    ctrl = AVDCController(settings.thresholds, mode=AVDC_MODES[env.task] if settings.mode_table else None)
    records: list[dict[str, Any]] = []
    drawn: list[tuple[int, np.ndarray, ObjectPlan | None]] = []  # (step, frames, plan) for pictures

    def new_plan(step: int) -> ObjectPlan | None:
        plan, record, frames = make_plan(env, camera, settings, estimator, rng)
        records.append({"step": step, **record})
        if pictures is not None:
            drawn.append((step, frames, plan))
        return plan

    start_height = env.object_position()[2]
    lift = 0.0
    hand_path = [env.raw_observation[:3].copy()]
    success_step = None
    first = new_plan(0)
    last_plan_ok = first is not None
    steps = 0
    if first is not None:
        ctrl.set_plan(first)
        for steps in range(1, MAX_PATH_LENGTH + 1):
            hand = env.raw_observation[:3]
            out = ctrl.step(hand)
            if out.replan_due:
                plan = new_plan(steps - 1)
                last_plan_ok = plan is not None
                out = ctrl.replan(plan, hand)
            _, solved = env.step_without_render(out.action)
            hand_path.append(env.raw_observation[:3].copy())
            lift = max(lift, env.object_position()[2] - start_height)
            if solved:
                success_step = steps
                break
    success = success_step is not None
    if success:
        reason = None
    elif not last_plan_ok:
        reason = "no object motion found"
    elif ctrl.mode == "grasp" and lift < LIFT_M:
        reason = "grasp missed"
    elif ctrl.stalled:
        reason = "stalled"
    else:
        reason = "timeout"
    episode = {
        "task": env.task, "camera": camera, "seed": seed, "success": success, "steps": steps,
        "success_step": success_step, "replans": len(records) - 1, "mode": ctrl.mode, "reason": reason,
        "object_lift_m": round(float(lift), 4), "plans": records, "wall_s": round(time.perf_counter() - t_start, 3),
    }
    if pictures is not None:
        save_pictures(pictures / f"{env.task}_{camera}_{seed}", drawn, np.array(hand_path))
    return episode


def save_pictures(stem: Path, drawn: list[tuple[int, np.ndarray, ObjectPlan | None]], hand_path: np.ndarray) -> None:
    """Per plan, a row: the plan on its first frame, the hand path it led to, its flows; the first plan as a GIF."""
    from lerobot_videoglue.viz import (
        draw_hand_path,
        draw_plan,
        flow_to_color,
        image_grid,
        plan_frames,
        save_animation,
        save_image,
    )

    rows, labels = [], []
    for i, (step, frames, plan) in enumerate(drawn):
        end = drawn[i + 1][0] if i + 1 < len(drawn) else len(hand_path) - 1
        if plan is None:
            rows.append([cv2.resize(frames[0], (256, 256), interpolation=cv2.INTER_NEAREST)])
        else:
            top = float(np.linalg.norm(plan.flows, axis=-1).max())
            flows = [cv2.resize(flow_to_color(f, top), (256, 256), interpolation=cv2.INTER_NEAREST)
                     for f in plan.flows[::2]]
            path = draw_hand_path(frames[0], hand_path[step:end + 1], plan.camera_matrix, plan.subgoals)
            rows.append([draw_plan(frames[0], plan), path, *flows])
        labels.append(f"step {step}")
    save_image(stem.with_suffix(".png"), image_grid(rows, labels))
    if drawn and drawn[0][2] is not None:
        save_animation(stem.with_suffix(".gif"), plan_frames(drawn[0][1], drawn[0][2]))


_worker_envs: dict[tuple[str, str, int], MetaWorldRGBDEnv] = {}


def _episode_job(job: Job) -> dict[str, Any]:
    task, camera, seed, settings, pictures = job
    key = (task, camera, settings.image_size)
    if key not in _worker_envs:
        _close_worker_envs()
        _worker_envs[key] = MetaWorldRGBDEnv(task, cameras=camera, image_size=settings.image_size)
    return run_episode(_worker_envs[key], camera, seed, settings, Path(pictures) if pictures else None)


def _close_worker_envs() -> None:
    for env in _worker_envs.values():
        env.close()
    _worker_envs.clear()


def _worker_init() -> None:
    cv2.setNumThreads(1)


def episode_jobs(tasks: list[str], cameras: list[str], seeds: range, settings: OracleSettings,
                 pictures: tuple[Path, int] | None = None) -> list[Job]:
    """One job per episode, seed by seed (so that a stopped run holds the whole protocol on its first seeds);
    `pictures` = (folder, first seed without pictures)."""
    return [(t, c, s, settings, str(pictures[0]) if pictures and s < pictures[1] else None)
            for s in seeds for t in tasks for c in cameras]


def run_jobs(jobs: list[Job], workers: int) -> Iterator[dict[str, Any]]:
    """Run episode jobs in `workers` spawned processes (0: here) with a progress bar, yielding each episode's record
    as it finishes."""
    from tqdm import tqdm

    if workers == 0:
        _worker_init()
        try:
            for job in tqdm(jobs, desc="episodes"):
                yield _episode_job(job)
        finally:
            _close_worker_envs()
    else:
        with multiprocessing.get_context("spawn").Pool(workers, initializer=_worker_init) as pool:
            yield from tqdm(pool.imap_unordered(_episode_job, jobs), total=len(jobs), desc="episodes")


def episode_key(episode: dict[str, Any]) -> tuple[str, str, int]:
    return episode["task"], episode["camera"], episode["seed"]


def sort_episodes(episodes: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """AVDC's task order, then camera, then seed."""
    return sorted(episodes, key=lambda e: (AVDC_TASKS.index(e["task"]) if e["task"] in AVDC_TASKS else 99,
                                           e["task"], CAMERAS.index(e["camera"]) if e["camera"] in CAMERAS else 9,
                                           e["camera"], e["seed"]))


def load_resumable(path: Path, run_fields: dict[str, Any]) -> dict[str, Any] | None:
    """The earlier (partial) run at `path` to go on with, or None when there is none. Refused unless it ran the same
    settings, tasks, cameras and seeds at this checkout's commit (other code could give other episodes)."""
    if not path.is_file():
        return None
    earlier = json.loads(path.read_text())
    expected = json.loads(json.dumps(run_fields))  # as JSON keeps them (tuples become lists)
    for key, value in expected.items():
        if earlier.get(key) != value:
            raise SystemExit(f"--resume: {path} ran other {key} ({earlier.get(key)!r}, this run: {value!r}); "
                             "give another --json or the same options")
    if earlier.get("commit") != RUN_COMMIT:
        raise SystemExit(f"--resume: {path} was written at commit {earlier.get('commit')}, this checkout is at "
                         f"{RUN_COMMIT}: go on from a clone at that commit")
    return earlier


def summarize(episodes: list[dict[str, Any]]) -> dict[str, Any]:
    """Success rates per task x camera, per task, the mean over tasks and cameras, easy-task mean, reasons."""
    cells: dict[str, dict[str, list[bool]]] = {}
    for e in episodes:
        cells.setdefault(e["task"], {}).setdefault(e["camera"], []).append(e["success"])
    table = {t: {c: 100.0 * float(np.mean(v)) for c, v in cams.items()} for t, cams in cells.items()}
    per_task = {t: float(np.mean(list(row.values()))) for t, row in table.items()}
    easy = [per_task[t] for t in EASY_TASKS if t in per_task]
    reasons: dict[str, int] = {}
    for e in episodes:
        if e["reason"]:
            reasons[e["reason"]] = reasons.get(e["reason"], 0) + 1
    plans = [p for e in episodes for p in e["plans"] if "flow_s" in p["timing"]]
    timing = {k: round(float(np.mean([p["timing"][k] for p in plans])), 4)
              for k in ("rollout_s", "flow_s", "tracking_s", "fit_s", "total_s", "plan_s")} if plans else {}
    return {
        "table": table, "per_task": per_task,
        "mean_success": float(np.mean([v for row in table.values() for v in row.values()])),
        "easy_mean_success": float(np.mean(easy)) if easy else None, "reasons": reasons, "episodes": len(episodes),
        "mean_plan_timing_s": timing,
    }


def print_summary(summary: dict[str, Any], cameras: list[str]) -> None:
    width = max(len(t) for t in summary["table"]) + 1
    print(f"{'task':<{width}}" + "".join(f"{c:>9}" for c in cameras) + f"{'mean':>9}")
    for task, row in summary["table"].items():
        cells = "".join(f"{row[c]:>8.0f}%" if c in row else f"{'-':>9}" for c in cameras)
        print(f"{task:<{width}}{cells}{summary['per_task'][task]:>8.1f}%")
    if summary["easy_mean_success"] is not None:
        print(f"easy tasks ({len([t for t in EASY_TASKS if t in summary['table']])}): "
              f"{summary['easy_mean_success']:.1f}%")
    print(f"failure reasons: {summary['reasons']}")
    print(f"mean time per plan (s): {summary['mean_plan_timing_s']}")
    print(f"mean success: {summary['mean_success']:.1f}%")


def compare(episodes: list[dict[str, Any]], path: Path) -> list[str]:
    """Episodes of this run that differ from the same (task, camera, seed) in an earlier JSON (keys compared:
    success, steps, replans, reason, mode). Raises if one is missing there."""
    earlier = {(e["task"], e["camera"], e["seed"]): e for e in json.loads(path.read_text())["episodes"]}
    keys = ("success", "steps", "replans", "reason", "mode")
    differ = []
    for e in episodes:
        ident = (e["task"], e["camera"], e["seed"])
        if ident not in earlier:
            raise ValueError(f"{path} has no episode {ident}")
        if any(e[k] != earlier[ident][k] for k in keys):
            differ.append(f"{ident}: {[(k, earlier[ident][k], e[k]) for k in keys if e[k] != earlier[ident][k]]}")
    return differ


def colour_check(option: float | None, flow: str) -> float | None:
    """`--max-color-change` -> the RGB distance to check, or None: the flow's default when not given, off at <= 0."""
    if option is None:
        return COLOUR_CHECK_RGB if flow == "true" else None
    return option if option > 0 else None


def main(argv: list[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", default=",".join(AVDC_TASKS))
    parser.add_argument("--cameras", default=",".join(CAMERAS))
    parser.add_argument("--seeds", type=int, default=25, help="seeds 0..N-1")
    parser.add_argument("--first-seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=0)
    parser.add_argument("--flow", choices=FLOWS, default="dis")
    parser.add_argument("--flow-weights", default=None, help="--flow learned: weights file (default: shipped)")
    parser.add_argument("--flow-refine", choices=get_args(FlowRefinement), default=None,
                        help="--flow learned: refine each pair's flow with DIS started from it")
    parser.add_argument("--upsample", type=float, default=4.0, help="DIS / Farneback: frames resized by this")
    parser.add_argument("--solver", choices=sorted(SOLVER_PRESETS), default="prior")
    parser.add_argument("--image-size", type=int, default=128)
    parser.add_argument("--video-size", type=int, default=None)
    parser.add_argument("--mode-from-plan", action="store_true", help="grasp/push from the first plan's dz rule")
    parser.add_argument("--grasp-shift", type=float, default=ControllerThresholds.tuned().grasp_shift_m,
                        help="m; 0: the reference's grasp point")
    parser.add_argument("--grasp-close-steps", type=int, default=ControllerThresholds.tuned().grasp_close_steps,
                        help="0: the reference (no wait while the gripper closes)")
    parser.add_argument("--backoff", choices=("3d", "xy"), default="3d",
                        help="push approach against the motion's 3-D direction, or its xy direction (the reference)")
    parser.add_argument("--max-color-change", type=float, default=None,
                        help=f"drop points whose colour changes by more than this, RGB distance (<= 0: off; default: "
                             f"{COLOUR_CHECK_RGB:g} for --flow true, else off)")
    parser.add_argument("--carry-hidden", action="store_true", help="hidden points ride along with the object")
    parser.add_argument("--point-weights", choices=POINT_WEIGHTS, default=None,
                        help="pixel: each flow pixel the points read counts once in the fits (default: each point)")
    parser.add_argument("--consistency", type=float, default=CONSISTENCY_PX,
                        help="forward-backward check, px (<= 0: off)")
    parser.add_argument("--flow-lookup", choices=LOOKUPS, default=None,
                        help="how points read the flow (default: nearest for --flow true, else bilinear)")
    parser.add_argument("--json", type=Path, default=Path("benchmarks/results/avdc_oracle.json"))
    parser.add_argument("--pictures", type=Path, default=None, help="save the first plan's pictures here")
    parser.add_argument("--picture-seeds", type=int, default=1, help="pictures for the first N seeds")
    parser.add_argument("--compare", type=Path, default=None, help="check episodes against an earlier JSON")
    parser.add_argument("--resume", action="store_true",
                        help="go on with the (partial) run in --json: same options, same commit; runs what is missing")
    parser.add_argument("--save-every", type=int, default=25, help="write the JSON every N episodes (for --resume)")
    args = parser.parse_args(argv)
    if args.save_every < 1:
        parser.error(f"--save-every must be >= 1, got {args.save_every}")
    if args.flow_refine is not None and args.flow != "learned":
        parser.error(f"--flow-refine refines the learned flow: it needs --flow learned, got --flow {args.flow}")
    tasks, cameras = parse_tasks(args.tasks, "--tasks"), parse_cameras(args.cameras, "--cameras")
    settings = OracleSettings(
        image_size=args.image_size, video_size=args.video_size, flow=args.flow, flow_weights=args.flow_weights,
        flow_refine=args.flow_refine,
        upsample=args.upsample, solver=args.solver, mode_table=not args.mode_from_plan,
        max_color_change=colour_check(args.max_color_change, args.flow),
        carry_hidden=args.carry_hidden, point_weights=args.point_weights,
        consistency_px=args.consistency if args.consistency > 0 else None,
        flow_lookup=args.flow_lookup,
        thresholds=ControllerThresholds.tuned(grasp_shift_m=args.grasp_shift, grasp_close_steps=args.grasp_close_steps,
                                              push_backoff_3d=args.backoff == "3d"),
    )
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    pictures = (args.pictures, args.first_seed + args.picture_seeds) if args.pictures else None
    jobs = episode_jobs(tasks, cameras, seeds, settings, pictures)
    run_fields = {"settings": asdict(settings), "tasks": tasks, "cameras": cameras, "seeds": list(seeds)}
    earlier = load_resumable(args.json, run_fields) if args.resume else None
    episodes = list(earlier["episodes"]) if earlier else []
    done = {episode_key(e) for e in episodes}
    todo = [j for j in jobs if j[:3] not in done]
    sittings = list(earlier["sittings"]) if earlier else []
    wall_before = sum(s["wall_s"] for s in sittings)
    load_start, t0 = os.getloadavg(), time.perf_counter()
    if earlier:
        print(f"--resume: {len(episodes)} episodes from {args.json}, {len(todo)} to run")

    def save() -> dict[str, Any]:
        ordered = sort_episodes(episodes)
        wall = round(time.perf_counter() - t0, 1)
        this = {"commit": RUN_COMMIT, "episodes": len(episodes) - len(done), "wall_s": wall,
                "load_average_start": load_start}
        result = {**run_fields, "workers": args.workers, "complete": len(ordered) == len(jobs),
                  "wall_s": round(wall_before + wall, 1), "sittings": [*sittings, this],
                  "summary": summarize(ordered), "episodes": ordered}
        write_result(args.json, result, load_start)
        return result

    for i, episode in enumerate(run_jobs(todo, args.workers), 1):
        episodes.append(episode)
        if i % args.save_every == 0 and i < len(todo):
            save()
    result = save()
    summary = result["summary"]
    print_summary(summary, cameras)
    if args.compare is not None:
        differ = compare(episodes, args.compare)
        print(f"compared with {args.compare}: {len(episodes) - len(differ)}/{len(episodes)} episodes identical")
        for line in differ:
            print("  differs:", line)
        if differ:
            sys.exit(1)
    return result


if __name__ == "__main__":
    main()
