"""RLDS datasets as TFDS writes them (Open-X-Embodiment: Bridge, fractal, ...) -> episodes, without TensorFlow.

A dataset version folder `<name>/<version>/` holds `features.json` (TFDS's description of every feature) and shards
`<name>-<split>.tfrecord-<i>-of-<n>`; every record of a shard is one episode, a `tf.train.Example` whose step features
are flattened as `steps/<path>` with the values of all T steps concatenated (`dataset_tools.tfrecord`). Read:
- cameras: the RGB `Image` features under `steps/observation/` (JPEG or PNG bytes, one per step), as
  `observation.images.<name>` (`image_0`, ...). A camera that is blank (one colour in every frame) in the first episode
  is left out, as Open-X pads missing cameras that way, unless `--cameras` names it;
- `action`: `steps/action`, a float vector per step, or a dict of them, concatenated in `features.json`'s order (the
  order is in the summary notes);
- `observation.state`: `steps/observation/state` when there is one;
- the task: the first step's `language_instruction` (or `observation/natural_language_instruction`, fractal's name);
  episodes without one are kept with task "" (or dropped with `--unlabelled drop`).
Every split's shards are read (sorted by split, then shard). RLDS records no frame rate: known datasets have theirs
(`FPS`), others need `--fps`. `input_dir` is the version folder or a folder above exactly one of them.
"""

import json
from dataclasses import dataclass
from functools import partial
from pathlib import Path
from typing import Any

import cv2
import numpy as np

from dataset_tools.episode import Episode
from dataset_tools.errors import ConversionError, Filtered, SourceError, reading
from dataset_tools.layouts.base import LayoutOptions, Listing
from dataset_tools.loading import Skipped, Source
from dataset_tools.sharding import natural_key
from dataset_tools.tfrecord import parse_example, read_record, record_offsets
from lerobot_videoglue.keys import STATE_KEY, camera_keys

EXPECTED = "<name>/<version>/ with features.json and <name>-<split>.tfrecord-<i>-of-<n> shards (TFDS / RLDS)"
FPS: dict[str, int] = {"bridge_dataset": 5, "bridge": 5, "fractal20220817_data": 3}  # control rates (Hz)
ROBOTS: dict[str, str] = {"bridge_dataset": "widowx", "bridge": "widowx", "fractal20220817_data": "google_robot"}
INSTRUCTION_KEYS = ("language_instruction", "observation/natural_language_instruction",
                    "observation/language_instruction")
STEPS = "steps/"


@dataclass(frozen=True)
class Spec:
    """One TFDS feature: `kind` "image", "tensor" or "text", its dtype and shape (None: unknown or variable)."""

    kind: str
    dtype: str | None = None
    shape: tuple[int, ...] | None = None


@dataclass(frozen=True)
class RLDSEpisode(Source):
    """The record at byte `offset` of the shard `path`, with what to read from it."""

    offset: int
    cameras: tuple[str, ...]
    action: tuple[str, ...]
    action_width: int
    state: bool
    instruction: str | None


def list_episodes(input_dir: Path, options: LayoutOptions) -> Listing:
    """Every record of every shard of the dataset at (or under) `input_dir`.

    Raises:
        ConversionError: no or several `features.json`, no shard, a features.json without steps, cameras or a
            float action, a chosen camera that is not there, or a shard whose framing is broken.
    """
    folder = _version_folder(input_dir)
    steps = steps_features(folder / "features.json")
    shards = sorted((p for p in folder.iterdir() if ".tfrecord-" in p.name), key=lambda p: natural_key(p.name))
    if not shards:
        raise ConversionError(f"{folder}: features.json but no *.tfrecord-* shards; expected {EXPECTED}")
    images = sorted((name for name, spec in steps.items() if spec.kind == "image" and name.startswith("observation/")
                     and (spec.shape is None or spec.shape[-1] == 3)), key=natural_key)
    action, action_width = _action(steps, folder)
    notes = [f"action = {' + '.join(action)}" if len(action) > 1 else "", f"splits {_splits(shards)}"]
    if not options.actions:
        action, action_width = (), 0
    instruction = next((key for key in INSTRUCTION_KEYS if steps.get(key, Spec("")).kind == "text"), None)
    try:
        offsets = [(shard, offset) for shard in shards for offset in record_offsets(shard)]
    except SourceError as exc:
        raise ConversionError(str(exc)) from exc
    if not offsets:
        raise ConversionError(f"{folder}: its {len(shards)} shards hold no records")
    cameras = _cameras(options, images, offsets[0], folder, notes)
    state = "observation/state" in steps and steps["observation/state"].kind == "tensor"
    keep_unlabelled = (options.unlabelled or "keep") == "keep"
    entries: list[Source | Skipped] = []
    for shard, offset in offsets:
        source_id = f"{shard.name}@{offset}"
        entries.append(RLDSEpisode(source_id, str(shard), offset, cameras, action, action_width, state, instruction))
    read = partial(read_episode, keep_unlabelled=keep_unlabelled)
    name = folder.parent.name
    return Listing(entries, read, FPS.get(name, 0), robot_type=ROBOTS.get(name), notes=[n for n in notes if n])


def read_episode(ref: RLDSEpisode, keep_unlabelled: bool = True) -> Episode:
    """{observation.images.<camera>: (T, H, W, 3) uint8, action: (T, A), observation.state: (T, S)} of one record.

    Raises:
        SourceError: a record that fails its checksum or is not an Example, a missing feature, values that do not
            split into T steps, or an image that does not decode.
        Filtered: an episode without instruction with `keep_unlabelled` False.
    """
    path = Path(ref.path)
    where = f"record at byte {ref.offset}"
    features = parse_example(read_record(path, ref.offset), path)
    length = _step_count(features, ref, path, where)
    arrays: dict[str, np.ndarray] = {}
    for camera in ref.cameras:
        arrays[camera_keys(camera.removeprefix("observation/")).image] = _images(features, camera, length, path, where)
    if ref.action:
        arrays["action"] = np.concatenate([_rows(features, key, length, path, where) for key in ref.action], axis=1)
        if arrays["action"].shape[1] != ref.action_width:
            raise SourceError(path, f"{where}: actions of width {arrays['action'].shape[1]}; features.json declares "
                                    f"{ref.action_width}")
    if ref.state:
        arrays[STATE_KEY] = _rows(features, "observation/state", length, path, where)
    task = ""
    if ref.instruction is not None:
        values = features.get(STEPS + ref.instruction) or [b""]
        task = values[0].decode("utf-8", errors="replace").strip()
    if not task and not keep_unlabelled:
        raise Filtered(path, f"{where}: no language instruction (--unlabelled drop)")
    return Episode(ref.source_id, ref.path, task, arrays)


# ---------------------------------------------------------------------------------------------------- features.json
def steps_features(path: Path) -> dict[str, Spec]:
    """The step features of a TFDS `features.json`, by their path below `steps` ("observation/image_0", "action",
    "action/world_vector", ...); dict-valued features appear as their leaves.

    Raises:
        ConversionError: the file is not JSON, or describes no `steps` sequence.
    """
    try:
        described = json.loads(path.read_text())
        steps = described["featuresDict"]["features"]["steps"]["sequence"]["feature"]
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise ConversionError(f"{path}: not a TFDS features.json with a `steps` sequence (RLDS) ({exc!r})") from None
    leaves: dict[str, Spec] = {}
    _walk(steps, "", leaves)
    return leaves


def _walk(node: dict[str, Any], prefix: str, leaves: dict[str, Spec]) -> None:
    if "featuresDict" in node:
        for name, child in node["featuresDict"]["features"].items():
            _walk(child, f"{prefix}{name}/", leaves)
        return
    name = prefix.rstrip("/")
    for kind in ("image", "tensor"):
        if kind in node:
            dims = node[kind].get("shape", {}).get("dimensions")
            shape = tuple(int(d) for d in dims) if dims is not None else ()
            leaves[name] = Spec(kind, node[kind].get("dtype"), None if any(d < 0 for d in shape) else shape)
            return
    leaves[name] = Spec("text" if "text" in node else "other")


def _version_folder(input_dir: Path) -> Path:
    if not input_dir.is_dir():
        raise ConversionError(f"{input_dir}: not a folder; expected {EXPECTED}")
    found = sorted(p.parent for p in input_dir.rglob("features.json"))
    if not found:
        raise ConversionError(f"{input_dir}: no features.json under it; expected {EXPECTED}")
    if len(found) > 1:
        listed = ", ".join(str(p) for p in found[:5])
        raise ConversionError(f"{input_dir} holds {len(found)} RLDS datasets ({listed}); pass one as --input")
    return found[0]


def _action(steps: dict[str, Spec], folder: Path) -> tuple[tuple[str, ...], int]:
    """The action's feature paths (one, or a dict's float leaves in order) and its width."""
    keys = tuple(k for k, s in steps.items() if (k == "action" or k.startswith("action/")) and s.kind == "tensor")
    floats = tuple(k for k in keys if (steps[k].dtype or "").startswith("float") and steps[k].shape is not None
                   and len(steps[k].shape) <= 1)
    if not floats:
        raise ConversionError(f"{folder}/features.json: no float `action` among the steps' features "
                              f"{sorted(steps)}; pass --no-actions for video only")
    return floats, sum(int(np.prod(steps[k].shape)) for k in floats)


def _cameras(options: LayoutOptions, images: list[str], first: tuple[Path, int], folder: Path,
             notes: list[str]) -> tuple[str, ...]:
    named = {name.removeprefix("observation/"): name for name in images}
    if options.cameras is not None:
        unknown = [c for c in options.cameras if c not in named]
        if unknown:
            raise ConversionError(f"--cameras {','.join(unknown)}: not in {folder}/features.json (cameras: "
                                  f"{sorted(named)})")
        return tuple(named[c] for c in options.cameras)
    if not images:
        raise ConversionError(f"{folder}/features.json: no RGB image under steps/observation; expected cameras")
    shard, offset = first
    try:
        features = parse_example(read_record(shard, offset), shard)
        blank = [name for name in images if _is_blank(features.get(STEPS + name) or [])]
    except SourceError as exc:
        raise ConversionError(str(exc)) from exc
    if blank:
        notes.append(f"left out blank cameras {[b.removeprefix('observation/') for b in blank]} (--cameras keeps "
                     "them)")
    kept = tuple(name for name in images if name not in blank)
    if not kept:
        raise ConversionError(f"{shard}: every camera of the first episode is blank ({list(named)})")
    return kept


def _is_blank(encoded: list[bytes]) -> bool:
    """Whether every frame decodes to one colour (Open-X's padding of a missing camera); False if none decode."""
    frames = [cv2.imdecode(np.frombuffer(e, np.uint8), cv2.IMREAD_COLOR) for e in encoded]
    return bool(frames) and all(f is not None and f.min() == f.max() for f in frames)


def _splits(shards: list[Path]) -> str:
    return ", ".join(sorted({p.name.split(".tfrecord-")[0].rsplit("-", 1)[-1] for p in shards}))


# ---------------------------------------------------------------------------------------------------- one record
def _step_count(features: dict[str, Any], ref: RLDSEpisode, path: Path, where: str) -> int:
    for key in ("is_first", *ref.cameras):
        if STEPS + key in features:
            return len(features[STEPS + key])
    raise SourceError(path, f"{where}: no steps/is_first nor camera values; not an RLDS episode")


def _rows(features: dict[str, Any], key: str, length: int, path: Path, where: str) -> np.ndarray:
    values = features.get(STEPS + key)
    if values is None or isinstance(values, list):
        raise SourceError(path, f"{where}: no numeric steps/{key}")
    if length == 0 or values.size % length:
        raise SourceError(path, f"{where}: steps/{key} has {values.size} values for {length} steps")
    return values.reshape(length, -1).astype(np.float64)


def _images(features: dict[str, Any], camera: str, length: int, path: Path, where: str) -> np.ndarray:
    encoded = features.get(STEPS + camera)
    if not isinstance(encoded, list) or len(encoded) != length:
        count = len(encoded) if encoded is not None else 0
        raise SourceError(path, f"{where}: steps/{camera} has {count} images for {length} steps")
    frames = []
    with reading(path):
        for t, data in enumerate(encoded):
            frame = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)
            if frame is None:
                raise SourceError(path, f"{where}: steps/{camera} image {t} does not decode")
            frames.append(cv2.cvtColor(frame, cv2.COLOR_BGR2RGB))
    if len({f.shape for f in frames}) != 1:
        raise SourceError(path, f"{where}: steps/{camera} images differ in size")
    return np.stack(frames)
