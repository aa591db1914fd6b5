"""Tests of avs_jax.attention.aim: golden MATLAB maps, a float64 reference, basis files, pool."""

from __future__ import annotations

import time
from decimal import ROUND_HALF_UP, Decimal
from pathlib import Path

import cv2
import numpy as np
import pytest
import scipy.io

from avs_jax.attention.aim import (
    AimPool,
    aim_saliency,
    filter_responses,
    filter_responses_fft,
    load_basis,
    save_basis,
    threshold_percentile,
)

AIM_REFERENCE = Path(__file__).resolve().parents[2] / "shared" / "aim_reference"


@pytest.fixture(scope="module")
def jade_basis() -> np.ndarray:
    """The reference ICA basis (25, 21, 21, 3) float64 (float64 keeps MATLAB parity)."""
    path = AIM_REFERENCE / "21jade950.mat"
    if not path.is_file():
        pytest.skip(f"golden AIM data not available ({path} is absent; outside the project CI)")
    return load_basis(path, dtype=np.float64)


def _read_rgb(path: Path) -> np.ndarray:
    bgr = cv2.imread(str(path), cv2.IMREAD_COLOR)
    assert bgr is not None, path
    return cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)


def _to_8bit(s: np.ndarray) -> np.ndarray:
    s = s.astype(np.float64)
    return np.round(255 * (s - s.min()) / (s.max() - s.min())).astype(np.int64)


@pytest.mark.parametrize("index", [1, 2, 3])
def test_golden_toronto_maps(jade_basis: np.ndarray, index: int) -> None:
    image = _read_rgb(AIM_REFERENCE / f"toronto_{index}.jpg")
    golden = cv2.imread(str(AIM_REFERENCE / f"toronto_{index}_aim.png"), cv2.IMREAD_UNCHANGED)
    assert golden.shape == image.shape[:2]

    start = time.perf_counter()
    saliency = aim_saliency(image, jade_basis)
    seconds = time.perf_counter() - start

    assert saliency.shape == image.shape[:2] and saliency.dtype == np.float32
    diff = np.abs(_to_8bit(saliency) - golden.astype(np.int64))
    exact = float(np.mean(diff == 0))
    print(
        f"toronto_{index}: max |diff| = {diff.max()} grey levels, exactly equal = "
        f"{100 * exact:.4f} % ({int(np.sum(diff != 0))} px differ), {seconds:.2f} s per map"
    )
    assert diff.max() <= 1
    assert exact >= 0.999


# --------------------------------------------------------------------------------------------
# float64 direct reference
# --------------------------------------------------------------------------------------------


def _round_half_up(x: float) -> int:
    return int(Decimal(x).quantize(Decimal(1), rounding=ROUND_HALF_UP))


def _reference_aim(image: np.ndarray, basis: np.ndarray, bins: int, scaling: str) -> np.ndarray:
    """Explicit-loop AIM in float64: image (H, W, 3) in [0, 1], basis (n, p, p, 3)."""
    n, p = basis.shape[:2]
    height, width = image.shape[:2]
    h, w = height - p + 1, width - p + 1
    resp = np.zeros((n, h, w))
    for f in range(n):
        for y in range(h):
            for x in range(w):
                resp[f, y, x] = np.sum(image[y : y + p, x : x + p, :] * basis[f])
    if scaling == "per_filter":
        lo = [resp[f].min() for f in range(n)]
        hi = [resp[f].max() for f in range(n)]
    else:
        lo, hi = [resp.min()] * n, [resp.max()] * n
    info = np.zeros((h, w))
    for f in range(n):
        idx = [
            [
                _round_half_up((resp[f, y, x] - lo[f]) / (hi[f] - lo[f]) * (bins - 1))
                for x in range(w)
            ]
            for y in range(h)
        ]
        counts: dict[int, int] = {}
        for row in idx:
            for b in row:
                counts[b] = counts.get(b, 0) + 1
        for y in range(h):
            for x in range(w):
                info[y, x] += -np.log(counts[idx[y][x]] / (h * w) + 1e-6)
    out = np.full((height, width), info.min())
    top = (p - 1) // 2
    out[top : top + h, top : top + w] = info
    return out


@pytest.mark.parametrize("scaling", ["per_filter", "global"])
@pytest.mark.parametrize("bins", [7, 1000])
def test_matches_float64_reference(scaling: str, bins: int) -> None:
    rng = np.random.default_rng(3)
    image = rng.random((13, 16, 3))
    basis = rng.standard_normal((3, 5, 5, 3))
    expected = _reference_aim(image, basis, bins, scaling)
    got = aim_saliency(image, basis, bins=bins, scaling=scaling)
    assert got.shape == (13, 16) and got.dtype == np.float32
    np.testing.assert_allclose(got, expected, rtol=1e-6, atol=0)


@pytest.mark.parametrize("shape", [(13, 16), (13, 17), (37, 53), (48, 64)])
def test_fft_correlation_equals_direct(shape: tuple[int, int]) -> None:
    """The FFT path (used by AIM) equals the per-filter loop and cv2.filter2D, odd and
    padded DFT sizes included."""
    rng = np.random.default_rng(5)
    image = rng.random((*shape, 3))
    basis = rng.standard_normal((4, 5, 5, 3))
    got = filter_responses_fft(image, basis)
    h, w = shape[0] - 4, shape[1] - 4
    direct = np.array(
        [
            [[np.sum(image[y : y + 5, x : x + 5] * basis[f]) for x in range(w)] for y in range(h)]
            for f in range(4)
        ]
    )
    assert got.shape == (4, h, w) and got.dtype == np.float64
    np.testing.assert_allclose(got, direct, rtol=0, atol=1e-12)
    np.testing.assert_allclose(filter_responses(image, basis), direct, rtol=0, atol=1e-12)
    maps = [aim_saliency(image, basis, bins=7, correlation=c) for c in ("fft", "direct")]
    np.testing.assert_allclose(maps[0], maps[1], rtol=1e-6)
    with pytest.raises(ValueError, match="correlation: 'dft'; allowed: 'fft', 'direct'"):
        aim_saliency(image, basis, correlation="dft")


def test_uint8_is_scaled_by_1_over_255() -> None:
    rng = np.random.default_rng(4)
    image = rng.integers(0, 256, (12, 11, 3), dtype=np.uint8)
    basis = rng.standard_normal((2, 4, 4, 3))
    np.testing.assert_array_equal(
        aim_saliency(image, basis), aim_saliency(image.astype(np.float64) / 255.0, basis)
    )


def test_histogram_bins_round_half_up_exactly() -> None:
    # A 1 x 1 filter picking R: responses are the R values themselves, already spanning [0, 1].
    red = np.array([[0.0, 0.125, 0.3725], [0.625, 0.875, 1.0]])
    image = np.zeros((2, 3, 3))
    image[..., 0] = red
    basis = np.zeros((1, 1, 1, 3))
    basis[0, 0, 0, 0] = 1.0
    # bins = 5: v * 4 = 0, 0.5, 1.49, 2.5, 3.5, 4 -> bins 0, 1, 1, 3, 4, 4 (halves up).
    counts = np.array([[1, 2, 2], [1, 2, 2]])
    expected = -np.log(counts / 6 + 1e-6)
    got = aim_saliency(image, basis, bins=5)
    np.testing.assert_array_equal(got, expected.astype(np.float32))


def test_constant_response_gives_zero_density_term() -> None:
    image = np.full((6, 6, 3), 0.5)
    basis = np.ones((2, 3, 3, 3))
    got = aim_saliency(image, basis)
    np.testing.assert_array_equal(got, np.float32(2 * -np.log(1 + 1e-6)))


def test_threshold_percentile() -> None:
    s = np.arange(100, dtype=np.float32).reshape(10, 10)
    out = threshold_percentile(s, 0.95)  # the 0.95 quantile is 94.05
    assert out.dtype == np.float32
    np.testing.assert_array_equal(out[out > 0], np.arange(95, 100))
    batch = threshold_percentile(np.stack([s, 2 * s]), 0.95)
    np.testing.assert_array_equal(batch[1], 2 * out)
    with pytest.raises(ValueError, match=r"q: 1.5; expected a number in \[0, 1\]"):
        threshold_percentile(s, 1.5)
    with pytest.raises(ValueError, match=r"saliency: shape \(5,\)"):
        threshold_percentile(np.zeros(5), 0.95)


# --------------------------------------------------------------------------------------------
# Basis files
# --------------------------------------------------------------------------------------------


def _column_major_rows(basis: np.ndarray) -> np.ndarray:
    """(n, p, p, 3) → (n, p*p*3) with element k = i + p*j + p*p*c, written out explicitly."""
    n, p = basis.shape[:2]
    rows = np.zeros((n, p * p * 3))
    for f in range(n):
        for c in range(3):
            for j in range(p):
                for i in range(p):
                    rows[f, i + p * j + p * p * c] = basis[f, i, j, c]
    return rows


def test_mat_basis_is_read_column_major(tmp_path: Path) -> None:
    basis = np.random.default_rng(5).standard_normal((4, 3, 3, 3))
    path = tmp_path / "basis.mat"
    scipy.io.savemat(path, {"B": _column_major_rows(basis)})
    loaded64 = load_basis(path, dtype=np.float64)
    np.testing.assert_array_equal(loaded64, basis)
    loaded = load_basis(path)
    assert loaded.dtype == np.float32 and loaded.shape == (4, 3, 3, 3)
    np.testing.assert_array_equal(loaded, basis.astype(np.float32))


def test_npz_basis_round_trip(tmp_path: Path) -> None:
    basis = np.random.default_rng(6).standard_normal((2, 5, 5, 3)).astype(np.float32)
    save_basis(tmp_path / "ours.npz", basis)
    np.testing.assert_array_equal(load_basis(tmp_path / "ours.npz"), basis)
    np.savez(tmp_path / "plain.npz", basis=basis)
    np.testing.assert_array_equal(load_basis(tmp_path / "plain.npz"), basis)


def test_reference_basis_shape(jade_basis: np.ndarray) -> None:
    assert jade_basis.shape == (25, 21, 21, 3) and jade_basis.dtype == np.float64


@pytest.mark.parametrize(
    ("content", "match"),
    [
        ({"B": np.zeros((4, 100))}, r"shape \(4, 100\) is not a basis layout.*p\*p\*3"),
        ({"B": np.zeros((4, 3, 3, 3))}, r"expected a 2-D matrix"),
        ({"W": np.zeros((4, 27))}, r"has no variable 'B' \(variables found: \['W'\]\)"),
    ],
)
def test_bad_mat_basis(tmp_path: Path, content: dict, match: str) -> None:
    path = tmp_path / "bad.mat"
    scipy.io.savemat(path, content)
    with pytest.raises(ValueError, match=match) as info:
        load_basis(path)
    assert "bad.mat" in str(info.value)


@pytest.mark.parametrize(
    ("shape", "match"),
    [((4, 3, 5, 3), "non-square"), ((4, 3, 3, 1), "not 3 channels"), ((27,), "1 dimensions")],
)
def test_bad_npz_basis(tmp_path: Path, shape: tuple[int, ...], match: str) -> None:
    path = tmp_path / "bad.npz"
    np.savez(path, basis=np.zeros(shape))
    with pytest.raises(ValueError, match=match):
        load_basis(path)


def test_missing_or_odd_basis_files(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match=r"basis file '.*nowhere.npz' does not exist"):
        load_basis(tmp_path / "nowhere.npz")
    np.savez(tmp_path / "nokey.npz", filters=np.zeros((1, 3, 3, 3)))
    with pytest.raises(ValueError, match=r"has no key 'basis' \(keys found: \['filters'\]\)"):
        load_basis(tmp_path / "nokey.npz")
    (tmp_path / "basis.txt").write_text("1 2 3")
    with pytest.raises(ValueError, match=r"unsupported file type '.txt'"):
        load_basis(tmp_path / "basis.txt")
    (tmp_path / "broken.npz").write_bytes(b"not an npz file")
    with pytest.raises(ValueError, match=r"broken.npz' is not an .npz archive"):
        load_basis(tmp_path / "broken.npz")
    (tmp_path / "broken.mat").write_bytes(b"not a mat file")
    with pytest.raises(ValueError, match=r"broken.mat' could not be read as .mat"):
        load_basis(tmp_path / "broken.mat")


# --------------------------------------------------------------------------------------------
# Bad images and options
# --------------------------------------------------------------------------------------------

BASIS_5 = np.random.default_rng(7).standard_normal((2, 5, 5, 3))


@pytest.mark.parametrize(
    ("image", "match"),
    [
        (np.zeros((20, 20)), r"image_rgb: shape \(20, 20\); expected \(H, W, 3\)"),
        (np.zeros((20, 20, 4)), r"image_rgb: shape \(20, 20, 4\); expected \(H, W, 3\)"),
        (np.zeros((20, 20, 3), np.int32), r"dtype int32; allowed: uint8 .* or float"),
        (np.zeros((20, 20, 3), bool), r"dtype bool; allowed: uint8"),
        (np.full((20, 20, 3), np.nan), r"1200 NaN or infinite value\(s\) of 1200"),
        (np.full((20, 20, 3), 2.0), r"float values span \[2, 2\]; allowed: \[0, 1\]"),
        (np.zeros((4, 20, 3)), r"shape \(4, 20, 3\) is smaller than the 5 x 5 basis filters"),
    ],
)
def test_bad_images(image: np.ndarray, match: str) -> None:
    with pytest.raises(ValueError, match=match):
        aim_saliency(image, BASIS_5)


def test_bad_options() -> None:
    image = np.zeros((8, 8, 3), np.uint8)
    with pytest.raises(ValueError, match=r"scaling: 'local'; allowed: 'per_filter', 'global'"):
        aim_saliency(image, BASIS_5, scaling="local")
    with pytest.raises(ValueError, match=r"bins: 1; expected an integer >= 2"):
        aim_saliency(image, BASIS_5, bins=1)
    with pytest.raises(ValueError, match=r"basis: shape \(2, 5, 5\)"):
        aim_saliency(image, BASIS_5[..., 0])


# --------------------------------------------------------------------------------------------
# Pool
# --------------------------------------------------------------------------------------------


def test_pool_equals_serial() -> None:
    rng = np.random.default_rng(8)
    images = rng.integers(0, 256, (5, 40, 48, 3), dtype=np.uint8)
    basis = rng.standard_normal((4, 13, 13, 3))  # 13 x 13: OpenCV takes its DFT path
    serial = np.stack([aim_saliency(im, basis) for im in images])
    threads_before = cv2.getNumThreads()
    for workers in (1, 3):
        with AimPool(basis, workers=workers) as pool:
            batched = pool(images)
        assert batched.shape == (5, 40, 48) and batched.dtype == np.float32
        np.testing.assert_array_equal(batched, serial)
        assert cv2.getNumThreads() == threads_before
    with AimPool(basis, workers=2, scaling="global", bins=50) as pool:
        np.testing.assert_array_equal(
            pool(images[:2]),
            np.stack([aim_saliency(im, basis, bins=50, scaling="global") for im in images[:2]]),
        )
        assert pool(images[:0]).shape == (0, 40, 48)
        with pytest.raises(ValueError, match=r"images: shape \(40, 48, 3\); expected \(B, H"):
            pool(images[0])
        with pytest.raises(
            ValueError, match=r"images\[0\]: image of shape \(4, 48, 3\) is smaller"
        ):
            pool(images[:, :4])
    with pytest.raises(ValueError, match=r"workers: 0; expected an integer >= 1"):
        AimPool(basis, workers=0)
