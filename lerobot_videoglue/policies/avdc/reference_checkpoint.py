"""AVDC's released video models (flow-diffusion/AVDC, `model-<N>.pt`) as `avdc` LeRobot checkpoints.

Accepted files: what AVDC's `Trainer.save` writes (a dict with `model`, `ema`, `opt`, `step`, `version`; the EMA
weights, which AVDC samples with, are used unless `weights='online'`), or a bare state dict of the U-Net under any
of the prefixes `ema_model.model.unet.`, `online_model.model.unet.`, `model.unet.`, `unet.` or none. The U-Net is
guided-diffusion's `UNetModel(dims=3, task_tokens=True, num_head_channels=32)`; its architecture is read from the
weights' shapes, and the three released ones are recognised (`PRESETS`): Meta-World (`model-24.pt`, also the
random-crop "DA" one), iTHOR (`model-30.pt` / `model-16.pt`) and Bridge (`model-42.pt`). Other sizes import with
`num_frames` and `resolution` given.

The reference's conventions become config choices of the imported policy: per-frame GroupNorm in attention, the
legacy QKV order, imagen-pytorch's Perceiver (its norms, temperature 8, no mask), the unconditional branch as zeroed
CLIP tokens run through the Perceiver, the current frame in [0, 1], CLIP text (`openai/clip-vit-base-patch32`,
loaded from the Hub or a local copy when the policy first encodes an instruction).
"""

from __future__ import annotations

import pickle
import re
from dataclasses import dataclass
from pathlib import Path

import torch
from lerobot.configs import FeatureType, PolicyFeature
from lerobot.utils.constants import ACTION
from torch import Tensor

from lerobot_videoglue.envs.metaworld_tasks import task_descriptions
from lerobot_videoglue.keys import camera_keys
from lerobot_videoglue.models.text import CLIP_DIM
from lerobot_videoglue.models.video_unet import VideoUNet, VideoUNetConfig
from lerobot_videoglue.policies.avdc.configuration_avdc import AVDCConfig
from lerobot_videoglue.policies.avdc.modeling_avdc import AVDCPolicy
from lerobot_videoglue.policies.avdc.processor_avdc import make_avdc_pre_post_processors
from lerobot_videoglue.policies.staged_folder import staged_folder

UNET_PREFIXES = ("ema_model.model.unet.", "online_model.model.unet.", "model.unet.", "unet.", "")
REFERENCE_HEAD_CHANNELS = 32  # num_head_channels of every AVDC UNetModel (not visible in the weights)
REFERENCE_NORM_GROUPS = 32  # guided-diffusion's GroupNorm32
RGB = 3


def metaworld_prompts() -> dict[str, str]:
    """LeRobot's Meta-World instruction -> AVDC's prompt, the task name in words ('door-open-v3' -> 'door open')."""
    return {text: name.removesuffix("-v3").replace("-", " ") for name, text in task_descriptions().items()}


@dataclass(frozen=True)
class ReferencePreset:
    """A released AVDC model: its U-Net's shape, clip length, frame size, crop and prompts.

    Attributes:
        architecture: (base_channels, channel_mult, num_res_blocks, attention_resolutions, in_channels).
        num_frames: frames of a clip, the current one included.
        resolution: (H, W) of the model's frames.
        center_crop: the crop AVDC took before resizing (Meta-World: the centre 128 x 128 of a 320 x 240 render,
            which is the centre of a 240 x 240 render of the same camera), or None.
        render_size: the square env image size whose centre crop the model expects (`--env.image_size`).
        metaworld: instructions map to Meta-World task names, the model's prompts.
    """

    architecture: tuple[int, tuple[int, ...], int, tuple[int, ...], int]
    num_frames: int
    resolution: tuple[int, int]
    center_crop: tuple[int, int] | None
    render_size: int
    metaworld: bool


PRESETS: dict[str, ReferencePreset] = {
    "metaworld": ReferencePreset((128, (1, 2, 3, 4, 5), 2, (8, 16), 3), 8, (128, 128), (128, 128), 240, True),
    "metaworld_flow": ReferencePreset((128, (1, 2, 3, 4, 5), 2, (8, 16), 2), 8, (128, 128), (128, 128), 240, True),
    # iTHOR and Bridge list attention_resolutions (4, 8); a 3-level U-Net only reaches factor 4.
    "ithor": ReferencePreset((128, (1, 2, 4), 3, (4,), 3), 8, (64, 64), None, 64, False),
    "bridge": ReferencePreset((160, (1, 2, 4), 3, (4,), 3), 7, (48, 64), None, 64, False),
}


def load_reference_weights(path: str | Path, weights: str = "ema") -> dict[str, Tensor]:
    """The U-Net's state dict (guided-diffusion names, no prefix) from an AVDC checkpoint file.

    Raises:
        FileNotFoundError: no such file.
        ValueError: the file holds no AVDC U-Net, or `weights` is neither 'ema' nor 'online'.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"AVDC checkpoint not found: {path}")
    if weights not in ("ema", "online"):
        raise ValueError(f"weights must be 'ema' or 'online', got {weights!r}")
    try:
        loaded = torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as exc:
        if "Unsupported global" in str(exc):  # torch's weights-only unpickler met a class or function
            raise ValueError(f"{path}: not an AVDC checkpoint: it pickles objects other than tensors and plain "
                             "containers, which only an unrestricted (code-running) load could read") from exc
        raise ValueError(f"{path}: not a readable PyTorch checkpoint (not a torch.save file)") from exc
    except (RuntimeError, EOFError) as exc:
        reason = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise ValueError(f"{path}: not a readable PyTorch checkpoint (truncated, or another format: {reason})") from exc
    data = loaded if isinstance(loaded, dict) else {}
    if "ema" in data and "model" in data:  # AVDC's Trainer.save
        data = data["ema"] if weights == "ema" else data["model"]
    for prefix in UNET_PREFIXES:
        state = {k.removeprefix(prefix): v for k, v in data.items() if k.startswith(prefix) and isinstance(v, Tensor)}
        if "input_blocks.0.0.spatial_conv.weight" in state:
            return state
    raise ValueError(
        f"{path} holds no AVDC U-Net: no `input_blocks.0.0.spatial_conv.weight` under any of the prefixes "
        f"{[p for p in UNET_PREFIXES if p]} (or none); it holds a {type(loaded).__name__} with keys {sorted(data)[:5]}"
    )


def infer_unet_config(state: dict[str, Tensor], num_frames: int) -> VideoUNetConfig:
    """The `VideoUNetConfig` (with the reference's conventions) of an AVDC U-Net, read from its weight shapes."""
    first = state["input_blocks.0.0.spatial_conv.weight"]
    base, in_channels = first.shape[0], first.shape[1] - RGB
    levels: list[list[int]] = [[]]  # output channels of each residual block, per level
    attention: list[int] = []
    index, factor = 1, 1
    while True:
        block = f"input_blocks.{index}"
        if f"{block}.0.op.spatial_conv.weight" in state:  # Downsample: the next level starts
            levels.append([])
            factor *= 2
        elif f"{block}.0.in_layers.0.weight" in state:
            levels[-1].append(state[f"{block}.0.in_layers.2.spatial_conv.weight"].shape[0])
            if f"{block}.1.qkv.weight" in state and factor not in attention:
                attention.append(factor)
        else:
            break
        index += 1
    if len({len(level) for level in levels}) != 1 or any(len(set(level)) != 1 for level in levels):
        raise ValueError(f"unexpected AVDC U-Net: residual blocks per level {levels}")
    pool = "task_attnpool.0."
    dim = state[f"{pool}pos_emb.weight"].shape[1]
    dim_head = state[f"{pool}layers.0.0.q_scale"].shape[0]
    depth = len({k.split(".")[3] for k in state if k.startswith(f"{pool}layers.")})
    return VideoUNetConfig(
        in_channels=in_channels, cond_channels=RGB, num_frames=num_frames - 1, base_channels=base,
        channel_mult=tuple(level[0] // base for level in levels), num_res_blocks=len(levels[0]),
        attention_resolutions=tuple(attention),
        head_channels=REFERENCE_HEAD_CHANNELS, norm_groups=REFERENCE_NORM_GROUPS, dropout=0.0, text_pooling="perceiver",
        cond_dim=dim, perceiver_dim=dim, perceiver_depth=depth,
        perceiver_latents=state[f"{pool}latents"].shape[0],
        perceiver_mean_latents=state[f"{pool}to_latents_from_mean_pooled_seq.1.weight"].shape[0] // dim,
        perceiver_heads=state[f"{pool}layers.0.0.to_q.weight"].shape[0] // dim_head, perceiver_dim_head=dim_head,
        perceiver_max_seq_len=state[f"{pool}pos_emb.weight"].shape[0],
        attention_norm="frame", qkv_order="legacy", perceiver_layout="imagen", perceiver_scale=8.0,
        perceiver_mask=False, uncond_embedding="zero_text",
    )


def match_preset(config: VideoUNetConfig) -> str | None:
    """The name of the released model with this architecture, or None."""
    arch = (config.base_channels, config.channel_mult, config.num_res_blocks, config.attention_resolutions,
            config.in_channels)
    return next((name for name, preset in PRESETS.items() if preset.architecture == arch), None)


# Reference name -> ours: (pattern, replacement), applied in order.
_RENAMES: tuple[tuple[str, str], ...] = (
    (r"^task_attnpool\.0\.", "cond_embed.perceiver."),
    (r"^task_attnpool\.1\.", "cond_embed.proj."),
    (r"\.to_latents_from_mean_pooled_seq\.", ".mean_to_latents."),
    (r"(\.layers\.\d+\.0)\.norm\.", r"\1.norm_tokens."),
    (r"\.g$", ".weight"),
    (r"\.spatial_conv\.", ".spatial."),
    (r"\.temporal_conv\.", ".temporal."),
    (r"\.skip_connection\.", ".skip."),
    (r"\.op\.", ".conv."),
    (r"\.proj_out\.", ".proj."),
)


def convert_state_dict(state: dict[str, Tensor], config: VideoUNetConfig) -> dict[str, Tensor]:
    """AVDC U-Net weights -> a `VideoUNet` state dict for `config`. Conv2d / Conv1d kernels become the factorized
    Conv3d kernels, the attention's 1x1 Conv1d projections become Linear weights.

    Raises:
        ValueError: naming the keys the two models do not share, or the first shape that differs.
    """
    out: dict[str, Tensor] = {}
    for key, value in state.items():
        name = key
        for pattern, replacement in _RENAMES:
            name = re.sub(pattern, replacement, name)
        if name.endswith(".spatial.weight"):
            value = value[:, :, None]
        elif name.endswith(".temporal.weight"):
            value = value[..., None, None]
        elif re.search(r"\.(qkv|proj)\.weight$", name) and value.ndim == 3:
            value = value[..., 0]
        out[name] = value
    with torch.device("meta"):
        expected = VideoUNet(config).state_dict()
    missing, unexpected = sorted(set(expected) - set(out)), sorted(set(out) - set(expected))
    if missing or unexpected:
        raise ValueError(f"AVDC U-Net weights do not fit: missing {missing[:8]}, unexpected {unexpected[:8]}")
    for name, tensor in expected.items():
        if tuple(out[name].shape) != tuple(tensor.shape):
            raise ValueError(f"{name}: AVDC weights have shape {tuple(out[name].shape)}, ours {tuple(tensor.shape)}")
    return out


def import_checkpoint(
    checkpoint: str | Path,
    out_dir: str | Path,
    *,
    preset: str | None = None,
    num_frames: int | None = None,
    resolution: tuple[int, int] | None = None,
    camera: str = "corner",
    weights: str = "ema",
    text_model: str | None = None,
    overwrite: bool = False,
) -> Path:
    """Write an `avdc` checkpoint (config, weights, processors) to `out_dir` from an AVDC `model-<N>.pt`.

    Args:
        preset: 'metaworld', 'metaworld_flow', 'ithor' or 'bridge'; None recognises it from the weights.
        num_frames, resolution: for an architecture that is no preset (or to override one).
        camera: the camera the policy acts with (AVDC evaluated corner, corner2 and corner3).
        weights: 'ema' (what AVDC samples with) or 'online'.
        text_model: the CLIP model id or local path (default openai/clip-vit-base-patch32).
    Returns:
        `out_dir`, a folder `lerobot-eval --policy.path` loads.
    Raises:
        FileExistsError: `out_dir` exists and not `overwrite`.
        ValueError: an unknown architecture without `num_frames`/`resolution`, or weights that do not fit.
    """
    out_dir = Path(out_dir)
    if out_dir.exists() and not overwrite:
        raise FileExistsError(f"{out_dir} exists; choose another --out or pass --overwrite")
    state = load_reference_weights(checkpoint, weights)
    probe = infer_unet_config(state, num_frames or 8)
    name = preset or match_preset(probe)
    if name is not None and name not in PRESETS:
        raise ValueError(f"unknown preset {name!r}; valid: {', '.join(PRESETS)}")
    chosen = PRESETS.get(name) if name else None
    if chosen is None and (num_frames is None or resolution is None):
        raise ValueError(
            f"{checkpoint}: the U-Net (base {probe.base_channels}, mult {probe.channel_mult}, "
            f"{probe.num_res_blocks} blocks, attention {probe.attention_resolutions}) is none of the released AVDC "
            f"models {list(PRESETS)}; give num_frames and resolution"
        )
    frames = num_frames or chosen.num_frames
    size = tuple(resolution or chosen.resolution)
    unet = infer_unet_config(state, frames)
    if text_model is None and unet.cond_dim != CLIP_DIM:
        raise ValueError(
            f"{checkpoint}: the U-Net takes {unet.cond_dim}-d text tokens, CLIP-B/32 gives {CLIP_DIM}; "
            "name the text model it was trained with (text_model / --text-model)"
        )
    render = chosen.render_size if chosen else max(size)
    config = AVDCConfig(
        device="cpu", camera=camera, image_size=size, center_crop=chosen.center_crop if chosen else None,
        num_frames=frames, variant="flow" if unet.in_channels == 2 else "video", unet=unet, text_encoder="clip",
        text_model=text_model, cond_range="unit", sampling_steps=100,
        prompt_map=metaworld_prompts() if chosen is not None and chosen.metaworld else {},
        input_features={camera_keys(camera).image: PolicyFeature(FeatureType.VISUAL, (RGB, render, render))},
        output_features={ACTION: PolicyFeature(FeatureType.ACTION, (4,))},
    )
    policy = AVDCPolicy(config)
    converted = convert_state_dict(state, config.unet)
    policy.model.generator.unet.load_state_dict(converted, strict=True)
    policy.model.ema.model.load_state_dict(converted, strict=True)
    with staged_folder(out_dir) as tmp:
        policy.save_pretrained(tmp)
        for pipeline in make_avdc_pre_post_processors(config):
            pipeline.save_pretrained(tmp)
    return out_dir
