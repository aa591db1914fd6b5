"""What J weighs at the decisions of a real search: one trial's decisions, taken apart.

Runs one trial of a run folder (or config) as ``avs-jax run`` does and, at chosen cycles,
takes the decision problem the planner sees (:meth:`avs_jax.search.Search.plan_problem`) and
scores every plan of an action lattice with the package's J. Per checked cycle it prints the
robot's pose, the belief mass within d_max of the robot, the planner's own plan, the
lattice's best plan, and the best lattice plans that end at least 2 m and 3 m away, each with
its parts: J, the detection gain Σ b (1 - Π P(D̄)), the heuristic term Σ b Π P(D̄) H and the
obstacle and bounds penalty. A plan that goes farther but loses on one part shows which part
holds the robot back.

With ``--lambdas`` the same problems are scored again with other values of the heuristic's λ
(the search itself is not changed). Usage: ``python bench/decision_anatomy.py
RUN_DIR_OR_CONFIG --trial ID [--cycles 5 20 40] [--lambdas 0.5 0.99]``.
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

from avs_jax.config import load_config
from avs_jax.experiments import Runner, trial_grid, trial_key
from avs_jax.planner import lattice_plans, utility_terms
from avs_jax.search import SearchEnv


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", help="run folder (with config.toml) or config file")
    ap.add_argument("--trial", type=int, required=True)
    ap.add_argument("--cycles", type=int, nargs="+", default=(5, 15, 30, 45))
    ap.add_argument("--set", dest="overrides", action="append", default=[])
    ap.add_argument("--turns", type=int, default=12)
    ap.add_argument("--steps", type=int, default=3)
    ap.add_argument(
        "--lambdas",
        type=float,
        nargs="*",
        default=(),
        help="also give, per λ, how far the lattice's best plan moves on the same problem",
    )
    args = ap.parse_args()

    path = Path(args.run)
    config = load_config(path / "config.toml" if path.is_dir() else path, args.overrides)
    runner = Runner(config)
    trial = next(t for t in trial_grid(config) if t.trial_id == args.trial)
    batch = runner.batch([trial])
    search = runner.search_for(trial.method)
    static, params = search.static, runner.params
    env = SearchEnv(search, batch, params, trial.method)
    state = env.reset(jnp.stack([trial_key(config.trials.seed, trial)]))

    turns = -1.0 + 2.0 * np.arange(args.turns) / args.turns
    steps = np.arange(args.steps + 1) / args.steps
    unit = np.array(list(itertools.product(turns, steps)), np.float32)
    scale = np.array([params.turn_max, params.step_max], np.float32)
    plans = jnp.asarray(lattice_plans(unit, static.horizon) * scale)

    @jax.jit
    def parts(actions, problem, params=params):
        t = utility_terms(actions, problem, params, static)
        moved = jnp.linalg.norm(t.poses[-1, :2] - problem.pose[:2])
        return jnp.stack([1.0 - t.heuristic_term - t.penalty, *t[:3], moved])

    lattice_parts = jax.jit(jax.vmap(parts, in_axes=(0, None, None)))
    one = jax.jit(lambda st: search.plan_problem(st, params))
    planner = jax.jit(lambda k, st: search.plan(k, st, params))

    def row(name, p):
        print(f"| {name} | {p[0]:.4f} | {p[1]:.4f} | {p[2]:.4f} | {p[3]:.4f} | {p[4]:.2f} |")

    cycle = 0
    for target in sorted(args.cycles):
        while cycle < target and not bool(np.asarray(state.done)[0]):
            state = search.cycle_batch(batch, state, params)
            cycle += 1
        single = jax.tree.map(lambda x: x[0], state)
        problem = one(single)
        b = np.asarray(problem.belief)
        near = np.linalg.norm(np.asarray(problem.centres) - np.asarray(problem.pose[:2]), axis=1)
        mass_near = float(b[near <= params.d_max].sum())
        p = np.asarray(problem.pose)
        actions = int(np.asarray(single.progress.actions))
        print(
            f"\ncycle {cycle}, {actions} actions, pose ({p[0]:.2f}, {p[1]:.2f}, "
            f"{np.rad2deg(p[2]):.0f} deg), belief within d_max {mass_near:.4f}, "
            f"max cell {b.max():.4f}, done {bool(np.asarray(state.done)[0])}"
        )
        print("| plan | J | detect gain | heuristic term | penalty | last pose moved (m) |")
        print("| --- | --- | --- | --- | --- | --- |")
        chosen = planner(single.key, single)
        row("the planner's", np.asarray(parts(chosen.actions, problem)))
        lp = np.asarray(lattice_parts(plans, problem, params))
        row("lattice best", lp[int(np.argmax(lp[:, 0]))])
        for d in (2.0, 3.0):
            far = np.where(lp[:, 4] >= d - 0.05)[0]
            if far.size:
                row(f"best ending >= {d:.0f} m away", lp[far[int(np.argmax(lp[far, 0]))]])
        free = np.where(lp[:, 3] < 1e-3)[0]
        if free.size:
            fb = lp[free[int(np.argmax(lp[free, 4]))]]
            row("farthest with no penalty", fb)
        if args.lambdas:
            print("\n| λ | lattice best moves (m) | its detect gain | stay's J | best J |")
            print("| --- | --- | --- | --- | --- |")
        for lam in args.lambdas:
            other = dataclasses.replace(params, heuristic_lambda=jnp.float32(lam))
            lp = np.asarray(lattice_parts(plans, problem, other))
            best = lp[int(np.argmax(lp[:, 0]))]
            stay = lp[lp[:, 4] < 0.5]
            print(
                f"| {lam} | {best[4]:.2f} | {best[1]:.4f} | {stay[:, 0].max():.4f} | "
                f"{best[0]:.4f} |"
            )


if __name__ == "__main__":
    main()
