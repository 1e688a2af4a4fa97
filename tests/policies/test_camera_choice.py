"""One camera rule for both policies: by name, by full key, or the first RGB camera; clear refusals."""

import logging

import pytest
from lerobot.configs import FeatureType, PolicyFeature

from lerobot_videoglue.policies.camera_choice import camera_name, choose_camera, image_key_of, rgb_cameras

RGB, GRAY = PolicyFeature(FeatureType.VISUAL, (3, 8, 8)), PolicyFeature(FeatureType.VISUAL, (1, 8, 8))
FEATURES = {"observation.image": RGB, "observation.images.top": RGB, "observation.images.front": RGB,
            "observation.depth.front": GRAY, "observation.images.gray": GRAY,
            "observation.state": PolicyFeature(FeatureType.STATE, (4,))}


def test_rgb_cameras_put_named_cameras_first_in_the_datasets_order_and_leave_out_depth_and_gray():
    assert rgb_cameras(FEATURES) == ["observation.images.top", "observation.images.front", "observation.image"]
    assert rgb_cameras(FEATURES, named_only=True) == ["observation.images.top", "observation.images.front"]


def test_camera_values_and_keys_map_both_ways():
    assert image_key_of("corner2") == "observation.images.corner2" and camera_name("observation.images.corner2") == \
        "corner2"
    assert image_key_of("observation.image") == "observation.image" == camera_name("observation.image")


def test_the_first_rgb_camera_is_chosen_and_logged_a_named_one_is_kept(caplog):
    with caplog.at_level(logging.INFO):
        assert choose_camera("videoglue", None, FEATURES) == "observation.images.top"
    assert "videoglue: RGB cameras" in caplog.text and "reading observation.images.top" in caplog.text
    assert choose_camera("videoglue", "front", FEATURES) == "observation.images.front"
    assert choose_camera("videoglue", "observation.image", FEATURES) == "observation.image"


def test_a_missing_or_gray_camera_is_refused_naming_the_rgb_ones():
    with pytest.raises(ValueError, match=r"^avdc: camera='side' \(observation.images.side\) is not an input; the "
                                         r"RGB cameras are \['observation.images.top', 'observation.images.front'\]"):
        choose_camera("avdc", "side", FEATURES, named_only=True)
    with pytest.raises(ValueError, match=r"camera='gray' \(observation.images.gray\) is not an RGB camera"):
        choose_camera("avdc", "gray", FEATURES)
    with pytest.raises(ValueError, match=r"reads observation.images.<camera> with its depth and masks"):
        choose_camera("avdc", "observation.image", FEATURES, named_only=True)
    with pytest.raises(ValueError, match=r"^avdc needs an RGB camera .* the inputs are .*\. Convert it first$"):
        choose_camera("avdc", None, {"observation.state": FEATURES["observation.state"]}, hint="Convert it first")
