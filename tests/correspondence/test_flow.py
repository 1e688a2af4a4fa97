"""Flow backends: a shifted texture gives the shift, upsampling keeps pixel units, the true flow of rigid parts is
exact, RAFT without weights fails with a clear message."""

import cv2
import numpy as np
import pytest
from scenes import texture

from lerobot_videoglue.camera import backproject, project
from lerobot_videoglue.correspondence.flow import (
    FlowEstimator,
    make_flow_estimator,
    resize_flow,
    rigid_flow,
)

SHIFT = np.array([2.5, -1.5])


def shifted_pair(size: int = 96) -> np.ndarray:
    base = texture((size, size), seed=1)
    moved = cv2.warpAffine(base, np.float32([[1, 0, SHIFT[0]], [0, 1, SHIFT[1]]]), (size, size),
                           flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
    return np.stack([base, moved])


@pytest.mark.parametrize("name, options", [("dis", {}), ("dis", {"upsample": 2.0}),
                                           ("farneback", {}), ("farneback", {"upsample": 2.0})])
def test_flow_of_a_shifted_texture_equals_the_shift(name, options):
    estimator = make_flow_estimator(name, **options)
    assert isinstance(estimator, FlowEstimator)
    flows = estimator(shifted_pair())
    assert flows.shape == (1, 96, 96, 2) and flows.dtype == np.float32
    center = flows[0, 16:-16, 16:-16].reshape(-1, 2)
    np.testing.assert_allclose(np.median(center, axis=0), SHIFT, atol=0.1)


def test_resize_flow_rescales_vectors_to_the_new_pixels():
    flow = np.zeros((32, 64, 2), np.float32)
    flow[..., 0], flow[..., 1] = 3.0, -2.0
    small = resize_flow(flow, (16, 16))
    assert small.shape == (16, 16, 2)
    np.testing.assert_allclose(small[..., 0], 3.0 * 16 / 64)
    np.testing.assert_allclose(small[..., 1], -2.0 * 16 / 32)


def test_rigid_flow_moves_each_part_by_its_motion():
    proj = np.array([[100.0, 0, 31.5, 0], [0, 100.0, 31.5, 0], [0, 0, 1.0, 0]])  # camera at the origin
    depth = np.full((64, 64), 2.0)
    labels = np.full((64, 64), -1)
    labels[:, 32:] = 0  # the right half is part 0, shifted 2 cm along x; the left half is static
    rotations, translations = np.eye(3)[None], np.array([[0.02, 0.0, 0.0]])
    flow = rigid_flow(depth, proj, labels, rotations, translations)
    np.testing.assert_allclose(flow[:, 32:, 0], 100.0 * 0.02 / 2.0, atol=1e-5)  # f * dx / z pixels
    np.testing.assert_allclose(flow[:, 32:, 1], 0.0, atol=1e-5)
    assert not flow[:, :32].any()
    # Each pixel lands where its 3-D point goes.
    pixel = np.array([[40.0, 20.0]])
    moved = backproject(proj, pixel, [2.0]) + translations[0]
    np.testing.assert_allclose(pixel + flow[20, 40], project(proj, moved)[0], atol=1e-5)


def test_raft_needs_a_local_weights_file(tmp_path):
    with pytest.raises(ValueError, match="needs `weights`.*nothing can be downloaded"):
        make_flow_estimator("raft")
    with pytest.raises(FileNotFoundError, match="missing.pt"):
        make_flow_estimator("raft", weights=tmp_path / "missing.pt")


def test_unknown_backend_and_bad_options_are_refused():
    with pytest.raises(ValueError, match="unknown flow backend 'gmflow'.*dis, farneback, raft"):
        make_flow_estimator("gmflow")
    with pytest.raises(ValueError, match="preset"):
        make_flow_estimator("dis", preset="slow")
    with pytest.raises(ValueError, match="unexpected keyword"):
        make_flow_estimator("farneback", patch_size=4)
    with pytest.raises(ValueError, match=r"\(T >= 2, H, W, 3\)"):
        make_flow_estimator("dis")(np.zeros((1, 8, 8, 3), np.uint8))
