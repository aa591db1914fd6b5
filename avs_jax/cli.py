"""The ``avs-jax`` command: ``run`` a search experiment, ``config`` to show a resolved one,
``replay`` a trial; ``ica``, ``scene``, ``report`` and ``bench`` are handled by their own
modules (see :data:`SUBCOMMANDS`).

Every input error, of every subcommand, ends the command with one line on stderr,
``avs-jax COMMAND: error: MESSAGE``, and exit status 2, before any folder or file is made
(:func:`avs_jax.command_errors.error_line`).
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import io
import math
import shlex
import sys
import time
from pathlib import Path

from avs_jax import compile_cache
from avs_jax.command_errors import USER_ERRORS, failed
from avs_jax.config import Config, ConfigError, config_files, dump_toml, load_config
from avs_jax.usage import add_overrides_option

DESCRIPTION = (
    "Attention-based active visual search, vectorised in JAX and MuJoCo MJX. "
    "'run' runs a batch of search trials from a TOML config, 'config' prints a resolved "
    "config, 'replay' draws one trial of a run; 'ica', 'scene', 'report', 'bench' and "
    "'cache' have options of their own (avs-jax COMMAND -h). Compiled programs are kept in "
    "a persistent cache ('avs-jax cache' says where; AVS_JAX_COMPILE_CACHE=off turns it off)."
)
"""The top-level ``--help`` text (plain: argparse prints it as it is)."""

SUBCOMMANDS = {
    "ica": ("avs_jax.attention.ica", "train or show the AIM ICA basis"),
    "scene": ("avs_jax.scene_tools", "draw a scene family's layout or print its statistics"),
    "report": ("avs_jax.report", "tables, statistics and figures of a finished run"),
    "compare": ("avs_jax.compare", "paired tests of a run's methods, or against another run's"),
    "contrast": ("avs_jax.contrast", "whether a switch's effect differs between two settings"),
    "power": ("avs_jax.power", "how often compare's tests would reach a level with more seeds"),
    "merge": ("avs_jax.merge", "join runs of one config, made method by method, into one run"),
    "bench": ("avs_jax.profiling", "profile a search step or run the planner study"),
    "cache": ("avs_jax.compile_cache", "show or clear the persistent compilation cache"),
    "sweep": ("avs_jax.sweep", "one run per combination of varied config values, and a table"),
}
"""Subcommands whose module has its own ``main(argv) -> int`` (imported only when used)."""

COMPILING = ("run", "replay", "ica", "scene", "bench", "sweep")
"""Subcommands that compile JAX programs, with the persistent compilation cache
(:mod:`avs_jax.compile_cache`)."""

WARP_NOISE = ("Failed to import warp:", "Failed to import mujoco_warp:")
"""The starts of the lines ``mujoco.mjx`` prints on stdout at import when the optional Warp
backend is not installed. avs_jax never uses Warp; on stdout these lines would end up in
``avs-jax report DIR > table.md``."""


def import_mjx_quietly(module: str = "mujoco.mjx") -> None:
    """Import ``mujoco.mjx`` (or ``module``) without the :data:`WARP_NOISE` lines.

    ``mujoco.mjx.warp`` reports a missing ``warp`` package with ``print`` to stdout (not
    with :mod:`warnings`) when it is first imported. stdout alone is captured, for this one
    import only, and every captured line but those is written back, so nothing else is
    hidden; warnings and errors go to stderr and are left alone. Later imports of
    ``mujoco.mjx`` find the module loaded and print nothing.
    """
    if module in sys.modules:
        return
    captured = io.StringIO()
    try:
        with contextlib.redirect_stdout(captured):
            importlib.import_module(module)
    finally:
        for line in captured.getvalue().splitlines(keepends=True):
            if not line.startswith(WARP_NOISE):
                sys.stdout.write(line)


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="avs-jax", description=DESCRIPTION)
    sub = p.add_subparsers(dest="command", required=True)

    run = sub.add_parser(
        "run",
        help="run a batch of search trials from a TOML config",
        description="Run a batch of search trials from a TOML config into a run folder.",
    )
    run.add_argument(
        "config",
        help="config file; a bare name (smoke.toml) means the file in the working folder, "
        "else the shipped one; a path with a folder part must exist",
    )
    add_overrides_option(run)
    run.add_argument("--out", default=None, help="output folder (default: runs/<config name>)")
    run.add_argument(
        "--resume", action="store_true", help="continue the run in --out (which must exist)"
    )
    run.add_argument("--quiet", action="store_true", help="no progress display")
    run.add_argument(
        "--checkpoint-s",
        type=float,
        default=60.0,
        metavar="S",
        help="save the chunk in flight every S seconds of wall time, so that --resume goes on "
        "from there (default 60; 0: after every decision cycle; -1: never)",
    )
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
        "it runs one chunk of each round of N chunks of the run's order (each method's "
        "chunks dealt in turn to the processes), into OUT/shard-K-of-N",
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

    rep = sub.add_parser(
        "replay",
        help="re-run one trial of a run and draw it step by step",
        description="Re-run one trial of a run and draw it step by step (PNG and/or MP4).",
    )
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

    show = sub.add_parser(
        "config",
        help="print the resolved config as TOML",
        description="Print the resolved config as TOML, after comments naming its files.",
    )
    show.add_argument("config", help="config file (as for avs-jax run)")
    add_overrides_option(show)
    return p


def files_used(path: str, overrides: list[str], config: Config) -> list[tuple[str, str]]:
    """(what, which) of everything a run of ``path`` with ``overrides`` reads: the config
    file and its bases and the scene and robot files, as absolute paths, and the overrides.
    ConfigError if a scene file does not exist."""
    from avs_jax.world.families import scene_file
    from avs_jax.world.scene import resolve_scene_path

    files = config_files(path)
    used = [("config", str(files[0]))] + [("base", str(f)) for f in files[1:]]
    if overrides:
        used.append(("overrides", " ".join(f"--set {shlex.quote(o)}" for o in overrides)))
    used.append(("scene file", str(resolve_scene_path(scene_file(config), "scene.scene_file"))))
    robot = resolve_scene_path(config.scene.robot_file, "scene.robot_file")
    used.append(("robot file", str(robot)))
    return used


def _show(args: argparse.Namespace) -> int:
    config = load_config(args.config, args.overrides)
    used = files_used(args.config, args.overrides, config)
    print("".join(f"# {what}: {which}\n" for what, which in used), end="")
    print(dump_toml(config), end="")
    return 0


def _replay(args: argparse.Namespace) -> int:
    from avs_jax.viz import replay

    for path in replay(args.run_dir, args.trial, args.out, args.steps, args.video, args.compare):
        print(path)
    return 0


def _run(args: argparse.Namespace) -> int:
    every = args.checkpoint_s
    if not (math.isfinite(every) and (every >= 0 or every == -1)):
        raise ConfigError(
            f"--checkpoint-s = {every:g} is not allowed: seconds >= 0, or -1 for no checkpoints"
        )
    config = load_config(args.config, args.overrides)
    if config.sweep.vary:
        raise ConfigError(
            f"{args.config} varies {', '.join(config.sweep.vary)} ([sweep] vary): run it with "
            "avs-jax sweep, or pass --set 'sweep.vary=[]' for one run at the config's values"
        )
    used = files_used(args.config, args.overrides, config)
    from avs_jax import sharding
    from avs_jax.experiments import expected_trials, run_experiment, summarise

    k, n = sharding.resolve_processes(args.process_index, args.process_count, args.coordinator)
    mesh = sharding.make_world_mesh(args.devices)
    out = Path(args.out or Path("runs") / Path(args.config).stem)
    folder = sharding.shard_dir(out, k, n) if n > 1 else out

    def announce(mine: list[int], chunks: int) -> None:  # inputs checked, nothing written yet
        share = ""
        if n > 1:
            shown = ", ".join(map(str, mine[:6])) + (", ..." if len(mine) > 6 else "")
            share = f", process {k} of {n} ({len(mine)} of its {chunks} chunks: {shown})"
        print(
            f"avs-jax run: {expected_trials(config)} trials{share} on "
            f"{sharding.mesh_size(mesh)} {mesh.devices.flat[0].platform} device(s) -> {folder}"
            f"{' (resumed)' if args.resume else ''}\n"
            "avs-jax run: "
            + "; ".join(f"{what} {which}" for what, which in used if what != "overrides"),
            file=sys.stderr,
        )

    note = "Resolved by avs-jax run from:\n" + "".join(
        f"  {what}: {which}\n" for what, which in used
    )
    started = time.perf_counter()
    rows = run_experiment(
        config,
        out,
        resume=args.resume,
        progress=not args.quiet,
        mesh=mesh,
        process=(k, n),
        note=note,
        on_ready=announce,
        checkpoint_s=None if every == -1 else every,
    )
    print(summarise(rows))
    print(
        f"\n{len(rows)} trials in {folder / 'trials.csv'} "
        f"({time.perf_counter() - started:.1f} s wall)"
    )
    if config.trials.trace:
        print(f"per-cycle traces in {folder / 'chunks'}/trace_*.csv (avs_jax.trace.read_trace)")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Run the ``avs-jax`` command with ``argv`` (default ``sys.argv[1:]``); returns the exit
    status: 0, 2 for bad input (one ``avs-jax COMMAND: error: ...`` line on stderr), 130
    when interrupted."""
    argv = list(sys.argv[1:] if argv is None else argv)
    command = argv[0] if argv else ""
    if command in COMPILING or command in SUBCOMMANDS:
        import_mjx_quietly()
    if command in COMPILING:
        compile_cache.enable()
    try:
        if command in SUBCOMMANDS:
            module = importlib.import_module(SUBCOMMANDS[command][0])
            return module.main(argv[1:])
        args = _parser().parse_args(argv)
        if args.command == "replay":
            return _replay(args)
        if args.command == "config":
            return _show(args)
        return _run(args)
    except USER_ERRORS as e:
        return failed(command, e)
    except KeyboardInterrupt:
        kept = {"run": "chunks", "sweep": "chunks and variants"}
        done = (
            f"; the finished {kept[command]} are kept: continue with --resume"
            if command in kept
            else ""
        )
        print(f"\navs-jax {command}: interrupted{done}", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
