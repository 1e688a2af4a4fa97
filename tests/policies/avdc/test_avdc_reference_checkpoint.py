"""`videoglue-import-avdc`: AVDC's checkpoints (the reference's key names and file layout) become `avdc` LeRobot
checkpoints whose U-Net computes what the reference's does, checked against an independent functional rendering."""

import os
from pathlib import Path

import pytest
import torch
from avdc_reference_unet import Arch, reference_forward, reference_state_dict

from lerobot_videoglue.models.video_unet import VideoUNet, count_parameters
from lerobot_videoglue.policies.avdc.import_checkpoint import main
from lerobot_videoglue.policies.avdc.modeling_avdc import AVDCPolicy
from lerobot_videoglue.policies.avdc.reference_checkpoint import (
    convert_state_dict,
    import_checkpoint,
    infer_unet_config,
    load_reference_weights,
    match_preset,
)

ARCH = Arch()
FRAMES, SIZE = 4, 8  # a clip of the current frame and 3 future ones, 8x8 pixels


def write_trainer_checkpoint(path: Path) -> tuple[dict, dict]:
    """What AVDC's Trainer.save writes: {'step', 'model', 'opt', 'ema', 'scaler', 'version'}, the EMA (ema_pytorch)
    holding both the online and the averaged GoalGaussianDiffusion(UnetMW)."""
    ema, online = reference_state_dict(ARCH, seed=0), reference_state_dict(ARCH, seed=1)
    buffers = {"betas": torch.rand(100), "alphas_cumprod": torch.rand(100)}
    model = {**{f"model.unet.{k}": v for k, v in online.items()}, **buffers}
    averaged = {"initted": torch.tensor([True]), "step": torch.tensor([6000]),
                **{f"online_model.{k}": v for k, v in model.items()},
                **{f"ema_model.model.unet.{k}": v for k, v in ema.items()},
                **{f"ema_model.{k}": v for k, v in buffers.items()}}
    torch.save({"step": 60000, "model": model, "opt": {"state": {}, "param_groups": []}, "ema": averaged,
                "scaler": None, "version": "1.0.0"}, path)
    return ema, online


def inputs() -> dict[str, torch.Tensor]:
    g = torch.Generator().manual_seed(2)
    return {"x": torch.randn(2, 3, FRAMES - 1, SIZE, SIZE, generator=g), "t": torch.tensor([3, 70]),
            "cond_frame": torch.rand(2, 3, SIZE, SIZE, generator=g), "tokens": torch.randn(2, 5, 64, generator=g)}


def test_imported_unet_computes_the_reference_forward_and_its_unconditional_branch(tmp_path):
    ema, online = write_trainer_checkpoint(tmp_path / "model-24.pt")
    out = import_checkpoint(tmp_path / "model-24.pt", tmp_path / "avdc", num_frames=FRAMES, resolution=(SIZE, SIZE),
                            text_model="local/clip-64")
    policy = AVDCPolicy.from_pretrained(out)
    c = policy.config.unet
    assert (c.attention_norm, c.qkv_order, c.perceiver_layout, c.perceiver_scale, c.perceiver_mask,
            c.uncond_embedding) == ("frame", "legacy", "imagen", 8.0, False, "zero_text")
    assert policy.config.text_encoder == "clip" and policy.config.cond_range == "unit"
    x = inputs()
    # The reference's Perceiver has no mask: it attends to every token the text encoder returns.
    mask = torch.tensor([[True, True, True, False, False], [True] * 5])
    with torch.no_grad():
        for unet, weights in ((policy.model.ema.model, ema), (policy.model.generator.unet, ema)):
            ours = unet(x["x"], x["t"], x["cond_frame"], text=x["tokens"], text_mask=mask)
            reference = reference_forward(weights, ARCH, x["x"], x["t"], x["cond_frame"], x["tokens"])
            assert (ours - reference).abs().max() < 1e-4 * reference.abs().max()
        # CFG's unconditional pass: the reference multiplies the CLIP tokens by 0 and runs its Perceiver on them.
        dropped = policy.model.ema.model(x["x"], x["t"], x["cond_frame"], text=x["tokens"], text_mask=mask,
                                         drop_cond=torch.ones(2, dtype=torch.bool))
        reference = reference_forward(ema, ARCH, x["x"], x["t"], x["cond_frame"], x["tokens"] * 0)
        assert (dropped - reference).abs().max() < 1e-4 * reference.abs().max()
    online_weights = load_reference_weights(tmp_path / "model-24.pt", "online")
    assert torch.equal(online_weights["out.0.weight"], online["out.0.weight"])


@pytest.mark.parametrize(("name", "arch", "frames", "params"), [
    ("metaworld", Arch(128, (1, 2, 3, 4, 5), 2, (8, 16)), 8, 201e6),
    ("metaworld_flow", Arch(128, (1, 2, 3, 4, 5), 2, (8, 16), in_channels=5, out_channels=2), 8, 201e6),
    ("ithor", Arch(128, (1, 2, 4), 3, (4, 8)), 8, 109e6),
    ("bridge", Arch(160, (1, 2, 4), 3, (4, 8)), 7, 166e6),
])
def test_released_architectures_are_recognised_with_the_papers_parameter_counts(name, arch, frames, params):
    released = Arch(**{**arch.__dict__, "token_dim": 512, "heads": 8, "dim_head": 64, "num_latents": 64,
                       "num_mean_latents": 4, "max_seq_len": 512})
    state = reference_state_dict(released, device="meta")
    config = infer_unet_config(state, frames)
    assert match_preset(config) == name
    assert config.num_frames == frames - 1 and config.cond_dim == 512 and config.perceiver_heads == 8
    with torch.device("meta"):
        assert count_parameters(VideoUNet(config)) == sum(v.numel() for v in state.values())
    assert abs(sum(v.numel() for v in state.values()) - params) < 0.01 * params  # the paper's Table 4


def test_weights_that_do_not_fit_name_the_key(tmp_path):
    state = reference_state_dict(ARCH)
    config = infer_unet_config(state, FRAMES)
    broken = {k: v for k, v in state.items() if k != "middle_block.1.qkv.weight"}
    with pytest.raises(ValueError, match=r"missing \['middle_block.1.qkv.weight'\]"):
        convert_state_dict(broken, config)
    wrong = dict(state, **{"out.2.spatial_conv.weight": torch.zeros(3, 32, 1, 1)})
    with pytest.raises(ValueError, match="out.2.spatial.weight"):
        convert_state_dict(wrong, config)
    torch.save([1, 2], tmp_path / "list.pt")
    with pytest.raises(ValueError, match="holds no AVDC U-Net"):
        load_reference_weights(tmp_path / "list.pt")


def test_console_script_writes_a_checkpoint_and_refuses_an_existing_folder(tmp_path, capsys):
    write_trainer_checkpoint(tmp_path / "model-24.pt")
    args = ["--checkpoint", str(tmp_path / "model-24.pt"), "--out", str(tmp_path / "out"), "--frames", str(FRAMES),
            "--size", str(SIZE), str(SIZE), "--text-model", "local/clip-64"]
    main(args)
    assert (tmp_path / "out" / "model.safetensors").exists()
    assert (tmp_path / "out" / "policy_preprocessor.json").exists()
    with pytest.raises(SystemExit):
        main(args)
    assert "exists" in capsys.readouterr().err
    with pytest.raises(SystemExit):
        main([*args[:2], "--out", str(tmp_path / "unknown"), "--text-model", "local/clip-64"])
    assert "none of the released AVDC models" in capsys.readouterr().err


class _Code:
    def __reduce__(self):
        return (print, ("a pickled object",))


def test_the_importer_names_a_file_that_is_no_checkpoint_in_one_line_and_writes_a_readable_folder(tmp_path, capsys):
    truncated, pickled, text = tmp_path / "truncated.pt", tmp_path / "object.pt", tmp_path / "notes.pt"
    write_trainer_checkpoint(truncated)
    truncated.write_bytes(truncated.read_bytes()[: truncated.stat().st_size // 2])
    torch.save({"model": _Code()}, pickled)
    text.write_text("not a checkpoint\n")
    for path, reason in ((truncated, "not a readable PyTorch checkpoint"), (text, "not a readable PyTorch checkpoint"),
                         (pickled, "not an AVDC checkpoint: it pickles objects other than tensors")):
        with pytest.raises(SystemExit):
            main(["--checkpoint", str(path), "--out", str(tmp_path / "out")])
        err = capsys.readouterr().err
        assert f"error: {path}: {reason}" in err and "Traceback" not in err and "weights_only=False" not in err
    write_trainer_checkpoint(tmp_path / "model-24.pt")
    main(["--checkpoint", str(tmp_path / "model-24.pt"), "--out", str(tmp_path / "out"), "--frames", str(FRAMES),
          "--size", str(SIZE), str(SIZE), "--text-model", "local/clip-64"])
    umask = os.umask(0)
    os.umask(umask)
    assert (tmp_path / "out").stat().st_mode & 0o777 == 0o777 & ~umask  # as mkdir makes it, not mkdtemp's 0700
