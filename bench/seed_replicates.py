"""How much do a run's seeds replicate? Per method, the configurations (layout, target,
start) whose records are the same for every seed, and the distinct records among all.

A trial's seed enters only its PRNG key: the detection draws and, where the coarse plan
lattice has more plans than ``planner.seed_plans``, the lattice's sample (with the default
N = 3 and 8 headings it is scored whole). A search in which no draw could find a target then
repeats exactly for every seed, so its seeds add copies, not trials. A record here is
(actions, found_at, path length, stalls, final pose). Nothing is simulated or compiled.
Usage: ``python bench/seed_replicates.py RUN_DIR``.
"""

from __future__ import annotations

import argparse
import sys
from collections import defaultdict
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import markdown_table  # noqa: E402

from avs_jax.config import ConfigError  # noqa: E402
from avs_jax.report import CONFIGURATION_KEY, load_run  # noqa: E402

RECORD = ("actions", "found_at", "path_length_m", "stalls", "final_x", "final_y", "final_phi")


def replicates(rows: list[dict]) -> dict[str, dict]:
    """method -> ``configurations`` (with two or more seeds), ``identical`` (all seeds give
    one record), ``identical_unfound`` (of those, the ones never finding a target),
    ``trials`` and ``distinct`` (distinct records over the configurations)."""
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for r in rows:
        groups[(r["method"], *(r[k] for k in CONFIGURATION_KEY))].append(r)
    out: dict[str, dict] = {}
    for (method, *_), group in groups.items():
        if len(group) < 2:
            continue
        s = out.setdefault(
            method,
            {
                "configurations": 0,
                "identical": 0,
                "identical_unfound": 0,
                "trials": 0,
                "distinct": 0,
            },
        )
        records = {tuple(r[f] for f in RECORD) for r in group}
        s["configurations"] += 1
        s["trials"] += len(group)
        s["distinct"] += len(records)
        if len(records) == 1:
            s["identical"] += 1
            s["identical_unfound"] += int(not any(r["targets_found"] for r in group))
    return out


def to_markdown(summary: dict[str, dict]) -> str:
    head = [
        "method",
        "configurations",
        "identical for every seed (of them, no target found)",
        "trials",
        "distinct records",
    ]
    rows = [
        [
            method,
            str(s["configurations"]),
            f"{s['identical']} ({s['identical_unfound']})",
            str(s["trials"]),
            str(s["distinct"]),
        ]
        for method, s in summary.items()
    ]
    return "\n".join(markdown_table(head, rows))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir", type=Path)
    args = parser.parse_args(argv)
    try:
        summary = replicates(load_run(args.run_dir).rows)
    except ConfigError as e:
        parser.exit(2, f"seed_replicates: {e}\n")
    if not summary:
        parser.exit(2, f"seed_replicates: {args.run_dir}: no configuration has two seeds\n")
    print(to_markdown(summary))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
