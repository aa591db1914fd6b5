"""Per-decision traces: where each search was after every decision cycle.

With ``trials.trace = true`` a run writes, beside each chunk's records, one row per trial and
decision cycle (cycle 0 is the state after the first observation; cycle c > 0 the state after
the c-th plan's E executed actions) to ``OUT/chunks/trace_NNNNN.csv``. A trial's rows stop
at the cycle in which it ended, so its last row holds the totals of its ``trials.csv`` record.
Stall and unreachable counts are cumulative: a stall in cycle c happened during that cycle's
actions, and the robot stands near where it stalled at the cycle's pose.

:func:`read_trace` gathers the rows of a run folder (its shard folders included; a merged
run's ``trace.csv``, see :mod:`avs_jax.merge`).
"""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from avs_jax import belief as bel
from avs_jax.config import ConfigError
from avs_jax.search_state import SearchState, wrapped_heading

TRACE_FIELDS = (
    "trial_id",
    "cycle",
    "actions",
    "x",
    "y",
    "phi",
    "sim_time_s",
    "path_length_m",
    "stalls",
    "unreachable",
    "targets_found",
    "done",
    "belief_near",
    "belief_entropy",
    "belief_peak",
    "peak_x",
    "peak_y",
)
"""The trace's columns. x, y (m), phi (rad, in [-π, π)): the robot's pose; belief_near: the
belief mass of the cells whose centres lie within d_max of the robot (what one view could
still drain); belief_entropy: -Σ b ln b of the belief grid (nats); belief_peak: the largest
cell's mass, peak_x, peak_y (m) its centre (where the belief points). Traces written before
the last three columns existed read back without them."""

_INTS = {"trial_id", "cycle", "actions", "stalls", "unreachable", "targets_found"}
_BOOLS = {"done"}


class TraceRecorder:
    """Collects trace rows of the first ``len(trial_ids)`` worlds of a batch (the rest is
    padding) while each still searches.

    Args:
      trial_ids: the trial id of each real world, in batch order.
      target_active: (B, T) bool the batch's active targets (padding targets count as found
        only in ``done``, never in ``targets_found``).
      grid_side, cell_m: the belief grid.
      d_max: the detector's range (m).
    """

    def __init__(
        self,
        trial_ids: Sequence[int],
        target_active: np.ndarray,
        grid_side: int,
        cell_m: float,
        d_max: float,
    ):
        self.trial_ids = [int(t) for t in trial_ids]
        n = len(self.trial_ids)
        self.target_active = np.asarray(target_active, bool)[:n]
        self.centres = np.asarray(bel.cell_centres(grid_side, cell_m), np.float64)
        self.d_max = float(d_max)
        self.rows: list[dict] = []
        self._ended = np.zeros(n, bool)

    def __call__(self, cycle: int, state: SearchState) -> None:
        """Book ``state`` (batched) as the end of decision cycle ``cycle``."""
        n = len(self.trial_ids)
        p = state.progress

        def host(x, dtype=None) -> np.ndarray:  # the real worlds, copied off the device whole
            return np.asarray(x, dtype)[:n]

        pose = host(state.data.qpos, np.float64)[:, :3]
        b = host(state.belief.belief, np.float64)
        near = np.hypot(*(self.centres[None] - pose[:, None, :2]).transpose(2, 0, 1))
        belief_near = np.sum(np.where(near <= self.d_max, b, 0.0), axis=1)
        entropy = -np.sum(np.where(b > 0, b * np.log(np.where(b > 0, b, 1.0)), 0.0), axis=1)
        peak = np.argmax(b, axis=1)
        found = np.sum(host(p.found) & self.target_active, axis=1)
        done = host(p.done)
        columns = {
            "actions": host(p.actions),
            "sim_time_s": host(p.sim_time_s, np.float64),
            "path_length_m": host(p.path_length_m, np.float64),
            "stalls": host(p.stalls),
            "unreachable": host(p.unreachable),
        }
        phi = wrapped_heading(pose[:, 2])
        for i in np.flatnonzero(~self._ended):
            self.rows.append(
                {
                    "trial_id": self.trial_ids[i],
                    "cycle": int(cycle),
                    "actions": int(columns["actions"][i]),
                    "x": round(float(pose[i, 0]), 4),
                    "y": round(float(pose[i, 1]), 4),
                    "phi": round(float(phi[i]), 4),
                    "sim_time_s": round(float(columns["sim_time_s"][i]), 3),
                    "path_length_m": round(float(columns["path_length_m"][i]), 4),
                    "stalls": int(columns["stalls"][i]),
                    "unreachable": int(columns["unreachable"][i]),
                    "targets_found": int(found[i]),
                    "done": bool(done[i]),
                    "belief_near": float(f"{belief_near[i]:.6g}"),
                    "belief_entropy": round(float(entropy[i]), 5),
                    "belief_peak": float(f"{b[i, peak[i]]:.6g}"),
                    "peak_x": round(float(self.centres[peak[i], 0]), 4),
                    "peak_y": round(float(self.centres[peak[i], 1]), 4),
                }
            )
        self._ended |= done

    def snapshot(self) -> dict:
        """The rows so far and which worlds have ended, as JSON-able values (for a chunk's
        checkpoint, :mod:`avs_jax.checkpoint`)."""
        return {"rows": self.rows, "ended": self._ended.tolist()}

    def restore(self, snapshot: dict) -> None:
        """Go on from a :meth:`snapshot`."""
        self.rows = [dict(r) for r in snapshot["rows"]]
        self._ended = np.asarray(snapshot["ended"], bool)


def trace_files(run: str | Path) -> list[Path]:
    """The trace files of a run folder (``trace.csv`` of a merged run, ``chunks/trace_*.csv``)
    and of its shard folders, in path order."""
    root = Path(run)
    merged = [root / "trace.csv"] if (root / "trace.csv").is_file() else []
    return (
        merged
        + sorted(root.glob("chunks/trace_*.csv"))
        + sorted(root.glob("shard-*-of-*/chunks/trace_*.csv"))
    )


def read_trace(run: str | Path) -> list[dict]:
    """Every trace row of a run (see :data:`TRACE_FIELDS`), typed, ordered by trial and cycle.

    Raises:
      FileNotFoundError naming the folder if it holds no trace (a run without
      ``trials.trace = true``).
      ConfigError naming the file and line of a row that does not parse.
    """
    files = trace_files(run)
    if not files:
        raise FileNotFoundError(
            f"{run}: no chunks/trace_*.csv; the run was made without trials.trace = true"
        )
    rows = []
    for path in files:
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            for row in reader:
                try:
                    rows.append({k: _typed(k, v) for k, v in row.items()})
                except (KeyError, TypeError, ValueError):
                    raise ConfigError(
                        f"{path}, line {reader.line_num}: not a trace row "
                        f"(columns {', '.join(TRACE_FIELDS)}): {row}"
                    ) from None
    return sorted(rows, key=lambda r: (r["trial_id"], r["cycle"]))


def _typed(column: str, text: str) -> int | float | bool:
    if column in _INTS:
        return int(text)
    if column in _BOOLS:
        return {"True": True, "False": False}[text]
    return float(text)


NEAR_EMPTY = 0.01
"""belief_near below this (1 % of the belief within d_max) counts as nothing left in reach."""
STOOD_M = 0.5
"""A decision cycle that moved the robot's centre less than this counts as standing."""


def decision_summary(trace: list[dict], methods: dict[int, str]) -> dict[str, dict]:
    """Per method, how its decisions were placed: for each decision (a traced cycle c > 0,
    planned from the state of cycle c - 1), the belief within d_max when it was planned and
    how far its cycle moved the robot.

    Args:
      trace: rows of :func:`read_trace`.
      methods: trial id -> method, for the trials to count (others are ignored).

    Returns:
      {method: {"trials", "decisions", "near_median", "near_empty_pct", "stood_pct",
      "stood_near_empty_pct", "stalled_decisions"}}; percentages of decisions, NaN where a
      method has none. ``stood_near_empty_pct``: decisions taken with < 1 % of the belief in
      reach that then moved the robot < 0.5 m (the robot staying where nothing is left).
    """
    by_trial: dict[int, list[dict]] = {}
    for r in trace:
        if r["trial_id"] in methods:
            by_trial.setdefault(r["trial_id"], []).append(r)
    per_method: dict[str, dict[str, list]] = {}
    for tid, rows in by_trial.items():
        acc = per_method.setdefault(
            methods[tid], {"trials": [], "near": [], "moved": [], "stalled": []}
        )
        acc["trials"].append(tid)
        rows = sorted(rows, key=lambda r: r["cycle"])
        for before, after in zip(rows, rows[1:]):
            acc["near"].append(before["belief_near"])
            acc["moved"].append(np.hypot(after["x"] - before["x"], after["y"] - before["y"]))
            acc["stalled"].append(after["stalls"] > before["stalls"])
    out = {}
    for m, acc in per_method.items():
        near, moved = np.asarray(acc["near"]), np.asarray(acc["moved"])
        n = len(near)
        pct = (lambda mask: 100.0 * float(np.mean(mask))) if n else (lambda mask: float("nan"))
        out[m] = {
            "trials": len(acc["trials"]),
            "decisions": n,
            "near_median": float(np.median(near)) if n else float("nan"),
            "near_empty_pct": pct(near < NEAR_EMPTY),
            "stood_pct": pct(moved < STOOD_M),
            "stood_near_empty_pct": pct((near < NEAR_EMPTY) & (moved < STOOD_M)),
            "stalled_decisions": int(np.sum(acc["stalled"])),
        }
    return out


def reach_curves(trace: list[dict], methods: dict[int, str]) -> dict[str, np.ndarray]:
    """Per method, the belief in reach over the decisions: a (C, 5) float64 array of rows
    (cycle, median, 25th and 75th percentile of ``belief_near`` over the trials still
    searching at that cycle, their count), for the trials in ``methods`` (trial id -> method).
    """
    values: dict[str, dict[int, list[float]]] = {}
    for r in trace:
        if r["trial_id"] in methods:
            per = values.setdefault(methods[r["trial_id"]], {})
            per.setdefault(r["cycle"], []).append(r["belief_near"])
    out = {}
    for m, per in values.items():
        rows = []
        for c in sorted(per):
            v = np.asarray(per[c], np.float64)
            rows.append([c, np.median(v), *np.percentile(v, [25, 75]), v.size])
        out[m] = np.asarray(rows, np.float64)
    return out
