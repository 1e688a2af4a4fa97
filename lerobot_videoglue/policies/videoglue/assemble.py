"""`videoglue-assemble`: a `videoglue` checkpoint from parts trained in separate runs, with no training.

    videoglue-assemble --output_dir outputs/vg --subgoal.path=<dir|repo> --lowlevel.path=<dir|repo> \
        --classifier.path=<dir|repo> [--num_candidates=8 ... any other videoglue field]

The result is an ordinary LeRobot checkpoint folder (config.json with the parts' configs, model.safetensors with
their weights, the processors, a model card): `lerobot-eval --policy.path=<output_dir>` runs it, `hf upload`
publishes it, and the parts' folders are no longer needed. The policy acts through the low level's camera. The
folder is written beside `output_dir` and moved into place when complete.
"""

import argparse
from pathlib import Path

import draccus
from lerobot.configs import PreTrainedConfig

from lerobot_videoglue.policies.checkpoint_path import checkpoint_path_problem
from lerobot_videoglue.policies.renamed_fields import renamed_fields_message
from lerobot_videoglue.policies.staged_folder import staged_folder
from lerobot_videoglue.policies.videoglue.configuration_videoglue import (
    PARTS,
    RENAMED_FIELDS,
    VideoGlueConfig,
)


def assemble(output_dir: Path, overrides: list[str], overwrite: bool = False) -> Path:
    """Build the composite from `--<part>.path=...` and other `VideoGlueConfig` overrides; save it to output_dir."""
    from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGluePolicy
    from lerobot_videoglue.policies.videoglue.processor_videoglue import make_videoglue_pre_post_processors

    output_dir = Path(output_dir)
    if output_dir.exists() and not overwrite:
        raise FileExistsError(f"{output_dir} exists; pass --overwrite to replace it")
    renamed = renamed_fields_message([arg.removeprefix("--").split("=", 1)[0] for arg in overrides], RENAMED_FIELDS,
                                     prefix="--")
    if renamed is not None:
        raise ValueError(renamed)
    config = draccus.parse(VideoGlueConfig, args=overrides)
    missing = [part for part in PARTS if config.part(part).path is None]
    if missing:
        raise ValueError(f"videoglue-assemble needs every part; missing {', '.join(f'--{p}.path' for p in missing)}")
    for part in PARTS:
        problem = checkpoint_path_problem(config.part(part).path)
        if problem is not None:
            raise ValueError(f"--{part}.path={config.part(part).path!r}: {problem}")
    try:
        acting = PreTrainedConfig.from_pretrained(config.lowlevel.path)  # the low level's camera is the robot's
    except (OSError, ValueError) as exc:
        raise ValueError(f"lowlevel.path={config.lowlevel.path!r}: not a LeRobot checkpoint ({exc})") from exc
    config.camera = acting.camera
    config.input_features = dict(acting.input_features)
    config.output_features = dict(acting.output_features)
    policy = VideoGluePolicy(config)
    preprocessor, postprocessor = make_videoglue_pre_post_processors(config)
    with staged_folder(output_dir) as staging:
        policy.save_pretrained(staging)
        preprocessor.save_pretrained(staging)
        postprocessor.save_pretrained(staging)
        policy.write_model_card(staging / "README.md")
    return output_dir


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0], epilog="Other arguments are fields of "
                                     "the videoglue config, e.g. --subgoal.path=outputs/sub/checkpoints/last/"
                                     "pretrained_model --num_candidates=4.")
    parser.add_argument("--output_dir", type=Path, required=True, help="checkpoint folder to write")
    parser.add_argument("--overwrite", action="store_true", help="replace an existing output_dir")
    args, overrides = parser.parse_known_args(argv)
    try:
        path = assemble(args.output_dir, overrides, overwrite=args.overwrite)
    except (ValueError, FileExistsError) as err:  # bad parts or flags: one line naming them, no traceback
        parser.error(str(err))
    print(f"videoglue policy written to {path}; run it with lerobot-eval --policy.path={path}")


if __name__ == "__main__":
    main()
