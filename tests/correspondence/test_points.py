"""Points on images against independent references: bilinear sampling against scipy's map_coordinates (exact) and
OpenCV's remap, nearest-pixel sampling against map_coordinates of order 0, warping along an affine flow (which
bilinear sampling reproduces exactly) and across a jump in the flow, uniform mask sampling, the border test at its
margins, and the medoid against scipy's pairwise distances."""

import cv2
import numpy as np
import pytest
from scipy.ndimage import map_coordinates
from scipy.spatial.distance import cdist

from lerobot_videoglue.correspondence.points import bilinear, inside, medoid, nearest, sample_mask, warp


def scipy_bilinear(image: np.ndarray, pixels: np.ndarray) -> np.ndarray:
    """Bilinear samples with the edge replicated outside (order 1, mode 'nearest'), channel by channel."""
    channels = image[..., None] if image.ndim == 2 else image
    coords = [pixels[:, 1], pixels[:, 0]]  # (row, column) = (v, u)
    out = np.stack([map_coordinates(channels[..., c].astype(np.float64), coords, order=1, mode="nearest")
                    for c in range(channels.shape[-1])], -1)
    return out[:, 0] if image.ndim == 2 else out


def probe_pixels(size_hw: tuple[int, int], seed: int = 0) -> np.ndarray:
    """Sub-pixel positions inside and outside an (H, W) image, the four corners and the last row and column."""
    h, w = size_hw
    rng = np.random.default_rng(seed)
    edges = [[0, 0], [w - 1, 0], [0, h - 1], [w - 1, h - 1], [w - 1, 0.3 * (h - 1)], [0.6 * (w - 1), h - 1],
             [w - 1.25, h - 1.75], [w - 1.5, 0.5]]
    return np.concatenate([rng.uniform([-3, -3], [w + 2, h + 2], (300, 2)), np.array(edges, np.float64)])


@pytest.mark.parametrize("shape", [(7, 11), (7, 11, 3), (1, 6), (6, 1), (1, 1, 2), (2, 2)])
def test_bilinear_matches_scipys_map_coordinates_inside_outside_and_on_the_edges(shape):
    image = np.random.default_rng(1).normal(size=shape)
    pixels = probe_pixels(shape[:2])
    values = bilinear(image, pixels)
    assert values.dtype == np.float64 and values.shape == (len(pixels), *shape[2:])
    np.testing.assert_allclose(values, scipy_bilinear(image, pixels), atol=1e-12, rtol=0)


def test_bilinear_weighs_float32_positions_in_double_precision():
    image = np.random.default_rng(8).normal(size=(5, 6))
    pixels = np.array([[1 + 2.0**-20, 2 + 2.0**-21], [3.9999995, 0.5000001]], np.float32)
    np.testing.assert_allclose(bilinear(image, pixels), scipy_bilinear(image, pixels.astype(np.float64)),
                               atol=1e-15, rtol=0)


def test_bilinear_agrees_with_opencvs_remap_on_uint8_images():
    image = np.random.default_rng(2).integers(0, 256, (9, 13, 3), dtype=np.uint8)
    pixels = probe_pixels((9, 13), seed=3)
    map_u, map_v = (pixels[:, i].astype(np.float32)[None] for i in (0, 1))
    reference = cv2.remap(image.astype(np.float32), map_u, map_v, cv2.INTER_LINEAR,
                          borderMode=cv2.BORDER_REPLICATE)[0]
    # remap interpolates on a 1/32-pixel grid: at most 255 / 64 grey levels off.
    np.testing.assert_allclose(bilinear(image, pixels), reference, atol=255 / 64, rtol=0)


def test_warp_moves_points_along_an_affine_flow_exactly():
    h, w = 12, 17
    a, c = np.array([[0.05, -0.1], [0.2, 0.03]]), np.array([1.5, -2.0])
    v, u = np.mgrid[0:h, 0:w]
    flow = np.stack([u, v], -1) @ a.T + c  # (H, W, 2): flow(p) = A p + c, which bilinear sampling reproduces
    rng = np.random.default_rng(4)
    pixels = np.concatenate([rng.uniform(0, [w - 1, h - 1], (200, 2)), [[w - 1, h - 1], [0, 0], [w - 1, 4.5]]])
    np.testing.assert_allclose(warp(flow, pixels), pixels + pixels @ a.T + c, atol=1e-12, rtol=0)
    outside = np.array([[-4.0, 3.0], [w + 5.0, h + 1.0]])  # moved by the flow at the nearest edge point
    np.testing.assert_allclose(warp(flow, outside), outside + np.array([[0.0, 3.0], [w - 1, h - 1]]) @ a.T + c)


@pytest.mark.parametrize("shape", [(7, 11), (7, 11, 2), (1, 6)])
def test_nearest_reads_the_pixel_a_position_falls_in_like_scipys_order_0(shape):
    image = np.random.default_rng(2).normal(size=shape)
    pixels = probe_pixels(shape[:2], seed=3)
    pixels = pixels[(np.abs(pixels % 1 - 0.5) > 1e-6).all(1)]  # none halfway between two pixels (ties round apart)
    channels = image[..., None] if image.ndim == 2 else image
    expected = np.stack([map_coordinates(channels[..., c], [pixels[:, 1], pixels[:, 0]], order=0, mode="nearest")
                         for c in range(channels.shape[-1])], -1)
    np.testing.assert_array_equal(nearest(image, pixels), expected[:, 0] if image.ndim == 2 else expected)


def test_warp_with_nearest_lookup_keeps_each_side_of_a_jump_in_the_flow():
    flow = np.zeros((5, 8, 2))
    flow[:, 4:] = [3.0, -1.0]  # an object (columns 4-7) moving over a still background
    pixels = np.array([[3.4, 2.0], [4.4, 2.0], [3.6, 1.0]])
    np.testing.assert_allclose(warp(flow, pixels, "nearest"), pixels + [[0, 0], [3, -1], [3, -1]])
    blended = warp(flow, pixels)  # bilinear: a motion neither side has
    np.testing.assert_allclose(blended[0], pixels[0] + 0.4 * np.array([3.0, -1.0]))
    with pytest.raises(ValueError, match="lookup must be one of"):
        warp(flow, pixels, "cubic")


def test_sample_mask_draws_mask_pixels_uniformly_with_replacement():
    mask = np.zeros((6, 9), bool)
    pixels_uv = np.array([[7, 1], [2, 4], [0, 5]])
    mask[pixels_uv[:, 1], pixels_uv[:, 0]] = True
    samples = sample_mask(mask, 30000, np.random.default_rng(5), jitter=False)
    assert samples.shape == (30000, 2) and samples.dtype == np.float64
    matches = (samples[:, None, :] == pixels_uv[None]).all(-1)  # (N, 3): which mask pixel (u, v) each sample is
    assert matches.any(1).all()
    np.testing.assert_allclose(matches.mean(0), 1 / 3, atol=0.015)
    np.testing.assert_array_equal(sample_mask(mask, 50, np.random.default_rng(5), jitter=False),
                                  samples[:50])  # one seed, one draw


def test_sample_mask_jitters_each_coordinate_uniformly_within_half_a_pixel_by_default():
    mask = np.zeros((5, 5), bool)
    mask[3, 1] = True  # u = 1, v = 3
    offsets = sample_mask(mask, 20000, np.random.default_rng(6)) - [1.0, 3.0]
    assert (np.abs(offsets) < 0.5).all() and (offsets.min(0) < -0.49).all() and (offsets.max(0) > 0.49).all()
    np.testing.assert_allclose(offsets.mean(0), 0.0, atol=0.01)
    np.testing.assert_allclose(offsets.std(0), np.sqrt(1 / 12), atol=0.01)  # U(-0.5, 0.5) on each axis
    assert abs(np.corrcoef(offsets.T)[0, 1]) < 0.03  # drawn independently per point and axis


def test_sample_mask_refuses_an_empty_mask():
    with pytest.raises(ValueError, match="^the object mask is empty: no object pixels to sample$"):
        sample_mask(np.zeros((4, 4), bool), 10, np.random.default_rng(0))


@pytest.mark.parametrize("margin", [0.0, 4.0])
def test_inside_keeps_points_on_the_margin_and_drops_points_beyond_it(margin):
    h, w, eps = 20, 30, 1e-9
    lo, right, bottom = margin, w - 1 - margin, h - 1 - margin
    on = np.array([[lo, 10], [right, 10], [15, lo], [15, bottom], [lo, bottom], [right, lo]])
    beyond = np.array([[lo - eps, 10], [right + eps, 10], [15, lo - eps], [15, bottom + eps]])
    np.testing.assert_array_equal(inside(on, (h, w), margin), True)
    np.testing.assert_array_equal(inside(beyond, (h, w), margin), False)
    if margin:  # the default margin is 0: the outermost pixel centres are inside
        np.testing.assert_array_equal(inside(np.array([[0.0, 0.0], [w - 1, h - 1]]), (h, w)), True)
        np.testing.assert_array_equal(inside(np.array([[-eps, 10], [w - 1 + eps, 10]]), (h, w)), False)


def test_medoid_minimises_the_summed_distance_to_the_other_points():
    rng = np.random.default_rng(7)
    for _ in range(5):
        points = rng.standard_cauchy((40, 2))  # heavy tails: the medoid differs from the point nearest the mean
        assert medoid(points) == np.argmin(cdist(points, points).sum(1))
    # Summed distances pick the middle point (2, 0); summed squared distances would pick (3, 0), nearest the mean.
    line = np.array([[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [3.0, 0.0], [100.0, 0.0]])
    assert medoid(line) == 2 and np.argmin((cdist(line, line) ** 2).sum(1)) == 3
