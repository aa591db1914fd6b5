"""What a chunk checkpoint (:mod:`avs_jax.checkpoint`) costs: the file's size, and the
medians of saving the state of one chunk after its first observation and of loading it,
beside the median of one decision cycle of the same chunk, in one run.

A run saves every ``--checkpoint-s`` seconds (60 by default), so the share of a run spent
saving is about save / 60 s; the cycle time says how much of a chunk a checkpoint keeps.

    python bench/checkpoint_cost.py [configs/exp1_office_cpu.toml] [--repeats 5] [--set K=V]
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
from pathlib import Path

import jax

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import append_rows, device_description, median_seconds, print_table  # noqa: E402

from avs_jax.checkpoint import ChunkCheckpoint  # noqa: E402
from avs_jax.config import load_config  # noqa: E402
from avs_jax.experiments import Runner, chunk_trials, trial_grid, trial_key  # noqa: E402
from avs_jax.search import SearchEnv  # noqa: E402


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("config", nargs="?", default="configs/exp1_office_cpu.toml")
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="K=V")
    args = p.parse_args(argv)
    if args.repeats < 1:
        p.error(f"--repeats = {args.repeats}: must be >= 1")
    config = load_config(args.config, args.overrides)
    runner = Runner(config)
    chunk = chunk_trials(trial_grid(config), config.trials.chunk_size)[0]
    method = chunk[0].method
    batch = runner.batch(chunk)
    keys = jax.numpy.stack([trial_key(config.trials.seed, t) for t in chunk])
    search = runner.search_for(method)
    state = SearchEnv(search, batch, runner.params, method).reset(keys)
    jax.block_until_ready(state)

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "chunk_00000.state.npz"
        cp = ChunkCheckpoint(path, [t.trial_id for t in chunk], method, math.inf)
        save = median_seconds(lambda: cp.save(1, state), args.repeats)
        size_mb = path.stat().st_size / 1e6
        load = median_seconds(lambda: cp.load(state)[1], args.repeats)
    cycle = median_seconds(lambda: search.cycle_batch(batch, state, runner.params), args.repeats)

    device = device_description()
    size = f"{len(chunk)} worlds, {Path(args.config).name}"
    rows = [
        {"metric": "checkpoint file", "median": round(size_mb, 2), "unit": "MB"},
        {"metric": "checkpoint save", "median": round(save * 1e3, 1), "unit": "ms"},
        {"metric": "checkpoint load", "median": round(load * 1e3, 1), "unit": "ms"},
        {"metric": "decision cycle", "median": round(cycle * 1e3, 1), "unit": "ms"},
    ]
    rows = [
        {
            "bench": "checkpoint_cost",
            "device": device,
            "size": size,
            "repeats": args.repeats,
            "note": method,
            **r,
        }
        for r in rows
    ]
    print_table(f"chunk checkpoint ({size}, {method})", rows)
    append_rows(rows)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
