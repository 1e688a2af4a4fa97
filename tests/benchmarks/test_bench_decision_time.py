"""benchmarks/bench_decision_time.py --smoke: a K = 8 decision of each tiny config is timed and written as JSON."""

import json

from benchmarks import bench_decision_time


def test_decision_time_smoke_times_k8_decisions_of_the_tiny_configs(tmp_path, capsys):
    out = tmp_path / "decision_time.json"
    bench_decision_time.main(["--smoke", "--out", str(out)])
    result = json.loads(out.read_text())
    rows = {(r["mode"], r["config"], r["device"]): r for r in result["rows"]}
    assert {("susie", "tiny", "cpu"), ("unipi", "tiny", "cpu")} <= set(rows)
    for row in rows.values():
        assert row["k"] == 8 and row["decision_s"] > 0 and row["first_step_s"] >= row["decision_s"]
        assert row["extrapolated"] is False
    assert rows[("unipi", "tiny", "cpu")]["sampling_steps"] == 5  # the config's own steps, not a default
    assert result["cpu_count"] >= 1 and len(result["load_average_start"]) == 3
    assert "Seconds per high-level decision, K = 8" in capsys.readouterr().out
