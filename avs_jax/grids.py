"""Sampling of square cell grids (belief, navigation and view grids share the convention:
indexed [iy, ix], the centre of cell (ix, iy) at ((ix + ½) c, (iy + ½) c) from the grid's
corner)."""

from __future__ import annotations

import jax
import jax.numpy as jnp


def bilinear(grid: jax.Array, xy: jax.Array, cell_m: float | jax.Array) -> jax.Array:
    """Bilinear interpolation of an (n, n, *rest) grid at (..., 2) points measured from its
    corner, clamped at the edges: -> (..., *rest), the grid's dtype promoted to float."""
    n = grid.shape[0]
    g = jnp.clip(xy / cell_m - 0.5, 0.0, n - 1.0)
    i0 = jnp.clip(jnp.floor(g).astype(jnp.int32), 0, n - 2)
    f = g - i0
    x0, y0 = i0[..., 0], i0[..., 1]
    rest = (None,) * (grid.ndim - 2)
    fx, fy = f[..., 0][(..., *rest)], f[..., 1][(..., *rest)]
    v00, v10 = grid[y0, x0], grid[y0, x0 + 1]
    v01, v11 = grid[y0 + 1, x0], grid[y0 + 1, x0 + 1]
    return (v00 * (1 - fx) + v10 * fx) * (1 - fy) + (v01 * (1 - fx) + v11 * fx) * fy
