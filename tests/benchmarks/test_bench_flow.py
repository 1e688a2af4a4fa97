"""bench_flow's per-setting measures on a pair whose true flow is known."""

import numpy as np
import pytest

from benchmarks import bench_flow


class _Fake:
    """Forward pairs get the true 2-px shift; reversed ones the shift back, off by `backward_error` px in x."""

    def __init__(self, backward_error: float) -> None:
        self.backward_error = backward_error

    def __call__(self, frames: np.ndarray) -> np.ndarray:
        flow = np.zeros((1, *frames.shape[1:3], 2), np.float32)
        forward = frames[1, 0, 2].sum() == frames[0, 0, 0].sum()
        flow[..., 0] = 2.0 if forward else -2.0 + self.backward_error
        return flow


def _pair() -> dict[str, np.ndarray]:
    rng = np.random.default_rng(0)
    first = rng.integers(0, 255, (16, 16, 3), dtype=np.uint8)
    flow = np.zeros((16, 16, 2), np.float32)
    flow[..., 0] = 2.0
    mask = np.zeros((16, 16), bool)
    mask[4:8, 4:8] = True
    return {"frames": np.stack([first, np.roll(first, 2, axis=1)]), "flow": flow, "flow_back": -flow, "mask": mask,
            "mask_next": np.roll(mask, 2, axis=1)}


@pytest.mark.parametrize(("backward_error", "kept"), [(0.5, 1.0), (1.05, 1.0), (1.15, 0.0)])
def test_the_round_trip_share_is_the_object_pixels_the_backward_flow_brings_back_within_the_tolerance(
        monkeypatch, backward_error, kept):
    monkeypatch.setattr(bench_flow, "make_flow_estimator", lambda backend, **options: _Fake(backward_error))
    row = bench_flow.evaluate("fake", "fake", {}, [_pair()], repeats=1)
    assert row["object_round_trip"] == kept  # tolerance 1 px + 5 % of the 2-px motion
    assert row["epe_object_backward_px"] == pytest.approx(backward_error)
    assert row["epe_object_px"] == 0.0 and row["object_within_1px"] == 1.0 and row["epe_moving_px"] == 0.0


def test_pixels_count_where_the_true_flow_lands_on_the_target_mask_inside_the_frame():
    mask = np.zeros((4, 4), bool)
    mask[1, 1:4] = True
    flow = np.zeros((4, 4, 2))
    flow[..., 0] = 1.0  # one pixel right: (1, 3) leaves the frame
    target = np.zeros((4, 4), bool)
    target[1, 2] = True
    assert bench_flow.lands_on(mask, flow, target).tolist() == [True, False, False]
