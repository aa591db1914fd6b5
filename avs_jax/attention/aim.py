"""Bottom-up saliency: AIM (Attention based on Information Maximization, Bruce & Tsotsos).

Host-side numpy + OpenCV implementation of the reference procedure in
``shared/aim_reference/README.md``:

1. RGB image in [0, 1] (uint8 is scaled by 1/255), no resizing;
2. response of filter f = sum over channels of the 2-D *correlation* of the channel with the
   filter's slice, valid region only, size (H - p + 1, W - p + 1): computed through the FFT
   (:func:`filter_responses_fft`, equal to the direct ``cv2.filter2D`` correlation of
   :func:`filter_responses` up to float64 rounding and faster: ``bench/aim.py`` times both);
3. each response scaled to [0, 1] (``scaling="per_filter"``, the reference);
4. per filter a histogram of ``bins`` bins, value v in bin round(v * (bins - 1)) (halves round
   up, as MATLAB's ``round``), density p = count / number of pixels;
5. saliency = sum_f -log(p_f(bin of the pixel) + 1e-6);
6. padded back to (H, W) with the map's minimum (top/left border (p - 1) // 2 pixels).

Precision: everything is computed in float64, and the map is returned as float32. Measured on
the three golden Toronto maps (``tests/test_aim.py``): float64 correlations with the float64
``.mat`` basis reproduce the MATLAB maps pixel for pixel before the float32 cast, and with it
1 to 3 pixels of ~348,000 per map are 1 grey level off. Float32 correlations miss the golden
bound (up to 3 grey levels off, < 99.9 % of pixels equal on two of the three maps), and on
this CPU float64 ``cv2.filter2D`` is within ~10 % of float32's speed, so float64 it is. AIM
is sensitive to rounding because a pixel moving into a rare histogram bin changes its -log p
by a lot. For the same reason the basis should be float64 where bit-exact MATLAB parity
matters (``load_basis(path, dtype=np.float64)``): the float32-rounded reference basis gives up
to 3 grey levels of difference on one golden map.

Batched use over many images: :class:`AimPool` (threads; OpenCV and numpy release the GIL).
"""

from __future__ import annotations

import math
import os
from collections.abc import Iterable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from typing import Self

import cv2
import numpy as np

EPS = 1e-6
"""Added to every density before the logarithm (as in the reference AIM)."""

SCALINGS = ("per_filter", "global")
"""Allowed ``scaling`` values of :func:`aim_saliency`."""

CORRELATIONS = ("fft", "direct")
"""Allowed ``correlation`` values: :func:`filter_responses_fft` or :func:`filter_responses`."""

BASIS_MAT_VARIABLE = "B"
BASIS_NPZ_KEY = "basis"


# --------------------------------------------------------------------------------------------
# Basis files
# --------------------------------------------------------------------------------------------


def load_basis(path: str | os.PathLike, dtype: np.dtype | type = np.float32) -> np.ndarray:
    """Load an AIM/ICA filter basis.

    Args:
        path: ``.npz`` with key ``basis`` of shape (n_filters, p, p, 3), or MATLAB ``.mat``
            (v7 or older) with variable ``B`` of shape (n_filters, p * p * 3), each row a filter
            in column-major order (row index fastest, then column, then channel; RGB).
        dtype: floating dtype of the result. float32 by default; use float64 to reproduce the
            MATLAB AIM maps bit for bit from a float64 ``.mat`` basis (see the module docstring).

    Returns:
        (n_filters, p, p, 3) array of ``dtype``, channels R, G, B.

    Raises:
        ValueError: the file is missing or unreadable, lacks the variable/key, or has the wrong
            layout; the message names the file and the problem.
    """
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"basis file {str(path)!r} does not exist (or is not a file)")
    suffix = path.suffix.lower()
    if suffix == ".npz":
        basis = _read_npz_basis(path)
    elif suffix == ".mat":
        basis = _read_mat_basis(path)
    else:
        raise ValueError(
            f"basis file {str(path)!r}: unsupported file type {suffix!r}; allowed: .npz "
            f"(key {BASIS_NPZ_KEY!r}) or .mat (variable {BASIS_MAT_VARIABLE!r})"
        )
    return _check_basis(basis, f"basis in {str(path)!r}").astype(dtype)


def save_basis(path: str | os.PathLike, basis: np.ndarray) -> None:
    """Write ``basis`` (n_filters, p, p, 3) float to a compressed ``.npz`` that
    :func:`load_basis` reads back (key ``basis``, stored as float32)."""
    basis = _check_basis(np.asarray(basis), "basis")
    np.savez_compressed(Path(path), **{BASIS_NPZ_KEY: basis.astype(np.float32)})


def mat_rows_to_basis(rows: np.ndarray, source: str = "B") -> np.ndarray:
    """Reshape MATLAB basis rows (n, p * p * 3), column-major, to (n, p, p, 3) (same dtype).

    Element k of a row is pixel (i, j) of channel c with k = i + p * j + p * p * c.
    """
    rows = np.asarray(rows)
    if rows.ndim != 2:
        raise ValueError(
            f"{source}: expected a 2-D matrix (n_filters, p*p*3); got shape {rows.shape}"
        )
    n, length = rows.shape
    p = math.isqrt(length // 3) if length % 3 == 0 else 0
    if n == 0 or p == 0 or 3 * p * p != length:
        raise ValueError(
            f"{source}: shape {rows.shape} is not a basis layout; each row must hold one "
            f"p x p x 3 filter, i.e. a row length of p*p*3 for an integer p (e.g. 1323 = "
            f"21*21*3), with at least one row"
        )
    # C-order reshape of a column-major row gives axes (channel, column, row).
    return rows.reshape(n, 3, p, p).transpose(0, 3, 2, 1)


NPZ_MAGIC = (b"PK\x03\x04", b"PK\x05\x06")
"""The first four bytes of a zip archive (an .npz): a local file header, or an empty archive."""


def _read_npz_basis(path: Path) -> np.ndarray:
    try:
        with open(path, "rb") as f:
            head = f.read(6)
    except OSError as exc:
        raise ValueError(f"basis file {str(path)!r} cannot be read: {exc.strerror}") from exc
    if head[:6] == b"\x93NUMPY":
        raise ValueError(f"basis file {str(path)!r} is a plain .npy array, not an .npz archive")
    if head[:4] not in NPZ_MAGIC:  # np.load would try it as a pickle and suggest allow_pickle
        raise ValueError(
            f"basis file {str(path)!r} is not an .npz archive (no zip header): the file is "
            "corrupt or of another kind; write one with avs-jax ica train or save_basis"
        )
    try:
        archive = np.load(path, allow_pickle=False)
    except Exception as exc:  # zipfile/OSError: surface them as bad input
        raise ValueError(f"basis file {str(path)!r} could not be read as .npz: {exc}") from exc
    with archive:
        if BASIS_NPZ_KEY not in archive.files:
            raise ValueError(
                f"basis file {str(path)!r} has no key {BASIS_NPZ_KEY!r} "
                f"(keys found: {sorted(archive.files)})"
            )
        try:
            return np.asarray(archive[BASIS_NPZ_KEY])
        except Exception as exc:
            what = (
                "holds Python objects, not numbers (they are never unpickled)"
                if "allow_pickle" in str(exc)
                else "is damaged (the archive is corrupt)"
            )
            raise ValueError(f"basis file {str(path)!r}: key {BASIS_NPZ_KEY!r} {what}") from exc


def _read_mat_basis(path: Path) -> np.ndarray:
    import scipy.io

    try:
        data = scipy.io.loadmat(path)
    except NotImplementedError as exc:
        raise ValueError(
            f"basis file {str(path)!r}: MATLAB v7.3 (HDF5) files are not supported; save it "
            f"with -v7"
        ) from exc
    except Exception as exc:
        raise ValueError(f"basis file {str(path)!r} could not be read as .mat: {exc}") from exc
    if BASIS_MAT_VARIABLE not in data:
        found = sorted(k for k in data if not k.startswith("__"))
        raise ValueError(
            f"basis file {str(path)!r} has no variable {BASIS_MAT_VARIABLE!r} "
            f"(variables found: {found})"
        )
    return mat_rows_to_basis(data[BASIS_MAT_VARIABLE], f"variable B in {str(path)!r}")


def _check_basis(basis: np.ndarray, name: str) -> np.ndarray:
    """Validate an (n, p, p, 3) real, finite basis; returns it unchanged."""
    basis = np.asarray(basis)
    if basis.ndim != 4 or basis.shape[3] != 3 or basis.shape[1] != basis.shape[2]:
        problem = (
            "not 3 channels"
            if basis.ndim == 4 and basis.shape[3] != 3
            else "non-square filters"
            if basis.ndim == 4
            else f"{basis.ndim} dimensions"
        )
        raise ValueError(
            f"{name}: shape {basis.shape} ({problem}); expected (n_filters, p, p, 3): square "
            f"p x p filters with 3 channels (RGB)"
        )
    if min(basis.shape) == 0:
        raise ValueError(f"{name}: shape {basis.shape} is empty; need n_filters >= 1, p >= 1")
    if basis.dtype.kind not in "fiu":
        raise ValueError(f"{name}: dtype {basis.dtype}; expected a real number type (float)")
    if not np.isfinite(basis).all():
        raise ValueError(f"{name}: contains NaN or infinite values; all must be finite")
    return basis


# --------------------------------------------------------------------------------------------
# Input validation
# --------------------------------------------------------------------------------------------


def as_float_image(image: np.ndarray, name: str = "image_rgb") -> np.ndarray:
    """Validate an RGB image and return it as float64 (H, W, 3) in [0, 1].

    Allowed: uint8 (H, W, 3), scaled by 1/255; float (H, W, 3), finite, in [0, 1].
    """
    image = np.asarray(image)
    if image.ndim != 3 or image.shape[2] != 3:
        raise ValueError(f"{name}: shape {image.shape}; expected (H, W, 3) RGB")
    if image.dtype == np.uint8:
        return image.astype(np.float64) / 255.0
    if image.dtype.kind != "f":
        raise ValueError(
            f"{name}: dtype {image.dtype}; allowed: uint8 (0..255) or float (values in [0, 1])"
        )
    image = image.astype(np.float64)
    bad = int(np.count_nonzero(~np.isfinite(image)))
    if bad:
        raise ValueError(
            f"{name}: {bad} NaN or infinite value(s) of {image.size}; allowed: finite floats "
            f"in [0, 1]"
        )
    if image.size == 0:
        return image
    lo, hi = float(image.min()), float(image.max())
    if lo < 0.0 or hi > 1.0:
        raise ValueError(f"{name}: float values span [{lo:g}, {hi:g}]; allowed: [0, 1]")
    return image


def _check_options(bins: int, scaling: str, correlation: str = "fft") -> None:
    if isinstance(bins, bool) or not isinstance(bins, (int, np.integer)) or bins < 2:
        raise ValueError(f"bins: {bins!r}; expected an integer >= 2 (reference: 1000)")
    if scaling not in SCALINGS:
        raise ValueError(f"scaling: {scaling!r}; allowed: {', '.join(map(repr, SCALINGS))}")
    if correlation not in CORRELATIONS:
        allowed = ", ".join(map(repr, CORRELATIONS))
        raise ValueError(f"correlation: {correlation!r}; allowed: {allowed}")


def _check_fits(image_shape: tuple[int, ...], p: int, name: str) -> None:
    if image_shape[0] < p or image_shape[1] < p:
        raise ValueError(
            f"{name}: image of shape {tuple(image_shape)} is smaller than the {p} x {p} basis "
            f"filters; need H >= {p} and W >= {p}"
        )


# --------------------------------------------------------------------------------------------
# The AIM steps (float64 throughout)
# --------------------------------------------------------------------------------------------


def filter_responses(image: np.ndarray, basis: np.ndarray) -> np.ndarray:
    """Valid-region correlations summed over channels.

    Args:
        image: (H, W, 3) float64 RGB.
        basis: (n, p, p, 3) float64 filters, H >= p and W >= p.

    Returns:
        (n, H - p + 1, W - p + 1) float64; element [f, y, x] =
        sum_{i, j, c} basis[f, i, j, c] * image[y + i, x + j, c].
    """
    n, p = basis.shape[0], basis.shape[1]
    h, w = image.shape[0] - p + 1, image.shape[1] - p + 1
    channels = [np.ascontiguousarray(image[:, :, c]) for c in range(3)]
    out = np.empty((n, h, w), dtype=np.float64)
    for f in range(n):
        for c in range(3):
            kernel = np.ascontiguousarray(basis[f, :, :, c])
            # anchor (0, 0): dst[y, x] = sum kernel[i, j] * src[y + i, x + j] (correlation).
            r = cv2.filter2D(
                channels[c], cv2.CV_64F, kernel, anchor=(0, 0), borderType=cv2.BORDER_CONSTANT
            )
            if c == 0:
                out[f] = r[:h, :w]
            else:
                out[f] += r[:h, :w]
    return out


def _dft_size(n: int) -> int:
    """A size >= n that the FFT handles fast (OpenCV's choice of 2^a 3^b 5^c)."""
    return int(cv2.getOptimalDFTSize(n))


_SPECTRA_CACHE: dict[tuple[int, tuple[int, ...], int, int], np.ndarray] = {}
_SPECTRA_CACHE_SIZE = 8


def filter_spectra(basis: np.ndarray, height: int, width: int) -> np.ndarray:
    """Conjugate 2-D spectra of the filters, each channel's slice zero-padded to the DFT size.

    Args:
        basis: (n, p, p, 3) float64 filters.
        height, width: the image size the spectra are for.

    Returns:
        (n, 3, Hd, Wd // 2 + 1) complex128, Hd >= height and Wd >= width fast DFT sizes.
        Cached per basis and image size (a few entries), so repeated calls are free.
    """
    key = (hash(basis.tobytes()), basis.shape, int(height), int(width))
    cached = _SPECTRA_CACHE.get(key)
    if cached is not None:
        return cached
    n, p = basis.shape[0], basis.shape[1]
    padded = np.zeros((n, 3, _dft_size(height), _dft_size(width)), dtype=np.float64)
    padded[:, :, :p, :p] = basis.transpose(0, 3, 1, 2)
    spectra = np.conj(np.fft.rfft2(padded))
    if len(_SPECTRA_CACHE) >= _SPECTRA_CACHE_SIZE:
        _SPECTRA_CACHE.pop(next(iter(_SPECTRA_CACHE)))
    _SPECTRA_CACHE[key] = spectra
    return spectra


def filter_responses_fft(image: np.ndarray, basis: np.ndarray) -> np.ndarray:
    """:func:`filter_responses` through the FFT (``bench/aim.py`` times the two side by side).

    The image is zero-padded to the filters' DFT size and correlated circularly; the valid
    region never wraps, so it equals the direct correlation up to float64 rounding (~1e-14
    relative). Same arguments, shapes and dtypes as :func:`filter_responses`.
    """
    p = basis.shape[1]
    height, width = image.shape[0], image.shape[1]
    spectra = filter_spectra(basis, height, width)
    size = (_dft_size(height), _dft_size(width))
    planes = np.zeros((3, *size), dtype=np.float64)
    planes[:, :height, :width] = image.transpose(2, 0, 1)
    image_spectra = np.fft.rfft2(planes)
    product = spectra[:, 0] * image_spectra[0]
    product += spectra[:, 1] * image_spectra[1]
    product += spectra[:, 2] * image_spectra[2]
    full = np.fft.irfft2(product, s=size)
    return np.ascontiguousarray(full[:, : height - p + 1, : width - p + 1])


def scale_responses(responses: np.ndarray, scaling: str = "per_filter") -> np.ndarray:
    """Scale responses (n, h, w) float64 to [0, 1], in place; returns the same array.

    ``"per_filter"``: each map by its own min and max (the reference AIM).
    ``"global"``: all maps by the common min and max over every filter, so a filter with a weak
    response uses only part of [0, 1] (and of its histogram's bins).
    A constant map (max == min) becomes all zeros.
    """
    if scaling == "per_filter":
        lo = responses.min(axis=(1, 2), keepdims=True)
        span = responses.max(axis=(1, 2), keepdims=True) - lo
    else:
        lo = responses.min(keepdims=True)
        span = responses.max(keepdims=True) - lo
    responses -= lo
    np.divide(responses, span, out=responses, where=span > 0)  # a constant map stays 0
    return responses


def histogram_bins(scaled: np.ndarray, bins: int) -> np.ndarray:
    """Bin index round(v * (bins - 1)) of values in [0, 1], halves rounded up (MATLAB round).

    Args:
        scaled: float64 array of any shape, values in [0, 1].

    Returns:
        intp array of the same shape, values in [0, bins - 1].
    """
    x = scaled * (bins - 1)
    lower = np.floor(x)
    return (lower + ((x - lower) >= 0.5)).astype(np.intp)  # x - floor(x) is exact


def self_information(scaled: np.ndarray, bins: int) -> np.ndarray:
    """Sum over filters of -log(p_f + 1e-6).

    Args:
        scaled: (n, h, w) float64 responses in [0, 1].

    Returns:
        (h, w) float64 self-information; p_f = count of the pixel's bin / (h * w).
    """
    n, npix = scaled.shape[0], scaled[0].size
    idx = histogram_bins(scaled, bins).reshape(n, npix)
    idx += np.arange(n)[:, None] * bins  # one histogram over all filters' bins
    density = np.bincount(idx.ravel(), minlength=n * bins) / npix
    info = -np.log(density + EPS)[idx]
    total = info[0].copy()
    for f in range(1, n):  # summed in filter order, as the reference does
        total += info[f]
    return total.reshape(scaled.shape[1:])


def pad_to_image(info: np.ndarray, p: int, height: int, width: int) -> np.ndarray:
    """Place a valid-region map (H - p + 1, W - p + 1) into (H, W) filled with its minimum.

    The top/left border is (p - 1) // 2 pixels, the bottom/right p // 2 (10 each for p = 21).
    """
    top = (p - 1) // 2
    out = np.full((height, width), info.min(), dtype=info.dtype)
    out[top : top + info.shape[0], top : top + info.shape[1]] = info
    return out


def _saliency(
    image: np.ndarray, basis: np.ndarray, bins: int, scaling: str, correlation: str = "fft"
) -> np.ndarray:
    """AIM on a validated float64 image (H, W, 3) and float64 basis; (H, W) float32."""
    p = basis.shape[1]
    correlate = filter_responses_fft if correlation == "fft" else filter_responses
    responses = scale_responses(correlate(image, basis), scaling)
    info = self_information(responses, bins)
    return pad_to_image(info, p, image.shape[0], image.shape[1]).astype(np.float32)


def aim_saliency(
    image_rgb: np.ndarray,
    basis: np.ndarray,
    bins: int = 1000,
    scaling: str = "per_filter",
    correlation: str = "fft",
) -> np.ndarray:
    """AIM self-information saliency of one RGB image.

    Args:
        image_rgb: (H, W, 3) uint8 (scaled by 1/255) or float in [0, 1], channels R, G, B.
        basis: (n_filters, p, p, 3) filters (e.g. from :func:`load_basis`); used in float64.
        bins: histogram bins per filter (reference: 1000).
        scaling: ``"per_filter"`` (reference: each response scaled by its own min/max) or
            ``"global"`` (all responses scaled by one common min/max).
        correlation: ``"fft"`` (default) or ``"direct"`` (``cv2.filter2D`` per filter and
            channel, the slower reference); equal up to float64 rounding.

    Returns:
        (H, W) float32 saliency (self-information, nats); the border not covered by the valid
        region holds the map's minimum.

    Raises:
        ValueError: bad image (shape, dtype, NaN, range, smaller than the filters), bad basis,
            bins or scaling; the message names the argument, the value seen and what is allowed.
    """
    _check_options(bins, scaling, correlation)
    basis64 = _check_basis(np.asarray(basis), "basis").astype(np.float64)
    image = as_float_image(image_rgb, "image_rgb")
    _check_fits(image.shape, basis64.shape[1], "image_rgb")
    return _saliency(image, basis64, int(bins), scaling, correlation)


def threshold_percentile(saliency: np.ndarray, q: float = 0.95) -> np.ndarray:
    """info': keep the values above the q-quantile of each map, set the others to 0.

    Args:
        saliency: (..., H, W) float maps; the quantile is taken per map over (H, W) with numpy's
            default linear interpolation.
        q: quantile in [0, 1] (the paper's th_AIM = 0.95).

    Returns:
        float32 array of the same shape: saliency where saliency > quantile, else 0.
    """
    s = np.asarray(saliency)
    if s.ndim < 2 or s.shape[-1] == 0 or s.shape[-2] == 0:
        raise ValueError(f"saliency: shape {s.shape}; expected (..., H, W) with H, W >= 1")
    if s.dtype.kind not in "fiu" or not np.isfinite(s).all():
        raise ValueError(f"saliency: dtype {s.dtype}; expected finite real values")
    if isinstance(q, bool) or not isinstance(q, (int, float, np.floating)) or not 0 <= q <= 1:
        raise ValueError(f"q: {q!r}; expected a number in [0, 1] (paper: 0.95)")
    s = s.astype(np.float64)
    thr = np.quantile(s, q, axis=(-2, -1), keepdims=True)
    return np.where(s > thr, s, 0.0).astype(np.float32)


# --------------------------------------------------------------------------------------------
# Batched use
# --------------------------------------------------------------------------------------------


class AimPool:
    """AIM over batches of images on a thread pool.

    numpy's FFTs and large array operations (and ``cv2.filter2D``) release the GIL, so threads
    run in parallel. OpenCV has its own process-wide thread pool; with several workers each
    calling it, that oversubscribes the cores, so during each call this class sets
    ``cv2.setNumThreads`` to ``cv2_threads`` (default: 1 when ``workers > 1``, else OpenCV's
    setting is left alone) and restores the previous value afterwards. That setting is
    process-wide: do not run OpenCV elsewhere concurrently with a call if its thread count
    matters there.

    Results equal per-image :func:`aim_saliency` calls exactly (same code, same float64 order).

    Use as a context manager, or call :meth:`close`, to stop the threads.
    """

    def __init__(
        self,
        basis: np.ndarray,
        *,
        workers: int | None = None,
        bins: int = 1000,
        scaling: str = "per_filter",
        cv2_threads: int | None = None,
        correlation: str = "fft",
    ) -> None:
        """Args:
        basis: (n_filters, p, p, 3) filters.
        workers: threads; default min(4, os.cpu_count()).
        bins, scaling, correlation: as in :func:`aim_saliency`.
        cv2_threads: OpenCV threads during a call (see the class docstring); None = default.
        """
        _check_options(bins, scaling, correlation)
        if workers is None:
            workers = min(4, os.cpu_count() or 1)
        if isinstance(workers, bool) or not isinstance(workers, (int, np.integer)) or workers < 1:
            raise ValueError(f"workers: {workers!r}; expected an integer >= 1")
        if cv2_threads is None and workers > 1:
            cv2_threads = 1
        if cv2_threads is not None and (isinstance(cv2_threads, bool) or cv2_threads < 0):
            raise ValueError(f"cv2_threads: {cv2_threads!r}; expected None or an integer >= 0")
        self.basis = _check_basis(np.asarray(basis), "basis").astype(np.float64)
        self.workers = int(workers)
        self.bins = int(bins)
        self.scaling = scaling
        self.correlation = correlation
        self.cv2_threads = cv2_threads
        self._executor = ThreadPoolExecutor(max_workers=self.workers, thread_name_prefix="aim")

    def _one(self, index: int, image: np.ndarray) -> np.ndarray:
        name = f"images[{index}]"
        image = as_float_image(image, name)
        _check_fits(image.shape, self.basis.shape[1], name)
        return _saliency(image, self.basis, self.bins, self.scaling, self.correlation)

    def __call__(self, images: np.ndarray | Iterable[np.ndarray]) -> np.ndarray:
        """AIM of every image.

        Args:
            images: (B, H, W, 3) uint8 (or float in [0, 1]).

        Returns:
            (B, H, W) float32 saliency maps.
        """
        images = np.asarray(images)
        if images.ndim != 4 or images.shape[3] != 3:
            raise ValueError(f"images: shape {images.shape}; expected (B, H, W, 3) RGB")
        if images.shape[0] == 0:
            return np.zeros(images.shape[:3], dtype=np.float32)
        previous = cv2.getNumThreads()
        if self.cv2_threads is not None:
            cv2.setNumThreads(self.cv2_threads)
        try:
            maps = list(self._executor.map(self._one, range(images.shape[0]), images))
        finally:
            cv2.setNumThreads(previous)
        return np.stack(maps)

    def close(self) -> None:
        """Shut the threads down (waits for running work)."""
        self._executor.shutdown(wait=True)

    def __enter__(self) -> Self:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()
