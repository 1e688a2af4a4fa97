"""Captions for a folder of videos: a CSV / JSON / JSONL manifest, sidecar `.txt` files, or Something-Something v2.

- Manifest: CSV with a `path` (relative to the videos folder) or `id` (file name without extension) column and a
  `caption` column; JSON as `{path_or_id: caption}` or a list of such rows; JSONL with one row per line. Every
  video under the folder needs a caption, and every manifest row a video.
- Sidecar: `clip.mp4` is captioned by the text of `clip.txt` beside it.
- Something-Something v2: `labels/*.json` lists of `{"id", "label", "template", ...}`, videos `<id>.webm`. The clips
  are the labelled entries (the unlabelled test split is left out); caption by `label` ("putting a pen on a box")
  or by `template` with the brackets removed ("Putting something on something"), optionally keeping only chosen
  templates.

`list_clips` returns the clips sorted by `natural_key` of their source id, mixed with a `Skipped` entry for every
problem (no caption, empty caption, no such video) so that `--shard` slices problems like clips.
"""

import csv
import io
import json
import re
from collections.abc import Iterable
from pathlib import Path
from typing import Any, Literal

from dataset_tools.clips import Clip
from dataset_tools.errors import ConversionError, SourceError, reading
from dataset_tools.loading import Skipped
from dataset_tools.sharding import natural_key
from dataset_tools.video_io import VIDEO_EXTENSIONS

CaptionBy = Literal["label", "template"]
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
def _is_ssv2(captions: Path) -> bool:
    if captions.is_dir():
        return True
    if captions.suffix.lower() != ".json":
        return False
    try:
        with reading(captions):
            loaded = json.loads(captions.read_text(encoding="utf-8"))
    except SourceError as exc:
        raise ConversionError(str(exc)) from exc
    return isinstance(loaded, list) and bool(loaded) and isinstance(loaded[0], dict) and "template" in loaded[0]


def _ssv2_entries(labels: Path) -> list[dict[str, Any]]:
    """The labelled entries of every `*.json` list under an SSv2 `labels` folder (or of one such file)."""
    files = sorted(labels.glob("*.json")) if labels.is_dir() else [labels]
    entries = []
    for file in files:
        try:
            with reading(file):
                loaded = json.loads(file.read_text(encoding="utf-8"))
        except SourceError as exc:
            raise ConversionError(str(exc)) from exc
        if isinstance(loaded, list):
            entries += [e for e in loaded if isinstance(e, dict) and "id" in e and "template" in e]
    if not entries:
        raise ConversionError(f"{labels}: no Something-Something v2 entries with id, label and template")
    return entries


def _ssv2_clips(videos: Path, labels: Path, caption_by: CaptionBy, templates: set[str]) -> list[Clip | Skipped]:
    entries: list[Clip | Skipped] = []
    for entry in _ssv2_entries(labels):
        template = str(entry["template"])
        if templates and _normalise_template(template) not in templates:
            continue
        video_id = str(entry["id"])
        video = next((videos / f"{video_id}{ext}" for ext in VIDEO_EXTENSIONS
                      if (videos / f"{video_id}{ext}").is_file()), None)
        if video is None:
            entries.append(Skipped(f"{video_id}.webm", str(videos / f"{video_id}.webm"),
                                   f"listed in {labels} but the video is missing"))
            continue
        caption = _strip_brackets(template) if caption_by == "template" else str(entry.get("label", ""))
        entries.append(_clip(video.name, video, caption))
    return entries


def _strip_brackets(template: str) -> str:
    return template.replace("[", "").replace("]", "")


def _normalise_template(template: str) -> str:
    return re.sub(r"\s+", " ", _strip_brackets(template)).strip().lower()
