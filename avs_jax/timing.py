"""Timing helpers shared by the step profiler, the planner study and ``bench/``: the device
description every timing is reported with, and the median of blocked runs."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from contextlib import nullcontext
from typing import Any

import jax


def device_description() -> str:
    """The default device, e.g. 'cpu (cpu)', 'cpu x2 (cpu)' or 'NVIDIA H100 80GB HBM3 (gpu)'."""
    d = jax.devices()[0]
    kind = getattr(d, "device_kind", d.platform)
    count = jax.device_count()
    return f"{kind}{f' x{count}' if count > 1 else ''} ({d.platform})"


def median_seconds(
    fn: Callable[[], Any], repeats: int, warmup: int = 1, name: str | None = None
) -> float:
    """Median wall seconds of ``repeats`` runs of ``fn()``, each blocked until its result is
    ready, after ``warmup`` untimed runs (which compile a jitted ``fn``). Each timed run is
    annotated ``name`` in a :func:`jax.profiler.trace` (when given)."""
    for _ in range(warmup):
        jax.block_until_ready(fn())
    times = []
    for _ in range(repeats):
        with jax.profiler.TraceAnnotation(name) if name else nullcontext():
            t = time.perf_counter()
            jax.block_until_ready(fn())
            times.append(time.perf_counter() - t)
    return statistics.median(times)
