"""Whole-search throughput: finished trials per second vs number of worlds in one batch.

Each size runs one warm-up batch (compiles), then times ``--repeats`` batches of the same
trials to the end (all found or max actions) and reports the median.

    python bench/trials.py [--config smoke.toml] [--worlds 8 32] [--set trials.max_actions=40]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import append_rows, device_description, print_table  # noqa: E402

from avs_jax.config import load_config  # noqa: E402
from avs_jax.experiments import Runner, trial_grid  # noqa: E402
from avs_jax.usage import add_overrides_option  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--config", default="smoke.toml")
    ap.add_argument("--worlds", type=int, nargs="+", default=[4, 16])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--method", default="NOSAL")
    add_overrides_option(ap)
    args = ap.parse_args()
    rows = []
    for worlds in args.worlds:
        config = load_config(
            args.config,
            args.overrides
            + [
                f"trials.layouts={worlds}",
                "trials.starts=1",
                "trials.seeds=1",
                "trials.targets=1",
                f"trials.methods=['{args.method}']",
                f"trials.chunk_size={worlds}",
            ],
        )
        runner = Runner(config)
        trials = trial_grid(config)
        runner.run_trials(trials)
        times, actions = [], 0
        for _ in range(args.repeats):
            t = time.perf_counter()
            out = runner.run_trials(trials)
            times.append(time.perf_counter() - t)
            actions = sum(r["actions"] for r in out)
        t = statistics.median(times)
        note = (
            f"{args.config}, {args.method}, image {config.camera.width}x"
            f"{config.camera.height}, max {config.trials.max_actions} actions"
        )
        rows.append(
            dict(
                bench="trials",
                device=device_description(),
                metric="trials/s",
                size=worlds,
                median=worlds / t,
                unit="1/s",
                repeats=args.repeats,
                note=note,
            )
        )
        rows.append(
            dict(
                bench="trials",
                device=device_description(),
                metric="actions/s",
                size=worlds,
                median=actions / t,
                unit="1/s",
                repeats=args.repeats,
                note=note,
            )
        )
    print_table("trials", rows)
    append_rows(rows)


if __name__ == "__main__":
    main()
