"""bench/target_reach.py: its free cells against the layout's own point test
(``world.layout.is_free_of``), its path lengths against a heap Dijkstra, and its table on a
committed run."""

from __future__ import annotations

import heapq
import math

import numpy as np
import pytest

from avs_jax.report import load_run
from avs_jax.world.layout import SIZE_M, is_free_of

from .conftest import bench_module, committed_run

target_reach = bench_module("target_reach")


def _heap_dijkstra(free: np.ndarray, source: tuple[int, int], cell_m: float) -> np.ndarray:
    n = free.shape[0]
    best = np.full(free.shape, np.inf)
    best[source] = 0.0
    heap = [(0.0, source)]
    while heap:
        d, (r, c) = heapq.heappop(heap)
        if d > best[r, c]:
            continue
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                rr, cc = r + dr, c + dc
                if (dr or dc) and 0 <= rr < n and 0 <= cc < n and free[rr, cc]:
                    nd = d + cell_m * math.hypot(dr, dc)
                    if nd < best[rr, cc]:
                        best[rr, cc] = nd
                        heapq.heappush(heap, (nd, (rr, cc)))
    return best


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_path_lengths_equal_a_heap_dijkstra(seed):
    rng = np.random.default_rng(seed)
    free = rng.random((23, 23)) > 0.3
    free[4, 5] = True
    got = target_reach.path_lengths(free, (4, 5), 0.25)
    want = _heap_dijkstra(free, (4, 5), 0.25)
    assert np.array_equal(np.isinf(got), np.isinf(want))
    np.testing.assert_allclose(got[np.isfinite(got)], want[np.isfinite(want)], rtol=1e-12)


def test_a_wall_with_a_gap_makes_the_path_go_round():
    free = np.ones((20, 20), bool)
    free[:15, 10] = False  # a wall along column 10, open from row 15 up
    lengths = target_reach.path_lengths(free, (0, 0), 1.0)
    assert lengths[0, 9] == pytest.approx(9.0)
    assert lengths[0, 11] > 2 * 14  # up the wall and back down
    free[:, 10] = False
    assert np.isinf(target_reach.path_lengths(free, (0, 0), 1.0)[0, 11])


def test_free_cells_clear_a_turned_box_as_the_layout_s_point_test_does():
    boxes = [(np.array([7.3, 12.1]), np.array([1.2, 0.4]), 0.6)]
    free = target_reach.free_cells(boxes, 0.4, 0.5)
    n = round(SIZE_M / 0.5)
    for r in range(0, n, 3):
        for c in range(0, n, 3):
            xy = np.array([(c + 0.5) * 0.5, (r + 0.5) * 0.5])
            assert free[r, c] == is_free_of(xy, 0.4, boxes), (r, c)


def test_band_names_and_the_parts_of_start_and_target():
    assert target_reach.band_names([6.0, 10.0]) == ["< 6 m", "6 to 10 m", ">= 10 m"]
    rooms = np.array([[0.0, 0.0, 10.0, 20.0], [10.0, 0.0, 20.0, 20.0]])
    parts = target_reach.part_of(np.array([[10.0, 5.0], [21.0, 5.0]]), rooms)
    np.testing.assert_array_equal(parts, [1, -1])


@pytest.fixture(scope="module")
def td150():
    path = committed_run("exp1_cpu_td150")
    run = load_run(path)
    return path, run, target_reach.run_measures(run, 0.1)


def test_each_path_is_at_least_the_straight_distance(td150):
    _, _, measures = td150
    assert len(measures) == 27
    for m in measures.values():
        assert np.isfinite(m["path_m"])
        assert m["path_m"] >= m["straight_m"] - 0.15  # the cells' half diagonal


def test_the_table_counts_every_trial_once(td150, capsys):
    path, run, _ = td150
    assert target_reach.main([str(path), "--bands", "8", "16"]) == 0
    out = capsys.readouterr().out
    (row,) = [line for line in out.splitlines() if line.startswith("| TD |")]
    cells = [c.strip() for c in row.strip("|").split("|")]
    trials = [int(c.split(" of ")[1].split()[0]) for c in cells[3:]]
    assert sum(trials) == len(run.rows) == int(cells[1].split(" of ")[1].split()[0])


def test_a_run_of_several_targets_a_trial_is_refused(capsys):
    path = committed_run("exp2_cpu300")
    assert target_reach.main([str(path)]) == 2
    assert "4 targets each" in capsys.readouterr().err


def test_starts_keep_only_those_draws(td150, capsys):
    path, run, _ = td150
    assert target_reach.main([str(path), "--starts", "1"]) == 0
    out = capsys.readouterr().out
    assert "9 configurations" in out
    (row,) = [line for line in out.splitlines() if line.startswith("| TD |")]
    want = sum(1 for r in run.rows if int(r["start"]) == 1)
    assert f" of {want} (" in row.split("|")[2]


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--bands", "10", "6"], "must be positive and increasing"),
        (["--cell", "2"], "--cell 2"),
        (["--starts", "-1"], "start draws are 0 or more"),
    ],
)
def test_bad_options_are_refused_before_any_work(args, message, capsys):
    with pytest.raises(SystemExit) as exit_info:
        target_reach.main(["no_such_run", *args])
    assert exit_info.value.code == 2
    assert message in capsys.readouterr().err
