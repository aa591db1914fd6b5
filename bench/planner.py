"""Planner speed: utility+gradient evaluations per second vs batch size, and the latency
and throughput of whole decisions (K restarts x M iterations), on the default device.

    python bench/planner.py [--sizes 1 256 4096] [--worlds 1 64] [--set planner.restarts=16]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import append_rows, device_name, median_seconds, print_table  # noqa: E402

from avs_jax import belief as bel  # noqa: E402
from avs_jax import planner as pl  # noqa: E402
from avs_jax.config import load_config, params_of, static_of  # noqa: E402


def problems(count: int, n: int, cell: float, seed: int = 0) -> pl.PlanProblem:
    """(count,) batched random decision problems: blob beliefs, random poses and obstacles."""
    rng = np.random.default_rng(seed)
    c = np.asarray(bel.cell_centres(n, cell))
    size = n * cell
    means = rng.uniform(0, size, (count, 3, 2))
    b = np.exp(-0.5 * ((c[None, None] - means[:, :, None]) ** 2).sum(-1) / 4.0).sum(1) + 1e-3
    b /= b.sum(1, keepdims=True)
    poses = np.concatenate(
        [rng.uniform(2, size - 2, (count, 2)), rng.uniform(-np.pi, np.pi, (count, 1))], 1
    )
    occ = (rng.random((count, n, n)) < 0.05).astype(np.float32)
    return pl.PlanProblem(
        jnp.asarray(poses, jnp.float32),
        jnp.asarray(b, jnp.float32),
        jnp.broadcast_to(jnp.asarray(c), (count, n * n, 2)),
        jnp.asarray(occ),
    )


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--sizes", type=int, nargs="+", default=[1, 64, 1024, 16384])
    ap.add_argument("--worlds", type=int, nargs="+", default=[1, 16, 128])
    ap.add_argument("--repeats", type=int, default=10)
    ap.add_argument("--set", dest="overrides", action="append", default=[])
    args = ap.parse_args()
    config = load_config("paper.toml", args.overrides)
    static, params = static_of(config), params_of(config)
    n, cell = static.grid_side, static.cell_m
    rows = []

    def value_and_grad(z, prob):
        return jax.value_and_grad(
            lambda z: pl.utility(pl.to_actions(z, params), prob, params, static)
        )(z)

    vg = jax.jit(jax.vmap(value_and_grad))
    for size in args.sizes:
        prob = problems(size, n, cell)
        z = jax.random.normal(jax.random.key(0), (size, static.horizon, 2))
        vg.lower(z, prob).compile()
        t = median_seconds(lambda z=z, prob=prob: vg(z, prob), args.repeats)
        rows.append(
            dict(
                bench="planner",
                device=device_name(),
                metric="J+grad evals/s",
                size=size,
                median=size / t,
                unit="1/s",
                repeats=args.repeats,
                note=f"grid {n}x{n}, N={static.horizon}",
            )
        )

    decide = jax.jit(jax.vmap(lambda k, p, w: pl.plan_optax(k, p, w, params, static)))
    for worlds in args.worlds:
        prob = problems(worlds, n, cell, seed=1)
        keys = jax.random.split(jax.random.key(1), worlds)
        warm = jnp.zeros((worlds, static.horizon, 2))
        decide.lower(keys, prob, warm).compile()
        t = median_seconds(
            lambda keys=keys, prob=prob, warm=warm: decide(keys, prob, warm), args.repeats
        )
        note = (
            f"K={static.restarts}, M={static.iterations}, seeds={static.seed_plans}, "
            f"N={static.horizon}"
        )
        rows.append(
            dict(
                bench="planner",
                device=device_name(),
                metric="decision latency",
                size=worlds,
                median=t * 1e3,
                unit="ms",
                repeats=args.repeats,
                note=note,
            )
        )
        rows.append(
            dict(
                bench="planner",
                device=device_name(),
                metric="decisions/s",
                size=worlds,
                median=worlds / t,
                unit="1/s",
                repeats=args.repeats,
                note=note,
            )
        )
    print_table("planner", rows)
    append_rows(rows)


if __name__ == "__main__":
    main()
