"""Tests of avs_jax.attention.ica: FastICA on known sources, training images and patches, the
shipped basis (sparse, localised filters), argument errors and the command line."""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest
from numpy.lib.stride_tricks import sliding_window_view

from avs_jax.attention import ica
from avs_jax.attention.aim import filter_responses, load_basis
from avs_jax.config import load_config

SMALL = ["camera.width=48", "camera.height=36"]  # fits the 21 x 21 filters, compiles fast


@pytest.fixture(scope="module")
def small_config():
    return load_config("paper.toml", SMALL)


@pytest.fixture(scope="module")
def fresh_images(small_config) -> np.ndarray:
    """Images from layouts and poses the shipped basis was not trained on (seed 1)."""
    return ica.render_training_images(small_config, 24, seed=1, layouts=4)


# --------------------------------------------------------------------------------------------
# FastICA
# --------------------------------------------------------------------------------------------


def test_fastica_recovers_laplace_sources():
    rng = np.random.default_rng(3)
    n, d, N = 4, 7, 20000
    S = rng.laplace(size=(n, N))
    A = rng.standard_normal((d, n))
    X = (A @ S).T + rng.standard_normal(d)  # (N, d) with an offset
    res = ica.fastica(X, n_components=n, seed=0)
    assert res.converged
    assert res.filters.shape == (n, d) and res.mixing.shape == (d, n)
    est = res.filters @ (X - res.mean).T
    np.testing.assert_allclose(est.var(axis=1), 1.0, atol=1e-6)  # whitened sources
    np.testing.assert_allclose(res.filters @ res.mixing, np.eye(n), atol=1e-9)
    corr = np.abs(np.corrcoef(est, S)[:n, n:])
    best = corr.max(axis=1)
    print("FastICA |corr| with the true sources:", np.round(best, 4))
    assert sorted(corr.argmax(axis=1)) == list(range(n))  # a permutation
    assert best.min() > 0.95
    assert np.all(np.mean(est**3, axis=1) >= 0)  # the sign convention: positive skew


def test_fastica_bad_arguments():
    X = np.random.default_rng(0).laplace(size=(100, 5))
    with pytest.raises(ValueError, match=r"n_components = 6: must be an integer in \[1, 5\]"):
        ica.fastica(X, n_components=6)
    with pytest.raises(ValueError, match=r"n_components = 0"):
        ica.fastica(X, n_components=0)
    with pytest.raises(ValueError, match=r"X: shape \(100,\)"):
        ica.fastica(X[:, 0], n_components=1)
    with pytest.raises(ValueError, match=r"tol = 0: must be a finite number > 0"):
        ica.fastica(X, n_components=2, tol=0)
    with pytest.raises(ValueError, match=r"max_iter = 0"):
        ica.fastica(X, n_components=2, max_iter=0)
    rank2 = X[:, :2] @ np.ones((2, 5)) + np.arange(5.0)  # rank 2 in 5 dimensions
    rank2[:, 1] += X[:, 2]
    with pytest.raises(ValueError, match=r"rank below n_components = 4"):
        ica.fastica(rank2, n_components=4)
    with pytest.raises(ValueError, match=r"NaN or infinite"):
        ica.fastica(np.where(X > 2, np.nan, X), n_components=2)


# --------------------------------------------------------------------------------------------
# Training images and patches
# --------------------------------------------------------------------------------------------


def test_render_training_images(small_config, fresh_images):
    images = fresh_images
    assert images.shape == (24, 36, 48, 3) and images.dtype == np.uint8
    spread = images.reshape(len(images), -1).std(axis=1)
    assert spread.min() > 5, spread  # every image has structure, none is constant
    again = ica.render_training_images(small_config, 5, seed=1, layouts=4)
    other = ica.render_training_images(small_config, 5, seed=2, layouts=4)
    assert again.shape == (5, 36, 48, 3)
    # Same seed, same layouts and poses: image 0 of layout 0 is the same in both runs.
    np.testing.assert_array_equal(again[0], images[0])
    assert np.abs(other.astype(int) - again.astype(int)).mean() > 1


def test_render_training_images_bad_arguments(small_config):
    with pytest.raises(ValueError, match=r"count = 0: must be an integer >= 1"):
        ica.render_training_images(small_config, 0)
    with pytest.raises(ValueError, match=r"seed = -1: must be an integer >= 0"):
        ica.render_training_images(small_config, 2, seed=-1)
    with pytest.raises(ValueError, match=r"layouts = 1001: must be an integer in \[1, 1000\]"):
        ica.render_training_images(small_config, 2, layouts=1001)


def test_sample_patches_layout_matches_aim():
    rng = np.random.default_rng(1)
    image = rng.integers(0, 256, (9, 11, 3), dtype=np.uint8)
    p = 4
    patches = ica.sample_patches(image[None], 50, patch=p, seed=2)
    assert patches.shape == (50, p * p * 3) and patches.dtype == np.float64
    assert 0.0 <= patches.min() and patches.max() <= 1.0
    windows = sliding_window_view(image / 255.0, (p, p, 3)).reshape(-1, p * p * 3)
    for row in patches:  # each patch is some window, flattened row-major (i, j, c)
        assert np.any(np.all(np.abs(windows - row) < 1e-12, axis=1))
    # A filter row reshaped to (p, p, 3) is the AIM correlation kernel of that patch layout.
    filt = rng.standard_normal((1, p * p * 3))
    aim = filter_responses(image / 255.0, filt.reshape(1, p, p, 3))[0]
    np.testing.assert_allclose(aim.ravel(), windows @ filt[0], atol=1e-9)
    assert ica.sample_patches(image[None], 10, patch=p, dtype=np.float32).dtype == np.float32


def test_sample_patches_bad_arguments(fresh_images):
    with pytest.raises(ValueError, match=r"patch = 37: must be an integer in \[1, 36\]"):
        ica.sample_patches(fresh_images, 10, patch=37)
    with pytest.raises(ValueError, match=r"count = 0: must be an integer >= 1"):
        ica.sample_patches(fresh_images, 0)
    with pytest.raises(ValueError, match=r"images: shape \(36, 48, 3\)"):
        ica.sample_patches(fresh_images[0], 10)
    with pytest.raises(ValueError, match=r"float values span \[\d+, \d+\]; allowed: \[0, 1\]"):
        ica.sample_patches(fresh_images.astype(np.float32), 10)


def test_train_basis_bad_arguments(small_config):
    with pytest.raises(ValueError, match=r"n_images = 0: must be an integer >= 1"):
        ica.train_basis(small_config, 0, 1000)
    with pytest.raises(ValueError, match=r"patch = 37: must be an integer in \[1, 36\]"):
        ica.train_basis(small_config, 4, 1000, patch=37)
    with pytest.raises(ValueError, match=r"n_components = 28: must be an integer in \[1, 27\]"):
        ica.train_basis(small_config, 4, 1000, n_components=28, patch=3)
    with pytest.raises(ValueError, match=r"n_patches = 25: must be an integer >= 26"):
        ica.train_basis(small_config, 4, 25)


# --------------------------------------------------------------------------------------------
# The shipped basis
# --------------------------------------------------------------------------------------------


def test_shipped_basis_is_sparse_and_localised(fresh_images):
    basis = load_basis(ica.DEFAULT_BASIS)
    assert basis.shape == (25, 21, 21, 3) and basis.dtype == np.float32
    meta = json.loads(ica.metadata_path(ica.DEFAULT_BASIS).read_text())
    assert meta["shape"] == [25, 21, 21, 3] and meta["command"].startswith("python -m")

    patches = ica.sample_patches(fresh_images, 20000, patch=21, seed=7)
    gauss = np.random.default_rng(0).standard_normal(basis.shape)
    kurt, kurt_g = ica.filter_kurtosis(basis, patches), ica.filter_kurtosis(gauss, patches)
    loc, loc_g = ica.localisation(basis), ica.localisation(gauss)
    print(
        f"\nshipped basis on fresh 48x36 renders: excess kurtosis mean {kurt.mean():.2f} "
        f"median {np.median(kurt):.2f} min {kurt.min():.2f}; Gaussian filters mean "
        f"{kurt_g.mean():.2f} median {np.median(kurt_g):.2f}"
        f"\nlocalisation (best 11x11 energy share): shipped mean {loc.mean():.3f} min "
        f"{loc.min():.3f}; Gaussian filters mean {loc_g.mean():.3f} max {loc_g.max():.3f}"
    )
    assert kurt.mean() > 1.0 and np.median(kurt) > 1.0
    assert np.median(kurt) > np.median(kurt_g) + 2.0
    assert loc.mean() > loc_g.mean() + 0.1
    assert np.mean(loc > loc_g.max()) > 0.8


# --------------------------------------------------------------------------------------------
# Training end to end and the command line
# --------------------------------------------------------------------------------------------


def test_train_basis_tiny(small_config):
    basis, info = ica.train_basis(small_config, 8, 4000, n_components=8, patch=7, seed=3, layouts=2)
    assert basis.shape == (8, 7, 7, 3) and basis.dtype == np.float32
    assert np.isfinite(basis).all()
    assert info["ica_converged"] and info["layout_indices"] == [13000, 13001]
    print(f"\ntiny basis: excess kurtosis mean {info['excess_kurtosis_mean']:.2f}")
    assert info["excess_kurtosis_mean"] > 1.0


def test_command_line_train_and_show(tmp_path, capsys):
    out = tmp_path / "b.npz"
    sets = [a for s in SMALL for a in ("--set", s)]
    argv = ["train", "--out", str(out), *sets, "--images", "4", "--patches", "2000"]
    argv += ["--components", "6", "--patch", "5", "--layouts", "2", "--seed", "4"]
    assert ica.main(argv) == 0
    basis = load_basis(out)
    assert basis.shape == (6, 5, 5, 3)
    meta = json.loads((tmp_path / "b.json").read_text())
    assert meta["n_images"] == 4 and meta["seed"] == 4 and meta["overrides"] == SMALL
    assert meta["resolved_config"]["camera"]["width"] == 48 and "date_utc" in meta

    png = tmp_path / "grid.png"
    assert ica.main(["show", "--basis", str(out), "--out", str(png), "--scale", "3"]) == 0
    grid = cv2.imread(str(png))
    assert grid.shape == (2 * (5 * 3 + 2) + 2, 3 * (5 * 3 + 2) + 2, 3)  # 6 filters: 2 x 3

    capsys.readouterr()
    assert ica.main(["train", "--out", str(out), *sets, "--images", "0"]) == 2
    assert "n_images = 0: must be an integer >= 1" in capsys.readouterr().err
    assert ica.main(["show", "--basis", str(tmp_path / "none.npz"), "--out", str(png)]) == 2
    assert "does not exist" in capsys.readouterr().err
