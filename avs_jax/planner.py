"""The n-step trajectory planner: action model, utility J, and the optimisers.

An action u_i = (Δφ_i, ℓ_i) turns by Δφ_i ∈ [-Δφ_max, Δφ_max], then moves ℓ_i ∈ [0, ℓ_max]
forward. A plan is (N, 2) float32. The utility of a plan from pose s_0 (paper eq. 12):

    J(u) = 1 - Σ_τ b(τ) Π_i P(D̄ | s_i, τ) · H(s_N, τ),   H = 1 - λ^(‖s_N - τ‖ / V)

minus smooth penalties for poses in known-occupied cells and near or outside the map edge.

Planners (all maximise the same J):
- :func:`plan_optax`: autodiff gradients, optax (Adam, SGD with momentum or L-BFGS, see
  :data:`OPTIMIZERS`), K restarts (one warm) in a vmap, M iterations in a ``lax.scan``, best
  restart wins (the default). :func:`plan_optax_grid` gives its answers for several K and M
  from one run; :func:`fd_value_and_grad` swaps in finite-difference gradients.
- :func:`plan_lattice`: exhaustive search over a discretised action lattice.
- :func:`plan_greedy`: the best single action on the lattice (one-step look-ahead);
  :func:`plan_greedy_sequence` chains N such steps on the N-step J.
- :func:`plan_scipy_fd`: interior point (``trust-constr``) with finite differences, the paper's.
"""

from __future__ import annotations

import dataclasses
import functools
import itertools
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
import optax

from avs_jax.config import Params, Static
from avs_jax.sensing.model import non_detection


class PlanProblem(NamedTuple):
    """One decision: the inputs of J other than the plan.

    pose: (3,) float32 (x, y, φ); belief: (G,) float32; centres: (G, 2) float32;
    occupancy: (n, n) float32 in [0, 1], row-major like the belief.
    """

    pose: jax.Array
    belief: jax.Array
    centres: jax.Array
    occupancy: jax.Array


class Plan(NamedTuple):
    """A planner's answer: actions (N, 2) float32 and their utility J () float32."""

    actions: jax.Array
    utility: jax.Array


def rollout(pose: jax.Array, actions: jax.Array) -> jax.Array:
    """Poses after each action: (3,) pose, (N, 2) actions -> (N, 3) float32."""

    def step(s, u):
        phi = s[2] + u[0]
        s = jnp.stack([s[0] + u[1] * jnp.cos(phi), s[1] + u[1] * jnp.sin(phi), phi])
        return s, s

    return jax.lax.scan(step, pose, actions)[1]


def _bilinear(grid: jax.Array, xy: jax.Array, cell_m: float) -> jax.Array:
    """Bilinear interpolation of a (n, n) cell grid at (..., 2) points, clamped at edges."""
    n = grid.shape[0]
    g = jnp.clip(xy / cell_m - 0.5, 0.0, n - 1.0)
    i0 = jnp.clip(jnp.floor(g).astype(jnp.int32), 0, n - 2)
    f = g - i0
    x0, y0 = i0[..., 0], i0[..., 1]
    fx, fy = f[..., 0], f[..., 1]
    v00, v10 = grid[y0, x0], grid[y0, x0 + 1]
    v01, v11 = grid[y0 + 1, x0], grid[y0 + 1, x0 + 1]
    return (v00 * (1 - fx) + v10 * fx) * (1 - fy) + (v01 * (1 - fx) + v11 * fx) * fy


def penalty(
    poses: jax.Array, start: jax.Array, occupancy: jax.Array, params: Params, static: Static
) -> jax.Array:
    """Obstacle and map-bounds penalty of a trajectory: (N, 3) poses -> () float32.

    Occupancy is sampled at every pose and at each segment's midpoint; the bounds term is
    quadratic in the distance by which a pose comes closer than ``margin`` to the edge.
    """
    xy = poses[:, :2]
    prev = jnp.concatenate([start[None, :2], xy[:-1]], axis=0)
    samples = jnp.concatenate([xy, 0.5 * (xy + prev)], axis=0)
    occ = jnp.sum(_bilinear(occupancy, samples, static.cell_m))
    lo = jax.nn.relu(params.margin - xy)
    hi = jax.nn.relu(xy - (static.size_m - params.margin))
    return params.obstacle_penalty * occ + params.bounds_penalty * jnp.sum(lo**2 + hi**2)


def utility(
    actions: jax.Array,
    problem: PlanProblem,
    params: Params,
    static: Static,
    beta: jax.Array | None = None,
) -> jax.Array:
    """J of a constrained (N, 2) plan, () float32 (higher is better).

    ``beta`` overrides the angle model's β (the annealed planner's smoothed model).
    """
    beta = params.beta if beta is None else beta
    poses = rollout(problem.pose, actions)
    pnd = jax.vmap(
        lambda s: non_detection(s, problem.centres, params, static.angle_peak_one, beta)
    )(poses)
    dist = jnp.sqrt(jnp.sum((problem.centres - poses[-1, :2]) ** 2, axis=-1) + 1e-12)
    heuristic = 1.0 - jnp.power(params.heuristic_lambda, dist / params.heuristic_speed)
    miss = jnp.sum(problem.belief * jnp.prod(pnd, axis=0) * heuristic)
    return 1.0 - miss - penalty(poses, problem.pose, problem.occupancy, params, static)


def to_actions(z: jax.Array, params: Params) -> jax.Array:
    """Unconstrained (N, 2) parameters -> constrained actions (Δφ = Δφ_max tanh, ℓ = ℓ_max σ)."""
    return jnp.stack(
        [params.turn_max * jnp.tanh(z[:, 0]), params.step_max * jax.nn.sigmoid(z[:, 1])], axis=-1
    )


def from_actions(actions: jax.Array, params: Params) -> jax.Array:
    """Inverse of :func:`to_actions`, clipped just inside the bounds."""
    t = jnp.clip(actions[:, 0] / params.turn_max, -0.999, 0.999)
    s = jnp.clip(actions[:, 1] / params.step_max, 1e-3, 1 - 1e-3)
    return jnp.stack([jnp.arctanh(t), jnp.log(s) - jnp.log1p(-s)], axis=-1)


def random_actions(key: jax.Array, shape: tuple[int, ...], params: Params) -> jax.Array:
    """Uniform random constrained actions of shape (*shape, 2)."""
    u = jax.random.uniform(key, (*shape, 2), jnp.float32)
    return jnp.stack([params.turn_max * (2 * u[..., 0] - 1), params.step_max * u[..., 1]], axis=-1)


def stratified_starts(key: jax.Array, count: int, horizon: int, params: Params) -> jax.Array:
    """(count, N, 2) random plans whose first headings are stratified over [-Δφ_max, Δφ_max].

    Spreading the first turn evenly (with jitter) over the restarts makes it unlikely that
    no restart starts in the basin of the best direction.
    """
    k_plan, k_jitter = jax.random.split(key)
    plans = random_actions(k_plan, (count, horizon), params)
    u = (jnp.arange(count) + jax.random.uniform(k_jitter, (count,))) / count
    return plans.at[:, 0, 0].set(params.turn_max * (2 * u - 1))


OPTIMIZERS = ("adam", "sgd", "lbfgs")
"""Optimisers :func:`make_optimizer` knows (``Static.optimizer``); L-BFGS uses optax's zoom
line search and ignores the learning rate."""


def make_optimizer(static: Static) -> optax.GradientTransformation:
    """The optax transformation named by ``static.optimizer`` (one of :data:`OPTIMIZERS`)."""
    if static.optimizer == "adam":
        return optax.adam(static.learning_rate, eps=1e-6)
    if static.optimizer == "sgd":
        return optax.sgd(static.learning_rate, momentum=0.9)
    if static.optimizer == "lbfgs":
        return optax.lbfgs()
    raise ValueError(
        f"planner.optimizer = {static.optimizer!r}: allowed {', '.join(map(repr, OPTIMIZERS))}"
    )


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


def beta_schedule(params: Params, iterations: int) -> jax.Array:
    """(M,) float32 β per iteration: geometric from ``beta_anneal_from`` to β over the first
    80 % of the iterations when annealing (``beta_anneal_from > 0``), else β throughout."""
    anneal = params.beta_anneal_from > 0
    start = jnp.where(anneal, params.beta_anneal_from, params.beta)
    ramp = max(1, int(0.8 * iterations))
    fraction = jnp.minimum(jnp.arange(iterations) / ramp, 1.0)
    return start * (params.beta / start) ** fraction


def fd_value_and_grad(objective, rel_step: float = 1e-3):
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
    problem: PlanProblem,
    params: Params,
    static: Static,
    checkpoints: tuple[int, ...] | None = None,
    grad_fn=None,
    grad_evals: int = 1,
) -> Trace:
    """M = max(checkpoints) optax iterations from unconstrained (N, 2) ``z0``, with the best
    iterate recorded at every checkpoint (default: ``static.iterations`` only).

    Iterate m (m updates) is judged by J with the true β; the record at checkpoint m is
    what a run of exactly m iterations returns (without annealing; an annealed run's β
    schedule depends on its length). ``grad_fn(z) -> (J, dJ/dz)`` replaces autodiff and
    costs ``grad_evals`` J evaluations per call; L-BFGS needs autodiff for its line search.
    """
    checkpoints = tuple(sorted(set(checkpoints or (static.iterations,))))
    if checkpoints[0] < 1:
        raise ValueError(f"checkpoints {checkpoints}: iterations must be >= 1")
    lbfgs = static.optimizer == "lbfgs"
    if lbfgs and grad_fn is not None:
        raise ValueError("optimizer 'lbfgs' needs autodiff gradients (its line search)")
    opt = make_optimizer(static)

    def objective(z, beta=None):
        return utility(to_actions(z, params), problem, params, static, beta)

    def step(carry, beta, judged):
        z, state, best_z, best_j, evals, grads = carry
        if grad_fn is None:
            j_beta, g = jax.value_and_grad(objective)(z, beta)
            j = objective(z) if judged else j_beta
            evals, grads = evals + 1 + int(judged), grads + 1
        else:
            j, g = grad_fn(z)
            j_beta, evals = j, evals + grad_evals
        better = j > best_j
        best_z = jnp.where(better, z, best_z)
        best_j = jnp.where(better, j, best_j)
        neg = jax.tree.map(jnp.negative, g)
        if lbfgs:
            updates, state = opt.update(
                neg, state, z, value=-j_beta, grad=neg, value_fn=lambda x: -objective(x, beta)
            )
            searched = optax.tree.get(state, "num_linesearch_steps")
            evals, grads = evals + searched, grads + searched
        else:
            updates, state = opt.update(neg, state, z)
        return (optax.apply_updates(z, updates), state, best_z, best_j, evals, grads), None

    def run(carry, betas, judged):
        return jax.lax.scan(lambda c, b: step(c, b, judged), carry, betas)[0]

    # judging each iterate again with the true β is needed only while annealing; one cond per
    # segment (not per iteration) keeps the plain run free of that second evaluation.
    anneal = params.beta_anneal_from > 0
    betas = beta_schedule(params, checkpoints[-1])
    zero = jnp.zeros((), jnp.int32)
    carry = (z0, opt.init(z0), z0, jnp.asarray(-jnp.inf, jnp.float32), zero, zero)
    records, done = [], 0
    for m in checkpoints:
        segment = betas[done:m]
        carry = jax.lax.cond(
            anneal,
            lambda c, s=segment: run(c, s, True),
            lambda c, s=segment: run(c, jnp.full_like(s, params.beta), False),
            carry,
        )
        done = m
        z, _, best_z, best_j, evals, grads = carry
        j_now = objective(z)
        better = j_now > best_j
        records.append((jnp.where(better, z, best_z), jnp.where(better, j_now, best_j), evals + 1))
        carry = (z, carry[1], records[-1][0], records[-1][1], evals, grads)
        records[-1] = (*records[-1], grads)
    z, j, evals, grads = (jnp.stack(r) for r in zip(*records))
    return Trace(z, j, evals, grads)


def optimise_from(
    z0: jax.Array,
    problem: PlanProblem,
    params: Params,
    static: Static,
    grad_fn=None,
) -> tuple[jax.Array, jax.Array]:
    """Run M optax iterations from unconstrained (N, 2) ``z0``; best iterate is returned.

    ``grad_fn(z) -> (J, dJ/dz)`` defaults to autodiff; the study plugs in other sources.
    Returns ((N, 2) best unconstrained z, () its J).
    """
    trace = optimise_trace(z0, problem, params, static, grad_fn=grad_fn)
    return trace.z[-1], trace.utility[-1]


def seed_plans(key: jax.Array, problem: PlanProblem, params: Params, static: Static) -> jax.Array:
    """(K - 1, N, 2) restart plans: the best of a coarse plan lattice by J.

    The single-action lattice has ``seed_turns`` headings over [-Δφ_max, Δφ_max) and
    ``seed_steps`` lengths over (0, ℓ_max]. All its N-step sequences are scored when there
    are at most ``seed_plans`` of them, else ``seed_plans`` sequences drawn at random; the
    top K - 1 seed the gradient restarts. With ``seed_plans = 0`` the restarts are random
    with stratified first headings instead.
    """
    k = static.restarts - 1
    if static.seed_plans == 0:
        return stratified_starts(key, k, static.horizon, params)
    turns = -1.0 + 2.0 * np.arange(static.seed_turns) / static.seed_turns
    steps = (np.arange(static.seed_steps) + 1.0) / static.seed_steps
    unit = np.array(list(itertools.product(turns, steps)), np.float32)
    scale = jnp.stack([params.turn_max, params.step_max])
    if len(unit) ** static.horizon <= static.seed_plans:
        candidates = jnp.asarray(lattice_plans(unit, static.horizon)) * scale
    else:
        idx = jax.random.randint(key, (static.seed_plans, static.horizon), 0, len(unit))
        candidates = jnp.asarray(unit)[idx] * scale
    js = jax.vmap(lambda a: utility(a, problem, params, static))(candidates)
    count = min(k, candidates.shape[0])
    best = candidates[jax.lax.top_k(js, count)[1]]
    if count < k:
        extra = stratified_starts(key, k - count, static.horizon, params)
        best = jnp.concatenate([best, extra])
    return best


def plan_optax(
    key: jax.Array,
    problem: PlanProblem,
    warm_start: jax.Array,
    params: Params,
    static: Static,
) -> Plan:
    """The gradient planner: K restarts vmapped, best wins.

    Restart 0 starts from ``warm_start``, the others from :func:`seed_plans`; each runs M
    optax iterations on autodiff gradients of J (:func:`optimise_from`).

    Args:
      key: PRNG key for the restarts.
      warm_start: (N, 2) constrained actions (e.g. the last plan's unexecuted tail).
    Returns:
      :class:`Plan` with (N, 2) actions and their J.
    """
    starts = restart_plans(key, problem, warm_start, params, static)
    z0 = jax.vmap(lambda a: from_actions(a, params))(starts)
    zs, js = jax.vmap(lambda z: optimise_from(z, problem, params, static))(z0)
    best = jnp.argmax(js)
    return Plan(to_actions(zs[best], params), js[best])


def restart_plans(
    key: jax.Array, problem: PlanProblem, warm_start: jax.Array, params: Params, static: Static
) -> jax.Array:
    """(K, N, 2) constrained starts of :func:`plan_optax`: the warm start, then the seeds."""
    return jnp.concatenate([warm_start[None], seed_plans(key, problem, params, static)])


def seed_evaluations(static: Static) -> int:
    """J evaluations :func:`seed_plans` makes (0 for K = 1, whose seeds are unused)."""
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
    problem: PlanProblem,
    warm_start: jax.Array,
    params: Params,
    static: Static,
    restarts: tuple[int, ...],
    checkpoints: tuple[int, ...],
    grad_fn=None,
    grad_evals: int = 1,
) -> PlanGrid:
    """:func:`plan_optax` for every K in ``restarts`` and M in ``checkpoints`` from one run
    of max K restarts and max M iterations.

    The first K of the max-K restarts are exactly the K restarts of a K-restart decision
    (warm start, then the best seeds in order of J) when the restarts are seeded
    (``seed_plans > 0``), and a run's best iterate after m iterations is that of an m-iteration
    run (without annealing), so each (K, m) entry is that decision's answer.
    """
    restarts, checkpoints = tuple(sorted(restarts)), tuple(sorted(checkpoints))
    big = dataclasses.replace(static, restarts=restarts[-1], iterations=checkpoints[-1])
    starts = restart_plans(key, problem, warm_start, params, big)
    z0 = jax.vmap(lambda a: from_actions(a, params))(starts)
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
                jax.vmap(lambda z: to_actions(z, params))(trace.z[best, pick]),
                trace.utility[best, pick],
                seeds + jnp.sum(trace.evals[:k], axis=0),
                jnp.sum(trace.grads[:k], axis=0),
            )
        )
    return PlanGrid(*(jnp.stack(r) for r in zip(*rows)))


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


def lattice_plans(single: np.ndarray, horizon: int) -> np.ndarray:
    """All (L^N, N, 2) sequences of N lattice actions."""
    idx = np.array(list(itertools.product(range(len(single)), repeat=horizon)), np.int64)
    return single[idx]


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
    """One-step look-ahead: the best single lattice action under J with N = 1."""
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
def _utility_jit(actions, problem, params, static):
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

    J is evaluated by the same jitted float32 function; the finite-difference step is
    relative ``rel_step`` (the default 1.5e-8 vanishes in float32). One run per start.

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
            _utility_jit(jnp.asarray(x.reshape(n, 2), jnp.float32), problem, params, static)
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
