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
  in actions;
- how many of the trial pairs each side found (every target), how many only A and only B
  found, and the exact McNemar p-value of those discordant finds (a switch may change what is
  found more than how fast: a truncated trial counts its whole budget of actions).

The statistics, seeds and definitions are the report's (:func:`avs_jax.report.paired_comparison`):
a pair whose B is NOSAL gives the numbers of ``report.md``. With ``--seed-means`` each
method's trials are first averaged over the seeds of each configuration ``(layout, target,
start)``, and those means are paired: a seed changes only a trial's random draws, and where
the seeds of a configuration give the same record (bench/seed_replicates.py) pairing trials
would count that configuration once per seed. Printed as markdown, all targets and then each
target, or as JSON with ``--json``; nothing is written.

``--seeds FIRST-LAST`` (or ``--seeds N``) keeps only the trials of those seeds, in both runs
with ``--against``: a merged run's later seeds, say, tested alone as a replication of what
its earlier seeds showed, without merging them apart.

``--against OTHER`` compares two runs instead of two methods, for an ablation: each method
that both runs ran is paired with itself in ``OTHER`` (A: this run, B: ``OTHER``) on the
configurations both ran, with the same statistics. The runs must agree in what a
configuration ``(layout, target, start, seed)`` is (:data:`CONFIGURATION_VALUES`); every
other value in which their configs differ is listed beside the tables, the switch under
study and any other.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import re
import sys

import numpy as np

from avs_jax.command_errors import print_result
from avs_jax.config import to_dict
from avs_jax.merge import MERGEABLE
from avs_jax.report import (
    BASELINE,
    CONFIGURATION_KEY,
    QUANTITIES,
    ReportError,
    Run,
    check_resampling,
    fmt_improvements,
    fmt_p,
    load_run,
    pair_key,
    pair_up,
    paired_comparison,
    paired_test_cells,
    scopes_of,
    titled_scopes,
    to_json,
)
from avs_jax.statistics import mcnemar_exact_p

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


def finished_methods(run: Run) -> list[str]:
    """The run's methods (:attr:`Run.methods`, the report's order) that have finished trials."""
    return [m for m in run.methods if any(r["method"] == m for r in run.rows)]


def asked_methods(asked: list[str], present: list[str], where: str) -> list[str]:
    """``asked``, each checked to be one of ``present`` and named once; ``where`` ends the
    message for one that is not. Raises ReportError."""
    unknown = [m for m in asked if m not in present]
    if unknown:
        raise ReportError(f"--methods: {', '.join(unknown)} {where}")
    if len(set(asked)) != len(asked):
        raise ReportError(f"--methods: {' '.join(asked)} names a method twice")
    return list(asked)


def chosen_methods(run: Run, asked: list[str] | None, command: str = "compare") -> list[str]:
    """The methods to pair: ``asked`` (checked against the run's), else the run's methods
    that have finished trials (:func:`finished_methods`). Raises ReportError for an unknown
    or repeated method, or fewer than two (the message names ``command``)."""
    present = finished_methods(run)
    methods = present
    if asked is not None:
        held = ", ".join(present) or "no method"
        methods = asked_methods(
            asked, present, f"not in {run.path}, whose finished trials are of {held}"
        )
    if len(methods) < 2:
        raise ReportError(
            f"{run.path}: {command} needs two methods with finished trials, "
            f"found {', '.join(methods) or 'none'}"
        )
    return methods


CONFIGURATION_VALUES = (
    "trials.targets",
    "trials.starts",
    "trials.seed",
    "trials.start_turn_deg",
)
"""With every ``scene`` value, what makes a (layout, target, start, seed) the same trial in
two runs (its office, target, start pose and heading, and PRNG key): runs compared with
``--against`` must agree in them."""


def config_changes(run: Run, other: Run, named: str | None = None) -> list[dict]:
    """``{"value": "section.key", "run": ..., "against": ...}`` for every config value in
    which ``run`` and ``other`` differ, the trials' ranges and batching
    (:data:`~avs_jax.merge.MERGEABLE`) aside. Raises ReportError where they differ in a
    ``scene`` value or one of :data:`CONFIGURATION_VALUES`; its message starts with
    ``named`` (default ``--against OTHER``)."""
    a, b = to_dict(run.config), to_dict(other.config)
    changes = [
        {"value": f"{section}.{key}", "run": a[section][key], "against": b[section].get(key)}
        for section in a
        for key in a[section]
        if a[section][key] != b.get(section, {}).get(key)
        and not (section == "trials" and key in MERGEABLE)
    ]
    fixed = [
        c["value"]
        for c in changes
        if c["value"].startswith("scene.") or c["value"] in CONFIGURATION_VALUES
    ]
    if fixed:
        raise ReportError(
            f"{named or f'--against {other.path}'}: its {', '.join(fixed)} "
            f"{'differs' if len(fixed) == 1 else 'differ'} from {run.path}'s, so "
            "their trials are not the same configurations; runs compared so must agree in "
            f"every scene value and in {', '.join(CONFIGURATION_VALUES)}"
        )
    return changes


def shared_methods(run: Run, other: Run, asked: list[str] | None) -> list[str]:
    """The methods to pair across two runs: ``asked`` (each must have finished trials in
    both), else those with finished trials in both, in ``run``'s order. Raises ReportError
    for a method missing from either, a repeated one, or none."""
    mine, theirs = finished_methods(run), finished_methods(other)
    both = [m for m in mine if m in theirs]
    if asked is not None:
        where = f"not finished in both {run.path} and {other.path}; both hold"
        return asked_methods(asked, both, f"{where} {', '.join(both) or 'no method'}")
    if not both:
        raise ReportError(
            f"{run.path} ({', '.join(mine) or 'no method'}) and {other.path} "
            f"({', '.join(theirs) or 'no method'}) have no method with finished trials in "
            "common"
        )
    return both


def parse_seeds(text: str) -> range:
    """``"8-11"`` -> ``range(8, 12)``, ``"5"`` -> ``range(5, 6)``. Raises ReportError naming
    the value and what is allowed."""
    found = re.fullmatch(r"(\d+)(?:-(\d+))?", text.strip())
    if found is None or int(found[2] or found[1]) < int(found[1]):
        raise ReportError(
            f"--seeds = {text!r} is not allowed: one seed (8) or a range FIRST-LAST of whole "
            "numbers with FIRST <= LAST (8-11)"
        )
    return range(int(found[1]), int(found[2] or found[1]) + 1)


def only_seeds(run: Run, seeds: range) -> Run:
    """``run`` with only the trial rows whose seed is in ``seeds``. Raises ReportError when
    none is, naming the seeds the run holds."""
    kept = [r for r in run.rows if r["seed"] in seeds]
    if not kept:
        held = seed_spans(sorted({r["seed"] for r in run.rows}))
        raise ReportError(
            f"{run.path} has no finished trial of seed{'s' * (len(seeds) > 1)} "
            f"{seed_spans(list(seeds))} (its seeds: {held})"
        )
    return dataclasses.replace(run, rows=kept)


def seed_spans(values: list[int]) -> str:
    """Sorted whole numbers as runs of consecutive ones: ``"0 to 11, 14"``; ``"none"``."""
    spans: list[list[int]] = []
    for v in values:
        if spans and v == spans[-1][1] + 1:
            spans[-1][1] = v
        else:
            spans.append([v, v])
    return ", ".join(f"{a} to {b}" if a != b else str(a) for a, b in spans) or "none"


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


def found_pairs(rows_a: list[dict], rows_b: list[dict]) -> dict:
    """Finds on the trial pairs (same layout, target, start, seed) of two row sets: ``pairs``,
    ``found_a`` and ``found_b`` (trials whose every target was found), ``only_a`` and
    ``only_b`` (pairs found by that side alone) and ``mcnemar_p``
    (:func:`~avs_jax.statistics.mcnemar_exact_p` of the two)."""
    found_a, found_b = (side[:, 0] > 0 for side in pair_up(rows_a, rows_b, ("found",)))
    only_a, only_b = int(np.sum(found_a & ~found_b)), int(np.sum(found_b & ~found_a))
    return {
        "pairs": int(found_a.size),
        "found_a": int(np.sum(found_a)),
        "found_b": int(np.sum(found_b)),
        "only_a": only_a,
        "only_b": only_b,
        "mcnemar_p": mcnemar_exact_p(only_a, only_b),
    }


def found_cell(found: dict) -> str:
    """``found A \\ B (A only \\ B only), p`` of :func:`found_pairs`."""
    if found["pairs"] == 0:
        return "-"
    return (
        f"{found['found_a']} \\ {found['found_b']} ({found['only_a']} \\ {found['only_b']}), "
        f"p = {fmt_p(found['mcnemar_p'])}"
    )


def pair_labels(scope: str, a: str, b: str) -> tuple[str, ...]:
    """The labels that seed a pair's statistics (:func:`avs_jax.statistics.rng_for`): those
    of the report's pair with NOSAL for ``b`` = NOSAL, so that both give the same numbers."""
    return (scope, a) if b == BASELINE else (scope, a, "against", b)


def method_rows(run: Run, method: str, targets: list[int]) -> list[dict]:
    """The rows of one method of ``run`` whose target is one of ``targets``."""
    return [r for r in run.rows if r["method"] == method and r["target"] in targets]


def build_comparison(
    run: Run,
    methods: list[str],
    n_boot: int = 2000,
    seed: int = 0,
    n_perm: int = 10_000,
    by_seed_means: bool = False,
    against: Run | None = None,
    seeds: range | None = None,
) -> dict:
    """Every pair of ``methods`` in every scope (all targets, then each target), JSON-ready;
    with ``against``, each of ``methods`` in ``run`` (A) against the same method in
    ``against`` (B) instead, with the config values in which the runs differ
    (:func:`config_changes`, which raises first for runs whose trials are not the same).
    ``by_seed_means`` pairs configurations' seed means (:func:`seed_means`) over the seeds
    both sides ran (:func:`common_trials`), not trials. ``seeds`` keeps only those seeds'
    trials (:func:`only_seeds`, of runs already cut to them too) in both runs."""
    changes = None if against is None else config_changes(run, against)
    if seeds is not None:
        run = only_seeds(run, seeds)
        against = None if against is None else only_seeds(against, seeds)
    scopes = []
    for scope, targets in scopes_of(run.config):
        if against is None:
            sides = [(a, run, b, run, pair_labels(scope, a, b)) for a, b in method_pairs(methods)]
        else:
            sides = [(m, run, m, against, (scope, m, "against run")) for m in methods]
        pairs = []
        for a, run_a, b, run_b, labels in sides:
            rows_a, rows_b = method_rows(run_a, a, targets), method_rows(run_b, b, targets)
            found = found_pairs(rows_a, rows_b)
            if by_seed_means:
                rows_a, rows_b = (seed_means(r) for r in common_trials(rows_a, rows_b))
            vs = paired_comparison(rows_a, rows_b, labels, n_boot, seed, n_perm)
            pairs.append({"method": a, "against": b, **vs, "found": found})
        scopes.append({"scope": scope, "targets": targets, "pairs": pairs})
    out: dict = {"run": str(run.path)}
    if against is not None:
        out.update(against_run=str(against.path), differences=changes)
    if seeds is not None:
        out.update(seeds=[seeds[0], seeds[-1]])
    return {
        **out,
        "methods": methods,
        "bootstrap": {"resamples": n_boot, "seed": seed},
        "sign_flip_permutations": n_perm,
        "paired_on": "seed means of configurations" if by_seed_means else "trials",
        "scopes": scopes,
    }


def listed_changes(changes: list[dict], first: str = "A", second: str = "B") -> str:
    """:func:`config_changes` as ``value = X (first) against Y (second); ...``."""
    return "; ".join(
        f"{c['value']} = {json.dumps(c['run'])} ({first}) against {json.dumps(c['against'])} "
        f"({second})"
        for c in changes
    )


def seeds_clause(seeds: list[int]) -> str:
    """``", of seeds 8 to 11 only"`` for the ``[first, last]`` seeds of a comparison."""
    first, last = seeds
    return f", of seed{'s' * (first != last)} {seed_spans(list(range(first, last + 1)))} only"


def _changes_line(comparison: dict) -> str:
    changes = comparison["differences"]
    if not changes:
        return "The two runs' configs differ in no value but the trials' ranges and batching."
    return f"The two runs' configs differ in: {listed_changes(changes)}."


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
    against = comparison.get("against_run")
    if against is None:
        title, who = comparison["run"], "method A with method B"
    else:
        title = f"{comparison['run']} (A) against {against} (B)"
        who = f"each method of {comparison['run']} (A) with the same method of {against} (B)"
    if "seeds" in comparison:
        paired += seeds_clause(comparison["seeds"])
    lines = [
        f"# Paired comparisons: {title}",
        "",
        f"Each row pairs {who} on {paired}. Differences are A − B in "
        "actions; improvement = 100 (1 − mean A / mean B). Intervals: 95 % percentile "
        f"bootstrap, {boot['resamples']} resamples, seed {boot['seed']}, configurations "
        "resampled in pairs.",
    ]
    if against is not None:
        lines += ["", _changes_line(comparison)]
    for title, scope in titled_scopes(comparison["scopes"]):
        lines += [
            "",
            f"## {title}",
            "",
            "| A | B | pairs | A − B in actions: mean [95 % CI] | Wilcoxon p | sign-flip p "
            "| improvement of A over B (%): actions \\ time [95 % CI] "
            "| found A \\ B of trial pairs (A only \\ B only), exact McNemar p |",
            "| --- | --- | --- | --- | --- | --- | --- | --- |",
        ]
        for pair in scope["pairs"]:
            cells = " | ".join(paired_test_cells(pair))
            lines.append(
                f"| {pair['method']} | {pair['against']} | {cells} | {fmt_improvements(pair)} "
                f"| {found_cell(pair['found'])} |"
            )
    return "\n".join(lines) + "\n"


def add_run_and_methods(p: argparse.ArgumentParser) -> None:
    """The run folder and ``--methods`` arguments of the commands that pair a run's methods
    (compare, power)."""
    p.add_argument("run_dir", help="folder of a run (config.toml, trials.csv or shard-*-of-*/)")
    p.add_argument(
        "--methods",
        nargs="+",
        default=None,
        metavar="METHOD",
        help="the methods to pair, in this order (default: the run's, in config order)",
    )


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="avs-jax compare", description=DESCRIPTION)
    add_run_and_methods(p)
    p.add_argument(
        "--against",
        default=None,
        metavar="OTHER_RUN",
        help="pair each method with the same method of this run (an ablation: the runs "
        "differ in a switch, not in their trials) instead of with the run's other methods",
    )
    add_pairing_options(p, "each method's", "in both runs with --against")
    return p


def add_pairing_options(p: argparse.ArgumentParser, whose: str, where: str) -> None:
    """``--bootstrap``, ``--permutations``, ``--seed``, ``--seed-means``, ``--seeds`` and
    ``--json`` of the commands that pair trials (compare, contrast); ``whose`` trials are
    averaged by ``--seed-means``, and ``where`` ends ``--seeds``' help."""
    p.add_argument("--bootstrap", type=int, default=2000, help="bootstrap resamples")
    p.add_argument("--permutations", type=int, default=10_000, help="sign-flip patterns drawn")
    p.add_argument("--seed", type=int, default=0, help="seed of the bootstrap and permutations")
    p.add_argument(
        "--seed-means",
        action="store_true",
        help=f"pair configurations (layout, target, start), {whose} trials averaged "
        "over their seeds first, instead of trials",
    )
    p.add_argument(
        "--seeds",
        default=None,
        metavar="FIRST-LAST",
        help=f"only the trials of these seeds (e.g. 8-11, or one seed: 8), {where}",
    )
    p.add_argument("--json", action="store_true", help="print JSON instead of markdown")


def pairing_seeds(args: argparse.Namespace) -> range | None:
    """The checked ``--seeds`` of :func:`add_pairing_options` (None without it). Raises
    ReportError for ``--bootstrap`` or ``--permutations`` below 1 or a bad range."""
    check_resampling(args.bootstrap, args.permutations)
    return None if args.seeds is None else parse_seeds(args.seeds)


def main(argv: list[str]) -> int:
    """``avs-jax compare DIR [--against OTHER] [--methods M ...] [--bootstrap N]
    [--permutations N] [--seed S] [--seed-means] [--json]``; returns 0, or 2 with one
    ``avs-jax compare: error: ...`` line on stderr."""
    args = _parser().parse_args(argv)
    render = to_json if args.json else to_markdown
    return print_result("compare", lambda: _comparison(args), render)


def _comparison(args: argparse.Namespace) -> dict:
    """The comparison :func:`main`'s parsed ``args`` ask for (:func:`build_comparison`)."""
    seeds = pairing_seeds(args)
    run = load_run(args.run_dir)
    other = None if args.against is None else load_run(args.against)
    if seeds is not None:  # first, so that the methods are those with trials of the seeds
        run = only_seeds(run, seeds)
        other = None if other is None else only_seeds(other, seeds)
    if other is None:
        methods = chosen_methods(run, args.methods)
    else:
        methods = shared_methods(run, other, args.methods)
    stats = (args.bootstrap, args.seed, args.permutations, args.seed_means)
    return build_comparison(run, methods, *stats, against=other, seeds=seeds)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
