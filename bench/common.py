"""Shared benchmark helpers: CSV rows and tables; the device description and median timing
are :mod:`avs_jax.timing`'s."""

from __future__ import annotations

import csv
import datetime
from pathlib import Path

from avs_jax.timing import device_description, median_seconds

__all__ = ["append_rows", "device_description", "median_seconds", "print_table"]

RESULTS = Path(__file__).resolve().parent / "results.csv"
COLUMNS = ("date", "bench", "device", "metric", "size", "median", "unit", "repeats", "note")


def append_rows(rows: list[dict], path: Path = RESULTS) -> None:
    """Append result rows (dicts with :data:`COLUMNS`) to the results CSV."""
    new = not path.exists()
    with open(path, "a", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        if new:
            w.writeheader()
        stamp = datetime.datetime.now(datetime.UTC).strftime("%Y-%m-%d %H:%M")
        for r in rows:
            w.writerow({"date": stamp, **r})


def print_table(title: str, rows: list[dict]) -> None:
    """A Markdown table of result rows."""
    print(f"\n{title} on {device_description()}")
    print("| metric | size | median | unit | note |\n| --- | --- | --- | --- | --- |")
    for r in rows:
        print(f"| {r['metric']} | {r['size']} | {r['median']:.4g} | {r['unit']} | {r['note']} |")
