"""Chunked runs: an interrupted run resumed ends with every trial exactly once."""

import pytest

from avs_jax import experiments
from avs_jax.config import ConfigError, load_config
from avs_jax.experiments import expected_trials, read_csv, run_experiment

from .conftest import TINY


def small_config(*extra):
    return load_config(
        "paper.toml", TINY + ["trials.layouts=2", "trials.starts=2", "trials.seeds=4", *extra]
    )


def test_killed_run_resumes_with_every_trial_exactly_once(tmp_path, monkeypatch, runner):
    config = small_config()
    monkeypatch.setattr(experiments, "Runner", lambda c: runner)  # reuse compiled functions
    calls = {"n": 0}
    original = runner.run_trials

    def dies_in_the_third_chunk(trials, **kw):
        calls["n"] += 1
        if calls["n"] == 3:
            raise KeyboardInterrupt
        return original(trials, **kw)

    monkeypatch.setattr(runner, "run_trials", dies_in_the_third_chunk)
    with pytest.raises(KeyboardInterrupt):
        run_experiment(config, tmp_path, progress=False)
    partial = read_csv(tmp_path / "trials.csv")
    chunks = experiments.chunk_trials(experiments.trial_grid(config), 10)
    first_two = [chunks[i] for i in experiments.run_order(chunks)[:2]]
    assert [c[0].method for c in first_two] == ["NOSAL", "PRIOR"]  # methods take turns
    assert len(partial) == sum(len(c) for c in first_two) == 20
    paired = {(r["layout"], r["target"], r["start"], r["seed"]) for r in partial}
    assert len(paired) == 10  # both methods ran the same configurations and seeds
    (tmp_path / "chunks" / ".chunk_00002.csv.tmp123").write_text("torn write")

    with pytest.raises(ConfigError, match="already holds a run; pass --resume"):
        run_experiment(config, tmp_path, progress=False)
    with pytest.raises(ConfigError, match="made with another config"):
        run_experiment(small_config("sensor.sigma=0.5"), tmp_path, resume=True, progress=False)

    rows = run_experiment(config, tmp_path, resume=True, progress=False)
    ids = [r["trial_id"] for r in rows]
    assert len(rows) == expected_trials(config) == 32
    assert sorted(ids) == list(range(32)) and len(set(ids)) == 32
    assert read_csv(tmp_path / "trials.csv") == rows
    by_id = {r["trial_id"]: r for r in rows}
    assert [by_id[r["trial_id"]] for r in partial] == partial
    assert (tmp_path / "config.toml").read_text().startswith("[grid]")


def test_cli_rejects_bad_input_before_compiling(capsys, tmp_path):
    from avs_jax.cli import main

    def error_of(*overrides: str) -> str:
        sets = [x for o in overrides for x in ("--set", o)]
        assert main(["run", "smoke.toml", *sets, "--out", str(tmp_path / "run")]) == 2
        return capsys.readouterr().err

    assert "sensor.p_dmax = 2.0 is not allowed: must be <= 1.0" in error_of("sensor.p_dmax=2")
    assert "scene.scene_file = 'nope.xml': scene file not found" in error_of(
        "scene.scene_file=nope.xml"
    )
    assert "attention.basis = 'nope.npz': basis file nope.npz not found" in error_of(
        "trials.methods=['BU']", "attention.basis=nope.npz"
    )
    assert "camera.width = 16 is smaller than the AIM basis filters (21 x 21)" in error_of(
        "trials.methods=['BU']", "camera.width=16"
    )
    assert not (tmp_path / "run").exists()
