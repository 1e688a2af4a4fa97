"""Options and listing types shared by the layout readers."""

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, get_args

from dataset_tools.loading import Reader, Skipped, Source

Unlabelled = Literal["keep", "drop"]
StateKey = Literal["full_state", "state"]
CalvinAction = Literal["rel_actions", "actions"]
CalvinCaption = Literal["ann", "task"]
CamerasAs = Literal["views", "episodes"]
UNLABELLED_CHOICES: tuple[str, ...] = get_args(Unlabelled)
STATE_KEY_CHOICES: tuple[str, ...] = get_args(StateKey)
CALVIN_ACTION_CHOICES: tuple[str, ...] = get_args(CalvinAction)
CALVIN_CAPTION_CHOICES: tuple[str, ...] = get_args(CalvinCaption)
CAMERAS_AS_CHOICES: tuple[str, ...] = get_args(CamerasAs)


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
        cameras_as: AVDC: "views" (the camera folders of a task show the same episodes from several cameras: one
            episode with a video per camera) or "episodes" (each camera folder holds its own rollouts: each becomes an
            episode with one video, `observation.images.main`).
        allow_pickle: every layout reads its pickles with a restricted unpickler (plain data and NumPy arrays; nothing
            runs); True unpickles what that refuses with plain pickle, which runs code stored in the files (trusted
            files only).
    """

    cameras: tuple[str, ...] | None = None
    actions: bool = True
    unlabelled: Unlabelled | None = None
    depth: bool = True
    mapping: dict[str, Any] | None = None
    state_key: StateKey = "full_state"
    calvin_action: CalvinAction = "rel_actions"
    calvin_caption: CalvinCaption = "ann"
    play_len: int = 64
    cameras_as: CamerasAs = "views"
    allow_pickle: bool = False


@dataclass
class Listing:
    """The sorted inputs of one layout, how to read one, the dataset's frame rate and robot type, and `notes` on how
    the input was read (shown in the summary line)."""

    entries: list[Source | Skipped]
    read: Reader
    fps: int
    robot_type: str | None = None
    notes: list[str] = field(default_factory=list)


ListEpisodes = Callable[[Path, LayoutOptions], Listing]
