"""Batch experiments: the trial grid, chunked and resumable runs, per-trial records.

A run expands ``layouts x targets x starts x methods x seeds`` into trials, groups them
by method into chunks of ``trials.chunk_size`` worlds, and runs each chunk as one batch,
taking the methods' chunks in turn (:func:`run_order`).
Every finished chunk is written atomically to ``OUT/chunks/`` and ``OUT/trials.csv`` is
rebuilt from all finished chunks, so a killed run loses at most the chunk in flight, and of
that only the cycles since its last checkpoint (:mod:`avs_jax.checkpoint`, every
``checkpoint_s`` seconds); ``resume=True`` skips the chunks already on disk and goes on with
a checkpointed chunk from its checkpoint. A trial's PRNG key depends only on the
run seed and the trial's identity, so a trial gives the same record in any chunk, batch
size or order.
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
import os
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import jax
import numpy as np

from avs_jax import provenance
from avs_jax.attention.saliency import (
    HostAim,
    check_camera_fits,
    load_attention_basis,
)
from avs_jax.attention.templates import target_histogram
from avs_jax.checkpoint import ChunkCheckpoint
from avs_jax.config import (
    MAX_TRIALS,
    Config,
    ConfigError,
    dump_toml,
    load_config,
    params_of,
    static_of,
)
from avs_jax.files import write_atomic
from avs_jax.methods import method_named
from avs_jax.search import Search, run_batch
from avs_jax.search_state import RECORD_FIELDS, records, wrapped_heading
from avs_jax.trace import TRACE_FIELDS, TraceRecorder
from avs_jax.world.batch import WorldBatch, make_batch
from avs_jax.world.families import check_trials, family_of, family_template
from avs_jax.world.layout import Layout, rng_of
from avs_jax.world.scene import SceneTemplate

ID_FIELDS = ("trial_id", "method", "layout", "target", "start", "seed")
CSV_FIELDS = ID_FIELDS + RECORD_FIELDS


@dataclass(frozen=True)
class Trial:
    """One search trial's identity."""

    trial_id: int
    method: str
    layout: int
    target: int
    start: int
    seed: int


def layout_range(config: Config) -> range:
    """The layout indices of a config's trial grid: ``first_layout`` onwards."""
    t = config.trials
    return range(t.first_layout, t.first_layout + t.layouts)


def start_range(config: Config) -> range:
    """The start indices of a config's trial grid: ``first_start`` onwards."""
    t = config.trials
    return range(t.first_start, t.first_start + t.starts)


def seed_range(config: Config) -> range:
    """The seed indices of a config's trial grid: ``first_seed`` onwards."""
    t = config.trials
    return range(t.first_seed, t.first_seed + t.seeds)


def trial_grid(config: Config) -> list[Trial]:
    """All trials, ids numbered in order: method-major (so chunks hold one method), then
    seed, layout, target, start (so a chunk of ``layouts x targets x starts`` trials holds
    every configuration once). ConfigError for a grid of more than
    :data:`~avs_jax.config.MAX_TRIALS` trials, before any is built."""
    t = config.trials
    if expected_trials(config) > MAX_TRIALS:
        raise ConfigError(
            f"the trial grid would hold {expected_trials(config):,} trials; "
            f"allowed: at most {MAX_TRIALS:,}"
        )
    trials = []
    for method in t.methods:
        for seed in seed_range(config):
            for layout in layout_range(config):
                for target in range(t.targets):
                    for start in start_range(config):
                        trials.append(Trial(len(trials), method, layout, target, start, seed))
    return trials


def trial_key(run_seed: int, trial: Trial) -> jax.Array:
    """The trial's PRNG key: run seed folded with (layout, target, start, seed).

    The method is not folded in, so methods are compared on common random numbers.
    """
    key = jax.random.key(run_seed)
    for value in (trial.layout, trial.target, trial.start, trial.seed):
        key = jax.random.fold_in(key, value)
    return key


START_TURN_STREAM = 1
"""Id of the random stream that draws a trial's start turn (``trials.start_turn_deg``)."""


def start_turn(config: Config, trial: Trial) -> float:
    """The trial's start-heading turn (rad): uniform in +-``trials.start_turn_deg``, drawn
    from the run seed and the trial's (layout, target, start, seed), so seeds of one
    configuration start alike but for their heading; exactly 0 when the option is 0."""
    t = config.trials
    if t.start_turn_deg == 0:
        return 0.0
    ids = (t.seed, START_TURN_STREAM, trial.layout, trial.target, trial.start, trial.seed)
    limit = np.deg2rad(t.start_turn_deg)
    return float(rng_of(*ids).uniform(-limit, limit))


def turned(layout: Layout, turn: float) -> Layout:
    """The layout with its (K, 3) start poses' headings turned by ``turn`` rad, wrapped to
    [-pi, pi). The robot's collision geom is a sphere, so a turned start stays free."""
    if turn == 0:
        return layout
    start = np.array(layout.start, np.float64)
    start[:, 2] = wrapped_heading(start[:, 2] + turn)
    return dataclasses.replace(layout, start=start.astype(np.float32))


def run_order(chunks: list[list[Trial]]) -> list[int]:
    """Chunk indices in the order a run takes them: the first chunk of every method, then
    the second of every method, and so on. A run stopped early then holds about as many
    trials of each method, on the same configurations and seeds (so they stay paired)."""
    taken: dict[str, int] = {}
    keyed = []
    for i, chunk in enumerate(chunks):
        rank = taken.get(chunk[0].method, 0)
        taken[chunk[0].method] = rank + 1
        keyed.append((rank, i))
    return [i for _, i in sorted(keyed)]


def chunk_trials(trials: list[Trial], size: int) -> list[list[Trial]]:
    """Consecutive chunks of at most ``size`` trials, never mixing methods."""
    chunks: list[list[Trial]] = []
    for trial in trials:
        if not chunks or len(chunks[-1]) == size or chunks[-1][0].method != trial.method:
            chunks.append([])
        chunks[-1].append(trial)
    return chunks


class Runner:
    """Builds worlds for trials and runs chunks; caches the template, layouts and compiles."""

    def __init__(self, config: Config):
        self.config = config
        self.static = static_of(config)
        self.params = params_of(config)
        self.family = family_of(config)
        check_trials(config)
        self.template: SceneTemplate = family_template(config)
        self._layouts: dict[tuple[int, int, int], Layout] = {}
        self._searches: dict[tuple, Search] = {}
        self._aim: HostAim | None = None
        self._hist: jax.Array | None = None
        for method in config.trials.methods:  # basis, camera and template checked up front
            self.search_for(method)
        self.search = self.search_for("NOSAL")

    def search_for(self, method: str) -> Search:
        """The (cached) search of a method; methods that attend alike share one."""
        m = method_named(method)
        if m.attention not in self._searches:
            aim = self._host_aim() if m.bottom_up else None
            hist = self._template_histogram() if m.top_down else None
            self._searches[m.attention] = Search(self.template, self.static, m, aim, hist)
        return self._searches[m.attention]

    def _host_aim(self) -> HostAim:
        if self._aim is None:
            a, c = self.config.attention, self.config.camera
            basis = load_attention_basis(a.basis)
            check_camera_fits(basis, c.width, c.height)
            self._aim = HostAim(basis, a.aim_bins, a.th_aim, a.workers)
        return self._aim

    def _template_histogram(self) -> jax.Array:
        """(K, bins, bins, bins) templates: one per target index where the family's targets
        differ (office), else one (K = 1), indexed by :func:`template_index`."""
        if self._hist is None:
            count = self.config.trials.targets if self.family.template_per_target else 1
            hists = []
            for k in range(count):
                lay = self.layout(0, k, 0)
                target = int(np.argmax(lay.target_active))
                hists.append(
                    target_histogram(
                        self.template, lay, self.static, target, self.family.template_label
                    )
                )
            self._hist = jax.numpy.stack(hists)
        return self._hist

    def template_index(self, trial: Trial) -> int:
        """Which of the :meth:`_template_histogram` templates a trial's world uses."""
        return trial.target if self.family.template_per_target else 0

    def layout(self, layout: int, target: int, start: int) -> Layout:
        """The (cached) world of a (layout, target, start) triple, its start pose included."""
        key = (layout, target, start)
        if key not in self._layouts:
            self._layouts[key] = self.family.world(self.config, layout, target, start)
        return self._layouts[key]

    def trial_world(self, trial: Trial) -> Layout:
        """The world a trial searches: its configuration's, the start heading turned by
        :func:`start_turn`."""
        lay = self.layout(trial.layout, trial.target, trial.start)
        return turned(lay, start_turn(self.config, trial))

    def batch(self, trials: list[Trial]) -> WorldBatch:
        """The batched worlds of these trials."""
        return make_batch(
            self.template,
            [self.trial_world(t) for t in trials],
            [0] * len(trials),
            [self.template_index(t) for t in trials],
        )

    def run_trials(
        self,
        trials: list[Trial],
        pad_to: int | None = None,
        on_cycle: Callable[[int, int], None] | None = None,
        mesh: jax.sharding.Mesh | None = None,
        trace: list[dict] | None = None,
        checkpoint: ChunkCheckpoint | None = None,
    ) -> list[dict]:
        """Run trials of one method as one batch, padded to ``pad_to`` (default: the chunk
        size) by repeating the last trial, so that every run of a trial uses the same
        compiled batch shape and so gives the same record.

        With a ``mesh`` (see :func:`avs_jax.sharding.make_world_mesh`) the batch is padded further
        to a multiple of its devices and its worlds are split over them. With a ``trace``
        list, the trials' per-cycle rows (:data:`~avs_jax.trace.TRACE_FIELDS`) are appended
        to it. With a ``checkpoint``, the chunk goes on from the checkpoint's state if its file
        exists, and its state is saved whenever the checkpoint is due (after a cycle)."""
        pad_to = pad_to or self.config.trials.chunk_size
        methods = {t.method for t in trials}
        if len(methods) != 1:
            raise ValueError(f"a batch runs one method, got {sorted(methods)}")
        from avs_jax import sharding

        size = sharding.padded_size(len(trials), pad_to, sharding.mesh_size(mesh))
        padded = trials + [trials[-1]] * (size - len(trials))
        batch = self.batch(padded)
        keys = jax.numpy.stack([trial_key(self.config.trials.seed, t) for t in padded])
        params = self.params
        if sharding.mesh_size(mesh) > 1:  # one device: exactly the unsplit batch
            batch, keys = sharding.shard_batch(batch, mesh), sharding.shard_worlds(keys, mesh)
            params = sharding.replicate(params, mesh)
        method = trials[0].method
        recorder = None
        if trace is not None:
            recorder = TraceRecorder(
                [t.trial_id for t in trials],
                np.asarray(batch.info.target_active),
                self.static.grid_side,
                self.static.cell_m,
                self.config.sensor.d_max_m,
            )
        search = self.search_for(method)
        on_state, resume_from = recorder, None
        if checkpoint is not None:
            on_state, resume_from = _checkpointed(checkpoint, recorder)
        final = run_batch(search, batch, keys, params, method, on_cycle, on_state, resume_from)
        if recorder is not None:
            trace += recorder.rows
        rec = records(final, batch.info)
        rows = []
        for i, trial in enumerate(trials):
            row = {f: getattr(trial, f) for f in ID_FIELDS}
            row.update({f: _plain(rec[f][i]) for f in RECORD_FIELDS})
            rows.append(row)
        return rows


def _checkpointed(checkpoint: ChunkCheckpoint, recorder: TraceRecorder | None):
    """run_batch's ``on_state`` and ``resume_from`` for a checkpointed chunk: the recorder
    (if any) books each cycle, then the state (with the recorder's rows) is saved when due."""

    def on_state(cycle: int, state) -> None:
        if recorder is not None:
            recorder(cycle, state)
        if cycle > 0 and checkpoint.due():
            checkpoint.save(cycle, state, {"trace": recorder.snapshot()} if recorder else None)

    def resume_from(like):
        loaded = checkpoint.load(like)
        if loaded is None:
            return None
        cycles, state, extra = loaded
        if recorder is not None:
            if "trace" not in extra:
                raise ConfigError(
                    f"{checkpoint.path} was saved by an untraced run, this one is traced; "
                    "delete it to run the chunk again from its start"
                )
            recorder.restore(extra["trace"])
        return cycles, state

    return on_state, resume_from


def _plain(v):
    if isinstance(v, np.generic):
        return v.item()
    return v


def rows_to_csv(rows: Iterable[dict], fields: Sequence[str] = CSV_FIELDS) -> str:
    """Trial rows as CSV text with the columns ``fields`` (default :data:`CSV_FIELDS`)."""
    buf = io.StringIO()
    writer = csv.DictWriter(buf, fieldnames=list(fields), lineterminator="\n")
    writer.writeheader()
    for row in rows:
        writer.writerow(row)
    return buf.getvalue()


def read_csv(path: Path) -> list[dict]:
    """Rows of a trials CSV with numbers and booleans parsed back (see :func:`read_rows`)."""
    return [row for _, row in read_rows(path)]


BOOLS = {"True": True, "False": False, "true": True, "false": False, "1": True, "0": False}


def read_rows(path: Path) -> list[tuple[int, dict]]:
    """(line number, row) of every row of a trials CSV, numbers and booleans parsed back.

    Raises:
      ConfigError naming the file and the line: a header without the columns of
      :data:`ID_FIELDS`, a row with fewer or more values than the header, or a value that
      does not parse as its column's type.
    """
    ints = {
        "trial_id",
        "layout",
        "target",
        "start",
        "seed",
        "actions",
        "targets_found",
        "error",
        "stalls",
        "unreachable",
        "rooms_entered",
    }
    floats = {"sim_time_s", "path_length_m", "planned_path_m", "final_x", "final_y", "final_phi"}
    bools = {"found", "truncated"}
    rows = []
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        missing = [k for k in ID_FIELDS if k not in (reader.fieldnames or ())]
        if missing:
            raise ConfigError(f"{path}: the header lacks the column(s) {', '.join(missing)}")
        for row in reader:
            where = f"{path}, line {reader.line_num}"
            if None in row or None in row.values():  # too many values, or too few
                extra = row.pop(None, None) or []
                got = sum(v is not None for v in row.values()) + len(extra)
                raise ConfigError(
                    f"{where}: {got} values where the header has {len(reader.fieldnames)}"
                )
            for k in row.keys() & (ints | floats | bools):
                row[k] = _parse(row[k], k, ints, floats, where)
            rows.append((reader.line_num, row))
    return rows


def _parse(text: str, column: str, ints: set, floats: set, where: str) -> int | float | bool:
    """A CSV cell as its column's type; ConfigError naming the line, column and value."""
    try:
        if column in ints:
            return int(text)
        if column in floats:
            return float(text)
        return BOOLS[text]
    except (KeyError, ValueError):
        kind = "an integer" if column in ints else "a number" if column in floats else "True/False"
        raise ConfigError(f"{where}: {column} = {text!r} is not {kind}") from None


def _chunk_path(out: Path, index: int) -> Path:
    return out / "chunks" / f"chunk_{index:05d}.csv"


def _state_path(out: Path, index: int) -> Path:
    return out / "chunks" / f"chunk_{index:05d}.state.npz"


def _trace_path(out: Path, index: int) -> Path:
    return out / "chunks" / f"trace_{index:05d}.csv"


def run_experiment(
    config: Config,
    out: str | Path,
    resume: bool = False,
    progress: bool = True,
    mesh: jax.sharding.Mesh | None = None,
    process: tuple[int, int] = (0, 1),
    note: str = "",
    on_ready: Callable[[list[int], int], None] | None = None,
    checkpoint_s: float | None = 60.0,
) -> list[dict]:
    """Run (or resume) the config's whole trial grid into ``out``; returns all rows.

    Everything is checked (the ``out`` folder, ``resume``, the scene, basis and templates)
    before any folder or file is made; a bad one raises ConfigError.

    Args:
      resume: continue a run in ``out`` made with the same config, skipping finished chunks;
        ConfigError if ``out`` holds no run.
      mesh: local devices to split each chunk's worlds over (see
        :func:`avs_jax.sharding.make_world_mesh`); None runs on JAX's default device.
      process: (k, n) with n > 1: run only process k's share of the chunks
        (:func:`avs_jax.sharding.process_chunks`), into the run folder
        ``out/shard-{k}-of-{n}`` (same config.toml text, chunks/ and trials.csv of its own
        trials), skipping a chunk that another shard folder of the run already holds;
        returns this process's rows. See :func:`merge_shards`.
      note: text written after the resolved config in ``config.toml``, each line made a
        TOML comment (which files the config came from, say); ignored by ``resume``.
      on_ready: called once everything is checked, before anything is written, with the
        chunk indices this process runs (all of them for one process) and the run's count of
        chunks.
      checkpoint_s: save the chunk in flight every this many seconds of wall time (after the
        cycle that passes it; 0: after every cycle), into ``chunks/chunk_NNNNN.state.npz``,
        deleted when the chunk finishes; None: no checkpoints (a resumed run still goes on
        from one it finds).
    """
    from avs_jax import sharding

    if checkpoint_s is not None and not (
        isinstance(checkpoint_s, int | float) and math.isfinite(checkpoint_s) and checkpoint_s >= 0
    ):
        raise ConfigError(
            f"checkpoint_s = {checkpoint_s!r} is not allowed: seconds >= 0, or None for none"
        )

    k, n = sharding.check_processes(*process)
    root = Path(out)
    check_out(root)
    out = _run_folder(root, k, n)
    check_out(out)
    resolved = dump_toml(config)
    config_file = out / "config.toml"
    if config_file.exists():
        if not resume:
            raise ConfigError(f"--out {out} already holds a run; pass --resume or another --out")
        if not same_config(config_file, config):
            raise ConfigError(
                f"--resume: {config_file} was made with another config; "
                "use the same config and overrides, or another --out"
            )
    elif resume and (n == 1 or not any(c == n for _, c in sharding.shard_dirs(root))):
        held = "does not exist" if not root.exists() else "holds no run (no config.toml)"
        raise ConfigError(f"--resume: {root} {held}; there is nothing to resume")
    runner = Runner(config)  # scene, basis and template errors surface before any output
    chunks = chunk_trials(trial_grid(config), config.trials.chunk_size)
    mine = sharding.process_chunks(run_order(chunks), [c[0].method for c in chunks], k, n)
    if on_ready is not None:
        on_ready(mine, len(chunks))
    comment = "".join(f"# {line}".rstrip() + "\n" for line in note.splitlines())
    try:
        (out / "chunks").mkdir(parents=True, exist_ok=True)
        write_atomic(config_file, resolved + ("\n" + comment if comment else ""))
    except OSError as e:
        raise ConfigError(f"--out {out}: cannot write there: {e.strerror}") from None
    finished = collect(out, len(chunks))
    rows = {r["trial_id"]: r for r in finished}
    elsewhere = _chunks_of_other_shards(root, k, n, len(chunks))
    todo = [i for i in mine if not _chunk_path(out, i).exists() and i not in elsewhere]
    total = len(rows) + sum(len(chunks[i]) for i in todo)
    made_in = {row["chunk"]: row for row in provenance.read(out)}
    env = provenance.environment() if todo else {}
    if todo:
        _say_other_environments(out, list(made_in.values()), env)
    started = time.perf_counter()
    ran_trials = 0
    for i in todo:
        chunk = chunks[i]

        def on_cycle(cycle: int, remaining: int, i=i, chunk=chunk) -> None:
            if progress and sys.stderr.isatty():
                print(
                    f"\r  chunk {i + 1}/{len(chunks)} ({chunk[0].method}): cycle {cycle}, "
                    f"{remaining} worlds searching   ",
                    end="",
                    file=sys.stderr,
                    flush=True,
                )

        trace = [] if config.trials.trace else None
        checkpoint = ChunkCheckpoint(
            _state_path(out, i),
            [t.trial_id for t in chunk],
            chunk[0].method,
            math.inf if checkpoint_s is None else checkpoint_s,
        )
        resumed = checkpoint.path.exists()
        if resumed:  # said even without progress: a log shows the resume
            print(f"  chunk {i + 1}/{len(chunks)}: from its checkpoint", file=sys.stderr)
        new = runner.run_trials(
            chunk,
            pad_to=config.trials.chunk_size,
            on_cycle=on_cycle,
            mesh=mesh,
            trace=trace,
            checkpoint=checkpoint,
        )
        if trace is not None:  # before the chunk file, whose presence marks the chunk done
            write_atomic(_trace_path(out, i), rows_to_csv(trace, TRACE_FIELDS))
        write_atomic(_chunk_path(out, i), rows_to_csv(new))
        made_in[str(i)] = provenance.chunk_row(i, chunk[0].method, len(chunk), resumed, env)
        write_atomic(
            out / provenance.FILE,
            rows_to_csv(sorted(made_in.values(), key=lambda r: int(r["chunk"])), provenance.FIELDS),
        )
        checkpoint.remove()
        rows.update((r["trial_id"], r) for r in new)
        write_atomic(out / "trials.csv", rows_to_csv(sorted(rows.values(), key=_trial_id)))
        ran_trials += len(chunk)
        if progress:
            elapsed = time.perf_counter() - started
            eta = elapsed / ran_trials * (total - len(rows))
            print(
                f"\r[{len(rows)}/{total} trials] chunk {i + 1}/{len(chunks)} "
                f"({chunk[0].method}) done, {elapsed:.1f} s elapsed, ~{eta:.0f} s left   ",
                file=sys.stderr,
                flush=True,
            )
    ordered = sorted(rows.values(), key=_trial_id)
    if not todo:
        write_atomic(out / "trials.csv", rows_to_csv(ordered))
    return ordered


def _say_other_environments(out: Path, made_in: list[dict[str, str]], env: dict[str, str]) -> None:
    """On stderr (even without progress), the environments other than ``env`` that the
    provenance rows ``made_in`` of ``out``'s finished chunks name, if any: the run's records
    will then come from more than one."""
    here = provenance.record_fields(env)
    others = [e for e in provenance.environments(made_in) if e[0] != here]
    if others:
        print(
            f"note: {out}'s finished chunks were made in another environment than this one "
            f"({provenance.describe(env)}), so the chunks run now need not repeat their "
            "records:",
            *provenance.listed(others, "  "),
            sep="\n",
            file=sys.stderr,
        )


def _chunks_of_other_shards(root: Path, k: int, n: int, n_chunks: int) -> set[int]:
    """The chunks that shard folders of ``root`` other than shard k of n have finished (none
    for n = 1): a run resumed after its shares changed runs none of them twice."""
    from avs_jax import sharding

    if n == 1:
        return set()
    return {
        i
        for (j, count), folder in sharding.shard_dirs(root).items()
        if count == n and j != k
        for i in range(n_chunks)
        if _chunk_path(folder, i).exists()
    }


def _trial_id(row: dict) -> int:
    return row["trial_id"]


def same_config(path: Path, config: Config) -> bool:
    """Whether the saved ``config.toml`` at ``path`` resolves to ``config``: compared as
    values, so a folder saved before a section with defaults was added still matches."""
    try:
        return load_config(path) == config
    except ConfigError:
        return False


def config_body(text: str) -> str:
    """A saved ``config.toml`` without its comment lines and trailing blank lines: the
    resolved config itself, as :func:`~avs_jax.config.dump_toml` wrote it."""
    kept = "".join(line for line in text.splitlines(keepends=True) if not line.startswith("#"))
    return kept.rstrip("\n") + "\n"


def check_out(out: Path) -> None:
    """ConfigError unless ``out`` is a folder, or can be made one, that can be written."""
    if out.exists() and not out.is_dir():
        raise ConfigError(f"--out {out} is a file, not a folder")
    existing = out
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent
    if not existing.is_dir():
        raise ConfigError(f"--out {out}: {existing} is a file, not a folder")
    if not os.access(existing, os.W_OK | os.X_OK):
        raise ConfigError(f"--out {out}: {existing} is not writable")


def _run_folder(out: Path, k: int, n: int) -> Path:
    """The folder process k of n writes into: ``out`` itself for n = 1, else its shard folder;
    refuses an ``out`` that holds the other kind of run, or shards of another process count."""
    from avs_jax import sharding

    shards = sharding.shard_dirs(out)
    if n == 1:
        if shards:
            raise ConfigError(
                f"--out {out} holds the shards of a multi-process run; use another --out"
            )
        return out
    if (out / "config.toml").exists():
        raise ConfigError(f"--out {out} holds a single-process run; use another --out")
    counts = sorted({c for _, c in shards} - {n})
    if counts:
        raise ConfigError(
            f"--out {out} holds the shards of a run with --process-count {counts[0]}, not {n}; "
            "use the same process count or another --out"
        )
    return sharding.shard_dir(out, k, n)


def merge_shards(out: Path) -> list[dict]:
    """The rows of a multi-process run in ``out``: every ``out/shard-{k}-of-{n}/trials.csv``
    (k = 0..n-1) read and merged, sorted by trial_id.

    A shard holds the rows its process has finished so far (like the trials.csv of a killed
    single-process run); every shard must exist.

    Raises:
      ConfigError: no shard folders; shards of different process counts; a shard (or its
        config.toml or trials.csv) missing; config.toml texts that differ between shards; a
        trial in two shards.
    """
    from avs_jax import sharding

    out = Path(out)
    shards = sharding.shard_dirs(out)
    if not shards:
        raise ConfigError(f"{out} holds no trials.csv and no shard-K-of-N folders")
    counts = sorted({c for _, c in shards})
    if len(counts) > 1:
        raise ConfigError(f"{out} mixes the shards of runs with {counts} processes")
    n = counts[0]
    extra = sorted(p.name for (k, _), p in shards.items() if k >= n)
    if extra:
        raise ConfigError(f"{out}: {', '.join(extra)} is not a shard of a {n}-process run")
    texts, rows, seen = {}, {}, {}
    for k in range(n):
        folder = sharding.shard_dir(out, k, n)
        for name in ("config.toml", "trials.csv"):
            if not (folder / name).exists():
                raise ConfigError(f"{out}: shard {k} of {n} is missing ({folder / name} not found)")
        texts[k] = config_body((folder / "config.toml").read_text())
        if texts[k] != texts[0]:
            raise ConfigError(
                f"{out}: {folder.name}/config.toml differs from shard-0-of-{n}/config.toml; "
                "the shards were made with different configs"
            )
        for line, row in read_rows(folder / "trials.csv"):
            i = row["trial_id"]
            if i in rows and seen[i][0] == k:
                raise ConfigError(
                    f"{out}: trial {i} is twice in {folder.name}/trials.csv "
                    f"(lines {seen[i][1]} and {line})"
                )
            if i in rows:
                raise ConfigError(f"{out}: trial {i} is in two shards")
            rows[i], seen[i] = row, (k, line)
    return sorted(rows.values(), key=_trial_id)


def collect(out: Path, n_chunks: int) -> list[dict]:
    """All rows of the finished chunks in ``out``, in trial-id order."""
    rows = []
    for i in range(n_chunks):
        path = _chunk_path(out, i)
        if path.exists():
            rows += read_csv(path)
    return sorted(rows, key=_trial_id)


def method_summaries(rows: list[dict]) -> list[dict]:
    """Per method, in order of first appearance: ``method``, ``trials``, ``found_share`` and
    the mean, std and median of its trials' actions (``actions_*``) and simulated search
    times (``sim_time_*_s``), all plain floats."""
    out = []
    for m in dict.fromkeys(r["method"] for r in rows):
        sel = [r for r in rows if r["method"] == m]
        entry = {"method": m, "trials": len(sel)}
        entry["found_share"] = float(np.mean([bool(r["found"]) for r in sel]))
        for name, column, unit in (("actions", "actions", ""), ("sim_time", "sim_time_s", "_s")):
            values = np.array([r[column] for r in sel], float)
            entry[f"{name}_mean{unit}"] = float(np.mean(values))
            entry[f"{name}_std{unit}"] = float(np.std(values))
            entry[f"{name}_median{unit}"] = float(np.median(values))
        out.append(entry)
    return out


def mean_std_median(entry: dict, name: str, unit: str = "") -> str:
    """``mean ± std \\ median`` of one quantity of a :func:`method_summaries` entry."""
    return (
        f"{entry[f'{name}_mean{unit}']:.2f} ± {entry[f'{name}_std{unit}']:.2f} \\ "
        f"{entry[f'{name}_median{unit}']:.1f}"
    )


def summarise(rows: list[dict]) -> str:
    """Per-method table: trials, found %, actions and simulated time as mean ± std \\ median."""
    lines = [
        "| method | trials | found % | actions | sim time (s) |",
        "| --- | --- | --- | --- | --- |",
    ]
    for e in method_summaries(rows):
        lines.append(
            f"| {e['method']} | {e['trials']} | {100.0 * e['found_share']:.0f} | "
            f"{mean_std_median(e, 'actions')} | {mean_std_median(e, 'sim_time', '_s')} |"
        )
    return "\n".join(lines)


def expected_trials(config: Config) -> int:
    """Number of trials in the config's grid."""
    t = config.trials
    return t.layouts * t.targets * t.starts * len(t.methods) * t.seeds
