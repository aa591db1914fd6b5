"""``avs-jax power DIR``: how often would ``avs-jax compare``'s Wilcoxon tests reach a level
with more seeds, if new seeds behaved like the run's?

A seed changes only a trial's random draws, so a run's seeds are the random part of its
design and its configurations ``(layout, target, start)`` the fixed part. For each pair
(A, B) of the run's methods and each number of seeds S, ``--resamples`` times: S seeds are
drawn with replacement from each configuration's seeds that both methods ran (the same draw
for A and B, so that trials stay paired), and the two-sided Wilcoxon signed-rank test of
A − B in actions is made on the configuration means (as ``compare --seed-means``) and on the
trial pairs (as ``compare``). The power at S is the fraction of resamples whose p is below
``--alpha``.

This is a bootstrap of the run's own per-configuration differences: it estimates how often
the tests would reach the level if the lead were what the run measured, and with S beyond a
configuration's seeds its trials repeat. What it can show is which test more seeds can
settle: more seeds sharpen each configuration's mean, while the configuration-mean test
stays bounded by how the lead is spread over the configurations.

With ``--mean-difference D ...`` every nonzero difference of a pair is first shifted by one
constant so that its configuration means average D actions (A − B), tied pairs (both trials
cut at the cap) left tied: the power against a mean lead of D if the run's spread over
configurations and seeds stayed as it is. At D = 0 it is how often each test rejects
although the configurations' mean lead is nil, which can exceed ``--alpha`` where the
differences are spread unevenly (the Wilcoxon test asks whether they are symmetric about
zero, not whether their mean is zero).

With ``--configurations C ...`` each draw first takes C of the run's configurations with
replacement, then S seeds of each: the power of a grid of C configurations whose differences
are spread as the run's are (a model of more layouts, targets or starts like the run's, not
a run of other offices). The configuration-mean test's power is bounded by the number of
configurations, not of seeds; this says how many would lift it. Drawn so, with no mean lead
the trial-pair test can reject far more often than ``--alpha``: each drawn grid has a lead
of its own, which the trial pairs, counting every seed as new evidence, find. Its p speaks
of the run's own configurations; the configuration-mean p of configurations like them.

Printed as markdown, all targets and then each target, or as JSON with ``--json``; nothing
is written.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Sequence

import numpy as np

from avs_jax.command_errors import print_result
from avs_jax.compare import add_run_and_methods, chosen_methods, method_pairs, method_rows
from avs_jax.report import (
    CONFIGURATION_KEY,
    ReportError,
    Run,
    fmt_p,
    load_run,
    pair_key,
    scopes_of,
    titled_scopes,
    to_json,
)
from avs_jax.statistics import rng_for, wilcoxon_signed_rank

DESCRIPTION = (
    "For each pair of a run's methods: how often the Wilcoxon tests of avs-jax compare (on "
    "configuration means and on trial pairs) would reach --alpha with S seeds per "
    "configuration, resampling the run's own seeds (printed; nothing is written)."
)
"""The ``--help`` text."""

MIN_SEEDS = 2
"""Seeds a configuration needs, in both methods, for its seeds to be resampled."""

MAX_DRAWS = 2_000_000
"""Most draws of one configuration's seeds at one S (``--resamples`` x S), so that the
draws of a run's configurations fit in memory (27 configurations: 432 MB of float64)."""

MAX_DRAWN_TRIALS = 27 * MAX_DRAWS
"""Most trials drawn at one S with ``--configurations`` C (``--resamples`` x C x S): the
memory of 27 configurations at :data:`MAX_DRAWS`."""


def configuration_differences(
    rows_a: list[dict], rows_b: list[dict]
) -> tuple[list[np.ndarray], np.ndarray]:
    """A − B in actions per configuration ``(layout, target, start)``, over the seeds both
    ran.

    Returns:
      (differences, mean_differences): per configuration in key order a float64 (seeds,)
      array of the trial pairs' differences in seed order, and float64 (configurations,)
      of mean(A) − mean(B) over those seeds (``compare --seed-means``'s pairing).
    """
    a = {pair_key(r): float(r["actions"]) for r in rows_a}
    b = {pair_key(r): float(r["actions"]) for r in rows_b}
    groups: dict[tuple, list[tuple]] = {}
    for key in sorted(a.keys() & b.keys()):
        groups.setdefault(key[: len(CONFIGURATION_KEY)], []).append(key)
    differences, means = [], []
    for _, keys in sorted(groups.items()):
        va = np.array([a[k] for k in keys], np.float64)
        vb = np.array([b[k] for k in keys], np.float64)
        differences.append(va - vb)
        means.append(float(np.mean(va)) - float(np.mean(vb)))
    return differences, np.array(means, np.float64)


def shifted_to(
    differences: list[np.ndarray], means: np.ndarray, mean_difference: float
) -> list[np.ndarray]:
    """``differences`` (float64 (n_c,) per configuration) with every nonzero one shifted by
    one constant so that the configuration means (``means``, float64 (configurations,))
    average ``mean_difference``; tied pairs (both trials cut at the cap, or the same record)
    stay tied. Unchanged where every difference is zero. ``means`` is passed, not recomputed
    from ``differences``: it is :func:`configuration_differences`'s mean(A) − mean(B), whose
    rounding differs, so that D equal to the reported mean shifts by exactly zero."""
    nonzero = [d != 0 for d in differences]
    share = float(np.mean([z.mean() for z in nonzero]))
    if share == 0.0:
        return list(differences)
    shift = (float(mean_difference) - float(np.mean(means))) / share
    return [d + shift * z for d, z in zip(differences, nonzero, strict=True)]


def drawn_configurations(
    differences: list[np.ndarray],
    configurations: int,
    seeds: int,
    resamples: int,
    rng: np.random.Generator,
) -> np.ndarray:
    """``resamples`` draws of ``configurations`` of the run's configurations with replacement,
    then ``seeds`` of each drawn configuration's ``differences`` (float64 (n_c,) each,
    n_c >= 1) with replacement: float64 (resamples, configurations, seeds)."""
    sizes = np.array([d.size for d in differences], np.int64)
    padded = np.zeros((len(differences), int(sizes.max())), np.float64)
    for row, d in zip(padded, differences, strict=True):
        row[: d.size] = d
    which = rng.integers(0, len(differences), size=(resamples, configurations))
    picks = rng.integers(0, sizes[which][..., None], size=(resamples, configurations, seeds))
    return padded[which[..., None], picks]


def resampled_p_values(
    differences: list[np.ndarray],
    seeds: int,
    resamples: int,
    rng: np.random.Generator,
    configurations: int | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Wilcoxon p-values of ``resamples`` draws of ``seeds`` seeds per configuration, with
    replacement from each configuration's ``differences`` (float64 (n_c,) each, n_c >= 1);
    with ``configurations``, of that many configurations drawn first
    (:func:`drawn_configurations`).

    Returns:
      (configuration-mean p, trial-pair p): float64 (resamples,) each; NaN where every
      difference of a draw is 0.
    """
    if configurations is None:
        draws = np.stack(
            [d[rng.integers(0, d.size, size=(resamples, seeds))] for d in differences], axis=1
        )  # (resamples, configurations, seeds)
    else:
        draws = drawn_configurations(differences, configurations, seeds, resamples, rng)
    p_means = np.array([wilcoxon_signed_rank(x.mean(axis=1))["p"] for x in draws], np.float64)
    p_trials = np.array([wilcoxon_signed_rank(x.ravel())["p"] for x in draws], np.float64)
    return p_means, p_trials


def median_p(p_values: np.ndarray) -> float:
    """The median of the defined p-values, NaN when none is (every draw all zeros)."""
    p = np.asarray(p_values, np.float64)
    p = p[~np.isnan(p)]
    return float(np.median(p)) if p.size else float("nan")


def rejection_rate(p_values: np.ndarray, alpha: float) -> float:
    """Fraction of ``p_values`` below ``alpha``; a NaN p (no nonzero difference) counts as
    not below."""
    p = np.asarray(p_values, np.float64)
    return float(np.mean(np.nan_to_num(p, nan=1.0) < alpha))


def pair_power(
    rows_a: list[dict],
    rows_b: list[dict],
    seed_counts: list[int],
    resamples: int,
    alpha: float,
    rng: np.random.Generator,
    mean_differences: Sequence[float] | None = None,
    configuration_counts: Sequence[int] | None = None,
) -> dict:
    """One pair's ``configurations``, ``seeds_now`` ([fewest, most] seeds a configuration
    has), ``p_now`` (the run's own Wilcoxon p on configuration means and on trial pairs),
    ``mean_difference_now`` (the run's configuration means averaged, A − B in actions) and,
    per S of ``seed_counts``, the power and median p of each test (JSON-ready). With
    ``mean_differences``, one such entry per value D and S (D first), the differences shifted
    to average D (:func:`shifted_to`); without, the run's own differences (D null). With
    ``configuration_counts``, one entry per D, C and S (in that order), C configurations
    drawn in each draw (:func:`drawn_configurations`); without, the run's own (C null)."""
    differences, means = configuration_differences(rows_a, rows_b)
    if not differences:
        return {
            "configurations": 0,
            "seeds_now": None,
            "p_now": None,
            "mean_difference_now": None,
            "by_seeds": [],
        }
    counts = [d.size for d in differences]
    out = {
        "configurations": len(differences),
        "seeds_now": [min(counts), max(counts)],
        "p_now": {
            "configuration_means": wilcoxon_signed_rank(means)["p"],
            "trials": wilcoxon_signed_rank(np.concatenate(differences))["p"],
        },
        "mean_difference_now": float(np.mean(means)),
        "by_seeds": [],
    }
    targets = [None] if mean_differences is None else list(mean_differences)
    grids = [None] if configuration_counts is None else list(configuration_counts)
    for target in targets:
        drawn_from = differences if target is None else shifted_to(differences, means, target)
        for grid, seeds in ((g, s) for g in grids for s in seed_counts):
            p_means, p_trials = resampled_p_values(drawn_from, seeds, resamples, rng, grid)
            out["by_seeds"].append(
                {
                    "mean_difference": target,
                    "configurations_drawn": grid,
                    "seeds": seeds,
                    "power_configuration_means": rejection_rate(p_means, alpha),
                    "power_trials": rejection_rate(p_trials, alpha),
                    "median_p_configuration_means": median_p(p_means),
                    "median_p_trials": median_p(p_trials),
                }
            )
    return out


def check_resamplable(run: Run, methods: list[str]) -> None:
    """Raises ReportError unless every configuration of every pair of ``methods`` has
    :data:`MIN_SEEDS` seeds that both methods ran."""
    targets = scopes_of(run.config)[0][1]
    for a, b in method_pairs(methods):
        differences, _ = configuration_differences(
            method_rows(run, a, targets), method_rows(run, b, targets)
        )
        few = sum(d.size < MIN_SEEDS for d in differences)
        if few or not differences:
            raise ReportError(
                f"{run.path}: {a} and {b} have fewer than {MIN_SEEDS} common seeds in {few} of "
                f"{len(differences)} configurations; resampling seeds needs at least "
                f"{MIN_SEEDS} in each"
            )


def default_seed_counts(run: Run) -> list[int]:
    """The run's most seeds in a configuration, twice and four times that."""
    per_configuration: dict[tuple, set] = {}
    for r in run.rows:
        per_configuration.setdefault(tuple(r[k] for k in CONFIGURATION_KEY), set()).add(r["seed"])
    most = max((len(s) for s in per_configuration.values()), default=1)
    return [most, 2 * most, 4 * most]


def build_power(
    run: Run,
    methods: list[str],
    seed_counts: list[int],
    resamples: int = 1000,
    alpha: float = 0.05,
    seed: int = 0,
    mean_differences: Sequence[float] | None = None,
    configuration_counts: Sequence[int] | None = None,
) -> dict:
    """Every pair of ``methods`` (:func:`~avs_jax.compare.method_pairs`) in every scope (all
    targets, then each target), JSON-ready; each pair's draws are seeded by ``seed``, the
    scope and the pair (:func:`~avs_jax.statistics.rng_for`); ``mean_differences`` and
    ``configuration_counts`` as in :func:`pair_power`."""
    scopes = []
    for scope, targets in scopes_of(run.config):
        pairs = []
        for a, b in method_pairs(methods):
            rng = rng_for(seed, "power", scope, a, b)
            result = pair_power(
                method_rows(run, a, targets),
                method_rows(run, b, targets),
                seed_counts,
                resamples,
                alpha,
                rng,
                mean_differences,
                configuration_counts,
            )
            pairs.append({"method": a, "against": b, **result})
        scopes.append({"scope": scope, "targets": targets, "pairs": pairs})
    return {
        "run": str(run.path),
        "methods": methods,
        "seeds_per_configuration": seed_counts,
        "resamples": resamples,
        "alpha": alpha,
        "seed": seed,
        "mean_differences": None if mean_differences is None else list(mean_differences),
        "configurations_drawn": (
            None if configuration_counts is None else list(configuration_counts)
        ),
        "scopes": scopes,
    }


def to_markdown(power: dict) -> str:
    """One table per scope: per pair the run's own p and, per S, the power of each test; with
    ``mean_differences``, a row per pair and D, beside the run's own mean A − B; with
    ``configurations_drawn``, a row per pair (and D) and C."""
    counts = power["seeds_per_configuration"]
    targets = power.get("mean_differences")
    grids = power.get("configurations_drawn")
    if targets is None:
        drawn_from = (
            "This resamples the run's own differences: it says how often the tests would reach "
            "the level if new seeds behaved like these, not the power against a true lead of "
            "given size."
        )
    else:
        drawn_from = (
            "Each pair's nonzero differences are first shifted by one constant so that its "
            "configuration means average the row's drawn mean A − B (tied pairs stay tied): "
            "the power against that mean lead if the run's spread over configurations and "
            "seeds stayed as it is (at 0, how often a test rejects although the mean lead is "
            "nil)."
        )
    if grids is not None:
        drawn_from += (
            " With configurations drawn, each draw first takes that many of the run's "
            "configurations with replacement: a grid of that size spread as the run's is."
        )
    lines = [
        f"# Seed-resampling power: {power['run']}",
        "",
        f"Each row pairs method A with method B. For S seeds per configuration, "
        f"{power['resamples']} times (seed {power['seed']}): S seeds drawn with replacement "
        "from each configuration's seeds that both ran (the same draw for A and B), then the "
        "Wilcoxon signed-rank test of A − B in actions on the configuration means and on the "
        f"trial pairs. Power = fraction of draws with p < {power['alpha']:g}, given as "
        f"configuration means \\ trial pairs. {drawn_from}",
    ]
    for heading, scope in titled_scopes(power["scopes"]):
        header = ["A", "B", "configurations", "seeds now", "p now"]
        if targets is not None:
            header += ["mean A − B now", "drawn mean A − B"]
        if grids is not None:
            header += ["configurations drawn"]
        header += [f"power, {s} seeds" for s in counts]
        lines += ["", f"## {heading}", "", "| " + " | ".join(header) + " |"]
        lines.append("| " + " | ".join("---" for _ in header) + " |")
        for pair in scope["pairs"]:
            for cells in _pair_rows(pair, counts, targets, grids):
                lines.append("| " + " | ".join([pair["method"], pair["against"], *cells]) + " |")
    return "\n".join(lines) + "\n"


def _pair_rows(
    pair: dict, counts: list[int], targets: list[float] | None, grids: list[int] | None
) -> list[list[str]]:
    """The cells after A and B of one pair's rows: one row, or one per drawn mean D and per
    number of configurations drawn C (D-major, as :func:`pair_power` orders its entries)."""
    blocks = [
        (target, grid)
        for target in ([None] if targets is None else targets)
        for grid in ([None] if grids is None else grids)
    ]
    extra = ([] if targets is None else ["-", "-"]) + ([] if grids is None else ["-"])
    if pair["configurations"] == 0:
        return [["0", "-", "-", *extra, *("-" for _ in counts)] for _ in blocks]
    lo, hi = pair["seeds_now"]
    now = pair["p_now"]
    first = [
        str(pair["configurations"]),
        str(lo) if lo == hi else f"{lo} to {hi}",
        f"{fmt_p(now['configuration_means'])} \\ {fmt_p(now['trials'])}",
    ]
    rows = []
    for k, (target, grid) in enumerate(blocks):
        entries = pair["by_seeds"][k * len(counts) : (k + 1) * len(counts)]
        cells = list(first)
        if target is not None:
            cells += [f"{pair['mean_difference_now']:.2f}", f"{target:g}"]
        if grid is not None:
            cells += [str(grid)]
        cells += [
            f"{b['power_configuration_means']:.2f} \\ {b['power_trials']:.2f}" for b in entries
        ]
        rows.append(cells)
    return rows


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="avs-jax power", description=DESCRIPTION)
    add_run_and_methods(p)
    p.add_argument(
        "--seeds-per-configuration",
        nargs="+",
        type=int,
        default=None,
        metavar="S",
        help="numbers of seeds to resample (default: the run's, twice and four times that)",
    )
    p.add_argument("--resamples", type=int, default=1000, help="draws per number of seeds")
    p.add_argument("--alpha", type=float, default=0.05, help="the level a p must be below")
    p.add_argument("--seed", type=int, default=0, help="seed of the draws")
    p.add_argument(
        "--mean-difference",
        nargs="+",
        type=float,
        default=None,
        metavar="D",
        help="shift each pair's nonzero differences so that its configuration means average D "
        "actions (A − B) before drawing: the power against that mean lead with the run's spread "
        "(default: the run's own differences)",
    )
    p.add_argument(
        "--configurations",
        nargs="+",
        type=int,
        default=None,
        metavar="C",
        help="in each draw, first draw C of the run's configurations with replacement: the "
        "power of a grid of C configurations spread as the run's are (default: the run's own)",
    )
    p.add_argument("--json", action="store_true", help="print JSON instead of markdown")
    return p


def check_options(args: argparse.Namespace) -> None:
    """Raises ReportError for a value out of range, naming the option and what is allowed."""
    if args.resamples < 1:
        raise ReportError(f"--resamples = {args.resamples}: must be >= 1")
    if not 0.0 < args.alpha < 1.0:
        raise ReportError(f"--alpha = {args.alpha:g}: must be between 0 and 1 (exclusive)")
    counts = args.seeds_per_configuration or []
    bad = [s for s in counts if s < 1]
    if bad:
        raise ReportError(f"--seeds-per-configuration: {bad[0]} is not a count; each must be >= 1")
    odd = [d for d in args.mean_difference or [] if not math.isfinite(d)]
    if odd:
        raise ReportError(f"--mean-difference: {odd[0]:g} is not a finite number of actions")
    grids = args.configurations or []
    small = [c for c in grids if c < 2]
    if small:
        raise ReportError(
            f"--configurations {small[0]}: each must be >= 2 (the test on configuration means "
            "needs at least two)"
        )
    most = max(counts, default=0)
    if grids and args.resamples * max(grids) * most > MAX_DRAWN_TRIALS:
        raise ReportError(
            f"--resamples {args.resamples} x --configurations {max(grids)} x "
            f"--seeds-per-configuration {most} = {args.resamples * max(grids) * most:,} drawn "
            f"trials; allowed: at most {MAX_DRAWN_TRIALS:,}"
        )
    if args.resamples * most > MAX_DRAWS:
        raise ReportError(
            f"--resamples {args.resamples} x --seeds-per-configuration {most} = "
            f"{args.resamples * most:,} draws per configuration; allowed: at most {MAX_DRAWS:,}"
        )


def main(argv: list[str]) -> int:
    """``avs-jax power DIR [--methods M ...] [--seeds-per-configuration S ...]
    [--resamples N] [--alpha A] [--seed S] [--mean-difference D ...] [--configurations C ...]
    [--json]``; returns 0,
    or 2 with one ``avs-jax power: error: ...`` line on stderr."""
    args = _parser().parse_args(argv)
    render = to_json if args.json else to_markdown
    return print_result("power", lambda: _power(args), render)


def _power(args: argparse.Namespace) -> dict:
    """The power study :func:`main`'s parsed ``args`` ask for (:func:`build_power`)."""
    check_options(args)
    run = load_run(args.run_dir)
    methods = chosen_methods(run, args.methods, command="power")
    check_resamplable(run, methods)
    counts = args.seeds_per_configuration or default_seed_counts(run)
    return build_power(
        run,
        methods,
        counts,
        args.resamples,
        args.alpha,
        args.seed,
        args.mean_difference,
        args.configurations,
    )


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
