"""Planner speed: utility+gradient evaluations per second vs batch size, the latency and
throughput of whole decisions (K restarts x M iterations), where one decision's time goes
(seed lattice, the K x M optimiser loop, one J and one J+gradient batch), and optionally the
same decision with the planner of an earlier git revision, timed in alternating rounds.

    python bench/planner.py [--sizes 1 256 4096] [--worlds 1 64] [--set planner.restarts=16]
    python bench/planner.py --breakdown --baseline REV --rounds 7
"""

from __future__ import annotations

import argparse
import importlib.util
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import append_rows, device_description, median_seconds, print_table  # noqa: E402

from avs_jax import belief as bel  # noqa: E402
from avs_jax import planner as pl  # noqa: E402
from avs_jax.config import load_config, params_of, static_of  # noqa: E402
from avs_jax.usage import add_overrides_option  # noqa: E402


def problems(count: int, n: int, cell: float, seed: int = 0, nav_side: int = 0) -> pl.PlanProblem:
    """(count,) batched random decision problems: blob beliefs, random poses and obstacles
    (on the navigation map's ``nav_side`` cells a side; on the belief cells for 0)."""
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
    if nav_side:
        k = nav_side // n
        occ = np.kron(occ, np.ones((1, k, k), np.float32))
    return pl.PlanProblem(
        jnp.asarray(poses, jnp.float32),
        jnp.asarray(b, jnp.float32),
        jnp.broadcast_to(jnp.asarray(c), (count, n * n, 2)),
        jnp.asarray(occ),
        jnp.zeros((count, 0, 0), jnp.float32),
    )


def nav_side(static) -> int:
    """The obstacle grid's side the planner reads: the navigation map's, or 0 without it."""
    return static.nav_side if static.nav_enabled else 0


def planner_at(rev: str):
    """avs_jax/planner.py as it was at git revision ``rev``, imported as its own module."""
    root = Path(__file__).resolve().parent.parent
    text = subprocess.run(
        ["git", "show", f"{rev}:avs_jax/planner.py"], cwd=root, check=True, capture_output=True
    ).stdout
    path = Path(tempfile.mkdtemp()) / "planner_baseline.py"
    path.write_bytes(text)
    spec = importlib.util.spec_from_file_location("planner_baseline", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def breakdown_rows(params, static, repeats: int) -> list[dict]:
    """Where one decision's time goes: the whole decision, the seed lattice, the K x M loop,
    one batch of K J evaluations and one of K J+gradient evaluations (one problem)."""
    prob = jax.tree.map(
        lambda x: x[0],
        problems(1, static.grid_side, static.cell_m, seed=1, nav_side=nav_side(static)),
    )
    key, warm = jax.random.key(1), jnp.zeros((static.horizon, 2))
    k = static.restarts
    z = jax.random.normal(jax.random.key(2), (k, static.horizon, 2))

    def objective(z, prob):
        return pl.utility(pl.to_actions(z, params), prob, params, static)

    parts = {
        "decision": (lambda p, z: pl.plan_optax(key, p, warm, params, static), 1),
        "seed lattice": (lambda p, z: pl.seed_plans(key, p, params, static), 1),
        "optimiser loop (K x M)": (
            lambda p, z: jax.vmap(lambda z: pl.optimise_from(z, p, params, static))(z),
            1,
        ),
        "K J evaluations": (lambda p, z: jax.vmap(lambda z: objective(z, p))(z), static.iterations),
        "K J+grad evaluations": (
            lambda p, z: jax.vmap(jax.value_and_grad(lambda z: objective(z, p)))(z),
            static.iterations,
        ),
    }
    rows = []
    note = f"K={k}, M={static.iterations}, N={static.horizon}, 1 problem"
    for name, (fn, scale) in parts.items():
        f = jax.jit(fn).lower(prob, z).compile()
        t = median_seconds(lambda f=f: f(prob, z), repeats)
        metric = name if scale == 1 else f"{name} x M"
        rows.append(
            dict(
                bench="planner",
                device=device_description(),
                metric=metric,
                size=1,
                median=t * scale * 1e3,
                unit="ms",
                repeats=repeats,
                note=note,
            )
        )
    return rows


def compare_rows(params, static, baseline, rev: str, worlds: list[int], rounds: int) -> list[dict]:
    """Decision latency of this planner and of ``baseline``'s, in alternating rounds (each
    round times one call of each, both compiled first), medians over the rounds."""
    rows = []
    for w in worlds:
        prob = problems(w, static.grid_side, static.cell_m, seed=1, nav_side=nav_side(static))
        keys = jax.random.split(jax.random.key(1), w)
        warm = jnp.zeros((w, static.horizon, 2))
        args = (keys, prob, warm, params)
        fns = {}
        for name, mod in (("this", pl), (rev, baseline)):
            # params as an argument, as the search passes them (not constants XLA could fold)
            f = jax.jit(
                jax.vmap(
                    lambda k, p, w, q, mod=mod: mod.plan_optax(k, p, w, q, static),
                    in_axes=(0, 0, 0, None),
                )
            )
            fns[name] = f.lower(*args).compile()
            jax.block_until_ready(fns[name](*args))
        times = {name: [] for name in fns}
        for _ in range(rounds):
            for name, f in fns.items():
                t = time.perf_counter()
                jax.block_until_ready(f(*args))
                times[name].append(time.perf_counter() - t)
        j = {name: float(jnp.mean(f(*args).utility)) for name, f in fns.items()}
        for name in fns:
            rows.append(
                dict(
                    bench="planner",
                    device=device_description(),
                    metric=f"decision latency, planner {name}",
                    size=w,
                    median=statistics.median(times[name]) * 1e3,
                    unit="ms",
                    repeats=rounds,
                    note=f"K={static.restarts}, M={static.iterations}; mean J {j[name]:.5f}",
                )
            )
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--sizes", type=int, nargs="+", default=[1, 64, 1024, 16384])
    ap.add_argument("--worlds", type=int, nargs="+", default=[1, 16, 128])
    ap.add_argument("--repeats", type=int, default=10)
    add_overrides_option(ap)
    ap.add_argument("--breakdown", action="store_true", help="time the parts of one decision")
    ap.add_argument("--baseline", default=None, metavar="REV", help="compare with REV's planner")
    ap.add_argument("--rounds", type=int, default=7, help="alternating rounds of --baseline")
    ap.add_argument("--only", action="store_true", help="skip the evals/s and latency sweeps")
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
    if args.breakdown:
        rows += breakdown_rows(params, static, args.repeats)
    if args.baseline:
        baseline = planner_at(args.baseline)
        rows += compare_rows(params, static, baseline, args.baseline, args.worlds, args.rounds)
    for size in [] if args.only else args.sizes:
        prob = problems(size, n, cell, nav_side=nav_side(static))
        z = jax.random.normal(jax.random.key(0), (size, static.horizon, 2))
        vg.lower(z, prob).compile()
        t = median_seconds(lambda z=z, prob=prob: vg(z, prob), args.repeats)
        rows.append(
            dict(
                bench="planner",
                device=device_description(),
                metric="J+grad evals/s",
                size=size,
                median=size / t,
                unit="1/s",
                repeats=args.repeats,
                note=f"grid {n}x{n}, N={static.horizon}",
            )
        )

    decide = jax.jit(jax.vmap(lambda k, p, w: pl.plan_optax(k, p, w, params, static)))
    for worlds in [] if args.only else args.worlds:
        prob = problems(worlds, n, cell, seed=1, nav_side=nav_side(static))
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
                device=device_description(),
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
                device=device_description(),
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
