"""``avs-jax contrast A B C D``: whether a switch changes a method as much in one setting as
in another.

``avs-jax compare A --against B`` measures a switch (A with it, B without) in one setting;
run again as ``C --against D`` in another setting (another camera, planner, card or
budget), the two effects may differ. Both pairs run the same trials, so the difference of
the two effects can be paired trial by trial: for each method that all four runs finished
and each configuration ``(layout, target, start, seed)`` all four ran,

    contrast = (A − B) − (C − D)   in actions,

and this gives, per scope (all targets, then each target):

- the mean effect ``A − B`` and ``C − D`` on those configurations, and the mean contrast,
  each with a percentile bootstrap interval that resamples configurations;
- the Wilcoxon signed-rank and sign-flip permutation p-values of the contrasts against 0;
- how many of those trials each run found (every target), and the mean contrast in finds,
  ``(found A − found B) − (found C − found D)`` with found 1 or 0, with its interval and
  sign-flip p.

The four runs must be the same trials: A and B, C and D, and A and C must agree in every
``scene`` value and in :data:`~avs_jax.compare.CONFIGURATION_VALUES`; every other config value
in which they differ is listed (the switch, the setting and any other). ``--seed-means``
averages each run's trials over the seeds of a configuration first, over the seeds all four
ran. Printed as markdown or as JSON with ``--json``; nothing is written.

``--cd-methods`` takes C's and D's method of each row from another list, one for each of
``--methods``: with C = A and D = B, ``avs-jax contrast A B A B --methods BU --cd-methods
TD`` gives ``(A − B) of BU − (A − B) of TD``, whether the switch changes BU more than TD,
which is the change the switch makes in the gap between the two methods (``BU − TD``).
"""

from __future__ import annotations

import argparse
import math
import sys

import numpy as np

from avs_jax.command_errors import print_result
from avs_jax.compare import (
    add_pairing_options,
    asked_methods,
    config_changes,
    finished_methods,
    listed_changes,
    method_rows,
    only_seeds,
    pairing_seeds,
    seed_means,
    seeds_clause,
)
from avs_jax.report import (
    ReportError,
    Run,
    fmt_ci,
    fmt_num,
    fmt_p,
    load_run,
    pair_key,
    scopes_of,
    titled_scopes,
    to_json,
)
from avs_jax.statistics import (
    bootstrap_indices,
    percentile_interval,
    rng_for,
    sign_flip_p,
    wilcoxon_signed_rank,
)

DESCRIPTION = (
    "The difference of two paired effects, (A - B) - (C - D), trial by trial on the "
    "configurations all four runs ran: whether a switch (A with it, B without) changes a "
    "method as much as in another setting (C with it, D without), with 95 % bootstrap "
    "intervals and the paired Wilcoxon and sign-flip tests (printed; nothing is written)."
)
"""The ``--help`` text."""

SIDES = ("A", "B", "C", "D")
"""The four runs' names, in the order of the command line."""


def common_keys(row_sets: list[list[dict]]) -> list[tuple]:
    """The sorted (layout, target, start, seed) keys that every one of ``row_sets`` holds."""
    keys = set.intersection(*({pair_key(r) for r in rows} for rows in row_sets))
    return sorted(keys)


def values_on(rows: list[dict], keys: list[tuple], column: str) -> np.ndarray:
    """``column`` of ``rows`` on ``keys`` (each held once): float64, shape (len(keys),)."""
    by_key = {pair_key(r): r for r in rows}
    return np.array([float(by_key[k][column]) for k in keys], np.float64)


def resampled_means(columns: np.ndarray, rng: np.random.Generator, n_boot: int) -> list[dict]:
    """Means of each column of ``columns`` (float64, shape (pairs, q)) with percentile
    bootstrap intervals, every column resampled with the same configurations (rows):
    ``[{"mean", "ci"}] * q``."""
    pairs, q = columns.shape
    if pairs == 0:
        return [{"mean": math.nan, "ci": [math.nan, math.nan]} for _ in range(q)]
    boot = columns[bootstrap_indices(pairs, rng, n_boot)].mean(axis=1)
    return [
        {"mean": float(columns[:, j].mean()), "ci": list(percentile_interval(boot[:, j]))}
        for j in range(q)
    ]


def contrast_block(
    row_sets: list[list[dict]],
    labels: tuple[str, ...],
    n_boot: int,
    seed: int,
    n_perm: int,
    by_seed_means: bool = False,
) -> dict:
    """The contrast of one method in one scope. ``row_sets``: the method's rows of A, B, C
    and D; ``labels`` seed the bootstrap and sign flips (:func:`~avs_jax.statistics.rng_for`).
    With ``by_seed_means`` each set is first cut to the trials all four ran and averaged over
    the seeds of each configuration (:func:`~avs_jax.compare.seed_means`)."""
    keys = common_keys(row_sets)
    found = [values_on(rows, keys, "found") > 0 for rows in row_sets]
    if by_seed_means:
        kept = set(keys)
        row_sets = [seed_means([r for r in rows if pair_key(r) in kept]) for rows in row_sets]
        keys = common_keys(row_sets)
    a, b, c, d = (values_on(rows, keys, "actions") for rows in row_sets)
    contrast = (a - b) - (c - d)
    columns = np.stack([a - b, c - d, contrast], axis=1)
    effect_ab, effect_cd, mean_contrast = resampled_means(
        columns, rng_for(seed, "contrast", *labels), n_boot
    )
    out: dict = {"pairs": len(keys), "effect_ab": effect_ab, "effect_cd": effect_cd}
    out["contrast"] = mean_contrast
    p_flip, exact = sign_flip_p(contrast, rng_for(seed, "contrast sign-flip", *labels), n_perm)
    out["contrast"].update(
        wilcoxon=wilcoxon_signed_rank(contrast), sign_flip_p=p_flip, sign_flip_exact=exact
    )
    fa, fb, fc, fd = (f.astype(np.float64) for f in found)
    finds = (fa - fb) - (fc - fd)
    p_found, exact_found = sign_flip_p(finds, rng_for(seed, "finds sign-flip", *labels), n_perm)
    out["found"] = {
        "trials": int(fa.size),
        **{side: int(f.sum()) for side, f in zip(SIDES, found)},
        "contrast": resampled_means(finds[:, None], rng_for(seed, "finds", *labels), n_boot)[0],
        "sign_flip_p": p_found,
        "sign_flip_exact": exact_found,
    }
    return out


def shared_methods(runs: list[Run], asked: list[str] | None) -> list[str]:
    """The methods with finished trials in all of ``runs`` (A, B, C and D, or A and B), in
    the first run's order, or ``asked`` (each checked to be one of those, named once).
    Raises ReportError."""
    held = [set(finished_methods(r)) for r in runs]
    common = [m for m in finished_methods(runs[0]) if all(m in h for h in held)]
    if asked is not None:
        which, hold = ("A and B", "both") if len(runs) == 2 else ("all four runs", "all four")
        where = f"not finished in {which}; {hold} hold {', '.join(common) or 'no method'}"
        return asked_methods(asked, common, where)
    if not common:
        each = "; ".join(f"{r.path}: {', '.join(sorted(h)) or 'none'}" for r, h in zip(runs, held))
        raise ReportError(
            f"the four runs have no method with finished trials in all of them ({each})"
        )
    return common


def cd_methods_of(runs: list[Run], methods: list[str], asked: list[str]) -> list[str]:
    """``asked``, C's and D's method for each of ``methods`` (A's and B's), each checked to
    have finished trials in C and D. Raises ReportError."""
    if len(asked) != len(methods):
        raise ReportError(
            f"--cd-methods: {' '.join(asked)} names {len(asked)} method(s) for the "
            f"{len(methods)} of --methods ({' '.join(methods)}); give one for each"
        )
    held = [m for m in finished_methods(runs[2]) if m in set(finished_methods(runs[3]))]
    unknown = sorted({m for m in asked if m not in held})
    if unknown:
        raise ReportError(
            f"--cd-methods: {', '.join(unknown)} not finished in both C and D; both hold "
            f"{', '.join(held) or 'no method'}"
        )
    return list(asked)


def build_contrast(
    runs: list[Run],
    methods: list[str],
    n_boot: int = 2000,
    seed: int = 0,
    n_perm: int = 10_000,
    by_seed_means: bool = False,
    seeds: range | None = None,
    cd_methods: list[str] | None = None,
) -> dict:
    """The contrast of every one of ``methods`` in every scope, JSON-ready, for ``runs`` =
    [A, B, C, D], with the config values in which A and B, C and D, and A and C differ
    (:func:`~avs_jax.compare.config_changes`, which raises first for runs whose trials are
    not the same). ``seeds`` keeps only those seeds' trials
    (:func:`~avs_jax.compare.only_seeds`). ``cd_methods`` (one for each of ``methods``)
    takes C's and D's rows of each block from that method instead; each block then names it
    as ``cd_method``."""
    a, b, c, d = runs
    differences = {
        "A against B": config_changes(a, b, f"B = {b.path}"),
        "C against D": config_changes(c, d, f"D = {d.path}"),
        "A against C": config_changes(a, c, f"C = {c.path}"),
    }
    if seeds is not None:
        runs = [only_seeds(r, seeds) for r in runs]
    scopes = []
    for scope, targets in scopes_of(runs[0].config):
        blocks = []
        for m, m_cd in zip(methods, cd_methods or methods):
            row_sets = [method_rows(r, m, targets) for r in runs[:2]]
            row_sets += [method_rows(r, m_cd, targets) for r in runs[2:]]
            labels = (scope, m) if cd_methods is None else (scope, m, m_cd)
            block = contrast_block(row_sets, labels, n_boot, seed, n_perm, by_seed_means)
            named = {"method": m} if cd_methods is None else {"method": m, "cd_method": m_cd}
            blocks.append({**named, **block})
        scopes.append({"scope": scope, "targets": targets, "methods": blocks})
    out: dict = {"runs": {side: str(r.path) for side, r in zip(SIDES, runs)}}
    if seeds is not None:
        out["seeds"] = [seeds[0], seeds[-1]]
    if cd_methods is not None:
        out["cd_methods"] = cd_methods
    return {
        **out,
        "differences": differences,
        "methods": methods,
        "bootstrap": {"resamples": n_boot, "seed": seed},
        "sign_flip_permutations": n_perm,
        "paired_on": "seed means of configurations" if by_seed_means else "trials",
        "scopes": scopes,
    }


def _changes_line(pair: str, changes: list[dict]) -> str:
    if not changes:
        return f"- {pair}: no value but the trials' ranges and batching."
    return f"- {pair}: {listed_changes(changes, *pair.split(' against '))}."


def _mean_cell(block: dict, digits: int = 2) -> str:
    return f"{fmt_num(block['mean'], digits)} {fmt_ci(block['ci'], digits)}"


def _flip(p: float | None, exact: bool) -> str:
    if p is None or not math.isfinite(p):
        return "-"
    return fmt_p(p) + (" (exact)" if exact else "")


def to_markdown(contrast: dict) -> str:
    """The contrast as markdown: the four runs, their config differences, one table per
    scope (headed as the report's, :func:`~avs_jax.report.titled_scopes`)."""
    boot = contrast["bootstrap"]
    if contrast["paired_on"] == "seed means of configurations":
        paired = (
            "the configurations (layout, target, start) all four ran, each run's trials "
            "averaged over the seeds of a configuration first"
        )
    else:
        paired = "the configurations (layout, target, start, seed) all four ran"
    if "seeds" in contrast:
        paired += seeds_clause(contrast["seeds"])
    runs = contrast["runs"]
    rows_of, below = "one method", "in the first setting"
    if "cd_methods" in contrast:
        rows_of = "a method of A and B (the first named) with one of C and D (the second)"
        below = "for the first-named method"
    lines = [
        "# Contrast of two effects: (A − B) − (C − D)",
        "",
        *[f"- {side}: {runs[side]}" for side in SIDES],
        "",
        f"Each row pairs the four runs of {rows_of} on {paired}. Effects are differences in "
        "actions; the contrast is their difference, configuration by configuration (below 0: "
        f"the switch lowers the actions more {below}). Finds: trials whose every "
        "target was found. Intervals: 95 % percentile bootstrap, "
        f"{boot['resamples']} resamples, seed {boot['seed']}, configurations resampled.",
        "",
        "The configs differ in:",
        "",
        *[_changes_line(pair, changes) for pair, changes in contrast["differences"].items()],
    ]
    for title, scope in titled_scopes(contrast["scopes"]):
        lines += [
            "",
            f"## {title}",
            "",
            "| method | pairs | A − B: mean [95 % CI] | C − D: mean [95 % CI] "
            "| (A − B) − (C − D): mean [95 % CI] | Wilcoxon p | sign-flip p "
            "| found A \\ B \\ C \\ D | finds (A − B) − (C − D): mean [95 % CI], sign-flip p |",
            "| --- | --- | --- | --- | --- | --- | --- | --- | --- |",
        ]
        for m in scope["methods"]:
            c, f = m["contrast"], m["found"]
            wilcoxon = fmt_p(c["wilcoxon"]["p"]) if c["wilcoxon"]["n"] else "-"
            if m["pairs"] and not c["wilcoxon"]["n"]:
                wilcoxon = "- (all 0)"
            counts = " \\ ".join(str(f[side]) for side in SIDES)
            name = m["method"] + (f" \\ {m['cd_method']}" if "cd_method" in m else "")
            lines.append(
                f"| {name} | {m['pairs']} | {_mean_cell(m['effect_ab'])} "
                f"| {_mean_cell(m['effect_cd'])} | {_mean_cell(c)} | {wilcoxon} "
                f"| {_flip(c['sign_flip_p'], c['sign_flip_exact'])} | {counts} "
                f"| {_mean_cell(f['contrast'], 3)}, "
                f"p = {_flip(f['sign_flip_p'], f['sign_flip_exact'])} |"
            )
    return "\n".join(lines) + "\n"


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="avs-jax contrast", description=DESCRIPTION)
    for side, role in zip(
        SIDES,
        (
            "the first setting with the switch",
            "the first setting without it",
            "the second setting with the switch",
            "the second setting without it",
        ),
    ):
        p.add_argument(f"run_{side.lower()}", metavar=side, help=f"run folder: {role}")
    p.add_argument(
        "--methods",
        nargs="+",
        default=None,
        metavar="METHOD",
        help="the methods to contrast (default: those all four runs finished)",
    )
    p.add_argument(
        "--cd-methods",
        nargs="+",
        default=None,
        metavar="METHOD",
        help="C's and D's method for each of --methods, in order (default: the same): with "
        "C = A and D = B, whether the switch changes one method more than another",
    )
    add_pairing_options(p, "each run's", "in all four runs")
    return p


def main(argv: list[str]) -> int:
    """``avs-jax contrast A B C D [--methods M ...] [--cd-methods M ...] [--seeds F-L]
    [--seed-means] [--bootstrap N] [--permutations N] [--seed S] [--json]``; returns 0, or 2
    with one ``avs-jax contrast: error: ...`` line on stderr."""
    args = _parser().parse_args(argv)
    render = to_json if args.json else to_markdown
    return print_result("contrast", lambda: _contrast(args), render)


def _contrast(args: argparse.Namespace) -> dict:
    """The contrast :func:`main`'s parsed ``args`` ask for (:func:`build_contrast`)."""
    seeds = pairing_seeds(args)
    runs = [load_run(getattr(args, f"run_{side.lower()}")) for side in SIDES]
    cut = runs if seeds is None else [only_seeds(r, seeds) for r in runs]
    if args.cd_methods is None:
        methods, cd_methods = shared_methods(cut, args.methods), None
    elif args.methods is None:
        raise ReportError("--cd-methods needs --methods: one method of C and D for each")
    else:
        methods = shared_methods(cut[:2], args.methods)
        cd_methods = cd_methods_of(cut, methods, args.cd_methods)
    stats = (args.bootstrap, args.seed, args.permutations, args.seed_means)
    return build_contrast(runs, methods, *stats, seeds=seeds, cd_methods=cd_methods)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
