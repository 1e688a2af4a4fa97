"""Flow backends: a shifted texture gives the shift, upsampling keeps pixel units, the true flow of rigid parts is
exact, RAFT without weights fails with a clear message, DIS started from a coarse flow puts a small object's motion
back."""

import cv2
import numpy as np
import pytest
from scenes import texture

from lerobot_videoglue.camera import backproject, project
from lerobot_videoglue.correspondence.flow import (
    AVDC_FLOW_OPTIONS,
    DIS_SMALL_OBJECTS,
    FlowEstimator,
    dis_refinement,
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


def small_object_pair(size: int = 64, side: int = 8, shift: tuple[int, int] = (3, 2)) -> tuple[np.ndarray, ...]:
    """A static textured background and a differently textured `side`-pixel square moving by `shift` (u, v):
    frames (2, H, W, 3), the true flow (H, W, 2) and the square's first-frame mask (H, W)."""
    background, square = texture((size, size), seed=2), texture((side, side), seed=3, blur=1.0)
    top = left = size // 2 - side // 2
    frames = np.stack([background, background])
    frames[0, top:top + side, left:left + side] = square
    frames[1, top + shift[1]:top + shift[1] + side, left + shift[0]:left + shift[0] + side] = square
    mask = np.zeros((size, size), bool)
    mask[top:top + side, left:left + side] = True
    flow = np.zeros((size, size, 2), np.float32)
    flow[mask] = shift
    return frames, flow, mask


def test_dis_refinement_puts_back_a_small_objects_flow_that_a_coarse_grid_blurred():
    """A flow network's 1/8 grid smears an 8-pixel square's motion into its background (here: the true flow
    averaged over 8 x 8 cells, upsampled bilinearly); DIS started from it recovers the square's own motion."""
    frames, truth, mask = small_object_pair()
    coarse = cv2.resize(truth.reshape(8, 8, 8, 8, 2).mean(axis=(1, 3)), (64, 64), interpolation=cv2.INTER_LINEAR)
    refined = dis_refinement()(frames[0], frames[1], coarse)
    assert refined.shape == (64, 64, 2) and refined.dtype == np.float32
    start_error = np.linalg.norm(coarse[mask] - truth[mask], axis=1)
    refined_error = np.linalg.norm(refined[mask] - truth[mask], axis=1)
    assert np.median(start_error) > 1.5 and np.median(refined_error) < 0.5


def test_dis_refinement_starts_from_the_flow_it_is_given():
    """A shift too large for DIS's pyramid at 4x (20 px -> 80 px) is found from a start near it, not from zero."""
    size, shift = 64, np.array([20.0, -15.0])
    base = texture((size, size), seed=4)
    moved = cv2.warpAffine(base, np.float32([[1, 0, shift[0]], [0, 1, shift[1]]]), (size, size),
                           flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)
    refine, center = dis_refinement(), np.s_[20:-20, 20:-20]
    near = np.broadcast_to(shift + 0.7, (size, size, 2)).astype(np.float32)
    from_near = refine(base, moved, near)[center].reshape(-1, 2)
    from_zero = refine(base, moved, np.zeros((size, size, 2), np.float32))[center].reshape(-1, 2)
    np.testing.assert_allclose(np.median(from_near, axis=0), shift, atol=0.2)
    assert np.abs(np.median(from_zero, axis=0) - shift).max() > 1.0


def test_a_refinement_is_named_and_an_unknown_one_refused(tmp_path):
    with pytest.raises(ValueError, match=r"refinement must be one of \['dis'\]"):
        make_flow_estimator("raft", weights=tmp_path / "missing.pt", refine="variational")
    with pytest.raises(ValueError, match="positive"):
        dis_refinement(upsample=0.0)


def test_raft_with_dis_refinement_refines_each_pairs_flow(tmp_path):
    """RAFT (untrained here: its flow is some smooth field) with `refine="dis"` returns DIS's refinement of it."""
    import torch

    from lerobot_videoglue.correspondence.flow import build_raft

    torch.manual_seed(0)
    torch.save(build_raft("small").state_dict(), tmp_path / "raft.pt")
    frames = small_object_pair()[0]
    plain = make_flow_estimator("raft", weights=tmp_path / "raft.pt")(frames)[0]
    refined = make_flow_estimator("raft", weights=tmp_path / "raft.pt", refine="dis")
    assert refined.name == "raft-small+dis"
    np.testing.assert_allclose(refined(frames)[0], dis_refinement()(frames[0], frames[1], plain), atol=1e-5)


def test_dis_refinement_runs_dis_with_the_avdc_policys_settings(monkeypatch):
    from lerobot_videoglue.correspondence import flow as flow_module

    made, real = [], flow_module._dis
    monkeypatch.setattr(flow_module, "_dis", lambda preset, **options: made.append((preset, options))
                        or real(preset, **options))
    dis_refinement()
    assert made == [(AVDC_FLOW_OPTIONS["preset"], DIS_SMALL_OBJECTS)]
    dis = real("medium", **DIS_SMALL_OBJECTS)
    assert (dis.getPatchSize(), dis.getPatchStride(), dis.getFinestScale(), dis.getGradientDescentIterations()) == (
        DIS_SMALL_OBJECTS["patch_size"], DIS_SMALL_OBJECTS["patch_stride"], DIS_SMALL_OBJECTS["finest_scale"],
        DIS_SMALL_OBJECTS["gradient_descent_iterations"])
