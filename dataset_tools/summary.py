"""What one run of a dataset tool did, and its closing summary line (the same shape for all three tools)."""

from dataclasses import dataclass, field
from pathlib import Path

from dataset_tools.loading import Skipped

SKIPPED_FILE = Path("meta") / "videoglue_skipped.json"  # the inputs a run skipped or filtered, with the reasons


@dataclass
class RunSummary:
    """What one run of a tool did: `frames` written in `seconds` of wall time into `root`. `written` is False when the
    run had nothing to do (an empty shard): then `root` was not created. `notes` are short facts about how the run
    read its input (e.g. "cameras as episodes"), printed at the end of the summary line."""

    root: Path
    frames: int = 0
    seconds: float = 0.0
    notes: list[str] = field(default_factory=list)
    written: bool = True

    @property
    def frames_per_s(self) -> float:
        return self.frames / self.seconds if self.seconds > 0 else 0.0

    def line(self, name: str) -> str:
        """One closing line: "<name>: <what was written>, <seconds> s, <frames/s> frames/s -> <root> [<notes>]"."""
        notes = f" [{'; '.join(self.notes)}]" if self.notes else ""
        if not self.written:
            return f"{name}: nothing written{notes}"
        return f"{name}: {self.details()}, {self.seconds:.1f} s, {self.frames_per_s:.1f} frames/s -> {self.root}{notes}"

    def details(self) -> str:
        """The tool's own counts in the summary line."""
        return f"{self.frames} frames"


@dataclass
class ConversionSummary(RunSummary):
    """A converter's run: `episodes` written (`already_present` kept from an earlier run), inputs `skipped` as bad or
    `filtered` by an option, and the report file listing them."""

    episodes: int = 0
    already_present: int = 0
    skipped: list[Skipped] = field(default_factory=list)
    filtered: list[Skipped] = field(default_factory=list)
    report: Path | None = None

    def details(self) -> str:
        present = f" ({self.already_present} already there)" if self.already_present else ""
        report = f" (see {self.report})" if self.report is not None and (self.skipped or self.filtered) else ""
        return (f"{self.episodes} episodes{present}, {self.frames} frames, {len(self.skipped)} skipped, "
                f"{len(self.filtered)} filtered{report}")


def empty_shard_note(shard: tuple[int, int], inputs: int) -> str:
    """What a run whose shard slice of the `inputs` is empty says (it writes nothing)."""
    return f"shard {shard[0]}/{shard[1]} has no inputs ({inputs} inputs in all)"


def empty_shard(root: Path, shard: tuple[int, int], inputs: int) -> ConversionSummary:
    """The summary of a shard whose slice of the `inputs` is empty: nothing is written."""
    return ConversionSummary(Path(root).resolve(), written=False, notes=[empty_shard_note(shard, inputs)])
