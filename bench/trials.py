"""Whole-search throughput: finished trials per second vs number of worlds in one batch.

Each size runs one warm-up batch (compiles), then times ``--repeats`` batches of the same
trials to the end (all found or max actions) and reports the median. With ``--trace`` each
repeat also runs the same batch with the per-cycle trace recorded (``trials.trace``), right
after the untraced one, and both are reported side by side.

    python bench/trials.py [--config smoke.toml] [--worlds 8 32] [--set trials.max_actions=40]
        [--trace]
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
    ap.add_argument("--trace", action="store_true", help="also time runs with the trace on")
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
        modes = (False, True) if args.trace else (False,)
        times: dict[bool, list[float]] = {m: [] for m in modes}
        actions = 0
        for _ in range(args.repeats):
            for traced in modes:
                t = time.perf_counter()
                out = runner.run_trials(trials, trace=[] if traced else None)
                times[traced].append(time.perf_counter() - t)
                actions = sum(r["actions"] for r in out)
        for traced in modes:
            t = statistics.median(times[traced])
            note = (
                f"{args.config}, {args.method}, image {config.camera.width}x"
                f"{config.camera.height}, max {config.trials.max_actions} actions"
                + (", trace recorded" if traced else "")
            )
            for metric, value in (("trials/s", worlds / t), ("actions/s", actions / t)):
                rows.append(
                    dict(
                        bench="trials",
                        device=device_description(),
                        metric=metric,
                        size=worlds,
                        median=value,
                        unit="1/s",
                        repeats=args.repeats,
                        note=note,
                    )
                )
    print_table("trials", rows)
    append_rows(rows)


if __name__ == "__main__":
    main()
