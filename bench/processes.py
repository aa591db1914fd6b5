"""Throughput of one run split over P processes with chunks of C worlds, on one machine.

Experiment 1 on a GPU ran as four processes of 27-world chunks, later as two of 54
(``bench/gpu_exp1_seeds.sh``'s ``P`` and ``CHUNK_SIZE``); this says which layout finishes the
same trials sooner, side by side on one machine. Each layout ``PxC`` runs the config's trial
grid (after ``--set``) as P ``avs-jax run`` processes at once (``--process-index K
--process-count P``, ``trials.chunk_size = C``), each with ``XLA_PYTHON_CLIENT_MEM_FRACTION``
0.9 / P as ``gpu_shards.sh`` gives it, and times the wall from their start to the last one's
exit: process start, imports, loading the compiled programs, every chunk and writing the
rows, as a run pays them. All layouts share one compilation cache, and each runs once
untimed first (compiling into it), so the timed runs load what they compile; then
``--repeats`` rounds run the layouts in turn (the order rotated each round, so that drift on
a shared machine does not favour one) and the median wall per layout is reported, with
trials per second and the speed relative to the first layout. The device is the one the
runs' ``provenance.csv`` names; this process imports no JAX, so it holds no GPU memory.

    python bench/processes.py [--config exp1_office.toml] [--layouts 4x27 2x54]
        [--repeats 3] [--set 'trials.methods=["TD"]' --set trials.seeds=4
        --set trials.max_actions=40] [--no-append]

Rows go to ``bench/results.csv`` (bench ``processes``), unless ``--no-append``.
"""

from __future__ import annotations

import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import append_rows, markdown_table  # noqa: E402

from avs_jax.config import ConfigError, load_config  # noqa: E402
from avs_jax.experiments import expected_trials  # noqa: E402

Layout = tuple[int, int]
"""(processes, worlds per chunk)."""


def parse_layout(text: str) -> Layout:
    """``"PxC"`` as (P, C), both positive whole numbers; ValueError naming the text otherwise."""
    parts = text.lower().split("x")
    if len(parts) != 2 or not all(p.isdigit() and int(p) > 0 for p in parts):
        raise ValueError(
            f"--layouts {text!r}: a layout is PxC, P processes and C worlds a chunk, "
            "both positive whole numbers (e.g. 4x27)"
        )
    return int(parts[0]), int(parts[1])


def rotated(layouts: Sequence[Layout], round_index: int) -> list[Layout]:
    """The layouts in the order of one timed round: the list rotated by the round's index."""
    k = round_index % len(layouts)
    return [*layouts[k:], *layouts[:k]]


def process_commands(
    config: str, overrides: Sequence[str], layout: Layout, out: Path
) -> list[list[str]]:
    """The ``avs-jax run`` command of each of the layout's processes, writing under ``out``."""
    processes, chunk = layout
    sets = [a for o in [*overrides, f"trials.chunk_size={chunk}"] for a in ("--set", o)]
    return [
        [sys.executable, "-m", "avs_jax", "run", config, *sets, "--out", str(out), "--quiet"]
        + ["--checkpoint-s", "-1", "--process-index", str(k), "--process-count", str(processes)]
        for k in range(processes)
    ]


def run_processes(commands: list[list[str]], env: dict[str, str]) -> float:
    """Start every command at once, wait for all; their wall time in seconds.

    Raises RuntimeError with the failing command's output tail if any exits non-zero."""
    started = time.perf_counter()
    procs = [
        subprocess.Popen(c, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        for c in commands
    ]
    outputs = [p.communicate()[0] for p in procs]
    wall = time.perf_counter() - started
    for command, proc, output in zip(commands, procs, outputs, strict=True):
        if proc.returncode != 0:
            raise RuntimeError(
                f"{' '.join(command)} exited with {proc.returncode}:\n{output[-2000:]}"
            )
    return wall


def device_of(run: Path) -> str:
    """The ``backend: devices`` of the ``provenance.csv`` rows of every run under ``run``
    (a run folder, its shard folders, or a folder of runs), distinct values joined."""
    names = set()
    for path in sorted(run.rglob("provenance.csv")):
        with open(path, newline="") as f:
            names |= {f"{r['backend']}: {r['devices']}" for r in csv.DictReader(f)}
    return ", ".join(sorted(names)) or "unknown (no provenance.csv)"


def time_layouts(
    layouts: Sequence[Layout],
    repeats: int,
    run_layout: Callable[[Layout, str], float],
) -> dict[Layout, list[float]]:
    """Each layout once untimed (label ``warm-up``), then ``repeats`` rotated timed rounds.

    ``run_layout(layout, label)`` runs the layout and returns its wall time in seconds."""
    for layout in layouts:
        run_layout(layout, "warm-up")
    walls: dict[Layout, list[float]] = {layout: [] for layout in layouts}
    for r in range(repeats):
        for layout in rotated(layouts, r):
            walls[layout].append(run_layout(layout, f"round {r}"))
    return walls


def result_rows(
    walls: dict[Layout, list[float]], trials: int, device: str, config: str
) -> list[dict]:
    """Rows for ``bench/results.csv``: median wall and trials/s per layout."""
    rows = []
    for (processes, chunk), ws in walls.items():
        median = statistics.median(ws)
        note = f"{config}, {trials} trials, {processes} processes x {chunk}-world chunks"
        common = {"bench": "processes", "device": device, "repeats": len(ws), "note": note}
        rows.append({**common, "metric": "wall", "size": trials, "median": median, "unit": "s"})
        rows.append(
            {
                **common,
                "metric": "trials/s",
                "size": trials,
                "median": trials / median,
                "unit": "1/s",
            }
        )
    return rows


def table_lines(walls: dict[Layout, list[float]], trials: int) -> list[str]:
    """A Markdown table: per layout the median, min and max wall, trials/s and the speed-up."""
    first = statistics.median(next(iter(walls.values())))
    rows = []
    for (processes, chunk), ws in walls.items():
        median = statistics.median(ws)
        rows.append(
            [
                f"{processes} x {chunk}",
                f"{median:.1f}",
                f"{min(ws):.1f} to {max(ws):.1f}",
                f"{trials / median:.3f}",
                f"{first / median:.2f}",
            ]
        )
    head = ["processes x worlds a chunk", "median wall (s)", "range (s)", "trials/s", "speed-up"]
    return markdown_table(head, rows)


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--config", default="exp1_office.toml")
    parser.add_argument("--layouts", nargs="+", default=["4x27", "2x54"])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--set", action="append", default=[], dest="overrides")
    parser.add_argument("--no-append", action="store_true", help="do not write results.csv")
    args = parser.parse_args(argv)
    try:
        layouts = [parse_layout(t) for t in args.layouts]
    except ValueError as e:
        parser.error(str(e))
    if len(set(layouts)) != len(layouts):
        parser.error(f"--layouts {' '.join(args.layouts)}: a layout is given twice")
    if args.repeats < 1:
        parser.error(f"--repeats {args.repeats}: must be at least 1")
    try:
        config = load_config(args.config, args.overrides)
    except ConfigError as e:
        parser.error(str(e))
    trials = expected_trials(config)
    with tempfile.TemporaryDirectory(prefix="avs_processes_") as tmp:
        root = Path(tmp)

        def run_layout(layout: Layout, label: str) -> float:
            processes, chunk = layout
            out = root / f"{processes}x{chunk}_{label.replace(' ', '')}"
            env = {
                **os.environ,
                "AVS_JAX_COMPILE_CACHE": str(root / "cache"),
                "XLA_PYTHON_CLIENT_MEM_FRACTION": str(round(0.9 / processes, 3)),
            }
            wall = run_processes(process_commands(args.config, args.overrides, layout, out), env)
            print(f"{processes} x {chunk}, {label}: {wall:.1f} s", flush=True)
            return wall

        walls = time_layouts(layouts, args.repeats, run_layout)
        device = device_of(root)
    print(f"\n{trials} trials of {args.config} {' '.join(args.overrides)} on {device}\n")
    print("\n".join(table_lines(walls, trials)))
    if not args.no_append:
        append_rows(result_rows(walls, trials, device, args.config))


if __name__ == "__main__":
    main()
