"""AVDC's released iTHOR navigation data -> episodes: `<root>/<target>/<episode>/frames/<frame>.png`.

As released (flow-diffusion/AVDC, `datasets/thor/thor_dataset`): one folder per target object ("Bread"), episode
folders `000`, `001`, ... each holding `frames/00.png`, `frames/01.png`, ... (64 x 64 RGB, numbered from 0). There is
no camera level and no action. One episode per episode folder, with the video `observation.images.main` and the
target's name as `task` (what AVDC prompts its iTHOR model with). The frames are navigation steps, not samples of a
clock: the dataset stores one frame per second (`THOR_FPS`) unless `--fps` says otherwise.
"""

from dataclasses import dataclass
from pathlib import Path

from dataset_tools.episode import Episode
from dataset_tools.errors import ConversionError
from dataset_tools.layouts.avdc import FRAME_PATTERN
from dataset_tools.layouts.base import LayoutOptions, Listing
from dataset_tools.layouts.files import first_file, numbered_files, read_rgb_sequence, subfolders
from dataset_tools.loading import Skipped, Source
from lerobot_videoglue.keys import MAIN_CAMERA, camera_keys

THOR_FPS = 1
EXPECTED = "<target>/<episode>/frames/<frame>.png (AVDC's iTHOR data, e.g. Bread/000/frames/00.png)"


@dataclass(frozen=True)
class ThorEpisode(Source):
    """The `frames/` folder (`path`) of one episode, with its target as the task."""

    task: str


def list_episodes(input_dir: Path, options: LayoutOptions) -> Listing:
    """Every (target, episode) under `input_dir`, sorted by target then episode number.

    Raises:
        ConversionError: a tree without the released shape (the message shows what it found), or --cameras given.
    """
    if options.cameras:
        raise ConversionError(f"--layout avdc-thor has one camera (its video is {camera_keys(MAIN_CAMERA).image}): "
                              f"drop --cameras")
    example = first_file(input_dir, "*.png")
    if example is None:
        raise ConversionError(f"{input_dir}: no PNG frames under it; expected {EXPECTED}")
    if len(example.parts) != 4 or example.parts[2] != "frames":
        hint = ("; that is AVDC's Meta-World layout <task>/<camera>/<episode>/<frame>.png: pass --layout avdc"
                if len(example.parts) == 4 else "")
        raise ConversionError(f"{input_dir}: found {example}, expected {EXPECTED}{hint}")
    entries: list[Source | Skipped] = []
    for target in subfolders(input_dir):
        for episode in subfolders(target):
            source_id, frames = f"{target.name}/{episode.name}", episode / "frames"
            if frames.is_dir():
                entries.append(ThorEpisode(source_id, str(frames), target.name))
            else:
                entries.append(Skipped(source_id, str(episode), f"no frames/ folder in it; expected {EXPECTED}"))
    return Listing(entries, read_episode, THOR_FPS)


def read_episode(ref: ThorEpisode) -> Episode:
    """{observation.images.main: (N, H, W, 3) uint8} of one episode, every frame.

    Raises:
        SourceError: frames not numbered 0..N-1 or undecodable PNGs.
    """
    frames = read_rgb_sequence(numbered_files(Path(ref.path), FRAME_PATTERN))
    return Episode(ref.source_id, ref.path, ref.task, {camera_keys(MAIN_CAMERA).image: frames})
