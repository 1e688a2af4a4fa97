"""Streaming video decoding: every container, frame-exact order, resampling, resizing, truncation with the path."""

import numpy as np
import pytest
from convert_fakes import frame_ids, frames, truncate, write_video

from dataset_tools.errors import SourceError
from dataset_tools.frames import fit
from dataset_tools.video_io import probe_video, read_frames


@pytest.mark.parametrize("suffix", [".mp4", ".webm", ".avi", ".mov", ".gif"])
def test_every_container_decodes_every_frame_once_in_order(tmp_path, suffix):
    path = write_video(tmp_path / f"clip{suffix}", frames(9, 16, 24), fps=10)
    decoded = read_frames(path)
    assert decoded.shape == (9, 16, 24, 3) and decoded.dtype == np.uint8
    assert probe_video(path).height == 16 and probe_video(path).width == 24
    if suffix != ".gif":  # GIF's 8-bit palette merges some of the test colours; its count is still exact
        assert frame_ids(decoded, 9) == list(range(9))


def test_resampling_picks_the_nearest_frame_for_every_output_tick(tmp_path):
    path = write_video(tmp_path / "clip.mp4", frames(20), fps=10)
    assert frame_ids(read_frames(path, fps=10), 20) == list(range(20))
    assert frame_ids(read_frames(path, fps=5), 20) == list(range(0, 20, 2))
    assert frame_ids(read_frames(path, fps=20), 20) == [t // 2 for t in range(40)]
    assert frame_ids(read_frames(path, fps=10, max_frames=6), 20) == list(range(6))


def test_frames_are_resized_by_centre_crop_pad_or_squash():
    image = np.zeros((16, 32, 3), np.uint8)
    image[:, 8:24] = 255  # a white centre square on black
    assert fit(image, (8, 8), "crop").min() == 255
    padded = fit(image, (32, 32), "pad")
    assert padded.shape == (32, 32, 3) and padded[:8].max() == 0 and padded[8:24, 8:24].min() == 255
    assert fit(image, (8, 8), "squash")[:, :2].max() == 0
    depth = fit(np.arange(16, dtype=np.float32).reshape(4, 4, 1), (2, 2), "crop", depth=True)
    assert depth.shape == (2, 2, 1) and set(depth.ravel()) <= set(range(16))


@pytest.mark.parametrize("suffix", [".mp4", ".webm", ".avi", ".mov"])
def test_a_truncated_video_is_an_error_naming_the_file(tmp_path, suffix):
    path = truncate(write_video(tmp_path / f"clip{suffix}", frames(24), fps=12), keep=0.4)
    with pytest.raises(SourceError, match=str(path)) as info:
        read_frames(path)
    assert "truncated" in info.value.reason


def test_an_empty_file_is_an_error_naming_the_file(tmp_path):
    path = tmp_path / "empty.webm"
    path.write_bytes(b"")
    with pytest.raises(SourceError, match="empty.webm"):
        read_frames(path)
