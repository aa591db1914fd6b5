"""Tests of avs_jax.attention.backprojection against numpy float64 and OpenCV references."""

from __future__ import annotations

from functools import partial

import cv2
import jax
import jax.numpy as jnp
import numpy as np
import pytest

from avs_jax.attention.backprojection import (
    backproject,
    c1c2c3,
    chromaticity,
    color_bins,
    template_histogram,
)

BINS = 64


def _c1c2c3_ref(rgb: np.ndarray) -> np.ndarray:
    """float64 C1C2C3 of (..., 3) rgb in [0, 1]."""
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return np.stack(
        [
            np.arctan2(r, np.maximum(g, b)),
            np.arctan2(g, np.maximum(r, b)),
            np.arctan2(b, np.maximum(r, g)),
        ],
        axis=-1,
    )


def _bins_ref(c: np.ndarray, bins: int = BINS) -> np.ndarray:
    return np.clip(np.floor(c / (np.pi / 2) * bins), 0, bins - 1).astype(np.int64)


def _scene(seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """A uint8 image (32, 40, 3) with grey, black and saturated pixels, and a template cut
    from it (12 x 12) so that many image colours occur in the template."""
    rng = np.random.default_rng(seed)
    image = rng.integers(0, 256, (32, 40, 3), dtype=np.uint8)
    image[0, :8] = np.arange(8)[:, None] * 30  # greys, black first
    image[1, :3] = [[255, 0, 0], [0, 255, 0], [0, 0, 0]]
    image[20:, 30:] = image[5:17, 8:18]  # repeated colours
    template = image[4:16, 6:18].copy()
    return image, template


def test_c1c2c3_matches_float64_reference() -> None:
    rgb = np.random.default_rng(1).random((50, 60, 3))
    rgb[0, 0] = 0.0
    rgb[0, 1] = 0.3
    got = np.asarray(c1c2c3(rgb))
    assert got.dtype == np.float32 and got.shape == rgb.shape
    np.testing.assert_allclose(got, _c1c2c3_ref(rgb), rtol=0, atol=1e-6)
    assert got[0, 0].tolist() == [0.0, 0.0, 0.0]  # black
    assert got[0, 1].tolist() == [np.float32(np.pi / 4)] * 3  # grey: ties exactly pi/4
    assert got.min() >= 0 and got.max() <= np.float32(np.pi / 2)


def test_bins_equal_float64_on_every_8bit_pair() -> None:
    # C1 depends on (R, max(G, B)) only: R = i, G = j, B = 0 covers every 8-bit pair, and
    # C2 = atan2(j, i) the swapped one.
    i, j = np.meshgrid(np.arange(256), np.arange(256), indexing="ij")
    rgb8 = np.stack([i, j, np.zeros_like(i)], axis=-1).astype(np.uint8)
    got = np.asarray(color_bins(c1c2c3(rgb8), BINS))
    expected = _bins_ref(_c1c2c3_ref(rgb8 / 255.0))
    np.testing.assert_array_equal(got, expected)
    assert got.dtype == np.int32
    assert got[128, 128, 0] == BINS // 2 and got[255, 0, 0] == BINS - 1


def _template_hist_ref(template: np.ndarray, mask: np.ndarray | None) -> np.ndarray:
    idx = _bins_ref(_c1c2c3_ref(template / 255.0))
    counts = np.zeros((BINS,) * 3)
    for y in range(template.shape[0]):
        for x in range(template.shape[1]):
            if mask is None or mask[y, x]:
                counts[tuple(idx[y, x])] += 1
    return counts / counts.max()


@pytest.mark.parametrize("use_mask", [False, True])
def test_backproject_matches_float64_reference(use_mask: bool) -> None:
    image, template = _scene()
    mask = np.random.default_rng(2).random(template.shape[:2]) < 0.6 if use_mask else None
    hist = np.asarray(template_histogram(template, mask))
    hist_ref = _template_hist_ref(template, mask)
    assert hist.shape == (BINS,) * 3 and hist.dtype == np.float32 and hist.max() == 1.0
    np.testing.assert_array_equal(hist > 0, hist_ref > 0)
    np.testing.assert_allclose(hist, hist_ref, rtol=1e-6, atol=0)

    bp = np.asarray(backproject(image, hist))
    idx = _bins_ref(_c1c2c3_ref(image / 255.0))
    bp_ref = hist_ref[idx[..., 0], idx[..., 1], idx[..., 2]]
    assert bp.shape == image.shape[:2] and bp.dtype == np.float32
    assert bp.min() >= 0 and bp.max() <= 1 and (bp > 0).mean() > 0.1
    np.testing.assert_allclose(bp, bp_ref, rtol=1e-6, atol=0)
    # uint8 input is the float image / 255.
    np.testing.assert_array_equal(
        bp, np.asarray(backproject(jnp.asarray(image, jnp.float32) / 255.0, hist))
    )


def to_bins(rgb: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint8 rgb → (H, W, 3) uint8 C1C2C3 bin indices (our binning)."""
    return np.asarray(color_bins(c1c2c3(rgb), BINS)).astype(np.uint8)


@pytest.mark.parametrize("use_mask", [False, True])
def test_matches_opencv_calchist_and_calcbackproject(use_mask: bool) -> None:
    image, template = _scene(seed=3)
    mask = np.random.default_rng(4).random(template.shape[:2]) < 0.5 if use_mask else None
    ranges = [0, BINS] * 3
    cv_mask = None if mask is None else mask.astype(np.uint8)
    counts = cv2.calcHist([to_bins(template)], [0, 1, 2], cv_mask, [BINS] * 3, ranges)

    hist = np.asarray(template_histogram(template, mask))
    np.testing.assert_array_equal(hist, counts / counts.max())

    # counts <= 144 fit uint8, so OpenCV's backprojection (saturated to uint8) is the count.
    # wrap_channels=False: pass the 3-D histogram as a 3-D Mat, not 64 x 64 with 64 channels.
    cv_hist = cv2.Mat(counts, wrap_channels=False)
    cv_bp = cv2.calcBackProject([to_bins(image)], [0, 1, 2], cv_hist, ranges, scale=1)
    assert cv_bp.max() > 0
    bp = np.asarray(backproject(image, hist))
    np.testing.assert_array_equal(np.rint(bp * counts.max()).astype(np.uint8), cv_bp)


def test_chromaticity() -> None:
    rgb = np.random.default_rng(5).random((10, 10, 3)).astype(np.float32)
    rgb[0, 0] = 0
    chroma = np.asarray(chromaticity(rgb))
    assert chroma.dtype == np.float32
    np.testing.assert_array_equal(chroma[0, 0], 0)
    np.testing.assert_allclose(chroma.reshape(-1, 3)[1:].sum(-1), 1, rtol=1e-6)
    np.testing.assert_allclose(chroma, rgb / np.maximum(rgb.sum(-1, keepdims=True), 1e-30), 1e-6)


def test_chromaticity_first_changes_no_bin_on_8bit_images() -> None:
    # C1C2C3 is scale invariant; documented: chromaticity first changes bins only by rounding.
    image, template = _scene(seed=6)
    big = np.random.default_rng(7).integers(0, 256, (128, 128, 3), dtype=np.uint8)
    for rgb in (image, big):
        np.testing.assert_array_equal(
            np.asarray(color_bins(c1c2c3(chromaticity(rgb)))),
            np.asarray(color_bins(c1c2c3(rgb))),
        )
    hist = template_histogram(template, chromaticity_first=True)
    np.testing.assert_array_equal(np.asarray(hist), np.asarray(template_histogram(template)))
    np.testing.assert_array_equal(
        np.asarray(backproject(image, hist, chromaticity_first=True)),
        np.asarray(backproject(image, hist)),
    )


def test_binarize() -> None:
    image, template = _scene(seed=8)
    hist = template_histogram(template)
    bp = np.asarray(backproject(image, hist))
    binary = np.asarray(backproject(image, hist, binarize=True))
    assert binary.dtype == np.float32 and set(np.unique(binary)) == {0.0, 1.0}
    np.testing.assert_array_equal(binary, (bp > 0).astype(np.float32))


def test_bad_inputs() -> None:
    image, template = _scene()
    hist = template_histogram(template)
    with pytest.raises(ValueError, match=r"template_rgb: shape \(0, 5, 3\) is empty"):
        template_histogram(np.zeros((0, 5, 3)))
    with pytest.raises(ValueError, match=r"mask: selects no pixel"):
        template_histogram(template, np.zeros(template.shape[:2], bool))
    with pytest.raises(ValueError, match=r"mask: shape \(3, 3\); expected \(12, 12\)"):
        template_histogram(template, np.ones((3, 3), bool))
    with pytest.raises(ValueError, match=r"template_rgb: shape \(12, 12\); expected \(h, w, 3\)"):
        template_histogram(template[..., 0])
    with pytest.raises(ValueError, match=r"bins: 0; expected a Python integer in \[1, 256\]"):
        template_histogram(template, bins=0)
    with pytest.raises(ValueError, match=r"image_rgb: shape \(32, 40, 4\); expected \(H, W, 3\)"):
        backproject(np.zeros((32, 40, 4)), hist)
    with pytest.raises(ValueError, match=r"hist: shape \(64, 64\); expected \(bins, bins, bins\)"):
        backproject(image, hist[0])
    with pytest.raises(ValueError, match=r"hist: shape \(64, 64, 32\)"):
        backproject(image, hist[..., :32])
    with pytest.raises(ValueError, match=r"image_rgb: shape \(4, 32, 40, 3\)"):
        jax.jit(backproject)(np.zeros((4, 32, 40, 3)), hist)  # raised while tracing


def test_jit_and_vmap_equal_per_image_calls() -> None:
    rng = np.random.default_rng(9)
    images = rng.integers(0, 256, (4, 24, 20, 3), dtype=np.uint8)
    template = images[0, :10, :10]
    hist = template_histogram(template)
    for binarize in (False, True):
        fn = partial(backproject, binarize=binarize)
        batched = jax.jit(jax.vmap(fn, in_axes=(0, None)))(images, hist)
        assert batched.shape == (4, 24, 20) and batched.dtype == jnp.float32
        single = np.stack([np.asarray(fn(im, hist)) for im in images])
        np.testing.assert_array_equal(np.asarray(batched), single)
    floats = images.astype(np.float32) / 255
    np.testing.assert_array_equal(np.asarray(jax.jit(c1c2c3)(floats)), np.asarray(c1c2c3(floats)))
    # The histogram under jit + vmap with a traced mask (the empty-mask check is host-only).
    masks = rng.random((4, 10, 10)) < 0.5
    hists = jax.jit(jax.vmap(template_histogram, in_axes=(None, 0)))(template, masks)
    for k in range(4):
        np.testing.assert_array_equal(
            np.asarray(hists[k]), np.asarray(template_histogram(template, masks[k]))
        )
