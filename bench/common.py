"""Shared benchmark helpers: CSV rows and tables; the device description and median timing
are :mod:`avs_jax.timing`'s."""

from __future__ import annotations

import argparse
import csv
import datetime
from pathlib import Path

from avs_jax.timing import device_description, median_seconds

__all__ = [
    "add_seeds_option",
    "append_rows",
    "device_description",
    "in_seeds",
    "markdown_table",
    "median_seconds",
    "print_table",
    "seeds_of",
]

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


def add_seeds_option(parser: argparse.ArgumentParser) -> None:
    """``--seeds FIRST LAST``: only the trials with a seed in that inclusive range."""
    parser.add_argument(
        "--seeds",
        nargs=2,
        type=int,
        metavar=("FIRST", "LAST"),
        help="only the trials with a seed from FIRST to LAST (inclusive)",
    )


def seeds_of(args: argparse.Namespace, parser: argparse.ArgumentParser) -> tuple[int, int] | None:
    """The parsed ``--seeds`` range, or None; a parser error when FIRST > LAST."""
    if args.seeds is None:
        return None
    first, last = args.seeds
    if first > last:
        parser.error(f"--seeds {first} {last}: FIRST must be <= LAST")
    return first, last


def in_seeds(row: dict, seeds: tuple[int, int] | None) -> bool:
    """Whether a trial row's seed lies in ``seeds`` (always, for None)."""
    return seeds is None or seeds[0] <= int(row["seed"]) <= seeds[1]


def markdown_table(head: list[str], rows: list[list[str]]) -> list[str]:
    """The lines of a Markdown table: ``head``, its rule, then one line per row of cells."""
    return [
        "| " + " | ".join(head) + " |",
        "| " + " | ".join("---" for _ in head) + " |",
        *("| " + " | ".join(cells) + " |" for cells in rows),
    ]
