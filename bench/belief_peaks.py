"""What holds the belief of searches that ended unfound: the objects in the belief's peak cell.

Reads a traced run (``trials.trace = true``; its ``chunks/trace_*.csv`` or a merged
``trace.csv``) and, for every trial that did not find its target, takes the last trace row:
the peak cell of the belief (centre ``peak_x``, ``peak_y`` and its mass). It rebuilds the
trial's world (host only, nothing is compiled) and lists the visible geoms whose centre lies
in that cell, each with its RGB distance to the target's colour (the target's largest visible
part, RGB in [0, 1]; 0 is the same colour). Per trial it prints the robot's and the target's
distance to the peak cell, and the geom of the closest colour there; then, per method, how
often each kind of object (the label before its first ``/``) was that closest geom where the
belief ended piled on the peak cell (:data:`PILED`), and how many such peaks lay on the
target's own cell; and over the whole traces, how many decision cycles had the belief piled,
on how many distinct cells, and how many of those cycles on a cell holding a geom of the
target's colour.

Usage: ``python bench/belief_peaks.py RUN_DIR [--method TD] [--json out.json]``.
"""

from __future__ import annotations

import argparse
import json
from collections import Counter
from pathlib import Path

import numpy as np

from avs_jax.config import Config
from avs_jax.report import load_run
from avs_jax.world.families import Family, family_of
from avs_jax.world.layout import Layout

CLOSE = 0.3
"""RGB distance (RGB in [0, 1]) under which a geom counts as the target's colour."""

PILED = 0.1
"""Peak mass from which a final belief counts as piled on one cell (a uniform belief over the
400 cells of the 20 m grid holds 0.0025 per cell)."""


def target_colour(layout: Layout, target: int) -> np.ndarray:
    """(3,) RGB of the target's largest visible part (by the volume of its size box)."""
    parts = np.flatnonzero((layout.geom_target == target) & (layout.geom_rgba[:, 3] > 0))
    volume = np.prod(layout.geom_size[parts], axis=1)
    return layout.geom_rgba[parts[np.argmax(volume)], :3]


def geoms_in_cell(layout: Layout, centre: np.ndarray, cell_m: float) -> np.ndarray:
    """Indices of visible geoms in use (not the target's) whose centre lies in the square cell
    of side ``cell_m`` around ``centre`` (2,)."""
    inside = np.all(np.abs(layout.geom_pos[:, :2] - centre) <= cell_m / 2, axis=1)
    visible = layout.active & (layout.geom_rgba[:, 3] > 0) & (layout.geom_target < 0)
    return np.flatnonzero(inside & visible)


def cells_with_colour(layout: Layout, colour: np.ndarray, cell_m: float, size_m: float) -> int:
    """How many cells of the grid hold the centre of a visible geom (not the target's) within
    RGB distance :data:`CLOSE` of ``colour``: the chance baseline for a peak cell to hold one."""
    visible = layout.active & (layout.geom_rgba[:, 3] > 0) & (layout.geom_target < 0)
    close = visible & (np.linalg.norm(layout.geom_rgba[:, :3] - colour, axis=1) < CLOSE)
    n = round(size_m / cell_m)
    cells = np.clip(np.floor(layout.geom_pos[close, :2] / cell_m).astype(int), 0, n - 1)
    return len({(int(i), int(j)) for i, j in cells})


def kind(label: str) -> str:
    return label.split("/")[0]


def colour_distances(layout: Layout, colour: np.ndarray, centre: np.ndarray, cell_m: float):
    """(indices, RGB distances) of the visible geoms in the cell around ``centre``, closest
    colour first."""
    found = geoms_in_cell(layout, centre, cell_m)
    dist = np.linalg.norm(layout.geom_rgba[found, :3] - colour, axis=1)
    order = np.argsort(dist)
    return found[order], dist[order]


def peak_of_trial(config: Config, family: Family, row: dict, trace: list[dict]) -> dict:
    """One unfound trial's final peak cell and what lies in it, and over its whole trace
    (rows in cycle order) how many cycles the belief was piled and how many of those on a
    cell with a geom of the target's colour."""
    lay = family.world(config, row["layout"], row["target"], row["start"])
    target = int(np.argmax(lay.target_active))
    cell = config.grid.cell_m
    colour = target_colour(lay, target)
    last = trace[-1]
    centre = np.array([last["peak_x"], last["peak_y"]], np.float64)
    found, dist = colour_distances(lay, colour, centre, cell)
    nearest = [(str(lay.label[i]), float(d)) for i, d in zip(found[:3], dist[:3])]
    target_xy = lay.target_pos[target, :2].astype(np.float64)
    piled = Counter((r["peak_x"], r["peak_y"]) for r in trace if r["belief_peak"] >= PILED)
    on_colour = 0
    for c, n in piled.items():
        d = colour_distances(lay, colour, np.array(c, np.float64), cell)[1]
        on_colour += n * bool(d.size and d[0] < CLOSE)
    return {
        "cells_with_colour": cells_with_colour(lay, colour, cell, config.grid.size_m),
        "cycles": len(trace),
        "piled_cycles": sum(piled.values()),
        "piled_cells": len(piled),
        "piled_cycles_on_colour": on_colour,
        "trial_id": row["trial_id"],
        "method": row["method"],
        "layout": row["layout"],
        "target": row["target"],
        "peak_mass": float(last["belief_peak"]),
        "robot_to_peak_m": float(np.hypot(*(centre - [last["x"], last["y"]]))),
        "target_to_peak_m": float(np.hypot(*(centre - target_xy))),
        "on_target_cell": bool(np.all(np.abs(target_xy - centre) <= cell / 2)),
        "closest_colours": nearest,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", help="a traced run folder")
    ap.add_argument("--method", action="append", help="only these methods (repeatable)")
    ap.add_argument("--json", type=Path, help="also write the per-trial entries here")
    args = ap.parse_args()

    run = load_run(args.run)
    if run.trace is None:
        raise SystemExit(f"{args.run} holds no traces (run it with --set trials.trace=true)")
    missing = [f for f in ("belief_peak", "peak_x", "peak_y") if f not in run.trace[0]]
    if missing:
        raise SystemExit(
            f"{args.run}'s traces have no {', '.join(missing)} (made by an earlier version); "
            "run it again to trace the belief's peak"
        )
    traces: dict[int, list[dict]] = {}
    for r in sorted(run.trace, key=lambda r: (r["trial_id"], r["cycle"])):
        traces.setdefault(r["trial_id"], []).append(r)
    family = family_of(run.config)
    unfound = [
        r for r in run.rows if not r["found"] and (not args.method or r["method"] in args.method)
    ]
    entries = [peak_of_trial(run.config, family, r, traces[r["trial_id"]]) for r in unfound]
    print(f"{len(entries)} unfound trials in {args.run}")
    print("trial method layout target | peak mass  robot-peak  target-peak | closest colours")
    for e in entries:
        colours = ", ".join(f"{lab} {d:.2f}" for lab, d in e["closest_colours"]) or "(empty)"
        print(
            f"{e['trial_id']:5d} {e['method']:6s} {e['layout']:6d} {e['target']:6d} | "
            f"{e['peak_mass']:9.3f} {e['robot_to_peak_m']:9.1f} m {e['target_to_peak_m']:9.1f} m"
            f" | {colours}"
        )
    for method in dict.fromkeys(e["method"] for e in entries):
        mine = [e for e in entries if e["method"] == method]
        piled = [e for e in mine if e["peak_mass"] >= PILED]
        kinds = Counter(
            kind(e["closest_colours"][0][0]) if e["closest_colours"] else "(empty)" for e in piled
        )
        close = sum(1 for e in piled if e["closest_colours"] and e["closest_colours"][0][1] < CLOSE)
        cells = [e["cells_with_colour"] for e in piled]
        total = round(run.config.grid.size_m / run.config.grid.cell_m) ** 2
        print(
            f"\n{method}: {len(mine)} unfound, {len(piled)} with the belief piled (peak cell "
            f"holding >= {PILED:.0%}); of those, the peak on the target's cell in "
            f"{sum(e['on_target_cell'] for e in piled)}, a geom within RGB distance {CLOSE} of the "
            f"target's colour in the peak cell in {close} (by chance: such cells are "
            f"{np.mean(cells) if cells else float('nan'):.1f} of the {total} per world)"
        )
        cycles = sum(e["piled_cycles"] for e in mine)
        print(
            f"  over the whole traces: the belief piled in {cycles} of "
            f"{sum(e['cycles'] for e in mine)} decision cycles, on a median "
            f"{np.median([e['piled_cells'] for e in piled]) if piled else 0:.0f} distinct cells "
            f"per piled trial; {sum(e['piled_cycles_on_colour'] for e in mine)} of those "
            f"cycles on a cell with a geom of the target's colour"
        )
        if piled:
            print(
                "  closest-coloured object in the piled peak cells: "
                + ", ".join(f"{k} {n}" for k, n in kinds.most_common())
            )
    if args.json:
        args.json.write_text(json.dumps(entries, indent=1) + "\n")


if __name__ == "__main__":
    main()
