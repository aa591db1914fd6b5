"""The planner study's decision problems: captured from real searches, or synthetic.

A problem is a :class:`avs_jax.planner.PlanProblem` (pose, belief, cell centres, obstacle
grid, geodesic distances) with the warm start the search would have given its planner; a
:class:`ProblemSet` stacks P of them along a leading axis.
"""

from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np

from avs_jax import belief as bel
from avs_jax.config import Static
from avs_jax.navigation.costmap import Costmap
from avs_jax.navigation.field import belief_cell_geodesic
from avs_jax.planner import PlanProblem


class ProblemSet(NamedTuple):
    """P decision problems: batched :class:`PlanProblem` (leading axis P), (P, N0, 2) float32
    warm starts (the captured plan tails; zeros for synthetic), and each one's source
    ("search" or "synthetic")."""

    problems: PlanProblem
    warm: np.ndarray
    source: tuple[str, ...]


def warm_for(warm: np.ndarray, horizon: int) -> np.ndarray:
    """(..., N', 2) warm starts cut or zero-padded to (..., horizon, 2)."""
    n0 = warm.shape[-2]
    if horizon <= n0:
        return warm[..., :horizon, :]
    pad = np.zeros((*warm.shape[:-2], horizon - n0, 2), np.float32)
    return np.concatenate([np.asarray(warm, np.float32), pad], axis=-2)


def take(problems: PlanProblem, index) -> PlanProblem:
    """Problem(s) ``index`` of a batched :class:`PlanProblem`."""
    return jax.tree.map(lambda x: x[index], problems)


def stack_problems(problems: list[PlanProblem]) -> PlanProblem:
    """P single problems -> one batched :class:`PlanProblem` (float32 jax arrays)."""
    return jax.tree.map(lambda *x: jnp.asarray(np.stack(x), jnp.float32), *problems)


def synthetic_problem(rng: np.random.Generator, static: Static) -> PlanProblem:
    """One blob-belief problem: 1-3 Gaussian blobs, 5 % of the belief cells obstacles (cost 1
    on the planner's obstacle grid: the navigation cells with navigation, else the belief
    cells), the robot's cell free, a random pose at least 2 m inside the world."""
    n, cell = static.grid_side, static.cell_m
    centres = np.asarray(bel.cell_centres(n, cell))
    size = n * cell
    blobs = int(rng.integers(1, 4))
    means = rng.uniform(0, size, (blobs, 2))
    widths = rng.uniform(1.0, 4.0, blobs) * size / 20.0
    w = sum(np.exp(-0.5 * np.sum((centres - m) ** 2, 1) / s**2) for m, s in zip(means, widths))
    w = w + 1e-3
    pose = np.array([*rng.uniform(2, size - 2, 2), rng.uniform(-np.pi, np.pi)], np.float32)
    occ = (rng.random((n, n)) < 0.05).astype(np.float32)
    occ[min(int(pose[1] / cell), n - 1), min(int(pose[0] / cell), n - 1)] = 0.0
    geodesic = np.zeros((0, 0), np.float32)
    if static.nav_enabled:
        k = round(cell / static.nav_cell_m)
        occ = np.kron(occ, np.ones((k, k), np.float32))
        if static.heuristic_distance == "geodesic":
            costmap = Costmap(jnp.zeros_like(occ), jnp.asarray(occ), jnp.asarray(occ < 1.0))
            geodesic = np.asarray(belief_cell_geodesic(costmap, static))
    return PlanProblem(pose, (w / w.sum()).astype(np.float32), centres, occ, geodesic)


def capture_problem_set(
    captured: list[tuple[PlanProblem, np.ndarray]],
    count: int,
    synthetic: int,
    static: Static,
    seed: int,
) -> ProblemSet:
    """``count`` of the captured (problem, (N0, 2) warm start) pairs, drawn seeded and
    without replacement and kept in capture order, then ``synthetic`` blob problems."""
    rng = np.random.default_rng(seed)
    pick = np.sort(rng.choice(len(captured), size=min(count, len(captured)), replace=False))
    real = [captured[i] for i in pick]
    syn_rng = np.random.default_rng(seed + 1)
    syn = [synthetic_problem(syn_rng, static) for _ in range(synthetic)]
    zeros = np.zeros((static.horizon, 2), np.float32)
    warm = np.stack([w for _, w in real] + [zeros] * synthetic).astype(np.float32)
    source = ("search",) * len(real) + ("synthetic",) * synthetic
    return ProblemSet(stack_problems([p for p, _ in real] + syn), warm, source)
