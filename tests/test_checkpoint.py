"""Checkpoints inside a chunk: a chunk killed mid-run goes on from its last checkpoint and
ends with the records (and traces) of the run that was never killed; the refusals."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from avs_jax import experiments, provenance
from avs_jax.checkpoint import ChunkCheckpoint
from avs_jax.config import ConfigError, load_config
from avs_jax.experiments import chunk_trials, read_csv, rows_to_csv, run_experiment, trial_grid

from .conftest import TINY
from .test_cli_errors import fails

KILLED_AT = 4
"""The decision cycle at whose start the killed runs die (after 4 cycles, 8 actions)."""


class ChunkKilledError(Exception):
    pass


def dies_at(cycle: int, seen: list[int] | None = None):
    """An ``on_cycle`` callback that books each cycle in ``seen`` and raises at ``cycle``."""

    def on_cycle(c: int, remaining: int) -> None:
        if seen is not None:
            seen.append(c)
        if c == cycle:
            raise ChunkKilledError

    return on_cycle


@pytest.fixture(scope="module")
def chunk(tiny_config):
    """The tiny grid's first chunk (10 NOSAL trials)."""
    return chunk_trials(trial_grid(tiny_config), tiny_config.trials.chunk_size)[0]


@pytest.fixture(scope="module")
def straight(runner, chunk):
    """The chunk's records and trace, run without a stop, and the cycles it ran."""
    trace, seen = [], []
    rows = runner.run_trials(chunk, trace=trace, on_cycle=dies_at(-1, seen))
    return rows, trace, seen


def checkpoint_for(path, chunk, every_s: float) -> ChunkCheckpoint:
    return ChunkCheckpoint(path, [t.trial_id for t in chunk], chunk[0].method, every_s)


def test_a_chunk_killed_mid_run_ends_with_the_records_of_the_run_never_killed(
    runner, chunk, straight, tmp_path
):
    rows, trace, seen = straight
    assert len(seen) > KILLED_AT + 1  # the chunk runs on past the kill
    path = tmp_path / "chunk_00000.state.npz"
    saving = checkpoint_for(path, chunk, every_s=0)
    killed_trace = []
    with pytest.raises(ChunkKilledError):
        runner.run_trials(chunk, trace=killed_trace, on_cycle=dies_at(KILLED_AT), checkpoint=saving)
    assert saving.saves == KILLED_AT  # after cycles 1 to 4
    with np.load(path) as f:
        assert json.loads(str(f["meta"]))["cycles"] == KILLED_AT

    again, resumed_trace = [], []
    loading = checkpoint_for(path, chunk, every_s=math.inf)
    resumed = runner.run_trials(
        chunk, trace=resumed_trace, on_cycle=dies_at(-1, again), checkpoint=loading
    )
    assert again[0] == KILLED_AT  # it went on from the checkpoint, not from the start
    assert again == seen[KILLED_AT:]
    assert loading.saves == 0
    assert resumed == rows
    assert resumed_trace == trace


def test_a_checkpoint_due_by_the_clock_is_saved_and_none_before(runner, chunk, tmp_path):
    now = [0.0]
    path = tmp_path / "chunk.state.npz"
    cp = ChunkCheckpoint(path, [t.trial_id for t in chunk], "NOSAL", 10.0, clock=lambda: now[0])
    assert not cp.due()
    now[0] = 10.0
    assert cp.due()


def test_checkpoints_of_another_chunk_or_not_checkpoints_are_refused(
    runner, chunk, straight, tmp_path
):
    path = tmp_path / "chunk_00000.state.npz"
    with pytest.raises(ChunkKilledError):
        runner.run_trials(chunk, on_cycle=dies_at(2), checkpoint=checkpoint_for(path, chunk, 0))
    other = ChunkCheckpoint(path, [t.trial_id + 1 for t in chunk], "NOSAL", math.inf)
    with pytest.raises(ConfigError, match=r"not of this chunk's NOSAL trials \[1, 2"):
        runner.run_trials(chunk, checkpoint=other)
    with pytest.raises(ConfigError, match="saved by an untraced run"):
        runner.run_trials(chunk, trace=[], checkpoint=checkpoint_for(path, chunk, math.inf))
    whole = path.read_bytes()
    for torn in (whole[: len(whole) // 2], b"torn"):  # a cut copy; not a checkpoint at all
        path.write_bytes(torn)
        with pytest.raises(ConfigError, match="is not a chunk checkpoint"):
            runner.run_trials(chunk, checkpoint=checkpoint_for(path, chunk, math.inf))


def test_a_run_killed_mid_chunk_resumes_from_the_checkpoint_and_removes_it(
    tmp_path, monkeypatch, runner, capsys
):
    """``run_experiment`` end to end: the killed chunk's file is there after the kill, the
    resumed run's rows equal an unbroken run's, the resume is said even without progress
    (so a quiet run's log shows it), no checkpoint is left, and provenance.csv has a row per
    chunk, the resumed chunk's saying it went on from a checkpoint; a resume in another
    environment than the finished chunks' says so."""
    config = load_config(
        "paper.toml", TINY + ["trials.layouts=1", "trials.starts=2", "trials.seeds=1"]
    )
    chunks = chunk_trials(trial_grid(config), config.trials.chunk_size)
    assert len(chunks) >= 2
    monkeypatch.setattr(experiments, "Runner", lambda c: runner)
    whole = run_experiment(config, tmp_path / "whole", progress=False, checkpoint_s=None)
    assert not list((tmp_path / "whole" / "chunks").glob("*.npz"))

    original = runner.run_trials
    calls, resumed_cycles = {"n": 0}, []

    def second_chunk_dies(trials, **kw):
        calls["n"] += 1
        if calls["n"] == 2:
            kw["on_cycle"] = dies_at(2)
        if calls["n"] == 3:  # the second chunk again, resumed
            kw["on_cycle"] = dies_at(-1, resumed_cycles)
        return original(trials, **kw)

    monkeypatch.setattr(runner, "run_trials", second_chunk_dies)
    out = tmp_path / "killed"
    with pytest.raises(ChunkKilledError):
        run_experiment(config, out, progress=False, checkpoint_s=0)
    states = sorted(p.name for p in (out / "chunks").glob("*.npz"))
    second = experiments.run_order(chunks)[1]
    assert states == [f"chunk_{second:05d}.state.npz"]
    first = chunks[experiments.run_order(chunks)[0]]
    assert [r["trial_id"] for r in read_csv(out / "trials.csv")] == [t.trial_id for t in first]
    assert [int(r["chunk"]) for r in provenance.read(out)] == [experiments.run_order(chunks)[0]]

    # Made on another processor, by a version whose provenance.csv had no search_source.
    before_column = [f for f in provenance.FIELDS if f != "search_source"]
    made_elsewhere = [
        {**{f: r[f] for f in before_column}, "cpu_isa": "avx512f"} for r in provenance.read(out)
    ]
    (out / provenance.FILE).write_text(rows_to_csv(made_elsewhere, before_column))
    capsys.readouterr()
    rows = run_experiment(config, out, resume=True, progress=False, checkpoint_s=0)
    err = capsys.readouterr().err
    assert f"chunk {second + 1}/{len(chunks)}: from its checkpoint" in err
    assert "finished chunks were made in another environment than this one" in err
    assert "(avx512f): 1 chunk," in err
    assert resumed_cycles[0] == 2
    assert rows == whole
    assert read_csv(out / "trials.csv") == read_csv(tmp_path / "whole" / "trials.csv")
    assert not list((out / "chunks").glob("*.npz"))
    made_in = {int(r["chunk"]): r for r in provenance.read(out)}
    assert sorted(made_in) == list(range(len(chunks)))
    assert made_in[second]["from_checkpoint"] == "yes"
    first_index = experiments.run_order(chunks)[0]
    here = provenance.environment()["search_source"]
    assert {c: r["search_source"] for c, r in made_in.items()} == {
        c: "" if c == first_index else here for c in range(len(chunks))
    }
    assert {r["from_checkpoint"] for c, r in made_in.items() if c != second} == {"no"}
    assert {int(r["chunk"]): r["from_checkpoint"] for r in provenance.read(tmp_path / "whole")} == {
        c: "no" for c in range(len(chunks))
    }


@pytest.mark.parametrize("value", [-0.5, float("nan"), float("inf")])
def test_run_experiment_refuses_a_bad_checkpoint_interval(value, tmp_path, tiny_config):
    with pytest.raises(ConfigError, match="checkpoint_s = .* is not allowed: seconds >= 0"):
        run_experiment(tiny_config, tmp_path / "out", progress=False, checkpoint_s=value)
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("value", ["-2", "nan", "inf"])
def test_cli_refuses_a_bad_checkpoint_interval_before_compiling(
    value, capsys, tmp_path, monkeypatch
):
    monkeypatch.chdir(tmp_path)
    message = fails(capsys, ["run", "smoke.toml", "--checkpoint-s", value, "--out", "out"])
    assert message.startswith("--checkpoint-s = ")
    assert "seconds >= 0, or -1 for no checkpoints" in message
