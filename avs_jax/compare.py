"""``avs-jax compare DIR``: every pair of a run's methods, paired on configurations.

``avs-jax report`` pairs each method with NOSAL; the paper's other claims (which attention
method is best, whether the combined ones beat each single one) pair two attention methods.
For each pair (A, B) of the run's methods (``--methods`` picks them and their order; A comes
before B, and NOSAL is always B) on the configurations ``(layout, target, start, seed)`` both
ran, this gives:

- the mean paired difference A − B in actions, with its percentile bootstrap interval;
- the improvement of A over B, ``100 (1 - mean(A) / mean(B))``, in actions and in search
  time, with intervals that resample configurations in pairs;
- the Wilcoxon signed-rank p-value and the sign-flip permutation p-value of the differences
  in actions.

The statistics, seeds and definitions are the report's (:func:`avs_jax.report.paired_comparison`):
a pair whose B is NOSAL gives the numbers of ``report.md``. With ``--seed-means`` each
method's trials are first averaged over the seeds of each configuration ``(layout, target,
start)``, and those means are paired: a seed changes only a trial's random draws, and where
the seeds of a configuration give the same record (bench/seed_replicates.py) pairing trials
would count that configuration once per seed. Printed as markdown, all targets and then each
target, or as JSON with ``--json``; nothing is written.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from avs_jax.config import ConfigError
from avs_jax.report import (
    BASELINE,
    CONFIGURATION_KEY,
    QUANTITIES,
    ReportError,
    Run,
    fmt_improvements,
    load_run,
    pair_key,
    paired_comparison,
    paired_test_cells,
    scopes_of,
    titled_scopes,
    to_json,
)

DESCRIPTION = (
    "Every pair of a run's methods on the configurations both ran: the mean difference in "
    "actions, the improvement in actions and time with 95 % bootstrap intervals, and the "
    "paired Wilcoxon and sign-flip tests (printed; nothing is written)."
)
"""The ``--help`` text."""


def method_pairs(methods: list[str]) -> list[tuple[str, str]]:
    """(A, B) for every two of ``methods``, A before B in their order, NOSAL always B."""
    pairs = []
    for i, a in enumerate(methods):
        for b in methods[i + 1 :]:
            pairs.append((b, a) if a == BASELINE else (a, b))
    return pairs


def chosen_methods(run: Run, asked: list[str] | None) -> list[str]:
    """The methods to pair: ``asked`` (checked against the run's), else those of the run's
    methods (:attr:`Run.methods`, the report's order) that have finished trials. Raises
    ReportError for an unknown or repeated method, or fewer than two."""
    present = [m for m in run.methods if any(r["method"] == m for r in run.rows)]
    if asked is None:
        methods = present
    else:
        unknown = [m for m in asked if m not in present]
        if unknown:
            raise ReportError(
                f"--methods: {', '.join(unknown)} not in {run.path}, whose finished trials "
                f"are of {', '.join(present) or 'no method'}"
            )
        if len(set(asked)) != len(asked):
            raise ReportError(f"--methods: {' '.join(asked)} names a method twice")
        methods = list(asked)
    if len(methods) < 2:
        raise ReportError(
            f"{run.path}: compare needs two methods with finished trials, "
            f"found {', '.join(methods) or 'none'}"
        )
    return methods


SEED_MEAN = -1
"""The ``seed`` of a row that averages a configuration's seeds (:func:`seed_means`)."""


def seed_means(rows: list[dict]) -> list[dict]:
    """One method's rows averaged over the seeds of each configuration: per (layout, target,
    start) a row with ``seed`` :data:`SEED_MEAN`, the float64 means of the
    :data:`~avs_jax.report.QUANTITIES` columns and ``seeds``, how many were averaged.
    Raises ReportError for rows of more than one method."""
    methods = {r["method"] for r in rows}
    if len(methods) > 1:
        raise ReportError(f"seed means take one method's rows, got {', '.join(sorted(methods))}")
    groups: dict[tuple, list[dict]] = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in CONFIGURATION_KEY), []).append(r)
    columns = [col for _, col in QUANTITIES]
    out = []
    for key, group in sorted(groups.items()):
        row = dict(zip(CONFIGURATION_KEY, key, strict=True))
        row.update(method=group[0]["method"], seed=SEED_MEAN, seeds=len(group))
        for col in columns:
            row[col] = float(np.mean(np.array([g[col] for g in group], np.float64)))
        out.append(row)
    return out


def common_trials(rows_a: list[dict], rows_b: list[dict]) -> tuple[list[dict], list[dict]]:
    """The rows of each set whose (layout, target, start, seed) the other set also holds, so
    that seed means of two methods average the same seeds."""
    both = {pair_key(r) for r in rows_a} & {pair_key(r) for r in rows_b}
    return [r for r in rows_a if pair_key(r) in both], [r for r in rows_b if pair_key(r) in both]


def build_comparison(
    run: Run,
    methods: list[str],
    n_boot: int = 2000,
    seed: int = 0,
    n_perm: int = 10_000,
    by_seed_means: bool = False,
) -> dict:
    """Every pair of ``methods`` in every scope (all targets, then each target), JSON-ready;
    ``by_seed_means`` pairs configurations' seed means (:func:`seed_means`) over the seeds
    both methods ran (:func:`common_trials`), not trials."""
    scopes = []
    for scope, targets in scopes_of(run.config):
        rows = [r for r in run.rows if r["target"] in targets]
        by_method = {m: [r for r in rows if r["method"] == m] for m in methods}
        pairs = []
        for a, b in method_pairs(methods):
            labels = (scope, a) if b == BASELINE else (scope, a, "against", b)
            rows_a, rows_b = by_method[a], by_method[b]
            if by_seed_means:
                rows_a, rows_b = (seed_means(r) for r in common_trials(rows_a, rows_b))
            vs = paired_comparison(rows_a, rows_b, labels, n_boot, seed, n_perm)
            pairs.append({"method": a, "against": b, **vs})
        scopes.append({"scope": scope, "targets": targets, "pairs": pairs})
    return {
        "run": str(run.path),
        "methods": methods,
        "bootstrap": {"resamples": n_boot, "seed": seed},
        "sign_flip_permutations": n_perm,
        "paired_on": "seed means of configurations" if by_seed_means else "trials",
        "scopes": scopes,
    }


def to_markdown(comparison: dict) -> str:
    """The comparison as markdown tables, one per scope, headed as the report's
    (:func:`~avs_jax.report.titled_scopes`)."""
    boot = comparison["bootstrap"]
    if comparison.get("paired_on") == "seed means of configurations":
        paired = (
            "the configurations (layout, target, start) both ran, each method's trials "
            "averaged over the seeds of a configuration first"
        )
    else:
        paired = "the configurations (layout, target, start, seed) both ran"
    lines = [
        f"# Paired comparisons: {comparison['run']}",
        "",
        f"Each row pairs method A with method B on {paired}. Differences are A − B in "
        "actions; improvement = 100 (1 − mean A / mean B). Intervals: 95 % percentile "
        f"bootstrap, {boot['resamples']} resamples, seed {boot['seed']}, configurations "
        "resampled in pairs.",
    ]
    for title, scope in titled_scopes(comparison["scopes"]):
        lines += [
            "",
            f"## {title}",
            "",
            "| A | B | pairs | A − B in actions: mean [95 % CI] | Wilcoxon p | sign-flip p "
            "| improvement of A over B (%): actions \\ time [95 % CI] |",
            "| --- | --- | --- | --- | --- | --- | --- |",
        ]
        for pair in scope["pairs"]:
            cells = " | ".join(paired_test_cells(pair))
            lines.append(
                f"| {pair['method']} | {pair['against']} | {cells} | {fmt_improvements(pair)} |"
            )
    return "\n".join(lines) + "\n"


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="avs-jax compare", description=DESCRIPTION)
    p.add_argument("run_dir", help="folder of a run (config.toml, trials.csv or shard-*-of-*/)")
    p.add_argument(
        "--methods",
        nargs="+",
        default=None,
        metavar="METHOD",
        help="the methods to pair, in this order (default: the run's, in config order)",
    )
    p.add_argument("--bootstrap", type=int, default=2000, help="bootstrap resamples")
    p.add_argument("--permutations", type=int, default=10_000, help="sign-flip patterns drawn")
    p.add_argument("--seed", type=int, default=0, help="seed of the bootstrap and permutations")
    p.add_argument(
        "--seed-means",
        action="store_true",
        help="pair configurations (layout, target, start), each method's trials averaged "
        "over their seeds first, instead of trials",
    )
    p.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    return p


def main(argv: list[str]) -> int:
    """``avs-jax compare DIR [--methods M ...] [--bootstrap N] [--permutations N] [--seed S]
    [--seed-means] [--json]``; returns 0, or 2 with one ``avs-jax compare: error: ...`` line
    on stderr."""
    from avs_jax.cli import error_line

    args = _parser().parse_args(argv)
    try:
        if args.bootstrap < 1 or args.permutations < 1:
            raise ReportError("--bootstrap and --permutations must be >= 1")
        run = load_run(args.run_dir)
        methods = chosen_methods(run, args.methods)
        comparison = build_comparison(
            run, methods, args.bootstrap, args.seed, args.permutations, args.seed_means
        )
    except (ConfigError, OSError) as e:
        print(error_line("compare", e), file=sys.stderr)
        return 2
    print(to_json(comparison) if args.json else to_markdown(comparison), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
