"""The planner: autodiff gradient vs finite differences, optax vs the exhaustive lattice,
the study's reference planners' contracts, and the planner's optax loop vs the study's
instrumented one."""

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from avs_jax import belief as bel
from avs_jax import planner as pl
from avs_jax import study
from avs_jax.config import load_config, params_of, static_of

from .conftest import ANGLE_PEAK_PAIRINGS, reference_non_detection

CONFIG = load_config("paper.toml", ["planner.restarts=16", "planner.iterations=100"])
STATIC = static_of(CONFIG)
PARAMS = params_of(CONFIG)
CENTRES = bel.cell_centres(20, 1.0)


def random_problem(seed: int, blobs: int = 3) -> pl.PlanProblem:
    rng = np.random.default_rng(seed)
    means = rng.uniform(0, 20, (blobs, 2))
    widths = rng.uniform(1.0, 4.0, blobs)
    c = np.asarray(CENTRES)
    w = sum(np.exp(-0.5 * np.sum((c - m) ** 2, 1) / s**2) for m, s in zip(means, widths))
    w = w + 1e-3
    occupancy = (rng.random((20, 20)) < 0.08).astype(np.float32)
    pose = np.array([*rng.uniform(2, 18, 2), rng.uniform(-np.pi, np.pi)], np.float32)
    occupancy[int(pose[1]), int(pose[0])] = 0.0
    return pl.PlanProblem(
        jnp.asarray(pose),
        jnp.asarray(w / w.sum(), jnp.float32),
        CENTRES,
        jnp.asarray(nav_grid(occupancy)),
        jnp.zeros((0, 0), jnp.float32),
    )


def nav_grid(coarse: np.ndarray) -> np.ndarray:
    """A (20, 20) grid of 1 m cells as the (200, 200) navigation-map grid of 0.1 m cells."""
    k = round(STATIC.cell_m / STATIC.nav_cell_m)
    return np.kron(coarse, np.ones((k, k), coarse.dtype))


@pytest.mark.parametrize("beta", [100.0, 8.0])
def test_autodiff_gradient_matches_central_differences(beta):
    with jax.enable_x64(True):
        params = jax.tree.map(lambda x: jnp.asarray(x, jnp.float64), PARAMS)
        params = dataclasses.replace(params, beta=jnp.float64(beta))
        for seed in range(4):
            prob = jax.tree.map(lambda x: jnp.asarray(x, jnp.float64), random_problem(seed))
            z = jnp.asarray(np.random.default_rng(seed).normal(0, 0.7, (3, 2)))

            @jax.jit
            def j(z, prob=prob):
                return pl.utility(pl.to_actions(z, params), prob, params, STATIC)

            g = np.asarray(jax.grad(j)(z))
            h = 1e-6
            fd = np.zeros_like(g)
            for i in range(3):
                for k in range(2):
                    e = np.zeros((3, 2))
                    e[i, k] = h
                    fd[i, k] = (float(j(z + e)) - float(j(z - e))) / (2 * h)
            np.testing.assert_allclose(g, fd, rtol=1e-4, atol=1e-7)


@pytest.fixture(scope="module")
def lattice_gaps():
    single = study.action_lattice(float(PARAMS.turn_max), float(PARAMS.step_max), 16, 3)
    plans = jnp.asarray(pl.lattice_plans(single, STATIC.horizon))
    opt = jax.jit(lambda k, p: pl.plan_optax(k, p, jnp.zeros((3, 2)), PARAMS, STATIC))
    lat = jax.jit(lambda p: study.plan_lattice(p, plans, PARAMS, STATIC))
    rows = []
    for seed in range(6):
        prob = random_problem(100 + seed)
        a, b = opt(jax.random.key(seed), prob), lat(prob)
        j_again = float(pl.utility(a.actions, prob, PARAMS, STATIC))
        rows.append((float(a.utility), float(b.utility), j_again, np.asarray(a.actions)))
    return rows


def test_optax_is_within_two_percent_of_the_lattice_optimum(lattice_gaps):
    gaps = np.array([(lat - opt) / abs(lat) for opt, lat, _, _ in lattice_gaps])
    print(
        "\nrelative gap to the 48^3 lattice optimum (negative: optax better):",
        f"median {np.median(gaps):+.4f}, p95 {np.quantile(gaps, 0.95):+.4f}, "
        f"worst {gaps.max():+.4f}",
    )
    assert np.all(gaps <= 0.02)


def test_reported_utility_is_the_utility_of_the_returned_actions(lattice_gaps):
    for opt, _, again, actions in lattice_gaps:
        assert abs(opt - again) < 1e-5
        assert np.all(np.abs(actions[:, 0]) <= float(PARAMS.turn_max) + 1e-6)
        assert np.all((actions[:, 1] >= 0) & (actions[:, 1] <= float(PARAMS.step_max) + 1e-6))


def test_lattice_search_is_exhaustive_on_a_tiny_lattice():
    single = study.action_lattice(float(PARAMS.turn_max), float(PARAMS.step_max), 4, 2)
    plans = pl.lattice_plans(single, 2)
    assert plans.shape == (64, 2, 2)
    static2 = dataclasses.replace(STATIC, horizon=2)
    prob = random_problem(7)
    best = study.plan_lattice(prob, jnp.asarray(plans), PARAMS, static2, batch=7)
    brute = np.asarray(
        jax.jit(jax.vmap(lambda a: pl.utility(a, prob, PARAMS, static2)))(jnp.asarray(plans))
    )
    assert abs(float(best.utility) - brute.max()) < 1e-6
    assert np.allclose(np.asarray(best.actions), plans[int(np.argmax(brute))])


def test_greedy_picks_the_best_single_action():
    single = jnp.asarray(study.action_lattice(float(PARAMS.turn_max), float(PARAMS.step_max), 8, 3))
    prob = random_problem(3)
    g = study.plan_greedy(prob, single, PARAMS, STATIC)
    one = dataclasses.replace(STATIC, horizon=1)
    brute = np.asarray(jax.jit(jax.vmap(lambda a: pl.utility(a[None], prob, PARAMS, one)))(single))
    assert g.actions.shape == (1, 2) and abs(float(g.utility) - brute.max()) < 1e-6


def test_scipy_finite_difference_planner_improves_and_respects_bounds():
    prob = random_problem(5)
    starts = np.asarray(pl.random_actions(jax.random.key(0), (2, 3), PARAMS))
    j0 = max(float(pl.utility(jnp.asarray(s), prob, PARAMS, STATIC)) for s in starts)
    plan, evals = study.plan_scipy_fd(prob, starts, PARAMS, STATIC, maxiter=30)
    assert evals > 2 and float(plan.utility) >= j0 - 1e-6
    a = np.asarray(plan.actions)
    assert np.all(np.abs(a[:, 0]) <= np.pi + 1e-6) and np.all((a[:, 1] >= 0) & (a[:, 1] <= 1))
    again = float(pl.utility(plan.actions, prob, PARAMS, STATIC))
    assert abs(again - float(plan.utility)) < 1e-6


@pytest.mark.parametrize("optimizer", pl.OPTIMIZERS)
def test_optimise_from_is_the_final_record_of_the_study_trace(optimizer):
    """The planner's optax loop and the study's instrumented one give the same best iterate,
    bit for bit, with and without β annealing, in one segment or split at a checkpoint."""
    static = dataclasses.replace(STATIC, optimizer=optimizer, iterations=12)
    clean = jax.jit(lambda z, p, q: pl.optimise_from(z, p, q, static))
    traced = {
        cps: jax.jit(lambda z, p, q, cps=cps: study.optimise_trace(z, p, q, static, cps))
        for cps in (None, (5, 12))
    }
    for anneal in (0.0, 2.0):
        params = dataclasses.replace(PARAMS, beta_anneal_from=jnp.float32(anneal))
        for seed in range(3):
            prob = random_problem(200 + seed)
            z0 = jax.random.normal(jax.random.key(seed), (STATIC.horizon, 2))
            z, j = clean(z0, prob, params)
            for cps, fn in traced.items():
                trace = fn(z0, prob, params)
                case = f"{optimizer} anneal={anneal} seed={seed} checkpoints={cps}"
                np.testing.assert_array_equal(np.asarray(trace.z[-1]), np.asarray(z), case)
                np.testing.assert_array_equal(np.asarray(trace.utility[-1]), np.asarray(j), case)


def test_rollout_follows_the_action_model():
    poses = np.asarray(
        pl.rollout(jnp.array([1.0, 2.0, 0.0]), jnp.array([[np.pi / 2, 1.0], [-np.pi / 2, 0.5]]))
    )
    np.testing.assert_allclose(poses, [[1.0, 3.0, np.pi / 2], [1.5, 3.0, 0.0]], atol=1e-6)


def test_warm_start_round_trip():
    a = pl.random_actions(jax.random.key(1), (3,), PARAMS) * 0.99
    back = pl.to_actions(pl.from_actions(a, PARAMS), PARAMS)
    np.testing.assert_allclose(np.asarray(back), np.asarray(a), atol=2e-3)


def test_occupied_and_outside_poses_are_penalised():
    prob = random_problem(2)
    free = prob._replace(obstacles=jnp.zeros((200, 200)))
    full = prob._replace(obstacles=jnp.ones((200, 200)))
    a = jnp.array([[0.0, 1.0]] * 3)
    assert float(pl.utility(a, full, PARAMS, STATIC)) < float(pl.utility(a, free, PARAMS, STATIC))
    edge = free._replace(pose=jnp.array([0.5, 10.0, np.pi]))
    inside = free._replace(pose=jnp.array([10.0, 10.0, np.pi]))
    p_edge = float(pl.penalty(pl.rollout(edge.pose, a), edge.pose, edge.obstacles, PARAMS, STATIC))
    p_in = float(
        pl.penalty(pl.rollout(inside.pose, a), inside.pose, inside.obstacles, PARAMS, STATIC)
    )
    assert p_edge > 0 and p_in == 0


def test_a_reachability_aware_plan_stays_out_of_a_closed_pen():
    """All belief mass over a closed 6 m pen beside the robot (free inside, walls all round)
    and 2 m steps: the plan on the map's goal cost alone jumps over the wall into the pen,
    where the stack has no path; on the reachability-aware goal cost every planned pose is
    one the robot can reach."""
    from avs_jax.navigation.costmap import cell_centres, cell_of, inflate
    from avs_jax.navigation.field import reachable_goal_cost

    config = load_config("paper.toml", ["planner.restarts=16", "planner.step_max_m=2"])
    static, params = static_of(config), params_of(config)
    pen = np.array([14.5, 12.5])
    nav = np.asarray(cell_centres(static))
    inside = np.all(np.abs(nav - pen) < 3.0, axis=-1)
    ring = np.all(np.abs(nav - pen) < 3.1, axis=-1)
    log_odds = np.where(ring & ~inside, 2.0, -0.4).astype(np.float32)
    costmap = inflate(jnp.asarray(log_odds), params, static)
    pose = jnp.array([10.8, 12.5, 0.0], jnp.float32)
    belief = np.full(static.n_cells, 1e-6, np.float32)
    belief[np.all(np.abs(np.asarray(CENTRES) - pen) < 3.0, axis=-1)] = 1.0
    blind = pl.PlanProblem(
        pose,
        jnp.asarray(belief / belief.sum()),
        CENTRES,
        costmap.goal_cost,
        jnp.zeros((0, 0), jnp.float32),
    )
    aware = blind._replace(obstacles=reachable_goal_cost(costmap, pose[:2], params, static))
    plan = jax.jit(lambda k, p: pl.plan_optax(k, p, jnp.zeros((3, 2)), params, static))

    def in_pen(problem):
        poses = pl.rollout(pose, plan(jax.random.key(0), problem).actions)
        ij, _ = cell_of(poses[:, :2], static)
        return inside[np.asarray(ij[..., 0]), np.asarray(ij[..., 1])]

    assert in_pen(blind).all()
    assert not in_pen(aware).any()


def detection_gain_reference(actions, prob, params, peak_one):
    """Σ b (1 - Π_i P(D̄ | s_i)) over a plan's poses, float64, no range cut-off."""
    model = {k: float(getattr(params, k)) for k in ("sigma", "d_max", "d_min", "alpha", "beta")}
    model["p_dmax"] = float(params.p_dmax)
    x, y, phi = (float(v) for v in prob.pose)
    c = np.asarray(prob.centres, np.float64)
    miss = np.ones(len(c))
    for turn, step in np.asarray(actions, np.float64):
        phi += turn
        x, y = x + step * np.cos(phi), y + step * np.sin(phi)
        miss *= reference_non_detection((x, y, phi), c, peak_one, **model)
    return float(np.sum(np.asarray(prob.belief, np.float64) * (1.0 - miss)))


@pytest.mark.parametrize(
    ("robot_peak_one", "in_j", "j_is_peak_one"),
    ANGLE_PEAK_PAIRINGS,
)
def test_j_follows_planner_angle_peak(robot_peak_one, in_j, j_is_peak_one):
    """J's detection gain is the float64 Σ b (1 - Π P(D̄)) with the angle model that
    ``planner.angle_peak`` picks, whatever the robot's model is (the belief update keeps that
    one: ``sensor.angle_peak_one``)."""
    config = load_config(
        "paper.toml",
        [
            f"sensor.angle_peak_one={str(robot_peak_one).lower()}",
            f'planner.angle_peak="{in_j}"',
            "sensor.range_cutoff=false",
        ],
    )
    static, params = static_of(config), params_of(config)
    assert static.angle_peak_one is robot_peak_one
    prob = random_problem(5)
    actions = jnp.array([[0.4, 1.0], [-1.2, 0.8], [2.0, 0.5]], jnp.float32)
    gain = float(pl.utility_terms(actions, prob, params, static).detection_gain)
    expected = detection_gain_reference(actions, prob, params, j_is_peak_one)
    other = detection_gain_reference(actions, prob, params, not j_is_peak_one)
    assert abs(expected - other) > 0.2 * expected  # the two angle models are told apart
    np.testing.assert_allclose(gain, expected, rtol=1e-4)
