"""Check that the search, with navigation and the range cut-off switched off, still writes
the records the earlier (pre-stages) search wrote for ``configs/smoke.toml`` and for its TD
and BU variant (tests/data/legacy_records). Prints one line per run and exits 1 on a
difference. Minutes on a 2-core CPU:

    python bench/legacy_records.py [--out DIR]
"""

from __future__ import annotations

import argparse
import csv
import sys
import tempfile
from pathlib import Path

from avs_jax.config import load_config
from avs_jax.experiments import run_experiment

DATA = Path(__file__).resolve().parent.parent / "tests" / "data" / "legacy_records"
LEGACY = ["nav.enabled=false", "sensor.range_cutoff=false"]
RUNS = {
    "smoke.csv": [],
    "smoke_td_bu.csv": ['trials.methods=["TD","BU"]'],
}


def compare(earlier: Path, now: Path) -> list[str]:
    """The differing (trial, column) pairs of two trials.csv files, over the earlier columns."""
    with open(earlier, newline="") as f:
        old = list(csv.DictReader(f))
    with open(now, newline="") as f:
        new = list(csv.DictReader(f))
    if len(old) != len(new):
        return [f"{len(old)} rows before, {len(new)} now"]
    return [
        f"trial {o['trial_id']} {k}: {o[k]} -> {n[k]}"
        for o, n in zip(old, new)
        for k in o
        if o[k] != n.get(k)
    ]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", default=None, help="folder for the runs (default: a temporary one)")
    args = p.parse_args(argv)
    out = Path(args.out or tempfile.mkdtemp(prefix="legacy_records_"))
    failed = False
    for name, extra in RUNS.items():
        config = load_config("smoke.toml", LEGACY + extra)
        folder = out / name.removesuffix(".csv")
        run_experiment(config, folder, progress=False)
        diff = compare(DATA / name, folder / "trials.csv")
        failed |= bool(diff)
        print(f"{name}: {'identical' if not diff else f'{len(diff)} differences'}")
        for line in diff[:20]:
            print("  " + line)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
