"""videoglue-convert-episodes: Bridge raw and numpy, CALVIN, AVDC Meta-World and iTHOR, generic -> LeRobotDataset v3,
exactly, from trees in the released shapes; trees of another shape are refused with what was expected."""

import json
import pickle
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from convert_fakes import (
    avdc_metaworld_tree,
    avdc_thor_tree,
    bridge_numpy_file,
    bridge_trajectory,
    calvin_split,
    frame_ids,
    generic_episode,
)
from convert_readback import read_back

from dataset_tools import convert_episodes as cli
from dataset_tools.convert_episodes import convert_episodes
from dataset_tools.errors import ConversionError
from dataset_tools.layouts import LayoutOptions
from dataset_tools.options import OutputOptions

IMG = "observation.images."
OLD, NEW = "2021-06-01_10-00-00", "2022-01-05_12-00-00"  # before / after the 2021-07-23 camera latency fix


def out(root: Path, **options) -> OutputOptions:
    return OutputOptions(root, "local/test", **options)


# -- Bridge V2 raw -----------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def bridge(tmp_path_factory) -> Path:
    root = tmp_path_factory.mktemp("bridge") / "raw_data"
    bridge_trajectory(root, OLD, 0, 0, 6, cameras=2, seed=0)                       # latency shift
    bridge_trajectory(root, NEW, 0, 0, 5, cameras=3, instruction=None, seed=1)     # action-only (D_a)
    bridge_trajectory(root, NEW, 0, 1, 7, cameras=2, instruction="wipe the table", seed=2)
    return root


def test_bridge_pairs_frames_with_actions_and_shifts_data_recorded_before_the_latency_fix(bridge, tmp_path):
    summary = convert_episodes("bridge", bridge, out(tmp_path / "out"))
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
    assert labelled.arrays["action"][:, 0].tolist() == [200, 201, 202, 203, 204, 0]  # the closing zero action kept
    assert unlabelled.arrays["observation.state"].shape == (4, 7)
    assert (summary.episodes, summary.frames) == (3, 14)


def test_a_flat_folder_of_recorded_trajectories_converts_without_latency_shift(tmp_path):
    root = tmp_path / "my_robot"
    bridge_trajectory(root, None, 0, 0, 5, instruction="open the drawer", size=(24, 32))
    bridge_trajectory(root, None, 0, 10, 4, instruction=None, seed=1, size=(24, 32))
    bridge_trajectory(root, None, 0, 2, 6, instruction="close the drawer", seed=2, size=(24, 32))
    summary = convert_episodes("bridge", root, out(tmp_path / "out"))
    _, episodes = read_back(tmp_path / "out")
    assert [(e.source, e.task, e.length) for e in episodes] == [
        ("traj0", "open the drawer", 4), ("traj2", "close the drawer", 5), ("traj10", "", 3)]
    assert frame_ids(episodes[0].arrays[IMG + "images0"], 5) == [0, 1, 2, 3]  # no shift: image t with action t
    assert episodes[0].arrays["action"][:, 0].tolist() == [0, 1, 2, 0]
    assert "3 trajectories outside <date>/raw/traj_group*/" in summary.line("x")


def test_bridge_options_drop_unlabelled_data_or_actions(bridge, tmp_path):
    summary = convert_episodes("bridge", bridge, out(tmp_path / "labelled"),
                               options=LayoutOptions(unlabelled="drop", actions=False, cameras=("images0",)))
    ds, episodes = read_back(tmp_path / "labelled")
    assert [(e.task, e.length) for e in episodes] == [("put the spoon in the pot", 6), ("wipe the table", 7)]
    assert "action" not in ds.meta.features and len(summary.filtered) == 1


def test_a_mismatched_action_count_names_the_file_and_can_be_skipped(tmp_path):
    bad = bridge_trajectory(tmp_path / "raw", NEW, 1, 0, 6, cameras=2, actions=3)
    bridge_trajectory(tmp_path / "raw", NEW, 1, 1, 4, cameras=2)
    with pytest.raises(ConversionError, match=r"policy_out.pkl: 3 actions for 6 images \(expected 5\)"):
        convert_episodes("bridge", tmp_path / "raw", out(tmp_path / "out"))
    assert not (tmp_path / "out").exists() and not (tmp_path / ".out.partial").exists()
    summary = convert_episodes("bridge", tmp_path / "raw", out(tmp_path / "out", on_error="skip"))
    report = json.loads((tmp_path / "out" / "meta" / "videoglue_skipped.json").read_text())
    assert report["skipped"][0]["path"] == str(bad / "policy_out.pkl") and summary.episodes == 1


# -- BridgeData numpy (AVDC's Bridge data) ------------------------------------------------------------------------
def test_bridge_numpy_gives_one_episode_per_trajectory_without_allow_pickle(tmp_path):
    path = bridge_numpy_file(tmp_path / "bridge" / "toykitchen4" / "put_banana_in_pot" / "val" / "out.npy", [4, 6])
    convert_episodes("bridge-numpy", tmp_path / "bridge", out(tmp_path / "out"))  # plain data: the restricted reader
    ds, episodes = read_back(tmp_path / "out")
    relative = path.relative_to(tmp_path / "bridge").as_posix()
    assert [(e.source, e.task, e.length) for e in episodes] == [
        (f"{relative}/0", "put banana in pot", 4), (f"{relative}/1", "put banana in pot", 6)]
    second = episodes[1]
    assert frame_ids(second.arrays[IMG + "images0"], 7, seed=1) == list(range(6))
    assert second.arrays["observation.state"][:, 0].tolist() == [10 + t for t in range(6)]
    assert second.arrays["action"][:, 0].tolist() == [100 + t for t in range(6)] and ds.meta.fps == 5


# -- CALVIN ------------------------------------------------------------------------------------------------------
ANNOTATIONS = [(1002, 1006, "open the drawer"), (1005, 1010, "push the pink block to the left")]


def test_calvin_gives_one_episode_per_annotation_with_cameras_depth_state_and_actions(tmp_path):
    split = calvin_split(tmp_path / "task_D_D" / "training", 20, ANNOTATIONS, sequences=[(1000, 1019)])
    convert_episodes("calvin", split, out(tmp_path / "out"))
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
    summary = convert_episodes("calvin", split, out(tmp_path / "out"), options=options)
    _, episodes = read_back(tmp_path / "out")
    assert [(e.source, e.task, e.length) for e in episodes] == [
        ("0001000-0001001/play", "", 2), ("0001002-0001006/ann0", "open the drawer", 5),
        ("0001005-0001010/ann1", "push the pink block to the left", 6), ("0001011-0001014/play", "", 4),
        ("0001015-0001018/play", "", 4)]
    assert [s.source_id for s in summary.filtered] == ["0001019-0001019/play"]  # one frame: LeRobot cannot
    (split / "episode_0001004.npz").unlink()
    with pytest.raises(ConversionError, match="episode_0001004.npz: frame file missing"):
        convert_episodes("calvin", split, out(tmp_path / "again"), options=options)


# -- AVDC Meta-World and iTHOR -----------------------------------------------------------------------------------
def test_avdc_reads_the_released_per_episode_action_list_of_every_episode_folder(tmp_path):
    root = avdc_metaworld_tree(tmp_path / "metaworld_dataset", {
        "door-open": {"corner": [5, 12, 7], "corner2": [5, 12, 7]}, "button-press": {"corner": [4], "corner2": [4]}})
    summary = convert_episodes("avdc", root, out(tmp_path / "out"))
    ds, episodes = read_back(tmp_path / "out")
    assert [(e.source, e.task, e.length) for e in episodes] == [
        ("button-press/000", "button press", 3), ("door-open/000", "door open", 4), ("door-open/001", "door open", 11),
        ("door-open/002", "door open", 6)]
    assert {k for k in ds.meta.features if k.startswith(IMG)} == {IMG + "corner", IMG + "corner2"}
    long, third = episodes[2], episodes[3]
    assert frame_ids(long.arrays[IMG + "corner2"], 12, seed=1) == list(range(11))  # 10.png after 09.png
    assert long.arrays["action"][:, 0].tolist() == [100 + t for t in range(11)] and ds.meta.fps == 80
    assert third.arrays["action"][:, 0].tolist() == [200 + t for t in range(6)]  # entry 2 of folder 002's list
    assert "cameras as views (corner, corner2)" in summary.line("x")


def test_an_action_list_entry_of_the_wrong_length_names_both_counts_and_writes_nothing(tmp_path):
    root = avdc_metaworld_tree(tmp_path / "mw", {"door-open": {"corner": [5, 6, 4]}})
    entries = [[np.zeros(4)] * 4, [np.zeros(4)] * 3, [np.zeros(4)] * 3]
    (root / "door-open" / "corner" / "001" / "action.pkl").write_bytes(pickle.dumps(entries))
    with pytest.raises(ConversionError, match=r"001/action.pkl: entry 1 has 3 actions but episode folder 001 has "
                                              r"6 frames \(expected 5"):
        convert_episodes("avdc", root, out(tmp_path / "out"))
    assert not (tmp_path / "out").exists()  # episode 000 stays in .out.partial for --resume after the fix


def test_cameras_holding_separate_rollouts_fail_as_views_and_convert_as_episodes(tmp_path):
    root = avdc_metaworld_tree(tmp_path / "mw", {"door-open": {"corner": [5, 6], "corner3": [7, 4]}},
                               separate_rollouts=True)
    with pytest.raises(ConversionError, match="different frame counts .*--cameras-as episodes"):
        convert_episodes("avdc", root, out(tmp_path / "out"))
    assert not (tmp_path / "out").exists()
    summary = convert_episodes("avdc", root, out(tmp_path / "out"), options=LayoutOptions(cameras_as="episodes"))
    ds, episodes = read_back(tmp_path / "out")
    assert [(e.source, e.length) for e in episodes] == [("door-open/corner/000", 4), ("door-open/corner/001", 5),
                                                        ("door-open/corner3/000", 6), ("door-open/corner3/001", 3)]
    assert {k for k in ds.meta.features if k.startswith(IMG)} == {IMG + "main"}
    assert episodes[3].arrays["action"][:, 0].tolist() == [1100, 1101, 1102]  # corner3's own rollout
    assert frame_ids(episodes[3].arrays[IMG + "main"], 4, seed=1 + 3) == [0, 1, 2]
    assert "cameras as episodes (corner, corner3 -> observation.images.main)" in summary.line("x")
    with pytest.raises(ConversionError, match="--cameras-as episodes applies to --layout avdc"):
        convert_episodes("bridge", root, out(tmp_path / "b"), options=LayoutOptions(cameras_as="episodes"))


def test_avdc_thor_gives_one_episode_per_folder_with_the_target_as_task(tmp_path):
    root = avdc_thor_tree(tmp_path / "thor_dataset", {"Bread": [6, 9]})
    convert_episodes("avdc-thor", root, out(tmp_path / "out"))
    ds, episodes = read_back(tmp_path / "out")
    assert [(e.source, e.task, e.length) for e in episodes] == [("Bread/000", "Bread", 6), ("Bread/001", "Bread", 9)]
    assert frame_ids(episodes[1].arrays[IMG + "main"], 9, seed=1) == list(range(9))
    assert ds.meta.features[IMG + "main"]["shape"] == (64, 64, 3) and "action" not in ds.meta.features
    assert ds.meta.fps == 1


def test_every_layout_refuses_a_tree_of_another_shape_saying_what_it_expected(tmp_path):
    thor = avdc_thor_tree(tmp_path / "thor", {"Bread": [3]}, size=32)
    metaworld = avdc_metaworld_tree(tmp_path / "mw", {"door-open": {"corner": [3]}})
    bridge_numpy_file(tmp_path / "np" / "wipe" / "train" / "out.npy", [2])
    cases = [("avdc", thor, r"found Bread/000/frames/00.png, AVDC's iTHOR layout .*--layout avdc-thor"),
             ("avdc", metaworld / "door-open", (r"found corner/000/00.png, expected <task>/<camera>/<episode>/"
                                               r"<frame>.png .*one level too deep")),
             ("avdc-thor", metaworld, (r"found door-open/corner/000/00.png, expected <target>/<episode>/frames/"
                                      r"<frame>.png .*--layout avdc")),
             ("bridge", tmp_path / "np", r"no Bridge trajectories .*expected traj<N>/ .*--layout bridge-numpy"),
             ("bridge-numpy", metaworld, r"no out.npy files under it; expected <task>/<train\|val>/out.npy")]
    for layout, tree, message in cases:
        with pytest.raises(ConversionError, match=message):
            convert_episodes(layout, tree, out(tmp_path / "out"))
        assert not (tmp_path / "out").exists()


# -- generic npz / HDF5 + mapping --------------------------------------------------------------------------------
MAPPING = {"fps": 15, "task": "language", "features": {IMG + "front": "rgb", "observation.depth.front": "depth",
                                                       "observation.state": "state", "action": "actions"}}


def test_generic_npz_and_hdf5_files_follow_the_mapping(tmp_path):
    generic_episode(tmp_path / "npz" / "ep0.npz", 5, task="open the drawer")
    generic_episode(tmp_path / "npz" / "ep1.npz", 6, task="close it", actions=5, seed=1)  # last frame dropped
    (tmp_path / "map.json").write_text(json.dumps(MAPPING))
    convert_episodes("generic", tmp_path / "npz", out(tmp_path / "out"), mapping=tmp_path / "map.json")
    ds, episodes = read_back(tmp_path / "out")
    assert [(e.source, e.task, e.length) for e in episodes] == [("ep0.npz", "open the drawer", 5),
                                                               ("ep1.npz", "close it", 5)]
    assert ds.meta.fps == 15 and episodes[0].arrays["observation.state"][:, 0].tolist() == [0, 3, 6, 9, 12]
    h5_mapping = {**MAPPING, "features": {IMG + "front": "obs/rgb", "observation.state": "obs/state"}}
    (tmp_path / "map.yaml").write_text(json.dumps(h5_mapping))  # YAML is a superset of JSON
    generic_episode(tmp_path / "h5" / "ep0.h5", 4, task="stack the cups")
    convert_episodes("generic", tmp_path / "h5", out(tmp_path / "out_h5"), mapping=tmp_path / "map.yaml")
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
        convert_episodes("generic", tmp_path / "npz", out(tmp_path / "out"), mapping=tmp_path / "map.json")


def test_unknown_layouts_and_empty_inputs_are_errors_before_anything_is_written(tmp_path, caplog):
    with pytest.raises(ConversionError, match="unknown layout 'droid'"):
        convert_episodes("droid", tmp_path, out(tmp_path / "out"))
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
