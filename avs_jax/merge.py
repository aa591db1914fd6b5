"""``avs-jax merge``: one run folder from runs of one config made method by method, layout
range by layout range, start range by start range, or seed range by seed range.

On a CPU a user often runs each method on its own (``--set 'trials.methods=["TD"]'``), and
the report then has no method to pair with NOSAL; or runs a grid of offices in parts
(``--set trials.first_layout=12 --set trials.layouts=18``), or its starts in parts (``--set
trials.first_start=1 --set trials.starts=2``); or adds seeds to a finished run (``--set
trials.first_seed=2 --set trials.seeds=4``). Trials of different methods on the same
(layout, target, start, seed) share their PRNG key (:func:`avs_jax.experiments.trial_key`
leaves the method out, and a layout, a start and a seed are keyed by their index, not by
their place in the range), so such runs pair up exactly as the methods of one run do and
give the rows one run over all layouts, starts and seeds would. The merge checks that the
runs' configs agree in everything but ``trials.methods``, ``trials.first_layout``,
``trials.layouts``, ``trials.first_start``, ``trials.starts``, ``trials.first_seed`` and
``trials.seeds`` (and ``trials.chunk_size`` and ``trials.trace``, which change no record,
and ``belief.saliency_sum``, which changes a record only as another card does; the merged
config keeps the first run's), that the runs' layout, start and seed ranges each join
without a gap, and that no (method, layout, start, seed) has trials in two runs (a cell
that a run's config covers but that holds none of its trials, as in a merge of runs with
unequal seeds, may come from another run). It writes ``OUT/config.toml`` (the common config
with the runs' methods in the order given and the joined layout, start and seed ranges; its
closing notes say which run gave what and keep, indented, the notes of runs that were
merges) and ``OUT/trials.csv`` (every row, its ``trial_id`` renumbered to the merged trial
grid). ``avs-jax report OUT`` then pairs every method with NOSAL, and ``avs-jax replay OUT
--trial K`` re-runs a merged trial with the key it ran with. A run made in shards
(``--process-count``, its shard-K-of-N folders) counts as one run, read as ``avs-jax
report`` reads it. Where every run was traced (``trials.trace``), their traces, renumbered
alike, go to ``OUT/trace.csv``. The runs' ``provenance.csv`` rows (one per chunk,
:mod:`avs_jax.provenance`) go to ``OUT/provenance.csv``, each with the run folder it came
from; where they name more than one environment (code, JAX or processor), the merge says so,
since a trial's records need not repeat across them: it checks the configs, and leaves to
the user which machines to join. A method that some runs lack over part of the joined grid
is reported with those trials missing, as a run stopped early is. The merged folder holds no
``chunks/``: it is for reports and replays, not for ``--resume``.

``--methods A B ...`` keeps only those methods of the runs, in that order (the rest of each
run's rows and traces are left out), so that a merged run can be taken apart again and its
methods joined with others, or one run's methods taken on their own; with it a single run
may be given.
"""

from __future__ import annotations

import argparse
import dataclasses
from collections.abc import Sequence
from pathlib import Path
from typing import NamedTuple

from avs_jax import provenance
from avs_jax.command_errors import USER_ERRORS, failed
from avs_jax.config import Config, ConfigError, dump_toml, to_dict
from avs_jax.experiments import (
    CSV_FIELDS,
    check_out,
    layout_range,
    rows_to_csv,
    seed_range,
    start_range,
    trial_grid,
    write_atomic,
)
from avs_jax.report import Run, load_run
from avs_jax.trace import TRACE_FIELDS

MERGEABLE = (
    "methods",
    "first_layout",
    "layouts",
    "first_start",
    "starts",
    "first_seed",
    "seeds",
    "chunk_size",
    "trace",
)
"""The ``trials`` values in which runs to merge may differ: which trials they ran, and how
they batched and traced them, which leaves each trial's record as it is."""

SUMMED_ALIKE = "saliency_sum"
"""The ``belief`` value in which runs to merge may differ too: the order in which P(τ|f) adds
its pixels, which changes a record as a change of card or batch does (in the last bits, and
then in the decisions that follow), not the model. Each run's sum goes into the merged
config's notes where they differ."""


def _without_mergeable(config: Config) -> Config:
    trials = dataclasses.replace(
        config.trials,
        methods=(),
        first_layout=0,
        layouts=1,
        first_start=0,
        starts=1,
        first_seed=0,
        seeds=1,
        chunk_size=1,
        trace=False,
    )
    belief = dataclasses.replace(config.belief, **{SUMMED_ALIKE: "auto"})
    return dataclasses.replace(config, trials=trials, belief=belief)


def _gap(values: list[int]) -> int | None:
    """The first value of sorted ``values`` not followed by its successor; None without one."""
    return next((a for a, b in zip(values, values[1:]) if b != a + 1), None)


def config_differences(a: Config, b: Config) -> list[str]:
    """``section.key`` of every value in which two configs differ, the :data:`MERGEABLE`
    ``trials`` values aside."""
    da, db = to_dict(_without_mergeable(a)), to_dict(_without_mergeable(b))
    return [
        f"{section}.{key}"
        for section in da
        for key in da[section]
        if da[section][key] != db.get(section, {}).get(key)
    ]


def _ranges_note(config: Config) -> str:
    """``, starts A-B`` and ``, seeds A-B`` for a run whose starts or seeds are not the
    default 0 .. n - 1, else ``""`` (so the notes of runs that only split methods or layouts
    read as before)."""
    note = ""
    for name, values in (("starts", start_range(config)), ("seeds", seed_range(config))):
        if values.start != 0:
            note += f", {name} {values[0]}-{values[-1]}"
    return note


def _earlier_notes(config_text: str) -> str:
    """The ``# merged:`` notes in a run's config.toml text (a run that was itself merged),
    each indented one step deeper under the note of that run, so that a merge of merges keeps
    every part's source."""
    lines = config_text.splitlines()
    return "".join(f"#  {line[1:]}\n" for line in lines if line.lstrip("# ").startswith("merged: "))


def _only_methods(runs: list[Run], keep: Sequence[str]) -> list[Run]:
    """``runs`` with only the methods of ``keep``, in ``keep``'s order (rows and config).

    Raises ConfigError for a method of ``keep`` that no run holds, or named twice, and for a
    run that holds none of them.
    """
    held = {m for run in runs for m in run.config.trials.methods}
    for method in keep:
        if method not in held:
            raise ConfigError(
                f"--methods holds {method!r}, which none of the runs ran; "
                f"allowed: {', '.join(sorted(held))}"
            )
    twice = sorted({m for m in keep if list(keep).count(m) > 1})
    if twice:
        raise ConfigError(f"--methods names {', '.join(twice)} more than once")
    kept = []
    for run in runs:
        methods = tuple(m for m in keep if m in run.config.trials.methods)
        if not methods:
            raise ConfigError(
                f"{run.path} holds none of --methods {', '.join(keep)} "
                f"(it ran {', '.join(run.config.trials.methods)}); leave it out"
            )
        config = dataclasses.replace(
            run.config, trials=dataclasses.replace(run.config.trials, methods=methods)
        )
        rows = [r for r in run.rows if r["method"] in methods]
        kept.append(dataclasses.replace(run, config=config, rows=rows))
    return kept


def held_cells(run: Run) -> list[tuple[str, int, int, int]]:
    """The (method, layout, start, seed) of ``run``'s grid that it holds trials of, in grid
    order.

    A run's config may cover cells it holds no trial of: a merge of runs with unequal seeds
    (its config spans every method over all the seeds) or a run stopped early. Only held cells
    are the run's, so that another run may fill the rest."""
    held = {(r["method"], int(r["layout"]), int(r["start"]), int(r["seed"])) for r in run.rows}
    return [
        (method, layout, start, seed)
        for method in run.config.trials.methods
        for layout in layout_range(run.config)
        for start in start_range(run.config)
        for seed in seed_range(run.config)
        if (method, layout, start, seed) in held
    ]


class Merged(NamedTuple):
    """What :func:`merge_runs` wrote: the trial rows of ``trials.csv`` and the rows of
    ``provenance.csv`` (none where no run had one)."""

    rows: list[dict]
    provenance: list[dict]


def merge_runs(
    out: str | Path, run_dirs: Sequence[str | Path], methods: Sequence[str] | None = None
) -> Merged:
    """Write the merged run of ``run_dirs`` into ``out`` (see the module); returns what it
    wrote. ``methods``: keep only these methods of the runs, in this order (None: all of them).

    Raises:
      ConfigError, before anything is written: fewer than two runs (one is enough with
        ``methods``); a folder that is not a finished run (:func:`avs_jax.report.load_run`);
        a method of ``methods`` that no run holds, or a run that holds none of them; configs
        that differ in any value but those of :data:`MERGEABLE` (naming the values); a
        method, layout, start and seed in two runs; layout, start or seed ranges with a gap
        between them; an ``out`` that holds a run or is one of the inputs.
    """
    if methods is None and len(run_dirs) < 2:
        raise ConfigError(f"merge needs at least two run folders, got {len(run_dirs)}")
    if not run_dirs:
        raise ConfigError("merge needs at least one run folder, got 0")
    out = Path(out)
    check_out(out)
    if (out / "config.toml").exists() or (out / "trials.csv").exists():
        raise ConfigError(f"--out {out} already holds a run; use another --out")
    runs = [load_run(d) for d in run_dirs]
    if any(out.resolve() == r.path.resolve() for r in runs):
        raise ConfigError(f"--out {out} is one of the runs to merge; use another --out")
    if methods is not None:
        runs = _only_methods(runs, methods)
    first = runs[0]
    columns = [k for k in CSV_FIELDS if k in first.rows[0]]
    owner: dict[tuple[str, int, int, int], Path] = {}
    covered_layouts: set[int] = set()
    covered_starts: set[int] = set()
    covered_seeds: set[int] = set()
    methods: dict[str, None] = {}
    for run in runs:
        differ = config_differences(first.config, run.config)
        if differ:
            allowed = ", ".join([*(f"trials.{k}" for k in MERGEABLE), f"belief.{SUMMED_ALIKE}"])
            raise ConfigError(
                f"{run.path} was made with another config than {first.path}: "
                f"{', '.join(differ)} differ (only {allowed} may)"
            )
        for method in run.config.trials.methods:
            methods[method] = None
        covered_layouts.update(layout_range(run.config))
        covered_starts.update(start_range(run.config))
        covered_seeds.update(seed_range(run.config))
        for cell in held_cells(run):
            if cell in owner:
                method, layout, start, seed = cell
                raise ConfigError(
                    f"method {method} on layout {layout}, start {start}, seed {seed} is in "
                    f"both {owner[cell]} and {run.path}; each method, layout, start and seed "
                    "may come from one run"
                )
            owner[cell] = run.path
        if [k for k in CSV_FIELDS if k in run.rows[0]] != columns:
            raise ConfigError(
                f"{run.path}/trials.csv has other columns than {first.path}/trials.csv "
                "(made by another version); runs to merge must have the same"
            )
    layouts = sorted(covered_layouts)
    starts = sorted(covered_starts)
    seeds = sorted(covered_seeds)
    for name, values in (("layout", layouts), ("start", starts), ("seed", seeds)):
        gap = _gap(values)
        if gap is not None:
            raise ConfigError(
                f"the runs' {name}s leave a gap after {name} {gap} (they hold {name}s "
                f"{', '.join(map(str, values))}); the merged {name}s must be consecutive"
            )
    trials = dataclasses.replace(
        first.config.trials,
        methods=tuple(methods),
        first_layout=layouts[0],
        layouts=len(layouts),
        first_start=starts[0],
        starts=len(starts),
        first_seed=seeds[0],
        seeds=len(seeds),
    )
    merged = dataclasses.replace(first.config, trials=trials)
    ids = {(t.method, t.layout, t.target, t.start, t.seed): t.trial_id for t in trial_grid(merged)}
    rows, renumber = [], {}
    for run in runs:
        for row in run.rows:
            key = (row["method"], row["layout"], row["target"], row["start"], row["seed"])
            rows.append({**row, "trial_id": ids[key]})
            renumber[(run.path, row["trial_id"])] = ids[key]
    rows.sort(key=lambda r: r["trial_id"])
    trace = None
    if all(run.trace is not None for run in runs):
        trace = [
            {**r, "trial_id": renumber[(run.path, r["trial_id"])]}
            for run in runs
            for r in run.trace
            if (run.path, r["trial_id"]) in renumber
        ]
        trace.sort(key=lambda r: (r["trial_id"], r["cycle"]))
    sums = {getattr(run.config.belief, SUMMED_ALIKE) for run in runs}
    note = "".join(
        f"# merged: {', '.join(run.config.trials.methods)}, layouts "
        f"{layout_range(run.config)[0]}-{layout_range(run.config)[-1]}"
        + _ranges_note(run.config)
        + (
            f", belief.{SUMMED_ALIKE} {getattr(run.config.belief, SUMMED_ALIKE)}"
            if len(sums) > 1
            else ""
        )
        + f" from {run.path}\n"
        + _earlier_notes(run.config_text)
        for run in runs
    )
    made_in = [  # read before anything is written: a bad provenance.csv refuses the merge
        row for run in runs for row in run.provenance if row["method"] in run.config.trials.methods
    ]
    out.mkdir(parents=True, exist_ok=True)
    write_atomic(out / "config.toml", dump_toml(merged) + "\n" + note)
    write_atomic(out / "trials.csv", rows_to_csv(rows, columns))
    if made_in:
        write_atomic(out / provenance.FILE, rows_to_csv(made_in, ("run", *provenance.FIELDS)))
    if trace is not None:  # the columns every run's trace has (older traces have fewer)
        fields = [f for f in TRACE_FIELDS if all(f in r for r in trace)]
        common = ({f: r[f] for f in fields} for r in trace)
        write_atomic(out / "trace.csv", rows_to_csv(common, fields))
    return Merged(rows, made_in)


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="avs-jax merge",
        description="Join runs of one config, made method by method, layout range by "
        "layout range or seed range by seed range, into one run folder (config.toml, "
        "trials.csv) that avs-jax report pairs method by method.",
    )
    p.add_argument("run_dirs", nargs="+", help="run folders (config.toml and trials.csv)")
    p.add_argument("--out", required=True, help="folder to write the merged run into")
    p.add_argument(
        "--methods",
        nargs="+",
        metavar="METHOD",
        help="keep only these methods of the runs, in this order (one run is then enough)",
    )
    return p


def main(argv: list[str]) -> int:
    """``avs-jax merge RUN_DIR... --out DIR [--methods M...]``; returns 0, or 2 with one
    ``avs-jax merge: error: ...`` line on stderr (nothing written) for runs that cannot be
    merged."""
    args = _parser().parse_args(argv)
    try:
        merged = merge_runs(args.out, args.run_dirs, args.methods)
    except USER_ERRORS as e:
        return failed("merge", e)
    methods = sorted({r["method"] for r in merged.rows})
    print(f"{len(merged.rows)} trials of {', '.join(methods)} in {Path(args.out) / 'trials.csv'}")
    envs = provenance.environments(merged.provenance)
    if len(envs) > 1:
        print(
            f"note: the runs' chunks were made in {len(envs)} environments (code, JAX or "
            f"processor; {Path(args.out) / provenance.FILE}), so a trial's records need not "
            "repeat from one to another:",
            *provenance.listed(envs, "  "),
            sep="\n",
        )
    return 0
