"""What AVDC's acting leaves for a person to look at (`--policy.save_decisions=<dir>`): every plan's timings and outcome
as a line of `plans.jsonl`, and its pictures (the imagined video with the tracked points and subgoals, the flows,
the projected 3-D path)."""

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from lerobot_videoglue.correspondence.object_plan import ObjectPlan
from lerobot_videoglue.viz import draw_plan, flow_to_color, image_grid, plan_frames, save_animation, save_image


@dataclass
class PlanLog:
    """Timings (seconds) and outcome of plans, written to `save_decisions`/plans.jsonl."""

    directory: Path | None
    count: int = 0
    records: list[dict[str, Any]] = field(default_factory=list)

    def add(self, record: dict[str, Any]) -> int:
        self.count += 1
        record = {"plan": self.count, **record}
        self.records.append(record)
        if self.directory is not None:
            self.directory.mkdir(parents=True, exist_ok=True)
            with (self.directory / "plans.jsonl").open("a") as f:
                f.write(json.dumps(record) + "\n")
        return self.count


def save_plan_pictures(stem: Path, frames: np.ndarray, plan: ObjectPlan) -> None:
    """A plan's pictures: `<stem>.gif`, the video with the tracked points and the subgoal of each frame beside the
    flow out of it, and `<stem>.png`, rows of the imagined frames, the flows (colour) and the plan (tracks and the
    projected 3-D subgoals) on the current frame. frames: (T, h, w, 3) uint8 (only the current frame for the flow
    variant, whose video is its flows)."""
    video = frames if len(frames) == plan.num_frames else np.repeat(frames[:1], plan.num_frames, axis=0)
    save_animation(stem.with_suffix(".gif"), plan_frames(video, plan))
    overview = draw_plan(video[0], plan)
    size = (overview.shape[1], overview.shape[0])
    flows = plan.flows if plan.flows is not None else np.zeros((plan.num_frames - 1, *frames.shape[1:3], 2))
    top = float(np.linalg.norm(flows, axis=-1).max())
    rows = [[cv2.resize(f, size, interpolation=cv2.INTER_NEAREST) for f in video],
            [cv2.resize(flow_to_color(f, top), size, interpolation=cv2.INTER_NEAREST) for f in flows],
            [overview]]
    save_image(stem.with_suffix(".png"), image_grid(rows, ["video", "flow", "plan"]))
