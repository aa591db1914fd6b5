"""The sensor model, priors and belief updates against numpy float64 references."""

import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from avs_jax import belief as bel
from avs_jax.config import Config, params_of
from avs_jax.sensing.model import angle_model, non_detection

from .conftest import reference_non_detection

P = params_of(Config())
CENTRES = np.asarray(bel.cell_centres(20, 1.0), np.float64)


@pytest.mark.parametrize("peak_one", [False, True])
def test_non_detection_matches_numpy(peak_one):
    rng = np.random.default_rng(0)
    for _ in range(5):
        pose = np.array([*rng.uniform(0, 20, 2), rng.uniform(-np.pi, np.pi)])
        got = np.asarray(
            non_detection(
                jnp.asarray(pose, jnp.float32), jnp.asarray(CENTRES, jnp.float32), P, peak_one
            )
        )
        want = reference_non_detection(pose, CENTRES, peak_one)
        # float32 bearings near the FOV edge, raised to β = 100, cost a few 1e-6
        np.testing.assert_allclose(got, want, atol=1e-5)
        assert np.all((got >= 0) & (got <= 1))


def test_angle_model_peak_as_written():
    peak = float(angle_model(jnp.float32(0.0), P.alpha, P.beta))
    assert abs(peak - 100 / (2 * math.gamma(0.01))) < 1e-5 and 0.50 < peak < 0.51
    assert float(angle_model(jnp.float32(0.0), P.alpha, P.beta, peak_one=True)) == 1.0


def test_angle_model_gradient_is_finite_everywhere():
    thetas = jnp.linspace(-jnp.pi, jnp.pi, 1001)
    g = jax.vmap(jax.grad(lambda t: angle_model(t, P.alpha, P.beta)))(thetas)
    assert bool(jnp.all(jnp.isfinite(g)))


def test_priors_match_numpy():
    u = np.asarray(bel.uniform_prior(20))
    np.testing.assert_allclose(u, np.full(400, 1 / 400), rtol=1e-6)
    mean = np.array([6.3, 12.1])
    g = np.asarray(
        bel.gaussian_prior(jnp.asarray(CENTRES, jnp.float32), jnp.asarray(mean), jnp.float32(3.5))
    )
    w = np.exp(-0.5 * np.sum((CENTRES - mean) ** 2, axis=1) / 3.5**2)
    np.testing.assert_allclose(g, w / w.sum(), rtol=1e-5)


def test_negative_update_matches_numpy_and_stays_normalised():
    rng = np.random.default_rng(1)
    b = rng.random(400)
    b /= b.sum()
    b32 = jnp.asarray(b, jnp.float32)
    for _ in range(30):
        pose = np.array([*rng.uniform(0, 20, 2), rng.uniform(-np.pi, np.pi)])
        b32, ok = bel.negative_update(
            b32, jnp.asarray(pose, jnp.float32), jnp.asarray(CENTRES, jnp.float32), P
        )
        assert bool(ok)
        b = reference_non_detection(pose, CENTRES) * b
        b /= b.sum()
        got = np.asarray(b32)
        assert np.all(np.isfinite(got)) and abs(got.sum() - 1) < 1e-5
    np.testing.assert_allclose(np.asarray(b32), b, rtol=1e-4, atol=1e-9)


def test_occlusion_aware_update_keeps_hidden_cells():
    pose = jnp.array([10.0, 10.0, 0.0])
    hidden = jnp.zeros(400, bool).at[10 * 20 + 11].set(True)
    b0 = bel.uniform_prior(20)
    b1, _ = bel.negative_update(b0, pose, jnp.asarray(CENTRES, jnp.float32), P, hidden=hidden)
    b2, _ = bel.negative_update(b0, pose, jnp.asarray(CENTRES, jnp.float32), P)
    assert float(b1[10 * 20 + 11]) > float(b2[10 * 20 + 11])


def test_hidden_cells_are_those_behind_the_horizon_hits():
    pose = jnp.array([2.0, 10.5, 0.0])
    fov = np.deg2rad(110)
    ranges = jnp.full((9,), jnp.inf).at[4].set(3.0)  # the centre column hit a wall at 3 m
    hidden = np.asarray(
        bel.hidden_cells(ranges, pose, jnp.asarray(CENTRES, jnp.float32), fov, 1.0)
    ).reshape(20, 20)
    assert hidden[10, 6] and hidden[10, 15]  # straight ahead, beyond the wall
    assert not hidden[10, 4] and not hidden[10, 0]  # in front of the wall, behind the robot
    assert not hidden[2, 6]  # off to the side, another column that saw nothing


def test_guards_flag_an_empty_or_non_finite_belief():
    zero, ok = bel.normalise(jnp.zeros(400))
    assert not bool(ok) and not bool(jnp.any(jnp.isnan(zero)))
    _, ok = bel.normalise(jnp.full(400, jnp.nan))
    assert not bool(ok)
    cleared, ok = bel.clear_around(
        bel.uniform_prior(20),
        jnp.asarray(CENTRES, jnp.float32),
        jnp.array([10.0, 10.0]),
        jnp.float32(100.0),
    )
    assert not bool(ok)


def test_cell_index_round_trip():
    idx, inside = bel.cell_index(jnp.asarray(CENTRES, jnp.float32), 20, 1.0)
    assert bool(jnp.all(inside)) and np.array_equal(np.asarray(idx), np.arange(400))
    _, inside = bel.cell_index(jnp.array([[-0.1, 3.0], [20.5, 1.0]]), 20, 1.0)
    assert not bool(jnp.any(inside))


def test_range_cutoff_claims_nothing_beyond_d_max():
    """Hard cut-off: P(D̄) is exactly 1 beyond d_max, the model as before within it, and a
    negative update leaves the far cells' belief unchanged but for the common normalisation."""
    rng = np.random.default_rng(4)
    pts = jnp.asarray(CENTRES, jnp.float32)
    for _ in range(5):
        pose = np.array([*rng.uniform(0, 20, 2), rng.uniform(-np.pi, np.pi)])
        p32 = jnp.asarray(pose, jnp.float32)
        hard = np.asarray(non_detection(p32, pts, P, range_cutoff="hard"))
        plain = np.asarray(non_detection(p32, pts, P))
        d = np.hypot(*(CENTRES - pose[:2]).T)
        far = d > 3.0 + 1e-4
        near = d < 3.0 - 1e-4
        assert far.sum() > 300 and np.all(hard[far] == 1.0)
        np.testing.assert_array_equal(hard[near], plain[near])
        assert np.any(plain[far] < 0.95)  # without the cut-off the model claims far cells

        b = jnp.asarray(rng.random(400) + 0.1, jnp.float32)
        b = b / jnp.sum(b)
        updated, ok = bel.negative_update(b, p32, pts, P, range_cutoff=True)
        assert bool(ok)
        ratio = np.asarray(updated)[far] / np.asarray(b)[far]
        np.testing.assert_allclose(ratio, ratio[0], rtol=1e-6)


def test_smooth_range_cutoff_matches_numpy_and_has_gradients():
    rng = np.random.default_rng(5)
    width = float(P.range_cutoff_width)
    pose = np.array([9.3, 10.2, 0.3])
    got = np.asarray(
        non_detection(
            jnp.asarray(pose, jnp.float32),
            jnp.asarray(CENTRES, jnp.float32),
            P,
            range_cutoff="smooth",
        )
    )
    d = np.hypot(*(CENTRES - pose[:2]).T)
    plain = reference_non_detection(pose, CENTRES)
    logistic = 1.0 / (1.0 + np.exp(-(3.0 - d) / width))
    want = np.where(d < 0.4, 1.0, 1.0 - (1.0 - plain) * logistic)
    np.testing.assert_allclose(got, want, atol=1e-5)

    def total(xy):
        s = jnp.concatenate([xy, jnp.array([0.3])])
        return jnp.sum(
            non_detection(s, jnp.asarray(CENTRES, jnp.float32), P, range_cutoff="smooth")
        )

    g = jax.grad(total)(jnp.asarray(rng.uniform(5, 15, 2), jnp.float32))
    assert bool(jnp.all(jnp.isfinite(g))) and float(jnp.linalg.norm(g)) > 0
