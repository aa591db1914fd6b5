"""Line of sight over the navigation map, for the planner's occlusion-aware J.

With ``belief.occlusion_aware`` the belief keeps cells the camera could not see. J must then
not count on seeing them either (``planner.occlusion_aware``), or it keeps choosing views of
walls. J's view model: a
belief cell is visible from a point when the segment from the point to the cell's centre,
stopped half a belief cell short (as :func:`avs_jax.belief.hidden_cells` allows), crosses no
occupied navigation cell. Unknown cells are transparent, and occupied cells are dilated by
one cell so that no sample steps over a wall. The map comes from the laser at its scan
height, so J is blind also behind furniture the camera looks over: it may expect to see
less than the camera does, not more.

Marching every segment inside the optimiser would cost hundreds of samples per cell and
iterate, so each decision tabulates visibility once on a lattice of points around the robot
(:func:`view_table`), and J reads the table bilinearly at its planned poses
(:func:`visible_from`), which also smooths the shadow edges over a lattice step and gives J
a gradient there.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import jax
import jax.numpy as jnp

from avs_jax.config import Static
from avs_jax.grids import bilinear
from avs_jax.navigation.costmap import cell_of

LATTICE_M = 0.25
"""Spacing of the view table's lattice of points."""
SAMPLES = 32
"""Samples per segment, spread evenly over it: 0.08 m apart for a cell at d_max = 3 m."""
SKIP_M = 0.2
"""Samples nearer than this to the viewpoint are skipped: the robot's centre keeps at least
its radius less a cell (0.2 m at the defaults) from what it can hit."""


class ViewTable(NamedTuple):
    """Visibility of every belief cell from a square lattice of points around the robot.

    corner: (2,) float32, the lattice's lower-left corner, half a lattice step before its
    first point; table: (L, L, G) float32 in {0, 1}, indexed [iy, ix, cell].
    """

    corner: jax.Array
    table: jax.Array


def lattice_side(static: Static) -> int:
    """Points a side of the view lattice: it covers every pose a plan can reach (horizon x
    step_max from the robot) plus a step, so the bilinear read never clamps inside."""
    reach = static.horizon * static.step_max_m
    return 2 * math.ceil(reach / LATTICE_M) + 3


def opaque_cells(log_odds: jax.Array) -> jax.Array:
    """(S, S) bool: occupied navigation cells (log-odds > 0) dilated by one cell (3 x 3)."""
    occupied = jnp.pad(log_odds > 0, 1)
    size = log_odds.shape[0]
    out = jnp.zeros(log_odds.shape, bool)
    for dy in range(3):
        for dx in range(3):
            out |= occupied[dy : dy + size, dx : dx + size]
    return out


def line_of_sight(
    opaque: jax.Array, origins: jax.Array, centres: jax.Array, static: Static
) -> jax.Array:
    """(P, G) float32, 1 where cell g's centre is visible from point p, else 0.

    Args:
      opaque: (S, S) bool navigation cells that block the view, [iy, ix].
      origins: (P, 2) float32 viewpoints; centres: (G, 2) float32 belief-cell centres.
    """
    delta = centres[None, :, :] - origins[:, None, :]
    d = jnp.sqrt(jnp.sum(delta**2, axis=-1))
    stop = d - 0.5 * static.cell_m

    def sample(visible, k):
        t = (k + 0.5) / SAMPLES
        r = t * stop
        xy = origins[:, None, :] + (r / jnp.maximum(d, 1e-6))[..., None] * delta
        ij, inside = cell_of(xy, static)
        blocked = opaque[ij[..., 0], ij[..., 1]] & inside & (r >= SKIP_M)
        return visible & ~blocked, None

    start = jnp.ones(d.shape, bool)
    visible = jax.lax.scan(sample, start, jnp.arange(SAMPLES, dtype=jnp.float32))[0]
    return visible.astype(jnp.float32)


def view_table(
    log_odds: jax.Array, position: jax.Array, centres: jax.Array, static: Static
) -> ViewTable:
    """The :class:`ViewTable` around the robot's (2,) ``position`` over the (S, S) log-odds."""
    side = lattice_side(static)
    half = (side - 1) // 2
    offsets = (jnp.arange(side, dtype=jnp.float32) - half) * LATTICE_M
    xx, yy = jnp.meshgrid(offsets, offsets, indexing="xy")
    points = position + jnp.stack([xx.ravel(), yy.ravel()], axis=-1)
    visible = line_of_sight(opaque_cells(log_odds), points, centres, static)
    corner = position - (half + 0.5) * LATTICE_M
    return ViewTable(corner, visible.reshape(side, side, -1))


def visible_from(view: ViewTable, xy: jax.Array) -> jax.Array:
    """(G,) float32 visibility of every cell from a (2,) point, bilinear in the lattice
    (clamped at its edges); differentiable in ``xy``."""
    return bilinear(view.table, xy - view.corner, LATTICE_M)
