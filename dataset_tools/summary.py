"""What one run of a dataset tool did, and its closing summary line (the same shape for all three tools)."""

from dataclasses import dataclass, field
from pathlib import Path

from dataset_tools.loading import Skipped

SKIPPED_FILE = Path("meta") / "videoglue_skipped.json"  # the inputs a run skipped or filtered, with the reasons


@dataclass
class ConversionSummary:
    """What one run did. `episodes` and `frames` count what this run wrote; `seconds` is its wall time.

    `written` is False when the run had nothing to do (an empty shard): then `root` was not created. `notes` are
    short facts about how the run read its input (e.g. "cameras as episodes"), printed in the summary line.
    """

    root: Path
    episodes: int = 0
    frames: int = 0
    already_present: int = 0
    skipped: list[Skipped] = field(default_factory=list)
    filtered: list[Skipped] = field(default_factory=list)
    seconds: float = 0.0
    report: Path | None = None
    notes: list[str] = field(default_factory=list)
    written: bool = True

    @property
    def frames_per_s(self) -> float:
        return self.frames / self.seconds if self.seconds > 0 else 0.0

    def line(self, name: str) -> str:
        """One closing line: episodes, frames, skipped, filtered, seconds, frames/s, destination, notes."""
        notes = f" [{'; '.join(self.notes)}]" if self.notes else ""
        if not self.written:
            return f"{name}: nothing written{notes}"
        present = f" ({self.already_present} already there)" if self.already_present else ""
        report = f" (see {self.report})" if self.report is not None and (self.skipped or self.filtered) else ""
        return (f"{name}: {self.episodes} episodes{present}, {self.frames} frames, {len(self.skipped)} skipped, "
                f"{len(self.filtered)} filtered{report}, {self.seconds:.1f} s, {self.frames_per_s:.1f} frames/s "
                f"-> {self.root}{notes}")


def empty_shard_note(shard: tuple[int, int], inputs: int) -> str:
    """What a run whose shard slice of the `inputs` is empty says (it writes nothing)."""
    return f"shard {shard[0]}/{shard[1]} has no inputs ({inputs} inputs in all)"


def empty_shard(root: Path, shard: tuple[int, int], inputs: int) -> ConversionSummary:
    """The summary of a shard whose slice of the `inputs` is empty: nothing is written."""
    return ConversionSummary(Path(root).resolve(), written=False, notes=[empty_shard_note(shard, inputs)])
