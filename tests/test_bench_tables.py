"""bench/find_times.py and bench/horizon_cells.py: against loops in plain Python, and on the
committed runs whose tables REPRODUCTION.md quotes."""

from __future__ import annotations

import numpy as np
import pytest

from avs_jax.compare import build_comparison
from avs_jax.config import ConfigError
from avs_jax.report import load_run

from .conftest import RESULTS, bench_module, committed_run

find_times = bench_module("find_times")
horizon_cells = bench_module("horizon_cells")


def test_find_times_agrees_with_a_loop_over_searches():
    rng = np.random.default_rng(3)
    found_at = rng.integers(0, 300, size=(40, 4))
    found_at[rng.random((40, 4)) < 0.35] = -1
    summary = find_times.find_times(found_at)
    finds = [sorted(int(v) for v in row if v >= 0) for row in found_at]
    for k in range(4):
        kth = [f[k] for f in finds if len(f) > k]
        expected = float(np.median(np.array(kth, np.float64))) if kth else None
        assert summary["kth_median"][k] == expected
    gaps = [f[1] - f[0] for f in finds if len(f) >= 2]
    assert summary["first_to_second"] == float(np.median(np.array(gaps, np.float64)))
    assert summary["missed"] == [sum(1 for row in found_at if row[h] < 0) for h in range(4)]
    assert summary["searches"] == 40


def test_find_times_of_searches_that_found_nothing():
    summary = find_times.find_times(np.full((3, 2), -1))
    assert summary["kth_median"] == [None, None]
    assert summary["first_to_second"] is None
    assert summary["missed"] == [3, 3]


def test_found_at_rows_of_different_widths_are_refused():
    with pytest.raises(ConfigError, match="found_at"):
        find_times.found_at_matrix([{"found_at": "1;2"}, {"found_at": "3"}])


def test_find_times_of_experiment_2_at_ten_seeds():
    summaries = find_times.summarise_run(committed_run("exp2_gpu_seeds10"))
    nosal, bu = summaries["NOSAL"], summaries["BU"]
    assert nosal["searches"] == 70
    assert nosal["kth_median"] == [70.0, 110.0, 145.0, 189.0]
    assert nosal["first_to_second"] == 38.5
    assert nosal["missed"] == [2, 0, 10, 8]
    assert bu["kth_median"] == [8.0, 94.5, 166.5, 229.0]
    five = find_times.summarise_run(RESULTS / "exp2_gpu_seeds10", seeds=(0, 4))
    assert five["TD"]["kth_median"] == [15.0, 48.5, 125.0, 200.5]
    assert five["TD"]["missed"] == [5, 2, 1, 11]
    with pytest.raises(ConfigError, match="no finished trial"):
        find_times.summarise_run(RESULTS / "exp2_gpu_seeds10", seeds=(100, 200))


def test_find_times_command_line(capsys):
    run = committed_run("exp2_gpu_seeds10")
    assert find_times.main([str(run), "--seeds", "0", "4"]) == 0
    out = capsys.readouterr().out
    assert "| NOSAL | 35 | 71 | 116 | 160.5 | 195 | 43 | 1 / 0 / 4 / 4 |" in out
    with pytest.raises(SystemExit) as exit_info:
        find_times.main([str(run), "--seeds", "4", "0"])
    assert exit_info.value.code == 2


def test_horizon_cells_of_the_cpu_size_study():
    folders = sorted(RESULTS.glob("exp0_horizon_cpu_*")) if RESULTS.is_dir() else []
    if len(folders) < 14:
        pytest.skip("the committed horizon study (results/exp0_horizon_cpu_*) is absent")
    cells = horizon_cells.collect(folders, seeds=(0, 0))
    assert len(cells) == 5 * 9
    assert all(len(rows) == 9 for rows in cells.values())
    nosal = horizon_cells.cell_row(cells[("NOSAL", (2, 1))], parts=4)
    assert nosal["found"] == 1 and nosal["found_at"] == [61]
    assert nosal["stalls"] == 1 and nosal["entered"] == [4, 2, 2, 1]
    rows = cells[("NOSAL", (2, 1))]
    path = sum(np.float64(r["path_length_m"]) for r in rows)
    assert nosal["path_per_action"] == pytest.approx(path / sum(r["actions"] for r in rows))
    avg = horizon_cells.averaged(cells)
    assert [a["found"] for a in avg.values()] == [7, 6, 5, 6, 7, 7, 8, 6, 9]
    assert list(avg) == [(2, 1), (2, 2), (3, 1), (3, 2), (3, 3), (4, 1), (4, 2), (4, 3), (4, 4)]
    assert round(avg[(3, 2)]["mean_actions"], 1) == 138.4
    assert round(avg[(4, 4)]["mean_actions"], 1) == 132.2
    assert round(avg[(4, 1)]["mean_time_s"], 1) == 451.0
    second = horizon_cells.collect(folders, seeds=(1, 1))
    assert set(second) == {(m, cell) for m in ("NOSAL", "TD") for cell in avg}
    found = {
        m: [horizon_cells.cell_row(second[(m, c)], 4)["found"] for c in avg]
        for m in ("NOSAL", "TD")
    }
    assert found["NOSAL"] == [1, 0, 1, 1, 0, 5, 1, 1, 1]
    assert found["TD"] == [0, 3, 2, 2, 3, 1, 3, 2, 2]


def test_horizon_cells_leaves_out_the_rerun_of_a_cell():
    """The rerun of TD's (3, 3) cell lies outside the study's glob: it holds the same trials."""
    rerun = committed_run("rerun_exp0_horizon_td_n3e3")
    assert rerun not in RESULTS.glob("exp0_horizon_cpu_*")
    with pytest.raises(ConfigError, match="also in"):
        horizon_cells.collect([RESULTS / "exp0_horizon_cpu_td_e34", rerun])


def test_horizon_cells_refuses_a_trial_held_twice_and_an_empty_folder(tmp_path):
    folder = committed_run("exp0_horizon_cpu_td")
    with pytest.raises(ConfigError, match="also in"):
        horizon_cells.collect([folder, folder / "horizon=3_execute=2"])
    with pytest.raises(ConfigError, match="no run folder"):
        horizon_cells.collect([tmp_path])


def test_horizon_cells_against_a_cell_gives_the_numbers_of_compare():
    """--against 3,2 on the full-size study: every pair is what ``avs-jax compare CELL
    --against (3, 2) [--seed-means]`` gives for the two run folders, and the seed means pair
    the 9 configurations."""
    study = committed_run("exp0_horizon_gpu_td")
    cells = horizon_cells.collect([study])
    pairs = horizon_cells.against_cell(cells, (3, 2), n_boot=200, n_perm=500)
    assert [p["cell"] for p in pairs] == [
        (2, 1),
        (2, 2),
        (3, 1),
        (3, 3),
        (4, 1),
        (4, 2),
        (4, 3),
        (4, 4),
    ]
    reference = load_run(study / "horizon=3_execute=2")
    for p, means_only in ((pairs[0], False), (pairs[3], True)):
        n, e = p["cell"]
        run = load_run(study / f"horizon={n}_execute={e}")
        compared = build_comparison(
            run, ["TD"], n_boot=200, n_perm=500, by_seed_means=means_only, against=reference
        )
        expected = compared["scopes"][0]["pairs"][0]
        side = p["means"] if means_only else p["trials"]
        assert side["pairs"] == (9 if means_only else 27)
        assert side["paired_test"] == expected["paired_test"]
        assert p["found"] == expected["found"]
    # On seed means the Wilcoxon p is larger than on the 27 trial pairs, whose seeds repeat.
    n3e3 = pairs[3]
    assert n3e3["trials"]["paired_test"]["wilcoxon"]["p"] < 0.01
    assert n3e3["means"]["paired_test"]["wilcoxon"]["p"] > 0.05


def test_horizon_cells_against_refuses_a_bad_or_missing_cell(capsys):
    with pytest.raises(ValueError, match="--against = '3': must be N,E"):
        horizon_cells.parse_cell("3")
    assert horizon_cells.parse_cell("4, 2") == (4, 2)
    study = committed_run("exp0_horizon_gpu_td")
    with pytest.raises(SystemExit) as stop:
        horizon_cells.main([str(study), "--against", "5,1"])
    assert stop.value.code == 2
    out, err = capsys.readouterr()
    assert "--against = 5,1: no run of that cell" in err and "3,3" in err
    assert out == "", "nothing is printed before the refusal"
    with pytest.raises(SystemExit) as stop:
        horizon_cells.main([str(study), "--against", "x,2"])
    assert stop.value.code == 2
    assert "must be N,E" in capsys.readouterr().err


seed_replicates = bench_module("seed_replicates")


def _record(method, start, seed, actions, found_at="-1"):
    return {
        "method": method,
        "layout": 0,
        "target": 0,
        "start": start,
        "seed": seed,
        "actions": actions,
        "found_at": found_at,
        "path_length_m": float(actions) / 2,
        "stalls": 0,
        "final_x": 1.0,
        "final_y": 2.0,
        "final_phi": 0.5,
        "targets_found": int(found_at != "-1"),
    }


def test_seed_replicates_counts_configurations_that_repeat_for_every_seed():
    rows = [
        _record("NOSAL", 0, 0, 100),
        _record("NOSAL", 0, 1, 100),
        _record("NOSAL", 1, 0, 40, "40"),
        _record("NOSAL", 1, 1, 40, "40"),
        _record("TD", 0, 0, 100),
        _record("TD", 0, 1, 90, "90"),
        _record("TD", 1, 0, 12, "12"),
    ]
    summary = seed_replicates.replicates(rows)
    assert summary["NOSAL"] == {
        "configurations": 2,
        "identical": 2,
        "identical_unfound": 1,
        "trials": 4,
        "distinct": 2,
    }
    assert summary["TD"]["configurations"] == 1  # start 1 has one seed only
    assert summary["TD"]["identical"] == 0 and summary["TD"]["distinct"] == 2


def test_seed_replicates_of_experiment_1_on_the_gpu():
    summary = seed_replicates.replicates(
        seed_replicates.load_run(committed_run("exp1_gpu_seeds2")).rows
    )
    assert summary["NOSAL"]["identical"] == 24 and summary["NOSAL"]["identical_unfound"] == 22
    assert summary["NOSAL"]["distinct"] == 30
    assert summary["BU"]["identical"] == 0 and summary["BU"]["distinct"] == 54
    assert "| TD | 27 | 6 (3) | 54 | 48 |" in seed_replicates.to_markdown(summary)


def test_the_fixed_order_sums_match_the_scatter_and_a_float64_sum():
    import jax
    import jax.numpy as jnp

    scatter = bench_module("scatter_determinism")
    inputs = scatter.scene(2, 12, 16, seed=4)
    ref = scatter.reference(*inputs)
    device_inputs = [jnp.asarray(x) for x in inputs]
    got = {
        name: np.asarray(jax.vmap(fn)(*device_inputs), np.float64)
        for name, fn in (
            ("scatter", lambda s, p, g: scatter.project_saliency(s, p, g, 0, 20, 1.0)),
            ("one_hot", scatter.sum_one_hot),
            ("separable", scatter.sum_separable),
            ("separable_default", scatter.sum_separable_default),
            ("sorted", scatter.sum_sorted),
        )
    }
    assert ref.sum() > 10.0 and np.count_nonzero(ref) >= 10
    for name, values in got.items():
        np.testing.assert_allclose(values, ref, rtol=1e-5, atol=1e-5, err_msg=name)
