"""videoglue-convert-episodes: Bridge V2, CALVIN, AVDC and generic layouts -> LeRobotDataset v3, exactly."""

import json
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from convert_fakes import avdc_tree, bridge_trajectory, calvin_split, frame_ids, generic_episode
from convert_readback import read_back

from dataset_tools import convert_episodes as cli
from dataset_tools.convert_episodes import convert_episodes
from dataset_tools.errors import ConversionError
from dataset_tools.layouts import LayoutOptions

IMG = "observation.images."
OLD, NEW = "2021-06-01_10-00-00", "2022-01-05_12-00-00"  # before / after the 2021-07-23 camera latency fix


# -- Bridge V2 ---------------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def bridge(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("bridge") / "raw_data"
    bridge_trajectory(root, OLD, 0, 0, 6, cameras=2, seed=0)                       # latency shift
    bridge_trajectory(root, NEW, 0, 0, 5, cameras=3, instruction=None, seed=1)     # action-only (D_a)
    bridge_trajectory(root, NEW, 0, 1, 7, cameras=2, instruction="wipe the table", seed=2)
    return root


def test_bridge_pairs_frames_with_actions_and_shifts_data_recorded_before_the_latency_fix(bridge, tmp_path):
    summary = convert_episodes("bridge", bridge, tmp_path / "out", "local/test")
    ds, episodes = read_back(tmp_path / "out")
    assert [e.source.split("/")[2] for e in episodes] == [OLD, NEW, NEW]
    assert [e.task for e in episodes] == ["put the spoon in the pot", "", "wipe the table"]
    assert [e.length for e in episodes] == [6 - 2, 5 - 1, 7 - 1]  # one action per transition; shift drops one
    assert ds.meta.fps == 5 and ds.meta.robot_type == "widowx"
    assert {k for k in ds.meta.features if k.startswith(IMG)} == {IMG + "images0", IMG + "images1"}  # common ones
    shifted, unlabelled, labelled = episodes
    assert frame_ids(shifted.arrays[IMG + "images0"], 6, seed=0) == [1, 2, 3, 4]  # image t + 1 ...
    assert shifted.arrays["action"][:, 0].tolist() == [0, 1, 2, 3]                 # ... with action t
    assert shifted.arrays["observation.state"][:, 0].tolist() == [7, 14, 21, 28]   # full_state row t + 1
    assert frame_ids(labelled.arrays[IMG + "images1"], 7, seed=3) == list(range(6))
    assert labelled.arrays["action"][:, 0].tolist() == [200 + t for t in range(6)]
    assert unlabelled.arrays["observation.state"].shape == (4, 7)
    assert (summary.episodes, summary.frames) == (3, 14)


def test_bridge_options_drop_unlabelled_data_or_actions(bridge, tmp_path):
    summary = convert_episodes("bridge", bridge, tmp_path / "labelled", "local/test",
                               options=LayoutOptions(unlabelled="drop", actions=False, cameras=("images0",)))
    ds, episodes = read_back(tmp_path / "labelled")
    assert [(e.task, e.length) for e in episodes] == [("put the spoon in the pot", 6), ("wipe the table", 7)]
    assert "action" not in ds.meta.features and len(summary.filtered) == 1


def test_a_mismatched_action_count_names_the_file_and_can_be_skipped(bridge, tmp_path):
    bad = bridge_trajectory(tmp_path / "raw", NEW, 1, 0, 6, cameras=2, actions=3)
    bridge_trajectory(tmp_path / "raw", NEW, 1, 1, 4, cameras=2)
    with pytest.raises(ConversionError, match=r"policy_out.pkl: 3 actions for 6 images \(expected 5\)"):
        convert_episodes("bridge", tmp_path / "raw", tmp_path / "out", "local/test")
    assert not (tmp_path / "out").exists()
    summary = convert_episodes("bridge", tmp_path / "raw", tmp_path / "out", "local/test", on_error="skip")
    report = json.loads((tmp_path / "out" / "meta" / "videoglue_skipped.json").read_text())
    assert report["skipped"][0]["path"] == str(bad / "policy_out.pkl") and summary.episodes == 1


# -- CALVIN ------------------------------------------------------------------------------------------------------
ANNOTATIONS = [(1002, 1006, "open the drawer"), (1005, 1010, "push the pink block to the left")]


def test_calvin_gives_one_episode_per_annotation_with_cameras_depth_state_and_actions(tmp_path):
    split = calvin_split(tmp_path / "task_D_D" / "training", 20, ANNOTATIONS, sequences=[(1000, 1019)])
    convert_episodes("calvin", split, tmp_path / "out", "local/test")
    ds, episodes = read_back(tmp_path / "out")
    assert [(e.task, e.length) for e in episodes] == [("open the drawer", 5), ("push the pink block to the left", 6)]
    assert ds.meta.fps == 30 and set(ds.meta.depth_keys) == {"observation.depth.static", "observation.depth.gripper"}
    assert ds.meta.features[IMG + "gripper"]["shape"] == (16, 32, 3)  # every camera keeps its own size
    second = episodes[1]
    assert second.arrays["observation.state"][:, 0].tolist() == list(range(1005, 1011))
    assert np.allclose(second.arrays["action"][:, 0], np.arange(5, 11) / 100)  # rel_actions
    assert frame_ids(second.arrays[IMG + "static"], 20) == list(range(5, 11))
    depth = second.arrays["observation.depth.static"].mean(axis=(1, 2, 3))
    assert np.allclose(depth, 0.5 + 0.05 * np.arange(5, 11), rtol=0.01)  # metres, 12-bit log quantised


def test_calvin_keeps_unannotated_play_as_empty_task_episodes_and_reports_missing_frames(tmp_path):
    split = calvin_split(tmp_path / "training", 20, ANNOTATIONS, sequences=[(1000, 1019)])
    options = LayoutOptions(unlabelled="keep", play_len=4, depth=False, cameras=("static",))
    summary = convert_episodes("calvin", split, tmp_path / "out", "local/test", options=options)
    _, episodes = read_back(tmp_path / "out")
    assert [(e.source, e.task, e.length) for e in episodes] == [
        ("0001000-0001001/play", "", 2), ("0001002-0001006/ann0", "open the drawer", 5),
        ("0001005-0001010/ann1", "push the pink block to the left", 6), ("0001011-0001014/play", "", 4),
        ("0001015-0001018/play", "", 4)]
    assert [s.source_id for s in summary.filtered] == ["0001019-0001019/play"]  # one frame: LeRobot cannot
    (split / "episode_0001004.npz").unlink()
    with pytest.raises(ConversionError, match="episode_0001004.npz: frame file missing"):
        convert_episodes("calvin", split, tmp_path / "again", "local/test", options=options)


# -- AVDC --------------------------------------------------------------------------------------------------------
def test_avdc_sorts_frames_numerically_and_pairs_them_with_action_pkl(tmp_path):
    root = avdc_tree(tmp_path / "metaworld_dataset", {"door-open": [5, 12], "button-press": [4]})
    convert_episodes("avdc", root, tmp_path / "out", "local/test")
    ds, episodes = read_back(tmp_path / "out")
    assert [(e.source, e.task, e.length) for e in episodes] == [
        ("button-press/0", "button press", 3), ("door-open/0", "door open", 4), ("door-open/1", "door open", 11)]
    assert {k for k in ds.meta.features if k.startswith(IMG)} == {IMG + "corner", IMG + "corner2"}
    long = episodes[2]
    assert frame_ids(long.arrays[IMG + "corner2"], 12, seed=1) == list(range(11))  # 10.png after 9.png
    assert long.arrays["action"][:, 0].tolist() == [100 + t for t in range(11)] and ds.meta.fps == 80


def test_avdc_accepts_per_episode_actions_or_none(tmp_path):
    per_episode = avdc_tree(tmp_path / "a", {"door-open": [5, 6]}, cameras=("corner",), actions="episode")
    convert_episodes("avdc", per_episode, tmp_path / "out_a", "local/test")
    _, episodes = read_back(tmp_path / "out_a")
    assert [e.length for e in episodes] == [4, 5] and episodes[1].arrays["action"][0, 0] == 100
    actionless = avdc_tree(tmp_path / "b", {"door-open": [5, 6]}, cameras=("corner",), actions=None)
    convert_episodes("avdc", actionless, tmp_path / "out_b", "local/test")
    ds, episodes = read_back(tmp_path / "out_b")
    assert [e.length for e in episodes] == [5, 6] and "action" not in ds.meta.features


def test_avdc_action_list_with_a_wrong_count_is_an_error(tmp_path):
    root = avdc_tree(tmp_path / "d", {"door-open": [5, 6]}, cameras=("corner",))
    (root / "door-open" / "corner" / "action.pkl").write_bytes(pickle.dumps([np.zeros((4, 4)), np.zeros((3, 4))]))
    with pytest.raises(ConversionError, match=r"door-open/corner/1: 6 frames but 3 actions"):
        convert_episodes("avdc", root, tmp_path / "out", "local/test")


# -- generic npz / HDF5 + mapping --------------------------------------------------------------------------------
MAPPING = {"fps": 15, "task": "language", "features": {IMG + "front": "rgb", "observation.depth.front": "depth",
                                                       "observation.state": "state", "action": "actions"}}


def test_generic_npz_and_hdf5_files_follow_the_mapping(tmp_path):
    generic_episode(tmp_path / "npz" / "ep0.npz", 5, task="open the drawer")
    generic_episode(tmp_path / "npz" / "ep1.npz", 6, task="close it", actions=5, seed=1)  # last frame dropped
    (tmp_path / "map.json").write_text(json.dumps(MAPPING))
    convert_episodes("generic", tmp_path / "npz", tmp_path / "out", "local/test", mapping=tmp_path / "map.json")
    ds, episodes = read_back(tmp_path / "out")
    assert [(e.source, e.task, e.length) for e in episodes] == [("ep0.npz", "open the drawer", 5),
                                                               ("ep1.npz", "close it", 5)]
    assert ds.meta.fps == 15 and episodes[0].arrays["observation.state"][:, 0].tolist() == [0, 3, 6, 9, 12]
    h5_mapping = {**MAPPING, "features": {IMG + "front": "obs/rgb", "observation.state": "obs/state"}}
    (tmp_path / "map.yaml").write_text(json.dumps(h5_mapping))  # YAML is a superset of JSON
    generic_episode(tmp_path / "h5" / "ep0.h5", 4, task="stack the cups")
    convert_episodes("generic", tmp_path / "h5", tmp_path / "out_h5", "local/test", mapping=tmp_path / "map.yaml")
    _, episodes = read_back(tmp_path / "out_h5")
    assert [(e.task, e.length) for e in episodes] == [("stack the cups", 4)]


def test_nan_values_are_an_error_naming_the_file_and_frames(tmp_path):
    path = generic_episode(tmp_path / "npz" / "ep0.npz", 5)
    with np.load(path) as npz:
        arrays = dict(npz)
    arrays["state"][2, 1] = np.nan
    np.savez(path, **arrays)
    (tmp_path / "map.json").write_text(json.dumps(MAPPING))
    with pytest.raises(ConversionError, match=r"ep0.npz: NaN or infinite values in observation.state at frames \[2\]"):
        convert_episodes("generic", tmp_path / "npz", tmp_path / "out", "local/test", mapping=tmp_path / "map.json")


def test_unknown_layouts_and_empty_inputs_are_errors_before_anything_is_written(tmp_path, caplog):
    with pytest.raises(ConversionError, match="unknown layout 'rlds'"):
        convert_episodes("rlds", tmp_path, tmp_path / "out", "local/test")
    assert cli.main(["--layout", "bridge", "--input", str(tmp_path), "--root", str(tmp_path / "out")]) == 1
    assert "no Bridge trajectories" in caplog.text and not (tmp_path / "out").exists()


def test_the_console_script_converts_and_prints_the_summary(bridge, tmp_path, capsys):
    assert cli.main(["--layout", "bridge", "--input", str(bridge), "--root", str(tmp_path / "out"), "--workers", "0",
                     "--cameras", "images0", "--unlabelled", "drop"]) == 0
    line = capsys.readouterr().out.strip().splitlines()[-1]
    assert line.startswith("videoglue-convert-episodes: 2 episodes, 10 frames, 0 skipped, 1 filtered")


def test_reader_processes_never_import_lerobot():
    code = ("import sys, dataset_tools.convert_videos, dataset_tools.convert_episodes; "
            "print([m for m in sys.modules if m.split('.')[0] == 'lerobot'])")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
