"""Line of sight over the navigation map (J's occlusion model): the same algorithm in numpy
float64, the guarantee that no cell is seen through an occupied cell, the table's bilinear
read, and J's detection behind a wall."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from avs_jax import belief as bel
from avs_jax import planner as pl
from avs_jax.config import load_config, params_of, static_of
from avs_jax.navigation import visibility as vis

CONFIG = load_config("paper.toml", ["belief.occlusion_aware=true", "planner.occlusion_aware=true"])
STATIC = static_of(CONFIG)
PARAMS = params_of(CONFIG)
CENTRES = bel.cell_centres(STATIC.grid_side, STATIC.cell_m)


def random_map(seed: int, walls: int = 12) -> np.ndarray:
    """(S, S) float32 log-odds: random wall segments (occupied, 2.0), free space and unknown."""
    rng = np.random.default_rng(seed)
    side = STATIC.nav_side
    lo = np.where(rng.random((side, side)) < 0.5, -0.4, 0.0).astype(np.float32)
    for _ in range(walls):
        x, y = rng.integers(0, side, 2)
        length = rng.integers(5, 60)
        if rng.random() < 0.5:
            lo[y, x : x + length] = 2.0
        else:
            lo[y : y + length, x] = 2.0
    lo[rng.random((side, side)) < 0.002] = 2.0  # isolated single cells
    return lo


def numpy_line_of_sight(log_odds: np.ndarray, origins: np.ndarray) -> np.ndarray:
    """The documented view model in float64: samples (k + ½)/32 of the way to half a belief
    cell short of the centre, skipped within SKIP_M, blocked by a dilated occupied cell."""
    occupied = np.pad(log_odds > 0, 1)
    side = log_odds.shape[0]
    opaque = np.zeros((side, side), bool)
    for dy in range(3):
        for dx in range(3):
            opaque |= occupied[dy : dy + side, dx : dx + side]
    c = np.asarray(CENTRES, np.float64)
    delta = c[None] - origins[:, None].astype(np.float64)
    d = np.sqrt(np.sum(delta**2, -1))
    stop = d - 0.5 * STATIC.cell_m
    visible = np.ones(d.shape, bool)
    for k in range(vis.SAMPLES):
        r = (k + 0.5) / vis.SAMPLES * stop
        xy = origins[:, None] + (r / np.maximum(d, 1e-6))[..., None] * delta
        ij = np.floor(xy / STATIC.nav_cell_m).astype(np.int64)
        inside = np.all((ij >= 0) & (ij < side), -1)
        ij = np.clip(ij, 0, side - 1)
        visible &= ~(opaque[ij[..., 1], ij[..., 0]] & inside & (r >= vis.SKIP_M))
    return visible


@pytest.fixture(scope="module")
def line_of_sight():
    return jax.jit(
        lambda lo, origins: vis.line_of_sight(vis.opaque_cells(lo), origins, CENTRES, STATIC)
    )


def origins_for(seed: int, count: int = 64) -> np.ndarray:
    return np.random.default_rng(100 + seed).uniform(0.5, 19.5, (count, 2)).astype(np.float32)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_line_of_sight_equals_the_numpy_float64_model(line_of_sight, seed):
    lo, origins = random_map(seed), origins_for(seed)
    got = np.asarray(line_of_sight(jnp.asarray(lo), jnp.asarray(origins)))
    want = numpy_line_of_sight(lo, origins)
    assert set(np.unique(got)) <= {0.0, 1.0}
    differ = np.mean(got.astype(bool) != want)
    assert differ <= 1e-3, f"{differ:.2%} of (point, cell) pairs differ"  # float32 floors
    assert 0.1 < want.mean() < 0.9  # the maps hide some cells and show others


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_no_cell_is_seen_through_an_occupied_cell(line_of_sight, seed):
    """A dense float64 walk of each segment within d_max (away from its ends) that enters an
    occupied, undilated cell must give 'hidden'."""
    lo, origins = random_map(seed), origins_for(seed)
    got = np.asarray(line_of_sight(jnp.asarray(lo), jnp.asarray(origins))).astype(bool)
    c = np.asarray(CENTRES, np.float64)
    delta = c[None] - origins[:, None].astype(np.float64)
    d = np.sqrt(np.sum(delta**2, -1))
    stop = d - 0.5 * STATIC.cell_m
    near = (stop <= float(PARAMS.d_max)) & (stop > vis.SKIP_M + 0.2)
    side = STATIC.nav_side
    crossed = np.zeros(d.shape, bool)
    for t in np.linspace(0.0, 1.0, 600):
        r = vis.SKIP_M + 0.1 + t * (stop - vis.SKIP_M - 0.2)
        xy = origins[:, None] + (r / d)[..., None] * delta
        ij = np.clip(np.floor(xy / STATIC.nav_cell_m).astype(np.int64), 0, side - 1)
        crossed |= lo[ij[..., 1], ij[..., 0]] > 0
    check = near & crossed
    assert check.sum() > 100
    assert not np.any(got[check]), f"{int(np.sum(got[check]))} cells seen through a wall"


def test_open_space_is_visible_and_the_table_reads_it_at_the_lattice_points():
    lo = jnp.asarray(np.full((STATIC.nav_side,) * 2, -0.4, np.float32))
    position = jnp.array([9.3, 7.6], jnp.float32)
    view = jax.jit(lambda lo, p: vis.view_table(lo, p, CENTRES, STATIC))(lo, position)
    assert view.table.shape == (vis.lattice_side(STATIC),) * 2 + (STATIC.n_cells,)
    assert np.all(np.asarray(view.table) == 1.0)
    walled = np.asarray(lo).copy()
    walled[:, 105] = 2.0  # a wall at x = 10.5 m
    view = vis.view_table(jnp.asarray(walled), position, CENTRES, STATIC)
    opaque = vis.opaque_cells(jnp.asarray(walled))
    half = (vis.lattice_side(STATIC) - 1) // 2
    for iy, ix in [(half, half), (0, 0), (half + 3, half - 5)]:
        point = position + (jnp.array([ix, iy], jnp.float32) - half) * vis.LATTICE_M
        direct = vis.line_of_sight(opaque, point[None], CENTRES, STATIC)[0]
        np.testing.assert_array_equal(np.asarray(vis.visible_from(view, point)), direct)
    seen = np.asarray(vis.visible_from(view, position)).reshape(STATIC.grid_side, -1)
    assert np.all(seen[:, 11:] == 0) and np.all(seen[:, :10] == 1)


def test_j_counts_no_detection_behind_a_wall():
    """All belief mass in the cell just behind a wall 1.5 m ahead: the occlusion-blind J
    expects to clear much of it from one step closer; with the view table it expects none,
    and its gradient is finite."""
    walled = np.full((STATIC.nav_side,) * 2, -0.4, np.float32)
    walled[:, 100] = 2.0  # x = 10.0 m
    pose = jnp.array([8.5, 10.5, 0.0], jnp.float32)
    belief = np.full(STATIC.n_cells, 1e-6, np.float32)
    belief[10 * STATIC.grid_side + 10] = 1.0  # the cell centred at (10.5, 10.5)
    belief = jnp.asarray(belief / belief.sum())
    obstacles = jnp.zeros((STATIC.nav_side,) * 2, jnp.float32)
    blind = pl.PlanProblem(pose, belief, CENTRES, obstacles, jnp.zeros((0, 0), jnp.float32))
    aware = blind._replace(view=vis.view_table(jnp.asarray(walled), pose[:2], CENTRES, STATIC))
    actions = jnp.array([[0.0, 0.5], [0.0, 0.0], [0.0, 0.0]], jnp.float32)
    gain_blind = pl.utility_terms(actions, blind, PARAMS, STATIC).detection_gain
    gain_aware = pl.utility_terms(actions, aware, PARAMS, STATIC).detection_gain
    assert float(gain_blind) > 0.5
    assert float(gain_aware) < 1e-4
    grad = jax.grad(lambda u: pl.utility(u, aware, PARAMS, STATIC))(actions)
    assert np.all(np.isfinite(np.asarray(grad)))
