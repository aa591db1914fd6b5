"""Shared benchmark helpers: device description, median timing, CSV rows."""

from __future__ import annotations

import csv
import datetime
import statistics
import time
from collections.abc import Callable
from pathlib import Path

import jax

RESULTS = Path(__file__).resolve().parent / "results.csv"
COLUMNS = ("date", "bench", "device", "metric", "size", "median", "unit", "repeats", "note")


def device_name() -> str:
    """e.g. 'cpu x2 (cpu)' or 'NVIDIA H100 80GB HBM3 (gpu)'."""
    d = jax.devices()[0]
    kind = getattr(d, "device_kind", d.platform)
    count = jax.device_count()
    return f"{kind}{f' x{count}' if count > 1 else ''} ({d.platform})"


def median_seconds(fn: Callable[[], object], repeats: int, warmup: int = 1) -> float:
    """Median wall seconds of ``fn()`` (results blocked until ready) after warm-up calls."""
    for _ in range(warmup):
        jax.block_until_ready(fn())
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        jax.block_until_ready(fn())
        times.append(time.perf_counter() - t)
    return statistics.median(times)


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
    print(f"\n{title} on {device_name()}")
    print("| metric | size | median | unit | note |\n| --- | --- | --- | --- | --- |")
    for r in rows:
        print(f"| {r['metric']} | {r['size']} | {r['median']:.4g} | {r['unit']} | {r['note']} |")
