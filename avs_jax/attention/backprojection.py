"""Top-down saliency: colour histogram backprojection (Swain & Ballard) in C1C2C3, in JAX.

Pipeline for one image (all functions are jit-able and vmappable, float32):

    rgb (H, W, 3) in [0, 1]  ──c1c2c3──►  (H, W, 3) angles in [0, pi/2]
                             ──color_bins──►  (H, W, 3) int32 bins in [0, bins)
                             ──lookup in the template histogram──►  bp (H, W) in [0, 1]

Colour space: C1 = atan2(R, max(G, B)), C2 = atan2(G, max(R, B)), C3 = atan2(B, max(R, G)).
Black (0 / 0) is defined as 0. Where the two arguments are equal and non-zero the angle is set to
exactly float32(pi/4) so that grey pixels fall in bin ``bins // 2`` on every backend (the bin
edge there is exact; elsewhere the edges tan(k pi / (2 bins)) are irrational, and exhaustively
over all 8-bit (channel, max-of-others) pairs the float32 bins equal float64 ones on CPU).

Template histogram: the joint (bins, bins, bins) count of the template's (masked) pixels,
normalised so that its maximum is 1; bp(x, y) = H(bin(I(x, y))) is then in [0, 1], 1 for the
template's most frequent colour, 0 for colours absent from the template.

Options (defaults: both off):

- ``chromaticity_first``: normalise rgb / (R + G + B) before C1C2C3, as the authors' code does.
  C1C2C3 depends only on ratios of channels, so this changes nothing in exact arithmetic and
  only through float rounding in practice (measured: no 8-bit colour changes bin on CPU).
- ``binarize``: return (bp > 0) as 0/1 float32, as the authors' code does.

Input validation checks shapes (which are static under jit and vmap) before any tracing and
raises ValueError naming the argument, the shape seen and the shape expected.
"""

from __future__ import annotations

from functools import partial

import jax
import jax.numpy as jnp
import numpy as np
from jax import Array

HALF_PI = np.float32(np.pi / 2)
QUARTER_PI = np.float32(np.pi / 4)
DEFAULT_BINS = 64


def _check_rgb_shape(rgb: object, name: str, image: str | None = None) -> tuple[int, ...]:
    """Shape of ``rgb``: (..., 3), or exactly 3-D when ``image`` names the axes ("H, W")."""
    shape = tuple(np.shape(rgb))
    if len(shape) < 1 or shape[-1] != 3 or (image is not None and len(shape) != 3):
        expected = "(..., 3)" if image is None else f"({image}, 3)"
        raise ValueError(f"{name}: shape {shape}; expected {expected} RGB")
    return shape


def _to_float(rgb: Array) -> Array:
    """uint8 (scaled by 1/255) or float → float32, same shape."""
    rgb = jnp.asarray(rgb)
    if rgb.dtype == jnp.uint8:
        return rgb.astype(jnp.float32) / jnp.float32(255.0)
    return rgb.astype(jnp.float32)


def _angle(num: Array, den: Array) -> Array:
    """atan2(num, den) for num, den >= 0, with atan2(0, 0) = 0 and ties exactly pi/4."""
    tie = (num == den) & (den > 0)
    return jnp.where(tie, QUARTER_PI, jnp.arctan2(num, den))


@jax.jit
def _c1c2c3(rgb: Array) -> Array:
    rgb = _to_float(rgb)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return jnp.stack(
        [
            _angle(r, jnp.maximum(g, b)),
            _angle(g, jnp.maximum(r, b)),
            _angle(b, jnp.maximum(r, g)),
        ],
        axis=-1,
    )


@jax.jit
def _chromaticity(rgb: Array) -> Array:
    rgb = _to_float(rgb)
    total = jnp.sum(rgb, axis=-1, keepdims=True)
    positive = total > 0
    return jnp.where(positive, rgb / jnp.where(positive, total, 1.0), 0.0)


@partial(jax.jit, static_argnames="bins")
def _color_bins(c: Array, bins: int) -> Array:
    c = jnp.asarray(c, dtype=jnp.float32)
    # Divide, then multiply (not c * (bins / (pi/2))): keeps pi/4 exactly at bins / 2.
    idx = jnp.floor(c / HALF_PI * jnp.float32(bins))
    return jnp.clip(idx, 0, bins - 1).astype(jnp.int32)


def _flat_bins(rgb: Array, bins: int, chromaticity_first: bool) -> Array:
    """(..., 3) rgb → (...,) int32 index into a flattened (bins**3,) histogram."""
    if chromaticity_first:
        rgb = _chromaticity(rgb)
    idx = _color_bins(_c1c2c3(rgb), bins)
    return (idx[..., 0] * bins + idx[..., 1]) * bins + idx[..., 2]


@partial(jax.jit, static_argnames=("bins", "chromaticity_first"))
def _histogram(rgb: Array, mask: Array | None, bins: int, chromaticity_first: bool) -> Array:
    flat = _flat_bins(rgb, bins, chromaticity_first).ravel()
    if mask is None:
        weights = jnp.ones(flat.shape, dtype=jnp.float32)
    else:
        weights = jnp.asarray(mask).astype(bool).astype(jnp.float32).ravel()
    counts = jnp.zeros(bins**3, dtype=jnp.float32).at[flat].add(weights)
    peak = jnp.max(counts)
    hist = jnp.where(peak > 0, counts / jnp.where(peak > 0, peak, 1.0), 0.0)
    return hist.reshape(bins, bins, bins)


@partial(jax.jit, static_argnames=("chromaticity_first", "binarize"))
def _backproject(rgb: Array, hist: Array, chromaticity_first: bool, binarize: bool) -> Array:
    bins = hist.shape[0]
    flat = _flat_bins(rgb, bins, chromaticity_first)
    bp = jnp.asarray(hist, dtype=jnp.float32).reshape(-1)[flat]
    if binarize:
        return (bp > 0).astype(jnp.float32)
    return bp


def c1c2c3(rgb: Array | np.ndarray) -> Array:
    """C1C2C3 colour angles.

    Args:
        rgb: (..., 3) float in [0, 1] (uint8 is scaled by 1/255), channels R, G, B.

    Returns:
        (..., 3) float32 in [0, pi/2]: atan2(R, max(G, B)), atan2(G, max(R, B)),
        atan2(B, max(R, G)); 0 for black.
    """
    _check_rgb_shape(rgb, "rgb")
    return _c1c2c3(rgb)


def chromaticity(rgb: Array | np.ndarray) -> Array:
    """Chromaticity rgb / (R + G + B); black (sum 0) maps to (0, 0, 0).

    Args:
        rgb: (..., 3) float in [0, 1] (uint8 is scaled by 1/255).

    Returns:
        (..., 3) float32; each non-black pixel sums to 1.
    """
    _check_rgb_shape(rgb, "rgb")
    return _chromaticity(rgb)


def color_bins(c: Array | np.ndarray, bins: int = DEFAULT_BINS) -> Array:
    """Bin index per channel: clip(floor(c / (pi/2) * bins), 0, bins - 1).

    Args:
        c: float angles in [0, pi/2], any shape (typically (..., 3) from :func:`c1c2c3`).
        bins: bins per channel (static Python int in [1, 256]).

    Returns:
        int32 array of the shape of ``c``, values in [0, bins - 1].
    """
    _check_bins(bins)
    return _color_bins(c, int(bins))


def template_histogram(
    template_rgb: Array | np.ndarray,
    mask: Array | np.ndarray | None = None,
    bins: int = DEFAULT_BINS,
    chromaticity_first: bool = False,
) -> Array:
    """Joint C1C2C3 histogram of a template image, normalised to maximum 1.

    Args:
        template_rgb: (h, w, 3) float in [0, 1] or uint8, the target's appearance.
        mask: optional (h, w) bool (or 0/1) selecting the target's pixels; None = all pixels.
        bins: bins per channel (static).
        chromaticity_first: normalise to chromaticity before C1C2C3 (see module docstring).

    Returns:
        (bins, bins, bins) float32, indexed [bin C1, bin C2, bin C3]; counts / max count.

    Raises:
        ValueError: wrong shapes, an empty template, or a mask selecting no pixel (checked
            when the mask is concrete; under tracing an empty mask gives an all-zero histogram).
    """
    _check_bins(bins)
    shape = _check_rgb_shape(template_rgb, "template_rgb", "h, w")
    if shape[0] * shape[1] == 0:
        raise ValueError(f"template_rgb: shape {shape} is empty; need at least one pixel")
    if mask is not None:
        mask_shape = tuple(np.shape(mask))
        if mask_shape != shape[:2]:
            raise ValueError(
                f"mask: shape {mask_shape}; expected {shape[:2]} (the template's height, width)"
            )
        if _is_concrete(mask) and not np.any(np.asarray(mask)):
            raise ValueError("mask: selects no pixel of the template; need at least one")
    return _histogram(template_rgb, mask, int(bins), bool(chromaticity_first))


def backproject(
    image_rgb: Array | np.ndarray,
    hist: Array | np.ndarray,
    chromaticity_first: bool = False,
    binarize: bool = False,
) -> Array:
    """Backproject a template histogram onto an image: bp(x, y) = hist[bin(I(x, y))].

    Args:
        image_rgb: (H, W, 3) float in [0, 1] or uint8.
        hist: (bins, bins, bins) float histogram (from :func:`template_histogram`; values in
            [0, 1]); ``bins`` is taken from its shape.
        chromaticity_first: as used for the histogram (static).
        binarize: return (bp > 0) as 0/1 (static).

    Returns:
        (H, W) float32 in [0, 1].
    """
    _check_rgb_shape(image_rgb, "image_rgb", "H, W")
    hshape = tuple(np.shape(hist))
    if len(hshape) != 3 or len(set(hshape)) != 1 or not 1 <= hshape[0] <= 256:
        raise ValueError(f"hist: shape {hshape}; expected (bins, bins, bins), 1 <= bins <= 256")
    return _backproject(image_rgb, hist, bool(chromaticity_first), bool(binarize))


def _check_bins(bins: int) -> None:
    if isinstance(bins, bool) or not isinstance(bins, (int, np.integer)) or not 1 <= bins <= 256:
        raise ValueError(f"bins: {bins!r}; expected a Python integer in [1, 256] (paper: 64)")


def _is_concrete(x: object) -> bool:
    """True when ``x`` has values on the host side (not a tracer under jit/vmap)."""
    try:
        np.asarray(x)
    except jax.errors.TracerArrayConversionError:
        return False
    return True


__all__ = [
    "DEFAULT_BINS",
    "backproject",
    "c1c2c3",
    "chromaticity",
    "color_bins",
    "template_histogram",
]
