"""``avs-jax report DIR``: the paper's results tables, statistics and figures of a run.

For a finished (or partly finished) run folder this computes, in float64:

- per method, the paper's table: actions and search time (``sim_time_s``) as
  mean ± std \\ median, and the improvement over NOSAL, ``100 (1 - mean(method) / mean(NOSAL))``,
  in actions and in time;
- the same per target;
- percentile bootstrap intervals (seeded) of every mean and every improvement; improvements
  resample *configurations* ``(layout, target, start, seed)``, so that a method and NOSAL
  share each resample;
- a paired test of each method against NOSAL on the configurations both ran: the mean
  paired difference in actions, the Wilcoxon signed-rank p-value (normal approximation with
  the tie correction, zero differences dropped) and a sign-flip permutation p-value (exact
  for few pairs, seeded Monte Carlo otherwise);
- found % (every target found), mean targets found, truncated and error counts.

It writes ``DIR/report.md`` (also printed), ``DIR/report.csv``, ``DIR/report.json`` and,
unless ``--no-figures``, ``DIR/figures/*.png`` (:mod:`avs_jax.figures`). The figures need
matplotlib, the ``plots`` extra; without it the tables are written all the same and the
figures are skipped with a note on stderr.

Every row of trials.csv must be a trial of the run's config, each at most once: a row that
is not (a duplicate, an id outside the grid, identity columns that differ from the grid's,
too few or too many values, a value that does not parse) is refused, naming its line.

Standard deviations are population ones (``ddof = 0``), as in ``avs-jax run``'s summary.
"""

from __future__ import annotations

import argparse
import collections
import csv
import functools
import io
import json
import math
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from avs_jax import provenance
from avs_jax.command_errors import USER_ERRORS, failed
from avs_jax.config import Config, ConfigError, load_config
from avs_jax.experiments import ID_FIELDS, expected_trials, read_rows, trial_grid
from avs_jax.figures import MatplotlibMissingError, require_matplotlib, write_figures
from avs_jax.sharding import shard_dirs
from avs_jax.statistics import (
    LEVEL,
    bootstrap_means,
    describe,
    improvement,
    paired_bootstrap,
    percentile_interval,
    rng_for,
    sign_flip_p,
    wilcoxon_signed_rank,
)
from avs_jax.trace import (
    NEAR_EMPTY,
    STOOD_M,
    decision_summary,
    reach_curves,
    read_trace,
    trace_files,
)
from avs_jax.world.families import target_names

BASELINE = "NOSAL"
"""The method every improvement and paired test is measured against."""

CONFIGURATION_KEY = ("layout", "target", "start")
"""What a trial's seed repeats: the fields of a trial row that its seeds share."""

PAIR_KEY = (*CONFIGURATION_KEY, "seed")
"""A trial's configuration: trials of two methods with equal keys are a pair."""


def pair_key(row: dict) -> tuple:
    """A trial row's :data:`PAIR_KEY` values."""
    return tuple(row[k] for k in PAIR_KEY)


QUANTITIES = (("actions", "actions"), ("time", "sim_time_s"))
"""(name in the report, column of trials.csv) of the two measures of search cost."""

NEEDED_COLUMNS = (
    *ID_FIELDS,
    "actions",
    "sim_time_s",
    "found",
    "targets_found",
    "truncated",
    "error",
)
"""The columns of trials.csv the report reads."""

NAVIGATION_COLUMNS = ("path_length_m", "stalls", "unreachable", "rooms_entered")
"""The columns of trials.csv the navigation table reads; runs recorded before a column existed
get no navigation table."""

DESCRIPTION = (
    "The paper's results tables, bootstrap intervals, paired tests and figures of a run "
    "folder: DIR/report.md (also printed), report.csv, report.json and figures/*.png "
    "(figures need matplotlib: pip install 'avs-jax[plots]')."
)
"""The ``--help`` text (plain: argparse prints it as it is)."""


class ReportError(ConfigError):
    """A run folder that cannot be reported on (the message names the folder)."""


# ----------------------------------------------------------------------------- loading


@dataclass(frozen=True)
class Run:
    """A run folder's resolved config and its finished trial rows (``read_csv`` dicts), and
    for a traced run (``trials.trace``) its trace rows (:func:`avs_jax.trace.read_trace`)."""

    path: Path
    config: Config
    config_text: str
    rows: list[dict]
    sources: tuple[Path, ...]

    @functools.cached_property
    def trace(self) -> list[dict] | None:
        """The trace rows, read once on first use; None for an untraced run."""
        return read_trace(self.path) if trace_files(self.path) else None

    @functools.cached_property
    def provenance(self) -> list[dict[str, str]]:
        """The ``provenance.csv`` rows of the folders that hold the run's trials (one per
        finished chunk, :mod:`avs_jax.provenance`), each with the ``run`` folder it belongs
        to (a merged run's rows keep theirs); none for a run made before the file."""
        return [
            {"run": str(f.parent), **row} for f in self.sources for row in provenance.read(f.parent)
        ]

    @property
    def methods(self) -> list[str]:
        """The config's methods in config order, then any other method the rows hold, sorted."""
        listed = list(self.config.trials.methods)
        return listed + sorted({r["method"] for r in self.rows} - set(listed))

    @property
    def methods_by_trial(self) -> dict[int, str]:
        """trial id -> method of every finished trial."""
        return {r["trial_id"]: r["method"] for r in self.rows}


Entry = tuple[Path, int, dict]
"""A row of trials.csv with where it is: (file, line number, row as ``read_csv`` gives it)."""


def read_entries(path: Path) -> list[Entry]:
    """The rows of one trials.csv with their file and line; ConfigError naming the line of a
    row that does not parse, or the columns the report needs that the header lacks."""
    entries = [(path, line, row) for line, row in read_rows(path)]
    with open(path, newline="") as f:
        header = next(csv.reader(f), [])
    missing = [c for c in NEEDED_COLUMNS if c not in header]
    if missing:
        raise ReportError(f"{path}: the header lacks the column(s) {', '.join(missing)}")
    return entries


def check_rows(entries: list[Entry], config: Config) -> None:
    """Refuse any row that is not a trial of the config's grid, or a trial twice.

    Raises:
      ReportError naming the file and line: a trial_id outside the grid, identity columns
      (:data:`~avs_jax.experiments.ID_FIELDS`) that differ from the grid's trial of that id,
      or a trial_id seen before (both lines named).
    """
    grid = trial_grid(config)
    seen: dict[int, Entry] = {}
    for path, line, row in entries:
        i = row["trial_id"]
        where = f"{path}, line {line}"
        if not 0 <= i < len(grid):
            raise ReportError(
                f"{where}: trial_id {i} is not in the config's grid (trial ids 0 to "
                f"{len(grid) - 1})"
            )
        wrong = [k for k in ID_FIELDS if row[k] != getattr(grid[i], k)]
        if wrong:
            got = ", ".join(f"{k} {row[k]!r}" for k in wrong)
            want = ", ".join(f"{k} {getattr(grid[i], k)!r}" for k in wrong)
            raise ReportError(
                f"{where}: trial {i} is not the config's trial {i} (it has {got}; the "
                f"config's has {want})"
            )
        if i in seen:
            first = seen[i]
            at = f"line {first[1]}" if first[0] == path else f"{first[0]}, line {first[1]}"
            raise ReportError(
                f"{where}: trial {i} again (first at {at}); each trial may appear once"
            )
        seen[i] = (path, line, row)


def load_run(run_dir: str | Path) -> Run:
    """Read ``DIR/config.toml`` and ``DIR/trials.csv``; without a trials.csv, merge the
    shard folders ``DIR/shard-K-of-N/`` of a multi-process run with
    :func:`avs_jax.experiments.merge_shards`.

    Raises:
      ConfigError: no folder, no config.toml, no finished trials, a row of trials.csv that
        is not one of the config's trials or is one twice (:func:`check_rows`) or does not
        parse, or (from ``merge_shards``) shards that are missing or made with different
        configs.
    """
    run_dir = Path(run_dir)
    if not run_dir.exists():
        raise ReportError(f"{run_dir} does not exist")
    if not run_dir.is_dir():
        raise ReportError(f"{run_dir} is not a folder")
    shards = list(shard_dirs(run_dir).values())  # by process index
    if (run_dir / "trials.csv").is_file() or not shards:
        folder, files = run_dir, [run_dir / "trials.csv"]
        if not (folder / "config.toml").is_file():
            raise ReportError(f"{run_dir} holds no run (no config.toml)")
    else:
        from avs_jax.experiments import merge_shards

        merge_shards(run_dir)  # every shard and its config.toml exist, the configs are equal
        folder, files = shards[0], [s / "trials.csv" for s in shards]
    config_text = (folder / "config.toml").read_text()
    config = load_config(folder / "config.toml")
    entries = [e for f in files if f.is_file() for e in read_entries(f)]
    if not entries:
        raise ReportError(f"{run_dir} holds no finished trials")
    check_rows(entries, config)
    rows = sorted((row for _, _, row in entries), key=lambda r: r["trial_id"])
    return Run(run_dir, config, config_text, rows, tuple(files))


# ----------------------------------------------------------------------------- statistics


def pair_up(method_rows: list[dict], base_rows: list[dict], fields: tuple[str, ...]):
    """Values of ``fields`` for the configurations both row sets hold, in key order.

    Returns:
      (method, base): float64 arrays of shape (pairs, len(fields)).
    """
    base = {pair_key(r): r for r in base_rows}
    mine = {pair_key(r): r for r in method_rows}
    keys = sorted(mine.keys() & base.keys())
    m = np.array([[mine[k][f] for f in fields] for k in keys], np.float64).reshape(-1, len(fields))
    b = np.array([[base[k][f] for f in fields] for k in keys], np.float64).reshape(-1, len(fields))
    return m, b


def _mean_block(values: np.ndarray, rng: np.random.Generator, n_boot: int) -> dict:
    out = describe(values)
    lo, hi = percentile_interval(bootstrap_means(values, rng, n_boot))
    out["ci"] = [lo, hi]
    return out


def paired_comparison(
    rows: list[dict],
    base_rows: list[dict],
    labels: tuple[str, ...],
    n_boot: int,
    seed: int,
    n_perm: int,
) -> dict:
    """One method's ``rows`` against another's ``base_rows`` (NOSAL in the report) on the
    configurations both ran: the improvements in actions and time with their intervals, and the
    paired test in actions (mean difference with its interval, Wilcoxon, sign flip). ``labels``
    seed the bootstrap and the sign flips (:func:`avs_jax.statistics.rng_for`)."""
    fields = tuple(col for _, col in QUANTITIES)
    m, b = pair_up(rows, base_rows, fields)
    pairs = m.shape[0]
    out: dict = {"pairs": pairs}
    if pairs == 0:
        out.update({name: None for name, _ in QUANTITIES})
        out["paired_test"] = None
        return out
    boot_impr, boot_diff = paired_bootstrap(m, b, rng_for(seed, "paired", *labels), n_boot)
    impr = improvement(m.mean(axis=0), b.mean(axis=0))
    for q, (name, _) in enumerate(QUANTITIES):
        out[name] = {
            "improvement_pct": float(impr[q]),
            "ci": list(percentile_interval(boot_impr[:, q])),
        }
    d = m[:, 0] - b[:, 0]
    p_flip, exact = sign_flip_p(d, rng_for(seed, "sign-flip", *labels), n_perm)
    out["paired_test"] = {
        "quantity": "actions",
        "mean_difference": float(np.mean(d)),
        "ci": list(percentile_interval(boot_diff[:, 0])),
        "wilcoxon": wilcoxon_signed_rank(d),
        "sign_flip_p": p_flip,
        "sign_flip_exact": exact,
    }
    return out


def method_block(
    rows: list[dict],
    base_rows: list[dict] | None,
    expected: int,
    labels: tuple[str, ...],
    n_boot: int,
    seed: int,
    n_perm: int = 10_000,
) -> dict:
    """Everything the report says about one method in one scope (all targets or one)."""
    out: dict = {
        "trials": len(rows),
        "expected": expected,
        "missing": max(0, expected - len(rows)),
        "found_pct": 100.0 * float(np.mean([r["found"] for r in rows])) if rows else math.nan,
        "targets_found_mean": (
            float(np.mean([int(r["targets_found"]) for r in rows])) if rows else math.nan
        ),
        "truncated": int(sum(bool(r["truncated"]) for r in rows)),
        "errors": int(sum(int(r["error"]) != 0 for r in rows)),
    }
    for name, col in QUANTITIES:
        values = np.array([r[col] for r in rows], np.float64)
        out[name] = _mean_block(values, rng_for(seed, "mean", name, *labels), n_boot)
    out["navigation"] = navigation_block(rows)
    out["vs_baseline"] = (
        None
        if base_rows is None or labels[-1] == BASELINE
        else paired_comparison(rows, base_rows, labels, n_boot, seed, n_perm)
    )
    return out


def navigation_block(rows: list[dict]) -> dict | None:
    """How the trials drove: path per action (m), stalls and unreachable goals per 100
    actions, and rooms entered per trial (mean, and trials per count); None when a column is
    missing or there are no rows."""
    if not rows or any(c not in r for r in rows for c in NAVIGATION_COLUMNS):
        return None
    actions = sum(int(r["actions"]) for r in rows)
    per = 1.0 / actions if actions else math.nan
    rooms = [int(r["rooms_entered"]) for r in rows]
    return {
        "path_per_action_m": sum(float(r["path_length_m"]) for r in rows) * per,
        "stalls_pct": 100.0 * sum(int(r["stalls"]) for r in rows) * per,
        "unreachable_pct": 100.0 * sum(int(r["unreachable"]) for r in rows) * per,
        "rooms_entered_mean": float(np.mean(rooms)),
        "rooms_entered_trials": {str(k): rooms.count(k) for k in sorted(set(rooms))},
    }


def target_labels(config: Config) -> list[str]:
    """One distinct label per target index of the grid: the family's target name, with
    ``(target i)`` added where names repeat, or ``target i`` where the family names none."""
    names = list(target_names(config))[: config.trials.targets]
    names += [f"target {t}" for t in range(len(names), config.trials.targets)]
    return [n if names.count(n) == 1 else f"{n} (target {t})" for t, n in enumerate(names)]


def scopes_of(config: Config) -> list[tuple[str, list[int]]]:
    """(name, target indices) of each part of a report: all targets, then each target."""
    scopes = [("all targets", list(range(config.trials.targets)))]
    return scopes + [(label, [t]) for t, label in enumerate(target_labels(config))]


def titled_scopes(scopes: list[dict]) -> list[tuple[str, dict]]:
    """(heading, scope) of each markdown table, from :func:`scopes_of`'s order: all targets,
    then each target. A run of one target has the first alone, named for the target, since its
    breakdown would repeat it."""
    if len(scopes) == 2:
        return [(f"All targets (one: {scopes[1]['scope']})", scopes[0])]
    return [("All targets" if i == 0 else f"Target: {s['scope']}", s) for i, s in enumerate(scopes)]


def build_report(run: Run, n_boot: int = 2000, seed: int = 0, n_perm: int = 10_000) -> dict:
    """The whole report as a JSON-ready dict (NaN where a number is undefined)."""
    cfg = run.config.trials
    methods = run.methods
    per_target = cfg.layouts * cfg.starts * cfg.seeds
    scopes = scopes_of(run.config)
    has_base = any(r["method"] == BASELINE for r in run.rows)
    report_scopes = []
    for scope, targets in scopes:
        rows = [r for r in run.rows if r["target"] in targets]
        base = [r for r in rows if r["method"] == BASELINE] if has_base else None
        blocks = {}
        for m in methods:
            expected = per_target * len(targets) if m in cfg.methods else 0
            sel = [r for r in rows if r["method"] == m]
            blocks[m] = method_block(sel, base, expected, (scope, m), n_boot, seed, n_perm)
        report_scopes.append({"scope": scope, "targets": targets, "methods": blocks})
    notes = []
    if not has_base:
        notes.append(f"{BASELINE} is not in this run: improvements and paired tests are omitted.")
    report = {
        "run": str(run.path),
        "sources": [str(p) for p in run.sources],
        "trials": len(run.rows),
        "expected_trials": expected_trials(run.config),
        "baseline": BASELINE if has_base else None,
        "bootstrap": {"resamples": n_boot, "seed": seed, "level": LEVEL, "kind": "percentile"},
        "sign_flip_permutations": n_perm,
        "std_ddof": 0,
        "methods": methods,
        "scopes": report_scopes,
        "notes": notes,
    }
    if run.provenance:
        report["provenance"] = provenance_block(run.provenance, run.rows)
    if run.trace is not None:  # a traced run (trials.trace = true)
        summary = decision_summary(run.trace, run.methods_by_trial)
        report["decisions"] = {m: summary[m] for m in methods if m in summary}
    return report


def provenance_block(rows: list[dict[str, str]], trials: list[dict]) -> dict:
    """The distinct environments of a run's provenance rows
    (:func:`avs_jax.provenance.environments`), each with its chunks and trials, and the
    number of the run's finished ``trials`` (trials.csv rows) that no row accounts for, in
    all and per method (methods with none left out)."""
    envs = provenance.environments(rows)
    with_row: collections.Counter[str] = collections.Counter()
    for row in rows:
        with_row[row["method"]] += int(row["trials"])
    finished = collections.Counter(t["method"] for t in trials)
    without = {m: n - with_row[m] for m, n in finished.items() if n > with_row[m]}
    return {
        "environments": [{**env, "chunks": c, "trials": t} for env, c, t in envs],
        "trials_without": sum(without.values()),
        "trials_without_by_method": without,
    }


# ----------------------------------------------------------------------------- writing


def fmt_num(x: float | None, digits: int) -> str:
    return "-" if x is None or not math.isfinite(x) else f"{x:.{digits}f}"


def fmt_p(x: float | None) -> str:
    return "-" if x is None or not math.isfinite(x) else f"{x:.3g}"


def fmt_ci(ci: list[float], digits: int) -> str:
    return f"[{fmt_num(ci[0], digits)}, {fmt_num(ci[1], digits)}]"


def _cost(block: dict, digits: int) -> str:
    if block["n"] == 0:
        return "-"
    return (
        f"{fmt_num(block['mean'], digits)} ± {fmt_num(block['std'], digits)} \\ "
        f"{fmt_num(block['median'], 1)} {fmt_ci(block['ci'], digits)}"
    )


def fmt_improvements(vs: dict | None) -> str:
    if vs is None or vs["actions"] is None:
        return "-"
    a, t = vs["actions"], vs["time"]
    return (
        f"{fmt_num(a['improvement_pct'], 2)} {fmt_ci(a['ci'], 1)} \\ "
        f"{fmt_num(t['improvement_pct'], 2)} {fmt_ci(t['ci'], 1)}"
    )


def _scope_markdown(scope: dict) -> list[str]:
    lines = [
        "| Method | Number of actions | Search time (s) | Improvement (%) |",
        "| --- | --- | --- | --- |",
        "| | mean ± std \\ median [95 % CI of mean] | mean ± std \\ median [95 % CI of mean] "
        "| actions \\ time [95 % CI] |",
    ]
    for m, b in scope["methods"].items():
        lines.append(
            f"| {m} | {_cost(b['actions'], 2)} | {_cost(b['time'], 1)} "
            f"| {fmt_improvements(b['vs_baseline'])} |"
        )
    lines += [
        "",
        "| Method | trials | missing | found % | targets found (mean) | truncated | errors |",
        "| --- | --- | --- | --- | --- | --- | --- |",
    ]
    for m, b in scope["methods"].items():
        lines.append(
            f"| {m} | {b['trials']} | {b['missing']} | {fmt_num(b['found_pct'], 1)} "
            f"| {fmt_num(b['targets_found_mean'], 2)} | {b['truncated']} | {b['errors']} |"
        )
    driven = {m: b["navigation"] for m, b in scope["methods"].items() if b.get("navigation")}
    if driven:
        lines += [
            "",
            "| Method | path per action (m) | stalls (% of actions) "
            "| unreachable goals (% of actions) | rooms entered per trial: mean (trials: count) |",
            "| --- | --- | --- | --- | --- |",
        ]
        for m, nav in driven.items():
            counts = ", ".join(f"{k}: {v}" for k, v in nav["rooms_entered_trials"].items())
            lines.append(
                f"| {m} | {fmt_num(nav['path_per_action_m'], 2)} | {fmt_num(nav['stalls_pct'], 2)} "
                f"| {fmt_num(nav['unreachable_pct'], 2)} | {fmt_num(nav['rooms_entered_mean'], 2)} "
                f"({counts}) |"
            )
    tested = {m: b["vs_baseline"] for m, b in scope["methods"].items() if b["vs_baseline"]}
    if tested:
        lines += [
            "",
            f"Paired against {BASELINE} on the same (layout, target, start, seed), in actions:",
            "",
            f"| Method | pairs | mean difference (method − {BASELINE}) [95 % CI] "
            "| Wilcoxon p | sign-flip p |",
            "| --- | --- | --- | --- | --- |",
        ]
        for m, vs in tested.items():
            lines.append(f"| {m} | {' | '.join(paired_test_cells(vs))} |")
    return lines


def paired_test_cells(vs: dict) -> tuple[str, str, str, str]:
    """The cells pairs, mean difference [CI], Wilcoxon p and sign-flip p of a
    :func:`paired_comparison`."""
    t = vs["paired_test"]
    if t is None:
        return "0", "-", "-", "-"
    flip = fmt_p(t["sign_flip_p"]) + (" (exact)" if t["sign_flip_exact"] else "")
    wilcoxon = fmt_p(t["wilcoxon"]["p"]) if t["wilcoxon"]["n"] else "- (all differences 0)"
    difference = f"{fmt_num(t['mean_difference'], 2)} {fmt_ci(t['ci'], 2)}"
    return str(vs["pairs"]), difference, wilcoxon, flip


def to_markdown(report: dict) -> str:
    """The report as Markdown: per scope, the paper's table, outcomes and paired tests."""
    bs = report["bootstrap"]
    lines = [f"# Search report: {report['run']}", ""]
    done, expected = report["trials"], report["expected_trials"]
    if done < expected:
        top = report["scopes"][0]["methods"]
        missing = ", ".join(
            f"{m} {b['missing']} of {b['expected']}" for m, b in top.items() if b["missing"]
        )
        lines.append(
            f"**Partial run**: {done} of {expected} trials finished; "
            f"{expected - done} missing ({missing})."
        )
    else:
        lines.append(f"{done} trials (all {expected} of the config's grid).")
    lines += [
        "",
        f"Intervals: {int(100 * bs['level'])} % percentile bootstrap, {bs['resamples']} "
        f"resamples, seed {bs['seed']}; improvements = 100 (1 − mean / mean {BASELINE}) over "
        "the configurations both methods ran, resampled in pairs. std: population (ddof 0).",
    ]
    lines += ["", *(f"*{n}*" for n in report["notes"])] if report["notes"] else []
    if report.get("provenance"):
        lines += ["", *_provenance_markdown(report["provenance"])]
    for title, scope in titled_scopes(report["scopes"]):
        lines += ["", f"## {title}", "", *_scope_markdown(scope)]
    if report.get("decisions"):
        lines += ["", *_decisions_markdown(report["decisions"])]
    return "\n".join(lines) + "\n"


def _provenance_markdown(block: dict) -> list[str]:
    envs = [(e, e["chunks"], e["trials"]) for e in block["environments"]]
    if len(envs) == 1:
        env, chunks, trials = envs[0]
        lines = [
            f"Made in one environment: {provenance.describe(env)} "
            f"({provenance.counted(chunks, trials)})."
        ]
    else:
        lines = [
            f"**Made in {len(envs)} environments** (code, JAX or processor differ, so a "
            "trial's records need not repeat from one to another):",
            "",
            *provenance.listed(envs, "- "),
        ]
    if block["trials_without"]:
        by_method = ", ".join(f"{m} {n}" for m, n in block["trials_without_by_method"].items())
        lines += [
            "",
            f"{block['trials_without']} trials have no provenance row ({by_method}; made by a "
            "version without provenance.csv, or cut between a chunk's file and its row).",
        ]
    return lines


def _decisions_markdown(decisions: dict) -> list[str]:
    near, stood = f"{100 * NEAR_EMPTY:g} %", f"{STOOD_M:g} m"
    lines = [
        "## Decisions (from the run's traces)",
        "",
        "Each decision is one plan; *in reach* is the belief mass within d_max of the robot "
        "when it was planned; *stood* means its executed actions moved the robot less than "
        f"{stood}.",
        "",
        f"| Method | trials traced | decisions | in reach: median | in reach < {near} "
        f"(% of decisions) | stood (%) | stood with < {near} in reach (%) "
        "| decisions with a stall |",
        "| --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for m, d in decisions.items():
        lines.append(
            f"| {m} | {d['trials']} | {d['decisions']} | {fmt_num(d['near_median'], 4)} "
            f"| {fmt_num(d['near_empty_pct'], 1)} | {fmt_num(d['stood_pct'], 1)} "
            f"| {fmt_num(d['stood_near_empty_pct'], 1)} | {d['stalled_decisions']} |"
        )
    return lines


CSV_COLUMNS = (
    "scope",
    "method",
    "trials",
    "expected",
    "missing",
    "found_pct",
    "targets_found_mean",
    "truncated",
    "errors",
    *(
        f"{q}_{s}"
        for q in ("actions", "time")
        for s in ("mean", "mean_lo", "mean_hi", "std", "median")
    ),
    "path_per_action_m",
    "stalls_pct",
    "unreachable_pct",
    "rooms_entered_mean",
    "pairs",
    *(f"improvement_{q}_{s}" for q in ("actions", "time") for s in ("pct", "lo", "hi")),
    "mean_diff_actions",
    "mean_diff_actions_lo",
    "mean_diff_actions_hi",
    "wilcoxon_p",
    "sign_flip_p",
)


def csv_rows(report: dict) -> list[dict]:
    """One flat row per (scope, method) with the columns of :data:`CSV_COLUMNS`."""
    out = []
    for scope in report["scopes"]:
        for m, b in scope["methods"].items():
            row = {"scope": scope["scope"], "method": m}
            row.update({k: b[k] for k in ("trials", "expected", "missing", "found_pct")})
            row["targets_found_mean"] = b["targets_found_mean"]
            row.update({k: b[k] for k in ("truncated", "errors")})
            for q in ("actions", "time"):
                row.update({f"{q}_mean": b[q]["mean"], f"{q}_std": b[q]["std"]})
                row.update({f"{q}_median": b[q]["median"]})
                row[f"{q}_mean_lo"], row[f"{q}_mean_hi"] = b[q]["ci"]
            row.update(b["navigation"] or {})
            row.pop("rooms_entered_trials", None)
            vs = b["vs_baseline"]
            if vs is not None and vs["pairs"]:
                row["pairs"] = vs["pairs"]
                for q in ("actions", "time"):
                    row[f"improvement_{q}_pct"] = vs[q]["improvement_pct"]
                    row[f"improvement_{q}_lo"], row[f"improvement_{q}_hi"] = vs[q]["ci"]
                t = vs["paired_test"]
                row["mean_diff_actions"] = t["mean_difference"]
                row["mean_diff_actions_lo"], row["mean_diff_actions_hi"] = t["ci"]
                row["wilcoxon_p"] = t["wilcoxon"]["p"]
                row["sign_flip_p"] = t["sign_flip_p"]
            out.append(row)
    return out


def _csv_value(v) -> str:
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    return repr(v) if isinstance(v, float) else str(v)


def to_csv(report: dict) -> str:
    """The report's flat rows as CSV text (empty cells where a number is undefined)."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=CSV_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for row in csv_rows(report):
        writer.writerow({k: _csv_value(row.get(k)) for k in CSV_COLUMNS})
    return buf.getvalue()


def _json_ready(x):
    if isinstance(x, float) and not math.isfinite(x):
        return None
    if isinstance(x, dict):
        return {k: _json_ready(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_json_ready(v) for v in x]
    return x


def to_json(report: dict) -> str:
    """The report as JSON text; undefined numbers (NaN) become null."""
    return json.dumps(_json_ready(report), indent=2, allow_nan=False) + "\n"


# ----------------------------------------------------------------------------- command


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="avs-jax report", description=DESCRIPTION)
    p.add_argument("run_dir", help="folder of a run (config.toml, trials.csv or shard-*-of-*/)")
    p.add_argument("--bootstrap", type=int, default=2000, help="bootstrap resamples")
    p.add_argument("--permutations", type=int, default=10_000, help="sign-flip patterns drawn")
    p.add_argument("--seed", type=int, default=0, help="seed of the bootstrap and permutations")
    p.add_argument("--no-figures", action="store_true", help="do not write DIR/figures/*.png")
    return p


FIGURES_SKIPPED = (
    "avs-jax report: note: figures skipped: matplotlib is not installed; install the "
    "'plots' extra (pip install 'avs-jax[plots]') for them, or pass --no-figures"
)
"""The one note printed (on stderr) when the figures are asked for without matplotlib."""


def check_resampling(bootstrap: int, permutations: int) -> None:
    """Raise ReportError, naming the option and its value, unless ``--bootstrap`` and
    ``--permutations`` are both >= 1."""
    for option, value in (("--bootstrap", bootstrap), ("--permutations", permutations)):
        if value < 1:
            raise ReportError(f"{option} = {value}: must be >= 1 (resamples drawn)")


def main(argv: list[str]) -> int:
    """``avs-jax report DIR [--bootstrap N] [--permutations N] [--seed S] [--no-figures]``;
    returns the exit code: 0, or 2 with one ``avs-jax report: error: ...`` line on stderr
    (nothing written) for a folder that cannot be reported on."""
    args = _parser().parse_args(argv)
    try:
        check_resampling(args.bootstrap, args.permutations)
        run = load_run(args.run_dir)
        report = build_report(run, args.bootstrap, args.seed, args.permutations)
        text = to_markdown(report)
        (run.path / "report.md").write_text(text)
        (run.path / "report.csv").write_text(to_csv(report))
        (run.path / "report.json").write_text(to_json(report))
        figures = []
        if not args.no_figures:
            try:
                require_matplotlib()
            except MatplotlibMissingError:
                print(FIGURES_SKIPPED, file=sys.stderr)
            else:
                curves = None
                if run.trace is not None:
                    curves = reach_curves(run.trace, run.methods_by_trial)
                out = run.path / "figures"
                figures = write_figures(report, run.rows, out, args.seed, curves)
    except USER_ERRORS as e:
        return failed("report", e)
    print(text, end="")
    written = ["report.md", "report.csv", "report.json"] + [
        str(f.relative_to(run.path)) for f in figures
    ]
    print(f"\nwrote {', '.join(written)} in {run.path}", file=sys.stderr)
    return 0
