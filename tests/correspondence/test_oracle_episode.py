"""One oracle episode end to end: the expert's true future frames -> DIS flow -> object plan -> controller, in the
real env (button-press-v3), through the benchmark's command line, its table and its JSON."""

import json

from benchmarks.avdc_oracle import main


def test_oracle_episode_of_button_press_succeeds(tmp_path, capsys):
    out = tmp_path / "oracle.json"
    main(["--tasks", "button-press-v3", "--cameras", "corner2", "--seeds", "1", "--first-seed", "2",
          "--json", str(out)])
    assert capsys.readouterr().out.strip().splitlines()[-1] == "mean success: 100.0%"
    (episode,) = json.loads(out.read_text())["episodes"]
    assert episode["success"] and episode["reason"] is None and episode["steps"] < 500
    assert {"task", "camera", "seed", "steps", "replans", "plans"} <= set(episode)
    first = episode["plans"][0]
    assert first["expert_success"] and first["points_left"] > 0
    assert {"rollout_s", "flow_s", "tracking_s", "fit_s", "total_s"} <= set(first["timing"])
