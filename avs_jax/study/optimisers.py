"""The optax planner instrumented for the study: traces, evaluation counts, FD gradients.

:func:`optimise_trace` runs the production planner's iterations
(:func:`avs_jax.planner.optimise_step`) and records the best iterate after each of several
checkpoints, with the J and gradient evaluations a run of that length makes;
:func:`plan_optax_grid` turns one run of max K restarts and max M iterations into the
decisions of every smaller (K, M); :func:`fd_value_and_grad` swaps in forward-difference
gradients, as the paper's optimiser uses.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import NamedTuple

import jax
import jax.numpy as jnp
import optax

from avs_jax import planner as pl
from avs_jax.config import Params, Static


class Trace(NamedTuple):
    """The best iterate of one optimiser run after each of C checkpoints.

    z: (C, N, 2) float32 best unconstrained plan among iterates 0..m (m the checkpoint);
    utility: (C,) float32 its J (true β); evals: (C,) int32 J evaluations a run of m
    iterations makes (an autodiff J+gradient counts one; a finite-difference gradient counts
    the J evaluations it takes); grads: (C,) int32 autodiff gradient evaluations among them.
    """

    z: jax.Array
    utility: jax.Array
    evals: jax.Array
    grads: jax.Array


def fd_value_and_grad(
    objective: Callable[[jax.Array], jax.Array], rel_step: float = 1e-3
) -> Callable[[jax.Array], tuple[jax.Array, jax.Array]]:
    """Forward-difference (J, dJ/dz) of ``objective``: (N, 2) z -> () float32, like scipy's
    ``2-point`` scheme with relative step ``rel_step`` (h = rel_step · max(1, |z|)).

    Each call evaluates J 2N + 1 times (see :func:`fd_evaluations`), in one vmap.
    """

    def value_and_grad(z: jax.Array) -> tuple[jax.Array, jax.Array]:
        flat = z.reshape(-1)
        h = rel_step * jnp.maximum(1.0, jnp.abs(flat))
        points = flat[None] + jnp.diag(h)
        js = jax.vmap(lambda p: objective(p.reshape(z.shape)))(
            jnp.concatenate([flat[None], points])
        )
        return js[0], ((js[1:] - js[0]) / h).reshape(z.shape)

    return value_and_grad


def fd_evaluations(horizon: int) -> int:
    """J evaluations per :func:`fd_value_and_grad` call for an N-step plan."""
    return 2 * horizon + 1


def optimise_trace(
    z0: jax.Array,
    problem: pl.PlanProblem,
    params: Params,
    static: Static,
    checkpoints: tuple[int, ...] | None = None,
    grad_fn: Callable[[jax.Array], tuple[jax.Array, jax.Array]] | None = None,
    grad_evals: int = 1,
) -> Trace:
    """M = max(checkpoints) optax iterations from unconstrained (N, 2) ``z0``, with the best
    iterate recorded at every checkpoint (default: ``static.iterations`` only).

    Iterate m (m updates) is judged by J with the true β; the record at checkpoint m is
    what a run of exactly m iterations returns (:func:`avs_jax.planner.optimise_from`;
    without annealing, as an annealed run's β schedule depends on its length).
    ``grad_fn(z) -> (J, dJ/dz)`` replaces autodiff and costs ``grad_evals`` J evaluations
    per call; L-BFGS needs autodiff for its line search.
    """
    checkpoints = tuple(sorted(set(checkpoints or (static.iterations,))))
    if checkpoints[0] < 1:
        raise ValueError(f"checkpoints {checkpoints}: iterations must be >= 1")
    lbfgs = static.optimizer == "lbfgs"
    if lbfgs and grad_fn is not None:
        raise ValueError("optimizer 'lbfgs' needs autodiff gradients (its line search)")

    def step(carry, beta, judged):
        it, evals, grads = carry
        it = pl.optimise_step(it, beta, problem, params, static, judged, grad_fn)
        if grad_fn is None:
            evals, grads = evals + 1 + int(judged), grads + 1
        else:
            evals = evals + grad_evals
        if lbfgs:
            searched = optax.tree.get(it.opt_state, "num_linesearch_steps")
            evals, grads = evals + searched, grads + searched
        return it, evals, grads

    betas = pl.beta_schedule(params, checkpoints[-1])
    zero = jnp.zeros((), jnp.int32)
    carry = (pl.start_iterate(z0, static), zero, zero)
    records, done = [], 0
    for m in checkpoints:
        carry = pl.scan_iterations(step, carry, betas[done:m], params)
        done = m
        it, evals, grads = carry
        best_z, best_j = pl.best_iterate(it, problem, params, static)
        records.append((best_z, best_j, evals + 1, grads))  # + 1: judging the last iterate
        carry = (it._replace(best_z=best_z, best_j=best_j), evals, grads)
    z, j, evals, grads = (jnp.stack(r) for r in zip(*records))
    return Trace(z, j, evals, grads)


def seed_evaluations(static: Static) -> int:
    """J evaluations :func:`avs_jax.planner.seed_plans` makes (0 for K = 1, whose seeds are
    unused)."""
    if static.restarts == 1 or static.seed_plans == 0:
        return 0
    lattice = (static.seed_turns * static.seed_steps) ** static.horizon
    return lattice if lattice <= static.seed_plans else static.seed_plans


class PlanGrid(NamedTuple):
    """Best plans of the first K restarts after m iterations, for each (K, m) of a grid.

    actions: (R, C, N, 2) float32; utility: (R, C) float32; evals, grads: (R, C) int32
    J evaluations (seeding included) and autodiff gradients of that (K, m) decision.
    """

    actions: jax.Array
    utility: jax.Array
    evals: jax.Array
    grads: jax.Array


def plan_optax_grid(
    key: jax.Array,
    problem: pl.PlanProblem,
    warm_start: jax.Array,
    params: Params,
    static: Static,
    restarts: tuple[int, ...],
    checkpoints: tuple[int, ...],
    grad_fn: Callable[[jax.Array], tuple[jax.Array, jax.Array]] | None = None,
    grad_evals: int = 1,
) -> PlanGrid:
    """:func:`avs_jax.planner.plan_optax` for every K in ``restarts`` and M in
    ``checkpoints`` from one run of max K restarts and max M iterations.

    The first K of the max-K restarts are exactly the K restarts of a K-restart decision
    (warm start, then the best seeds in order of J) when the restarts are seeded
    (``seed_plans > 0``), and a run's best iterate after m iterations is that of an m-iteration
    run (without annealing), so each (K, m) entry is that decision's answer. ``key``, the
    problem and the (N, 2) ``warm_start`` are as for ``plan_optax``.
    """
    restarts, checkpoints = tuple(sorted(restarts)), tuple(sorted(checkpoints))
    big = dataclasses.replace(static, restarts=restarts[-1], iterations=checkpoints[-1])
    starts = pl.restart_plans(key, problem, warm_start, params, big)
    z0 = jax.vmap(lambda a: pl.from_actions(a, params))(starts)
    trace = jax.vmap(
        lambda z: optimise_trace(z, problem, params, big, checkpoints, grad_fn, grad_evals)
    )(z0)
    rows = []
    for k in restarts:
        best = jnp.argmax(trace.utility[:k], axis=0)
        pick = jnp.arange(len(checkpoints))
        seeds = seed_evaluations(dataclasses.replace(static, restarts=k))
        rows.append(
            (
                jax.vmap(lambda z: pl.to_actions(z, params))(trace.z[best, pick]),
                trace.utility[best, pick],
                seeds + jnp.sum(trace.evals[:k], axis=0),
                jnp.sum(trace.grads[:k], axis=0),
            )
        )
    return PlanGrid(*(jnp.stack(r) for r in zip(*rows)))
