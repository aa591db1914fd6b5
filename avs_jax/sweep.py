"""``avs-jax sweep``: one run per combination of varied config values, and a table across them.

A config's ``[sweep] vary`` (or ``--vary``) lists keys with TOML lists of values, for
example ``planner.horizon=[2, 3, 4]`` and ``planner.execute=[1, 2, 3, 4]``. Every
combination is an ordinary run in ``OUT/<variant>/`` (its ``config.toml`` has the values
applied and no sweep), so ``avs-jax report``, ``replay`` and ``run --resume`` work on it.
Combinations the config rejects as a whole (``planner.execute`` > ``planner.horizon``) are
skipped and listed; a value that no combination accepts is an error. After each variant,
``OUT/sweep.md`` and ``OUT/sweep.csv`` are rewritten with every finished variant: per
variant and method, trials, found share, actions and simulated search time (mean ± std \\
median), so a killed sweep keeps the table of what finished, and ``--resume`` goes on.
"""

from __future__ import annotations

import argparse
import csv
import io
import itertools
import re
import shlex
import sys
from dataclasses import dataclass
from pathlib import Path

from avs_jax.config import Config, ConfigError, load_config, sweep_axes, toml_value
from avs_jax.experiments import (
    check_out,
    mean_std_median,
    method_summaries,
    run_experiment,
    write_atomic,
)
from avs_jax.usage import add_overrides_option

SUMMARY_FIELDS = (
    "variant",
    "method",
    "trials",
    "found_share",
    "actions_mean",
    "actions_std",
    "actions_median",
    "sim_time_mean_s",
    "sim_time_std_s",
    "sim_time_median_s",
)


@dataclass(frozen=True)
class Variant:
    """One combination: its folder name, its ``section.key=value`` overrides and config."""

    name: str
    overrides: tuple[str, ...]
    config: Config


def _label(v) -> str:
    text = "+".join(map(str, v)) if isinstance(v, list) else str(v)
    return re.sub(r"[^A-Za-z0-9.+-]", "-", text)


def variants(
    path: str | Path, overrides: list[str], vary: list[str] | None = None
) -> tuple[list[Variant], list[tuple[str, str]]]:
    """The sweep's runs and the skipped combinations ((name, reason)).

    ``vary`` entries replace the config's ``sweep.vary`` entries of the same key and add the
    others. Raises ConfigError for a config without anything to vary, or a value that no
    combination accepts (with the reason the config gave).
    """
    base = load_config(path, overrides)
    entries = {f"{s}.{k}": e for e, (s, k, _) in zip(base.sweep.vary, sweep_axes(base.sweep.vary))}
    for e, (s, k, _) in zip(vary or [], sweep_axes(tuple(vary or ()))):
        entries[f"{s}.{k}"] = e
    axes = sweep_axes(tuple(entries.values()))
    if not axes:
        raise ConfigError(
            "sweep: nothing to vary; give [sweep] vary in the config or --vary SECTION.KEY=[...]"
        )
    short = [k for _, k, _ in axes]
    names = [k if short.count(k) == 1 else f"{s}.{k}" for s, k, _ in axes]
    runs, skipped, accepted, reasons = [], [], set(), {}
    for combo in itertools.product(*(range(len(v)) for _, _, v in axes)):
        sets = [f"{s}.{k}={toml_value(v[i])}" for (s, k, v), i in zip(axes, combo)]
        name = "_".join(f"{n}={_label(v[i])}" for n, (_, _, v), i in zip(names, axes, combo))
        try:
            config = load_config(path, [*overrides, *sets, "sweep.vary=[]"])
        except ConfigError as e:
            skipped.append((name, str(e)))
            for a, i in enumerate(combo):
                reasons.setdefault((a, i), str(e))
            continue
        accepted.update(enumerate(combo))
        runs.append(Variant(name, tuple(sets), config))
    for a, (s, k, values) in enumerate(axes):
        for i, v in enumerate(values):
            if (a, i) not in accepted:
                raise ConfigError(
                    f"sweep: {s}.{k} = {v!r} is accepted by no combination: {reasons[(a, i)]}"
                )
    return runs, skipped


def summary_rows(name: str, rows: list[dict]) -> list[dict]:
    """Per-method summary of one variant's trial rows (see :data:`SUMMARY_FIELDS`)."""
    return [{"variant": name, **entry} for entry in method_summaries(rows)]


def sweep_markdown(summary: list[dict], skipped: list[tuple[str, str]], command: str) -> str:
    """The sweep's table: one row per variant and method."""
    lines = [
        "# Sweep",
        "",
        f"Command: `{command}`" if command else "",
        "",
        "Actions and simulated search time over all trials (a truncated trial counts its",
        "actions up to the cap), as mean ± std \\ median.",
        "",
        "| variant | method | trials | found | actions | search time (s) |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for r in summary:
        lines.append(
            f"| {r['variant']} | {r['method']} | {r['trials']} | {100 * r['found_share']:.0f} % | "
            f"{mean_std_median(r, 'actions')} | {mean_std_median(r, 'sim_time', '_s')} |"
        )
    if skipped:
        lines += ["", "Skipped combinations (the config rejects them):", ""]
        lines += [f"- {name}: {reason}" for name, reason in skipped]
    return "\n".join(lines) + "\n"


def write_summary(out: Path, summary: list[dict], skipped, command: str) -> None:
    """Write ``sweep.md`` and ``sweep.csv`` (each replaced atomically)."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=SUMMARY_FIELDS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(summary)
    write_atomic(out / "sweep.csv", buf.getvalue())
    write_atomic(out / "sweep.md", sweep_markdown(summary, skipped, command))


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="avs-jax sweep",
        description="Run one experiment per combination of varied config values, and a table "
        "across them (OUT/<variant>/ runs, OUT/sweep.md, OUT/sweep.csv).",
    )
    p.add_argument("config", help="config file, as for avs-jax run")
    add_overrides_option(p)
    p.add_argument(
        "--vary",
        action="append",
        default=[],
        metavar="SECTION.KEY=[V1, V2]",
        help="vary a config value over a TOML list (repeatable; replaces the config's "
        "[sweep] vary entry of that key)",
    )
    p.add_argument("--out", default=None, help="output folder (default: runs/<config name>)")
    p.add_argument("--resume", action="store_true", help="continue the sweep in --out")
    p.add_argument("--quiet", action="store_true", help="no progress display")
    p.add_argument("--dry-run", action="store_true", help="list the variants and stop")
    return p


def main(argv: list[str]) -> int:
    """``avs-jax sweep``: see the module docstring."""
    args = _parser().parse_args(argv)
    runs, skipped = variants(args.config, args.overrides, args.vary)
    out = Path(args.out or Path("runs") / Path(args.config).stem)
    check_out(out)
    if out.exists() and any(out.iterdir()) and not args.resume:
        raise ConfigError(f"--out {out} is not empty; pass --resume or another --out")
    if args.resume and not out.is_dir():
        raise ConfigError(f"--resume: {out} does not exist; there is nothing to resume")
    for v in runs:
        print(f"avs-jax sweep: {v.name}: {' '.join(v.overrides)}", file=sys.stderr)
    for name, reason in skipped:
        print(f"avs-jax sweep: skipped {name}: {reason}", file=sys.stderr)
    if args.dry_run:
        return 0
    out.mkdir(parents=True, exist_ok=True)
    command = "avs-jax sweep " + shlex.join(a for a in argv if a not in ("--resume", "--quiet"))
    summary = []
    for v in runs:
        folder = out / v.name
        rows = run_experiment(
            v.config,
            folder,
            resume=args.resume and (folder / "config.toml").exists(),
            progress=not args.quiet,
            note=f"Variant {v.name} of: {command}\n",
        )
        summary += summary_rows(v.name, rows)
        write_summary(out, summary, skipped, command)
    print((out / "sweep.md").read_text())
    return 0
