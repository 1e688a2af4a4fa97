"""Meta-World v3 task catalogue: names, language instructions and the bodies that make up each task's object.

Kept free of `metaworld` and `mujoco` imports so configs can validate task names cheaply at plugin discovery.
The instructions are LeRobot's own (`lerobot/envs/metaworld_config.json`), so policies trained here and on
LeRobot's Meta-World datasets see the same strings.
"""

import json
import os
from collections.abc import Sequence
from functools import cache
from importlib.util import find_spec
from pathlib import Path

META_WORLD_FPS = 80  # simulation steps per second: frame_skip 5 x timestep 2.5 ms
MAX_PATH_LENGTH = 500  # Meta-World raises past this many steps in one episode
MUJOCO_GL_DEFAULT = "egl"  # offscreen rendering without a display, unless the user chose a backend
DEFAULT_CAMERA = "corner2"  # the env's, the demos' and the benchmarks' camera unless one is chosen
ACTION_DIM = 4  # a Meta-World action: hand displacement dx, dy, dz and the gripper, each in [-1, 1]


def use_default_mujoco_gl() -> None:
    """Set `MUJOCO_GL` to `MUJOCO_GL_DEFAULT` unless the user chose one (read when `mujoco` is first imported)."""
    os.environ.setdefault("MUJOCO_GL", MUJOCO_GL_DEFAULT)

# The body whose subtree of geoms is "the object" of each task: the thing the robot must move. Selected by
# name (MuJoCo ids differ between model versions; AVDC's numeric ids are from the v2 fork and do not apply).
OBJECT_BODIES: dict[str, tuple[str, ...]] = {
    "assembly-v3": ("RoundNut",),
    "basketball-v3": ("bsktball",),
    "bin-picking-v3": ("obj",),
    "box-close-v3": ("boxbodytop",),
    "button-press-topdown-v3": ("button",),
    "button-press-topdown-wall-v3": ("button",),
    "button-press-v3": ("button",),
    "button-press-wall-v3": ("button",),
    "coffee-button-v3": ("cmbutton",),
    "coffee-pull-v3": ("obj",),
    "coffee-push-v3": ("obj",),
    "dial-turn-v3": ("dial",),
    "disassemble-v3": ("RoundNut",),
    "door-close-v3": ("door_link",),
    "door-lock-v3": ("lock_link",),
    "door-open-v3": ("door_link",),
    "door-unlock-v3": ("lock_link",),
    "hand-insert-v3": ("obj",),
    "drawer-close-v3": ("drawer_link",),
    "drawer-open-v3": ("drawer_link",),
    "faucet-open-v3": ("faucet_link2",),
    "faucet-close-v3": ("faucet_link2",),
    "hammer-v3": ("hammerbody",),
    "handle-press-side-v3": ("handle_link",),
    "handle-press-v3": ("handle_link",),
    "handle-pull-side-v3": ("handle_link",),
    "handle-pull-v3": ("handle_link",),
    "lever-pull-v3": ("lever_link1",),
    "pick-place-wall-v3": ("obj",),
    "pick-out-of-hole-v3": ("obj",),
    "pick-place-v3": ("obj",),
    "plate-slide-v3": ("puck_channel",),
    "plate-slide-side-v3": ("puck_channel",),
    "plate-slide-back-v3": ("puck_channel",),
    "plate-slide-back-side-v3": ("puck_channel",),
    "peg-insert-side-v3": ("peg",),
    "peg-unplug-side-v3": ("plug1",),
    "soccer-v3": ("soccer_ball",),
    "stick-push-v3": ("stick",),
    "stick-pull-v3": ("stick",),
    "push-v3": ("obj",),
    "push-wall-v3": ("obj",),
    "push-back-v3": ("obj",),
    "reach-v3": ("obj",),
    "reach-wall-v3": ("obj",),
    "shelf-place-v3": ("obj",),
    "sweep-into-v3": ("obj",),
    "sweep-v3": ("obj",),
    "window-open-v3": ("windowb_a",),
    "window-close-v3": ("windowb_a",),
}

# The part of the object AVDC's pipeline samples points on (the thing to grasp or push), for AVDC's 11 tasks: the
# reference's per-task geoms (`name2maskid.json`), selected here by name. An entry is a geom name, a mesh name, or
# "<body>#<k>" (the body's k-th geom) for unnamed geoms without a mesh; it must match a visible geom in the task's
# object subtree. The whole door body would put door-open's grasp point on the panel instead of the handle.
MASK_GEOMS: dict[str, tuple[str, ...]] = {
    "assembly-v3": ("WrenchHandle", "asmbly_peg#2"),
    "basketball-v3": ("basketballinner", "basketballouter"),
    "button-press-topdown-v3": ("btnGeom", "stopbuttonrod"),
    "button-press-v3": ("btnGeom", "stopbuttonrod"),
    "door-close-v3": ("door", "handle"),
    "door-open-v3": ("handle",),
    "faucet-close-v3": ("faucethandle1", "faucet_link2#2"),
    "faucet-open-v3": ("faucethandle1", "faucet_link2#2"),
    "hammer-v3": ("HammerHandle",),
    "handle-press-v3": ("handle_press_grip", "handle_press_lever"),
    "shelf-place-v3": ("objGeom",),
}
AVDC_TASKS: tuple[str, ...] = (
    "door-open-v3", "door-close-v3", "basketball-v3", "shelf-place-v3", "button-press-v3", "button-press-topdown-v3",
    "faucet-close-v3", "faucet-open-v3", "handle-press-v3", "hammer-v3", "assembly-v3",
)
# The reference's grasp-or-push table (its `name2mode.json`): more reliable than deciding from a noisy first plan.
AVDC_MODES: dict[str, str] = {
    "door-open-v3": "push", "door-close-v3": "push", "button-press-v3": "push", "button-press-topdown-v3": "push",
    "faucet-open-v3": "push", "faucet-close-v3": "push", "handle-press-v3": "push",
    "basketball-v3": "grasp", "shelf-place-v3": "grasp", "hammer-v3": "grasp", "assembly-v3": "grasp",
}

# Cameras of the Meta-World model, and those whose xyaxes make them render upside-down (rotated 180 degrees).
CAMERAS: tuple[str, ...] = ("corner", "corner2", "corner3", "topview", "behindGripper", "gripperPOV")
UPSIDE_DOWN_CAMERAS: frozenset[str] = frozenset({"corner", "corner2", "corner3"})
FIXED_CAMERAS: tuple[str, ...] = ("corner", "corner2", "corner3", "topview")  # the others ride on the hand


@cache
def task_descriptions() -> dict[str, str]:
    """Task name -> natural-language instruction, e.g. 'door-open-v3' -> 'Open a door with a revolving joint'."""
    (lerobot_dir,) = find_spec("lerobot").submodule_search_locations  # found without importing LeRobot (slow)
    text = (Path(lerobot_dir) / "envs" / "metaworld_config.json").read_text()
    return dict(json.loads(text)["TASK_DESCRIPTIONS"])


def task_names() -> list[str]:
    """All 50 Meta-World v3 task names, sorted."""
    return sorted(task_descriptions())


def parse_tasks(spec: str, field_name: str = "task") -> list[str]:
    """Split a comma list of v3 task names and check each one.

    Raises:
        ValueError: naming the field, the unknown task(s) and listing the valid names.
    """
    tasks = [t.strip().removeprefix("metaworld-") for t in spec.split(",") if t.strip()]
    if not tasks:
        raise ValueError(f"`{field_name}` is empty; give one Meta-World v3 task or a comma list, e.g. door-open-v3")
    unknown = [t for t in tasks if t not in task_descriptions()]
    if unknown:
        raise ValueError(
            f"`{field_name}`: unknown Meta-World task(s) {unknown}. Valid v3 names: {', '.join(task_names())}"
        )
    return tasks


def parse_cameras(spec: str, field_name: str = "camera") -> list[str]:
    """Split a comma list of camera names and check each one against the Meta-World model's cameras."""
    cameras = [c.strip() for c in spec.split(",") if c.strip()]
    unknown = [c for c in cameras if c not in CAMERAS]
    if not cameras or unknown:
        raise ValueError(f"`{field_name}`: unknown camera(s) {unknown or [spec]}. Valid: {', '.join(CAMERAS)}")
    if len(set(cameras)) != len(cameras):
        raise ValueError(f"`{field_name}`: camera listed twice in {spec!r}")
    return cameras


Crop = tuple[float, float, float]  # a camera window (top, left, side), fractions of the full frame


def check_crop(crop: Sequence[float], field_name: str = "crop") -> Crop:
    """A view's crop (top, left, side), fractions of the full frame, as floats.

    Raises:
        ValueError: not 3 numbers with 0 < side <= 1 and the window inside the frame; the message names the field.
    """
    if len(crop) != 3:
        raise ValueError(f"`{field_name}` must be (top, left, side), fractions of the frame, got {tuple(crop)}")
    top, left, side = (float(v) for v in crop)
    if not (0 < side <= 1 and 0 <= top and 0 <= left and top + side <= 1 + 1e-9 and left + side <= 1 + 1e-9):
        raise ValueError(f"`{field_name}` (top, left, side) = {tuple(crop)} must have 0 < side <= 1 and a window "
                         "inside the frame (top, left >= 0, top + side <= 1, left + side <= 1)")
    return top, left, side


def parse_crop(spec: str, field_name: str = "crop") -> Crop:
    """"top,left,side" (fractions of the frame) -> `check_crop`'s tuple."""
    try:
        values = [float(v) for v in spec.split(",")]
    except ValueError:
        raise ValueError(f"`{field_name}`: expected three numbers top,left,side, got {spec!r}") from None
    return check_crop(values, field_name)


def crop_window(image_size: int, crop: Sequence[float] | None) -> tuple[int, tuple[int, int]]:
    """(render side, (top, left) pixel offset of the window) for an `image_size` view of the `crop` = (top, left,
    side) window (`check_crop`); (image_size, (0, 0)) without a crop."""
    if crop is None:
        return image_size, (0, 0)
    top, left, side = check_crop(crop)
    render = round(image_size / side)
    return render, (min(round(top * render), render - image_size), min(round(left * render), render - image_size))
