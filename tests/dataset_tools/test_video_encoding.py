"""The camera videos' encoder settings: the default keeps 64 x 64 Meta-World frames at >= 35 dB where LeRobot's own
default does not, the flags reach the dataset's metadata, and settings a codec cannot take are refused by flag."""

import argparse
import json

import numpy as np
import pytest

from benchmarks.image_metrics import psnr
from dataset_tools.cli import add_output_arguments, output_options
from dataset_tools.errors import ConversionError
from dataset_tools.options import VideoEncoding
from dataset_tools.staging import StagedDataset, rgb_encoder_config
from dataset_tools.video_io import read_frames
from lerobot_videoglue.envs.metaworld_experts import expert_action
from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv

KEY = "observation.images.corner2"
LEROBOT_DEFAULT = VideoEncoding(vcodec="libsvtav1", pix_fmt="yuv420p", crf=30)


@pytest.fixture(scope="module")
def frames() -> np.ndarray:
    """30 frames (64, 64, 3) uint8 of the push-v3 expert, corner2."""
    env = MetaWorldRGBDEnv("push-v3", cameras=("corner2",), image_size=64)
    try:
        obs, _ = env.reset(seed=0)
        out = []
        for _ in range(30):
            out.append(obs["pixels"]["corner2"])
            obs, *_ = env.step(expert_action("push-v3", env.raw_observation))
    finally:
        env.close()
    return np.stack(out)


def write(root, frames: np.ndarray, video: VideoEncoding | None) -> np.ndarray:
    """Write the frames as one episode and decode them back, (N, 64, 64, 3) uint8."""
    features = {KEY: {"dtype": "video", "shape": (64, 64, 3), "names": ["height", "width", "channels"]}}
    with StagedDataset(root, "local/encoding", 80, features, video=video) as staged:
        staged.add_episode("e0", ({KEY: frame, "task": "push"} for frame in frames))
    return np.concatenate([read_frames(path) for path in sorted((root / "videos" / KEY).rglob("*.mp4"))])


def test_the_default_keeps_small_frames_above_35_db_where_lerobots_default_does_not(tmp_path, frames):
    ours = write(tmp_path / "ours", frames, None)
    lerobots = write(tmp_path / "lerobot", frames, LEROBOT_DEFAULT)
    assert ours.shape == frames.shape
    assert psnr(ours, frames) >= 35.0
    assert psnr(lerobots, frames) < 35.0
    info = json.loads((tmp_path / "ours" / "meta" / "info.json").read_text())["features"][KEY]["info"]
    assert (info["video.codec"], info["video.pix_fmt"]) == ("h264", "yuv444p")


def test_the_flags_give_the_encoding():
    parser = argparse.ArgumentParser()
    add_output_arguments(parser)
    args = parser.parse_args(["--root", "x", "--vcodec", "libsvtav1", "--pix-fmt", "yuv420p", "--crf", "30"])
    assert output_options(args).video == LEROBOT_DEFAULT
    assert output_options(parser.parse_args(["--root", "x"])).video == VideoEncoding()


def test_settings_a_codec_cannot_take_are_refused_naming_the_flags():
    with pytest.raises(ConversionError, match="--vcodec libsvtav1 --pix-fmt yuv444p"):
        rgb_encoder_config(VideoEncoding(vcodec="libsvtav1", pix_fmt="yuv444p"))
    with pytest.raises(ConversionError, match="--vcodec 'mjpeg': choose from"):
        VideoEncoding(vcodec="mjpeg")
    with pytest.raises(ConversionError, match="--crf 70"):
        VideoEncoding(crf=70)
