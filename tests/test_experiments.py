"""Chunked runs: an interrupted run resumed ends with every trial exactly once."""

import numpy as np
import pytest

from avs_jax import experiments, provenance
from avs_jax.config import ConfigError, load_config
from avs_jax.experiments import expected_trials, read_csv, run_experiment

from .conftest import TINY


def small_config(*extra):
    return load_config(
        "paper.toml", TINY + ["trials.layouts=2", "trials.starts=2", "trials.seeds=4", *extra]
    )


def test_killed_run_resumes_with_every_trial_exactly_once(tmp_path, monkeypatch, runner, capsys):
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

    assert [r["chunk"] for r in provenance.read(tmp_path)] == [str(i) for i in (0, 2)]
    capsys.readouterr()
    rows = run_experiment(config, tmp_path, resume=True, progress=False)
    assert "another environment" not in capsys.readouterr().err  # the same one
    assert [r["chunk"] for r in provenance.read(tmp_path)] == ["0", "1", "2", "3"]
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


def test_start_turn_turns_only_the_heading_and_only_per_trial(runner, monkeypatch):
    from avs_jax.experiments import Trial, start_turn, trial_grid

    plain = small_config()
    turning = small_config("trials.start_turn_deg=30")
    trials = [t for t in trial_grid(turning) if t.method == "NOSAL"]
    assert all(start_turn(plain, t) == 0.0 for t in trials)
    turns = np.array([start_turn(turning, t) for t in trials])
    assert np.all(np.abs(turns) <= np.deg2rad(30)) and np.all(turns != 0)
    assert len(set(turns.round(12))) == len(trials)  # every seed of a configuration differs
    first = trials[0]
    again = Trial(99, "PRIOR", first.layout, first.target, first.start, first.seed)
    assert start_turn(turning, again) == turns[0]  # methods share a trial's turn
    other_run = small_config("trials.start_turn_deg=30", "trials.seed=1")
    assert start_turn(other_run, first) != turns[0]

    chosen = trials[:4]
    monkeypatch.setattr(runner, "config", plain)
    before = np.asarray(runner.batch(chosen).info.start, np.float64)
    monkeypatch.setattr(runner, "config", turning)
    after = np.asarray(runner.batch(chosen).info.start, np.float64)
    np.testing.assert_array_equal(after[:, :2], before[:, :2])
    wrapped = (before[:, 2] + turns[:4] + np.pi) % (2 * np.pi) - np.pi
    np.testing.assert_allclose(after[:, 2], wrapped, atol=1e-6)
    assert np.all((after[:, 2] >= -np.pi) & (after[:, 2] < np.pi))


def test_turned_wraps_headings_and_leaves_a_zero_turn_alone(runner):
    from avs_jax.experiments import turned

    lay = runner.layout(0, 0, 0)
    assert turned(lay, 0.0) is lay
    half_turn = turned(turned(lay, np.pi), np.pi)
    np.testing.assert_allclose(np.cos(half_turn.start[:, 2]), np.cos(lay.start[:, 2]), atol=1e-6)
    assert turned(lay, 3.0).start.dtype == np.float32
    np.testing.assert_array_equal(turned(lay, 3.0).geom_pos, lay.geom_pos)


@pytest.mark.parametrize("value", ["-1", "181"])
def test_start_turn_outside_its_range_is_refused(value):
    with pytest.raises(ConfigError, match=rf"trials.start_turn_deg.*{value}"):
        small_config(f"trials.start_turn_deg={value}")
