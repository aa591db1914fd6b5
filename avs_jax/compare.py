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
a pair whose B is NOSAL gives the numbers of ``report.md``. Printed as markdown, all targets
and then each target, or as JSON with ``--json``; nothing is written.
"""

from __future__ import annotations

import argparse
import sys

from avs_jax.config import ConfigError
from avs_jax.report import (
    BASELINE,
    ReportError,
    Run,
    fmt_improvements,
    load_run,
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


def build_comparison(
    run: Run, methods: list[str], n_boot: int = 2000, seed: int = 0, n_perm: int = 10_000
) -> dict:
    """Every pair of ``methods`` in every scope (all targets, then each target), JSON-ready."""
    scopes = []
    for scope, targets in scopes_of(run.config):
        rows = [r for r in run.rows if r["target"] in targets]
        by_method = {m: [r for r in rows if r["method"] == m] for m in methods}
        pairs = []
        for a, b in method_pairs(methods):
            labels = (scope, a) if b == BASELINE else (scope, a, "against", b)
            vs = paired_comparison(by_method[a], by_method[b], labels, n_boot, seed, n_perm)
            pairs.append({"method": a, "against": b, **vs})
        scopes.append({"scope": scope, "targets": targets, "pairs": pairs})
    return {
        "run": str(run.path),
        "methods": methods,
        "bootstrap": {"resamples": n_boot, "seed": seed},
        "sign_flip_permutations": n_perm,
        "scopes": scopes,
    }


def to_markdown(comparison: dict) -> str:
    """The comparison as markdown tables, one per scope, headed as the report's
    (:func:`~avs_jax.report.titled_scopes`)."""
    boot = comparison["bootstrap"]
    lines = [
        f"# Paired comparisons: {comparison['run']}",
        "",
        "Each row pairs method A with method B on the configurations (layout, target, start, "
        "seed) both ran. Differences are A − B in actions; improvement = 100 (1 − mean A / "
        f"mean B). Intervals: 95 % percentile bootstrap, {boot['resamples']} resamples, seed "
        f"{boot['seed']}, configurations resampled in pairs.",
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
    p.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    return p


def main(argv: list[str]) -> int:
    """``avs-jax compare DIR [--methods M ...] [--bootstrap N] [--permutations N] [--seed S]
    [--json]``; returns 0, or 2 with one ``avs-jax compare: error: ...`` line on stderr."""
    from avs_jax.cli import error_line

    args = _parser().parse_args(argv)
    try:
        if args.bootstrap < 1 or args.permutations < 1:
            raise ReportError("--bootstrap and --permutations must be >= 1")
        run = load_run(args.run_dir)
        methods = chosen_methods(run, args.methods)
        comparison = build_comparison(run, methods, args.bootstrap, args.seed, args.permutations)
    except (ConfigError, OSError) as e:
        print(error_line("compare", e), file=sys.stderr)
        return 2
    print(to_json(comparison) if args.json else to_markdown(comparison), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
