"""The belief grid over target locations: geometry, priors and updates.

The map is a square of side ``size_m`` split into ``n x n`` cells of ``cell_m``; cells are
flattened row-major (index = iy · n + ix) and their centres are ``((ix+½)c, (iy+½)c)``.
A belief is a (n·n,) float32 vector that sums to 1.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp

from avs_jax.sensing.model import non_detection


def cell_centres(n: int, cell_m: float) -> jax.Array:
    """(n·n, 2) float32 cell centres, row-major."""
    c = (jnp.arange(n, dtype=jnp.float32) + 0.5) * cell_m
    xx, yy = jnp.meshgrid(c, c, indexing="xy")
    return jnp.stack([xx.ravel(), yy.ravel()], axis=-1)


def cell_index(points: jax.Array, n: int, cell_m: float) -> tuple[jax.Array, jax.Array]:
    """Flat cell index of (..., 2) points and whether each lies inside the map."""
    ij = jnp.floor(points / cell_m).astype(jnp.int32)
    inside = jnp.all((ij >= 0) & (ij < n), axis=-1)
    ij = jnp.clip(ij, 0, n - 1)
    return ij[..., 1] * n + ij[..., 0], inside


def uniform_prior(n: int) -> jax.Array:
    """(n·n,) float32 uniform belief."""
    return jnp.full((n * n,), 1.0 / (n * n), jnp.float32)


def gaussian_prior(centres: jax.Array, mean: jax.Array, sigma: jax.Array) -> jax.Array:
    """(G,) float32 isotropic Gaussian N(mean, σ²) evaluated at cell centres, normalised."""
    w = jnp.exp(-0.5 * jnp.sum((centres - mean) ** 2, axis=-1) / sigma**2)
    return w / jnp.sum(w)


def normalise(b: jax.Array) -> tuple[jax.Array, jax.Array]:
    """(b / Σb, ok): ok is False when Σb is zero or b is not finite; then b is returned."""
    total = jnp.sum(b)
    ok = jnp.isfinite(total) & (total > 0) & jnp.all(jnp.isfinite(b))
    return jnp.where(ok, b / jnp.where(ok, total, 1.0), b), ok


def negative_update(
    belief: jax.Array,
    pose: jax.Array,
    centres: jax.Array,
    params,
    peak_one: bool = False,
    hidden: jax.Array | None = None,
) -> tuple[jax.Array, jax.Array]:
    """b ← η P(D̄ | s, τ) b after an observation without detection.

    Args:
      belief: (G,) float32.
      pose: (3,) float32 camera state (x, y, φ).
      centres: (G, 2) float32.
      hidden: optional (G,) bool, cells known to be hidden (occlusion-aware update).
    Returns:
      ((G,) float32 updated belief, () bool ok).
    """
    pnd = non_detection(pose, centres, params, peak_one)
    if hidden is not None:
        pnd = jnp.where(hidden, 1.0, pnd)
    return normalise(pnd * belief)


def clear_around(
    belief: jax.Array, centres: jax.Array, point: jax.Array, radius: jax.Array
) -> tuple[jax.Array, jax.Array]:
    """Zero the belief within ``radius`` of a found target's (2,) position, renormalise."""
    far = jnp.sum((centres - point) ** 2, axis=-1) > radius**2
    return normalise(jnp.where(far, belief, 0.0))
