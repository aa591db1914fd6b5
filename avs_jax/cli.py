"""The ``avs-jax`` command: ``run`` a search experiment, ``config`` to show a resolved one,
``replay`` a trial; ``ica``, ``scene``, ``report`` and ``bench`` are handled by their own
modules (see :data:`SUBCOMMANDS`)."""

from __future__ import annotations

import argparse
import importlib
import sys
import time
from pathlib import Path

from avs_jax.config import ConfigError, dump_toml, load_config

SUBCOMMANDS = {
    "ica": ("avs_jax.attention.ica", "train or show the AIM ICA basis"),
    "scene": ("avs_jax.scene_tools", "draw a scene family's layout or print its statistics"),
    "report": ("avs_jax.report", "tables, statistics and figures of a finished run"),
    "bench": ("avs_jax.profiling", "profile a search step or run the planner study"),
}
"""Subcommands whose module has its own ``main(argv) -> int`` (imported only when used)."""


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="avs-jax", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)

    run = sub.add_parser("run", help="run a batch of search trials from a TOML config")
    run.add_argument("config", help="config file (or the name of a shipped one, e.g. smoke.toml)")
    run.add_argument(
        "--set",
        dest="overrides",
        action="append",
        default=[],
        metavar="SECTION.KEY=VALUE",
        help="override a config value (repeatable)",
    )
    run.add_argument("--out", default=None, help="output folder (default: runs/<config name>)")
    run.add_argument("--resume", action="store_true", help="continue a run in --out")
    run.add_argument("--quiet", action="store_true", help="no progress display")
    run.add_argument(
        "--devices",
        type=int,
        default=None,
        metavar="N",
        help="split each chunk's worlds over N local devices (default: all of them)",
    )
    run.add_argument(
        "--process-index",
        type=int,
        default=None,
        metavar="K",
        help="this process's index in a multi-process run (default: $JAX_PROCESS_ID); "
        "it runs the chunks i with i %% N == K into OUT/shard-K-of-N",
    )
    run.add_argument(
        "--process-count",
        type=int,
        default=None,
        metavar="N",
        help="number of processes of a multi-process run (default: $JAX_NUM_PROCESSES, or 1)",
    )
    run.add_argument(
        "--coordinator",
        default=None,
        metavar="HOST:PORT",
        help="initialise jax.distributed with process 0 at HOST:PORT; the process index and "
        "count then come from JAX (or a cluster environment it detects)",
    )

    for name, (_, help_text) in SUBCOMMANDS.items():
        sub.add_parser(name, help=f"{help_text} (see avs-jax {name} -h)", add_help=False)

    rep = sub.add_parser("replay", help="re-run one trial of a run and draw it step by step")
    rep.add_argument("run_dir", help="folder of a run (holds config.toml)")
    rep.add_argument("--trial", type=int, required=True, help="trial_id in trials.csv")
    rep.add_argument("--out", default=None, help="PNG file to write")
    rep.add_argument("--steps", type=int, default=6, help="columns (moments) in the figure")
    rep.add_argument(
        "--compare",
        action="store_true",
        help="one block per method of the run, on this trial's configuration and seed",
    )
    rep.add_argument("--video", default=None, help="MP4 file to write (one frame per step)")

    show = sub.add_parser("config", help="print the resolved config as TOML")
    show.add_argument("config")
    show.add_argument("--set", dest="overrides", action="append", default=[])
    return p


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if argv[:1] and argv[0] in SUBCOMMANDS:
        module = importlib.import_module(SUBCOMMANDS[argv[0]][0])
        return module.main(argv[1:])
    args = _parser().parse_args(argv)
    try:
        if args.command == "replay":
            from avs_jax.viz import replay

            for path in replay(
                args.run_dir, args.trial, args.out, args.steps, args.video, args.compare
            ):
                print(path)
            return 0
        config = load_config(args.config, args.overrides)
        if args.command == "config":
            print(dump_toml(config), end="")
            return 0
        from avs_jax import sharding
        from avs_jax.experiments import expected_trials, run_experiment, summarise

        k, n = sharding.resolve_processes(args.process_index, args.process_count, args.coordinator)
        mesh = sharding.world_mesh(args.devices)
        out = Path(args.out or Path("runs") / Path(args.config).stem)
        folder = sharding.shard_dir(out, k, n) if n > 1 else out
        share = f", process {k} of {n} (chunks i % {n} == {k})" if n > 1 else ""
        print(
            f"avs-jax run: {expected_trials(config)} trials{share} on "
            f"{sharding.mesh_size(mesh)} {mesh.devices.flat[0].platform} device(s) -> {folder}",
            file=sys.stderr,
        )
        started = time.perf_counter()
        rows = run_experiment(
            config, out, resume=args.resume, progress=not args.quiet, mesh=mesh, process=(k, n)
        )
    except ConfigError as e:
        print(f"avs-jax: error: {e}", file=sys.stderr)
        return 2
    print(summarise(rows))
    print(
        f"\n{len(rows)} trials in {folder / 'trials.csv'} "
        f"({time.perf_counter() - started:.1f} s wall)"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
