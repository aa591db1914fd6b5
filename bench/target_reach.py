"""How far and how much in view each trial's target lay, and how often it was found so.

Rebuilds every configuration (layout, target, start) of each run given (host only, nothing
is compiled) and measures, on the true layout, the straight distance from the start to the
target, the shortest free path to it (8-connected cells of ``--cell`` metres whose centres
clear every colliding box by ``robot.radius_m + nav.inflation_m``, the navigation's lethal
radius, to the free cell nearest the target, plus that cell's offset), and whether the target
lies in the start's part of the building (the rectangles the report counts as rooms
entered), and how many of those parts the shortest path passes through. It also measures the
target's view area: the area of the free cells reachable from
the start whose centre lies within the detection range [d_min, d_max] of the target and
from which the segment from the camera (the cell's centre at ``robot.camera_height_m``) to
the target's centre crosses no other visible geom's bounding box (exact for boxes; spheres,
capsules and ellipsoids block as their boxes do, so the area errs small). It prints per run the
configurations' spread, per method the share of trials that found the target in each band
of path length and of view area, and the rank correlation over configurations of the
found share with each measure, so that two runs on different offices can be compared at
equal distances and equal views:

    python bench/target_reach.py results/exp1_gpu_turn180_seeds26 results/exp1_gpu_layouts_oos

``--bands`` sets the band edges in metres (default 6 10 14), ``--view-bands`` those of the
view area in square metres (default 3 6 10); ``--starts K ...`` keeps only the
trials of those start draws (a run over one draw against another's draws). A target no free
path reaches counts in the last band and is listed. Runs with several targets per trial
(experiment 2) are refused: their distance is not one number.
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra
from scipy.stats import spearmanr

from avs_jax.config import ConfigError
from avs_jax.report import load_run
from avs_jax.world.batch import rooms_of
from avs_jax.world.families import family_of
from avs_jax.world.layout import SIZE_M, colliding_boxes, local_extent, quat_mat

sys.path.insert(0, str(Path(__file__).resolve().parent))
from common import markdown_table  # noqa: E402
from parts_visited import part_of  # noqa: E402

STEPS = ((0, 1), (1, 0), (1, 1), (1, -1))
"""Half of the 8 neighbour offsets (row, column); the graph is undirected."""


def free_cells(boxes: list, clearance: float, cell_m: float) -> np.ndarray:
    """(n, n) bool, n = SIZE_M / cell_m: cells (row = y, column = x) whose centre lies at
    least ``clearance`` from every (centre (2,), half-size (2,), yaw) box and the map's edge."""
    n = round(SIZE_M / cell_m)
    centres = (np.arange(n) + 0.5) * cell_m
    x, y = np.meshgrid(centres, centres)
    free = (x >= clearance) & (x <= SIZE_M - clearance) & (y >= clearance)
    free &= y <= SIZE_M - clearance
    for centre, half, yaw in boxes:
        c, s = np.cos(yaw), np.sin(yaw)
        dx, dy = x - centre[0], y - centre[1]
        out_x = np.maximum(np.abs(c * dx + s * dy) - half[0], 0.0)
        out_y = np.maximum(np.abs(-s * dx + c * dy) - half[1], 0.0)
        free &= np.hypot(out_x, out_y) >= clearance
    return free


def shortest_paths(
    free: np.ndarray, source: tuple[int, int], cell_m: float
) -> tuple[np.ndarray, np.ndarray]:
    """Shortest 8-connected paths from cell ``source`` (row, column) through free cells:
    (n, n) float64 lengths in metres (inf where none, and at occupied cells) and (n, n) int
    predecessors, each cell's flat index before it on its path (negative at the source and
    where none)."""
    n = free.shape[0]
    index = np.arange(n * n).reshape(n, n)
    rows, cols, weights = [], [], []
    for dr, dc in STEPS:
        r0, r1 = max(0, -dr), n - max(0, dr)
        c0, c1 = max(0, -dc), n - max(0, dc)
        a = (slice(r0, r1), slice(c0, c1))
        b = (slice(r0 + dr, r1 + dr), slice(c0 + dc, c1 + dc))
        both = free[a] & free[b]
        rows.append(index[a][both])
        cols.append(index[b][both])
        weights.append(np.full(int(both.sum()), cell_m * np.hypot(dr, dc)))
    graph = coo_matrix(
        (np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))), shape=(n * n,) * 2
    ).tocsr()
    lengths, before = dijkstra(
        graph, directed=False, indices=int(index[source]), return_predecessors=True
    )
    lengths = np.where(free.ravel(), lengths, np.inf).reshape(n, n)
    return lengths, before.reshape(n, n)


def path_lengths(free: np.ndarray, source: tuple[int, int], cell_m: float) -> np.ndarray:
    """(n, n) float64 lengths of :func:`shortest_paths`."""
    return shortest_paths(free, source, cell_m)[0]


def path_cells(before: np.ndarray, goal: tuple[int, int]) -> np.ndarray:
    """(P, 2) int (row, column) cells of the shortest path that ends at ``goal``, from the
    source on, out of :func:`shortest_paths`'s predecessors (the goal alone where no path
    leads to it)."""
    n = before.shape[1]
    cells = [goal[0] * n + goal[1]]
    while before.flat[cells[-1]] >= 0:
        cells.append(int(before.flat[cells[-1]]))
    flat = np.array(cells[::-1])
    return np.stack([flat // n, flat % n], axis=1)


def parts_on_path(cells: np.ndarray, rooms: np.ndarray, cell_m: float) -> int:
    """How many of the (R, 4) parts the (P, 2) path cells' centres pass through, each once."""
    xy = (cells[:, ::-1] + 0.5) * cell_m
    parts = part_of(xy.astype(np.float64), rooms)
    return len(set(parts[parts >= 0].tolist()))


def nearest_free(free: np.ndarray, xy: np.ndarray, cell_m: float) -> tuple[int, int]:
    """(row, column) of the free cell whose centre is nearest (2,) ``xy``."""
    rows, cols = np.nonzero(free)
    d = np.hypot((cols + 0.5) * cell_m - xy[0], (rows + 0.5) * cell_m - xy[1])
    k = int(np.argmin(d))
    return int(rows[k]), int(cols[k])


def segments_cross_box(
    origins: np.ndarray, end: np.ndarray, centre: np.ndarray, rotation: np.ndarray, half: np.ndarray
) -> np.ndarray:
    """(N,) bool: whether the segment from each of (N, 3) ``origins`` to (3,) ``end`` meets the
    box of (3,) ``centre``, (3, 3) ``rotation`` (local to world) and (3,) half-sizes ``half``
    (slab test in the box's frame)."""
    a = (origins - centre) @ rotation
    direction = (end - centre) @ rotation - a
    with np.errstate(divide="ignore", invalid="ignore"):
        t0 = (-half - a) / direction
        t1 = (half - a) / direction
    near, far = np.minimum(t0, t1), np.maximum(t0, t1)
    parallel = direction == 0
    inside = np.abs(a) <= half
    near = np.where(parallel, np.where(inside, -np.inf, np.inf), near)
    far = np.where(parallel, np.where(inside, np.inf, -np.inf), far)
    enter = np.maximum(near.max(axis=1), 0.0)
    leave = np.minimum(far.min(axis=1), 1.0)
    return enter <= leave


def view_area(
    layout,
    target: int,
    reachable: np.ndarray,
    cell_m: float,
    ring: tuple[float, float],
    eye_z: float,
) -> float:
    """m² of the (n, n) ``reachable`` cells whose centre is within ``ring`` (d_min, d_max) of
    target ``target`` in the plane and sees its centre from height ``eye_z`` past every other
    visible geom in use (:func:`segments_cross_box` on its bounding box; the invisible
    collision proxies of furniture do not block the camera)."""
    goal = layout.target_pos[target].astype(np.float64)
    rows, cols = np.nonzero(reachable)
    xy = np.stack([(cols + 0.5) * cell_m, (rows + 0.5) * cell_m], axis=1)
    d = np.hypot(*(xy - goal[:2]).T)
    near = (d >= ring[0]) & (d <= ring[1])
    eyes = np.column_stack([xy[near], np.full(int(near.sum()), eye_z)])
    seen = np.ones(len(eyes), bool)
    seen_by_camera = layout.geom_rgba[:, 3] > 0
    for i in np.flatnonzero(layout.active & seen_by_camera & (layout.geom_target != target)):
        half = local_extent(str(layout.geom_type[i]), layout.geom_size[i].astype(np.float64))
        rotation = quat_mat(layout.geom_quat[i].astype(np.float64))
        seen &= ~segments_cross_box(
            eyes, goal, layout.geom_pos[i].astype(np.float64), rotation, half
        )
    return float(seen.sum() * cell_m**2)


def reach(layout, clearance: float, cell_m: float, ring: tuple[float, float], eye_z: float) -> dict:
    """Start-to-target measures of one single-target layout: ``straight_m``, ``path_m`` (inf
    where no free path reaches the target), ``same_part``, ``parts`` (the parts of the
    building the shortest path passes through, inf where there is none) and ``view_m2``
    (:func:`view_area` over the cells a free path from the start reaches)."""
    (target,) = np.flatnonzero(layout.target_active)
    start = layout.start[0, :2].astype(np.float64)
    goal = layout.target_pos[target, :2].astype(np.float64)
    free = free_cells(colliding_boxes(layout), clearance, cell_m)
    lengths, before = shortest_paths(free, nearest_free(free, start, cell_m), cell_m)
    row, col = nearest_free(free, goal, cell_m)
    offset = np.hypot((col + 0.5) * cell_m - goal[0], (row + 0.5) * cell_m - goal[1])
    rooms = rooms_of(layout).astype(np.float64)
    start_part, goal_part = part_of(np.stack([start, goal]), rooms)
    reached = np.isfinite(lengths[row, col])
    return {
        "straight_m": float(np.hypot(*(goal - start))),
        "path_m": float(lengths[row, col] + offset),
        "same_part": bool(start_part == goal_part >= 0),
        "parts": parts_on_path(path_cells(before, (row, col)), rooms, cell_m)
        if reached
        else np.inf,
        "view_m2": view_area(layout, target, np.isfinite(lengths), cell_m, ring, eye_z),
    }


def band_names(edges: list[float], unit: str = "m") -> list[str]:
    """Labels of the bands the edges cut a measure into."""
    names = [f"< {edges[0]:g} {unit}"]
    names += [f"{a:g} to {b:g} {unit}" for a, b in zip(edges, edges[1:])]
    return names + [f">= {edges[-1]:g} {unit}"]


def run_measures(run, cell_m: float) -> dict[tuple, dict]:
    """:func:`reach` of each configuration (layout, target, start) of a run's trials.

    Raises:
      ValueError: the run's worlds hold more than one target each."""
    config = run.config
    family = family_of(config)
    clearance = config.robot.radius_m + config.nav.inflation_m
    ring = (config.sensor.d_min_m, config.sensor.d_max_m)
    measures = {}
    for key in sorted({_key(r) for r in run.rows}):
        layout = family.world(config, *key)
        targets = int(np.sum(layout.target_active))
        if targets != 1:
            raise ValueError(
                f"its worlds hold {targets} targets each; only runs of one target a trial "
                "(experiment 1's) have one start-to-target distance"
            )
        measures[key] = reach(layout, clearance, cell_m, ring, config.robot.camera_height_m)
    return measures


def banded(
    run, measures: dict[tuple, dict], name: str, edges: list[float], bands: list[str]
) -> list[str]:
    """Per method the found share of the trials whose configuration's measure ``name`` falls in
    each band between ``edges`` (a measure of inf in the last), headed ``bands``."""
    band_of = {k: int(np.searchsorted(edges, m[name], side="right")) for k, m in measures.items()}
    counts = [sum(b == i for b in band_of.values()) for i in range(len(bands))]
    rows = [["configurations", str(len(measures)), *map(str, counts)]]
    for method in run.methods:
        mine = [r for r in run.rows if r["method"] == method]
        if mine:
            cells = [_share([r for r in mine if band_of[_key(r)] == i]) for i in range(len(bands))]
            rows.append([method, _share(mine), *cells])
    return markdown_table(["method", "all", *bands], rows)


PART_BANDS = ["1 part", "2 parts", "3 parts", ">= 4 parts"]
"""The bands of the parts on the shortest path (no path counts in the last)."""

MEASURES = (("path_m", "path length"), ("parts", "parts on the path"), ("view_m2", "view area"))
"""The per-configuration measures the rank correlations take, with their names."""


def correlations(run, measures: dict[tuple, dict]) -> list[str]:
    """Per method Spearman's rank correlation over configurations of the found share with each
    of :data:`MEASURES` (two-sided p), where both vary."""
    keys = list(measures)
    rows = []
    for method in run.methods:
        found = {k: [] for k in keys}
        for r in run.rows:
            if r["method"] == method:
                found[_key(r)].append(bool(r["found"]))
        share = np.array([np.mean(found[k]) if found[k] else np.nan for k in keys])
        cells = [method]
        for name, _ in MEASURES:
            x = np.array([measures[k][name] for k in keys])
            ok = np.isfinite(share) & np.isfinite(x)
            if ok.sum() < 3 or np.ptp(share[ok]) == 0 or np.ptp(x[ok]) == 0:
                cells.append("-")
                continue
            rho, p = spearmanr(x[ok], share[ok])
            cells.append(f"{rho:+.2f} (p = {p:.2g})")
        rows.append(cells)
    return markdown_table(["method", *(f"ρ with {label}" for _, label in MEASURES)], rows)


def run_table(
    name: str, run, measures: dict[tuple, dict], edges: list[float], view_edges: list[float]
) -> list[str]:
    """The lines printed for one run: its configurations' spread, then per method the found
    share in all trials, in those whose target lay in the start's part, per band of path length
    and of view area, and the rank correlations of the configurations' found shares."""
    paths = np.array([m["path_m"] for m in measures.values()])
    finite = paths[np.isfinite(paths)]
    same = sum(m["same_part"] for m in measures.values())
    straight = np.median([m["straight_m"] for m in measures.values()])
    views = np.array([m["view_m2"] for m in measures.values()])
    lines = [
        f"## {name}",
        "",
        f"{len(measures)} configurations: start-to-target path {np.median(finite):.1f} m median "
        f"({np.min(finite):.1f} to {np.max(finite):.1f}), straight {straight:.1f} m median; "
        f"target in the start's part in {same}; no free path in {paths.size - finite.size}; "
        f"view area {np.median(views):.1f} m² median ({np.min(views):.1f} to {np.max(views):.1f}),"
        f" none in {int(np.sum(views == 0))}",
    ]
    lines += [
        f"- no free path: (layout, target, start) {k}"
        for k, m in measures.items()
        if not np.isfinite(m["path_m"])
    ]
    same_rows = [["configurations", str(same)]]
    for method in run.methods:
        mine = [r for r in run.rows if r["method"] == method and measures[_key(r)]["same_part"]]
        if any(r["method"] == method for r in run.rows):
            same_rows.append([method, _share(mine)])
    return [
        *lines,
        "",
        "By path length:",
        "",
        *banded(run, measures, "path_m", edges, band_names(edges, "m")),
        "",
        "Target in the start's part:",
        "",
        *markdown_table(["method", "found"], same_rows),
        "",
        "By parts on the shortest path:",
        "",
        *banded(run, measures, "parts", [1.5, 2.5, 3.5], PART_BANDS),
        "",
        "By view area:",
        "",
        *banded(run, measures, "view_m2", view_edges, band_names(view_edges, "m²")),
        "",
        "Over configurations:",
        "",
        *correlations(run, measures),
        "",
    ]


def _key(row: dict) -> tuple:
    return row["layout"], row["target"], row["start"]


def _share(rows: list[dict]) -> str:
    """'found of trials (percent)' of trial rows; '-' for none."""
    if not rows:
        return "-"
    found = sum(bool(r["found"]) for r in rows)
    return f"{found} of {len(rows)} ({100 * found / len(rows):.0f} %)"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("runs", nargs="+", type=Path, help="run folders")
    for option, default, measure in (
        ("--bands", [6.0, 10.0, 14.0], "the path length, metres"),
        ("--view-bands", [3.0, 6.0, 10.0], "the view area, square metres"),
    ):
        ap.add_argument(
            option,
            nargs="+",
            type=float,
            default=default,
            help=f"band edges of {measure}, increasing",
        )
    ap.add_argument("--cell", type=float, default=0.1, help="path grid cell, metres")
    ap.add_argument(
        "--starts", nargs="+", type=int, metavar="K", help="only the trials of these start draws"
    )
    args = ap.parse_args(argv)
    for option, edges in (("--bands", args.bands), ("--view-bands", args.view_bands)):
        if any(b <= 0 for b in edges) or any(b >= a for a, b in zip(edges[1:], edges)):
            ap.error(
                f"{option} {' '.join(f'{b:g}' for b in edges)}: must be positive and increasing"
            )
    if args.starts is not None and min(args.starts) < 0:
        ap.error(f"--starts {' '.join(map(str, args.starts))}: start draws are 0 or more")
    if not 0.02 <= args.cell <= 0.5:
        ap.error(f"--cell {args.cell:g}: must be from 0.02 to 0.5 metres")
    for path in args.runs:
        try:
            run = load_run(path)
            if args.starts is not None:
                rows = [r for r in run.rows if int(r["start"]) in args.starts]
                if not rows:
                    raise ValueError(f"no trials of start draws {args.starts}")
                run = dataclasses.replace(run, rows=rows)
            measures = run_measures(run, args.cell)
        except (ConfigError, ValueError) as err:
            print(f"target_reach.py: {path}: {err}", file=sys.stderr)
            return 2
        print("\n".join(run_table(str(path), run, measures, args.bands, args.view_bands)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
