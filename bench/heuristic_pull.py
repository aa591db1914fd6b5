"""Where J sends a robot whose surroundings are already searched: the heuristic's pull.

A robot stands at ``--at`` in an open 20 x 20 m map (no obstacles). The belief is uniform
except for a disc of radius r around the robot, which its earlier views have drained (set to
``--residual`` of the uniform value, then the belief is renormalised). Every N-step plan of a
fine action lattice (``--turns`` headings x ``--steps`` lengths per action) is scored with the
package's J (:func:`avs_jax.planner.utility`), and the table gives, per λ and r:

- ``moved``: how far the J-best plan's last pose lies from the robot (m);
- ``J best`` and ``J stay``: J of the best plan and of the best plan that ends within 0.5 m;
- ``detect gain``: Σ b (1 - Π P(D̄)) of the best plan, the mass its views would clear;
- ``H term``: Σ b H(s_N) of the best plan against the staying plan's (their difference is
  what moving changes in the heuristic; positive means moving makes H worse).

This measures the model, not a search: the planner in a run optimises the same J from a
coarse lattice and gradient restarts, so where the lattice's best plan stays put, so does the
robot. Usage: ``python bench/heuristic_pull.py [CONFIG] [--lambdas 0.5 0.9] [--radii 0 4]``.
"""

from __future__ import annotations

import argparse
import dataclasses
import itertools

import jax
import jax.numpy as jnp
import numpy as np

from avs_jax.belief import cell_centres
from avs_jax.config import load_config, params_of, static_of
from avs_jax.planner import PlanProblem, lattice_plans, travel_distance, utility, utility_terms


def drained_belief(centres: np.ndarray, at: np.ndarray, radius: float, residual: float):
    """(G,) float32: uniform, times ``residual`` within ``radius`` of ``at``, normalised."""
    b = np.ones(len(centres))
    b[np.linalg.norm(centres - at, axis=1) < radius] = residual
    return (b / b.sum()).astype(np.float32)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("config", nargs="?", default="configs/exp1_office_cpu.toml")
    ap.add_argument("--at", type=float, nargs=2, default=(9.4, 12.5), metavar=("X", "Y"))
    ap.add_argument("--heading-deg", type=float, default=0.0)
    ap.add_argument("--lambdas", type=float, nargs="+", default=(0.5, 0.7, 0.9, 0.97, 0.99))
    ap.add_argument("--radii", type=float, nargs="+", default=(0.0, 2.0, 3.0, 4.0, 5.0))
    ap.add_argument("--residual", type=float, default=0.02)
    ap.add_argument("--turns", type=int, default=16)
    ap.add_argument("--steps", type=int, default=4)
    args = ap.parse_args()

    config = load_config(args.config)
    static, params = static_of(config), params_of(config)
    centres = np.asarray(cell_centres(static.grid_side, static.cell_m))
    at = np.array(args.at, np.float32)
    pose = jnp.array([at[0], at[1], np.deg2rad(args.heading_deg)], jnp.float32)

    turns = -1.0 + 2.0 * np.arange(args.turns) / args.turns
    steps = np.arange(args.steps + 1) / args.steps  # 0 included: a plan may stay
    unit = np.array(list(itertools.product(turns, steps)), np.float32)
    scale = np.array([params.turn_max, params.step_max], np.float32)
    plans = jnp.asarray(lattice_plans(unit, static.horizon) * scale)
    obstacles = jnp.zeros((static.nav_side, static.nav_side), jnp.float32)

    @jax.jit
    def score(belief, p):
        problem = PlanProblem(pose, belief, jnp.asarray(centres), obstacles, jnp.zeros((0, 0)))

        def parts(a):
            t = utility_terms(a, problem, p, static)
            d = travel_distance(problem, t.poses[-1, :2], static)
            h = 1.0 - jnp.power(p.heuristic_lambda, d / p.heuristic_speed)
            moved = jnp.linalg.norm(t.poses[-1, :2] - pose[:2])
            return t.detection_gain, jnp.sum(belief * h), moved

        js = jax.vmap(lambda a: utility(a, problem, p, static))(plans)
        gains, hs, moved = jax.vmap(parts)(plans)
        return js, gains, hs, moved

    print(
        f"J-best plans from ({at[0]}, {at[1]}), {static.horizon} steps of at most "
        f"{params.step_max:.1f} m, {len(plans)} lattice plans, d_max = {params.d_max} m, "
        f"V = {params.heuristic_speed} m/s, residual {args.residual}"
    )
    print(
        "| λ | drained r (m) | moved (m) | J best | J stay | detect gain | H term (best - stay) |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for lam in args.lambdas:
        for r in args.radii:
            belief = jnp.asarray(drained_belief(centres, at, r, args.residual))
            with_lambda = dataclasses.replace(params, heuristic_lambda=jnp.float32(lam))
            js, gains, hs, moved = (np.asarray(x) for x in score(belief, with_lambda))
            best = int(np.argmax(js))
            stay = np.where(moved < 0.5)[0]
            s = stay[int(np.argmax(js[stay]))]
            print(
                f"| {lam} | {r} | {moved[best]:.2f} | {js[best]:.4f} | {js[s]:.4f} | "
                f"{gains[best]:.4f} | {hs[best] - hs[s]:+.4f} |"
            )


if __name__ == "__main__":
    main()
