"""The study's planners as jitted decision functions, and the timing of one decision.

Each function is built once per static config (``functools.cache``) and takes one problem,
or with ``batched`` a leading problem axis (the :class:`~avs_jax.config.Params` shared):
the production optax planner (:func:`avs_jax.planner.plan_optax`) with autodiff or
forward-difference gradients, its K x M grid (:func:`avs_jax.study.plan_optax_grid`), the
exhaustive lattice, greedy look-ahead, the best restart start without iterations, and the
restart starts themselves.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Callable

import jax
import jax.numpy as jnp
import numpy as np

from avs_jax import planner as pl
from avs_jax.config import Params, Static
from avs_jax.study.optimisers import fd_evaluations, fd_value_and_grad, plan_optax_grid
from avs_jax.study.references import (
    action_lattice,
    plan_greedy,
    plan_greedy_sequence,
    plan_lattice,
)
from avs_jax.timing import median_seconds

PROBLEMS = (0, 0, 0, None)
"""vmap axes of (key, problem, warm, params): problems batched, params shared."""


def lattice_shape(horizon: int, budget: int, steps: int) -> tuple[int, int]:
    """(headings, lengths) of the largest reference lattice with (h·l)^N <= budget."""
    per_step = max(1, int(np.floor(budget ** (1.0 / horizon) + 1e-9)))
    return max(1, per_step // steps), min(steps, per_step)


def single_lattice(params: Params, turns: int, steps: int) -> np.ndarray:
    """(turns · steps, 2) float32 single actions over the params' turn and step bounds."""
    return action_lattice(float(params.turn_max), float(params.step_max), turns, steps)


def _grid_one(static: Static, restarts: tuple, checkpoints: tuple, fd_step: float | None):
    def one(key, problem, warm, params):
        grad_fn, cost = None, 1
        if fd_step is not None:

            def objective(z):
                return pl.utility(pl.to_actions(z, params), problem, params, static)

            grad_fn = fd_value_and_grad(objective, fd_step)
            cost = fd_evaluations(static.horizon)
        return plan_optax_grid(
            key, problem, warm, params, static, restarts, checkpoints, grad_fn, cost
        )

    return one


@functools.cache
def optax_decision(static: Static, fd_step: float | None, batched: bool) -> Callable:
    """(key, problem, warm, params) -> :class:`~avs_jax.planner.Plan`: the optax decision of
    ``static`` on autodiff gradients (``fd_step`` None: exactly ``plan_optax``) or on
    forward differences of relative step ``fd_step``."""

    def one(key, problem, warm, params):
        if fd_step is None:
            return pl.plan_optax(key, problem, warm, params, static)
        grid = _grid_one(static, (static.restarts,), (static.iterations,), fd_step)(
            key, problem, warm, params
        )
        return pl.Plan(grid.actions[0, 0], grid.utility[0, 0])

    return jax.jit(jax.vmap(one, in_axes=PROBLEMS) if batched else one)


@functools.cache
def grid_decisions(
    static: Static, restarts: tuple, checkpoints: tuple, fd_step: float | None
) -> Callable:
    """Batched :func:`avs_jax.study.plan_optax_grid` over problems: (keys, problems, warm,
    params) -> :class:`~avs_jax.study.PlanGrid` with a leading problem axis."""
    return jax.jit(jax.vmap(_grid_one(static, restarts, checkpoints, fd_step), in_axes=PROBLEMS))


@functools.cache
def lattice_decision(static: Static) -> Callable:
    """(problem, (P, N, 2) plans, params) -> the best plan of the lattice, one problem."""
    return jax.jit(lambda problem, plans, params: plan_lattice(problem, plans, params, static))


@functools.cache
def greedy_decision(static: Static, batched: bool, sequence: bool = True) -> Callable:
    """(problem, (L, 2) single actions, params) -> greedy :class:`~avs_jax.planner.Plan`: N
    chained steps (``sequence``) or the one-step look-ahead's single action."""
    plan = plan_greedy_sequence if sequence else plan_greedy

    def one(problem, single, params):
        return plan(problem, single, params, static)

    return jax.jit(jax.vmap(one, in_axes=(0, None, None)) if batched else one)


@functools.cache
def seeds_decision(static: Static, batched: bool) -> Callable:
    """(key, problem, warm, params) -> the best of the K restart starts, before any
    iteration."""

    def one(key, problem, warm, params):
        starts = pl.restart_plans(key, problem, warm, params, static)
        js = jax.vmap(lambda a: pl.utility(a, problem, params, static))(starts)
        best = jnp.argmax(js)
        return pl.Plan(starts[best], js[best])

    return jax.jit(jax.vmap(one, in_axes=PROBLEMS) if batched else one)


@functools.cache
def restart_starts(static: Static) -> Callable:
    """(keys, problems, warm, params) -> (P, K, N, 2) the restart starts of each problem."""
    return jax.jit(
        jax.vmap(
            lambda k, p, w, params: pl.restart_plans(k, p, w, params, static), in_axes=PROBLEMS
        )
    )


def time_decision(fn: Callable, args_of: Callable, count: int, repeats: int, name: str) -> float:
    """Median seconds of one decision: compiled first (``lower().compile()``), then each of
    the first ``count`` problems once untimed and ``repeats`` times timed, in turn, blocked
    (``args_of(i)`` gives problem i's arguments); the median over all timed runs."""
    args = [args_of(i) for i in range(count)]
    compiled = fn.lower(*args[0]).compile()
    order = itertools.cycle(args)
    return median_seconds(lambda: compiled(*next(order)), count * repeats, warmup=count, name=name)
