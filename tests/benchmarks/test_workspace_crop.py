"""workspace_crop: the square window around the experts' hand and object paths, in closed form and on the env."""

import cv2
import numpy as np
import pytest

from benchmarks import workspace_crop as wc


def test_the_crop_is_the_smallest_square_around_the_grown_box_moved_inside_the_frame():
    box = wc.bounding_box(np.array([[0.5, 0.4], [0.6, 0.45], [0.55, 0.6]]))  # (x, y) points
    assert box == pytest.approx((0.4, 0.5, 0.6, 0.6))  # (top, left, bottom, right)
    top, left, side = wc.square_crop(box, margin=0.05)
    assert side == pytest.approx(0.3) and (top, left) == pytest.approx((0.35, 0.4))  # centred on (0.5, 0.55)
    assert wc.square_crop((0.0, 0.9, 0.1, 1.0), 0.1) == pytest.approx((0.0, 0.7, 0.3))  # pushed inside the frame
    assert wc.square_crop((0.0, 0.0, 1.0, 0.5), 0.1)[2] == 1.0
    assert wc.inside(np.array([[0.5, 0.5], [0.1, 0.5]]), (0.35, 0.4, 0.3)) == 0.5


def test_expert_points_follow_the_hand_from_where_the_camera_shows_it(tmp_path):
    from lerobot_videoglue.camera import project
    from lerobot_videoglue.envs.metaworld_rgbd import MetaWorldRGBDEnv

    points = wc.expert_points("reach-v3", "corner2", seed=1000)
    env = MetaWorldRGBDEnv("reach-v3", cameras=["corner2"], image_size=32)
    try:
        obs, _ = env.reset(seed=1000)
        uv, _ = project(obs["camera_matrix.corner2"].astype(np.float64), env.raw_observation[:3][None])
    finally:
        env.close()
    np.testing.assert_allclose(points[0], (uv[0] + 0.5) / 32, atol=1e-9)  # the first hand position, as fractions
    assert len(points) > 10 and (points > 0).all() and (points < 1).all()
    result = wc.main(["--tasks", "reach-v3", "--seeds", "1", "--first-seed", "1000", "--out", str(tmp_path / "c.json"),
                      "--picture", str(tmp_path / "c.png")])
    assert result["inside"] == {"reach-v3": 1.0} and 0 < result["crop"][2] < 1
    picture = cv2.imread(str(tmp_path / "c.png"))[..., ::-1]
    assert picture.shape[0] == 2 + 128 + 2  # one task: the full frame and the window, each 64 x 64 shown at 2x
    top, left, side = (round(128 * v) for v in result["crop"])
    full_frame = picture[2:130, picture.shape[1] - 2 * 130:picture.shape[1] - 130]
    assert (full_frame[top, left + side // 2] == (255, 255, 0)).all()  # the window's outline, on its top edge
    with pytest.raises(SystemExit):
        wc.main(["--tasks", "reach-v3", "--first-seed", "3", "--out", str(tmp_path / "c.json")])
