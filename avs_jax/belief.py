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
    range_cutoff: bool = False,
) -> tuple[jax.Array, jax.Array]:
    """b ← η P(D̄ | s, τ) b after an observation without detection.

    With ``range_cutoff`` cells beyond d_max keep P(D̄) = 1 (the detector cannot see them).

    Args:
      belief: (G,) float32.
      pose: (3,) float32 camera state (x, y, φ).
      centres: (G, 2) float32.
      hidden: optional (G,) bool, cells known to be hidden (occlusion-aware update).
    Returns:
      ((G,) float32 updated belief, () bool ok).
    """
    pnd = non_detection(
        pose, centres, params, peak_one, range_cutoff="hard" if range_cutoff else "off"
    )
    if hidden is not None:
        pnd = jnp.where(hidden, 1.0, pnd)
    return normalise(pnd * belief)


def clear_around(
    belief: jax.Array, centres: jax.Array, point: jax.Array, radius: jax.Array
) -> tuple[jax.Array, jax.Array]:
    """Zero the belief within ``radius`` of a found target's (2,) position, renormalise."""
    far = jnp.sum((centres - point) ** 2, axis=-1) > radius**2
    return normalise(jnp.where(far, belief, 0.0))


def project_saliency(
    saliency: jax.Array,
    points: jax.Array,
    geom: jax.Array,
    floor_id: int,
    n: int,
    cell_m: float,
    how: str = "auto",
) -> jax.Array:
    """P(τ | f) before normalisation: saliency summed into the cell under each 3-D hit.

    Pixels with f > 0 are back-projected through their depth; floor hits and misses are
    dropped ("summing the columns" of the 3-D occupancy).

    ``how`` (static): ``"scatter"``, a scatter-add, whose order of addition XLA leaves open
    (a GPU adds a crowded cell's pixels in whatever order its threads arrive, so runs may
    differ in the last bits); ``"matmul"``, the (n, H·W) @ (H·W, n) product of the pixels'
    weighted one-hot rows and one-hot columns, which adds in one order on every run (in full
    float32: at JAX's default precision an H100 multiplies float32 in TF32, which would round
    each weight to 11 significant bits);
    ``"auto"``, the scatter where the computation is lowered for a CPU (which adds in index
    order, so it repeats, and is the fastest there) and the product on any other platform
    (``jax.lax.platform_dependent``).

    Args:
      saliency: (H, W) float32 f >= 0; points: (H, W, 3) float32 world hits;
      geom: (H, W) int32 hit geom (-1 on a miss).
    Returns:
      (n·n,) float32 stimulus mass per cell.
    """
    idx, weight = saliency_weights(saliency, points, geom, floor_id, n, cell_m)

    def scatter(idx: jax.Array, weight: jax.Array) -> jax.Array:
        return jnp.zeros(n * n, jnp.float32).at[idx].add(weight)

    def matmul(idx: jax.Array, weight: jax.Array) -> jax.Array:
        rows = jax.nn.one_hot(idx // n, n, dtype=jnp.float32) * weight[:, None]
        columns = jax.nn.one_hot(idx % n, n, dtype=jnp.float32)
        return jnp.matmul(rows.T, columns, precision=jax.lax.Precision.HIGHEST).reshape(n * n)

    if how == "scatter":
        return scatter(idx, weight)
    if how == "matmul":
        return matmul(idx, weight)
    if how == "auto":
        return jax.lax.platform_dependent(idx, weight, cpu=scatter, default=matmul)
    raise ValueError(f"how = {how!r}: allowed 'auto', 'scatter' or 'matmul'")


def saliency_weights(
    saliency: jax.Array,
    points: jax.Array,
    geom: jax.Array,
    floor_id: int,
    n: int,
    cell_m: float,
) -> tuple[jax.Array, jax.Array]:
    """What :func:`project_saliency` sums: each pixel's cell and its weight, f where it hit
    something other than the floor inside the map and 0 elsewhere.

    Returns:
      ((H·W,) int32 flat cell index, (H·W,) float32 weight).
    """
    keep = (saliency > 0) & (geom >= 0) & (geom != floor_id)
    idx, inside = cell_index(points[..., :2].reshape(-1, 2), n, cell_m)
    return idx, jnp.where(keep.reshape(-1) & inside, saliency.reshape(-1), 0.0)


def inhibit(
    inhibition: jax.Array,
    stimulus: jax.Array,
    pose: jax.Array,
    centres: jax.Array,
    d_max: jax.Array,
    d_min: jax.Array,
) -> jax.Array:
    """I ← I · clip(½ ‖s − τ‖ / (d_max − d_min), 0, 1) on cells with stimulus (paper eq. 11).

    Args:
      inhibition, stimulus: (G,) float32; pose: (3,); centres: (G, 2).
    """
    d = jnp.linalg.norm(centres - pose[:2], axis=-1)
    factor = jnp.clip(0.5 * d / (d_max - d_min), 0.0, 1.0)
    return jnp.where(stimulus > 0, inhibition * factor, inhibition)


def fuse_stimulus(
    belief: jax.Array,
    stimulus: jax.Array,
    inhibition: jax.Array,
    epsilon: jax.Array,
    norm: str = "after_inhibition",
) -> tuple[jax.Array, jax.Array]:
    """b ← η((1 − ε) b + ε b_stim); the belief is unchanged when P(τ|f) · I is empty.

    ``norm`` (static): ``"after_inhibition"``, b_stim = η(P(τ|f) · I) (the paper's belief
    section), so the inhibition only ranks the stimulus's cells against each other and a lone
    stimulus cell gets the whole ε share however inhibited; ``"before_inhibition"``, b_stim =
    η(P(τ|f)) · I (its overview equation, ε P(τ|f) I + (1 − ε) b), so an inhibited stimulus
    also weighs less against the belief.

    Args:
      belief, stimulus, inhibition: (G,) float32; epsilon: () float32.
    Returns ((G,) float32 belief, () bool ok).
    """
    weighted = stimulus * inhibition
    has = jnp.sum(weighted) > 0
    mass = jnp.sum(weighted if norm == "after_inhibition" else stimulus)
    b_stim = weighted / jnp.where(has, mass, 1.0)
    fused, ok = normalise((1.0 - epsilon) * belief + epsilon * b_stim)
    return jnp.where(has, fused, belief), ok | ~has


def hidden_cells(
    horizon_range: jax.Array, pose: jax.Array, centres: jax.Array, fov: float, cell_m: float
) -> jax.Array:
    """Cells behind what the camera's horizon row saw: (G,) bool.

    A cell inside the horizontal field of view is hidden when the ray of its image column at
    camera height hit something more than half a cell nearer than the cell's centre.

    Args:
      horizon_range: (W,) float32 ray lengths of the image's middle row (inf on a miss).
      pose: (3,) camera pose; centres: (G, 2); fov: horizontal field of view (rad).
    """
    width = horizon_range.shape[0]
    f = (width / 2) / jnp.tan(fov / 2)
    delta = centres - pose[:2]
    d = jnp.linalg.norm(delta, axis=-1)
    theta = jnp.arctan2(delta[:, 1], delta[:, 0]) - pose[2]
    theta = (theta + jnp.pi) % (2 * jnp.pi) - jnp.pi
    in_view = jnp.abs(theta) < fov / 2
    col = jnp.clip(
        jnp.floor(width / 2 - jnp.tan(jnp.where(in_view, theta, 0.0)) * f), 0, width - 1
    ).astype(jnp.int32)
    return in_view & (d > horizon_range[col] + 0.5 * cell_m)
