"""The planner study's options: what it runs (:class:`StudyOptions`), their checks, the
``--quick`` subset and the command line that sets them."""

from __future__ import annotations

import argparse
import dataclasses

from avs_jax.planner import OPTIMIZERS
from avs_jax.study.searches import SEARCH_PLANNERS
from avs_jax.usage import UsageError, add_overrides_option

TIME_GRIDS = ("full", "diagonal", "none")


@dataclasses.dataclass(frozen=True)
class StudyOptions:
    """What the planner study runs; K0, M0, N0 are the config's restarts, iterations, horizon.

    problems: decision problems captured from real searches; synthetic: blob-belief ones.
    optimizers: run over restarts x iterations at N0; horizon_optimizers: also at every N of
    ``horizons``. fd_rel_step: relative step of the finite-difference gradients (the optax
    loop's and scipy's). anneal_from: β0 of the annealed rows (β0 -> β). scipy_*: the
    trust-constr rows (K in scipy_restarts, on the first scipy_problems problems).
    lattice_budget: most plans of the exhaustive reference per problem (headings chosen to
    fit, lattice_steps lengths). greedy_turns x greedy_steps: the greedy planner's lattice.
    time_grid: which optax rows are timed (full: all; diagonal: K0 or M0 or N0 held).
    search_trials: worlds of the whole searches (and of the capture run).
    """

    problems: int = 12
    synthetic: int = 4
    seed: int = 0
    optimizers: tuple[str, ...] = ("adam", "sgd", "lbfgs")
    horizon_optimizers: tuple[str, ...] = ("adam", "sgd", "lbfgs")
    restarts: tuple[int, ...] = (1, 4, 16, 64)
    iterations: tuple[int, ...] = (10, 30, 100, 300)
    horizons: tuple[int, ...] = (2, 3, 4, 5)
    fd_rel_step: float = 1e-3
    anneal_from: tuple[float, ...] = (2.0,)
    scipy_restarts: tuple[int, ...] = (1, 4, 16)
    scipy_maxiter: int = 100
    scipy_problems: int = 8
    lattice_budget: int = 120_000
    lattice_steps: int = 3
    greedy_turns: int = 72
    greedy_steps: int = 5
    time_grid: str = "diagonal"
    timing_problems: int = 3
    repeats: int = 3
    search_trials: int = 8
    search_planners: tuple[str, ...] = (
        "adam",
        "sgd",
        "lbfgs",
        "adam-fd",
        "adam-anneal",
        "greedy",
    )


QUICK = dict(
    problems=4,
    synthetic=2,
    optimizers=("adam", "lbfgs"),
    horizon_optimizers=("adam",),
    restarts=(1, 4, 16),
    iterations=(10, 30, 100),
    horizons=(2, 3),
    scipy_restarts=(4,),
    scipy_maxiter=30,
    scipy_problems=2,
    lattice_budget=20_000,
    timing_problems=2,
    search_trials=2,
    search_planners=("adam", "greedy"),
)
"""``--quick``: a small subset (for a first look; options given explicitly still win)."""


def check_study_options(o: StudyOptions) -> None:
    """Raise on bad study options, naming the option, the value and what is allowed."""

    def each(option, values, allowed):
        for v in values:
            if v not in allowed:
                raise UsageError(
                    f"{option} contains {v!r}, which is not allowed: use {', '.join(allowed)}"
                )

    each("--optimizers", o.optimizers, OPTIMIZERS)
    each("--horizon-optimizers", o.horizon_optimizers, OPTIMIZERS)
    each("--search-planners", o.search_planners, SEARCH_PLANNERS)
    if o.time_grid not in TIME_GRIDS:
        raise UsageError(
            f"--time-grid = {o.time_grid!r} is not allowed: use {', '.join(TIME_GRIDS)}"
        )
    for option, values in (
        ("--restarts", o.restarts),
        ("--iterations", o.iterations),
        ("--horizons", o.horizons),
        ("--scipy-restarts", o.scipy_restarts),
    ):
        if not values or min(values) < 1:
            raise UsageError(
                f"{option} = {list(values)} is not allowed: integers >= 1, at least one"
            )
    for option, value, low in (
        ("--problems", o.problems, 0),
        ("--synthetic", o.synthetic, 0),
        ("--scipy-maxiter", o.scipy_maxiter, 1),
        ("--scipy-problems", o.scipy_problems, 0),
        ("--lattice-budget", o.lattice_budget, 1),
        ("--lattice-steps", o.lattice_steps, 1),
        ("--timing-problems", o.timing_problems, 1),
        ("--repeats", o.repeats, 1),
        ("--search-trials", o.search_trials, 0),
    ):
        if value < low:
            raise UsageError(f"{option} = {value} is not allowed: must be an integer >= {low}")
    if o.greedy_turns < 1 or o.greedy_steps < 1:
        raise UsageError(
            f"--greedy-lattice = {o.greedy_turns} {o.greedy_steps} is not allowed: integers >= 1"
        )
    if o.problems + o.synthetic < 1:
        raise UsageError("--problems + --synthetic = 0 is not allowed: the study needs a problem")
    if o.problems > 0 and o.search_trials < 1:
        raise UsageError(
            f"--search-trials = {o.search_trials} is not allowed with --problems = {o.problems}:"
            " real problems are captured from searches, so it must be >= 1"
        )
    if not o.fd_rel_step > 0:
        raise UsageError(f"--fd-rel-step = {o.fd_rel_step} is not allowed: must be > 0")
    if any(not b > 0 for b in o.anneal_from):
        raise UsageError(
            f"--anneal-from = {list(o.anneal_from)} is not allowed: values must be > 0"
        )


def study_parser() -> argparse.ArgumentParser:
    d = StudyOptions()
    p = argparse.ArgumentParser(
        prog="avs-jax bench planner-study",
        description="The planner study: optax (Adam, SGD, L-BFGS) over K x M x N, finite"
        " differences, scipy trust-constr, greedy and the exhaustive lattice on one problem"
        " set, and whole searches with each planner (see avs_jax.study.planner_study).",
    )
    p.add_argument("--config", default="smoke.toml", help="config (default smoke.toml)")
    add_overrides_option(p)
    p.add_argument("--quick", action="store_true", help="a small subset (options given win)")
    p.add_argument("--out", default=None, metavar="DIR", help="write study.md/csv/json/png")
    lists = {
        "optimizers": str,
        "horizon_optimizers": str,
        "restarts": int,
        "iterations": int,
        "horizons": int,
        "anneal_from": float,
        "scipy_restarts": int,
        "search_planners": str,
    }
    for f in dataclasses.fields(StudyOptions):
        flag = "--" + f.name.replace("_", "-")
        default = getattr(d, f.name)
        if f.name in ("greedy_turns", "greedy_steps"):
            continue
        if f.name in lists:
            p.add_argument(
                flag,
                nargs="+",
                type=lists[f.name],
                default=None,
                help=f"default {' '.join(map(str, default))}",
            )
        else:
            p.add_argument(flag, type=type(default), default=None, help=f"default {default}")
    p.add_argument(
        "--greedy-lattice",
        nargs=2,
        type=int,
        default=None,
        metavar=("TURNS", "STEPS"),
        help=f"default {d.greedy_turns} {d.greedy_steps}",
    )
    return p


def options_from_args(args: argparse.Namespace) -> StudyOptions:
    """StudyOptions from parsed arguments: explicit values, else --quick's, else defaults."""
    values = {}
    for f in dataclasses.fields(StudyOptions):
        given = getattr(args, f.name, None)
        if f.name in ("greedy_turns", "greedy_steps") and args.greedy_lattice is not None:
            given = args.greedy_lattice[0 if f.name == "greedy_turns" else 1]
        if given is not None:
            values[f.name] = tuple(given) if isinstance(given, list) else given
        elif args.quick and f.name in QUICK:
            values[f.name] = QUICK[f.name]
    return StudyOptions(**values)
