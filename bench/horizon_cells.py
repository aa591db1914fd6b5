"""The horizon study's cells: REPRODUCTION.md's tables per method and (N, E), and averaged.

Reads every run folder under the given folders (a sweep's ``<variant>/`` folders, or run
folders themselves), takes N and E from each run's config (``planner.horizon``,
``planner.execute``) and prints two Markdown tables:

- one row per method and (N, E): trials found, the actions of the finds, mean actions (a
  truncated trial counts at its cap), path per action (total path over total actions), the
  stalls summed over the trials, and how many trials entered 1, 2, 3, 4, ... parts;
- per (N, E), all methods together: trials found, mean actions, mean simulated search time.

With ``--against N,E`` a third table pairs each method's every other cell with its cell
(N, E), trial by trial on the (layout, target, start, seed) both ran and on the
configurations' seed means, as ``avs-jax compare CELL --against REFERENCE [--seed-means]``
pairs two cells' run folders (the same bootstrap labels, so the same numbers): A − B in
actions with its 95 % interval and Wilcoxon p on each pairing, and the finds with the exact
McNemar p. A cell's seeds that repeat one another (a fixed start and heading) make its trial
pairs overstate the evidence; the configuration means do not.

A (method, N, E, trial) that two folders both hold is an error, as is a folder without runs.
Nothing is simulated or compiled. Usage: ``python bench/horizon_cells.py FOLDER [FOLDER ...]
[--seeds FIRST LAST] [--against N,E]``.
"""

from __future__ import annotations

import argparse
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import add_seeds_option, in_seeds, markdown_table, seeds_of  # noqa: E402

from avs_jax.compare import common_trials, found_cell, found_pairs, seed_means  # noqa: E402
from avs_jax.config import ConfigError  # noqa: E402
from avs_jax.report import load_run, paired_comparison, paired_test_cells  # noqa: E402

Cell = tuple[int, int]
"""(N planned, E executed)."""


def run_folders(folder: Path) -> list[Path]:
    """The run folders (those holding a ``config.toml`` and trials) at or under ``folder``."""
    if (folder / "config.toml").exists():
        return [folder]
    return sorted(p.parent for p in folder.glob("*/config.toml"))


def collect(
    folders: list[str | Path], seeds: tuple[int, int] | None = None
) -> dict[tuple[str, Cell], list[dict]]:
    """(method, (N, E)) -> the trial rows of every run under ``folders``, only those with a
    seed in the inclusive range ``seeds`` when given.

    Raises ConfigError for a folder without runs or a trial that two runs both hold."""
    cells: dict[tuple[str, Cell], list[dict]] = defaultdict(list)
    seen: dict[tuple, Path] = {}
    for folder in folders:
        runs = run_folders(Path(folder))
        if not runs:
            raise ConfigError(f"{folder}: no run folder (config.toml) in it or below it")
        for path in runs:
            run = load_run(path)
            cell = (int(run.config.planner.horizon), int(run.config.planner.execute))
            for r in run.rows:
                if not in_seeds(r, seeds):
                    continue
                key = (r["method"], cell, r["layout"], r["target"], r["start"], r["seed"])
                if key in seen:
                    raise ConfigError(
                        f"{path}: trial {key[2:]} of {r['method']} at (N, E) = {cell} is "
                        f"also in {seen[key]}; each trial may come from one run"
                    )
                seen[key] = path
                cells[(r["method"], cell)].append(r)
    return dict(cells)


def cell_row(rows: list[dict], parts: int) -> dict:
    """One method's cell: found, the finds' actions (sorted), mean actions, path per action,
    stalls (sum) and the trials per number of parts entered (1..``parts``)."""
    actions = np.array([r["actions"] for r in rows], np.float64)
    path = np.array([r["path_length_m"] for r in rows], np.float64)
    entered = np.array([r["rooms_entered"] for r in rows], np.int64)
    return {
        "trials": len(rows),
        "found": sum(bool(r["found"]) for r in rows),
        "found_at": sorted(int(r["actions"]) for r in rows if r["found"]),
        "mean_actions": float(actions.mean()),
        "path_per_action": float(path.sum() / actions.sum()),
        "stalls": int(sum(r["stalls"] for r in rows)),
        "entered": [int((entered == k).sum()) for k in range(1, parts + 1)],
    }


def averaged(cells: dict[tuple[str, Cell], list[dict]]) -> dict[Cell, dict]:
    """(N, E) -> found, trials, mean actions and mean simulated time over all methods."""
    pooled: dict[Cell, list[dict]] = defaultdict(list)
    for (_, cell), rows in cells.items():
        pooled[cell].extend(rows)
    return {
        cell: {
            "trials": len(rows),
            "found": sum(bool(r["found"]) for r in rows),
            "mean_actions": float(np.mean([r["actions"] for r in rows])),
            "mean_time_s": float(np.mean([r["sim_time_s"] for r in rows])),
        }
        for cell, rows in sorted(pooled.items())
    }


def to_markdown(cells: dict[tuple[str, Cell], list[dict]], method_order: list[str]) -> str:
    """Both tables of the module docstring, methods in ``method_order``, cells by (N, E)."""
    parts = max(max(int(r["rooms_entered"]) for r in rows) for rows in cells.values())
    parts = max(parts, 1)
    entered_head = " / ".join(str(k) for k in range(1, parts + 1))
    head = [
        "method",
        "N planned",
        "E executed",
        "found",
        "found at (actions)",
        "mean actions",
        "path per action",
        "stalls",
        f"rooms entered (trials with {entered_head})",
    ]
    order = {m: i for i, m in enumerate(method_order)}
    rows = []
    for method, cell in sorted(cells, key=lambda k: (order.get(k[0], len(order)), k[0], k[1])):
        c = cell_row(cells[(method, cell)], parts)
        rows.append(
            [
                method,
                str(cell[0]),
                str(cell[1]),
                f"{c['found']} of {c['trials']}",
                ", ".join(str(a) for a in c["found_at"]) or "-",
                f"{c['mean_actions']:.1f}",
                f"{c['path_per_action']:.2f} m",
                str(c["stalls"]),
                " / ".join(str(n) for n in c["entered"]),
            ]
        )
    avg = averaged(cells)
    lines = markdown_table(head, rows) + [""]
    lines += markdown_table(
        ["N, E", *(f"{n}, {e}" for n, e in avg)],
        [
            ["found", *(f"{a['found']} of {a['trials']}" for a in avg.values())],
            ["mean actions", *(f"{a['mean_actions']:.1f}" for a in avg.values())],
            ["mean search time (s)", *(f"{a['mean_time_s']:.1f}" for a in avg.values())],
        ],
    )
    return "\n".join(lines)


def parse_cell(text: str) -> Cell:
    """``"3,2"`` -> (3, 2); raises ValueError naming the text otherwise."""
    parts = text.split(",")
    if len(parts) != 2 or not all(p.strip().isdigit() for p in parts):
        raise ValueError(f"--against = {text!r}: must be N,E, two whole numbers, e.g. 3,2")
    return int(parts[0]), int(parts[1])


def against_cell(
    cells: dict[tuple[str, Cell], list[dict]],
    reference: Cell,
    n_boot: int = 2000,
    seed: int = 0,
    n_perm: int = 10_000,
) -> list[dict]:
    """Each (method, cell) but ``reference`` against the same method's ``reference`` cell:
    ``method``, ``cell``, ``trials`` and ``means`` (:func:`avs_jax.report.paired_comparison`
    on trial pairs and on the configurations' seed means of the trials both hold) and
    ``found`` (:func:`avs_jax.compare.found_pairs`). Methods without the reference cell are
    left out. The bootstrap labels are those of ``avs-jax compare --against``."""
    out = []
    for (method, cell), rows in sorted(cells.items()):
        base = cells.get((method, reference))
        if cell == reference or base is None:
            continue
        labels = ("all targets", method, "against run")
        trials = paired_comparison(rows, base, labels, n_boot, seed, n_perm)
        means_a, means_b = (seed_means(r) for r in common_trials(rows, base))
        means = paired_comparison(means_a, means_b, labels, n_boot, seed, n_perm)
        out.append(
            {
                "method": method,
                "cell": cell,
                "trials": trials,
                "means": means,
                "found": found_pairs(rows, base),
            }
        )
    return out


def against_markdown(pairs: list[dict], reference: Cell, method_order: list[str]) -> str:
    """:func:`against_cell`'s pairs as one table, methods in ``method_order``."""
    order = {m: i for i, m in enumerate(method_order)}

    rows = [
        [p["method"], f"{p['cell'][0]}, {p['cell'][1]}"]
        + list(paired_test_cells(p["trials"])[:3])
        + list(paired_test_cells(p["means"])[:3])
        + [found_cell(p["found"])]
        for p in sorted(pairs, key=lambda p: (order.get(p["method"], len(order)), p["cell"]))
    ]
    n, e = reference
    head = [
        "method",
        "N, E (A)",
        "trial pairs",
        f"A − ({n}, {e}) in actions [95 % CI]",
        "Wilcoxon p",
        "configurations",
        "on seed means [95 % CI]",
        "Wilcoxon p",
        "found A \\ B (A only \\ B only), exact p",
    ]
    return "\n".join(markdown_table(head, rows))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+", help="sweep folders or run folders")
    add_seeds_option(parser)
    parser.add_argument(
        "--against",
        metavar="N,E",
        help="pair every other cell of each method with its cell (N, E), e.g. 3,2",
    )
    args = parser.parse_args(argv)
    seeds = seeds_of(args, parser)
    reference = None
    if args.against is not None:
        try:
            reference = parse_cell(args.against)
        except ValueError as e:
            parser.exit(2, f"horizon_cells: {e}\n")
    try:
        cells = collect(args.folders, seeds)
    except ConfigError as e:
        parser.exit(2, f"horizon_cells: {e}\n")
    if not cells:
        parser.exit(2, f"horizon_cells: no finished trial with a seed in {args.seeds}\n")
    paper_order = ["NOSAL", "TD", "BU", "BU+TD", "BU+BU*TD"]
    methods = sorted(
        dict.fromkeys(method for method, _ in cells),
        key=lambda m: paper_order.index(m) if m in paper_order else len(paper_order),
    )
    if reference is not None and not any(cell == reference for _, cell in cells):
        ran = ", ".join(f"{n},{e}" for n, e in sorted({c for _, c in cells}))
        parser.exit(
            2, f"horizon_cells: --against = {args.against}: no run of that cell; ran {ran}\n"
        )
    print(to_markdown(cells, methods))
    if reference is not None:
        print()
        print(against_markdown(against_cell(cells, reference), reference, methods))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
