"""Per-decision traces (``trials.trace``): the recorder against a hand-made state, and a
traced run whose rows end in its trials.csv records."""

from types import SimpleNamespace

import jax.numpy as jnp
import numpy as np
import pytest

from avs_jax import experiments
from avs_jax.config import load_config
from avs_jax.experiments import read_csv, run_experiment
from avs_jax.report import build_report, load_run, to_markdown
from avs_jax.report import main as report_main
from avs_jax.trace import (
    TRACE_FIELDS,
    TraceRecorder,
    decision_summary,
    reach_curves,
    read_trace,
)
from avs_jax.world.batch import rooms_of
from avs_jax.world.families import family_of

from .conftest import TINY, bench_module


def fake_state(pose, belief, found, done, actions):
    """A batched state with only what the recorder reads."""
    n = len(pose)
    zeros = np.zeros(n)
    progress = SimpleNamespace(
        found=np.asarray(found, bool),
        done=np.asarray(done, bool),
        actions=np.asarray(actions, np.int32),
        sim_time_s=zeros,
        path_length_m=zeros,
        stalls=zeros.astype(int),
        unreachable=zeros.astype(int),
    )
    qpos = np.zeros((n, 7))
    qpos[:, :3] = pose
    return SimpleNamespace(
        progress=progress,
        data=SimpleNamespace(qpos=qpos),
        belief=SimpleNamespace(belief=np.asarray(belief, np.float32)),
    )


def test_recorder_books_near_mass_and_entropy_and_stops_at_the_end():
    """A 4 x 4 grid of 1 m cells, d_max 1.2 m. World 0 stands at (0.5, 0.5): cells (0, 0),
    (1, 0) and (0, 1) lie within 1.2 m (centres 0, 1 and 1 m away), (1, 1) does not
    (1.41 m). World 2 is padding."""
    b0 = np.zeros(16)
    b0[[0, 1, 4, 5, 15]] = [0.1, 0.2, 0.3, 0.15, 0.25]  # cells (0,0), (1,0), (0,1), (1,1), (3,3)
    uniform = np.full(16, 1 / 16)
    recorder = TraceRecorder(
        [7, 9], np.array([[True, False], [True, True], [True, True]]), 4, 1.0, 1.2
    )
    pose = [[0.5, 0.5, 3 * np.pi], [2.0, 2.0, 0.0], [0.0, 0.0, 0.0]]
    found = [[False, True], [True, False], [True, True]]
    recorder(0, fake_state(pose, [b0, uniform, uniform], found, [False, False, False], [0, 0, 0]))
    recorder(1, fake_state(pose, [b0, uniform, uniform], found, [True, False, True], [2, 2, 2]))
    recorder(2, fake_state(pose, [b0, uniform, uniform], found, [True, True, True], [2, 4, 2]))

    assert [(r["trial_id"], r["cycle"]) for r in recorder.rows] == [
        (7, 0),
        (9, 0),
        (7, 1),
        (9, 1),
        (9, 2),
    ]
    assert all(list(r) == list(TRACE_FIELDS) for r in recorder.rows)
    first = recorder.rows[0]
    assert first["belief_near"] == pytest.approx(0.6, rel=1e-6)
    entropy = -sum(p * np.log(p) for p in [0.1, 0.2, 0.3, 0.15, 0.25])
    assert first["belief_entropy"] == pytest.approx(entropy, abs=1e-5)
    assert first["phi"] == pytest.approx(-np.pi, abs=1e-4)  # 3π wrapped into [-π, π)
    assert first["targets_found"] == 0  # its second target is padding, not a find
    assert (first["belief_peak"], first["peak_x"], first["peak_y"]) == (
        pytest.approx(0.3),
        0.5,
        1.5,
    )  # cell 4 = (0, 1): row-major, x first
    # World 1 at (2, 2): the centres (1.5, 1.5), (2.5, 1.5), (1.5, 2.5), (2.5, 2.5) are
    # 0.71 m away, the next ones 1.58 m: four cells of 1/16.
    assert recorder.rows[1]["belief_near"] == pytest.approx(0.25, rel=1e-6)
    assert recorder.rows[1]["belief_entropy"] == pytest.approx(np.log(16), abs=1e-5)
    assert recorder.rows[1]["targets_found"] == 1
    assert [r["done"] for r in recorder.rows] == [False, False, True, False, True]


@pytest.fixture(scope="module")
def traced_run(runner, tmp_path_factory, monkeypatch_module):
    """The tiny config's 2 trials per method (NOSAL, PRIOR) with the trace on, one chunk
    each, padded to the chunk size of 10: (config, run folder, rows)."""
    config = load_config(
        "paper.toml",
        TINY + ["trials.layouts=1", "trials.starts=2", "trials.seeds=1", "trials.trace=true"],
    )
    monkeypatch_module.setattr(experiments, "Runner", lambda c: runner)  # reuse compiles
    out = tmp_path_factory.mktemp("traced")
    rows = run_experiment(config, out, progress=False)
    return config, out, rows


@pytest.fixture(scope="module")
def monkeypatch_module():
    with pytest.MonkeyPatch.context() as mp:
        yield mp


def test_traced_run_ends_each_trace_in_its_trials_record(traced_run):
    config, out, rows = traced_run
    assert sorted(p.name for p in (out / "chunks").glob("trace_*.csv")) == [
        "trace_00000.csv",
        "trace_00001.csv",
    ]
    trace = read_trace(out)
    assert read_csv(out / "trials.csv") == rows
    by_trial: dict[int, list[dict]] = {}
    for r in trace:
        by_trial.setdefault(r["trial_id"], []).append(r)
    assert sorted(by_trial) == [r["trial_id"] for r in rows]  # no padding world
    execute = load_config("paper.toml").planner.execute
    for record in rows:
        cycles = by_trial[record["trial_id"]]
        assert [c["cycle"] for c in cycles] == list(range(len(cycles)))
        assert [c["done"] for c in cycles] == [False] * (len(cycles) - 1) + [True]
        assert cycles[0]["actions"] == 0
        steps = np.diff([c["actions"] for c in cycles])
        assert np.all((steps >= 1) & (steps <= execute)), steps
        assert np.all(np.diff([c["path_length_m"] for c in cycles]) >= 0)
        last = cycles[-1]
        for field in ("actions", "stalls", "unreachable", "targets_found"):
            assert last[field] == record[field], field
        for field, column in (("x", "final_x"), ("y", "final_y"), ("phi", "final_phi")):
            assert last[field] == pytest.approx(record[column], abs=1e-4)
        assert last["path_length_m"] == pytest.approx(record["path_length_m"], abs=1e-4)
        assert last["sim_time_s"] == pytest.approx(record["sim_time_s"], abs=1e-3)
        assert all(0.0 <= c["belief_near"] <= 1.0 + 1e-6 for c in cycles)
    assert config.trials.max_actions >= max(r["actions"] for r in rows)


def test_a_trace_is_the_same_alone_as_among_other_trials(traced_run, runner):
    config, out, rows = traced_run
    trial = experiments.trial_grid(config)[1]
    alone: list[dict] = []
    record = runner.run_trials([trial], trace=alone)[0]
    assert record == next(r for r in rows if r["trial_id"] == trial.trial_id)
    assert alone == [r for r in read_trace(out) if r["trial_id"] == trial.trial_id]


def test_read_trace_names_a_run_without_one(tmp_path):
    with pytest.raises(FileNotFoundError, match="without trials.trace = true"):
        read_trace(tmp_path)


def trace_row(trial_id, cycle, x, near, stalls=0):
    return {
        "trial_id": trial_id,
        "cycle": cycle,
        "x": x,
        "y": 0.0,
        "belief_near": near,
        "stalls": stalls,
    }


def test_decision_summary_counts_decisions_by_their_planning_state():
    """Trial 1 plans once with half the belief in reach and drives 1 m, then with 0.5 % in
    reach and moves 0.1 m, stalling; trial 2 (TD) plans once and drives 3 m; trial 3 is not
    in the run."""
    trace = [
        trace_row(1, 0, 0.0, 0.5),
        trace_row(1, 1, 1.0, 0.005),
        trace_row(1, 2, 1.1, 0.002, stalls=1),
        trace_row(2, 0, 0.0, 0.004),
        trace_row(2, 1, 3.0, 0.1),
        trace_row(3, 0, 0.0, 0.0),
        trace_row(3, 1, 0.0, 0.0),
    ]
    summary = decision_summary(trace, {1: "NOSAL", 2: "TD"})
    assert summary["NOSAL"] == {
        "trials": 1,
        "decisions": 2,
        "near_median": pytest.approx(0.2525),
        "near_empty_pct": 50.0,
        "stood_pct": 50.0,
        "stood_near_empty_pct": 50.0,
        "stalled_decisions": 1,
    }
    assert summary["TD"]["decisions"] == 1 and summary["TD"]["near_empty_pct"] == 100.0
    assert summary["TD"]["stood_pct"] == 0.0 and summary["TD"]["stood_near_empty_pct"] == 0.0
    assert set(summary) == {"NOSAL", "TD"}


def test_report_of_a_traced_run_has_its_decisions(traced_run):
    config, out, rows = traced_run
    report = build_report(load_run(out), n_boot=50, n_perm=50)
    trace = read_trace(out)
    for method in ("NOSAL", "PRIOR"):
        ids = {r["trial_id"] for r in rows if r["method"] == method}
        cycles = sum(1 for r in trace if r["trial_id"] in ids)
        assert report["decisions"][method]["decisions"] == cycles - len(ids)
        assert report["decisions"][method]["trials"] == len(ids)
    text = to_markdown(report)
    decisions = text.split("## Decisions (from the run's traces)")[1]
    for method in ("NOSAL", "PRIOR"):
        d = report["decisions"][method]
        assert f"\n| {method} | 2 | {d['decisions']} | {d['near_median']:.4f} | " in decisions


def test_report_names_a_torn_trace_file(traced_run, tmp_path, capsys):
    import shutil

    _, out, _ = traced_run
    copy = tmp_path / "run"
    shutil.copytree(out, copy)
    with open(copy / "chunks" / "trace_00001.csv", "a") as f:
        f.write("5,3,not-a-number\n")
    assert report_main([str(copy), "--no-figures"]) == 2
    err = capsys.readouterr().err
    assert "trace_00001.csv, line" in err and "not a trace row" in err


PEAK = ("belief_peak", "peak_x", "peak_y")


def test_merged_runs_keep_their_traces_renumbered(traced_run, tmp_path):
    """The traced two-method run split into a NOSAL run and a PRIOR run (each with its own
    trial ids and trace), merged again: the merged trace is the original one, in the columns
    both parts have (the NOSAL part is written as a trace made before the peak columns)."""
    import dataclasses

    from avs_jax.config import dump_toml
    from avs_jax.experiments import rows_to_csv, trial_grid
    from avs_jax.merge import merge_runs

    config, out, rows = traced_run
    trace = read_trace(out)
    parts = []
    for method in ("NOSAL", "PRIOR"):
        part = dataclasses.replace(
            config, trials=dataclasses.replace(config.trials, methods=(method,))
        )
        ids = {(t.layout, t.target, t.start, t.seed): t.trial_id for t in trial_grid(part)}
        new_id = {
            r["trial_id"]: ids[(r["layout"], r["target"], r["start"], r["seed"])]
            for r in rows
            if r["method"] == method
        }
        folder = tmp_path / method
        (folder / "chunks").mkdir(parents=True)
        (folder / "config.toml").write_text(dump_toml(part))
        mine = [{**r, "trial_id": new_id[r["trial_id"]]} for r in rows if r["trial_id"] in new_id]
        (folder / "trials.csv").write_text(rows_to_csv(mine))
        own = [{**r, "trial_id": new_id[r["trial_id"]]} for r in trace if r["trial_id"] in new_id]
        fields = TRACE_FIELDS if method == "PRIOR" else TRACE_FIELDS[: -len(PEAK)]
        own = [{f: r[f] for f in fields} for r in own]
        (folder / "chunks" / "trace_00000.csv").write_text(rows_to_csv(own, fields))
        parts.append(folder)
    merge_runs(tmp_path / "merged", parts)
    assert read_trace(tmp_path / "merged") == [
        {k: v for k, v in r.items() if k not in PEAK} for r in trace
    ]
    assert (tmp_path / "merged" / "trace.csv").is_file()


def test_reach_curves_take_median_and_quartiles_of_the_trials_still_searching():
    trace = [trace_row(1, 0, 0.0, 0.1), trace_row(2, 0, 0.0, 0.3), trace_row(4, 0, 0.0, 0.2)]
    trace += [trace_row(1, 1, 0.0, 0.05), trace_row(3, 0, 0.0, 0.9)]
    curves = reach_curves(trace, {1: "NOSAL", 2: "NOSAL", 4: "NOSAL", 3: "TD"})
    np.testing.assert_allclose(
        curves["NOSAL"], [[0, 0.2, 0.15, 0.25, 3], [1, 0.05, 0.05, 0.05, 1]], rtol=1e-12
    )
    np.testing.assert_allclose(curves["TD"], [[0, 0.9, 0.9, 0.9, 1]])


def test_report_of_a_traced_run_draws_the_belief_in_reach(traced_run, tmp_path):
    import shutil

    pytest.importorskip("matplotlib")
    _, out, _ = traced_run
    copy = tmp_path / "run"
    shutil.copytree(out, copy)
    assert report_main([str(copy), "--bootstrap", "20", "--permutations", "20"]) == 0
    assert (copy / "figures" / "belief_in_reach.png").stat().st_size > 1000


def test_belief_peaks_lists_the_visible_geoms_of_a_cell_and_the_targets_colour():
    peaks = bench_module("belief_peaks")
    config = load_config("exp1_office_cpu.toml")
    lay = family_of(config).world(config, 0, 0, 0)
    red = peaks.target_colour(lay, 0)  # target 0 is the red biscuit box
    assert red[0] > 0.8 and red[1] < 0.2 and red[2] < 0.2
    seat = next(i for i, lab in enumerate(lay.label) if lab == "chair/seat" and lay.active[i])
    cell = peaks.geoms_in_cell(lay, lay.geom_pos[seat, :2].astype(np.float64), 1.0)
    assert seat in cell
    for i in cell:
        assert np.all(np.abs(lay.geom_pos[i, :2] - lay.geom_pos[seat, :2]) <= 0.5)
        assert lay.active[i] and lay.geom_rgba[i, 3] > 0 and lay.geom_target[i] < 0
    around_target = peaks.geoms_in_cell(lay, lay.target_pos[0, :2].astype(np.float64), 1.0)
    assert not np.any(lay.geom_target[around_target] >= 0)
    assert np.any(lay.geom_target == 0)


def test_parts_visited_places_points_as_the_search_counts_rooms():
    from avs_jax.search import in_rooms

    parts = bench_module("parts_visited")
    rooms = np.array([[0, 0, 10, 10], [10, 0, 20, 10], [0, 10, 20, 20]], np.float64)
    points = np.array([[5, 5], [10, 5], [19.9, 9.99], [3, 10], [20, 5], [-1, 4]], np.float64)
    np.testing.assert_array_equal(parts.part_of(points, rooms), [0, 1, 1, 2, -1, -1])
    for p in points:
        inside = np.asarray(in_rooms(jnp.asarray(p[None], jnp.float32), jnp.asarray(rooms)))
        assert inside.any() == (parts.part_of(p[None], rooms)[0] >= 0)


def test_parts_visited_counts_where_the_peak_lies_against_the_robot():
    parts = bench_module("parts_visited")
    rooms = np.array([[0, 0, 10, 20], [10, 0, 20, 20]], np.float64)

    def row(actions, x, peak_x, mass):
        return {
            "actions": actions,
            "x": x,
            "y": 5.0,
            "peak_x": peak_x,
            "peak_y": 5.0,
            "belief_peak": mass,
        }

    trace = [
        row(0, 2.0, 3.0, 0.002),  # flat: not counted
        row(2, 3.0, 4.0, 0.2),  # own part
        row(4, 4.0, 15.0, 0.2),  # a part not yet entered
        row(6, 12.0, 15.0, 0.2),  # own part, now entered
        row(8, 13.0, 5.0, 0.2),  # the start part, entered before
    ]
    counts = parts.trial_parts(rooms, trace)
    assert counts == {
        "cycles": 5,
        "start_actions": 6,
        "start_part": 0,
        "visited": {0, 1},
        "peaked": 4,
        "own": 2,
        "unentered": 1,
        "none": 0,
    }
    assert parts.trial_parts(rooms, trace[:3])["start_actions"] == 4  # never left: all of them


def test_parts_visited_splits_the_missed_humans_by_the_parts_entered():
    parts = bench_module("parts_visited")
    config = load_config("exp2_disaster_cpu.toml")
    lay = family_of(config).world(config, 0, 0, 0)
    rooms = rooms_of(lay).astype(np.float64)
    active = np.flatnonzero(lay.target_active)
    where = parts.part_of(lay.target_pos[active, :2].astype(np.float64), rooms)
    assert len(active) == 4 and np.all(where >= 0)
    missed = set(active[:2].tolist())
    found_at = ";".join("-1" if i in missed else "30" for i in range(len(lay.target_active)))
    never, entered = parts.missed_targets(lay, rooms, found_at, {int(where[0])})
    assert never + entered == 2
    assert entered == 1 + int(where[1] == where[0])
    finds = parts.start_part_finds(lay, rooms, found_at, int(where[2]))
    expected = [-1 if i < 2 else 30 for i in range(4) if where[i] == where[2]]
    np.testing.assert_array_equal(finds, expected)
