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


def test_flow_colour_encodes_direction_as_hue_and_magnitude_as_brightness():
    from lerobot_videoglue.viz import flow_to_color

    flow = np.zeros((4, 8, 2), np.float32)
    flow[:, :4, 0] = 2.0  # right, full magnitude
    flow[:, 4:, 1] = 1.0  # down, half magnitude
    colors = flow_to_color(flow).astype(int)
    right, down = colors[0, 0], colors[0, 7]
    assert right.max() == 255 and 120 <= down.max() <= 135  # brightness follows |flow| / max
    assert right.argmax() == 0 and right[1] < 10 and right[2] < 10  # direction 0 degrees: hue 0, red
    assert not (flow_to_color(np.zeros((2, 2, 2))) > 0).any()  # nothing moves: black


def test_plan_pictures_mark_subgoals_and_animate_every_frame(tmp_path):
    from PIL import Image

    from lerobot_videoglue.correspondence.object_plan import ObjectPlan
    from lerobot_videoglue.viz import draw_hand_path, draw_plan, plan_frames, save_animation

    proj = np.array([[50.0, 0, 31.5, 0], [0, 50.0, 31.5, 0], [0, 0, 1.0, 0]])  # camera at the origin, 64x64
    motions = np.tile(np.eye(4), (3, 1, 1))
    motions[:, :3, 3] = [0.1, 0.0, 0.0]  # 0.1 m right at 1 m: 5 pixels per step
    plan = ObjectPlan.from_motions(np.array([0.0, 0.0, 1.0]), motions, proj)
    plan.flows = np.zeros((3, 64, 64, 2), np.float32)
    frames = np.zeros((4, 64, 64, 3), np.uint8)
    picture = draw_plan(frames[0], plan)
    assert picture.shape == (256, 256, 3)
    red = (picture[..., 0] > 200) & (picture[..., 1] < 60)
    ys, xs = np.nonzero(red)
    assert abs(np.median(ys) - 128) < 6 and xs.min() < 136 and xs.max() > 180  # subgoals run right from the centre
    path = draw_hand_path(frames[0], plan.subgoals, proj)
    assert (path[..., 2] > 200).sum() > 20  # the blue path is drawn
    animation = save_animation(tmp_path / "plan.gif", plan_frames(frames, plan))
    assert Image.open(animation).n_frames == 4
