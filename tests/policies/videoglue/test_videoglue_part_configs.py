"""VideoGlue's nested part configs: each type holds its parts' configs, a part loaded from `<part>.path` brings its
config into the composite when the policy is built (not when the config is), bad paths and old flat spellings are
refused with the path or the new spelling named."""

import json
import subprocess
import sys
from pathlib import Path

import pytest
from videoglue_fixtures import REPO, tiny_config

import lerobot_policy_videoglue  # noqa: F401
from lerobot_videoglue.plugin import RENAMED_FIELDS_BY_TYPE as BY_TYPE
from lerobot_videoglue.policies.renamed_fields import renamed_flags_message
from lerobot_videoglue.policies.videoglue.configuration_videoglue import (
    RENAMED_FIELDS,
    ClassifierConfig,
    LowLevelConfig,
    SubgoalConfig,
    VideoGlueClassifierConfig,
    VideoGlueConfig,
    VideoGlueLowLevelConfig,
    VideoGlueSubgoalConfig,
)
from lerobot_videoglue.policies.videoglue.modeling_videoglue import VideoGlueClassifierPolicy, VideoGluePolicy

PARTS_ALL = ("subgoal", "lowlevel", "classifier")


def test_each_type_holds_exactly_its_parts_configs():
    composite = VideoGlueConfig(device="cpu")
    assert (type(composite.subgoal), type(composite.lowlevel), type(composite.classifier)) == (
        SubgoalConfig, LowLevelConfig, ClassifierConfig)
    assert composite.subgoal.lr == 1e-4 and composite.lowlevel.lr == 3e-4 and composite.classifier.lr == 3e-4
    assert composite.trained_parts == ("subgoal", "lowlevel", "classifier")
    for cls, part in ((VideoGlueSubgoalConfig, "subgoal"), (VideoGlueLowLevelConfig, "lowlevel"),
                      (VideoGlueClassifierConfig, "classifier")):
        config = cls(device="cpu")
        assert config.held_parts == (part,) and config.trained_parts == (part,)
        assert {"subgoal", "lowlevel", "classifier"} & {f for f in vars(config)} == {part}


def test_a_part_type_refuses_a_path_and_a_loaded_part_is_not_trained_or_decoded(tmp_path: Path):
    with pytest.raises(ValueError, match=r"subgoal.path plugs a trained subgoal into --policy.type=videoglue"):
        VideoGlueSubgoalConfig(device="cpu", subgoal=SubgoalConfig(path="elsewhere"))
    config = VideoGlueConfig(device="cpu", goal_offset_stride=4, subgoal=SubgoalConfig(path=str(tmp_path)))
    assert config.trained_parts == ("lowlevel", "classifier")  # known before anything is read from the path
    assert config.observation_delta_indices == [0, 4, 8, 12, 16, 20, 24]  # no offset of the subgoal's 20
    assert VideoGlueConfig(device="cpu", freeze_loaded_parts=False,
                           subgoal=SubgoalConfig(path=str(tmp_path))).trained_parts == PARTS_ALL


def test_a_bad_part_path_names_the_path_and_what_it_holds(tmp_path: Path):
    missing = tiny_config(VideoGlueConfig, subgoal={"path": str(tmp_path / "nowhere")})
    with pytest.raises(ValueError, match=r"subgoal.path=.*nowhere.: no such folder"):
        VideoGluePolicy(missing)
    classifier = VideoGlueClassifierPolicy(tiny_config(VideoGlueClassifierConfig))
    classifier.save_pretrained(tmp_path / "classifier")
    wrong = tiny_config(VideoGlueConfig, subgoal={"path": str(tmp_path / "classifier")})
    with pytest.raises(ValueError, match="holds a 'videoglue_classifier' checkpoint; expected 'videoglue_subgoal'"):
        VideoGluePolicy(wrong)
    other_mode = tiny_config(VideoGlueConfig, mode="unipi", classifier={"path": str(tmp_path / "classifier")})
    with pytest.raises(ValueError, match="trained with mode='susie' but this policy uses mode='unipi'"):
        VideoGluePolicy(other_mode)
    plugged = VideoGluePolicy(tiny_config(VideoGlueConfig, classifier={"path": str(tmp_path / "classifier")}))
    assert plugged.config.classifier.path is None and plugged.config.part_sources == {
        "classifier": str(tmp_path / "classifier")}
    assert plugged.config.trained_parts == ("subgoal", "lowlevel")


def test_every_old_flat_spelling_maps_to_a_nested_field():
    assert RENAMED_FIELDS["subgoal_lr"] == "subgoal.lr" and RENAMED_FIELDS["desync_policy_aug"] == "lowlevel.desync_aug"
    assert RENAMED_FIELDS["desync_classifier_aug"] == "classifier.desync_aug"
    assert RENAMED_FIELDS["video_frames"] == "subgoal.video_frames" and len(RENAMED_FIELDS) == 36
    assert RENAMED_FIELDS["camera_key"] == "camera"  # AVDC's word
    for new in RENAMED_FIELDS.values():
        *part, name = new.split(".")
        assert hasattr(VideoGlueConfig(device="cpu").part(part[0]) if part else VideoGlueConfig(device="cpu"), name)


def test_old_spellings_on_the_command_line_or_in_a_config_file_name_the_new_one(tmp_path: Path):
    message = renamed_flags_message(["--policy.type=videoglue", "--policy.subgoal_lr=1e-4", "--steps=2"], BY_TYPE)
    assert message == "renamed config fields: --policy.subgoal_lr -> --policy.subgoal.lr"
    assert renamed_flags_message(["--policy.type=avdc", "--policy.action_dim=6"], BY_TYPE) is None  # AVDC's own
    assert renamed_flags_message(["--policy.type=videoglue", "--policy.subgoal.lr=1e-4"], BY_TYPE) is None
    assert renamed_flags_message(["--policy.type=avdc", "--policy.resolution=[32,32]"], BY_TYPE) == (
        "renamed config fields: --policy.resolution -> --policy.image_size")
    checkpoint = tmp_path / "ckpt"
    checkpoint.mkdir()
    (checkpoint / "config.json").write_text(json.dumps({"type": "avdc", "save_plans": None, "camera": "corner"}))
    assert renamed_flags_message([f"--policy.path={checkpoint}"], BY_TYPE) == (
        f"renamed config fields: --policy.save_plans -> --policy.save_decisions (in {checkpoint / 'config.json'}: "
        "edit its keys)")
    old = tmp_path / "old.json"
    old.write_text(json.dumps({"policy": {"type": "videoglue_lowlevel", "desync_policy_aug": False}}))
    assert "--policy.desync_policy_aug -> --policy.lowlevel.desync_aug" in renamed_flags_message(
        [f"--config_path={old}"], BY_TYPE)
    tiny = REPO / "configs" / "policy" / "avdc_tiny.json"  # no old key in it: the flag alone is named
    assert renamed_flags_message([f"--config_path={tiny}", "--policy.resolution=[8,8]"], BY_TYPE) == (
        "renamed config fields: --policy.resolution -> --policy.image_size")
    for config in (REPO / "configs" / "policy").glob("*.json"):
        assert renamed_flags_message([f"--config_path={config}"], BY_TYPE) is None, config


def test_lerobot_train_stops_on_an_old_spelling_with_the_new_one():
    result = subprocess.run([sys.executable, "-m", "lerobot.scripts.lerobot_train", "--policy.type=videoglue",
                             "--policy.classifier_lr=1e-4", "--dataset.repo_id=local/none"],
                            capture_output=True, text=True, timeout=300, check=False)
    assert result.returncode != 0
    assert "--policy.classifier_lr -> --policy.classifier.lr" in result.stderr


def test_assemble_and_the_composite_say_what_a_bad_path_is(tmp_path: Path, capsys):
    from lerobot_videoglue.policies.checkpoint_path import checkpoint_path_problem
    from lerobot_videoglue.policies.videoglue.assemble import main as assemble_main

    (tmp_path / "empty").mkdir()
    (tmp_path / "file.txt").write_text("x")
    assert checkpoint_path_problem(str(tmp_path / "missing")).startswith("no such folder")
    assert checkpoint_path_problem(str(tmp_path / "empty")).startswith("a folder without config.json")
    assert checkpoint_path_problem(str(tmp_path / "file.txt")) == "a file, not a checkpoint folder"
    assert checkpoint_path_problem("someone/videoglue-subgoal") is None  # a Hub repo id: LeRobot downloads it
    parts = [f"--{p}.path={tmp_path / 'missing'}" for p in PARTS_ALL]
    with pytest.raises(SystemExit):
        assemble_main(["--output_dir", str(tmp_path / "out"), *parts])
    err = capsys.readouterr().err
    assert f"--subgoal.path='{tmp_path / 'missing'}': no such folder" in err and "Traceback" not in err
    with pytest.raises(ValueError, match=r"lowlevel.path='.*empty': a folder without config.json"):
        VideoGluePolicy(tiny_config(VideoGlueConfig, lowlevel={"path": str(tmp_path / "empty")}))


def test_the_low_levels_heads_have_the_same_encoder_and_mlp_in_the_paper_and_the_tiny_configs():
    """`lowlevel.action_head` swaps the head, not its size: the regression head's encoder and MLP-ResNet equal the
    diffusion head's, by default and in the tiny config (lowlevel_fit.py compares the two at equal size)."""
    default = LowLevelConfig()
    tiny = tiny_config(VideoGlueLowLevelConfig).lowlevel
    for config in (default, tiny):
        diffusion, regression = config.diffusion_head, config.regression_head
        assert regression.encoder == diffusion.encoder
        assert (regression.hidden_dim, regression.num_blocks, regression.dropout, regression.chunk_size) == (
            diffusion.hidden_dim, diffusion.num_blocks, diffusion.dropout, diffusion.chunk_size)
    assert tiny.regression_head.encoder.base_width == 16
