"""The global planner: a cost-to-go field to the goal over the inflated map.

The field holds, for every navigation cell, the cost of the cheapest 8-connected path to
the goal cell, where a step of length ℓ (one cell, or √2 cells diagonally) between cells a
and b costs ℓ · (1 + w · (cost[a] + cost[b]) / 2) with w = ``nav.cost_weight``, through
passable cells only. It is found by Bellman-Ford relaxation on fixed-shape arrays, in a
bounded ``while_loop`` that stops as soon as the robot's value is exact: after k sweeps,
every cell whose cheapest path has at most k steps is exact, and no path of more than k
steps can cost less than k cells, so a robot value below k cells is final.
"""

from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from avs_jax.config import Params, Static
from avs_jax.navigation.costmap import Costmap, cell_centres, cell_of

UNREACHED = 1e9
"""Field value of cells with no known path to the goal."""

NEIGHBOURS = np.array(
    [(-1, -1), (-1, 0), (-1, 1), (0, -1), (0, 1), (1, -1), (1, 0), (1, 1)], np.int32
)
"""(8, 2) [dy, dx] offsets of the 8-connected neighbours."""

SWEEPS_PER_CHECK = 4

REACH_PATH_FACTOR = 2.0
"""J's reachability mask (``planner.reachability_aware``) admits poses joined to the robot by
a path of at most this many times the plan's reach (``horizon x step_max_m``)."""


class Field(NamedTuple):
    """A cost-to-go field. values: (S, S) float32 (:data:`UNREACHED` where no path is known);
    goal: (2,) int32 goal cell [iy, ix]; reachable: () bool, the robot's cell has a path;
    sweeps: () int32 relaxation sweeps it took."""

    values: jax.Array
    goal: jax.Array
    reachable: jax.Array
    sweeps: jax.Array


def snap_goal(
    goal_xy: jax.Array, costmap: Costmap, static: Static
) -> tuple[jax.Array, jax.Array, jax.Array]:
    """The goal cell: the cell of (2,) ``goal_xy`` if passable and outside the lethal zone,
    else the nearest such cell. Returns ((2,) int32 cell, (2,) float32 its position (the
    goal itself when not moved), () bool whether any such cell exists)."""
    ok = costmap.passable & (costmap.cost < 1.0)
    ij, inside = cell_of(goal_xy, static)
    keep = inside & ok[ij[0], ij[1]]
    centres = jnp.asarray(cell_centres(static))
    d2 = jnp.sum((centres - goal_xy) ** 2, axis=-1)
    flat = jnp.argmin(jnp.where(ok, d2, jnp.inf))
    near = jnp.stack([flat // static.nav_side, flat % static.nav_side]).astype(jnp.int32)
    cell = jnp.where(keep, ij, near)
    xy = jnp.where(keep, goal_xy, centres[near[0], near[1]])
    return cell, xy, jnp.any(ok)


def _shift(grid: jax.Array, dy: int, dx: int, fill: float) -> jax.Array:
    """out[y, x] = grid[y + dy, x + dx], ``fill`` outside."""
    padded = jnp.pad(grid, 1, constant_values=fill)
    size = grid.shape[0]
    return padded[1 + dy : 1 + dy + size, 1 + dx : 1 + dx + size]


def departure_cells(robot: jax.Array, params: Params, static: Static) -> jax.Array:
    """(S, S) bool: the cells a path may start through even when impassable. The robot's own
    (2,) cell; with ``nav.footprint_escape`` also every cell whose centre lies within the
    robot's radius of that cell's centre (the robot stands there, so nothing can)."""
    own = jnp.zeros((static.nav_side,) * 2, bool).at[robot[0], robot[1]].set(True)
    if not static.nav_footprint_escape:
        return own
    centres = jnp.asarray(cell_centres(static))
    here = centres[robot[0], robot[1]]
    return own | (jnp.sum((centres - here) ** 2, axis=-1) <= params.robot_radius**2)


def edge_costs(costmap: Costmap, robot: jax.Array, params: Params, static: Static) -> jax.Array:
    """(8, S, S) float32 cost of the step from each cell to each neighbour (inf where either
    end is impassable). The :func:`departure_cells` of the robot's (2,) cell count as
    passable."""
    passable = costmap.passable | departure_cells(robot, params, static)
    weight = 1.0 + params.nav_cost_weight * costmap.cost
    out = []
    for dy, dx in NEIGHBOURS:
        length = static.nav_cell_m * float(np.hypot(dy, dx))
        both = passable & _shift(passable, int(dy), int(dx), False)
        step = length * 0.5 * (weight + _shift(weight, int(dy), int(dx), 1.0))
        out.append(jnp.where(both, step, jnp.inf))
    return jnp.stack(out)


def relax(values: jax.Array, edges: jax.Array) -> jax.Array:
    """One Bellman-Ford sweep: values[a] ← min(values[a], min_b edges[b, a] + values[b])."""
    best = values
    for k, (dy, dx) in enumerate(NEIGHBOURS):
        best = jnp.minimum(best, edges[k] + _shift(values, int(dy), int(dx), UNREACHED))
    return best


def cost_to_go(
    costmap: Costmap, goal: jax.Array, robot: jax.Array, params: Params, static: Static
) -> Field:
    """The :class:`Field` to the (2,) int32 ``goal`` cell, relaxed until the (2,) int32
    ``robot`` cell's value is exact, nothing changes, or ``nav.max_iterations`` sweeps."""
    edges = edge_costs(costmap, robot, params, static)
    start = jnp.full(costmap.cost.shape, UNREACHED, jnp.float32).at[goal[0], goal[1]].set(0.0)
    slack = 2.0 * static.nav_cell_m

    def exact(values, sweeps):
        return values[robot[0], robot[1]] + slack <= sweeps * static.nav_cell_m

    def cond(carry):
        values, sweeps, changed = carry
        return changed & ~exact(values, sweeps) & (sweeps < static.nav_max_iterations)

    def body(carry):
        values, sweeps, _ = carry
        new = values
        for _ in range(SWEEPS_PER_CHECK):
            new = relax(new, edges)
        return new, sweeps + SWEEPS_PER_CHECK, jnp.any(new < values)

    values, sweeps, _ = jax.lax.while_loop(cond, body, (start, jnp.int32(0), jnp.asarray(True)))
    reachable = values[robot[0], robot[1]] < UNREACHED / 2
    return Field(values, goal, reachable, sweeps)


def descend(values: jax.Array, start: jax.Array, steps: int) -> jax.Array:
    """(2,) int32 cell reached from (2,) int32 ``start`` by ``steps`` moves to the lowest of
    the 8 neighbours (staying put at a minimum)."""
    size = values.shape[0]
    offsets = jnp.asarray(NEIGHBOURS)

    def move(_, ij):
        nb = jnp.clip(ij + offsets, 0, size - 1)
        v = values[nb[:, 0], nb[:, 1]]
        k = jnp.argmin(v)
        return jnp.where(v[k] < values[ij[0], ij[1]], nb[k], ij)

    return jax.lax.fori_loop(0, steps, move, start)


def reach_sweeps(static: Static) -> int:
    """Steps of the reachability flood: a path of :data:`REACH_PATH_FACTOR` times the plan's
    reach, in navigation cells (an 8-connected step covers at least one cell)."""
    reach_m = REACH_PATH_FACTOR * static.horizon * static.step_max_m
    return int(np.ceil(reach_m / static.nav_cell_m))


def reachable_cells(
    costmap: Costmap, robot: jax.Array, sweeps: int, departure: jax.Array | None = None
) -> jax.Array:
    """(S, S) bool: the cells joined to the (2,) int32 ``robot`` cell by an 8-connected path
    of at most ``sweeps`` steps through passable cells (the moves :func:`edge_costs`
    allows): the (S, S) bool ``departure`` cells (:func:`departure_cells`; by default the
    robot's own cell) count as passable."""
    start = jnp.zeros_like(costmap.passable).at[robot[0], robot[1]].set(True)
    passable = costmap.passable | (start if departure is None else departure)

    def grow(_, reached):
        near = reached
        for dy, dx in NEIGHBOURS:
            near = near | _shift(reached, int(dy), int(dx), False)
        return near & passable

    return jax.lax.fori_loop(0, sweeps, grow, start)


def reachable_goal_cost(
    costmap: Costmap, robot_xy: jax.Array, params: Params, static: Static
) -> jax.Array:
    """(S, S) float32 goal cost for a reachability-aware planner: the map's ``goal_cost``,
    and 1 at cells not reached from the robot's (2,) position within :func:`reach_sweeps`
    (by the moves :func:`edge_costs` allows)."""
    robot_cell, _ = cell_of(robot_xy, static)
    departure = departure_cells(robot_cell, params, static)
    reached = reachable_cells(costmap, robot_cell, reach_sweeps(static), departure)
    return jnp.where(reached, costmap.goal_cost, 1.0)


def belief_cell_geodesic(costmap: Costmap, static: Static) -> jax.Array:
    """(G, G) float32 wall-respecting distances (m) between the belief grid's cells.

    A belief cell is open when at least half of its navigation cells are passable. The
    distance from cell s to cell t is the shortest 8-connected path whose cells, but for
    its ends, are open (so a target on a piece of furniture, whose cell is closed, is still
    reached); cells with no such path get :data:`GEODESIC_CAP_M`.
    """
    n, k = static.grid_side, round(static.cell_m / static.nav_cell_m)
    coarse = costmap.passable.reshape(n, k, n, k).mean(axis=(1, 3)) >= 0.5
    lengths = [static.cell_m * float(np.hypot(dy, dx)) for dy, dx in NEIGHBOURS]

    def from_source(source):
        sy, sx = source // n, source % n
        through = coarse.at[sy, sx].set(True)
        start = jnp.full((n, n), GEODESIC_CAP_M, jnp.float32).at[sy, sx].set(0.0)

        def sweep(_, values):
            best = values
            for (dy, dx), length in zip(NEIGHBOURS, lengths):
                nb = _shift(values, int(dy), int(dx), GEODESIC_CAP_M)
                ok = _shift(through, int(dy), int(dx), False)
                best = jnp.minimum(best, jnp.where(ok, nb + length, GEODESIC_CAP_M))
            return best

        return jax.lax.fori_loop(0, 2 * n, sweep, start).reshape(-1)

    return jax.vmap(from_source)(jnp.arange(n * n))


GEODESIC_CAP_M = 1000.0
