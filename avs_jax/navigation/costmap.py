"""The navigation map: log-odds occupancy from laser scans, and its inflation.

The map covers the square world with ``nav_side`` x ``nav_side`` cells of ``nav.cell_m``,
indexed [iy, ix] like the belief grid (cell centres at ((ix + ½) c, (iy + ½) c)). Each scan
lowers the log-odds of the cells its beams crossed and raises those of the cells they hit
(costmap ray tracing, done per cell: a cell is crossed by the beam nearest its bearing when
it lies more than a cell short of that beam's range). With two scan planes a cell is hit
when either plane hits it and crossed only when both cross it, so the upper laser passing
over a low obstacle does not erase what the lower one saw (a column is free only if it is
free at every height, as in a voxel layer). A cell is occupied when its log-odds is above 0
and unknown while it is exactly 0.

A stall (the robot pushing without moving: something below the scan plane) pins cells
occupied for the rest of the trial (``nav.bumper``), as a bumper layer does; scans leave them
alone. ``nav.bumper_marks`` says which: ``"arc"``, an arc just ahead of the robot, or
``"contact"``, where short probes below the scan plane touch what stopped it (the arc where
none does).

Inflation turns occupancy into a cost in [0, 1] from the distance to the nearest occupied
cell: 1 within the lethal radius (robot radius plus ``nav.inflation_m``), falling as a
square to 0 at ``nav.cost_radius_m``. The robot's centre may not enter cells nearer than
its radius less one cell to an occupied cell (a cell centre can lie up to about a cell from
the surface it marks), nor unknown cells unless ``nav.unknown_free``.
"""

from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from avs_jax.config import Params, Static
from avs_jax.navigation.scan import Scan, beam_angles

LOG_ODDS_HIT = 2.0
LOG_ODDS_FREE = -0.4
LOG_ODDS_MIN = -2.0
LOG_ODDS_MAX = 4.0
"""Per scan, a hit adds 2 and a crossing takes 0.4, within [-2, 4]: one hit outweighs five
crossings, so a beam grazing an obstacle's corner cell does not erase it at once."""
LOG_ODDS_BUMPED = 8.0
"""A bumped cell: where a stalled robot's front met something the laser does not see (below
the scan plane). It is occupied for the rest of the trial, above every value a scan can give
and left alone by later scans (a bumper layer)."""
BUMPER_ARC_RAD = np.pi / 4
BUMPER_POINTS = 9
"""A stall marks 9 points over ±45° ahead of the robot, half a cell beyond its radius."""
PASSABLE_SLACK_M = 1e-4
"""Float32 slack of the passability threshold (a clearance of exactly that many cells passes)."""
HIT_DEPTH_M = 0.02
"""A hit point is moved this far along its beam, into the surface, before it is binned."""


class Costmap(NamedTuple):
    """The inflated map of one world, each (S, S) over the navigation cells.

    clearance_m: float32 distance from the cell's centre to the nearest occupied cell's
    centre (capped at ``nav_cost_cells`` cells); cost: float32 in [0, 1], the traversal cost;
    goal_cost: float32 in [0, 1], the planner's penalty on goal poses: 1 in the lethal zone,
    falling as a square to 0 over ``nav.goal_band_m`` beyond it (only poses the robot cannot
    stand at are discouraged; the stack routes around the rest); passable: bool, cells the
    robot's centre may occupy.
    """

    clearance_m: jax.Array
    cost: jax.Array
    goal_cost: jax.Array
    passable: jax.Array


def empty_map(static: Static) -> jax.Array:
    """(S, S) float32 log-odds of an unexplored map (all unknown)."""
    return jnp.zeros((static.nav_side, static.nav_side), jnp.float32)


def cell_centres(static: Static) -> np.ndarray:
    """(S, S, 2) float32 centres of the navigation cells, [iy, ix] -> (x, y)."""
    c = (np.arange(static.nav_side, dtype=np.float32) + 0.5) * static.nav_cell_m
    xx, yy = np.meshgrid(c, c, indexing="xy")
    return np.stack([xx, yy], axis=-1).astype(np.float32)


def cell_of(xy: jax.Array, static: Static) -> tuple[jax.Array, jax.Array]:
    """((..., 2) int32 cell [iy, ix] of (..., 2) points, clipped to the map; (...,) bool
    whether each point lies inside it)."""
    ij = jnp.floor(xy[..., ::-1] / static.nav_cell_m).astype(jnp.int32)
    inside = jnp.all((ij >= 0) & (ij < static.nav_side), axis=-1)
    return jnp.clip(ij, 0, static.nav_side - 1), inside


def update_map(log_odds: jax.Array, scan: Scan, pose: jax.Array, static: Static) -> jax.Array:
    """Fold one scan (its L planes) taken at (3,) ``pose`` into the (S, S) float32 log-odds."""
    angles = beam_angles(static)
    spacing = float(angles[1] - angles[0])
    delta = jnp.asarray(cell_centres(static)) - pose[:2]
    d = jnp.sqrt(jnp.sum(delta**2, axis=-1))
    bearing = jnp.arctan2(delta[..., 1], delta[..., 0]) - pose[2]
    bearing = (bearing + jnp.pi) % (2 * jnp.pi) - jnp.pi
    beam = jnp.round((bearing - float(angles[0])) / spacing).astype(jnp.int32)
    if static.nav_fov_rad >= 2 * np.pi - 1e-6:
        beam = beam % static.nav_beams
        in_fan = jnp.ones_like(d, bool)
    else:
        in_fan = (beam >= 0) & (beam < static.nav_beams)
    reach = scan.ranges[:, jnp.clip(beam, 0, static.nav_beams - 1)]  # (L, S, S)
    crossed = in_fan & jnp.all(d < reach - static.nav_cell_m, axis=0)

    bearing_beams = pose[2] + jnp.asarray(angles)
    into = scan.ranges + HIT_DEPTH_M  # a hit on a cell boundary marks the cell behind it
    ends = pose[:2] + into[..., None] * jnp.stack(
        [jnp.cos(bearing_beams), jnp.sin(bearing_beams)], axis=-1
    )
    ij, _ = cell_of(ends.reshape(-1, 2), static)  # outer-wall hits mark the edge cells
    flat = ij[:, 0] * static.nav_side + ij[:, 1]
    hits = (
        jnp.zeros(static.nav_side**2, bool)
        .at[flat]
        .max(scan.hit.reshape(-1))
        .reshape(static.nav_side, static.nav_side)
    )
    change = jnp.where(hits, LOG_ODDS_HIT, jnp.where(crossed, LOG_ODDS_FREE, 0.0))
    scanned = jnp.clip(log_odds + change, LOG_ODDS_MIN, LOG_ODDS_MAX)
    return jnp.where(log_odds >= LOG_ODDS_BUMPED, log_odds, scanned)


def bumper_arc(pose: jax.Array, params: Params, static: Static) -> jax.Array:
    """(:data:`BUMPER_POINTS`, 2) float32 points just ahead of a robot at (3,) ``pose``: an
    arc of ±45° at the robot's radius plus half a cell. The controller only drives forwards,
    so what stopped it lies ahead."""
    angles = pose[2] + jnp.linspace(-BUMPER_ARC_RAD, BUMPER_ARC_RAD, BUMPER_POINTS)
    reach = params.robot_radius + 0.5 * static.nav_cell_m
    return pose[:2] + reach * jnp.stack([jnp.cos(angles), jnp.sin(angles)], axis=-1)


def pin_occupied(
    log_odds: jax.Array, points: jax.Array, mask: jax.Array, static: Static
) -> jax.Array:
    """The (S, S) log-odds with the cells of the (P, 2) ``points`` where the (P,) ``mask``
    holds pinned occupied (:data:`LOG_ODDS_BUMPED`); points outside the map are ignored."""
    ij, inside = cell_of(points, static)
    # a maximum, not a set: points left out may share a cell with points kept
    value = jnp.where(inside & mask, LOG_ODDS_BUMPED, -jnp.inf)
    return log_odds.at[ij[:, 0], ij[:, 1]].max(value)


def mark_bump(log_odds: jax.Array, pose: jax.Array, params: Params, static: Static) -> jax.Array:
    """The (S, S) log-odds with the :func:`bumper_arc` of a robot stalled at (3,) ``pose``
    pinned occupied."""
    points = bumper_arc(pose, params, static)
    return pin_occupied(log_odds, points, jnp.ones(points.shape[0], bool), static)


def mark_contact(
    log_odds: jax.Array,
    pose: jax.Array,
    points: jax.Array,
    hit: jax.Array,
    params: Params,
    static: Static,
) -> jax.Array:
    """The (S, S) log-odds with the cells where a robot stalled at (3,) ``pose`` touched
    something pinned occupied: the (P, 2) contact-probe ``points`` where (P,) ``hit``
    (:func:`avs_jax.navigation.scan.contact_probe`), or the :func:`bumper_arc` where no
    probe met anything."""
    touched = jnp.any(hit)
    arc = bumper_arc(pose, params, static)
    points = jnp.concatenate([points, arc])
    mask = jnp.concatenate([hit, jnp.full(arc.shape[0], ~touched)])
    return pin_occupied(log_odds, points, mask, static)


def distance_to_occupied(occupied: jax.Array, reach: int) -> jax.Array:
    """(S, S) float32 Euclidean distance in cells from each cell to the nearest occupied one,
    exact up to ``reach`` cells and capped there (a two-pass transform: per column, then a
    window of 2·reach + 1 along each row)."""
    size = occupied.shape[0]
    big = jnp.float32(reach + 1)
    rows = jnp.arange(size)[:, None]
    last = jax.lax.cummax(jnp.where(occupied, rows, -(10**6)), axis=0)
    after = jax.lax.cummin(jnp.where(occupied, rows, 10**6), axis=0, reverse=True)
    column = jnp.minimum(jnp.minimum(rows - last, after - rows).astype(jnp.float32), big)
    padded = jnp.pad(column, ((0, 0), (reach, reach)), constant_values=big)
    best = jnp.full(occupied.shape, big**2, jnp.float32)
    for k in range(-reach, reach + 1):
        shifted = padded[:, reach + k : reach + k + size]
        best = jnp.minimum(best, jnp.float32(k * k) + shifted**2)
    return jnp.minimum(jnp.sqrt(best), jnp.float32(reach))


def inflate(log_odds: jax.Array, params: Params, static: Static) -> Costmap:
    """The :class:`Costmap` of (S, S) log-odds."""
    occupied = log_odds > 0
    clearance = distance_to_occupied(occupied, static.nav_cost_cells) * static.nav_cell_m
    lethal = params.robot_radius + params.nav_inflation
    fall = jnp.clip(
        (params.nav_cost_radius - clearance) / (params.nav_cost_radius - lethal), 0.0, 1.0
    )
    cost = jnp.where(clearance <= lethal, 1.0, fall**2)
    band = jnp.clip((lethal + params.nav_goal_band - clearance) / params.nav_goal_band, 0.0, 1.0)
    goal_cost = jnp.where(clearance <= lethal, 1.0, band**2)
    passable = clearance >= params.robot_radius - static.nav_cell_m - PASSABLE_SLACK_M
    if not static.nav_unknown_free:
        passable &= log_odds != 0
    return Costmap(clearance, cost, goal_cost, passable)
