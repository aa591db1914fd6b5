"""The planner study, ``avs-jax bench planner-study`` (``python bench/planner_study.py`` runs
the same command): how good and how costly are the planner's answers?

Decision problems captured from real searches of a config (plus synthetic blob beliefs,
:mod:`avs_jax.study.problems`) are solved by every planner (:mod:`avs_jax.study.decisions`):
the optax planner over restarts K x iterations M x horizons N, on autodiff or
finite-difference gradients, annealed, scipy's trust-constr, greedy, the seeds alone; each
answer is compared on the same utility J with the exhaustive lattice optimum. Whole searches
are then run with each planner in place of the search's own
(:mod:`avs_jax.study.searches`). :mod:`avs_jax.study.output` writes the tables and files.
"""

from __future__ import annotations

import dataclasses
import functools
import sys
import time
from typing import Any

import jax
import jax.numpy as jnp
import numpy as np

from avs_jax.command_errors import failed
from avs_jax.config import Config, ConfigError, load_config, params_of, static_of
from avs_jax.planner import lattice_plans
from avs_jax.study import decisions as dc
from avs_jax.study.optimisers import seed_evaluations
from avs_jax.study.options import StudyOptions, check_study_options, options_from_args, study_parser
from avs_jax.study.output import study_markdown, write_study
from avs_jax.study.problems import ProblemSet, capture_problem_set, take, warm_for
from avs_jax.study.references import plan_scipy_fd, utility_jit
from avs_jax.study.searches import (
    run_search,
    search_batch,
    search_planner,
    search_row,
)
from avs_jax.timing import device_description
from avs_jax.usage import UsageError


@dataclasses.dataclass
class StudyResult:
    """Decision rows, whole-search rows, metadata, and per decision row the returned
    actions (P_row, N, 2), their reported J (P_row,) and the problem indices used."""

    rows: list[dict[str, Any]]
    searches: list[dict[str, Any]]
    meta: dict[str, Any]
    details: dict[str, dict[str, np.ndarray]]
    problems: ProblemSet | None = None


TIMING_COLUMNS = ("time_ms", "wall_s")
"""Columns that vary from run to run; everything else is determined by the seeds."""


def gap_stats(j: np.ndarray, reference: np.ndarray) -> dict[str, float]:
    """Relative gaps (J_ref - J) / |J_ref| per problem: median, p95 and worst (largest)."""
    gaps = (reference - j) / np.abs(reference)
    return {
        "gap_median": float(np.median(gaps)),
        "gap_p95": float(np.quantile(gaps, 0.95)),
        "gap_worst": float(np.max(gaps)),
    }


def _keys_for(seed: int, count: int, salt: int = 0) -> jax.Array:
    base = jax.random.fold_in(jax.random.key(seed), salt)
    return jnp.stack([jax.random.fold_in(base, i) for i in range(count)])


class _Study:
    """One study run: holds config, options, problems, references and the rows so far."""

    def __init__(self, config: Config, options: StudyOptions, runner=None):
        self.config, self.o = config, options
        self.static0, self.params = static_of(config), params_of(config)
        self.runner = runner
        self.rows: list[dict[str, Any]] = []
        self.details: dict[str, dict[str, np.ndarray]] = {}
        self.searches: list[dict[str, Any]] = []
        self.lattice: dict[int, dict[str, Any]] = {}

    # ---- shapes ----

    def static(self, **changes):
        return dataclasses.replace(self.static0, **changes)

    def home(self) -> tuple[int, int, int]:
        s = self.static0
        return s.restarts, s.iterations, s.horizon

    def timed(self, k: int, m: int, n: int) -> bool:
        if self.o.time_grid == "none":
            return False
        if self.o.time_grid == "full":
            return True
        k0, m0, n0 = self.home()
        return (n == n0 and (k == k0 or m == m0)) or (k == k0 and m == m0)

    # ---- problems ----

    def problem_args(self, horizon: int, index=slice(None)):
        ps = self.ps
        keys = _keys_for(self.o.seed, len(ps.source), salt=horizon)
        warm = jnp.asarray(warm_for(ps.warm, horizon))
        return keys[index], take(ps.problems, index), warm[index]

    def set_problems(self, ps: ProblemSet) -> None:
        self.ps = ps

    # ---- rows ----

    def add(self, label: str, fields: dict, actions, utility, index, time_ms=None) -> None:
        n = int(np.asarray(actions).shape[-2])
        ref = self.lattice[n]["utility"][index] if n in self.lattice else None
        utility = np.asarray(utility, np.float64)
        row = {"label": label, **fields, "N": n, "problems": int(len(utility))}
        row.update(gap_stats(utility, ref) if ref is not None else {})
        row["j_mean"] = float(np.mean(utility))
        row["time_ms"] = None if time_ms is None else float(time_ms)
        self.rows.append(row)
        self.details[label] = {
            "actions": np.asarray(actions),
            "utility": np.asarray(utility, np.float32),
            "index": np.arange(len(self.ps.source))[index],
        }

    def run_lattice(self, horizon: int, timed: bool) -> None:
        turns, steps = dc.lattice_shape(horizon, self.o.lattice_budget, self.o.lattice_steps)
        single = dc.single_lattice(self.params, turns, steps)
        plans = jnp.asarray(lattice_plans(single, horizon))
        static = self.static(horizon=horizon)
        fn = dc.lattice_decision(static)
        _, probs, _ = self.problem_args(horizon)
        out = [fn(take(probs, i), plans, self.params) for i in range(len(self.ps.source))]
        actions = np.stack([np.asarray(p.actions) for p in out])
        utility = np.array([float(p.utility) for p in out])
        self.lattice[horizon] = {"utility": utility, "turns": turns, "steps": steps}
        t = None
        if timed:
            t = 1e3 * dc.time_decision(
                fn,
                lambda i: (take(probs, i), plans, self.params),
                self.o.timing_problems,
                self.o.repeats,
                "lattice",
            )
        fields = dict(method="lattice", optimizer="-", gradient="-", K=None, M=None)
        fields.update(beta=self.beta_label(None), evals=float(len(plans)), grads=0.0)
        self.add(f"lattice {turns}x{steps} N={horizon}", fields, actions, utility, slice(None), t)

    def beta_label(self, anneal_from: float | None) -> str:
        beta = float(self.params.beta)
        return f"{beta:g}" if anneal_from is None else f"{anneal_from:g}->{beta:g}"

    def run_grid(self, optimizer: str, horizon: int, fd_step: float | None = None) -> None:
        o = self.o
        restarts = o.restarts if fd_step is None else (self.static0.restarts,)
        checkpoints = tuple(sorted(o.iterations))
        static = self.static(horizon=horizon, optimizer=optimizer)
        keys, probs, warm = self.problem_args(horizon)
        grid = dc.grid_decisions(static, tuple(sorted(restarts)), checkpoints, fd_step)(
            keys, probs, warm, self.params
        )
        grid = jax.tree.map(np.asarray, grid)
        method = "optax" if fd_step is None else "optax+fd"
        gradient = "autodiff" if fd_step is None else f"forward diff, rel {fd_step:g}"
        name = optimizer if fd_step is None else f"{optimizer}+fd"
        for a, k in enumerate(sorted(restarts)):
            for c, m in enumerate(checkpoints):
                t = None
                if self.timed(k, m, horizon) or (fd_step is not None and o.time_grid != "none"):
                    s = dataclasses.replace(static, restarts=k, iterations=m)
                    t = 1e3 * dc.time_decision(
                        dc.optax_decision(s, fd_step, False),
                        lambda i: (*jax.tree.map(lambda x: x[i], (keys, probs, warm)), self.params),
                        o.timing_problems,
                        o.repeats,
                        f"{name} K={k} M={m}",
                    )
                fields = dict(method=method, optimizer=optimizer, gradient=gradient, K=k, M=m)
                fields.update(
                    beta=self.beta_label(None),
                    evals=float(np.median(grid.evals[:, a, c])),
                    grads=float(np.median(grid.grads[:, a, c])),
                )
                self.add(
                    f"{name} K={k} M={m} N={horizon}",
                    fields,
                    grid.actions[:, a, c],
                    grid.utility[:, a, c],
                    slice(None),
                    t,
                )

    def run_anneal(self, anneal_from: float) -> None:
        k0, _, n0 = self.home()
        params = dataclasses.replace(self.params, beta_anneal_from=jnp.float32(anneal_from))
        keys, probs, warm = self.problem_args(n0)
        for m in sorted(self.o.iterations):
            static = self.static(iterations=m)
            plan = dc.optax_decision(static, None, True)(keys, probs, warm, params)
            t = None
            if self.o.time_grid != "none":
                t = 1e3 * dc.time_decision(
                    dc.optax_decision(static, None, False),
                    lambda i: (*jax.tree.map(lambda x: x[i], (keys, probs, warm)), params),
                    self.o.timing_problems,
                    self.o.repeats,
                    f"anneal M={m}",
                )
            evals = seed_evaluations(static) + k0 * (2 * m + 1)
            fields = dict(method="optax", optimizer="adam", gradient="autodiff", K=k0, M=m)
            fields.update(beta=self.beta_label(anneal_from), evals=float(evals), grads=k0 * m)
            label = f"adam beta {anneal_from:g}->{float(self.params.beta):g} K={k0} M={m} N={n0}"
            self.add(label, fields, plan.actions, plan.utility, slice(None), t)

    def run_reference_planners(self) -> None:
        k0, _, n0 = self.home()
        o = self.o
        keys, probs, warm = self.problem_args(n0)
        single = jnp.asarray(dc.single_lattice(self.params, o.greedy_turns, o.greedy_steps))
        static = self.static()
        greedy = dc.greedy_decision(static, True)(probs, single, self.params)
        t = None
        if o.time_grid != "none":
            t = 1e3 * dc.time_decision(
                dc.greedy_decision(static, False),
                lambda i: (take(probs, i), single, self.params),
                o.timing_problems,
                o.repeats,
                "greedy",
            )
        fields = dict(method="greedy", optimizer="-", gradient="-", K=None, M=None)
        fields.update(beta=self.beta_label(None), evals=float(len(single) * n0 + 1), grads=0.0)
        label = f"greedy {o.greedy_turns}x{o.greedy_steps} N={n0}"
        self.add(label, fields, greedy.actions, greedy.utility, slice(None), t)

        seeds = dc.seeds_decision(static, True)(keys, probs, warm, self.params)
        t = None
        if o.time_grid != "none":
            t = 1e3 * dc.time_decision(
                dc.seeds_decision(static, False),
                lambda i: (*jax.tree.map(lambda x: x[i], (keys, probs, warm)), self.params),
                o.timing_problems,
                o.repeats,
                "seeds",
            )
        fields = dict(method="seeds only", optimizer="-", gradient="-", K=k0, M=0)
        evals = seed_evaluations(static) + k0
        fields.update(beta=self.beta_label(None), evals=float(evals), grads=0.0)
        self.add(
            f"seed lattice K={k0} M=0 N={n0}", fields, seeds.actions, seeds.utility, slice(None), t
        )

    def run_scipy(self) -> None:
        o = self.o
        _, _, n0 = self.home()
        count = min(o.scipy_problems, len(self.ps.source))
        if count == 0:
            return
        kmax = max(o.scipy_restarts)
        static = self.static(restarts=kmax)
        keys, probs, warm = self.problem_args(n0)
        starts = np.asarray(dc.restart_starts(static)(keys, probs, warm, self.params))
        # compile the float32 J once before anything is timed
        utility_jit(jnp.asarray(starts[0, 0]), take(probs, 0), self.params, static)
        per = []  # per problem, per start: (actions, J, evals, seconds)
        for p in range(count):
            prob = take(probs, p)
            runs = []
            for i in range(kmax):
                t = time.perf_counter()
                plan, evals = plan_scipy_fd(
                    prob, starts[p, i : i + 1], self.params, static, o.fd_rel_step, o.scipy_maxiter
                )
                runs.append(
                    (np.asarray(plan.actions), float(plan.utility), evals, time.perf_counter() - t)
                )
            per.append(runs)
        for k in sorted(o.scipy_restarts):
            best = [max(runs[:k], key=lambda r: r[1]) for runs in per]
            fields = dict(
                method="scipy trust-constr",
                optimizer="trust-constr",
                gradient=f"2-point, rel {o.fd_rel_step:g}",
                K=k,
                M=o.scipy_maxiter,
            )
            fields.update(
                beta=self.beta_label(None),
                evals=float(np.median([sum(r[2] for r in runs[:k]) for runs in per])),
                grads=0.0,
            )
            t = 1e3 * float(np.median([sum(r[3] for r in runs[:k]) for runs in per]))
            self.add(
                f"scipy-fd K={k} maxiter={o.scipy_maxiter} N={n0}",
                fields,
                np.stack([b[0] for b in best]),
                np.array([b[1] for b in best]),
                slice(0, count),
                t,
            )


@functools.lru_cache(maxsize=4)
def _runner_for(config: Config):
    from avs_jax.experiments import Runner

    return Runner(config)


def run_study(
    config: Config, options: StudyOptions, runner=None, progress: bool = False
) -> StudyResult:
    """Run the planner study (see :class:`StudyOptions`); ``runner`` reuses compiled searches;
    ``progress`` prints each part's elapsed time to stderr."""
    check_study_options(options)
    t0 = time.perf_counter()

    def log(text: str) -> None:
        if progress:
            print(f"[{time.perf_counter() - t0:7.1f} s] {text}", file=sys.stderr, flush=True)

    config = dataclasses.replace(
        config, trials=dataclasses.replace(config.trials, methods=("NOSAL",))
    )
    study = _Study(config, options)
    o, static, params = options, study.static0, study.params
    started = time.perf_counter()
    captured: list = []
    world = None
    if runner is not None and runner.static != static:
        raise ValueError("run_study: the runner was built for another config")
    if o.search_trials > 0:
        runner = runner or _runner_for(config)
        world = search_batch(runner, o.search_trials)
        plan, execute = search_planner(static.optimizer, params, static, o)
        t = time.perf_counter()
        state, decisions = run_search(*world, params, plan, execute, captured)
        first = search_row(
            f"{static.optimizer} (config)",
            state,
            world[1].info,
            decisions,
            time.perf_counter() - t,
        )
    count = o.problems if captured else 0
    ps = capture_problem_set(captured, count, o.synthetic, static, o.seed)
    study.set_problems(ps)
    log(f"{len(captured)} decision problems captured, {len(ps.source)} in the study")

    _, _, n0 = study.home()
    horizons = sorted(set(o.horizons) | {n0})
    for n in horizons:
        study.run_lattice(n, timed=o.time_grid != "none" and n == n0)
        log(f"lattice N={n}")
    for opt in o.optimizers:
        for n in horizons if opt in o.horizon_optimizers else [n0]:
            if n in o.horizons or n == n0:
                study.run_grid(opt, n)
                log(f"{opt} grid N={n}")
    study.run_grid("adam", n0, fd_step=o.fd_rel_step)
    log("adam with finite differences")
    for b0 in o.anneal_from:
        study.run_anneal(b0)
        log(f"annealed from beta {b0:g}")
    study.run_reference_planners()
    study.run_scipy()
    log("greedy, seeds, scipy")

    if world is not None:
        for name in o.search_planners:
            plan, execute = search_planner(name, params, static, o)
            t = time.perf_counter()
            state, decisions = run_search(*world, params, plan, execute)
            study.searches.append(
                search_row(name, state, world[1].info, decisions, time.perf_counter() - t)
            )
            log(f"searches with {name}")
        study.searches.insert(0, first)
    meta = {
        "device": device_description(),
        "config": {
            "family": config.scene.family,
            "camera": f"{config.camera.width}x{config.camera.height}",
            "K0": static.restarts,
            "M0": static.iterations,
            "N0": static.horizon,
            "E": static.execute,
            "seed_plans": static.seed_plans,
            "learning_rate": static.learning_rate,
            "beta": float(params.beta),
            "max_actions": static.max_actions,
            "navigation": static.nav_enabled,
            "heuristic_distance": static.heuristic_distance,
        },
        "options": {
            k: list(v) if isinstance(v, tuple) else v for k, v in dataclasses.asdict(o).items()
        },
        "problems": {
            "search": ps.source.count("search"),
            "synthetic": ps.source.count("synthetic"),
        },
        "lattice": {str(n): f"{v['turns']}x{v['steps']}" for n, v in study.lattice.items()},
        "wall_s": time.perf_counter() - started,
    }
    return StudyResult(study.rows, study.searches, meta, study.details, ps)


# --- the command ------------------------------------------------------------------------------


def study_main(argv: list[str]) -> int:
    """``avs-jax bench planner-study``; returns the exit status."""
    args = study_parser().parse_args(argv)
    try:
        options = options_from_args(args)
        check_study_options(options)
        config = load_config(args.config, args.overrides)
    except (UsageError, ConfigError, TypeError) as e:
        return failed("bench planner-study", e)
    result = run_study(config, options, progress=True)
    command = "avs-jax bench planner-study " + " ".join(argv)
    print(study_markdown(result, command))
    if args.out:
        for path in write_study(result, args.out, command):
            print(f"wrote {path}")
    return 0
