"""RESULTS.md's section on the oracle's dev-seed sweeps: each folder of `avdc_oracle.py` JSONs that vary one part of
AVDC's pipeline on the same dev episodes (never the protocol's seeds 0-24), every run beside its folder's baseline
as a paired difference over the episodes they share, with success per task."""

import json
from pathlib import Path
from typing import Any

# folder under benchmarks/results -> (what its runs vary, the run the others are paired against)
SWEEPS = {
    "avdc_oracle_grasp_sweep": (("the grasp point's shift behind the visible surface (m) and the steps the hand "
                                 "holds while the gripper closes"), "shift0_close0.json"),
    "avdc_oracle_colour_sweep": ("the colour check (`--max-color-change`, RGB distance) with the true flow",
                                 "colour_none.json"),
    "avdc_oracle_learned_consistency_sweep": (("the forward-backward check's tolerance (`--consistency`, px; off: "
                                               "no check) with the learned flow, and the flow fine-tuned both ways "
                                               "(`consistency_1_both_ways.json`, the weights shipped at its commit; "
                                               "with the colour check in `consistency_1_both_ways_colour80.json`, "
                                               "whose `flow_weights = None` is the same file, shipped at 88a1ffe; "
                                               "`consistency_1_convex.json`: then fine-tuned with the convex "
                                               "upsampler (a257fbb), the weights shipped since; "
                                               "`consistency_1_convex_dis_refine.json`: those weights refined by DIS "
                                               "started from them, `--flow-refine dis`, and with the colour check "
                                               "in `consistency_1_convex_dis_refine_colour80.json`; "
                                               "`consistency_1_convex_dis_refine_pixel_weights.json`: with every "
                                               "flow pixel counted once in the fits, `--point-weights pixel`, and "
                                               "with hidden points carried along in "
                                               "`consistency_1_convex_dis_refine_pixel_weights_carry.json`)"),
                                              "consistency_1.json"),
}
# folder -> {run: the run it changes one more thing from}: paired below the table as well
SWEEP_PAIRS = {
    "avdc_oracle_learned_consistency_sweep": {"consistency_1_both_ways_colour80.json": "consistency_1_both_ways.json",
                                              "consistency_1_convex.json": "consistency_1_both_ways.json",
                                              "consistency_1_convex_dis_refine.json": "consistency_1_convex.json",
                                              "consistency_1_convex_dis_refine_colour80.json":
                                                  "consistency_1_convex_dis_refine.json",
                                              "consistency_1_convex_dis_refine_pixel_weights.json":
                                                  "consistency_1_convex_dis_refine.json",
                                              "consistency_1_convex_dis_refine_pixel_weights_carry.json":
                                                  "consistency_1_convex_dis_refine_pixel_weights.json"},
}


def episode_outcomes(run: dict[str, Any]) -> dict[tuple[str, str, int], float]:
    """An oracle run's episodes: (task, camera, seed) -> 1.0 for a success, else 0.0."""
    return {(e["task"], e["camera"], e["seed"]): float(e["success"]) for e in run["episodes"]}


def _flat_settings(run: dict[str, Any]) -> dict[str, Any]:
    settings = run.get("settings", {})
    return {**{k: v for k, v in settings.items() if k != "thresholds"}, **settings.get("thresholds", {})}


def paired_on_shared(mine: dict[Any, float], theirs: dict[Any, float]) -> Any:
    """`paired_difference` of two runs' outcomes (key -> success) on the keys both hold; None for fewer than 2."""
    from benchmarks.suite.stats import paired_difference

    shared = sorted(set(mine) & set(theirs))
    if len(shared) < 2:
        return None
    return paired_difference([mine[k] for k in shared], [theirs[k] for k in shared])


def lost_at_first_pair(run: dict[str, Any]) -> tuple[int, int]:
    """(plans whose tracking was lost at the first frame pair, all plans) of an oracle run: the points the flow
    could not follow through even one pair (the forward-backward check, the colour check, the fit's outliers)."""
    plans = [plan for e in run["episodes"] for plan in e.get("plans", [])]
    return sum(plan.get("lost_at") == 0 for plan in plans), len(plans)


def differing_settings(run: dict[str, Any], baseline: dict[str, Any]) -> dict[str, Any]:
    """The settings and controller thresholds `run` sets differently from `baseline`: name -> run's value."""
    mine, theirs = _flat_settings(run), _flat_settings(baseline)
    return {k: mine.get(k) for k in sorted(mine.keys() | theirs.keys()) if mine.get(k) != theirs.get(k)}


def sweep_section(folder: Path, varies: str, baseline_name: str, pairs: dict[str, str] | None = None) -> list[str]:
    """One sweep's table: per run its commit, what it changes, success per task and overall (Wilson 95 %), and the
    paired difference against the baseline; then each of `pairs` (run -> the run it changes one more thing from)
    present in the folder as a paired difference of its own."""
    from benchmarks.suite.stats import wilson

    runs = {path.name: json.loads(path.read_text()) for path in sorted(folder.glob("*.json"))}
    if baseline_name not in runs:
        raise SystemExit(f"{folder}: the sweep's baseline {baseline_name} is missing")
    baseline = runs[baseline_name]

    tasks = baseline["tasks"]
    seeds = baseline["seeds"]
    intro = (f"Dev seeds {seeds[0]}-{seeds[-1]}, cameras {', '.join(baseline['cameras'])}, flow "
             f"`{baseline['settings']['flow']}`; each run paired with `{baseline_name}` on the episodes both hold.")
    columns = " | ".join(t.removesuffix("-v3") for t in tasks)
    header = f"| run | commit | changes | {columns} | all | paired - baseline | plans lost at the first pair |"
    lines = [f"### `{folder.name}/`: {varies}", "", intro, "", header, "|---" * (len(tasks) + 6) + "|"]
    base = episode_outcomes(baseline)
    for name, run in sorted(runs.items(), key=lambda item: item[0] != baseline_name):  # the baseline first
        mine = episode_outcomes(run)
        per_task = []
        for task in tasks:
            oks = [ok for (t, _, _), ok in mine.items() if t == task]
            per_task.append(f"{sum(oks):.0f} / {len(oks)}")
        every = wilson(int(sum(mine.values())), len(mine))
        d = None if name == baseline_name else paired_on_shared(mine, base)
        if name == baseline_name:
            paired = "baseline"
        elif d is None:
            paired = "fewer than 2 shared episodes"
        else:
            paired = f"{d.mean:+.1%} [{d.low:+.1%}, {d.high:+.1%}] (n = {d.n})"
        changes = ", ".join(f"{k} = {v}" for k, v in differing_settings(run, baseline).items()) or "none"
        lost, plans = lost_at_first_pair(run)
        lines.append(f"| `{name}` | {run.get('commit', 'not recorded')} | {changes} | " + " | ".join(per_task)
                     + f" | {every.rate:.1%} [{every.low:.1%}, {every.high:.1%}] | {paired} | {lost} / {plans} |")
    extra = [(run, other) for run, other in (pairs or {}).items() if run in runs and other in runs]
    if extra:
        lines.append("")
    for name, other_name in extra:
        d = paired_on_shared(episode_outcomes(runs[name]), episode_outcomes(runs[other_name]))
        if d is None:
            continue
        changes = ", ".join(f"{k} = {v}" for k, v in differing_settings(runs[name], runs[other_name]).items())
        lines.append(f"- `{name}` - `{other_name}` ({changes or 'no setting differs'}): {d.mean:+.1%} "
                     f"[{d.low:+.1%}, {d.high:+.1%}] (n = {d.n}){' (within noise)' if d.within_noise else ''}")
    return [*lines, ""]


def sweep_sections(root: Path) -> list[str]:
    """The sweeps present under `root` (benchmarks/results), under one heading; [] when there is none."""
    lines: list[str] = []
    for folder, (varies, baseline) in SWEEPS.items():
        if (root / folder).is_dir():
            lines += sweep_section(root / folder, varies, baseline, SWEEP_PAIRS.get(folder))
    return ["## AVDC's pipeline on dev seeds: sweeps", "", *lines] if lines else []
