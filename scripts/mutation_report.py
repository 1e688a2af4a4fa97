"""Mutation testing of the maths (`make mutation`): runs mutmut over the files listed in pyproject's [tool.mutmut],
then reports the kill rate per file and checks every surviving mutant against the committed list of equivalent
mutants (tests/mutation/equivalent_mutants.toml, each with its reason: `equivalent`, which no behaviour can tell
apart from the original, and `accepted`, which an input could but the tests do not give yet, counted apart).
Survivors that are not listed are printed with their diff; the exit status is 1 if any file stays
below the goal without every survivor explained.

Each file's counts go to tests/mutation/results.json with the day and commit of its run (other files' rows are
kept), and the table in tests/mutation/README.md is written from that file (`render_table`; a test checks it).

    python scripts/mutation_report.py [--skip-run] [--max-children N] [--goal 0.9] [--json PATH] [--files F ...]
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tomllib
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))  # benchmarks/ is not installed: run as `python scripts/mutation_report.py`

from benchmarks.common import git_commit
from lerobot_videoglue.atomic_files import write_text_atomic

EQUIVALENTS = ROOT / "tests" / "mutation" / "equivalent_mutants.toml"
README = ROOT / "tests" / "mutation" / "README.md"
DEFAULT_JSON = ROOT / "tests" / "mutation" / "results.json"
TABLE_START = "<!-- the mutation table: scripts/mutation_report.py writes it from results.json -->"
TABLE_END = "<!-- end of the mutation table -->"
# Files whose report covers only some functions (mutmut mutates whole files): file -> function-name regex.
SCOPES = {"lerobot_videoglue/policies/avdc/configuration_avdc.py": r"^(episode_lengths|stride_for_episodes)$"}
# mutmut's exit codes; a mutant that makes the tests run past their time limit (a loop that never ends, a sampler
# that runs 1000 steps instead of 10) is caught, so timeouts count as killed (and are counted on their own too).
STATUS = {1: "killed", 3: "killed", 0: "survived", 36: "timeout", 24: "timeout", -24: "timeout", 152: "timeout",
          255: "timeout", 33: "no tests", 5: "no tests", 34: "skipped"}


@dataclass
class FileReport:
    """Mutant counts of one source file; `unexplained` holds (mutant key, diff) of survivors not listed."""

    path: str
    total: int = 0
    killed: int = 0
    timeouts: int = 0
    equivalent: int = 0
    accepted: int = 0
    unexplained: list[tuple[str, str]] = field(default_factory=list)
    other: dict[str, int] = field(default_factory=dict)

    @property
    def kill_rate(self) -> float:
        return self.killed / self.total if self.total else 1.0

    @property
    def explained_rate(self) -> float:
        """Killed, equivalent or accepted (every survivor has its reason)."""
        return (self.killed + self.equivalent + self.accepted) / self.total if self.total else 1.0


def function_of(key: str) -> str:
    """Mutant key -> 'function' or 'Class.method': `pkg.mod.x_name__mutmut_3`, `pkg.mod.xǁClsǁmeth__mutmut_3`."""
    name = key.rsplit(".", 1)[1].rsplit("__mutmut_", 1)[0]
    if name.startswith("xǁ"):
        _, cls, method = name.split("ǁ")
        return f"{cls}.{method}"
    return name.removeprefix("x_")


def diff_lines(diff: str) -> tuple[str, str]:
    """The removed and the added source line of a one-line mutant diff, stripped."""
    removed = [line[1:].strip() for line in diff.splitlines() if line.startswith("-") and not line.startswith("---")]
    added = [line[1:].strip() for line in diff.splitlines() if line.startswith("+") and not line.startswith("+++")]
    return " / ".join(removed), " / ".join(added)


def show(key: str) -> str:
    out = subprocess.run([sys.executable, "-m", "mutmut", "show", key], cwd=ROOT, capture_output=True, text=True,
                         check=True)
    return out.stdout


def load_equivalents() -> dict[str, list[dict[str, str]]]:
    """The listed survivors by kind: "equivalent" and "accepted"."""
    listed = tomllib.loads(EQUIVALENTS.read_text()) if EQUIVALENTS.exists() else {}
    return {kind: listed.get(kind, []) for kind in ("equivalent", "accepted")}


def is_listed(path: str, function: str, diff: str, equivalents: list[dict[str, str]]) -> bool:
    original, mutant = diff_lines(diff)
    return any(e["file"] == path and e["function"] == function and e["original"] == original
               and e["mutant"] == mutant for e in equivalents)


def report(paths: list[str]) -> list[FileReport]:
    equivalents = load_equivalents()
    reports = []
    for path in paths:
        meta = ROOT / "mutants" / f"{path}.meta"
        if not meta.exists():
            raise FileNotFoundError(f"{meta} is missing: run mutmut (without --skip-run) first")
        codes = json.loads(meta.read_text())["exit_code_by_key"]
        scope = re.compile(SCOPES[path]) if path in SCOPES else None
        rep = FileReport(path)
        for key, code in sorted(codes.items()):
            function = function_of(key)
            if scope is not None and not scope.match(function):
                continue
            rep.total += 1
            status = STATUS.get(code, "suspicious")
            if status in ("killed", "timeout"):
                rep.killed += 1
                rep.timeouts += status == "timeout"
            elif status == "survived":
                diff = show(key)
                if is_listed(path, function, diff, equivalents["equivalent"]):
                    rep.equivalent += 1
                elif is_listed(path, function, diff, equivalents["accepted"]):
                    rep.accepted += 1
                else:
                    rep.unexplained.append((key, diff))
            else:
                rep.other[status] = rep.other.get(status, 0) + 1
        reports.append(rep)
    return reports


def render_table(rows: list[dict]) -> str:
    """The README's table of `results.json` rows (one per file, in file order) and its totals line."""
    header = ("| file | run | mutants | killed | equivalent (listed) | accepted (listed) | unexplained | killed % | "
              "killed + listed % |")
    lines = [header, "|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        listed = row["killed"] + row["equivalent"] + row.get("accepted", 0)
        run = f"{row['date']}, {row['commit']}" if "date" in row else "before 2026-12-23"
        lines.append(f"| `{row['file']}` | {run} | {row['mutants']} | {row['killed']} | {row['equivalent']} | "
                     f"{row.get('accepted', 0)} | {len(row['unexplained'])} | {100 * row['kill_rate']:.1f} % | "
                     f"{100 * listed / max(1, row['mutants']):.1f} % |")
    total, killed = sum(r["mutants"] for r in rows), sum(r["killed"] for r in rows)
    listed = sum(r["equivalent"] + r.get("accepted", 0) for r in rows)
    unexplained = sum(len(r["unexplained"]) for r in rows)
    summary = (f"In all, {total} mutants: {killed} killed ({100 * killed / max(1, total):.1f} %), {listed} listed "
               f"as equivalent or accepted, {unexplained} unexplained.")
    lines += ["", summary]
    return "\n".join(lines)


def with_table(readme: str, rows: list[dict]) -> str:
    """`readme` with the text between its table markers replaced by `render_table(rows)`."""
    start, end = readme.find(TABLE_START), readme.find(TABLE_END)
    if start < 0 or end < start:
        raise ValueError(f"{README} lacks the table markers {TABLE_START!r} ... {TABLE_END!r}")
    return f"{readme[:start + len(TABLE_START)]}\n{render_table(rows)}\n{readme[end:]}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--skip-run", action="store_true", help="report on the last run only")
    parser.add_argument("--max-children", type=int, default=1, help="parallel mutant runs (cores)")
    parser.add_argument("--goal", type=float, default=0.9, help="kill rate every file must reach or explain")
    parser.add_argument("--json", type=Path, default=DEFAULT_JSON)
    parser.add_argument("--files", nargs="+", default=None, help="only these files of [tool.mutmut] only_mutate")
    args = parser.parse_args(argv)
    paths = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["mutmut"]["only_mutate"]
    if args.files:
        unknown = sorted(set(args.files) - set(paths))
        if unknown:
            parser.error(f"--files {unknown} are not in pyproject's [tool.mutmut] only_mutate: {paths}")
        paths = args.files
    # the commit of the sources mutated, `+dirty` when a tracked file but this report's own two differs from it
    commit = git_commit(ROOT, ignore=[str(path.relative_to(ROOT)) for path in (DEFAULT_JSON, README)])
    if not args.skip_run:
        # A fresh copy: mutmut does not notice that a file joined `only_mutate` after an earlier run.
        shutil.rmtree(ROOT / "mutants", ignore_errors=True)
        names = [path.removesuffix(".py").replace("/", ".") + ".*" for path in paths] if args.files else []
        log = ROOT / "mutants" / "mutmut_run.log"
        log.parent.mkdir(exist_ok=True)
        # mutmut forks one child per mutant from a process that has used torch's OpenMP pool; a forked child that
        # enters a parallel region hangs (a timeout, counted as killed), so every child runs single-threaded.
        env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
        with log.open("w") as out:
            subprocess.run([sys.executable, "-m", "mutmut", "run", "--max-children", str(args.max_children), *names],
                           cwd=ROOT, check=False, stdout=out, stderr=subprocess.STDOUT, env=env)
        text = log.read_text(errors="replace")
        if "Failed to run clean test" in text or "failed to collect stats" in text:
            tail = "\n".join(text.replace("\r", "\n").splitlines()[-25:])
            raise SystemExit(f"mutmut could not run the unmutated tests (a test fails or is flaky); see {log}:\n{tail}")
    reports = report(paths)
    print(f"{'file':<48} {'mutants':>7} {'killed':>7} {'equiv.':>7} {'accept.':>7} {'other':>6} {'unexpl.':>7} "
          f"{'kill %':>7}")
    for r in reports:
        print(f"{r.path:<48} {r.total:>7} {r.killed:>7} {r.equivalent:>7} {r.accepted:>7} {sum(r.other.values()):>6} "
              f"{len(r.unexplained):>7} {100 * r.kill_rate:>6.1f}%")
    for r in reports:
        for key, diff in r.unexplained:
            print(f"\nunexplained survivor {key} ({function_of(key)}):\n{diff.strip()}")
    args.json.parent.mkdir(parents=True, exist_ok=True)
    rows = {row["file"]: row for row in (json.loads(args.json.read_text()) if args.json.exists() else [])}
    run = {"date": datetime.now(UTC).date().isoformat(), "commit": commit}
    rows.update({r.path: {"file": r.path, **run, "mutants": r.total, "killed": r.killed,
                          "of_which_timeouts": r.timeouts, "equivalent": r.equivalent, "accepted": r.accepted,
                          "other": r.other, "unexplained": [k for k, _ in r.unexplained],
                          "kill_rate": round(r.kill_rate, 4)} for r in reports})
    ordered = [rows[p] for p in sorted(rows)]  # other files' rows kept
    write_text_atomic(args.json, json.dumps(ordered, indent=2) + "\n")
    if args.json == DEFAULT_JSON:
        write_text_atomic(README, with_table(README.read_text(), ordered))
    failing = [r.path for r in reports if r.kill_rate < args.goal and r.unexplained]
    if failing:
        print(f"\nbelow {args.goal:.0%} with unexplained survivors: {', '.join(failing)}")
    return 1 if failing else 0


if __name__ == "__main__":
    sys.exit(main())
