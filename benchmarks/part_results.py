"""RESULTS.md's sections on the methods' parts, from their committed JSONs under `benchmarks/results/`:
VideoGlue's low level (`lowlevel_fit*.json`, its dev sweep `lowlevel_fit_variants/`, and towards oracle subgoals
`oracle_subgoals*.json`), its candidates (`candidate_ranking.json`), its generator's samples
(`generator_quality.json`) and the learned flow
(`learned_flow_curve.json`, written by `videoglue-train-flow`, `bench_flow_held_out.json`, how precise a flow the
plan needs (`flow_precision_bound.json`), and
`avdc_oracle_learned_flow.json` against the true-flow and DIS oracle runs on the same episodes), AVDC's pipeline
driven by the true future and the simulator's flow (`avdc_oracle_true_flow.json`) against its goals, and the
oracle's dev-seed sweeps (`benchmarks.oracle_sweeps`). A section whose JSON is not there is left out."""

import json
from pathlib import Path
from statistics import fmean, median
from typing import Any

from benchmarks.flow_precision_bound import ESTIMATED_FLOWS, PLAN_VARIANTS
from benchmarks.lowlevel_fit import SUITE_DEMOS
from benchmarks.oracle_sweeps import differing_settings, episode_outcomes, paired_on_shared, sweep_sections

TRUE_FLOW_GAP = 0.05  # issue 21: the learned flow's oracle run within 5 points of the true flow's, same seeds
LOWLEVEL_GOAL = 0.80  # issue 20: the low level reaches the suite's tasks with true subgoals
ORACLE_SUBGOALS_BASELINE = "oracle_subgoals_regression_15k.json"  # the tiny config's regression head, 15000 steps
# every oracle-subgoal run is paired with each of these: the tiny config, the best 64x64 low level (state, no crop)
# and the same at 128x128
ORACLE_SUBGOALS_REFERENCES = (ORACLE_SUBGOALS_BASELINE, "oracle_subgoals_state_nocrop_15k.json",
                              "oracle_subgoals_res128_state_nocrop_15k.json")
# an oracle-subgoal run that changes one thing from another run is also paired with that run
ORACLE_SUBGOALS_CHANGED_FROM = {
    "oracle_subgoals_window64_goalstate_state_nocrop_15k.json": "oracle_subgoals_window64_state_nocrop_15k.json",
    "oracle_subgoals_window64_goalstate_other_state_nocrop_15k.json":
        "oracle_subgoals_window64_goalstate_state_nocrop_15k.json",
    "oracle_subgoals_window64_goalimage_state_nocrop_15k.json":
        "oracle_subgoals_window64_goalstate_state_nocrop_15k.json",
}
# oracle-subgoal variants that drive a suite run's checkpoint: also paired with that run's own episodes (the same
# weights with their generator's subgoals), which tells the generator's share of the failure from the low level's
ORACLE_SUBGOALS_OF_SUITE_RUNS = {"suite_goalstate_seed0": "videoglue-susie-goalstate_seed0.json",
                                 "suite_sync_seed0": "videoglue-susie-sync_seed0.json"}
PICK_GOAL, PICK_LOWER = 0.65, 0.5  # issue 20: the pick beats a random candidate in >= 65 %, interval above 50 %
EPE_GOAL_PX = 0.5  # issue 21: end-point error on the object at 128x128
LEARNED_SETTINGS = ("learned", "learned+dis")  # bench_flow's settings of the learned backend the goal is read on
PIPELINE_GOAL, HARD_TASK_GOAL = 0.85, 0.60  # issue 21: true flow, full protocol: the mean, and each hard task
HARD_TASKS = ("basketball-v3", "shelf-place-v3", "hammer-v3", "assembly-v3")
EARLIER_TRUE_FLOW = "avdc_oracle_true_flow_without_colour_check.json"  # the full protocol before the colour check
# Oracle settings that choose the flow itself: what a comparison of flows varies, so not named as a difference
FLOW_SETTINGS = ("flow", "flow_weights", "flow_refine", "upsample", "flow_lookup")


def _load(path: Path) -> dict[str, Any] | None:
    return json.loads(path.read_text()) if path.is_file() else None


def _xyz(errors: list[float]) -> str:
    """The mean of an error's x, y, z entries (the first three), three decimals."""
    return f"{sum(errors[:3]) / 3:.3f}"


def _share(value: float | None, ci: list[float] | None) -> str:
    return "n/a" if value is None else f"{value:.0%} [{ci[0]:.0%}, {ci[1]:.0%}]"


def candidate_section(result: dict[str, Any]) -> list[str]:
    s = result["summary"]
    progress, similarity = s["mean_progress"], s["mean_similarity"]
    met = (s["pick_beats_random"] is not None and s["pick_beats_random"] >= PICK_GOAL
           and s["pick_beats_random_ci"][0] > PICK_LOWER)
    from benchmarks.candidate_ranking import rank_correlation

    corr = {k: "n/a" if s[k] is None else f"{s[k]:+.2f}" for k in ("rank_correlation_logit_progress",
                                                                      "rank_correlation_logit_similarity")}
    picture_helps = rank_correlation(result["decisions"], "reward", by="ssim")
    return [
        "## VideoGlue's candidates",
        "",
        (f"`benchmarks/candidate_ranking.py` (commit {result['commit']}): K = {result['k']} candidates at "
         f"{s['decisions']} held-out states (env seeds {result['seeds'][0]}-{result['seeds'][-1]}, expert steps "
         f"{', '.join(map(str, result['decision_steps']))}) of {', '.join(result['tasks'])}; checkpoint "
         f"`{result['model']}`. Progress: Meta-World's reward after the low level drove {result['horizon']} steps "
         "towards the candidate from a copy of the state; similarity: SSIM to the true frame "
         f"{result['horizon']} steps ahead."),
        "",
        "| | classifier's pick | random candidate | best candidate | true future as the subgoal |",
        "|---|---|---|---|---|",
        (f"| progress (reward, 0-10) | {progress['pick']:.2f} | {progress['random']:.2f} | {progress['best']:.2f} | "
         f"{progress['true_subgoal']:.2f} |"),
        f"| similarity (SSIM) | {similarity['pick']:.3f} | {similarity['random']:.3f} | {similarity['best']:.3f} | 1 |",
        "",
        ("- The pick beats a random candidate on progress in "
         f"{_share(s['pick_beats_random'], s['pick_beats_random_ci'])} of the "
         f"{s['decisions_with_differing_progress']} decisions whose candidates differ (goal >= "
         f"{PICK_GOAL:.0%} with the interval above {PICK_LOWER:.0%}: {'met' if met else 'missed'}); on similarity in "
         f"{_share(s['pick_beats_random_similarity'], s['pick_beats_random_similarity_ci'])}."),
        (f"- Rank correlation of the logits with progress {corr['rank_correlation_logit_progress']}, with similarity "
         f"{corr['rank_correlation_logit_similarity']} (Spearman, mean over decisions)."),
        (f"- The candidates: mean pairwise difference {s['candidate_diversity']:.1f} (0-255), SSIM to the current "
         f"frame {s['candidate_ssim_to_current']:.3f}, logits spread over {s['logit_spread']:.3f} within a decision."),
        ("- How much a truer picture helps the low level: rank correlation of the candidates' similarity with their "
         f"progress {'n/a' if picture_helps is None else f'{picture_helps:+.2f}'} (Spearman, mean over decisions). "
         "A pick that judged similarity perfectly would gain no more than that allows; the true future itself leads "
         f"to {progress['true_subgoal']:.2f} against the best candidate's {progress['best']:.2f}."),
        "",
    ]


def generator_quality_section(result: dict[str, Any]) -> list[str]:
    """The subgoal generator's candidates against the true future frame at each evaluation and DDIM step count."""
    lines = [
        "## VideoGlue's subgoal generator: where the grain comes from",
        "",
        (f"`benchmarks/generator_quality.py` (commit {result['commit']}): the tiny config's generator "
         f"({result['subgoal']['image_size'][0]}x{result['subgoal']['image_size'][1]}) trained on "
         f"{result['episodes']} demos of the suite (each task's last one held out); K = {result['candidates']} "
         f"candidates for {result['eval_frames']} held-out frames, scored against the true frame "
         f"{result['subgoal']['horizon']} steps ahead. Roughness: mean absolute difference of vertically adjacent "
         "pixels (0-1); diversity: mean pairwise difference of a frame's candidates (0-255)."),
        "",
        "| step | DDIM steps | roughness (true frames) | PSNR (dB) | SSIM | diversity |",
        "|---|---|---|---|---|---|",
    ]
    for point in result["curve"]:
        for steps, m in point["by_sampling_steps"].items():
            lines.append(f"| {point['step']} | {steps} | {m['roughness']:.3f} ({point['true_roughness']:.3f}) | "
                         f"{m['psnr_db']:.1f} | {m['ssim']:.3f} | {m['diversity']:.1f} |")
    copy = result["copy_current"]
    lines.append(f"| the current frame as the prediction | - | {copy['roughness']:.3f} | {copy['psnr_db']:.1f} | "
                 f"{copy['ssim']:.3f} | - |")
    return [*lines, ""]


def lowlevel_fit_section(result: dict[str, Any], name: str = "lowlevel_fit.json", heading: bool = True) -> list[str]:
    """Each head's fit of the suite demos' x, y, z actions at each evaluation, with the three goals (the section's
    heading only with `heading`, for the first of several files)."""
    def changed(overrides: list[str]) -> str:
        return f", with {', '.join(f'`{o}`' for o in overrides)}" if overrides else ""

    lines = [*(["## VideoGlue's low level", ""] if heading else []),
             (f"`{name}` (`benchmarks/lowlevel_fit.py`, commit {result['commit']}): the tiny low level trained on the "
              f"suite's demos ({result['episodes']} episodes, each task's last held out), batch "
              f"{result['batch_size']}{changed(result.get('overrides', []))}; "
              "mean squared error of the sampled chunk's x, y, z against the demo's (actions normalised to "
              f"[-1, 1]) on {result['eval_frames']} fixed frames, with the true goal {result['horizon']} steps ahead, "
              "the current frame, or another frame's goal as the goal; the last column is the error of predicting the "
              "mean action on the held-out frames."), "",
             ("| head | step | loss | train: true / current / other goal | held-out: true / current / other | "
              "held-out: mean |"),
             "|---|---|---|---|---|---|"]
    for run in result["runs"]:
        for point in run["curve"]:
            fit = point["fit"]
            cells = [" / ".join(_xyz(fit[split][g]) for g in ("true", "current", "other"))
                     for split in ("train", "held_out")]
            lines.append(f"| {run['head']} | {point['step']} | {point['loss']:.3f} | {cells[0]} | {cells[1]} | "
                         f"{_xyz(fit['held_out']['mean'])} |")
    return [*lines, ""]


def lowlevel_variants_section(results: dict[str, dict[str, Any]]) -> list[str]:
    """The dev sweep of the low level's config (`lowlevel_fit_variants/`, file name -> result): each head's
    overrides (and its demos when they are not the suite's), its held-out error every 5000 steps and at its last
    step, beside the error of predicting the mean."""
    lines = ["### The low level's input and augmentation (dev sweep)", "",
             ("`lowlevel_fit_variants/` (`benchmarks/lowlevel_fit.py --set ...`): each run "
              "changing the tiny config's low level as listed; x, y, z error of the chunk on the held-out demos "
              "(each task's last; never the evaluation seeds) with the true goal, the current frame, another frame's "
              "goal, and the mean action's error. Chosen on these numbers, then driven by oracle subgoals."), "",
             "| run | head | changes | commit | step | held-out: true / current / other | mean | train: true |",
             "|---|---|---|---|---|---|---|---|"]
    for name, result in results.items():
        changed = [f"`{o}`" for o in result.get("overrides", [])]
        if result["demos"] != SUITE_DEMOS:  # lowlevel_fit's default
            changed.append(f"demos `{result['demos']}`")
        changes = ", ".join(changed) or "none (the tiny config)"
        for run in result["runs"]:
            for point in run["curve"]:
                if point["step"] % 5000 and point is not run["curve"][-1]:
                    continue
                held = point["fit"]["held_out"]
                lines.append(f"| `{name}` | {run['head']} | {changes} | {result['commit']} | {point['step']} | "
                             f"{' / '.join(_xyz(held[g]) for g in ('true', 'current', 'other'))} | "
                             f"{_xyz(held['mean'])} | {_xyz(point['fit']['train']['true'])} |")
    return [*lines, ""]


def subgoal_outcomes(run: dict[str, Any]) -> dict[tuple[str, int], bool]:
    """(task, env seed) -> success of one oracle-subgoal variant."""
    return {(task, e["seed"]): bool(e["success"]) for task, eps in run["episodes"].items() for e in eps}


def _agreement_table(result: dict[str, Any]) -> list[str]:
    """Per task and variant, the mean over episodes of the median cosine and norm ratio between the low level's
    and the expert's xyz action in the same state (runs that recorded them)."""
    variants = result["variants"]
    if not any("action_cosine" in e for run in variants.values() for eps in run["episodes"].values() for e in eps):
        return []

    def cell(episodes: list[dict[str, Any]]) -> str:
        kept = [e for e in episodes if e.get("action_cosine") is not None]
        if not kept:
            return "-"
        return (f"{fmean(e['action_cosine'] for e in kept):+.2f} / "
                f"{fmean(e['action_norm_ratio'] for e in kept):.2f}")

    lines = [("Along each episode, the low level's hand motion against the expert's action in the same state "
              "(median over the steps where the expert moves; mean over episodes): cosine / norm ratio."), "",
             "| task | " + " | ".join(variants) + " |", "|---" * (len(variants) + 1) + "|"]
    lines += [f"| {task} | " + " | ".join(cell(run["episodes"][task]) for run in variants.values()) + " |"
              for task in result["tasks"]]
    everything = [[e for eps in run["episodes"].values() for e in eps] for run in variants.values()]
    lines.append("| all | " + " | ".join(cell(eps) for eps in everything) + " |")
    for label, success in (("successful episodes", True), ("failed episodes", False)):
        lines.append(f"| {label} | " + " | ".join(cell([e for e in eps if bool(e["success"]) is success])
                                                  for eps in everything) + " |")
    return [*lines, ""]


def oracle_subgoals_section(results: dict[str, dict[str, Any]],
                            suite_runs: dict[str, dict[str, Any]] | None = None) -> list[str]:
    """`oracle_subgoals.py`'s runs (file name -> result): each low level's success per task when driven by the true
    future frame as its subgoal (at the run's image size), over all episodes (Wilson 95 %) against the goal, and
    each variant's paired difference with each reference run (`ORACLE_SUBGOALS_REFERENCES`, and the run it changes
    one thing from, `ORACLE_SUBGOALS_CHANGED_FROM`) on the episodes both ran; a variant that drives a suite run's
    checkpoint (`ORACLE_SUBGOALS_OF_SUITE_RUNS`) is also paired with that run (`suite_runs`: file name -> run)."""
    from benchmarks.suite.stats import wilson

    def outcomes(ref: str) -> dict[tuple[str, int], bool]:
        return subgoal_outcomes(next(iter(results[ref]["variants"].values())))

    lines = ["## VideoGlue's low level towards oracle subgoals", ""]
    for name, result in results.items():
        variants = result["variants"]
        lines += [(f"`{name}` (commit {result.get('commit') or 'not recorded'}): the true frame {result['horizon']} "
                   f"steps ahead as the subgoal, a new one every {result['subgoal_interval']} steps, env seeds "
                   f"{result['eval_seeds'][0]}-{result['eval_seeds'][-1]}, at most {result['max_steps']} steps, "
                   f"{result['image_size']}x{result['image_size']} images"
                   + (f" of the camera window (top, left, side) {tuple(result['crop'])}" if result.get("crop") else "")
                   + "; "
                   f"training steps: {', '.join(f'{v} {variants[v]['train_steps']}' for v in variants)}."), "",
                  "| task | " + " | ".join(variants) + " |", "|---" * (len(variants) + 1) + "|"]
        every: dict[str, list[bool]] = {v: [] for v in variants}
        for task in result["tasks"]:
            cells = []
            for v, run in variants.items():
                oks = [bool(e["success"]) for e in run["episodes"][task]]
                every[v] += oks
                cells.append(f"{sum(oks)} / {len(oks)}")
            lines.append(f"| {task} | " + " | ".join(cells) + " |")
        cells = []
        for oks in every.values():
            r = wilson(sum(oks), len(oks))
            verdict = "met" if r.rate >= LOWLEVEL_GOAL else "missed"
            cells.append(f"{r.rate:.1%} [{r.low:.1%}, {r.high:.1%}] (goal >= {LOWLEVEL_GOAL:.0%}: {verdict})")
        lines += ["| all | " + " | ".join(cells) + " |", "", *_agreement_table(result)]
        refs = (*ORACLE_SUBGOALS_REFERENCES, *([ORACLE_SUBGOALS_CHANGED_FROM[name]]
                                               if name in ORACLE_SUBGOALS_CHANGED_FROM else []))
        for ref in dict.fromkeys(r for r in refs if r in results and r != name):
            for v, run in variants.items():
                d = paired_on_shared(subgoal_outcomes(run), outcomes(ref))
                if d is not None:
                    lines += [(f"{v} - `{ref}` on the {d.n} episodes both ran: {d.mean:+.1%} "
                               f"[{d.low:+.1%}, {d.high:+.1%}]."), ""]
        for v, run in variants.items():
            suite = (suite_runs or {}).get(ORACLE_SUBGOALS_OF_SUITE_RUNS.get(v, ""))
            d = None if suite is None else paired_on_shared(
                subgoal_outcomes(run), {(e["task"], e["seed"]): bool(e["success"]) for e in suite["episodes"]})
            if d is not None:
                lines += [(f"{v} - the same checkpoint on the suite with its own generator's subgoals "
                           f"(`suite/runs/{ORACLE_SUBGOALS_OF_SUITE_RUNS[v]}`) on the {d.n} episodes both ran: "
                           f"{d.mean:+.1%} [{d.low:+.1%}, {d.high:+.1%}]."), ""]
    return lines


def flow_section(curve: dict[str, Any] | None, bench: dict[str, Any] | None) -> list[str]:
    lines = ["## Learned flow", ""]
    if curve is not None:
        c, last = curve["config"], curve["eval"][-1]
        start = f"fine-tuned from `{Path(curve['init']).name}`" if curve.get("init") else "from scratch"
        extra = f", the object term weighted {c['object_weight']:g}" if c.get("object_weight") else ""
        data = curve.get("data", {})
        ways = ", each video also played backwards (`--both-ways`)" if data.get("both_ways") else ""
        pairs = f" ({data['train_pairs']} training pairs{ways})" if "train_pairs" in data else ""
        convex = " with RAFT-large's convex upsampler (`--convex-upsampling`)" if c.get("convex_upsampling") else ""
        lines += [(f"`videoglue-train-flow` (RAFT-small{convex} {start} on exact-flow Meta-World renders{pairs}): "
                   f"{last['step']} steps of batch {c['batch_size']} at peak rate {c['lr']:g}, "
                   f"{c['num_flow_updates']} flow updates{extra}; validation on the "
                   f"held-out tasks{' (both ways)' if ways else ''}: EPE {last['epe_object_px']:.2f} px on the "
                   f"object, {last['epe_moving_px']:.2f} px on all moving pixels (`learned_flow_curve.json`; object / "
                   "moving EPE at each evaluation: "
                   + ", ".join(f"{e['step']}: {e['epe_object_px']:.2f} / {e['epe_moving_px']:.2f}"
                               for e in curve["eval"]) + ")."), ""]
    if bench is not None:
        seeds = "seed 0" if bench["seeds"] == 1 else f"seeds 0-{bench['seeds'] - 1}"
        round_trip = all("object_round_trip" in r for r in bench["rows"])
        back = all("epe_object_backward_px" in r for r in bench["rows"])
        lines += [(f"`benchmarks/bench_flow.py` on {', '.join(bench['tasks'])} ({seeds}, consecutive AVDC oracle "
                   "frames, corner2; error on the object pixels still visible next, and on every moving pixel"
                   + ("; the share of those object pixels that pass the plan's forward-backward check"
                      if round_trip else "")
                   + ("; the error of the reversed pair against the true backward flow" if back else "") + "):"), "",
                  ("| size | setting | ms per pair | EPE object px (mean / median) | object pixels < 1 px | "
                   + ("object pixels kept by the round trip | " if round_trip else "")
                   + ("EPE object px, backward | " if back else "") + "EPE moving px |"),
                  "|---|---|---|---|---|---|" + ("---|" if round_trip else "") + ("---|" if back else "")]
        lines += [f"| {r['size']} | {r['setting']} | {r['ms_per_pair']} | {r['epe_object_px']:.2f} / "
                  f"{r['epe_object_median_px']:.2f} | {r['object_within_1px']:.0%} | "
                  + (f"{r['object_round_trip']:.0%} | " if round_trip else "")
                  + (f"{r['epe_object_backward_px']:.2f} | " if back else "") + f"{r['epe_moving_px']:.2f} |"
                  for r in bench["rows"]]
        verdicts = [f"{'met' if r['epe_object_px'] < EPE_GOAL_PX else 'missed'} by `{r['setting']}` "
                    f"({r['epe_object_px']:.2f} px)" for r in bench["rows"]
                    if r["setting"] in LEARNED_SETTINGS and r["size"] == "128x128"]
        if verdicts:
            lines += ["", f"EPE < {EPE_GOAL_PX} px on the object at 128x128: {'; '.join(verdicts)}."]
    return [*lines, ""] if len(lines) > 2 else []


def precision_bound_section(bound: dict[str, Any]) -> list[str]:
    """`flow_precision_bound.json`: per flow setting, how far the first plan's last subgoal lands from the truth."""
    seeds = bound["seeds"]
    episodes = bound["episodes"]
    hard = [e for e in episodes if e["task"] in HARD_TASKS]
    good_m = bound["good_plan_m"]
    hard_names = ", ".join(t.removesuffix("-v3") for t in HARD_TASKS)
    lines = ["## How precise the flow must be", "",
             (f"`benchmarks/flow_precision_bound.py` (`flow_precision_bound.json`, commit {bound['commit']}): the "
              f"first plan at reset of {len(bound['tasks'])} tasks x cameras {', '.join(bound['cameras'])} x dev seeds "
              f"{seeds[0]}-{seeds[-1]} ({len(episodes)} plans, {bound['image_size']}x{bound['image_size']}), every "
              f"setting with the forward-backward check at {bound['consistency_px']:g} px (its own backward flow) and "
              f"the colour check at {bound['colour_check_rgb']:g}; the error of the last subgoal against the grasp "
              "point carried by the object's true pose, in all and split along the camera's viewing ray through the "
              "true point (a motion the image shows only as the object's change of scale) and across it. `exact`: "
              "the simulator's flow read at the pixel a point falls in; `bilinear`: read bilinearly; `cells N`: "
              "averaged over N x N cells and upsampled bilinearly (a network's 1/N grid fitted to every pixel of a "
              "cell alike, upsampled as RAFT-small upsamples its 1/8 grid); `convex N`: each pixel takes the nearest "
              "of the 3 x 3 cell averages around it (RAFT's convex upsampler mixes those 9 cells)."
              + "".join(f" `{name}`: {what}." for name, (what, _, _) in {**ESTIMATED_FLOWS, **PLAN_VARIANTS}.items()
                        if name in bound["summary"])
              + "".join(f" `learned {name}`: the learned backend with `{path}`." for name, path in
                        bound.get("learned_weights", {}).items())), "",
             (f"| setting | median error (m) | mean error (m) | median along / across the ray (m) | "
              f"within {good_m * 100:g} cm | within {good_m * 100:g} cm, {hard_names} | along / across, {hard_names} "
              "| plans lost |"),
             "|---|---|---|---|---|---|---|---|"]
    for name, row in bound["summary"].items():
        hard_good = sum(e["rows"][name]["end_error_m"] < good_m for e in hard)
        hard_along, hard_across = (median([e["rows"][name][f"{part}_m"] for e in hard])
                                   for part in ("along_ray", "across_ray"))
        lines.append(f"| {name} | {row['median_error_m']:.3f} | {row['mean_error_m']:.3f} | "
                     f"{row['median_along_ray_m']:.3f} / {row['median_across_ray_m']:.3f} | "
                     f"{row['good']} / {row['episodes']} [{row['good_low']:.0%}, {row['good_high']:.0%}] | "
                     f"{hard_good} / {len(hard)} | {hard_along:.3f} / {hard_across:.3f} | "
                     f"{row['lost']} / {row['episodes']} |")
    lines += ["", (f"The object's mask at reset (median pixels of {bound['image_size']}x{bound['image_size']}): "
                   f"{median([e['mask_pixels'] for e in episodes]):g} over all plans, "
                   f"{median([e['mask_pixels'] for e in hard]):g} on {hard_names}; there the true motion's part "
                   f"along the ray has a median of {median([e['rows']['exact']['true_along_ray_m'] for e in hard]):.3f}"
                   " m.")]
    return [*lines, ""]


def _partial(run: dict[str, Any]) -> str:
    """", a partial run of N of M episodes" for an oracle run stopped before the end (`complete` false)."""
    if run.get("complete", True):
        return ""
    planned = len(run["tasks"]) * len(run["cameras"]) * len(run["seeds"])
    return f", a partial run: {len(run['episodes'])} of {planned} episodes, to go on with `--resume`"


def oracle_flow_lines(learned: dict[str, Any], others: dict[str, dict[str, Any]]) -> list[str]:
    """The learned flow's oracle run against other flows' runs on the episodes they share (task, camera, seed),
    as paired differences of success."""

    mine = episode_outcomes(learned)
    lines = [(f"`benchmarks/avdc_oracle.py --flow learned` (AVDC's pipeline on the true future, 128x128): "
              f"{learned['summary']['mean_success']:.1f} % over {len(mine)} episodes "
              f"(`avdc_oracle_learned_flow.json`{_partial(learned)}; "
              + (f"the weights shipped at its commit {learned['commit']}"
                 if learned.get("settings", {}).get("flow_weights") is None
                 else f"weights `{learned['settings']['flow_weights']}`") + ").")]
    for name, run in others.items():
        d = paired_on_shared(mine, episode_outcomes(run))
        if d is None:
            continue
        verdict = ""
        if name == "true flow":
            verdict = f" (goal: within {TRUE_FLOW_GAP:.0%}: {'met' if d.low >= -TRUE_FLOW_GAP else 'missed'})"
        lines.append(f"- learned - {name}: {d.mean:+.1%} [{d.low:+.1%}, {d.high:+.1%}] over {d.n} shared episodes"
                     + verdict + settings_caveat(learned, run) + ".")
    return lines


def settings_caveat(run: dict[str, Any], other: dict[str, Any]) -> str:
    """' (settings differ: ...; controller thresholds differ: ...)' naming what two oracle runs set differently
    besides their flow, or '' when nothing else differs."""
    thresholds = run.get("settings", {}).get("thresholds", {}).keys() | other.get("settings", {}).get(
        "thresholds", {}).keys()
    differ = [k for k in differing_settings(run, other) if k not in FLOW_SETTINGS]
    settings, controller = [k for k in differ if k not in thresholds], [k for k in differ if k in thresholds]
    parts = [*([f"settings differ: {', '.join(settings)}"] if settings else []),
             *([f"controller thresholds differ: {', '.join(controller)}"] if controller else [])]
    return f" ({'; '.join(parts)})" if parts else ""


def true_flow_section(run: dict[str, Any], earlier: dict[str, dict[str, Any]] | None = None) -> list[str]:
    """AVDC's pipeline with the simulator's flow: success per task (Wilson 95 %) and the mean over every episode,
    each against its goal (the mean >= 85 %, each hard task >= 60 %); then against each `earlier` run (file name ->
    run) on the episodes both hold, as a paired difference naming what they set differently."""
    from benchmarks.suite.stats import paired_difference, wilson

    per_task: dict[str, list[bool]] = {}
    for e in run["episodes"]:
        per_task.setdefault(e["task"], []).append(bool(e["success"]))
    everything = [ok for oks in per_task.values() for ok in oks]

    def rate(oks: list[bool]) -> str:
        r = wilson(sum(oks), len(oks))
        return f"{r.rate:.1%} [{r.low:.1%}, {r.high:.1%}] ({r.successes} / {r.n})"

    def verdict(oks: list[bool], goal: float) -> str:
        return "met" if sum(oks) / len(oks) >= goal else "missed"

    commit = run.get("commit") or "not recorded"
    intro = (f"`benchmarks/avdc_oracle.py --flow true` (`avdc_oracle_true_flow.json`, commit {commit}): "
             f"{len(run['tasks'])} tasks x {len(run['cameras'])} cameras x {len(run['seeds'])} seeds{_partial(run)}, "
             f"the controller's thresholds as recorded there. Mean: {rate(everything)}; goal >= {PIPELINE_GOAL:.0%}: "
             f"{verdict(everything, PIPELINE_GOAL)}.")
    lines = ["## AVDC's pipeline on the true future with the simulator's flow", "", intro, "",
             "| task | success | goal |", "|---|---|---|"]
    for task, oks in per_task.items():
        goal = f">= {HARD_TASK_GOAL:.0%}: {verdict(oks, HARD_TASK_GOAL)}" if task in HARD_TASKS else ""
        lines.append(f"| {task} | {rate(oks)} | {goal} |")
    lines.append("")
    mine = episode_outcomes(run)
    for name, other in (earlier or {}).items():
        theirs = episode_outcomes(other)
        shared = sorted(set(mine) & set(theirs))
        d = paired_difference([mine[k] for k in shared], [theirs[k] for k in shared])
        line = (f"Against `{name}` (commit {other.get('commit') or 'not recorded'}) on the {d.n} episodes both hold: "
                f"{d.mean:+.1%} [{d.low:+.1%}, {d.high:+.1%}]{settings_caveat(run, other)}.")
        lines += [line, ""]
    return lines


def part_sections(root: Path) -> list[str]:
    """The sections for the JSONs present under `root` (benchmarks/results)."""
    lines: list[str] = []
    for i, path in enumerate(sorted(root.glob("lowlevel_fit*.json"))):
        lines += lowlevel_fit_section(_load(path), path.name, heading=i == 0)
    variants = {path.stem: _load(path) for path in sorted((root / "lowlevel_fit_variants").glob("*.json"))}
    if variants:
        lines += lowlevel_variants_section(variants)
    subgoal_runs = {path.name: _load(path) for path in sorted(root.glob("oracle_subgoals*.json"))}
    suite_runs = {name: run for name, run in subgoal_runs.items() if run is not None and "episodes" in run}
    if suite_runs:
        checkpoints = {name: _load(root / "suite" / "runs" / name) for name in ORACLE_SUBGOALS_OF_SUITE_RUNS.values()}
        lines += oracle_subgoals_section(suite_runs, {n: r for n, r in checkpoints.items() if r is not None})
    ranking = _load(root / "candidate_ranking.json")
    if ranking is not None:
        lines += candidate_section(ranking)
    quality = _load(root / "generator_quality.json")
    if quality is not None:
        lines += generator_quality_section(quality)
    lines += flow_section(_load(root / "learned_flow_curve.json"), _load(root / "bench_flow_held_out.json"))
    learned = _load(root / "avdc_oracle_learned_flow.json")
    if learned is not None:
        others = {name: run for name, run in (("true flow", _load(root / "avdc_oracle_true_flow.json")),
                                              ("DIS (the oracle's default)", _load(root / "avdc_oracle.json")))
                  if run is not None}
        lines += [*oracle_flow_lines(learned, others), ""]
    bound = _load(root / "flow_precision_bound.json")
    if bound is not None:
        lines += precision_bound_section(bound)
    true_flow = _load(root / "avdc_oracle_true_flow.json")
    if true_flow is not None:
        earlier = {path.name: _load(path) for path in [root / EARLIER_TRUE_FLOW] if path.is_file()}
        lines += true_flow_section(true_flow, earlier)
    return lines + sweep_sections(root)
