"""Options and listing types shared by the layout readers."""

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Literal

from dataset_tools.loading import Reader, Skipped, Source

Unlabelled = Literal["keep", "drop"]


@dataclass(frozen=True)
class LayoutOptions:
    """What to read. Fields a layout does not use are ignored.

    Attributes:
        cameras: camera names to keep (Bridge: `images0`...; CALVIN: `static`, `gripper`; AVDC: folder names);
            None keeps every camera that all episodes have.
        actions: read actions (False: an actionless dataset that keeps every frame).
        unlabelled: "keep" or "drop" episodes without a language label; None: the layout's default (Bridge and
            generic keep them as action-only data with task "", CALVIN drops its unannotated play).
        depth: read depth cameras where the layout has them (CALVIN, generic).
        mapping: generic layout: the parsed mapping file (see `layouts.generic`).
        state_key: Bridge: `obs_dict.pkl` key of `observation.state` ("full_state" as BridgeData's authors, or
            "state").
        calvin_action: CALVIN: "rel_actions" (relative, scaled to [-1, 1]) or "actions" (absolute).
        calvin_caption: CALVIN: task text from the annotation's "ann" (sentence) or "task" (task id).
        play_len: CALVIN: frames per episode of unannotated play (with unlabelled="keep").
    """

    cameras: tuple[str, ...] | None = None
    actions: bool = True
    unlabelled: Unlabelled | None = None
    depth: bool = True
    mapping: dict[str, Any] | None = None
    state_key: str = "full_state"
    calvin_action: str = "rel_actions"
    calvin_caption: str = "ann"
    play_len: int = 64


@dataclass
class Listing:
    """The sorted inputs of one layout, how to read one, and the dataset's frame rate and robot type."""

    entries: list[Source | Skipped]
    read: Reader
    fps: int
    robot_type: str | None = None


ListEpisodes = Callable[[Path, LayoutOptions], Listing]
