"""Training the AIM filter basis: symmetric FastICA on patches of our own rendered scenes.

The paper (after Bruce & Tsotsos) learns the AIM basis by ICA on natural image patches. We
learn ours on what the robot sees: images from the ray-cast camera
(:func:`avs_jax.sensing.camera.render`) at random collision-free poses in procedurally drawn
layouts of the configured scene family.

Conventions (shared by every function here):

- **Patch layout.** A patch is ``image[y : y + p, x : x + p, :]`` of an RGB image in [0, 1],
  flattened in row-major (C) order: element ``k = (i * p + j) * 3 + c`` is row i, column j,
  channel c (R, G, B). ``d = p * p * 3`` (1323 for p = 21).
- **Filters.** :func:`fastica` returns ``filters`` (n, d), the rows of the unmixing matrix
  composed with the PCA whitening, ``filters = W @ K``: the source estimate of a patch x is
  ``s = filters @ (x - mean)``, with unit variance and zero mean on the training patches.
  This is what the MATLAB AIM basis ``B`` holds (rows = filters), but in our row-major layout:
  ``filters[f].reshape(p, p, 3)`` is the (p, p, 3) correlation kernel that
  :func:`avs_jax.attention.aim.filter_responses` applies, i.e. the AIM response at (y, x)
  is ``filters[f] @ patch(y, x)`` (AIM does not subtract ``mean``; that only shifts each
  response by a constant, which its per-filter min-max scaling removes).
- **Order and sign.** Components are sorted by decreasing variance they explain in the data
  (squared norm of their mixing column) and signed so that each source has a positive skew.

The command line (``avs-jax ica``, or ``python -m avs_jax.attention.ica``) has ``train``
(renders, samples, trains, writes the basis with :func:`~avs_jax.attention.aim.save_basis`
plus a sidecar ``.json`` with how it was made) and ``show`` (draws the filters as a grid
image).

The module is longer than the others (about 630 lines) on purpose: it is one offline
pipeline (render, sample, FastICA, diagnostics, command line) bound by the conventions above,
and splitting it would separate the code from the layout it relies on.
"""

from __future__ import annotations

import argparse
import datetime
import functools
import json
import math
import os
import sys
import time
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np

from avs_jax.command_errors import failed
from avs_jax.config import Config, Static, load_config, static_of, to_dict
from avs_jax.usage import add_overrides_option

DEFAULT_BASIS = Path(__file__).resolve().parent / "data" / "basis_room_21x21x3_25.npz"
"""The shipped basis, trained by ``train`` (see ``data/README.md``)."""

TRAINING_LAYOUT_BASE = 10_000
"""Training layouts are ``TRAINING_LAYOUT_BASE + MAX_LAYOUTS * seed + i``: above the indices
of any trial grid of fewer than 10,000 layouts, and disjoint between training seeds."""

MAX_LAYOUTS = 1000
RENDER_BATCH = 16
"""Poses rendered per jitted call (the last batch of a layout is padded)."""

_CHUNK = 8192  # rows per block when accumulating statistics over many patches


class IcaResult(NamedTuple):
    """What :func:`fastica` found (float64).

    filters: (n, d) unmixing rows composed with the whitening (AIM filters, see the module
        docstring); mixing: (d, n) basis vectors, ``x ~ mean + mixing @ s``; mean: (d,);
    explained_variance: (n,) share of the data's total variance in each kept PCA direction;
    n_iter: iterations run; converged: whether the update fell below ``tol``.
    """

    filters: np.ndarray
    mixing: np.ndarray
    mean: np.ndarray
    explained_variance: np.ndarray
    n_iter: int
    converged: bool


# --------------------------------------------------------------------------------------------
# Argument checks
# --------------------------------------------------------------------------------------------


def _check_int(name: str, value: object, lo: int, hi: int | None = None) -> int:
    """``value`` as an int in [lo, hi], else ValueError naming the argument and the range."""
    allowed = f"an integer >= {lo}" if hi is None else f"an integer in [{lo}, {hi}]"
    ok = not isinstance(value, bool) and isinstance(value, (int, np.integer))
    if not ok or value < lo or (hi is not None and value > hi):
        raise ValueError(f"{name} = {value!r}: must be {allowed}")
    return int(value)


def _check_images(images: np.ndarray) -> np.ndarray:
    images = np.asarray(images)
    if images.ndim != 4 or images.shape[3] != 3 or min(images.shape) == 0:
        raise ValueError(f"images: shape {images.shape}; expected (B, H, W, 3) RGB, B >= 1")
    if images.dtype != np.uint8 and images.dtype.kind != "f":
        raise ValueError(f"images: dtype {images.dtype}; allowed: uint8 or float in [0, 1]")
    if images.dtype.kind == "f" and not (0.0 <= images.min() and images.max() <= 1.0):
        raise ValueError(
            f"images: float values span [{images.min():g}, {images.max():g}]; allowed: [0, 1]"
        )
    return images


# --------------------------------------------------------------------------------------------
# Training images
# --------------------------------------------------------------------------------------------


@functools.lru_cache(maxsize=8)
def _render_fn(static: Static, floor_id: int, robot_body: int) -> Callable:
    """Jitted ``(model, poses (K, 3) float32) -> (K, H, W, 3) uint8`` for one world."""
    import jax
    from mujoco import mjx

    from avs_jax.sensing.camera import render
    from avs_jax.world.physics import place_robot

    def one(model, pose):
        data = place_robot(model, mjx.make_data(model), pose)
        return render(model, data, pose, static, floor_id, robot_body).rgb

    return jax.jit(jax.vmap(one, in_axes=(None, 0)))


def training_layout_indices(seed: int, layouts: int) -> list[int]:
    """The layout indices that training with ``seed`` draws (see ``TRAINING_LAYOUT_BASE``)."""
    return [TRAINING_LAYOUT_BASE + MAX_LAYOUTS * seed + i for i in range(layouts)]


def _split(count: int, parts: int) -> list[int]:
    """``count`` items over ``parts`` as evenly as possible (larger parts first)."""
    return [count // parts + (i < count % parts) for i in range(parts)]


def render_training_images(
    config: Config, count: int, seed: int = 0, layouts: int = 10
) -> np.ndarray:
    """Camera images at random free poses in ``layouts`` procedurally drawn layouts.

    Layout i is the world (layout ``training_layout_indices(seed, layouts)[i]``, target 0,
    start 0) of the config's scene family; images are split evenly over the layouts.
    Positions are collision-free at the robot's clearance (:func:`avs_jax.world.layout.
    free_pose`), drawn from ``seed``; headings are uniform in [-pi, pi).

    Args:
        config: run configuration (scene, robot and camera sections are used).
        count: number of images, >= 1.
        seed: training seed, >= 0.
        layouts: number of layouts, in [1, 1000].

    Returns:
        (count, camera.height, camera.width, 3) uint8 RGB.
    """
    from avs_jax.world.batch import make_batch, world_model
    from avs_jax.world.families import family_of, family_template
    from avs_jax.world.layout import colliding_boxes, free_pose

    count = _check_int("count", count, 1)
    seed = _check_int("seed", seed, 0)
    layouts = _check_int("layouts", layouts, 1, MAX_LAYOUTS)
    rc, family = config.robot, family_of(config)
    template = family_template(config)
    per_layout = [n for n in _split(count, layouts) if n > 0]
    indices = training_layout_indices(seed, len(per_layout))
    drawn = [family.world(config, i, 0, 0) for i in indices]
    batch = make_batch(template, drawn, [0] * len(drawn))
    clearance = rc.radius_m + 0.25  # as the starts
    fn = _render_fn(static_of(config), template.floor_id, template.robot_body)
    out = []
    for w, (lay, index, n) in enumerate(zip(drawn, indices, per_layout)):
        poses = np.empty((n, 3), np.float32)
        rng = np.random.default_rng(np.random.SeedSequence([seed, index]))
        boxes = colliding_boxes(lay)
        for k in range(n):  # pose k of a layout does not depend on n
            pose_rng = np.random.default_rng(np.random.SeedSequence([seed, index, k]))
            xy = free_pose(pose_rng, boxes, clearance)[:2]
            poses[k] = (xy[0], xy[1], rng.uniform(-np.pi, np.pi))
        model = world_model(batch, w)
        for lo in range(0, n, RENDER_BATCH):
            chunk = poses[lo : lo + RENDER_BATCH]
            padded = np.concatenate([chunk, np.repeat(chunk[-1:], RENDER_BATCH - len(chunk), 0)])
            out.append(np.asarray(fn(model, padded))[: len(chunk)])
    return np.concatenate(out)


# --------------------------------------------------------------------------------------------
# Patches
# --------------------------------------------------------------------------------------------


def sample_patches(
    images: np.ndarray,
    count: int,
    patch: int = 21,
    seed: int = 0,
    dtype: np.dtype | type = np.float64,
) -> np.ndarray:
    """Patches at uniformly random positions (image, then top-left corner).

    Args:
        images: (B, H, W, 3) uint8 (scaled by 1/255) or float in [0, 1] RGB.
        count: number of patches, >= 1.
        patch: side p, in [1, min(H, W)].
        seed: >= 0.
        dtype: float dtype of the result (float32 halves the memory of a big sample).

    Returns:
        (count, p * p * 3) ``dtype`` in [0, 1], each row one patch in the row-major layout of
        the module docstring.
    """
    images = _check_images(images)
    count = _check_int("count", count, 1)
    b, h, w = images.shape[:3]
    patch = _check_int("patch", patch, 1, min(h, w))
    seed = _check_int("seed", seed, 0)
    rng = np.random.default_rng(seed)
    k = rng.integers(0, b, count)
    y = rng.integers(0, h - patch + 1, count)
    x = rng.integers(0, w - patch + 1, count)
    offsets = np.arange(patch)
    scale = 1 / 255 if images.dtype == np.uint8 else 1.0
    out = np.empty((count, patch * patch * 3), dtype)
    for lo in range(0, count, _CHUNK):
        s = slice(lo, lo + _CHUNK)
        rows = (y[s, None] + offsets)[:, :, None]
        cols = (x[s, None] + offsets)[:, None, :]
        block = images[k[s, None, None], rows, cols]  # (n, p, p, 3)
        out[s] = block.reshape(len(block), -1)
        out[s] *= scale
    return out


# --------------------------------------------------------------------------------------------
# FastICA
# --------------------------------------------------------------------------------------------


def _mean_cov(X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Mean (d,) and covariance (d, d) (divided by N) of X (N, d), in float64 blocks."""
    n, d = X.shape
    mean = np.zeros(d)
    for lo in range(0, n, _CHUNK):
        mean += X[lo : lo + _CHUNK].sum(axis=0, dtype=np.float64)
    mean /= n
    cov = np.zeros((d, d))
    for lo in range(0, n, _CHUNK):
        block = X[lo : lo + _CHUNK].astype(np.float64) - mean
        cov += block.T @ block
    return mean, cov / n


def _sym_decorrelate(W: np.ndarray) -> np.ndarray:
    """(W W^T)^(-1/2) W: the nearest matrix with orthonormal rows."""
    vals, vecs = np.linalg.eigh(W @ W.T)
    return (vecs / np.sqrt(np.maximum(vals, 1e-300))) @ vecs.T @ W


def fastica(
    X: np.ndarray,
    n_components: int = 25,
    seed: int = 0,
    max_iter: int = 500,
    tol: float = 1e-6,
) -> IcaResult:
    """Symmetric FastICA (Hyvarinen 1999) with the log-cosh contrast, G'(u) = tanh(u).

    Steps: centre; PCA-whiten keeping the ``n_components`` largest-variance directions,
    ``z = K (x - mean)`` with ``K = diag(lambda)^-1/2 E^T``; from a random orthogonal start,
    iterate ``W <- E[tanh(W z) z^T] - diag(E[1 - tanh^2(W z)]) W`` followed by the symmetric
    decorrelation ``W <- (W W^T)^-1/2 W`` until ``max |1 - |diag(W_new W^T)|| < tol``.

    Args:
        X: (N, d) real data, one sample per row (float32 or float64; statistics are
            accumulated in float64 blocks, so a float32 X is never copied whole).
        n_components: number of components n, in [1, d].
        seed: seed of the random start, >= 0.
        max_iter: >= 1; a run that does not converge warns (RuntimeWarning).
        tol: > 0.

    Returns:
        :class:`IcaResult` (float64); ``filters`` (n, d) as in the module docstring.

    Raises:
        ValueError: bad arguments, non-finite data, N < 2, or data of rank < n_components.
    """
    X = np.asarray(X)
    if X.ndim != 2 or X.dtype.kind not in "fiu":
        raise ValueError(f"X: shape {X.shape}, dtype {X.dtype}; expected a real (N, d) matrix")
    n, d = X.shape
    if n < 2 or d < 1:
        raise ValueError(f"X: shape {X.shape}; need N >= 2 samples and d >= 1 dimensions")
    n_components = _check_int("n_components", n_components, 1, d)
    seed = _check_int("seed", seed, 0)
    max_iter = _check_int("max_iter", max_iter, 1)
    if not (isinstance(tol, (int, float)) and math.isfinite(tol) and tol > 0):
        raise ValueError(f"tol = {tol!r}: must be a finite number > 0")

    mean, cov = _mean_cov(X)
    if not np.isfinite(cov).all():
        raise ValueError("X: contains NaN or infinite values; all must be finite")
    vals, vecs = np.linalg.eigh(cov)
    vals, vecs = vals[::-1][:n_components], vecs[:, ::-1][:, :n_components]
    if vals[-1] <= max(vals[0], 1e-300) * 1e-12:
        raise ValueError(
            f"X: rank below n_components = {n_components} (PCA eigenvalue {n_components} is "
            f"{vals[-1]:.3g} of the largest {vals[0]:.3g}); use fewer components or more "
            f"varied data"
        )
    K = vecs.T / np.sqrt(vals)[:, None]  # (n, d) whitening
    Z = np.empty((n_components, n))
    for lo in range(0, n, _CHUNK):
        Z[:, lo : lo + _CHUNK] = K @ (X[lo : lo + _CHUNK].astype(np.float64) - mean).T

    rng = np.random.default_rng(seed)
    W = _sym_decorrelate(rng.standard_normal((n_components, n_components)))
    converged, n_iter = False, 0
    while n_iter < max_iter:
        n_iter += 1
        G = np.tanh(W @ Z)
        W_new = G @ Z.T / n - np.diag((1.0 - G * G).mean(axis=1)) @ W
        W_new = _sym_decorrelate(W_new)
        change = float(np.max(np.abs(np.abs(np.einsum("ij,ij->i", W_new, W)) - 1.0)))
        W = W_new
        if change < tol:
            converged = True
            break
    if not converged:
        warnings.warn(
            f"fastica: not converged after max_iter = {max_iter} iterations (last change "
            f"{change:.3g} >= tol = {tol:g})",
            RuntimeWarning,
            stacklevel=2,
        )

    filters = W @ K
    mixing = (vecs * np.sqrt(vals)) @ W.T  # = pinv(filters), as W is orthogonal
    order = np.argsort(-np.sum(mixing**2, axis=0), kind="stable")
    filters, mixing = filters[order], mixing[:, order]
    S = W[order] @ Z
    sign = np.where(np.mean(S**3, axis=1) < 0, -1.0, 1.0)
    return IcaResult(
        filters=filters * sign[:, None],
        mixing=mixing * sign[None, :],
        mean=mean,
        explained_variance=vals / np.trace(cov),
        n_iter=n_iter,
        converged=converged,
    )


# --------------------------------------------------------------------------------------------
# Measures of a basis
# --------------------------------------------------------------------------------------------


def excess_kurtosis(responses: np.ndarray) -> np.ndarray:
    """Excess kurtosis E[(r - m)^4] / var^2 - 3 of each row of ``responses`` (n, N): (n,)
    float64 (0 for a Gaussian, 3 for a Laplace distribution)."""
    r = np.asarray(responses, np.float64)
    r = r - r.mean(axis=1, keepdims=True)
    var = np.mean(r * r, axis=1)
    return np.mean(r**4, axis=1) / np.maximum(var * var, 1e-300) - 3.0


def filter_kurtosis(basis: np.ndarray, patches: np.ndarray) -> np.ndarray:
    """Excess kurtosis (n,) float64 of each filter's output on ``patches`` (N, p*p*3), with
    ``basis`` (n, p, p, 3) in the module's row-major layout."""
    basis = np.asarray(basis, np.float64)
    rows = basis.reshape(basis.shape[0], -1)
    responses = np.empty((rows.shape[0], patches.shape[0]))
    for lo in range(0, patches.shape[0], _CHUNK):
        responses[:, lo : lo + _CHUNK] = rows @ patches[lo : lo + _CHUNK].astype(np.float64).T
    return excess_kurtosis(responses)


def localisation(basis: np.ndarray, window: int | None = None) -> np.ndarray:
    """Share of each filter's energy in its best ``window`` x ``window`` square.

    Energy of pixel (i, j) is ``sum_c basis[f, i, j, c]^2``; the result is the largest share
    of the total inside any window lying wholly in the filter. ``window`` defaults to
    ``p // 2 + 1`` (11 for p = 21, a quarter of the area): a filter with white Gaussian
    coefficients scores about (window / p)^2 plus a little (the maximum over positions).

    Args:
        basis: (n, p, p, 3) float.
        window: side in [1, p].

    Returns:
        (n,) float64 in (0, 1].
    """
    basis = np.asarray(basis, np.float64)
    p = basis.shape[1]
    window = _check_int("window", p // 2 + 1 if window is None else window, 1, p)
    energy = np.sum(basis**2, axis=3)  # (n, p, p)
    c = np.pad(energy.cumsum(1).cumsum(2), ((0, 0), (1, 0), (1, 0)))  # integral image
    k = window
    sums = c[:, k:, k:] - c[:, :-k, k:] - c[:, k:, :-k] + c[:, :-k, :-k]
    return sums.reshape(len(basis), -1).max(axis=1) / np.maximum(energy.sum(axis=(1, 2)), 1e-300)


# --------------------------------------------------------------------------------------------
# Training
# --------------------------------------------------------------------------------------------


def train_basis(
    config: Config,
    n_images: int,
    n_patches: int,
    n_components: int = 25,
    patch: int = 21,
    seed: int = 0,
    layouts: int = 10,
    max_iter: int = 1000,
    tol: float = 1e-6,
) -> tuple[np.ndarray, dict]:
    """Render images, sample patches and learn an AIM basis by FastICA.

    Args:
        config: run configuration (camera size, scene, robot).
        n_images: rendered images, >= 1.
        n_patches: patches sampled from them, > n_components.
        n_components: filters n, in [1, patch * patch * 3].
        patch: filter side p, in [1, min(camera.height, camera.width)].
        seed: >= 0; seeds the layouts, poses, patch positions and the ICA start.
        layouts: layouts the images are spread over, in [1, 1000].
        max_iter, tol: as in :func:`fastica`.

    Returns:
        basis (n, p, p, 3) float32 (filters, module docstring), and an info dict (JSON-ready):
        counts, seed, layout indices, ICA iterations and convergence, retained variance, the
        filters' excess kurtosis on the training patches, their localisation, and timings.

    Raises:
        ValueError: an argument out of range (the message names it and the allowed range).
    """
    h, w = config.camera.height, config.camera.width
    n_images = _check_int("n_images", n_images, 1)
    patch = _check_int("patch", patch, 1, min(h, w))
    n_components = _check_int("n_components", n_components, 1, patch * patch * 3)
    n_patches = _check_int("n_patches", n_patches, n_components + 1)
    seed = _check_int("seed", seed, 0)
    layouts = _check_int("layouts", layouts, 1, MAX_LAYOUTS)

    t0 = time.perf_counter()
    images = render_training_images(config, n_images, seed, layouts)
    t1 = time.perf_counter()
    patches = sample_patches(images, n_patches, patch, seed, dtype=np.float32)
    result = fastica(patches, n_components, seed, max_iter, tol)
    t2 = time.perf_counter()
    basis = result.filters.reshape(n_components, patch, patch, 3).astype(np.float32)
    kurt = filter_kurtosis(basis, patches)
    loc = localisation(basis)
    info = {
        "n_images": n_images,
        "n_patches": n_patches,
        "n_components": n_components,
        "patch": patch,
        "seed": seed,
        "layouts": layouts,
        "layout_indices": training_layout_indices(seed, min(layouts, n_images)),
        "image_size": [h, w],
        "ica_iterations": result.n_iter,
        "ica_converged": result.converged,
        "retained_variance": float(result.explained_variance.sum()),
        "excess_kurtosis": [round(float(v), 4) for v in kurt],
        "excess_kurtosis_mean": float(kurt.mean()),
        "excess_kurtosis_min": float(kurt.min()),
        "localisation_window": patch // 2 + 1,
        "localisation": [round(float(v), 4) for v in loc],
        "localisation_mean": float(loc.mean()),
        "render_s": round(t1 - t0, 2),
        "ica_s": round(t2 - t1, 2),
    }
    return basis, info


def metadata_path(basis_path: str | os.PathLike) -> Path:
    """The sidecar ``.json`` next to a basis file (same name, suffix ``.json``)."""
    return Path(basis_path).with_suffix(".json")


def _versions() -> dict[str, str]:
    import jax
    import mujoco

    return {"numpy": np.__version__, "jax": jax.__version__, "mujoco": mujoco.__version__}


# --------------------------------------------------------------------------------------------
# Drawing
# --------------------------------------------------------------------------------------------


def basis_grid_image(basis: np.ndarray, scale: int = 6, gap: int = 2) -> np.ndarray:
    """The filters as one RGB grid image.

    Each filter is min-max scaled (over its three channels together) to 0..255, enlarged
    ``scale`` times (nearest neighbour) and placed row by row, ceil(sqrt(n)) per row,
    ``gap`` pixels apart on a mid-grey background.

    Args:
        basis: (n, p, p, 3) float.

    Returns:
        (rows * (p*scale + gap) + gap, cols * (p*scale + gap) + gap, 3) uint8 RGB.
    """
    import cv2

    from avs_jax.attention.aim import _check_basis

    basis = _check_basis(np.asarray(basis), "basis").astype(np.float64)
    scale = _check_int("scale", scale, 1, 64)
    gap = _check_int("gap", gap, 0, 64)
    n, p = basis.shape[:2]
    cols = math.ceil(math.sqrt(n))
    rows = math.ceil(n / cols)
    cell = p * scale + gap
    grid = np.full((rows * cell + gap, cols * cell + gap, 3), 128, np.uint8)
    for f in range(n):
        lo, hi = basis[f].min(), basis[f].max()
        tile = (basis[f] - lo) / (hi - lo) if hi > lo else np.zeros_like(basis[f])
        tile = np.round(tile * 255).astype(np.uint8)
        tile = cv2.resize(tile, (p * scale, p * scale), interpolation=cv2.INTER_NEAREST)
        y, x = gap + (f // cols) * cell, gap + (f % cols) * cell
        grid[y : y + p * scale, x : x + p * scale] = tile
    return grid


# --------------------------------------------------------------------------------------------
# Command line
# --------------------------------------------------------------------------------------------


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="avs-jax ica",
        description="Train the AIM filter basis by FastICA on rendered scenes, or draw one.",
    )
    sub = parser.add_subparsers(dest="command", required=True)
    train = sub.add_parser("train", help="render images, train a basis, write it (+ .json)")
    train.add_argument("--out", required=True, help="basis file to write (.npz)")
    train.add_argument("--config", default="paper.toml", help="run config (default paper.toml)")
    add_overrides_option(train)
    train.add_argument("--images", type=int, default=300, help="rendered images (300)")
    train.add_argument("--patches", type=int, default=100_000, help="patches (100000)")
    train.add_argument("--components", type=int, default=25, help="filters (25)")
    train.add_argument("--patch", type=int, default=21, help="filter side in pixels (21)")
    train.add_argument("--layouts", type=int, default=10, help="layouts (10)")
    train.add_argument("--seed", type=int, default=0, help="seed (0)")
    show = sub.add_parser("show", help="draw a basis as a grid image")
    show.add_argument("--basis", default=str(DEFAULT_BASIS), help="basis file (.npz or .mat)")
    show.add_argument("--out", required=True, help="image to write (e.g. basis.png)")
    show.add_argument("--scale", type=int, default=6, help="enlargement factor (6)")
    return parser


def _train(args: argparse.Namespace, argv: Sequence[str]) -> None:
    from avs_jax.attention.aim import save_basis

    out = Path(args.out)
    if out.suffix.lower() != ".npz":
        raise ValueError(f"--out = '{out}': must end in .npz")
    config = load_config(args.config, args.overrides)
    start = time.perf_counter()
    basis, info = train_basis(
        config, args.images, args.patches, args.components, args.patch, args.seed, args.layouts
    )
    info["total_s"] = round(time.perf_counter() - start, 2)
    out.parent.mkdir(parents=True, exist_ok=True)
    save_basis(out, basis)
    meta = {
        "what": "AIM filter basis learned by symmetric FastICA (log-cosh) on rendered patches",
        "file": out.name,
        "shape": list(basis.shape),
        "layout": "basis[f, i, j, c]: filter f, row i, column j, channel c (RGB); "
        "row-major patch vectors; rows = unmixing @ whitening (correlation filters)",
        "command": "python -m avs_jax.attention.ica " + " ".join(argv),
        "config": str(args.config),
        "overrides": list(args.overrides),
        "resolved_config": to_dict(config),
        "date_utc": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "versions": _versions(),
        **info,
    }
    metadata_path(out).write_text(json.dumps(meta, indent=1, default=str) + "\n")
    print(
        f"wrote {out} {basis.shape} and {metadata_path(out).name}: {args.images} images, "
        f"{args.patches} patches, ICA {info['ica_iterations']} iterations "
        f"(converged: {info['ica_converged']}), excess kurtosis mean "
        f"{info['excess_kurtosis_mean']:.2f} (min {info['excess_kurtosis_min']:.2f}), "
        f"localisation mean {info['localisation_mean']:.3f}, {info['total_s']:.0f} s"
    )


def _show(args: argparse.Namespace) -> None:
    import cv2

    from avs_jax.attention.aim import load_basis

    grid = basis_grid_image(load_basis(args.basis), args.scale)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(out), cv2.cvtColor(grid, cv2.COLOR_RGB2BGR)):
        raise ValueError(f"--out = '{out}': OpenCV could not write it (unknown image type?)")
    print(f"wrote {out} ({grid.shape[1]} x {grid.shape[0]})")


def main(argv: Sequence[str] | None = None) -> int:
    """``train --out PATH [...]`` or ``show --out PNG [--basis PATH]``; returns the exit code
    (2 with a one-line message on stderr for bad arguments)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    args = _parser().parse_args(argv)
    try:
        if args.command == "train":
            _train(args, argv)
        else:
            _show(args)
    except ValueError as e:  # includes ConfigError
        return failed("ica", e)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
