"""`--layout rlds`: TFRecord framing and checksums, and RLDS episodes -> LeRobotDataset, on two real Bridge records
(Octo's debug set, `samples/rlds`) and on fakes in exactly their shapes (one Example per episode, step features
flattened as `steps/<path>`, JPEG frames, a blank padded camera; fractal's dict action and instruction key)."""

import copy
import json
import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest
from convert_readback import read_back

from dataset_tools.convert_episodes import convert_episodes
from dataset_tools.errors import ConversionError, SourceError
from dataset_tools.layouts import LayoutOptions
from dataset_tools.options import OutputOptions
from dataset_tools.tfrecord import (
    masked_crc,
    parse_example,
    read_record,
    record_offsets,
    serialize_example,
    write_records,
)

SAMPLE = Path(__file__).parent / "samples" / "rlds"
SAMPLE_SHARD = SAMPLE / "bridge_dataset" / "1.0.0" / "bridge_dataset-val.tfrecord-00000-of-00001"
FEATURES = json.loads((SAMPLE / "bridge_dataset" / "1.0.0" / "features.json").read_text())


def test_masked_crc_is_tfrecords_mask_of_the_crc32c_check_value():
    crc = 0xE3069283  # CRC-32C of b"123456789", the standard check value
    assert masked_crc(b"123456789") == (((crc >> 15) | (crc << 17)) + 0xA282EAD8) & 0xFFFFFFFF


def test_the_real_shard_passes_tensorflows_checksums_and_parses_into_its_bridge_features():
    offsets = record_offsets(SAMPLE_SHARD)
    assert len(offsets) == 2 and offsets[0] == 0
    features = parse_example(read_record(SAMPLE_SHARD, offsets[0]), SAMPLE_SHARD)
    assert features["steps/action"].shape == (70,) and features["steps/observation/state"].shape == (70,)
    assert len(features["steps/observation/image_0"]) == 10
    assert features["steps/language_instruction"][0] == b"flip pot upright which is in sink"
    assert features["steps/is_first"].tolist() == [1] + [0] * 9


def test_a_flipped_byte_or_a_cut_shard_is_refused_with_the_records_offset(tmp_path):
    data = bytearray(SAMPLE_SHARD.read_bytes())
    data[5000] ^= 0xFF
    corrupt = tmp_path / "corrupt.tfrecord-00000-of-00001"
    corrupt.write_bytes(bytes(data))
    with pytest.raises(SourceError, match="record at byte 0: its data fails its CRC-32C"):
        read_record(corrupt, 0)
    cut = tmp_path / "cut.tfrecord-00000-of-00001"
    cut.write_bytes(SAMPLE_SHARD.read_bytes()[:-100])
    with pytest.raises(SourceError, match="truncated"):
        record_offsets(cut)
    not_tfrecord = tmp_path / "x.tfrecord-00000-of-00001"
    not_tfrecord.write_bytes(b"not a tfrecord file at all")
    with pytest.raises(SourceError, match="length fails its CRC-32C"):
        record_offsets(not_tfrecord)


def test_the_real_bridge_records_convert_to_two_episodes_with_their_frames_actions_and_instructions(tmp_path):
    root = tmp_path / "out"
    summary = convert_episodes("rlds", SAMPLE, OutputOptions(root, "local/test"))
    assert summary.episodes == 2 and summary.frames == 20
    ds, episodes = read_back(root)
    assert ds.fps == 5 and ds.meta.robot_type == "widowx"
    assert sorted(k for k in ds.meta.video_keys) == [f"observation.images.image_{i}" for i in range(3)]  # 3 is blank
    assert [e.task for e in episodes] == ["flip pot upright which is in sink", "put carrot on plate"]
    raw = parse_example(read_record(SAMPLE_SHARD, 0), SAMPLE_SHARD)
    np.testing.assert_allclose(episodes[0].arrays["action"], raw["steps/action"].reshape(10, 7), atol=1e-6)
    np.testing.assert_allclose(episodes[0].arrays["observation.state"], raw["steps/observation/state"].reshape(10, 7),
                               atol=1e-6)
    jpeg = cv2.cvtColor(cv2.imdecode(np.frombuffer(raw["steps/observation/image_1"][3], np.uint8), 1),
                        cv2.COLOR_BGR2RGB)
    error = np.abs(episodes[0].arrays["observation.images.image_1"][3] - jpeg.astype(np.float64)).mean()
    assert error < 2.0  # the frame, through the dataset's video codec


# ------------------------------------------------------------------------------------------------------- fakes
def jpeg(image: np.ndarray) -> bytes:
    return cv2.imencode(".jpg", cv2.cvtColor(image, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, 95])[1].tobytes()


def frame(t: int, episode: int, size: int = 64) -> np.ndarray:
    y, x = np.mgrid[0:size, 0:size]
    return np.stack([(x * 4 + t * 9) % 256, (y * 4 + episode * 50) % 256, np.full_like(x, 120)], -1).astype(np.uint8)


def fake_episode(episode: int, steps: int, instruction: str, action_keys: dict[str, int]) -> bytes:
    """One episode as Bridge's RLDS builder writes it (every step feature flattened over the steps)."""
    features = {
        **{f"steps/observation/image_{k}": [jpeg(frame(t, episode + 10 * k)) for t in range(steps)] for k in range(3)},
        "steps/observation/image_3": [jpeg(np.zeros((64, 64, 3), np.uint8))] * steps,  # a padded camera
        "steps/observation/state": np.arange(steps * 7, dtype=np.float32) + episode,
        "steps/is_first": np.array([1] + [0] * (steps - 1)), "steps/is_last": np.array([0] * (steps - 1) + [1]),
        "steps/language_instruction": [instruction.encode()] * steps,
        "episode_metadata/file_path": [f"/data/traj{episode}".encode()],
    }
    for key, width in action_keys.items():
        features[f"steps/{key}"] = np.arange(steps * width, dtype=np.float32) * 0.01 + episode
    return serialize_example(features)


def fake_features(action_keys: dict[str, int], instruction_key: str = "language_instruction") -> dict:
    """The real sample's features.json, with its action replaced by `action_keys` (a dict action when several)."""
    described = copy.deepcopy(FEATURES)
    steps = described["featuresDict"]["features"]["steps"]["sequence"]["feature"]["featuresDict"]["features"]
    template = steps.pop("action")
    if list(action_keys) == ["action"]:
        steps["action"] = {**template, "tensor": {**template["tensor"], "shape": {"dimensions": [
            str(action_keys["action"])]}}}
    else:
        steps["action"] = {"featuresDict": {"features": {
            key.removeprefix("action/"): {**template, "tensor": {**template["tensor"], "shape": {
                "dimensions": [str(width)]}}} for key, width in action_keys.items()}}}
    if instruction_key != "language_instruction":
        steps["observation"]["featuresDict"]["features"][instruction_key.removeprefix("observation/")] = steps.pop(
            "language_instruction")
    return described


def write_fake(root: Path, name: str, episodes: list[tuple[str, int]], action_keys: dict[str, int] | None = None,
               instruction_key: str = "language_instruction") -> Path:
    action_keys = action_keys or {"action": 7}
    folder = root / name / "1.0.0"
    folder.mkdir(parents=True)
    (folder / "features.json").write_text(json.dumps(fake_features(action_keys, instruction_key)))
    records = [fake_episode(i, steps, text, action_keys) for i, (text, steps) in enumerate(episodes)]
    if instruction_key != "language_instruction":
        records = [serialize_example({(f"steps/{instruction_key}" if k == "steps/language_instruction" else k): v
                                      for k, v in parse_example(r, folder).items()}) for r in records]
    half = (len(records) + 1) // 2
    write_records(folder / f"{name}-train.tfrecord-00000-of-00002", records[:half])
    write_records(folder / f"{name}-train.tfrecord-00001-of-00002", records[half:])
    return root


def test_fake_shards_convert_in_shard_order_leaving_the_blank_camera_out(tmp_path):
    inputs = write_fake(tmp_path / "in", "bridge_dataset", [("open the drawer", 6), ("", 4), ("close it", 5)])
    summary = convert_episodes("rlds", inputs, OutputOptions(tmp_path / "out", "local/test"))
    assert "left out blank cameras ['image_3']" in " ".join(summary.notes)
    ds, episodes = read_back(tmp_path / "out")
    assert [(e.task, e.length) for e in episodes] == [("open the drawer", 6), ("", 4), ("close it", 5)]
    assert sorted(ds.meta.video_keys) == [f"observation.images.image_{k}" for k in range(3)]
    np.testing.assert_allclose(episodes[2].arrays["action"], (np.arange(35) * 0.01 + 2).reshape(5, 7), atol=1e-5)
    assert np.abs(episodes[1].arrays["observation.images.image_0"][2] - frame(2, 1)).mean() < 3.0


def test_cameras_and_unlabelled_drop_choose_what_is_read(tmp_path):
    inputs = write_fake(tmp_path / "in", "bridge_dataset", [("open the drawer", 6), ("", 4)])
    options = LayoutOptions(cameras=("image_0", "image_3"), unlabelled="drop")
    summary = convert_episodes("rlds", inputs, OutputOptions(tmp_path / "out", "local/test"), options=options)
    assert summary.episodes == 1 and len(summary.filtered) == 1
    ds, _ = read_back(tmp_path / "out")
    assert sorted(ds.meta.video_keys) == ["observation.images.image_0", "observation.images.image_3"]
    with pytest.raises(ConversionError, match="--cameras wrist: not in .* \\(cameras: \\['image_0', 'image_1'"):
        convert_episodes("rlds", inputs, OutputOptions(tmp_path / "o2", "local/test"),
                         options=LayoutOptions(cameras=("wrist",)))


def test_a_dict_action_is_concatenated_in_features_order_and_fractals_instruction_key_is_read(tmp_path):
    keys = {"action/world_vector": 3, "action/rotation_delta": 3, "action/gripper_closedness_action": 1}
    inputs = write_fake(tmp_path / "in", "fractal20220817_data", [("pick coke can", 4)], keys,
                        instruction_key="observation/natural_language_instruction")
    summary = convert_episodes("rlds", inputs, OutputOptions(tmp_path / "out", "local/test"))
    assert "action = action/world_vector + action/rotation_delta + action/gripper_closedness_action" in summary.notes
    ds, episodes = read_back(tmp_path / "out")
    assert ds.fps == 3 and episodes[0].task == "pick coke can"
    expected = np.concatenate([(np.arange(4 * w) * 0.01).reshape(4, w) for w in keys.values()], axis=1)
    np.testing.assert_allclose(episodes[0].arrays["action"], expected, atol=1e-5)


def test_an_unknown_dataset_needs_fps_and_a_tree_without_features_json_is_refused(tmp_path):
    inputs = write_fake(tmp_path / "in", "my_robot_data", [("wave", 3)])
    with pytest.raises(ConversionError, match="records no frame rate; pass --fps$"):
        convert_episodes("rlds", inputs, OutputOptions(tmp_path / "out", "local/test"))
    assert convert_episodes("rlds", inputs, OutputOptions(tmp_path / "out", "local/test", fps=10)).episodes == 1
    empty = tmp_path / "empty"
    empty.mkdir()
    with pytest.raises(ConversionError, match="no features.json under it; expected <name>/<version>/"):
        convert_episodes("rlds", empty, OutputOptions(tmp_path / "o3", "local/test"))
    shutil.copytree(inputs / "my_robot_data", tmp_path / "two" / "b")
    shutil.copytree(inputs / "my_robot_data", tmp_path / "two" / "a")
    with pytest.raises(ConversionError, match="holds 2 RLDS datasets"):
        convert_episodes("rlds", tmp_path / "two", OutputOptions(tmp_path / "o4", "local/test"))


def test_a_corrupted_episode_is_skipped_with_its_offset_and_the_rest_converts(tmp_path):
    inputs = write_fake(tmp_path / "in", "bridge_dataset", [("a", 3), ("b", 3), ("c", 3), ("d", 3)])
    shard = next((inputs / "bridge_dataset" / "1.0.0").glob("*00001-of-00002"))
    data = bytearray(shard.read_bytes())
    data[40] ^= 0xFF  # inside the first record's data
    shard.write_bytes(bytes(data))
    out = OutputOptions(tmp_path / "out", "local/test", on_error="skip")
    summary = convert_episodes("rlds", inputs, out)
    assert summary.episodes == 3 and "record at byte 0: its data fails its CRC-32C" in summary.skipped[0].reason
