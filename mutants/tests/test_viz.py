"""Labelled image grids put every tile where it belongs and refuse mismatched inputs."""

import numpy as np
import pytest

from lerobot_videoglue.viz import image_grid, save_image


def test_image_grid_places_tiles_row_by_row():
    red = np.zeros((8, 10, 3), np.uint8)
    red[..., 0] = 255
    blue_chw = np.zeros((3, 8, 10), np.float32)
    blue_chw[2] = 1.0
    sheet = image_grid([[red, blue_chw], [blue_chw]], pad=1)
    assert sheet.shape == (2 * 9 + 1, 2 * 11 + 1, 3)
    np.testing.assert_array_equal(sheet[1:9, 1:11], red)
    assert (sheet[1:9, 12:22] == [0, 0, 255]).all()
    assert (sheet[10:18, 1:11] == [0, 0, 255]).all()
    assert (sheet[10:18, 12:22] == 255).all()  # a missing tile stays blank


def test_image_grid_labels_widen_the_sheet_and_sizes_must_match(tmp_path):
    tile = np.zeros((8, 8, 3), np.uint8)
    labelled = image_grid([[tile]], ["a long row label"])
    assert labelled.shape[1] > image_grid([[tile]]).shape[1] + 40
    with pytest.raises(ValueError, match="same height and width"):
        image_grid([[tile, np.zeros((4, 4, 3), np.uint8)]])
    path = save_image(tmp_path / "grid.png", labelled)
    assert path.exists() and not list(tmp_path.glob(".*tmp*"))
