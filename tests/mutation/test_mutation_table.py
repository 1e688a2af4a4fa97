"""The mutation table in tests/mutation/README.md is the one scripts/mutation_report.py writes from results.json."""

import importlib.util
import json
import sys
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "scripts" / "mutation_report.py"


@pytest.fixture(scope="module")
def mutation_report():
    spec = importlib.util.spec_from_file_location("mutation_report", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    sys.modules["mutation_report"] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    yield module
    del sys.modules["mutation_report"]


def test_the_committed_table_is_what_results_json_gives(mutation_report) -> None:
    readme = mutation_report.README.read_text()
    rows = json.loads(mutation_report.DEFAULT_JSON.read_text())
    assert readme == mutation_report.with_table(readme, rows), "run scripts/mutation_report.py --skip-run"


def test_a_row_shows_its_run_its_counts_and_both_rates_and_the_totals_add_up(mutation_report) -> None:
    rows = [{"file": "a.py", "date": "2026-12-24", "commit": "abc1234", "mutants": 10, "killed": 8, "equivalent": 1,
             "accepted": 0, "unexplained": ["k"], "kill_rate": 0.8},
            {"file": "b.py", "mutants": 30, "killed": 27, "equivalent": 2, "accepted": 1, "unexplained": [],
             "kill_rate": 0.9}]
    lines = mutation_report.render_table(rows).splitlines()
    assert lines[2] == "| `a.py` | 2026-12-24, abc1234 | 10 | 8 | 1 | 0 | 1 | 80.0 % | 90.0 % |"
    assert lines[3] == "| `b.py` | before 2026-12-23 | 30 | 27 | 2 | 1 | 0 | 90.0 % | 100.0 % |"
    assert lines[-1] == "In all, 40 mutants: 35 killed (87.5 %), 4 listed as equivalent or accepted, 1 unexplained."
    with pytest.raises(ValueError, match="table markers"):
        mutation_report.with_table("no markers here", rows)
