"""Where the searches went, part by part of the building, and where their belief pointed.

Reads a traced run (``trials.trace = true``; its ``chunks/trace_*.csv`` or a merged
``trace.csv``), rebuilds each trial's world (host only, nothing is compiled) and places the
robot and the belief's peak cell of every decision cycle in the layout's parts (the
rectangles the report counts as rooms entered). Per method it prints:

- the parts entered per trial (from ``trials.csv``'s ``rooms_entered``, which counts the
  whole driven trail) and the actions taken before the first decision made in another part
  (a search that never leaves counts all its actions);
- in how many decision cycles the belief's peak lay in the robot's own part, in a part the
  robot had not yet been in at a decision, or in no part;
- the targets in the start part: how many were found, the median action of their finds,
  and how many were found before the robot first decided outside the start part;
- the targets not found: how many lie in a part the robot never stood in at a decision and
  how many in a part it did; "unknown" where the trail entered a part between two decisions
  (``rooms_entered`` counts more parts than the decision poses show).

A peak only counts where the belief is piled somewhat: a cell holding at least
:data:`PEAKED` of the mass (a uniform belief over the 400 cells of the 20 m grid holds
0.0025 per cell). Usage: ``python bench/parts_visited.py RUN_DIR [--method BU]``.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from avs_jax.config import ConfigError
from avs_jax.report import load_run
from avs_jax.world.batch import rooms_of
from avs_jax.world.families import family_of

PEAKED = 0.01
"""Peak mass from which a decision's belief counts as pointing somewhere."""


def part_of(points: np.ndarray, rooms: np.ndarray) -> np.ndarray:
    """(P,) int index of the first of the (R, 4) rectangles (x0, y0, x1, y1) that holds each
    of the (P, 2) points, -1 for none; the same half-open test as the search's count."""
    x, y = points[:, 0, None], points[:, 1, None]
    inside = (x >= rooms[:, 0]) & (x < rooms[:, 2]) & (y >= rooms[:, 1]) & (y < rooms[:, 3])
    return np.where(inside.any(axis=1), np.argmax(inside, axis=1), -1)


def trial_parts(rooms: np.ndarray, trace: list[dict], peaked: float = PEAKED) -> dict:
    """Counts over one trial's trace rows (in cycle order): actions taken before the first
    decision outside the start part (all of them for a search that never leaves), the start
    part and the set of parts decided in (-1: none), and where the peak lay relative to the
    robot at each decision."""
    robot = part_of(np.array([[r["x"], r["y"]] for r in trace], np.float64), rooms)
    peak = part_of(np.array([[r["peak_x"], r["peak_y"]] for r in trace], np.float64), rooms)
    mass = np.array([r["belief_peak"] for r in trace], np.float64)
    left = np.flatnonzero((robot != robot[0]) & (robot >= 0))
    seen: set[int] = set()
    counts = {"peaked": 0, "own": 0, "unentered": 0, "none": 0}
    for part, peak_part, m in zip(robot, peak, mass):
        seen.add(int(part))
        if m < peaked:
            continue
        counts["peaked"] += 1
        if peak_part < 0:
            counts["none"] += 1
        elif peak_part == part:
            counts["own"] += 1
        elif int(peak_part) not in seen:
            counts["unentered"] += 1
    start_actions = int(trace[left[0]]["actions"]) if left.size else int(trace[-1]["actions"])
    return {
        "cycles": len(trace),
        "start_actions": start_actions,
        "start_part": int(robot[0]),
        "visited": seen,
    } | counts


def _targets(layout, rooms: np.ndarray, found_at: str) -> tuple[np.ndarray, np.ndarray]:
    """(part, found_at) of each active target: (A,) int each, found_at -1 where not found."""
    active = np.flatnonzero(layout.target_active)
    at = np.array([int(a) for a in found_at.split(";")], np.int64)[active]
    return part_of(layout.target_pos[active, :2].astype(np.float64), rooms), at


def missed_targets(layout, rooms: np.ndarray, found_at: str, trail_parts: set[int]) -> tuple:
    """(in a part never entered, in an entered part): the active targets not found."""
    where, at = _targets(layout, rooms, found_at)
    never = sum(1 for p in where[at < 0] if int(p) not in trail_parts)
    return never, int(np.sum(at < 0)) - never


def start_part_finds(layout, rooms: np.ndarray, found_at: str, start_part: int) -> np.ndarray:
    """(S,) int the actions at which each active target of the start part was found (-1:
    not found)."""
    where, at = _targets(layout, rooms, found_at)
    return at[where == start_part]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path, help="a traced run folder")
    ap.add_argument("--method", action="append", help="only these methods (repeatable)")
    args = ap.parse_args()

    try:
        run = load_run(args.run)
    except ConfigError as err:
        raise SystemExit(f"parts_visited.py: {err}") from None
    if run.trace is None:
        raise SystemExit(f"{args.run} holds no traces (run it with --set trials.trace=true)")
    if "peak_x" not in run.trace[0]:
        raise SystemExit(f"{args.run}'s traces have no belief peak (made by an earlier version)")
    traces: dict[int, list[dict]] = {}
    for r in sorted(run.trace, key=lambda r: (r["trial_id"], r["cycle"])):
        traces.setdefault(r["trial_id"], []).append(r)
    family = family_of(run.config)
    print(f"{args.run}: peaks count where the peak cell holds >= {PEAKED:.0%} of the belief")
    print(
        "method | trials | parts entered: mean | actions in the start part: median | decisions "
        "| peaked | peak in own part | peak in a part not yet entered | peak in no part "
        "| missed targets: in parts never entered / in entered parts / unknown "
        "| start-part targets found (of) | their find: median actions | found before leaving"
    )
    for method in run.methods:
        if args.method and method not in args.method:
            continue
        rows = [r for r in run.rows if r["method"] == method and r["trial_id"] in traces]
        if not rows:
            continue
        entries, never, entered, unknown = [], 0, 0, 0
        start_finds, before_leaving = [], 0
        for row in rows:
            lay = family.world(run.config, row["layout"], row["target"], row["start"])
            rooms = rooms_of(lay).astype(np.float64)
            parts = trial_parts(rooms, traces[row["trial_id"]])
            entries.append(parts)
            visited = parts["visited"]
            finds = start_part_finds(lay, rooms, str(row["found_at"]), parts["start_part"])
            start_finds.extend(finds.tolist())
            before_leaving += int(np.sum((finds >= 0) & (finds <= parts["start_actions"])))
            n, e = missed_targets(lay, rooms, str(row["found_at"]), visited)
            if len(visited - {-1}) < int(row["rooms_entered"]):
                unknown += n + e  # the trail entered a part between two decisions
            else:
                never, entered = never + n, entered + e
        total = {
            k: sum(e[k] for e in entries) for k in ("cycles", "peaked", "own", "unentered", "none")
        }
        peaked = max(total["peaked"], 1)
        print(
            f"{method} | {len(rows)} | {np.mean([int(r['rooms_entered']) for r in rows]):.2f} "
            f"| {np.median([e['start_actions'] for e in entries]):.0f} | {total['cycles']} "
            f"| {total['peaked']} | {total['own'] / peaked:.1%} "
            f"| {total['unentered'] / peaked:.1%} | {total['none'] / peaked:.1%} "
            f"| {never} / {entered} / {unknown} "
            f"| {sum(f >= 0 for f in start_finds)} ({len(start_finds)}) "
            f"| {np.median([f for f in start_finds if f >= 0] or [np.nan]):.0f} "
            f"| {before_leaving}"
        )


if __name__ == "__main__":
    main()
