"""When the targets of a multi-target search were found: REPRODUCTION.md's find-time tables.

Reads one run folder (``trials.csv``'s ``found_at``: the action at which each target was
found, -1 for never) and prints, per method, the median action of the first, second, ... find
over the searches that made that many, the median wait from the first find to the second over
the searches that found two, and how many searches missed each target. Nothing is simulated
or compiled. Usage: ``python bench/find_times.py RUN_DIR [--seeds FIRST LAST]``.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import add_seeds_option, in_seeds, markdown_table, seeds_of  # noqa: E402

from avs_jax.config import ConfigError  # noqa: E402
from avs_jax.report import load_run  # noqa: E402


def found_at_matrix(rows: list[dict]) -> np.ndarray:
    """Rows' ``found_at`` as an int64 array [trials, targets], -1 where never found.

    Raises ConfigError when the rows list different numbers of targets."""
    parsed = [[int(v) for v in str(r["found_at"]).split(";")] for r in rows]
    widths = {len(p) for p in parsed}
    if len(widths) > 1:
        raise ConfigError(f"found_at: rows list {sorted(widths)} targets; one count is allowed")
    return np.asarray(parsed, np.int64).reshape(len(parsed), -1)


def find_times(found_at: np.ndarray) -> dict:
    """The find-time summary of one method's searches.

    ``found_at``: int [trials, targets], -1 where never found. Returns ``kth_median``: list
    (float or None per k = 1..targets: the median k-th find over the searches with at least
    k finds), ``first_to_second``: the median gap of the searches with two finds (or None),
    ``missed``: list of int, the searches that never found each target, and ``searches``."""
    found = found_at >= 0
    ordered = np.sort(np.where(found, found_at, np.iinfo(np.int64).max), axis=1)
    counts = found.sum(axis=1)
    kth = []
    for k in range(found_at.shape[1]):
        made = counts > k
        kth.append(float(np.median(ordered[made, k])) if made.any() else None)
    two = counts >= 2
    gap = float(np.median(ordered[two, 1] - ordered[two, 0])) if two.any() else None
    return {
        "searches": int(found_at.shape[0]),
        "kth_median": kth,
        "first_to_second": gap,
        "missed": [int(m) for m in (~found).sum(axis=0)],
    }


def _cell(x: float | None) -> str:
    if x is None:
        return "-"
    return f"{x:g}"


def to_markdown(summaries: dict[str, dict]) -> str:
    """A Markdown table, one row per method, of :func:`find_times` summaries."""
    n = max(len(s["missed"]) for s in summaries.values())
    ordinals = [
        f"{k}{'st' if k == 1 else 'nd' if k == 2 else 'rd' if k == 3 else 'th'}"
        for k in range(1, n + 1)
    ]
    misses = " / ".join(str(h) for h in range(n))
    head = [
        "method",
        "searches",
        *ordinals,
        "first → second",
        f"searches that missed target {misses}",
    ]
    rows = []
    for method, s in summaries.items():
        cells = [method, str(s["searches"]), *(_cell(x) for x in s["kth_median"])]
        cells += [_cell(s["first_to_second"]), " / ".join(str(m) for m in s["missed"])]
        rows.append(cells)
    return "\n".join(markdown_table(head, rows))


def summarise_run(run_dir: str | Path, seeds: tuple[int, int] | None = None) -> dict[str, dict]:
    """method -> :func:`find_times` of a run folder's trials, those with a seed in the
    inclusive range ``seeds`` only when given. Raises ConfigError when no trial is left."""
    run = load_run(run_dir)
    rows = [r for r in run.rows if in_seeds(r, seeds)]
    if not rows:
        raise ConfigError(f"{run_dir}: no finished trial with a seed in {seeds}")
    out = {}
    for method in run.methods:
        mine = [r for r in rows if r["method"] == method]
        if mine:
            out[method] = find_times(found_at_matrix(mine))
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    add_seeds_option(parser)
    args = parser.parse_args(argv)
    seeds = seeds_of(args, parser)
    try:
        summaries = summarise_run(args.run_dir, seeds)
    except ConfigError as e:
        parser.exit(2, f"find_times: {e}\n")
    print(to_markdown(summaries))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
