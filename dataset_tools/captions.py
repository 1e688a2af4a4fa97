"""Captions for a folder of videos: a CSV / JSON / JSONL manifest, sidecar `.txt` files, or Something-Something v2.

- Manifest: CSV with a `path` (relative to the videos folder) or `id` (file name without extension) column and a
  `caption` column; JSON as `{path_or_id: caption}` or a list of such rows; JSONL with one row per line. Every
  video under the folder needs a caption, and every manifest row a video.
- Sidecar: `clip.mp4` is captioned by the text of `clip.txt` beside it.
- Something-Something v2 as released: a `labels/` folder (or one of its files) with `labels.json` (template ->
  class index as a string, `{"Putting something on something": "101"}`), `train.json` and `validation.json` (lists
  of `{"id": "78687", "label": "holding potato next to a bottle", "template": "Holding [something] next to
  [something]", "placeholders": [...]}`, ids as strings) and `test.json` (`[{"id": "1420"}]`: ids only). Videos are
  `<id>.webm`. Labelled entries become clips, captioned by `label` or by `template` with the brackets removed
  ("Putting something on something"), optionally keeping only chosen templates (checked against `labels.json`);
  test ids are unlabelled and listed as filtered.

`list_clips` returns the clips sorted by `natural_key` of their source id, mixed with a `Skipped` entry for every
problem (no caption, empty caption, no such video) so that `--shard` slices problems like clips.
"""

import csv
import difflib
import io
import json
import re
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, get_args

from dataset_tools.clips import Clip
from dataset_tools.errors import ConversionError, SourceError, reading
from dataset_tools.loading import Skipped
from dataset_tools.sharding import natural_key
from dataset_tools.video_io import VIDEO_EXTENSIONS

CaptionBy = Literal["label", "template"]
CAPTION_BY_CHOICES: tuple[str, ...] = get_args(CaptionBy)
_KEY_COLUMNS = ("path", "id", "video")
_CAPTION_COLUMNS = ("caption", "text", "label")


def list_videos(videos: Path) -> list[Path]:
    """Every video file under `videos` (recursively), sorted naturally by relative path."""
    files = [p for p in videos.rglob("*") if p.suffix.lower() in VIDEO_EXTENSIONS and p.is_file()]
    return sorted(files, key=lambda p: natural_key(p.relative_to(videos).as_posix()))


def list_clips(videos: Path, captions: Path | None = None, *, caption_by: CaptionBy = "label",
               templates: Iterable[str] = ()) -> list[Clip | Skipped]:
    """Match the videos under `videos` with their captions (see the module docstring).

    Args:
        videos: folder of video files.
        captions: a manifest file, an SSv2 `labels` folder or labels JSON file; None for sidecar `.txt` files.
        caption_by: SSv2 only: caption by "label" or by "template".
        templates: SSv2 only: keep only entries with these templates (brackets and case ignored).

    Raises:
        ConversionError: `videos` is not a folder, or the captions file cannot be read or has no usable columns.
    """
    if not videos.is_dir():
        raise ConversionError(f"{videos}: not a folder of videos")
    if captions is not None and not captions.exists():
        raise ConversionError(f"{captions}: no such captions file or folder")
    if captions is not None and _is_ssv2(captions):
        entries = _ssv2_clips(videos, captions, caption_by, set(map(_normalise_template, templates)))
    elif templates:
        raise ConversionError("--template only applies to Something-Something v2 labels")
    elif captions is None:
        entries = [_sidecar_clip(videos, path) for path in list_videos(videos)]
    else:
        entries = _manifest_clips(videos, captions, read_manifest(captions))
    return sorted(entries, key=lambda e: natural_key(e.source_id))


def read_manifest(path: Path) -> dict[str, str]:
    """Read a CSV / JSON / JSONL manifest into {path or id: caption}; raises `ConversionError` naming the file."""
    try:
        with reading(path):
            text = path.read_text(encoding="utf-8")
            if path.suffix.lower() == ".csv":
                rows: list[dict[str, Any]] = list(csv.DictReader(io.StringIO(text, newline="")))
            elif path.suffix.lower() == ".jsonl":
                rows = [json.loads(line) for line in text.splitlines() if line.strip()]
            else:
                loaded = json.loads(text)
                if isinstance(loaded, dict):
                    return {str(k): str(v) for k, v in loaded.items()}
                rows = loaded
    except SourceError as exc:
        raise ConversionError(str(exc)) from exc
    if not isinstance(rows, list) or not all(isinstance(row, dict) for row in rows):
        raise ConversionError(f"{path}: expected rows with a path or id and a caption")
    manifest = {}
    for number, row in enumerate(rows, start=1):
        key = next((row[c] for c in _KEY_COLUMNS if row.get(c) not in (None, "")), None)
        caption = next((row[c] for c in _CAPTION_COLUMNS if c in row), None)
        if key is None or caption is None:
            raise ConversionError(f"{path}: row {number} has no {'/'.join(_KEY_COLUMNS)} or no "
                                  f"{'/'.join(_CAPTION_COLUMNS)} (columns: {sorted(row)})")
        manifest[str(key)] = str(caption)
    return manifest


def _manifest_clips(videos: Path, manifest_path: Path, manifest: dict[str, str]) -> list[Clip | Skipped]:
    entries: list[Clip | Skipped] = []
    used = set()
    for video in list_videos(videos):
        relative = video.relative_to(videos).as_posix()
        keys = (relative, relative.rsplit(".", 1)[0], video.name, video.stem)
        key = next((k for k in keys if k in manifest), None)
        if key is None:
            entries.append(Skipped(relative, str(video), f"no caption for it in {manifest_path}"))
            continue
        used.add(key)
        entries.append(_clip(relative, video, manifest[key]))
    for key in sorted(set(manifest) - used):
        entries.append(Skipped(key, str(manifest_path), f"lists {key!r} but there is no such video under {videos}"))
    return entries


def _sidecar_clip(videos: Path, video: Path) -> Clip | Skipped:
    relative = video.relative_to(videos).as_posix()
    sidecar = video.with_suffix(".txt")
    if not sidecar.is_file():
        return Skipped(relative, str(video), f"no caption: {sidecar.name} is missing (or pass --captions)")
    try:
        with reading(sidecar):
            text = sidecar.read_text(encoding="utf-8")
    except SourceError as exc:
        return Skipped(relative, exc.path, exc.reason)
    return _clip(relative, video, text)


def _clip(relative: str, video: Path, caption: str) -> Clip | Skipped:
    caption = caption.strip()
    if not caption:
        return Skipped(relative, str(video), "empty caption")
    return Clip(relative, str(video), caption)


# -- Something-Something v2 ---------------------------------------------------------------------------------------
_SSV2_FILES = ("labels.json ({template: class index}), train.json / validation.json ([{id, label, template, "
               "placeholders}]) or test.json ([{id}])")


@dataclass
class _Ssv2Labels:
    """The content of an SSv2 labels folder: labelled entries, unlabelled (test) ids, and the template index."""

    labelled: list[dict[str, Any]] = field(default_factory=list)
    unlabelled: list[str] = field(default_factory=list)
    templates: set[str] = field(default_factory=set)


def _is_ssv2(captions: Path) -> bool:
    if captions.is_dir():
        return True
    if captions.suffix.lower() != ".json":
        return False
    return _ssv2_kind(_load_json(captions)) is not None


def _load_json(path: Path) -> Any:
    try:
        with reading(path):
            return json.loads(path.read_text(encoding="utf-8"))
    except SourceError as exc:
        raise ConversionError(str(exc)) from exc


def _ssv2_kind(loaded: Any) -> Literal["index", "labelled", "unlabelled"] | None:
    """Which SSv2 labels file `loaded` is: the template index, a labelled split, the test split, or none."""
    if isinstance(loaded, dict) and loaded and all(isinstance(v, str) and v.isdigit() for v in loaded.values()):
        return "index"
    if not (isinstance(loaded, list) and loaded and all(isinstance(e, dict) and "id" in e for e in loaded)):
        return None
    if all("template" in e for e in loaded):
        return "labelled"
    return "unlabelled" if all(set(e) == {"id"} for e in loaded) else None


def _ssv2_labels(labels: Path) -> _Ssv2Labels:
    """Read every `*.json` of an SSv2 `labels` folder (or one such file).

    Raises:
        ConversionError: a file that is none of SSv2's label files, only the template index, or no entries.
    """
    files = sorted(labels.glob("*.json")) if labels.is_dir() else [labels]
    found = _Ssv2Labels()
    for file in files:
        loaded = _load_json(file)
        kind = _ssv2_kind(loaded)
        if kind is None:
            raise ConversionError(f"{file}: not a Something-Something v2 labels file; expected {_SSV2_FILES}")
        if kind == "index":
            found.templates |= {_normalise_template(t) for t in loaded}
        elif kind == "labelled":
            found.labelled += loaded
        else:
            found.unlabelled += [str(e["id"]) for e in loaded]
    if not found.labelled and not found.unlabelled:
        what = "only the template index (template -> class number), no clips" if found.templates else "no files"
        raise ConversionError(f"{labels}: {what}; pass the labels folder or train.json / validation.json")
    return found


def _ssv2_clips(videos: Path, labels_path: Path, caption_by: CaptionBy, templates: set[str]) -> list[Clip | Skipped]:
    """The clips under `videos` (searched recursively, `<id>.<video extension>`) that the labels name.

    A labelled clip becomes a `Clip`; a clip of another template than those chosen, or of the test split (an id
    without label), is filtered; a video whose name is no id of any labels file is a problem (never dropped
    silently). Clips the labels list but `videos` lacks are expected when converting a subset: they are counted in
    one filtered entry, not listed one by one.

    Raises:
        ConversionError: no video under `videos` is an id of the labels (naming an example of each), or two videos
            share an id.
    """
    labels = _ssv2_labels(labels_path)
    _check_templates(templates, labels, labels_path)
    present = _ssv2_index(videos)
    labelled_ids = {str(e["id"]) for e in labels.labelled}
    known = labelled_ids | set(labels.unlabelled)
    if present and not known & set(present):
        example_id = min(known, key=natural_key) if known else "?"
        example = next(iter(present.values())).relative_to(videos)
        raise ConversionError(f"{videos}: none of its {len(present)} videos (e.g. {example}) is an id of "
                              f"{labels_path} ({len(known)} ids, e.g. {example_id!r}); --videos must hold SSv2's "
                              f"<id>.webm clips")
    entries: list[Clip | Skipped] = []
    for entry in labels.labelled:
        video = present.get(str(entry["id"]))
        if video is None:
            continue
        relative = video.relative_to(videos).as_posix()
        template = str(entry["template"])
        if templates and _normalise_template(template) not in templates:
            entries.append(Skipped(relative, str(video), f"template {template!r} not chosen (--template)",
                                   filtered=True))
            continue
        caption = _strip_brackets(template) if caption_by == "template" else str(entry.get("label", ""))
        entries.append(_clip(relative, video, caption))
    for video_id in labels.unlabelled:
        if video_id in present and video_id not in labelled_ids:
            video = present[video_id]
            entries.append(Skipped(video.relative_to(videos).as_posix(), str(video),
                                   "unlabelled (test split: an id without label or template)", filtered=True))
    for video_id, video in present.items():
        if video_id not in known:
            entries.append(Skipped(video.relative_to(videos).as_posix(), str(video),
                                   f"its name is no id of any labels file in {labels_path}"))
    absent = len(known - set(present))
    if absent:
        entries.append(Skipped(f"{labels_path.name} ({absent} clips)", str(labels_path),
                               f"{absent} clips the labels list are not under {videos} (converting a subset: left "
                               f"out)", filtered=True))
    return entries


def _ssv2_index(videos: Path) -> dict[str, Path]:
    """{id: video file} of every video under `videos` (recursively), the id being the file name's stem.

    Raises:
        ConversionError: two videos with the same id.
    """
    index: dict[str, Path] = {}
    for video in list_videos(videos):
        if video.stem in index:
            raise ConversionError(f"{videos}: two videos for id {video.stem!r}: {index[video.stem]} and {video}")
        index[video.stem] = video
    return index


def _check_templates(templates: set[str], labels: _Ssv2Labels, labels_path: Path) -> None:
    """Every chosen template must exist (in labels.json, or else in the labelled entries)."""
    known = labels.templates or {_normalise_template(str(e["template"])) for e in labels.labelled}
    for template in sorted(templates - known):
        close = difflib.get_close_matches(template, sorted(known), n=3)
        raise ConversionError(f"--template {template!r} is not a template of {labels_path}"
                              + (f"; close ones: {close}" if close else ""))


def _strip_brackets(template: str) -> str:
    return template.replace("[", "").replace("]", "")


def _normalise_template(template: str) -> str:
    return re.sub(r"\s+", " ", _strip_brackets(template)).strip().lower()
