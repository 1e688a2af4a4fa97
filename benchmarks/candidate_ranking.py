"""Are VideoGlue's real candidates any good, and does the classifier pick the good ones? Judged by what the
classifier never sees.

For a trained VideoGlue checkpoint (SuSIE mode), on the suite's tasks, from held-out states: env seeds
RANKING_SEED.. (neither the demos' 100.. nor the evaluations' 0..24), the scripted expert driven to steps
DECISION_STEPS. At each such state the generator samples K candidates (one batched call, as acting does) and the
classifier scores them. Each candidate is then judged two ways:
  (a) similarity: SSIM to the true frame HORIZON steps ahead (the expert rolled forward from a copy of the
      simulator state, `expert_video`), at the generator's size; and the mean absolute error on the pixels that
      change between now and then or show the object (the robot and the object: a copy of the current frame
      scores badly there);
  (b) progress: from the copied state, the trained low level is driven towards the candidate for HORIZON steps
      (the subgoal interval); progress is Meta-World's shaped reward at the end (0-10, higher is nearer success),
      and whether the task was solved on the way. The true frame as the subgoal gives the same row for reference.
Per decision the JSON keeps the classifier's pick, a random candidate (drawn from the decision's own generator),
the best candidate, every candidate's logit and qualities; the summary has the share of decisions whose candidates'
progress differs where the pick beats the random one (ties count one half) with a bootstrap 95 % interval, the
same for similarity, the mean rank correlation (Spearman) between logit and each quality, the candidates'
diversity (mean pairwise absolute difference, 0-255) and their SSIM to the current frame (a generator that copies
the scene scores 1 there).

    PYTHONPATH=. python benchmarks/candidate_ranking.py --model CHECKPOINT [--tasks suite] [--seeds 3] [--k 8]
        [--json benchmarks/results/candidate_ranking.json] [--pictures DIR]
"""

import argparse
import json
import os
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
import torch.nn.functional as F
from scipy.stats import spearmanr
from tqdm import tqdm

from benchmarks.common import write_result
from benchmarks.image_metrics import ssim
from benchmarks.suite import protocol as p
from benchmarks.videoglue_runs import to_images

RANKING_SEED = 200  # held-out initial states: demos use 100..129, evaluations 0..24
DECISION_STEPS = (0, 20, 40)  # expert steps at which a decision is judged
HORIZON = 20  # VideoGlue's subgoal horizon and interval in 'susie' (the classifier's positive range is around it)
CHANGED = 25.0  # a pixel "changes" between now and the true future when it moves by more than this (0-255)
BOOTSTRAP = 10_000


def _uint8(images: torch.Tensor) -> np.ndarray:
    """(N, 3, h, w) in [0, 1] -> (N, h, w, 3) uint8."""
    return (images.clamp(0, 1) * 255).round().byte().permute(0, 2, 3, 1).cpu().numpy()


def similarity(candidate: np.ndarray, true: np.ndarray, region: np.ndarray) -> dict[str, float]:
    """(a) of one candidate (h, w, 3) uint8 against the true future frame: SSIM, and the mean absolute error on
    `region` (h, w) bool (0-255)."""
    error = np.abs(candidate.astype(np.float64) - true.astype(np.float64)).mean(-1)
    return {"ssim": ssim(candidate, true), "region_mae": float(error[region].mean()) if region.any() else 0.0}


def progress(policy: Any, env: Any, goal: torch.Tensor, text: str, steps: int) -> dict[str, float]:
    """(b): the low level driven towards `goal` (1, 3, h, w) for `steps` env steps from the env's state, which is
    put back afterwards. Meta-World's reward at the end and whether the task was solved on the way."""
    from lerobot_videoglue.keys import SUBGOAL_KEY

    start = env.snapshot()
    policy.reset()
    camera = env.cameras[0]
    frame, solved, reward = env.render_camera(camera)["rgb"], False, 0.0
    try:
        for _ in range(steps):
            batch = {policy.config.image_key: to_images(frame[None]), SUBGOAL_KEY: goal, "task": [text]}
            with torch.no_grad():
                action = policy.select_action(batch)[0].cpu().numpy()
            obs, reward, _, _, info = env.step(action)
            frame, solved = obs["pixels"][camera], solved or bool(info["is_success"])
    finally:
        env.restore(start)
    return {"reward": float(reward), "success": float(solved)}


def judge_decision(policy: Any, env: Any, text: str, k: int, generator: torch.Generator,
                   rng: np.random.Generator) -> dict[str, Any]:
    """Sample K candidates at the env's state, score them, and judge each by (a) and (b)."""
    from lerobot_videoglue.envs.metaworld_oracle import expert_video

    video = expert_video(env, lambda length: [0, min(HORIZON, length - 1)], views=("rgb", "mask"))
    now, future = video.views["rgb"]
    current = to_images(now[None])
    with torch.no_grad():
        sampled, scores = policy.sample_and_score(current, [text], k, generator=generator)  # as acting does
        candidates, logits = sampled[0, :, :, -1], scores[0]  # (K, 3, h, w), (K,)
    size = candidates.shape[-2:]
    true = F.interpolate(to_images(future[None]), size=size, mode="area")
    true_u8, now_u8, cand_u8 = _uint8(true)[0], _uint8(F.interpolate(current, size=size, mode="area"))[0], \
        _uint8(candidates)
    masks = [F.interpolate(torch.from_numpy(m[None, None].astype(np.float32)), size=size, mode="area")[0, 0] > 0
             for m in video.views["mask"]]
    region = (np.abs(true_u8.astype(float) - now_u8.astype(float)).max(-1) > CHANGED) | masks[0].numpy() \
        | masks[1].numpy()
    quality = []
    for j in range(k):
        q = similarity(cand_u8[j], true_u8, region)
        q.update(progress(policy, env, candidates[j:j + 1], text, HORIZON))
        quality.append(q)
    pick, random_pick = int(torch.argmax(logits)), int(rng.integers(k))
    best_progress = int(np.argmax([q["reward"] for q in quality]))
    best_similarity = int(np.argmax([q["ssim"] for q in quality]))
    pairwise = [np.abs(cand_u8[i].astype(float) - cand_u8[j].astype(float)).mean()
                for i in range(k) for j in range(i + 1, k)]
    return {
        "pick": _numbers(quality[pick]), "random": _numbers(quality[random_pick]),
        "best": {"progress": quality[best_progress]["reward"], "similarity": quality[best_similarity]["ssim"]},
        "true_subgoal": progress(policy, env, true, text, HORIZON),
        "pick_index": pick, "random_index": random_pick, "logits": [round(float(x), 5) for x in logits],
        "candidates": quality,
        "diversity": float(np.mean(pairwise)) if pairwise else 0.0,
        "ssim_to_current": float(np.mean([ssim(c, now_u8) for c in cand_u8])),
        "pictures": (now_u8, true_u8, cand_u8),
    }


def _numbers(q: dict[str, float]) -> dict[str, float]:
    return {"progress": q["reward"], "similarity": q["ssim"]}


def beats_share(decisions: list[dict[str, Any]], key: str, seed: int = 0) -> dict[str, Any]:
    """Over decisions whose candidates differ in `key`, the share where the pick beats the random candidate (ties:
    one half), with a bootstrap 95 % interval over decisions."""
    field = {"progress": "reward", "similarity": "ssim"}[key]
    scores = []
    for d in decisions:
        values = [c[field] for c in d["candidates"]]
        if max(values) - min(values) > 1e-9:
            a, b = d["pick"][key], d["random"][key]
            scores.append(1.0 if a > b else 0.5 if a == b else 0.0)
    if not scores:
        return {"share": None, "ci": None, "decisions": 0}
    scores_array = np.asarray(scores)
    rng = np.random.default_rng(seed)
    boot = scores_array[rng.integers(len(scores), size=(BOOTSTRAP, len(scores)))].mean(1)
    return {"share": float(scores_array.mean()), "ci": [float(np.percentile(boot, 2.5)),
                                                         float(np.percentile(boot, 97.5))], "decisions": len(scores)}


def rank_correlation(decisions: list[dict[str, Any]], field: str, by: str | None = None) -> float | None:
    """Mean Spearman correlation between the candidates' quality `field` and `by` (another quality of theirs; None:
    the classifier's logits), over decisions where both vary."""
    values = []
    for d in decisions:
        quality = [c[field] for c in d["candidates"]]
        score = d["logits"] if by is None else [c[by] for c in d["candidates"]]
        if np.ptp(quality) > 1e-9 and np.ptp(score) > 1e-9:
            values.append(spearmanr(score, quality).statistic)
    return float(np.mean(values)) if values else None


def summarize(decisions: list[dict[str, Any]]) -> dict[str, Any]:
    progress_share, similarity_share = beats_share(decisions, "progress"), beats_share(decisions, "similarity")

    def mean(path: Sequence[str]) -> float:
        values = []
        for d in decisions:
            value: Any = d
            for key in path:
                value = value[key]
            values.append(value)
        return float(np.mean(values))

    return {
        "decisions": len(decisions),
        "pick_beats_random": progress_share["share"], "pick_beats_random_ci": progress_share["ci"],
        "decisions_with_differing_progress": progress_share["decisions"],
        "pick_beats_random_similarity": similarity_share["share"],
        "pick_beats_random_similarity_ci": similarity_share["ci"],
        "rank_correlation_logit_progress": rank_correlation(decisions, "reward"),
        "rank_correlation_logit_similarity": rank_correlation(decisions, "ssim"),
        "mean_progress": {"pick": mean(["pick", "progress"]), "random": mean(["random", "progress"]),
                          "best": mean(["best", "progress"]), "true_subgoal": mean(["true_subgoal", "reward"])},
        "mean_similarity": {"pick": mean(["pick", "similarity"]), "random": mean(["random", "similarity"]),
                            "best": mean(["best", "similarity"])},
        "success_within_horizon": {"pick": float(np.mean([d["candidates"][d["pick_index"]]["success"]
                                                          for d in decisions])),
                                   "true_subgoal": mean(["true_subgoal", "success"])},
        "candidate_diversity": mean(["diversity"]), "candidate_ssim_to_current": mean(["ssim_to_current"]),
        "logit_spread": float(np.mean([np.ptp(d["logits"]) for d in decisions])),
    }


def save_pictures(folder: Path, name: str, decision: dict[str, Any]) -> None:
    """current | true future | candidates by logit, each labelled with its logit, SSIM and reward."""
    import cv2

    from lerobot_videoglue.viz import CHOSEN_COLOUR, image_grid, save_image

    now, true, candidates = decision["pictures"]
    scale = max(1, 96 // now.shape[0])

    def tile(image: np.ndarray, lines: Sequence[str], framed: bool = False) -> np.ndarray:
        big = cv2.resize(image, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
        for i, line in enumerate(lines):
            cv2.putText(big, line, (2, 11 + 11 * i), cv2.FONT_HERSHEY_SIMPLEX, 0.33, (255, 255, 255), 1,
                        cv2.LINE_AA)
        if framed:
            cv2.rectangle(big, (0, 0), (big.shape[1] - 1, big.shape[0] - 1), CHOSEN_COLOUR, 2)
        return big

    order = np.argsort(-np.asarray(decision["logits"]), kind="stable")
    row = [tile(now, ["now"]), tile(true, [f"true +{HORIZON}", f"r {decision['true_subgoal']['reward']:.2f}"])]
    for j in order:
        q = decision["candidates"][j]
        row.append(tile(candidates[j], [f"logit {decision['logits'][j]:.2f}", f"ssim {q['ssim']:.2f}",
                                        f"r {q['reward']:.2f}"], framed=j == decision["pick_index"]))
    save_image(folder / f"{name}.png", image_grid([row]))


def main(argv: list[str] | None = None) -> dict[str, Any]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", type=Path, required=True, help="a VideoGlue checkpoint (pretrained_model)")
    parser.add_argument("--tasks", default="suite", help="'suite' (benchmarks/results/suite/suite.json) or a list")
    parser.add_argument("--seeds", type=int, default=3, help=f"env seeds {RANKING_SEED}.. per task")
    parser.add_argument("--k", type=int, default=8, help="candidates per decision (GHIL-Glue: 8)")
    parser.add_argument("--json", type=Path, default=Path("benchmarks/results/candidate_ranking.json"))
    parser.add_argument("--pictures", type=Path, default=None, help="one picture per decision here")
    parser.add_argument("--threads", type=int, default=1, help="torch threads (one is fastest on a busy machine)")
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads)
    import lerobot_policy_videoglue  # noqa: F401  (registers the policy types)
    from lerobot_videoglue.envs.metaworld_experts import expert_action
    from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv
    from lerobot_videoglue.envs.metaworld_tasks import parse_tasks, task_descriptions
    from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGluePolicy

    suite_file = Path("benchmarks/results/suite/suite.json")
    tasks = json.loads(suite_file.read_text())["tasks"] if args.tasks == "suite" else parse_tasks(args.tasks)
    policy = VideoGluePolicy.from_pretrained(args.model).eval()
    if policy.config.mode != "susie":
        parser.error(f"{args.model}: candidate ranking judges image subgoals ('susie'), got {policy.config.mode!r}")
    load_start, start = os.getloadavg(), time.perf_counter()
    decisions = []
    bar = tqdm(total=len(tasks) * args.seeds * len(DECISION_STEPS), desc="decisions", unit="decision")
    for task in tasks:
        env = MetaWorldRGBDEnv(task, cameras=[p.CAMERA], image_size=p.IMAGE_SIZE)
        text = task_descriptions()[task]
        try:
            for seed in range(RANKING_SEED, RANKING_SEED + args.seeds):
                env.reset(seed=seed)
                done = 0
                for step in DECISION_STEPS:
                    while done < step:
                        env.step_without_render(expert_action(task, env.raw_observation))
                        done += 1
                    generator = torch.Generator().manual_seed(seed * 1000 + step)
                    decision = judge_decision(policy, env, text, args.k, generator,
                                              np.random.default_rng([seed, step]))
                    if args.pictures is not None:
                        save_pictures(args.pictures, f"{task}_seed{seed}_step{step}", decision)
                    decision.pop("pictures")
                    decisions.append({"task": task, "seed": seed, "step": step, **decision})
                    bar.update(1)
        finally:
            env.close()
    bar.close()
    summary = summarize(decisions)
    result = {"model": str(args.model), "tasks": tasks, "camera": p.CAMERA,
              "image_size": p.IMAGE_SIZE, "k": args.k, "horizon": HORIZON, "decision_steps": list(DECISION_STEPS),
              "seeds": list(range(RANKING_SEED, RANKING_SEED + args.seeds)),
              "policy_config": {"subgoal_sampler": policy.config.subgoal.sampler,
                                "subgoal_sampling_steps": policy.config.subgoal.sampling_steps,
                                "generator_image_size": list(policy.subgoal.image_size)},
              "wall_s": round(time.perf_counter() - start, 1), "summary": summary, "decisions": decisions}
    write_result(args.json, result, load_start)
    print(json.dumps(summary, indent=1))
    return result


if __name__ == "__main__":
    main()
