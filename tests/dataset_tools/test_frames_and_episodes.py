"""The per-episode maths of the converters, without writing a dataset: resizing by crop / pad / squash against
OpenCV's own resize of the expected window, and how an episode is checked and conformed to a dataset's features."""

import re

import cv2
import numpy as np
import pytest

from dataset_tools.episode import Episode, conform, drop_last_frame_for_actions, features_of, lerobot_frames
from dataset_tools.errors import Filtered, SourceError
from dataset_tools.frames import fit, fit_stack

IMAGE, DEPTH = "observation.images.cam", "observation.depth.cam"


def _pattern(h: int, w: int, channels: int | None = 3) -> np.ndarray:
    """Every pixel different: a ramp over rows and columns (uint8)."""
    yy, xx = np.mgrid[0:h, 0:w]
    base = (3 * yy + 7 * xx) % 256
    image = base if channels is None else np.stack([base, 255 - base, (base * 5) % 256], axis=-1)
    return image.astype(np.uint8)


def test_crop_scales_to_cover_then_cuts_the_centre() -> None:
    image = _pattern(40, 80)
    expected = cv2.resize(image, (40, 20), interpolation=cv2.INTER_AREA)[:, 10:30]
    assert np.array_equal(fit(image, (20, 20), "crop"), expected)
    tall = _pattern(90, 30)
    expected = cv2.resize(tall, (20, 60), interpolation=cv2.INTER_AREA)[20:40]
    assert np.array_equal(fit(tall, (20, 20), "crop"), expected)


def test_pad_scales_to_fit_and_centres_on_zeros() -> None:
    image = _pattern(40, 80)
    out = fit(image, (20, 20), "pad")
    assert out.shape == (20, 20, 3) and out.dtype == np.uint8
    assert not out[:5].any() and not out[15:].any()
    assert np.array_equal(out[5:15], cv2.resize(image, (20, 10), interpolation=cv2.INTER_AREA))
    sliver = fit(_pattern(1, 100), (10, 10), "pad")
    assert sliver.shape == (10, 10, 3) and sliver[4].any() and not np.delete(sliver, 4, axis=0).any()
    upright = fit(_pattern(100, 1), (10, 10), "pad")
    assert upright[:, 4].any() and not np.delete(upright, 4, axis=1).any()
    tall = _pattern(80, 40)
    out = fit(tall, (20, 20), "pad")
    assert not out[:, :5].any() and not out[:, 15:].any()
    assert np.array_equal(out[:, 5:15], cv2.resize(tall, (10, 20), interpolation=cv2.INTER_AREA))


def test_squash_resizes_each_axis_and_interpolation_follows_the_direction() -> None:
    image = _pattern(12, 30)
    assert np.array_equal(fit(image, (6, 10), "squash"), cv2.resize(image, (10, 6), interpolation=cv2.INTER_AREA))
    assert np.array_equal(fit(image, (24, 60), "squash"),
                          cv2.resize(image, (60, 24), interpolation=cv2.INTER_LINEAR))
    assert np.array_equal(fit(image, (24, 20), "squash"), cv2.resize(image, (20, 24), interpolation=cv2.INTER_AREA))
    for size in ((12, 60), (24, 30)):  # enlarging one axis and keeping the other: linear
        assert np.array_equal(fit(image, size, "squash"),
                              cv2.resize(image, size[::-1], interpolation=cv2.INTER_LINEAR))
    assert np.array_equal(fit(image, (6, 6)), fit(image, (6, 6), "crop"))


def test_depth_uses_nearest_neighbour_and_keeps_its_shape() -> None:
    depth = np.where(_pattern(20, 20, None) > 128, 1.5, 0.25).astype(np.float32)
    for mode in ("crop", "pad", "squash"):
        out = fit(depth, (8, 12), mode, depth=True)
        assert out.shape == (8, 12) and out.dtype == np.float32
        assert set(np.unique(out)) <= {0.0, 0.25, 1.5}
    assert np.array_equal(fit(depth, (7, 7), "squash", depth=True),
                          cv2.resize(depth, (7, 7), interpolation=cv2.INTER_NEAREST))


def test_same_size_is_returned_unchanged_and_stacks_fit_every_frame() -> None:
    image = _pattern(8, 8)
    assert fit(image, (8, 8), "crop") is image
    frames = np.stack([_pattern(16, 32), _pattern(16, 32)[::-1]])
    assert fit_stack(frames, (16, 32), "crop") is frames
    stacked = fit_stack(frames, (8, 8), "pad")
    assert stacked.shape == (2, 8, 8, 3)
    assert all(np.array_equal(stacked[i], fit(frames[i], (8, 8), "pad")) for i in range(2))
    depth = np.stack([np.where(_pattern(16, 32, None) > 128, 2.0, 0.5)] * 2).astype(np.float32)
    assert set(np.unique(fit_stack(depth, (8, 8), "crop", depth=True))) <= {0.5, 2.0}


def _episode(**arrays: np.ndarray) -> Episode:
    return Episode("ep0", "/data/ep0.npz", "open the drawer", arrays)


def _whole(message: str) -> str:
    """A pattern matching exactly `message` (the error names the file first)."""
    return "^" + re.escape(message) + "$"


def test_one_action_per_transition_drops_the_last_frame() -> None:
    arrays = {IMAGE: np.zeros((5, 4, 4, 3), np.uint8), "observation.state": np.arange(5.0)[:, None]}
    drop_last_frame_for_actions(arrays, np.ones((4, 2)), "/data/ep0")
    assert len(arrays[IMAGE]) == len(arrays["observation.state"]) == len(arrays["action"]) == 4
    assert arrays["observation.state"][-1, 0] == 3.0
    same = {"observation.state": np.zeros((5, 1))}
    drop_last_frame_for_actions(same, np.ones((5, 2)), "/data/ep0")
    assert len(same["observation.state"]) == 5
    with pytest.raises(SourceError, match=re.escape("/data/ep0: 5 frames but 3 actions (expected 4: one per")):
        drop_last_frame_for_actions({"s": np.zeros((5, 1))}, np.ones((3, 2)), "/data/ep0")
    with pytest.raises(SourceError, match=_whole("/data/ep0: streams have different frame counts {'a': 5, 'b': 4}")):
        drop_last_frame_for_actions({"a": np.zeros((5, 1)), "b": np.zeros((4, 1))}, np.ones((4, 2)), "/data/ep0")


def test_features_of_an_episode() -> None:
    features = features_of(_episode(**{IMAGE: np.zeros((3, 6, 8, 3), np.uint8), DEPTH: np.zeros((3, 6, 8, 1)),
                                       "observation.state": np.zeros((3, 7)), "next.reward": np.zeros(3)}))
    assert set(features) == {IMAGE, DEPTH, "observation.state", "next.reward"}
    assert features[IMAGE]["dtype"] == "video" and features[IMAGE]["shape"] == (6, 8, 3)
    assert features[DEPTH]["shape"] == (6, 8, 1) and features[DEPTH]["info"]["is_depth_map"]
    assert features["observation.state"] == {"dtype": "float32", "shape": (7,), "names": None}
    assert features["next.reward"]["shape"] == (1,)


def test_conform_resizes_converts_and_scales_each_stream() -> None:
    features = {IMAGE: {"shape": (4, 4, 3)}, DEPTH: {"shape": (4, 4, 1)}, "observation.state": {"shape": (2,)},
                "next.reward": {"shape": (1,)}}
    colour = np.full((2, 8, 8, 3), 0.5, np.float32)
    colour[1] = 1.0
    colour[0, 0, 0] = 0.0
    millimetres = np.full((2, 8, 8), 1250, np.uint16)
    episode = _episode(**{IMAGE: colour, DEPTH: millimetres, "observation.state": np.ones((2, 2), np.float64),
                          "next.reward": np.array([0.0, 1.0])})
    out = conform(episode, features, "squash")
    assert out.arrays[IMAGE].dtype == np.uint8 and out.arrays[IMAGE].shape == (2, 4, 4, 3)
    assert set(np.unique(out.arrays[IMAGE][1])) == {255} and out.arrays[IMAGE][0, -1, -1, 0] == 128
    assert out.arrays[DEPTH].shape == (2, 4, 4, 1) and np.allclose(out.arrays[DEPTH], 1.25)
    metres = conform(_episode(**{**episode.arrays, DEPTH: np.full((2, 8, 8, 1), 2.0, np.float64)}), features, "crop")
    assert np.allclose(metres.arrays[DEPTH], 2.0)
    assert out.arrays["observation.state"].dtype == np.float32 and out.arrays["next.reward"].shape == (2, 1)
    wide = {IMAGE: {"shape": (4, 4, 3)}, DEPTH: {"shape": (4, 4, 1)}}
    ramp = np.broadcast_to(np.linspace(0, 1, 16, dtype=np.float32), (2, 8, 16)).copy()
    steps = np.where(ramp > 0.5, 3.0, 1.0).astype(np.float32)
    for mode in ("crop", "pad"):
        done = conform(_episode(**{IMAGE: np.repeat(ramp[..., None], 3, axis=-1), DEPTH: steps}), wide, mode)
        assert np.array_equal(done.arrays[IMAGE][0], fit(np.round(ramp[0, ..., None].repeat(3, -1) * 255)
                                                         .astype(np.uint8), (4, 4), mode))
        assert np.array_equal(done.arrays[DEPTH][0, ..., 0], fit(steps[0], (4, 4), mode, depth=True))
    odd = conform(_episode(**{IMAGE: np.repeat(ramp[..., None], 3, axis=-1), DEPTH: steps}),
                  {IMAGE: {"shape": (5, 7, 3)}, DEPTH: {"shape": (5, 7, 1)}}, "squash")
    assert set(np.unique(odd.arrays[DEPTH])) == {1.0, 3.0}  # nearest neighbour: no depth between two surfaces
    assert (out.source_id, out.path, out.task) == ("ep0", "/data/ep0.npz", "open the drawer")
    frames = list(lerobot_frames(out))
    assert len(frames) == 2 and frames[1]["task"] == "open the drawer" and frames[1]["next.reward"][0] == 1.0


@pytest.mark.parametrize(("arrays", "message"), [
    ({"observation.state": np.zeros((3, 2)), "action": np.zeros((3, 2))},
     "streams differ from the dataset's: missing ['next.reward'], unexpected ['action']"),
    ({"observation.state": np.zeros((3, 2))},
     "streams differ from the dataset's: missing ['next.reward'], unexpected []"),
    ({"observation.state": np.zeros((3, 2)), "next.reward": np.zeros((2, 1))},
     "streams have different frame counts {'observation.state': 3, 'next.reward': 2}"),
    ({"observation.state": np.zeros((0, 2)), "next.reward": np.zeros((0, 1))}, "zero frames"),
    ({"observation.state": np.zeros((3, 5)), "next.reward": np.zeros((3, 1))},
     "observation.state has shape (5,) per frame, the dataset has (2,)"),
    ({"observation.state": np.zeros(3), "next.reward": np.zeros((3, 1))},
     "observation.state has shape () per frame, the dataset has (2,)"),
    ({"observation.state": np.array([["a", "b"]] * 3), "next.reward": np.zeros((3, 1))},
     "observation.state has non-numeric dtype <U1"),
])
def test_conform_names_the_file_and_what_is_wrong(arrays: dict, message: str) -> None:
    features = {"observation.state": {"shape": (2,)}, "next.reward": {"shape": (1,)}}
    with pytest.raises(SourceError, match=_whole(f"/data/ep0.npz: {message}")):
        conform(_episode(**arrays), features, "crop")


def test_conform_rejects_bad_images_depth_and_non_finite_values_and_filters_single_frames() -> None:
    image_features = {IMAGE: {"shape": (4, 4, 3)}}
    colour_rule = "store colour as uint8 or floats in [0, 1]"
    bad_images = [(np.zeros((2, 4, 3), np.uint8), "has shape (2, 4, 3), expected (T, H, W, 3) colour frames"),
                  (np.zeros((2, 4, 4, 4), np.uint8), "has shape (2, 4, 4, 4), expected (T, H, W, 3) colour frames"),
                  (np.full((2, 4, 4, 3), 1.5, np.float32), f"is float but outside [0, 1]; {colour_rule}"),
                  (np.full((2, 4, 4, 3), -0.1, np.float32), f"is float but outside [0, 1]; {colour_rule}"),
                  (np.full((2, 4, 4, 3), np.nan, np.float32), "NaN or infinite values in ~ at frames [0, 1]"),
                  (np.zeros((2, 4, 4, 3), np.int32),
                   "has dtype int32; colour frames must be uint8 or floats in [0, 1]")]
    for image, message in bad_images:
        message = message.replace("~", IMAGE) if "~" in message else f"{IMAGE} {message}"
        with pytest.raises(SourceError, match=_whole(f"/data/ep0.npz: {message}")):
            conform(_episode(**{IMAGE: image}), image_features, "crop")
    depth_features = {DEPTH: {"shape": (4, 4, 1)}}
    with pytest.raises(SourceError, match=_whole(f"/data/ep0.npz: {DEPTH} has shape (2, 4, 4, 2), expected (T, H, W) "
                                                 "or (T, H, W, 1) metres")):
        conform(_episode(**{DEPTH: np.zeros((2, 4, 4, 2))}), depth_features, "crop")
    with pytest.raises(SourceError, match=_whole(f"/data/ep0.npz: NaN or infinite values in {DEPTH} at frames [1]")):
        conform(_episode(**{DEPTH: np.stack([np.zeros((4, 4)), np.full((4, 4), np.inf)])}), depth_features, "crop")
    for count, tail in ((10, ""), (11, " and 1 more"), (14, " and 4 more")):
        state = np.zeros((15, 2))
        state[1:1 + count, 0] = np.nan
        listed = list(range(1, 1 + min(count, 10)))
        with pytest.raises(SourceError, match=_whole(f"/data/ep0.npz: NaN or infinite values in s at frames "
                                                     f"{listed}{tail}")):
            conform(_episode(s=state), {"s": {"shape": (2,)}}, "crop")
    state = np.zeros((4, 2))
    state[2, 1] = np.inf
    with pytest.raises(SourceError, match=_whole("/data/ep0.npz: NaN or infinite values in s at frames [2]")):
        conform(_episode(s=state), {"s": {"shape": (2,)}}, "crop")
    with pytest.raises(SourceError, match=_whole("/data/ep0.npz: s has non-numeric dtype object")):
        conform(_episode(s=np.array([[None, None]] * 2)), {"s": {"shape": (2,)}}, "crop")
    single = "/data/ep0.npz: a single frame: LeRobot 0.6.1 cannot finalize a dataset that mixes one-frame episodes " \
             "with longer ones (their image stats have another shape)"
    with pytest.raises(Filtered, match=_whole(single)):
        conform(_episode(s=np.zeros((1, 2))), {"s": {"shape": (2,)}}, "crop")
    assert conform(_episode(s=np.array([[True, False]] * 2)), {"s": {"shape": (2,)}}, "crop").arrays["s"].sum() == 2
