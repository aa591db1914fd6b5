"""The n-step trajectory planner: action model, utility J and the optax planner.

An action u_i = (Δφ_i, ℓ_i) turns by Δφ_i ∈ [-Δφ_max, Δφ_max], then moves ℓ_i ∈ [0, ℓ_max]
forward. A plan is (N, 2) float32. The utility of a plan from pose s_0 (paper eq. 12):

    J(u) = 1 - Σ_τ b(τ) Π_i P(D̄ | s_i, τ) · H(s_N, τ),   H = 1 - λ^(‖s_N - τ‖ / V)

minus smooth penalties for poses in the inflated navigation map's obstacles and near or
outside the map edge. With ``planner.occlusion_aware`` a pose's detection of a cell is
scaled by the cell's visibility from it over the navigation map
(:mod:`avs_jax.navigation.visibility`): P(D̄) = 1 - v · (1 - P(D̄)). J's angle model is the
robot's (``sensor.angle_peak_one``) unless ``planner.angle_peak`` fixes it.

The planner, :func:`plan_optax`, maximises J with autodiff gradients and optax (Adam, SGD
with momentum or L-BFGS, see :data:`OPTIMIZERS`): K restarts (one warm, the others seeded by
a coarse plan lattice) in a vmap, M iterations each in a ``lax.scan`` (:func:`optimise_from`),
the best iterate of the best restart wins. The planner study (:mod:`avs_jax.study`) builds
its instrumented runs and reference planners on the same steps.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
import optax

from avs_jax.config import Params, Static
from avs_jax.grids import bilinear
from avs_jax.navigation.visibility import ViewTable, visible_from
from avs_jax.sensing.model import non_detection, peak_one_of


class PlanProblem(NamedTuple):
    """One decision: the inputs of J other than the plan.

    pose: (3,) float32 (x, y, φ); belief: (G,) float32; centres: (G, 2) float32;
    obstacles: (m, m) float32 in [0, 1], indexed [iy, ix]: the inflated navigation map's
    goal cost (``nav_cell_m`` cells; with ``planner.reachability_aware`` 1 also at cells the
    stack has no path to), or with navigation off the camera's occupancy of the belief
    cells; geodesic: (G, G) float32 wall-respecting distances between belief cells for
    ``planner.heuristic_distance = "geodesic"``, else (0, 0); view: with
    ``planner.occlusion_aware`` the :class:`ViewTable` of the belief cells
    around the robot, which J's detection then respects, else None (J is occlusion-blind).
    """

    pose: jax.Array
    belief: jax.Array
    centres: jax.Array
    obstacles: jax.Array
    geodesic: jax.Array
    view: ViewTable | None = None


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


def penalty(
    poses: jax.Array, start: jax.Array, obstacles: jax.Array, params: Params, static: Static
) -> jax.Array:
    """Obstacle and map-bounds penalty of a trajectory: (N, 3) poses -> () float32.

    With navigation the obstacle cost is sampled at the planned poses only, which are the
    navigation stack's goals (it routes between them); without, the occupancy is sampled at
    every pose and at each segment's midpoint, since the robot drives the straight segments.
    The bounds term is quadratic in the distance by which a pose comes closer than
    ``margin`` to the edge.
    """
    xy = poses[:, :2]
    if static.nav_enabled:
        occ = jnp.sum(bilinear(obstacles, xy, static.nav_cell_m))
    else:
        prev = jnp.concatenate([start[None, :2], xy[:-1]], axis=0)
        samples = jnp.concatenate([xy, 0.5 * (xy + prev)], axis=0)
        occ = jnp.sum(bilinear(obstacles, samples, static.cell_m))
    lo = jax.nn.relu(params.margin - xy)
    hi = jax.nn.relu(xy - (static.size_m - params.margin))
    return params.obstacle_penalty * occ + params.bounds_penalty * jnp.sum(lo**2 + hi**2)


def travel_distance(problem: PlanProblem, xy: jax.Array, static: Static) -> jax.Array:
    """(G,) float32 distance from a (2,) point to every belief cell: Euclidean, or with the
    geodesic heuristic the cell-to-cell geodesic distances bilinearly interpolated at the
    point's position (differentiable in it)."""
    if static.heuristic_distance == "geodesic":
        n = static.grid_side
        rows = problem.geodesic.T.reshape(-1, n, n)  # (G targets, n, n) over source cells
        return jax.vmap(lambda g: bilinear(g, xy, static.cell_m))(rows)
    return jnp.sqrt(jnp.sum((problem.centres - xy) ** 2, axis=-1) + 1e-12)


class UtilityTerms(NamedTuple):
    """J's parts for one plan, each () float32: J = 1 - heuristic_term - penalty.

    detection_gain: Σ b (1 - Π P(D̄)), the belief mass the plan's views would clear;
    heuristic_term: Σ b Π P(D̄) H; penalty: obstacle and bounds penalty; poses: (N, 3).
    """

    detection_gain: jax.Array
    heuristic_term: jax.Array
    penalty: jax.Array
    poses: jax.Array


def utility_terms(
    actions: jax.Array,
    problem: PlanProblem,
    params: Params,
    static: Static,
    beta: jax.Array | None = None,
) -> UtilityTerms:
    """The :class:`UtilityTerms` of a constrained (N, 2) plan (see :func:`utility`)."""
    beta = params.beta if beta is None else beta
    poses = rollout(problem.pose, actions)
    cutoff = "smooth" if static.range_cutoff else "off"
    peak_one = peak_one_of(static.planner_angle_peak, static.angle_peak_one)
    pnd = jax.vmap(lambda s: non_detection(s, problem.centres, params, peak_one, beta, cutoff))(
        poses
    )
    if problem.view is not None:
        seen = jax.vmap(lambda s: visible_from(problem.view, s[:2]))(poses)
        pnd = 1.0 - seen * (1.0 - pnd)
    dist = travel_distance(problem, poses[-1, :2], static)
    heuristic = 1.0 - jnp.power(params.heuristic_lambda, dist / params.heuristic_speed)
    miss = jnp.prod(pnd, axis=0)
    return UtilityTerms(
        jnp.sum(problem.belief * (1.0 - miss)),
        jnp.sum(problem.belief * miss * heuristic),
        penalty(poses, problem.pose, problem.obstacles, params, static),
        poses,
    )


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
    t = utility_terms(actions, problem, params, static, beta)
    return 1.0 - t.heuristic_term - t.penalty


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


def beta_schedule(params: Params, iterations: int) -> jax.Array:
    """(M,) float32 β per iteration: geometric from ``beta_anneal_from`` to β over the first
    80 % of the iterations when annealing (``beta_anneal_from > 0``), else β throughout."""
    anneal = params.beta_anneal_from > 0
    start = jnp.where(anneal, params.beta_anneal_from, params.beta)
    ramp = max(1, int(0.8 * iterations))
    fraction = jnp.minimum(jnp.arange(iterations) / ramp, 1.0)
    return start * (params.beta / start) ** fraction


class Iterate(NamedTuple):
    """The carry of one optax run.

    z: (N, 2) float32 current unconstrained plan; opt_state: the optimiser's state pytree;
    best_z: (N, 2) float32 best iterate judged so far; best_j: () float32 its J (true β).
    """

    z: jax.Array
    opt_state: optax.OptState
    best_z: jax.Array
    best_j: jax.Array


def start_iterate(z0: jax.Array, static: Static) -> Iterate:
    """The carry before the first iteration from unconstrained (N, 2) ``z0`` (none judged)."""
    return Iterate(z0, make_optimizer(static).init(z0), z0, jnp.asarray(-jnp.inf, jnp.float32))


def optimise_step(
    it: Iterate,
    beta: jax.Array,
    problem: PlanProblem,
    params: Params,
    static: Static,
    judged: bool,
    grad_fn: Callable[[jax.Array], tuple[jax.Array, jax.Array]] | None = None,
) -> Iterate:
    """One optax iteration: judge ``it.z`` by J with the true β (keep it if it beats
    ``it.best_j``), then step along dJ/dz of J with angle-model β ``beta`` () float32.

    ``judged`` evaluates J a second time with the true β (needed only while β is annealed;
    otherwise ``beta`` is the true β). ``grad_fn(z) -> (J, dJ/dz)`` replaces autodiff (the
    study's finite differences); L-BFGS needs autodiff for its line search.
    """

    def objective(z, beta=None):
        return utility(to_actions(z, params), problem, params, static, beta)

    if grad_fn is None:
        j_beta, g = jax.value_and_grad(objective)(it.z, beta)
        j = objective(it.z) if judged else j_beta
    else:
        j, g = grad_fn(it.z)
        j_beta = j
    better = j > it.best_j
    best_z = jnp.where(better, it.z, it.best_z)
    best_j = jnp.where(better, j, it.best_j)
    opt = make_optimizer(static)
    neg = jax.tree.map(jnp.negative, g)
    if static.optimizer == "lbfgs":
        updates, state = opt.update(
            neg,
            it.opt_state,
            it.z,
            value=-j_beta,
            grad=neg,
            value_fn=lambda x: -objective(x, beta),
        )
    else:
        updates, state = opt.update(neg, it.opt_state, it.z)
    return Iterate(optax.apply_updates(it.z, updates), state, best_z, best_j)


def scan_iterations(step: Callable, carry, betas: jax.Array, params: Params):
    """Run ``step(carry, beta, judged) -> carry`` over the (m,) float32 β schedule ``betas``
    in a ``lax.scan``; returns the last carry.

    One ``lax.cond`` on annealing (``beta_anneal_from > 0``), not one per iteration: an
    annealed run follows ``betas`` and judges each iterate again with the true β; a plain run
    uses the true β throughout and is spared that second evaluation.
    """

    def run(c, bs, judged):
        return jax.lax.scan(lambda c, b: (step(c, b, judged), None), c, bs)[0]

    return jax.lax.cond(
        params.beta_anneal_from > 0,
        lambda c: run(c, betas, True),
        lambda c: run(c, jnp.full_like(betas, params.beta), False),
        carry,
    )


def best_iterate(
    it: Iterate, problem: PlanProblem, params: Params, static: Static
) -> tuple[jax.Array, jax.Array]:
    """The best of ``it``'s judged iterates and its current one (not yet judged): ((N, 2)
    float32 unconstrained plan, () float32 its J with the true β)."""
    j = utility(to_actions(it.z, params), problem, params, static)
    better = j > it.best_j
    return jnp.where(better, it.z, it.best_z), jnp.where(better, j, it.best_j)


def optimise_from(
    z0: jax.Array, problem: PlanProblem, params: Params, static: Static
) -> tuple[jax.Array, jax.Array]:
    """M = ``static.iterations`` optax iterations from unconstrained (N, 2) ``z0`` on
    autodiff gradients of J (β annealed along :func:`beta_schedule` if asked).

    Returns the best iterate (judged with the true β): ((N, 2) float32 z, () float32 its J).
    """

    def step(it, beta, judged):
        return optimise_step(it, beta, problem, params, static, judged)

    betas = beta_schedule(params, static.iterations)
    it = scan_iterations(step, start_iterate(z0, static), betas, params)
    return best_iterate(it, problem, params, static)


def lattice_plans(single: np.ndarray, horizon: int) -> np.ndarray:
    """All (L^N, N, 2) sequences of N actions of the (L, 2) lattice ``single``."""
    idx = np.array(list(itertools.product(range(len(single)), repeat=horizon)), np.int64)
    return single[idx]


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
