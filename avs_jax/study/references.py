"""Reference planners for the study, all on the production J (:func:`avs_jax.planner.utility`).

- :func:`plan_lattice`: exhaustive search over a discretised action lattice
  (:func:`action_lattice`, :func:`avs_jax.planner.lattice_plans`).
- :func:`plan_greedy`: the best single lattice action (one-step look-ahead);
  :func:`plan_greedy_sequence` chains N such steps on the N-step J.
- :func:`plan_scipy_fd`: interior point (``trust-constr``) with finite differences, the paper's.
"""

from __future__ import annotations

import dataclasses
import functools
import itertools

import jax
import jax.numpy as jnp
import numpy as np

from avs_jax.config import Params, Static
from avs_jax.planner import Plan, PlanProblem, utility


def action_lattice(turn_max: float, step_max: float, turns: int, steps: int) -> np.ndarray:
    """(turns · steps, 2) float32 single-action lattice.

    Headings are evenly spaced over [-Δφ_max, Δφ_max] (over [-π, π) when Δφ_max = π, so
    that ±π is not counted twice); lengths are evenly spaced over [0, ℓ_max].
    """
    if turn_max >= np.pi - 1e-6:
        dphi = -np.pi + 2 * np.pi * np.arange(turns) / turns
    else:
        dphi = np.linspace(-turn_max, turn_max, turns)
    lengths = np.linspace(0.0, step_max, steps)
    return np.array(list(itertools.product(dphi, lengths)), np.float32)


def plan_lattice(
    problem: PlanProblem, plans: jax.Array, params: Params, static: Static, batch: int = 4096
) -> Plan:
    """Exhaustive search: the best of (P, N, 2) candidate ``plans`` by J, in batches."""
    count = plans.shape[0]
    pad = (-count) % batch
    padded = jnp.concatenate([plans, jnp.repeat(plans[:1], pad, axis=0)], axis=0)
    chunks = padded.reshape(-1, batch, *plans.shape[1:])
    js = jax.lax.map(
        lambda c: jax.vmap(lambda a: utility(a, problem, params, static))(c), chunks
    ).reshape(-1)[:count]
    best = jnp.argmax(js)
    return Plan(plans[best], js[best])


def plan_greedy(problem: PlanProblem, single: jax.Array, params: Params, static: Static) -> Plan:
    """One-step look-ahead: the best action of the (L, 2) lattice ``single`` under J with
    N = 1; :class:`Plan` with (1, 2) actions."""
    one = dataclasses.replace(static, horizon=1)
    return plan_lattice(problem, single[:, None, :], params, one, batch=single.shape[0])


def plan_greedy_sequence(
    problem: PlanProblem, single: jax.Array, params: Params, static: Static
) -> Plan:
    """N greedy steps on the N-step J: step i is the best of the (L, 2) lattice ``single``
    under the i-step J with steps 1..i-1 fixed. Its first action is :func:`plan_greedy`'s.

    Returns :class:`Plan` with (N, 2) actions and their N-step J (L · N evaluations).
    """
    chosen = jnp.zeros((0, 2), jnp.float32)
    for i in range(1, static.horizon + 1):
        part = dataclasses.replace(static, horizon=i)
        candidates = jnp.concatenate(
            [jnp.broadcast_to(chosen, (single.shape[0], i - 1, 2)), single[:, None, :]], axis=1
        )
        js = jax.vmap(lambda a, part=part: utility(a, problem, params, part))(candidates)
        chosen = candidates[jnp.argmax(js)]
    return Plan(chosen, utility(chosen, problem, params, static))


@functools.partial(jax.jit, static_argnums=(3,))
def utility_jit(
    actions: jax.Array, problem: PlanProblem, params: Params, static: Static
) -> jax.Array:
    """:func:`avs_jax.planner.utility` of (N, 2) ``actions``, jitted (``static`` static): the
    float32 J that :func:`plan_scipy_fd` evaluates; () float32."""
    return utility(actions, problem, params, static)


def plan_scipy_fd(
    problem: PlanProblem,
    starts: np.ndarray,
    params: Params,
    static: Static,
    rel_step: float = 1e-3,
    maxiter: int = 100,
) -> tuple[Plan, int]:
    """The paper's method: interior point (``trust-constr``) with finite-difference gradients.

    J is evaluated by the same jitted float32 function (:func:`utility_jit`); the
    finite-difference step is relative ``rel_step`` (the default 1.5e-8 vanishes in
    float32). One run per start.

    Args:
      starts: (K, N, 2) constrained initial plans.
    Returns:
      (best :class:`Plan` as numpy-backed arrays, total number of J evaluations).
    """
    from scipy.optimize import Bounds, minimize

    n = static.horizon
    evals = 0

    def neg_j(x):
        nonlocal evals
        evals += 1
        return -float(
            utility_jit(jnp.asarray(x.reshape(n, 2), jnp.float32), problem, params, static)
        )

    tm, sm = float(params.turn_max), float(params.step_max)
    bounds = Bounds(np.tile([-tm, 0.0], n), np.tile([tm, sm], n))
    best_x, best_j = None, -np.inf
    for x0 in np.asarray(starts, np.float64):
        res = minimize(
            neg_j,
            x0.ravel(),
            method="trust-constr",
            jac="2-point",
            bounds=bounds,
            options={"maxiter": maxiter, "finite_diff_rel_step": rel_step, "verbose": 0},
        )
        x = np.clip(res.x, bounds.lb, bounds.ub)
        j = -neg_j(x)
        if j > best_j:
            best_x, best_j = x, j
    return Plan(jnp.asarray(best_x.reshape(n, 2), jnp.float32), jnp.float32(best_j)), evals
