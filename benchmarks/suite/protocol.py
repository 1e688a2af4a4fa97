"""The suite's protocol, one place for every number a result depends on: camera, image size, episode length,
which env seeds the demos and the evaluations use, and the rule that picks the suite's tasks.

Demos come from env seeds DEMO_SEED, DEMO_SEED + 1, ... (the expert's first DEMOS_PER_TASK successes, as
`videoglue-metaworld-demos --seed DEMO_SEED --episodes DEMOS_PER_TASK` keeps them); evaluations use seeds
0 .. EVAL_SEEDS - 1, which never overlap. An episode succeeds when Meta-World's `success` is true at any of its at
most EPISODE_LENGTH steps, as `lerobot-eval` reads `is_success` (it stops an env at its first success).
EPISODE_LENGTH is below Meta-World's 500 so that CPU evaluation of the policies is affordable; every policy and
every baseline is evaluated at the same length.
"""

# Re-exported: the demo generator's and the VideoGlue benchmarks' values, so the suite reads them from here.
from benchmarks.videoglue_runs import CAMERA, DEMO_SEED  # noqa: F401
from dataset_tools.metaworld_demos import MAX_ATTEMPTS_FACTOR, STEPS_AFTER_SUCCESS  # noqa: F401

IMAGE_SIZE = 64
# The `-window` variants' camera window (top, left, side), from benchmarks/results/workspace_crop.json: the square
# around the experts' hand and object paths on the suite's tasks (demo seeds), where the full frame gives them
# about a sixth of its width.
WORKSPACE_CROP = (0.356, 0.374, 0.333)
EPISODE_LENGTH = 200
DEMOS_PER_TASK = 10
EVAL_SEEDS = 25
CONSTANT_SELECTION_DEMOS = 5  # the best constant action is chosen on the first 5 demo seeds
CONSTANT_GRID_XYZ = (-1.0, 0.0, 1.0)
CONSTANT_GRID_GRIPPER = (-1.0, 1.0)

BASELINES = ("expert", "still", "constant", "replay-mean", "replay-nearest")
RULE_BLIND = ("still", "constant", "replay-mean")
EXPERT_MIN = 0.95
BLIND_MAX = 0.10
SUITE_SIZE = 6  # tasks in the suite: the fewest the suite issue allows, since CPU evaluation is the bottleneck
RULE = (f"expert success >= {EXPERT_MIN:.0%} and the best of {', '.join(RULE_BLIND)} <= {BLIND_MAX:.0%} over "
        f"seeds 0-{EVAL_SEEDS - 1} ({CAMERA} {IMAGE_SIZE}x{IMAGE_SIZE}, at most {EPISODE_LENGTH} steps); of the "
        f"tasks that pass, AVDC's first (in AVDC's order), then the others in name order, the first {SUITE_SIZE}")
DEMO_SEEDS_TRIED = MAX_ATTEMPTS_FACTOR * DEMOS_PER_TASK
