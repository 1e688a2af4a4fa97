"""`videoglue-import-avdc`: AVDC's released video model (flow-diffusion/AVDC model-<N>.pt) -> an avdc checkpoint.

The checkpoint is what `lerobot-eval --policy.path=<out>` runs (and `lerobot-train --policy.path=<out>` fine-tunes).
LeRobot is imported after the arguments are parsed, so `--help` answers at once.
"""

import argparse
import json
import logging
from pathlib import Path

log = logging.getLogger("videoglue-import-avdc")


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="videoglue-import-avdc", description=__doc__.splitlines()[0])
    parser.add_argument("--checkpoint", type=Path, required=True, help="AVDC's model-<N>.pt (Trainer checkpoint or "
                        "a U-Net state dict)")
    parser.add_argument("--out", type=Path, required=True, help="folder of the LeRobot checkpoint to write")
    parser.add_argument("--preset", help="which released model: metaworld, metaworld_flow, ithor or bridge "
                        "(default: recognised from the weights)")
    parser.add_argument("--frames", type=int, help="clip length with the current frame, for other architectures")
    parser.add_argument("--size", type=int, nargs=2, metavar=("H", "W"), help="model frame size, for other "
                        "architectures")
    parser.add_argument("--camera", default="corner", help="the camera the policy acts with (default: %(default)s)")
    parser.add_argument("--weights", choices=("ema", "online"), default="ema", help="EMA weights (what AVDC "
                        "samples with, default) or the online ones")
    parser.add_argument("--text-model", help="CLIP text model id or path (default: openai/clip-vit-base-patch32)")
    parser.add_argument("--overwrite", action="store_true", help="replace an existing --out")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    from lerobot_videoglue.policies.avdc.reference_checkpoint import import_checkpoint

    try:
        out = import_checkpoint(args.checkpoint, args.out, preset=args.preset, num_frames=args.frames,
                                resolution=tuple(args.size) if args.size else None, camera=args.camera,
                                weights=args.weights, text_model=args.text_model, overwrite=args.overwrite)
    except (FileExistsError, FileNotFoundError, ValueError) as err:
        parser.error(str(err))
    config = json.loads((out / "config.json").read_text())
    (image,) = config["input_features"].values()
    log.info("wrote %s; evaluate with: lerobot-eval --policy.path=%s --env.type=metaworld_rgbd --env.image_size=%d "
             "--env.camera=%s (the CLIP text model is loaded on first use)", out, out, image["shape"][-1],
             config["camera"])


if __name__ == "__main__":
    main()
