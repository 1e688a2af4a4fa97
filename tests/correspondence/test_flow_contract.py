"""The flow backends against the libraries they wrap: DIS and Farneback against OpenCV called directly (presets,
overrides, defaults, upsampling), resizing a zoom's flow against its closed form, RAFT against torchvision's own
preprocessing and, with weights whose every update adds a known flow, against the closed form of its resizing,
padding and number of updates; every input check with its message."""

import pickle
import re
import zipfile
from itertools import pairwise

import cv2
import numpy as np
import pytest
from scenes import texture

from lerobot_videoglue.correspondence.flow import (
    DEFAULT_FLOW_BACKEND,
    check_frames,
    dis_flow,
    farneback_flow,
    make_flow_estimator,
    resize_flow,
    rigid_flow,
)

H, W = 40, 56  # not square: a swapped axis shows


def video(size_hw: tuple[int, int] = (H, W), steps: int = 2, seed: int = 0) -> np.ndarray:
    """(steps + 1, H, W, 3) uint8: a texture drifting by a sub-pixel shift and a slight zoom per frame."""
    h, w = size_hw
    frames = [texture(size_hw, seed=seed)]
    step = np.float32([[1.02, 0.0, 1.3 - 0.01 * w], [0.0, 1.02, -0.7 - 0.01 * h]])
    for _ in range(steps):
        frames.append(cv2.warpAffine(frames[-1], step, (w, h), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT))
    return np.stack(frames)


def gray(frame: np.ndarray) -> np.ndarray:
    return cv2.cvtColor(frame, cv2.COLOR_RGB2GRAY)


def opencv_dis(frames: np.ndarray, preset: int, **setters: int) -> np.ndarray:
    dis = cv2.DISOpticalFlow_create(preset)
    for name, value in setters.items():
        getattr(dis, f"set{name}")(value)
    return np.stack([dis.calc(gray(a), gray(b), None) for a, b in pairwise(frames)])


@pytest.mark.parametrize("preset, opencv", [("ultrafast", cv2.DISOPTICAL_FLOW_PRESET_ULTRAFAST),
                                            ("fast", cv2.DISOPTICAL_FLOW_PRESET_FAST),
                                            ("medium", cv2.DISOPTICAL_FLOW_PRESET_MEDIUM)])
def test_dis_presets_are_opencvs(preset, opencv):
    frames = video()
    estimator = dis_flow(preset)
    assert estimator.name == f"dis-{preset}"
    flows = estimator(frames)
    assert flows.shape == (2, H, W, 2) and flows.dtype == np.float32
    np.testing.assert_array_equal(flows, opencv_dis(frames, opencv))


OVERRIDES = {"patch_size": ("PatchSize", 4), "patch_stride": ("PatchStride", 1), "finest_scale": ("FinestScale", 0),
             "gradient_descent_iterations": ("GradientDescentIterations", 50),
             "variational_refinement_iterations": ("VariationalRefinementIterations", 0)}


@pytest.mark.parametrize("option", sorted(OVERRIDES))
def test_each_dis_override_replaces_the_presets_value(option):
    frames = video()
    setter, value = OVERRIDES[option]
    flows = make_flow_estimator("dis", **{option: value})(frames)
    np.testing.assert_array_equal(flows, opencv_dis(frames, cv2.DISOPTICAL_FLOW_PRESET_MEDIUM, **{setter: value}))
    assert not np.array_equal(flows, opencv_dis(frames, cv2.DISOPTICAL_FLOW_PRESET_MEDIUM))  # it matters here


def test_the_default_backend_is_dis_medium():
    assert DEFAULT_FLOW_BACKEND == "dis"
    frames = video()
    estimator = make_flow_estimator()
    assert estimator.name == "dis-medium"
    np.testing.assert_array_equal(estimator(frames), opencv_dis(frames, cv2.DISOPTICAL_FLOW_PRESET_MEDIUM))


@pytest.mark.parametrize("upsample", [2.0, 1.3])
def test_upsampled_flow_is_opencvs_on_resized_frames_resized_back_and_scaled(upsample):
    frames = video()
    big_w, big_h = round(W * upsample), round(H * upsample)  # 112 x 80 and 73 x 52
    big = np.stack([cv2.resize(f, (big_w, big_h), interpolation=cv2.INTER_LINEAR) for f in frames])
    reference = [cv2.resize(f, (W, H), interpolation=cv2.INTER_LINEAR) * [W / big_w, H / big_h]
                 for f in opencv_dis(big, cv2.DISOPTICAL_FLOW_PRESET_MEDIUM)]
    np.testing.assert_allclose(dis_flow(upsample=upsample)(frames), reference, atol=1e-5, rtol=0)


def opencv_farneback(frames, *args) -> np.ndarray:
    return np.stack([cv2.calcOpticalFlowFarneback(gray(a), gray(b), None, *args, 0)
                     for a, b in pairwise(frames)])


def test_farneback_is_opencvs_with_its_usual_parameters_and_with_given_ones():
    frames = video()
    estimator = farneback_flow()
    assert estimator.name == "farneback"
    big = video((512, 520), steps=1)  # OpenCV skips levels under 32 px: 512 px has a 4th, which 3 levels leave out
    np.testing.assert_array_equal(estimator(big), opencv_farneback(big, 0.5, 3, 15, 3, 5, 1.2))
    assert not np.array_equal(estimator(big), opencv_farneback(big, 0.5, 4, 15, 3, 5, 1.2))
    given = {"pyr_scale": 0.6, "levels": 2, "winsize": 9, "iterations": 4, "poly_n": 7, "poly_sigma": 1.5}
    np.testing.assert_array_equal(farneback_flow(**given)(frames), opencv_farneback(frames, *given.values()))
    upsampled = make_flow_estimator("farneback", upsample=2.0)(frames)
    big = np.stack([cv2.resize(f, (2 * W, 2 * H), interpolation=cv2.INTER_LINEAR) for f in frames])
    reference = [cv2.resize(f, (W, H), interpolation=cv2.INTER_LINEAR) / 2
                 for f in opencv_farneback(big, 0.5, 3, 15, 3, 5, 1.2)]
    np.testing.assert_allclose(upsampled, reference, atol=1e-5, rtol=0)


def zoom_flow(size_hw: tuple[int, int], k: tuple[float, float]) -> np.ndarray:
    """(H, W, 2) flow of a zoom about the image centre by (1 + k_u, 1 + k_v): flow = k (p - c), c = (size - 1) / 2."""
    h, w = size_hw
    v, u = np.mgrid[0:h, 0:w].astype(np.float64)
    return np.stack([k[0] * (u - (w - 1) / 2), k[1] * (v - (h - 1) / 2)], -1).astype(np.float32)


def test_resizing_the_flow_of_a_zoom_gives_the_same_zoom_at_the_new_size():
    """With half-pixel centres a zoom about the centre is the same zoom in any resolution (exact when shrinking)."""
    k = (0.1, -0.05)
    for to_hw in [(20, 14), (15, 28)]:
        np.testing.assert_allclose(resize_flow(zoom_flow((H, W), k), to_hw), zoom_flow(to_hw, k), atol=1e-5, rtol=0)
    stack = np.stack([zoom_flow((H, W), k), zoom_flow((H, W), (0.2, 0.3))])
    resized = resize_flow(stack, (20, 28))
    assert resized.shape == (2, 20, 28, 2) and resized.dtype == np.float32
    np.testing.assert_allclose(resized[1], zoom_flow((20, 28), (0.2, 0.3)), atol=1e-5, rtol=0)


def test_resize_flow_to_the_same_size_returns_the_flow_as_float32_without_copying():
    flow = zoom_flow((H, W), (0.1, 0.1))
    assert resize_flow(flow, (H, W)) is flow
    double = flow.astype(np.float64)
    same = resize_flow(double, (H, W))
    assert same.dtype == np.float32 and same.shape == (H, W, 2)
    np.testing.assert_array_equal(same, flow)


def test_rigid_flow_of_a_scene_without_moving_parts_is_zero():
    proj = np.array([[100.0, 0, 31.5, 0], [0, 100.0, 31.5, 0], [0, 0, 1.0, 0]])
    flow = rigid_flow(np.full((8, 9), 2.0), proj, np.full((8, 9), -1), np.eye(3)[None], np.ones((1, 3)))
    assert flow.shape == (8, 9, 2) and flow.dtype == np.float32 and not flow.any()
    labels = np.full((8, 9), -1)
    labels[2, 3] = 0  # one pixel of part 0 moves 0.1 m along z: it goes toward the principal point
    flow = rigid_flow(np.full((8, 9), 2.0), proj, labels, np.eye(3)[None], np.array([[0.0, 0.0, 0.1]]))
    np.testing.assert_allclose(flow[2, 3], (np.array([3.0, 2.0]) - 31.5) * (2.0 / 2.1 - 1), atol=1e-5)
    assert np.count_nonzero(flow.any(-1)) == 1


def test_frames_are_checked_with_messages_naming_the_expected_layout():
    layout = re.escape("flow needs frames of shape (T >= 2, H, W, 3), got ")
    for shape in [(1, 8, 8, 3), (2, 8, 8, 4), (2, 8, 8), (2, 8, 8, 3, 1)]:
        with pytest.raises(ValueError, match=f"^{layout}{re.escape(str(shape))}$"):
            check_frames(np.zeros(shape, np.uint8))
    with pytest.raises(ValueError, match="^flow needs uint8 RGB frames, got float32$"):
        check_frames(np.zeros((2, 8, 8, 3), np.float32))
    strided = np.zeros((2, 8, 16, 3), np.uint8)[:, :, ::2]
    checked = check_frames(strided)
    assert checked.flags.c_contiguous and checked.shape == (2, 8, 8, 3)


@pytest.mark.parametrize("backend", ["dis", "farneback"])
def test_upsample_must_be_positive(backend):
    with pytest.raises(ValueError, match=r"^`upsample` must be positive, got 0$"):
        make_flow_estimator(backend, upsample=0)
    assert make_flow_estimator(backend, upsample=1e-3).name.startswith(backend)


def test_bad_backend_names_and_options_are_refused_with_the_valid_ones():
    with pytest.raises(ValueError, match=r"^unknown flow backend 'gmflow'; valid: dis, farneback, raft, learned$"):
        make_flow_estimator("gmflow")
    with pytest.raises(ValueError, match=re.escape("DIS preset must be one of ['fast', 'medium', 'ultrafast'], "
                                                   "got 'slow'")):
        make_flow_estimator("dis", preset="slow")
    with pytest.raises(ValueError, match=r"^flow backend 'farneback': .*unexpected keyword argument 'patch_size'"):
        make_flow_estimator("farneback", patch_size=4)


# RAFT: torchvision's small network with weights the tests write themselves.


class NotAStateDict:
    """Any pickled Python object other than tensors."""


@pytest.fixture(scope="module")
def raft_files(tmp_path_factory):
    """Two small-RAFT weights files: random (seeded) weights, and weights whose every update adds (0.5, -0.25) px
    at 1/8 resolution (all zero but the flow head's last bias), so N updates give 8 N (0.5, -0.25) px.

    Torch runs on one thread meanwhile: mutmut runs each mutant in a process forked from one whose OpenMP threads
    are gone, and RAFT's large tensors would wait on them forever."""
    import torch
    from torchvision.models.optical_flow import raft_small

    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    folder = tmp_path_factory.mktemp("raft")
    torch.manual_seed(0)
    net = raft_small(weights=None)
    torch.save(net.state_dict(), folder / "random.pt")
    with torch.no_grad():
        for parameter in net.parameters():
            parameter.zero_()
        net.update_block.flow_head.conv2.bias.copy_(torch.tensor([0.5, -0.25]))
    torch.save(net.state_dict(), folder / "constant.pt")
    torch.save({"payload": NotAStateDict()}, folder / "pickle.pt")
    with zipfile.ZipFile(folder / "random.pt") as saved, zipfile.ZipFile(folder / "gpu.pt", "w") as gpu:
        for entry in saved.infolist():  # the same file as written from tensors on the first GPU
            data = saved.read(entry)
            gpu.writestr(entry, data.replace(b"X\x03\x00\x00\x00cpu", b"X\x06\x00\x00\x00cuda:0")
                         if entry.filename.endswith("data.pkl") else data)
    yield folder
    torch.set_num_threads(threads)


def test_raft_is_torchvisions_network_on_its_own_preprocessing(raft_files):
    """At 128 x 128 (no resizing, no padding): frames mapped to [-1, 1] as torchvision's transforms do."""
    import torch
    from torchvision.models.optical_flow import Raft_Small_Weights, raft_small

    frames = video((128, 128), steps=1)
    estimator = make_flow_estimator("raft", weights=raft_files / "random.pt", num_flow_updates=3)
    assert estimator.name == "raft-small"
    net = raft_small(weights=None)
    net.load_state_dict(torch.load(raft_files / "random.pt", weights_only=True))
    img1, img2 = Raft_Small_Weights.DEFAULT.transforms()(*torch.from_numpy(frames).permute(0, 3, 1, 2)[:, None])
    with torch.inference_mode():
        reference = net.eval()(img1, img2, num_flow_updates=3)[-1][0].permute(1, 2, 0).numpy()
    flows = estimator(frames)
    assert np.abs(reference).max() > 0.1  # the untrained network's flow depends on the frames
    np.testing.assert_allclose(flows[0], reference, atol=1e-4, rtol=0)
    # 130 x 133 frames run padded to 136 x 136 with their last rows and columns repeated (NumPy's edge padding).
    odd = video((130, 133), steps=1)
    padded = np.pad(odd, ((0, 0), (0, 6), (0, 3), (0, 0)), mode="edge")
    img1, img2 = Raft_Small_Weights.DEFAULT.transforms()(*torch.from_numpy(padded).permute(0, 3, 1, 2)[:, None])
    with torch.inference_mode():
        reference = net(img1, img2, num_flow_updates=3)[-1][0, :, :130, :133].permute(1, 2, 0).numpy()
    np.testing.assert_allclose(estimator(odd)[0], reference, atol=1e-4, rtol=0)


@pytest.mark.parametrize("size_hw, updates", [((40, 100), None), ((130, 133), 2), ((36, 36), 3), ((80, 100), 1)])
def test_raft_resizes_small_frames_pads_to_eight_and_scales_the_flow_back(raft_files, size_hw, updates):
    """40 x 100 runs at 128 x 320 (the short side to 128), 80 x 100 at 128 x 160; 130 x 133 is padded to 136 x 136
    and cropped back; 36 x 36 runs at 128 x 128. There the flow is 8 N (0.5, -0.25) px (N updates, 12 by default),
    scaled to the frame's pixels."""
    options = {} if updates is None else {"num_flow_updates": updates}
    flows = make_flow_estimator("raft", weights=raft_files / "constant.pt", **options)(video(size_hw, steps=1))
    h, w = size_hw
    run_h, run_w = {(40, 100): (128, 320), (80, 100): (128, 160), (130, 133): (130, 133),
                    (36, 36): (128, 128)}[size_hw]
    expected = 8 * (updates or 12) * np.array([0.5 * w / run_w, -0.25 * h / run_h])
    assert flows.shape == (1, h, w, 2)
    np.testing.assert_allclose(flows[0], np.broadcast_to(expected, (h, w, 2)), atol=1e-5, rtol=0)


def test_raft_with_upsampling_runs_on_the_upsampled_frames(raft_files):
    flows = make_flow_estimator("raft", weights=raft_files / "constant.pt", num_flow_updates=1, upsample=4.0)(
        video((36, 36), steps=1))  # runs at 144 x 144, no resizing inside: 4 px there, 1 px here
    np.testing.assert_allclose(flows[0], np.broadcast_to([1.0, -0.5], (36, 36, 2)), atol=1e-5, rtol=0)


def test_raft_refuses_missing_or_foreign_weights_and_unknown_models(raft_files, tmp_path):
    message = ("the 'raft' flow backend needs `weights`: a local file with torchvision's RAFT state dict "
               "(torchvision.models.optical_flow.Raft_Small_Weights / Raft_Large_Weights); nothing can be downloaded "
               "here. Use the 'dis' backend otherwise.")
    with pytest.raises(ValueError, match=f"^{re.escape(message)}$"):
        make_flow_estimator("raft")
    with pytest.raises(FileNotFoundError, match=f"^RAFT weights file not found: {re.escape(str(tmp_path))}/no.pt$"):
        make_flow_estimator("raft", weights=tmp_path / "no.pt")
    with pytest.raises(ValueError, match="^RAFT model must be 'small' or 'large', got 'medium'$"):
        make_flow_estimator("raft", weights=raft_files / "random.pt", model="medium")
    with pytest.raises(RuntimeError, match="loading state_dict for RAFT"):  # the large network, not the small one
        make_flow_estimator("raft", weights=raft_files / "random.pt", model="large")
    with pytest.raises(pickle.UnpicklingError, match="Weights only load failed"):  # never unpickles code
        make_flow_estimator("raft", weights=raft_files / "pickle.pt")


def test_raft_weights_saved_from_gpu_tensors_load_on_the_cpu(raft_files):
    assert make_flow_estimator("raft", weights=raft_files / "gpu.pt").name == "raft-small"


def test_raft_runs_the_network_and_the_frames_on_the_requested_device(raft_files, monkeypatch):
    """On the meta device (tensors without data; a CPU-only machine has no second device) the network's weights and
    the frames it is called with are both there, and only the copy of the flow back to NumPy fails."""
    import torch
    from torchvision.models import optical_flow

    seen: dict[str, torch.device] = {}
    build = optical_flow.raft_small

    def recording_raft_small(**kwargs):
        net = build(**kwargs)
        forward = net.forward

        def spy(image1, image2, **options):
            seen.update(weights=next(net.parameters()).device, frames=image1.device)
            return forward(image1, image2, **options)

        net.forward = spy
        return net

    monkeypatch.setattr(optical_flow, "raft_small", recording_raft_small)
    estimator = make_flow_estimator("raft", weights=raft_files / "random.pt", num_flow_updates=1, device="meta")
    with pytest.raises(NotImplementedError, match="^Cannot copy out of meta tensor; no data!"):
        estimator(video((128, 128), steps=1))
    assert seen == {"weights": torch.device("meta"), "frames": torch.device("meta")}
