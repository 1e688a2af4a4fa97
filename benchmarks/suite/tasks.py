"""The suite's tasks, chosen from the blind-baseline table by `protocol.RULE`: the scripted expert succeeds and no
blind policy does, so success there needs the camera."""

from collections import defaultdict
from dataclasses import dataclass
from typing import Any

from benchmarks.suite import protocol as p
from lerobot_videoglue.envs.metaworld_tasks import AVDC_TASKS


@dataclass(frozen=True)
class Suite:
    """`tasks` (the suite, in the rule's order), the `rule` in words, every task that passes it (`qualifying`), and
    the success rate of each baseline per task that the choice was made from (`rates[task][baseline]`)."""

    tasks: list[str]
    rule: str
    qualifying: list[str]
    rates: dict[str, dict[str, float]]


def success_rates(episodes: list[dict[str, Any]]) -> dict[str, dict[str, float]]:
    """rates[task][baseline]: the share of that baseline's episodes of that task that succeeded."""
    counts: dict[tuple[str, str], list[int]] = defaultdict(lambda: [0, 0])
    for e in episodes:
        count = counts[(e["task"], e["baseline"])]
        count[0] += bool(e["success"])
        count[1] += 1
    rates: dict[str, dict[str, float]] = defaultdict(dict)
    for (task, baseline), (wins, n) in sorted(counts.items()):
        rates[task][baseline] = wins / n
    return dict(rates)


def passes_rule(rates: dict[str, float]) -> bool:
    return rates["expert"] >= p.EXPERT_MIN and max(rates[b] for b in p.RULE_BLIND) <= p.BLIND_MAX


def select_suite(blind: dict[str, Any]) -> Suite:
    """The suite from a complete blind table (`blind.json`'s content).

    Raises:
        ValueError: the table is incomplete, or fewer than SUITE_SIZE tasks pass the rule.
    """
    if not blind.get("complete"):
        raise ValueError("the blind table is not complete (every task, full protocol): run benchmarks.suite.blind")
    rates = success_rates(blind["episodes"])
    qualifying = [t for t in rates if passes_rule(rates[t])]
    ordered = [t for t in AVDC_TASKS if t in qualifying] + sorted(t for t in qualifying if t not in AVDC_TASKS)
    if len(ordered) < p.SUITE_SIZE:
        raise ValueError(f"only {len(ordered)} tasks pass the rule ({p.RULE}): {ordered}")
    return Suite(ordered[: p.SUITE_SIZE], p.RULE, ordered, rates)
