"""Scale-out: finished trials per second vs number of local devices the worlds are split over.

Weak scaling keeps ``--worlds-per-device`` worlds on each device (the batch grows with the
devices); strong scaling keeps ``--total`` worlds in the batch (padded up to a multiple of the
devices, as a run does). Each (devices, worlds) point compiles and runs one warm-up batch, then
times ``--repeats`` batches of the same trials to the end and reports the median. Efficiency is
trials/s per device relative to the smallest device count measured (1 if it is in the list):
1.0 is perfect scaling.

    python bench/scaling.py [--config smoke.toml] [--devices 1 2 4] [--worlds-per-device 8]
                            [--total 32] [--set trials.max_actions=20]

On CPU, ``XLA_FLAGS=--xla_force_host_platform_device_count=4`` makes 4 host devices; they
share the machine's cores, so this measures the sharding's overhead rather than a speed-up.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import jax  # noqa: E402
from common import append_rows, device_description  # noqa: E402

from avs_jax.config import load_config  # noqa: E402
from avs_jax.experiments import Runner, trial_grid  # noqa: E402
from avs_jax.sharding import check_devices, make_world_mesh, padded_size  # noqa: E402
from avs_jax.usage import add_overrides_option  # noqa: E402


def default_devices() -> list[int]:
    """1, 2, 4, ... up to the local device count, and the count itself."""
    count = jax.local_device_count()
    ns = [n for n in (2**i for i in range(count.bit_length())) if n <= count]
    return sorted(set(ns) | {count})


def time_batch(runner: Runner, trials: list, worlds: int, devices: int, repeats: int) -> float:
    """Median wall seconds of running ``trials`` as one batch of ``worlds`` worlds split over
    ``devices`` devices, after one warm-up (compiling) run; results are on the host when each
    run returns."""
    mesh = make_world_mesh(devices)
    runner.run_trials(trials, pad_to=worlds, mesh=mesh)
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        runner.run_trials(trials, pad_to=worlds, mesh=mesh)
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def efficiencies(points: list[dict]) -> list[float]:
    """(trials/s per device) / (that of the smallest device count) for each point."""
    base = min(points, key=lambda p: p["devices"])
    per_device = base["trials_per_s"] / base["devices"]
    return [p["trials_per_s"] / p["devices"] / per_device for p in points]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--config", default="smoke.toml")
    ap.add_argument("--devices", type=int, nargs="+", default=None, help="device counts")
    ap.add_argument("--worlds-per-device", type=int, default=8, help="weak scaling")
    ap.add_argument(
        "--total",
        type=int,
        default=None,
        help="strong scaling (default: the weak batch of the largest device count)",
    )
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--method", default="NOSAL")
    add_overrides_option(ap)
    args = ap.parse_args()
    devices = sorted(set(args.devices or default_devices()))
    for n in devices:
        check_devices(n)  # before any compile
    total = args.total or args.worlds_per_device * devices[-1]
    sizes = {n: (args.worlds_per_device * n, padded_size(total, total, n)) for n in devices}
    most = max(max(s) for s in sizes.values())
    config = load_config(
        args.config,
        args.overrides
        + [
            f"trials.layouts={most}",
            "trials.starts=1",
            "trials.seeds=1",
            "trials.targets=1",
            f"trials.methods=['{args.method}']",
            f"trials.chunk_size={most}",
        ],
    )
    runner = Runner(config)
    grid = trial_grid(config)
    note = (
        f"{args.config}, {args.method}, image {config.camera.width}x{config.camera.height}, "
        f"max {config.trials.max_actions} actions"
    )
    kinds = {  # kind: (trials, padded worlds) per device count, description
        "weak": ({n: (w, w) for n, (w, _) in sizes.items()}, f"{args.worlds_per_device}/device"),
        "strong": ({n: (total, w) for n, (_, w) in sizes.items()}, f"{total} in all"),
    }
    rows = []
    print(f"scaling on {device_description()}: {jax.local_device_count()} local devices, {note}")
    for kind, (shapes, what) in kinds.items():
        points = []
        for n in devices:
            count, worlds = shapes[n]
            trials = grid[:count]
            t = time_batch(runner, trials, worlds, n, args.repeats)
            points.append(
                dict(devices=n, worlds=worlds, trials=len(trials), trials_per_s=len(trials) / t)
            )
            print(
                f"  {kind} {n} device(s): {len(trials)} trials, {worlds} worlds, {t:.3f} s",
                flush=True,
            )
        print(f"\n{kind} scaling (worlds: {what})\n| devices | worlds | trials/s | efficiency |")
        print("| --- | --- | --- | --- |")
        for p, eff in zip(points, efficiencies(points)):
            print(f"| {p['devices']} | {p['worlds']} | {p['trials_per_s']:.3g} | {eff:.2f} |")
            for metric, value, unit in (
                (f"{kind} trials/s", p["trials_per_s"], "1/s"),
                (f"{kind} efficiency", eff, ""),
            ):
                rows.append(
                    dict(
                        bench="scaling",
                        device=device_description(),
                        metric=metric,
                        size=p["devices"],
                        median=value,
                        unit=unit,
                        repeats=args.repeats,
                        note=f"{p['worlds']} worlds ({kind}: {what}), {note}",
                    )
                )
    append_rows(rows)


if __name__ == "__main__":
    main()
