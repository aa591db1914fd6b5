"""Is the saliency-to-cell sum (:func:`avs_jax.belief.project_saliency`, a float32
scatter-add) the same on every run, and what does a sum in a fixed order cost beside it?

On a GPU, XLA may add a scatter's contributions in any order, so the same inputs can give
sums that differ in the last bits from one run to the next; a search that fuses saliency
then drifts apart over its decisions. This runs the jitted, vmapped sum over B worlds of
pixels that crowd into few cells (a camera facing a wall), R times on the same inputs, and
reports how many runs gave bitwise the first run's sums and the largest difference, beside
sums in a fixed order: a one-hot matrix product (pixels x 400 cells), a separable one
(the cell's row and column one-hot, a 20 x pixels x 20 product: ``belief.saliency_sum =
"matmul"``, in full float32), the separable one at JAX's default precision (TF32 on a recent
GPU) and a sort then segmented cumulative sum. Each is also compared with a float64 numpy
sum. Medians of R timed runs, compiled first.

    python bench/scatter_determinism.py [--worlds 1 64 512] [--repeats 20]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import append_rows, device_description, median_seconds  # noqa: E402

from avs_jax.belief import project_saliency, saliency_weights  # noqa: E402

FLOOR = 0
N = 20
CELL_M = 1.0


def scene(worlds: int, height: int, width: int, seed: int = 0):
    """Saliency (B, H, W) float32, world hits (B, H, W, 3) float32 and geoms (B, H, W) int32:
    each world's pixels land in about a dozen cells in front of a random pose."""
    rng = np.random.default_rng(seed)
    centre = rng.uniform(3.0, 17.0, (worlds, 1, 1, 2))
    spread = rng.uniform(-2.0, 2.0, (worlds, height, width, 2))
    xy = centre + spread
    z = rng.uniform(0.0, 2.0, (worlds, height, width, 1))
    points = np.concatenate([xy, z], axis=-1).astype(np.float32)
    saliency = rng.gamma(0.5, 1.0, (worlds, height, width)).astype(np.float32)
    saliency[rng.random((worlds, height, width)) < 0.3] = 0.0
    geom = rng.integers(1, 50, (worlds, height, width)).astype(np.int32)
    geom[rng.random((worlds, height, width)) < 0.1] = FLOOR
    return saliency, points, geom


def _weights(saliency, points, geom):
    return saliency_weights(saliency, points, geom, FLOOR, N, CELL_M)


def sum_one_hot(saliency, points, geom):
    """The same sum as a (pixels,) x (pixels, cells) product: one order for every run."""
    idx, w = _weights(saliency, points, geom)
    return w @ jax.nn.one_hot(idx, N * N, dtype=jnp.float32)


def sum_separable(saliency, points, geom):
    """The same sum as (rows x pixels) @ (pixels x columns) of one-hot rows and columns:
    a matrix product of 2 x 20 one-hot columns per pixel instead of 400
    (``belief.saliency_sum = "matmul"``)."""
    return project_saliency(saliency, points, geom, FLOOR, N, CELL_M, "matmul")


def sum_separable_default(saliency, points, geom):
    """The separable product at JAX's default precision, which lets a recent GPU multiply
    float32 in TF32 (11 significant bits); the library's ``"matmul"`` asks for float32."""
    idx, w = _weights(saliency, points, geom)
    rows = jax.nn.one_hot(idx // N, N, dtype=jnp.float32) * w[:, None]
    return jnp.einsum("pr,pc->rc", rows, jax.nn.one_hot(idx % N, N, dtype=jnp.float32)).ravel()


def sum_sorted(saliency, points, geom):
    """The same sum by sorting the pixels by cell and differencing a cumulative sum."""
    idx, w = _weights(saliency, points, geom)
    order = jnp.argsort(idx, stable=True)
    sorted_idx, total = idx[order], jnp.concatenate([jnp.zeros(1), jnp.cumsum(w[order])])
    ends = jnp.searchsorted(sorted_idx, jnp.arange(N * N), side="right")
    starts = jnp.searchsorted(sorted_idx, jnp.arange(N * N), side="left")
    return total[ends] - total[starts]


def reference(saliency, points, geom) -> np.ndarray:
    """(B, cells) float64 numpy sums."""
    out = np.zeros((saliency.shape[0], N * N))
    for b in range(saliency.shape[0]):
        keep = (saliency[b] > 0) & (geom[b] != FLOOR)
        cell = np.floor(points[b, ..., :2].astype(np.float64) / CELL_M).astype(np.int64)
        inside = np.all((cell >= 0) & (cell < N), axis=-1) & keep
        flat = cell[..., 1] * N + cell[..., 0]
        np.add.at(out[b], flat[inside], saliency[b][inside].astype(np.float64))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--worlds", type=int, nargs="+", default=[1, 64, 512])
    ap.add_argument("--width", type=int, default=160)
    ap.add_argument("--height", type=int, default=120)
    ap.add_argument("--repeats", type=int, default=20)
    args = ap.parse_args()
    for name in ("width", "height", "repeats"):
        if getattr(args, name) < 1:
            ap.error(f"--{name} = {getattr(args, name)}: must be an integer >= 1")
    if min(args.worlds) < 1:
        ap.error(f"--worlds = {args.worlds}: each must be an integer >= 1")
    scatter = lambda s, p, g: project_saliency(s, p, g, FLOOR, N, CELL_M, "scatter")  # noqa: E731
    sums = {
        "scatter-add": scatter,
        "one-hot product": sum_one_hot,
        "separable one-hot product (matmul)": sum_separable,
        "separable one-hot product, JAX's default precision": sum_separable_default,
        "sort + cumsum": sum_sorted,
    }
    device = device_description()
    rows = []
    print(
        f"\nSaliency-to-cell sums on {device}, {args.width} x {args.height} pixels, {N * N} cells"
    )
    print(
        "| sum | worlds | runs equal to the first | largest run-to-run difference | "
        "largest error against float64 (relative to the world's total) | median ms |"
    )
    print("| --- | --- | --- | --- | --- | --- |")
    for worlds in args.worlds:
        inputs = scene(worlds, args.height, args.width)
        ref = reference(*inputs)
        scale = np.maximum(ref.sum(axis=1, keepdims=True), 1e-30)
        device_inputs = [jnp.asarray(x) for x in inputs]
        for name, fn in sums.items():
            jitted = jax.jit(jax.vmap(fn))
            first = np.asarray(jitted(*device_inputs))
            runs = [np.asarray(jitted(*device_inputs)) for _ in range(args.repeats)]
            equal = sum(np.array_equal(first, r) for r in runs)
            spread = max(float(np.max(np.abs(r - first))) for r in runs)
            error = float(np.max(np.abs(first - ref) / scale))
            seconds = median_seconds(lambda f=jitted, x=device_inputs: f(*x), args.repeats)
            print(
                f"| {name} | {worlds} | {equal} of {args.repeats} | {spread:.3g} | "
                f"{error:.3g} | {seconds * 1e3:.3f} |"
            )
            rows.append(
                dict(
                    bench="scatter_determinism",
                    device=device,
                    metric=f"{name} sum ms",
                    size=worlds,
                    median=seconds * 1e3,
                    unit="ms",
                    repeats=args.repeats,
                    note=f"{equal}/{args.repeats} runs bitwise equal; "
                    f"max diff {spread:.3g}; rel err {error:.3g}",
                )
            )
    append_rows(rows)


if __name__ == "__main__":
    main()
