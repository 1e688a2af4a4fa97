"""`benchmarks/RESULTS.md`, generated from the committed result JSONs of the suite: the blind-baseline table of every
Meta-World task, the suite and its rule, and each policy's runs (pooled over training seeds, Wilson 95 % intervals)
beside the blind baselines on the same episodes, with paired differences between a policy and its variants. Also
writes the bar chart `benchmarks/results/suite/success.png`.

    python -m benchmarks.suite.report            # rewrite RESULTS.md and the chart
    python -m benchmarks.suite.report --check    # exit 1 if RESULTS.md is not what the JSONs give
"""

import argparse
import json
import sys
from collections import defaultdict
from pathlib import Path
from typing import Any

from benchmarks.part_results import part_sections
from benchmarks.suite import protocol as p
from benchmarks.suite.stats import Rate, paired_difference, wilson

RESULTS_DIR = Path("benchmarks/results/suite")
RESULTS_MD = Path("benchmarks/RESULTS.md")
CHART = RESULTS_DIR / "success.png"
DEMO = RESULTS_DIR / "demo_tiny.json"  # `make demo`'s report.json, copied here from an idle-machine run
DEMO_BUDGET_S = 20 * 60  # issue 19: the main job within 20 minutes on an idle machine
POLICIES = ("videoglue-unipi", "videoglue-susie", "avdc", "diffusion", "act")
Episode = tuple[str, int]  # (task, env seed)


def _fmt(rate: Rate) -> str:
    return f"{rate.rate:.0%} [{rate.low:.0%}, {rate.high:.0%}]"


def _load(path: Path) -> dict[str, Any]:
    try:
        return json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise SystemExit(f"{path}: cannot read it as JSON ({exc})") from exc


def load_results(root: Path = RESULTS_DIR) -> tuple[dict[str, Any] | None, dict[str, Any] | None, list[dict]]:
    """(blind.json, suite.json, the runs/*.json in name order), None for a file that is not there yet."""
    blind = _load(root / "blind.json") if (root / "blind.json").is_file() else None
    suite = _load(root / "suite.json") if (root / "suite.json").is_file() else None
    runs = [_checked_run(path, _load(path)) for path in sorted((root / "runs").glob("*.json"))]
    return blind, suite, runs


def _checked_run(path: Path, run: dict[str, Any]) -> dict[str, Any]:
    """A run JSON with the fields the report reads, and a policy named as the suite names them."""
    missing = [k for k in ("policy", "training_seed", "budget", "commit", "episodes") if k not in run]
    if missing:
        raise SystemExit(f"{path}: no {missing} in it; a run holds policy, training_seed, budget, commit, episodes")
    if not any(run["policy"] == name or run["policy"].startswith(f"{name}-") for name in POLICIES):
        raise SystemExit(f"{path}: policy {run['policy']!r} is none of {POLICIES} (or one with a -variant suffix)")
    return run


def blind_outcomes(blind: dict[str, Any]) -> dict[str, dict[Episode, bool]]:
    """outcomes[baseline][(task, seed)] from the blind table's episodes."""
    outcomes: dict[str, dict[Episode, bool]] = defaultdict(dict)
    for e in blind["episodes"]:
        outcomes[e["baseline"]][(e["task"], e["seed"])] = bool(e["success"])
    return outcomes


def _rate(values: list[bool]) -> Rate:
    return wilson(sum(values), len(values))


def blind_section(blind: dict[str, Any], suite: dict[str, Any] | None) -> list[str]:
    outcomes = blind_outcomes(blind)
    chosen = set(suite["tasks"]) if suite else set()
    config, machine = blind["config"], blind["machine"]
    lines = ["## Blind baselines on every Meta-World v3 task", "",
             (f"From `benchmarks/results/suite/blind.json` (`python -m benchmarks.suite.blind`; commit "
             f"{blind['commit']}, {machine['cpu_count']} cores {machine['processor']}, load average "
             f"{blind['load_average_start'][0]:.1f} -> {blind['load_average_end'][0]:.1f}; "
             f"{blind['seconds'] / 60:.0f} CPU-minutes). Env seeds {config['eval_seeds'][0]}-"
             f"{config['eval_seeds'][-1]}, {config['camera']} {config['image_size']}x{config['image_size']}, at most "
             f"{config['episode_length']} steps; demos from seed {config['demo_seed']} on "
             f"({config['demos_per_task']} per task). Success rate with its Wilson 95 % interval; **bold** tasks "
             f"are the suite."), "",
             "| task | " + " | ".join(p.BASELINES) + " |", "|---|" + "---|" * len(p.BASELINES)]
    tasks = sorted({task for task, _ in outcomes["expert"]})
    for task in tasks:
        cells = []
        for baseline in p.BASELINES:
            values = [v for (t, _), v in outcomes[baseline].items() if t == task]
            cells.append(_fmt(_rate(values)))
        name = f"**{task}**" if task in chosen else task
        lines.append(f"| {name} | " + " | ".join(cells) + " |")
    if not blind.get("complete"):
        lines += ["", f"The table is incomplete ({len(tasks)} of 50 tasks): the suite is chosen once it is whole."]
    return lines


def suite_section(suite: dict[str, Any]) -> list[str]:
    return ["## The suite", "", f"Rule: {suite['rule']}.", "",
            f"Tasks that pass ({len(suite['qualifying'])}): {', '.join(suite['qualifying'])}.", "",
            f"**Suite ({len(suite['tasks'])} tasks): {', '.join(suite['tasks'])}.**"]


def _budget(budget: str | dict[str, Any]) -> str:
    """A run's budget in words: its name, and the training CPU time when it has one."""
    if isinstance(budget, str):
        return budget
    cpu = budget.get("train_cpu_seconds")
    return f"{budget['name']} ({cpu / 60:.0f} CPU-min training)" if cpu else str(budget["name"])


def run_outcomes(runs: list[dict]) -> dict[str, dict[int, dict[Episode, bool]]]:
    """outcomes[policy][training_seed][(task, seed)]."""
    outcomes: dict[str, dict[int, dict[Episode, bool]]] = defaultdict(dict)
    for run in runs:
        outcomes[run["policy"]][run["training_seed"]] = {(e["task"], e["seed"]): bool(e["success"])
                                                        for e in run["episodes"]}
    return outcomes


def policy_rates(per_seed: dict[int, dict[Episode, bool]], tasks: list[str]) -> dict[str, Rate]:
    """Per task (and "mean": all suite episodes pooled) over every training seed's episodes."""
    rates = {}
    for task in [*tasks, "mean"]:
        values = [v for episodes in per_seed.values() for (t, _), v in episodes.items() if task in ("mean", t)]
        if values:
            rates[task] = _rate(values)
    return rates


def _episode_means(per_seed: dict[int, dict[Episode, bool]], episodes: list[Episode]) -> list[float]:
    """Per episode (task, env seed): the success rate over the training seeds that evaluated it."""
    return [sum(runs[e] for runs in per_seed.values() if e in runs) / sum(e in runs for runs in per_seed.values())
            for e in episodes]


def _blind_rows(blind_by: dict[str, dict[Episode, bool]], episodes: list[Episode], tasks: list[str]) -> list[str]:
    """A row per baseline (the expert, the blind ones) that ran all of `episodes`: its success per task, pooled."""
    rows = []
    for baseline in p.BASELINES:
        if all(e in blind_by[baseline] for e in episodes):
            by_task = {t: _rate([blind_by[baseline][e] for e in episodes if e[0] == t]) for t in tasks
                       if any(e[0] == t for e in episodes)}
            cells = [_fmt(by_task[t]) if t in by_task else "-" for t in tasks]
            mean = _fmt(_rate([blind_by[baseline][e] for e in episodes]))
            rows.append(f"| *{baseline}* | | | | " + " | ".join(cells) + f" | {mean} |")
    return rows


def same_checkpoint_or_own(a: dict[str, Any], b: dict[str, Any]) -> bool:
    """Whether two runs of one training seed pair: when either acted with a training it reused (an eval-only variant
    such as `-k1` acts with its base's checkpoint), only if both record that same training (steps and wall time);
    a variant that trains (`-sync`) is paired with its base by training seed."""
    if not (a.get("training", {}).get("reused") or b.get("training", {}).get("reused")):
        return True
    return all(a.get("training", {}).get(k) == b.get("training", {}).get(k) for k in ("steps", "wall_s"))


def runs_section(runs: list[dict], suite: dict[str, Any], blind: dict[str, Any]) -> list[str]:
    tasks = suite["tasks"]
    outcomes = run_outcomes(runs)
    by_run = {(run["policy"], run["training_seed"]): run for run in runs}
    blind_by = blind_outcomes(blind)
    lines = ["## Policies on the suite", ""]
    if not runs:
        return [*lines, "No policy run is committed yet (`benchmarks/results/suite/runs/` is empty)."]
    header = "| policy | training seeds | budget | steps trained | " + " | ".join(tasks) + " | mean |"
    lines += [("Success over every training seed's episodes (Wilson 95 %). The rows in italics are the scripted expert "
              "and the blind baselines on exactly the (task, env seed) episodes of the policy rows below them, down "
              "to the next italic rows."),
              "", header, "|---|---|---|---|" + "---|" * (len(tasks) + 1)]
    shown: list[Episode] | None = None
    for policy, per_seed in sorted(outcomes.items()):
        episodes = sorted({e for runs_ in per_seed.values() for e in runs_})
        if episodes != shown:
            lines += _blind_rows(blind_by, episodes, tasks)
            shown = episodes
        rates = policy_rates(per_seed, tasks)
        mine = [run for run in runs if run["policy"] == policy]
        budget = {_budget(run["budget"]) for run in mine}
        steps = ", ".join(str(run.get("training", {}).get("steps", "?")) for run in mine)
        cells = [_fmt(rates[t]) if t in rates else "-" for t in [*tasks, "mean"]]
        lines.append(f"| {policy} | {len(per_seed)} | {', '.join(sorted(budget))} | {steps} | " + " | ".join(cells)
                     + " |")
    lines += ["", ("Paired differences (the policy minus its variant, or minus the best blind baseline, over the same "
              "episodes; each episode's success averaged over the training seeds compared; 95 % t interval):"), ""]
    for policy, per_seed in sorted(outcomes.items()):
        episodes = sorted({e for runs_ in per_seed.values() for e in runs_})
        mine = _episode_means(per_seed, episodes)
        comparisons = []
        if all(e in blind_by[b] for b in p.BASELINES for e in episodes):
            best = max(p.BASELINES[1:], key=lambda b: sum(blind_by[b][e] for e in episodes))
            comparisons.append((f"best blind ({best})", mine, [float(blind_by[best][e]) for e in episodes],
                                sorted(per_seed)))
        for other, other_seeds in sorted(outcomes.items()):
            # a variant is paired on the training seeds both ran, with one checkpoint where it reused one
            shared = sorted(s for s in set(per_seed) & set(other_seeds)
                            if same_checkpoint_or_own(by_run[policy, s], by_run[other, s]))
            both = sorted({e for s in shared for e in per_seed[s]})
            if other.startswith(f"{policy}-") and shared and all(e in other_seeds[s] for s in shared for e in both):
                comparisons.append((other, _episode_means({s: per_seed[s] for s in shared}, both),
                                    _episode_means({s: other_seeds[s] for s in shared}, both), shared))
        for name, values_a, values_b, seeds in comparisons:
            d = paired_difference(values_a, values_b)
            lines.append(f"- {policy} - {name}: {d.mean:+.1%} [{d.low:+.1%}, {d.high:+.1%}] over {d.n} episodes"
                         + f", training seeds {', '.join(map(str, seeds))}"
                         + (" (within noise)" if d.within_noise else ""))
    lines += ["", "Runs: " + "; ".join(f"{r['policy']} seed {r['training_seed']} (commit {r['commit']})"
                                       for r in runs) + "."]
    return lines


def demo_section(demo: dict[str, Any]) -> list[str]:
    """`make demo`'s run (its report.json): wall time against the budget, the stages, and success per task beside
    the blind baselines on the same env seeds."""
    total, load = demo["total_s"], (demo["load_average_start"][0], demo["load_average_end"][0])
    verdict = "within" if total <= DEMO_BUDGET_S else "over"
    lines = ["## The main job (`make demo`)", "",
             (f"`python -m apps.demo {demo['argv']}` (scale `{demo['scale']}`, mode `{demo['mode']}`, "
              f"{demo['train_steps']} training steps; commit {demo['commit']}, {demo['cpu_count']} cores, load average "
              f"{load[0]:.1f} -> {load[1]:.1f}): **{total / 60:.1f} minutes**, {verdict} the "
              f"{DEMO_BUDGET_S // 60}-minute budget (" + ", ".join(f"{s['stage']} {s['seconds']:.0f} s"
                                                                 for s in demo["stages"]) + ")."), ""]
    baselines = [b for b in p.BASELINES if all(b in r for r in demo["blind"].values())] if demo["blind"] else []
    lines += ["| task | demo | " + " | ".join(baselines) + " |", "|---|---|" + "---|" * len(baselines)]
    for task, r in demo["success"].items():
        blind = demo["blind"].get(task, {})
        lines.append(f"| {task} | {r['successes']} / {r['episodes']} | "
                     + " | ".join(f"{blind[b]} / {blind['episodes']}" for b in baselines) + " |")
    if not baselines:
        lines += ["", "No blind baseline covers the demo's tasks, seeds and episode length."]
    return [*lines, ""]


def render(blind: dict[str, Any] | None, suite: dict[str, Any] | None, runs: list[dict],
           parts: list[str] | None = None, demo: dict[str, Any] | None = None) -> str:
    """The whole RESULTS.md text (deterministic: the same JSONs give the same bytes); `parts`: the sections of
    `benchmarks.part_results`, after the suite's; `demo`: `make demo`'s report, after the suite's policies."""
    lines = ["# Results", "", ("Generated by `python -m benchmarks.suite.report` from the JSONs under "
             "`benchmarks/results/`; do not edit by hand (`--check` fails CI when it differs)."), ""]
    if blind is None:
        return "\n".join([*lines, "No blind-baseline table is committed yet.", ""])
    if suite is not None:
        lines += [*suite_section(suite), "", "![success per task](results/suite/success.png)", "",
                  *runs_section(runs, suite, blind), ""]
    if demo is not None:
        lines += demo_section(demo)
    lines += [*(parts or []), *blind_section(blind, suite)]
    return "\n".join([*lines, ""])


def draw_chart(blind: dict[str, Any], suite: dict[str, Any], runs: list[dict], path: Path) -> None:
    """Success per suite task: the blind baselines and each policy, bars with their Wilson intervals."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    tasks = suite["tasks"]
    outcomes = blind_outcomes(blind)
    series: dict[str, dict[str, Rate]] = {
        b: {t: _rate([v for (task, _), v in outcomes[b].items() if task == t]) for t in tasks} for b in p.BASELINES}
    for policy, per_seed in sorted(run_outcomes(runs).items()):
        series[policy] = policy_rates(per_seed, tasks)
    width = 0.8 / len(series)
    fig, ax = plt.subplots(figsize=(max(8, 1.6 * len(tasks)), 4))
    for i, (name, rates) in enumerate(series.items()):
        x = np.arange(len(tasks)) + i * width
        values = [rates[t].rate if t in rates else 0 for t in tasks]
        errors = [[rates[t].rate - rates[t].low if t in rates else 0 for t in tasks],
                  [rates[t].high - rates[t].rate if t in rates else 0 for t in tasks]]
        ax.bar(x, values, width, yerr=errors, capsize=2, label=name)
    ax.set_xticks(np.arange(len(tasks)) + 0.4 - width / 2, [t.removesuffix("-v3") for t in tasks], rotation=20)
    ax.set_ylabel("success rate")
    ax.set_ylim(0, 1.05)
    ax.legend(fontsize=7, ncol=2)
    ax.set_title("Suite: success per task (Wilson 95 % intervals)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if RESULTS.md differs from what the JSONs give")
    parser.add_argument("--results", type=Path, default=RESULTS_DIR)
    parser.add_argument("--out", type=Path, default=RESULTS_MD)
    args = parser.parse_args(argv)
    blind, suite, runs = load_results(args.results)
    demo_path = args.results / DEMO.name
    text = render(blind, suite, runs, part_sections(args.results.parent),
                  _load(demo_path) if demo_path.is_file() else None)
    if args.check:
        if not args.out.is_file() or args.out.read_text() != text:
            print(f"{args.out} is not what the JSONs under {args.results} give: run python -m benchmarks.suite.report",
                  file=sys.stderr)
            return 1
        return 0
    tmp = args.out.with_name(f".{args.out.name}.tmp")
    tmp.write_text(text)
    tmp.replace(args.out)
    if blind is not None and suite is not None:
        draw_chart(blind, suite, runs, args.results / CHART.name)
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
