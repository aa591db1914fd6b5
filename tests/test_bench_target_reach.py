"""bench/target_reach.py: its free cells against the layout's own point test
(``world.layout.is_free_of``), its path lengths against a heap Dijkstra, and its table on a
committed run."""

from __future__ import annotations

import heapq
import math
from types import SimpleNamespace

import numpy as np
import pytest

from avs_jax.report import load_run
from avs_jax.world import layout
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


def _section_row(out: str, section: str, method: str) -> list[str]:
    """The cells of ``method``'s row in the table after the line ``section``."""
    lines = out.splitlines()
    start = lines.index(section)
    for line in lines[start:]:
        if line.startswith(f"| {method} |"):
            return [c.strip() for c in line.strip("|").split("|")]
    raise AssertionError(f"no {method} row after {section!r}")


def _trials(cell: str) -> int:
    return int(cell.split(" of ")[1].split()[0])


def test_the_tables_count_every_trial_once(td150, capsys):
    path, run, _ = td150
    assert target_reach.main([str(path), "--bands", "8", "16", "--view-bands", "5"]) == 0
    out = capsys.readouterr().out
    for section, bands in (("By path length:", 3), ("By view area:", 2)):
        cells = _section_row(out, section, "TD")
        assert len(cells) == 2 + bands
        assert sum(_trials(c) for c in cells[2:]) == len(run.rows) == _trials(cells[1])
    rho = _section_row(out, "Over configurations:", "TD")
    assert rho[1].startswith(("+", "-")) and "p = " in rho[1]


def test_a_run_of_several_targets_a_trial_is_refused(capsys):
    path = committed_run("exp2_cpu300")
    assert target_reach.main([str(path)]) == 2
    assert "4 targets each" in capsys.readouterr().err


def test_starts_keep_only_those_draws(td150, capsys):
    path, run, _ = td150
    assert target_reach.main([str(path), "--starts", "1"]) == 0
    out = capsys.readouterr().out
    assert "9 configurations" in out
    want = sum(1 for r in run.rows if int(r["start"]) == 1)
    assert _trials(_section_row(out, "By path length:", "TD")[1]) == want


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--bands", "10", "6"], "must be positive and increasing"),
        (["--view-bands", "0"], "--view-bands 0: must be positive"),
        (["--cell", "2"], "--cell 2"),
        (["--starts", "-1"], "start draws are 0 or more"),
    ],
)
def test_bad_options_are_refused_before_any_work(args, message, capsys):
    with pytest.raises(SystemExit) as exit_info:
        target_reach.main(["no_such_run", *args])
    assert exit_info.value.code == 2
    assert message in capsys.readouterr().err


def _box_hit_by_sampling(origins, end, centre, rotation, half, slack):
    t = np.linspace(0.0, 1.0, 20001)[None, :, None]
    points = origins[:, None, :] + t * (end - origins)[:, None, :]
    local = (points - centre) @ rotation
    return np.all(np.abs(local) <= half + slack, axis=-1).any(axis=1)


@pytest.mark.parametrize("seed", [0, 1])
def test_segments_cross_box_agrees_with_dense_sampling(seed):
    rng = np.random.default_rng(seed)
    for _ in range(20):
        centre = rng.uniform(-1, 1, 3)
        half = rng.uniform(0.1, 0.8, 3)
        axis = rng.normal(size=3)
        rotation = layout.quat_mat(layout.axis_quat(axis, rng.uniform(0, np.pi)))
        origins = rng.uniform(-3, 3, (200, 3))
        end = rng.uniform(-2, 2, 3)
        got = target_reach.segments_cross_box(origins, end, centre, rotation, half)
        inside = _box_hit_by_sampling(origins, end, centre, rotation, half, 0.0)
        near = _box_hit_by_sampling(origins, end, centre, rotation, half, 1e-3)
        assert np.all(got[inside]), "a sampled point inside the box, but no crossing"
        assert np.all(near[got]), "a crossing, but no sampled point near the box"
        assert 0 < got.sum() < len(got)


def test_segments_cross_box_at_the_edges():
    eye = np.identity(3)
    half = np.array([1.0, 1.0, 1.0])
    origins = np.array(
        [
            [-3.0, 0.0, 0.0],  # through the middle
            [-3.0, 1.01, 0.0],  # parallel to a face, just outside
            [-3.0, 0.99, 0.0],  # parallel to a face, just inside
            [-3.0, 0.0, 0.0],  # stops short (end below)
        ]
    )
    ends = [np.array([3.0, 0.0, 0.0]), np.array([3.0, 1.01, 0.0]), np.array([3.0, 0.99, 0.0])]
    ends.append(np.array([-1.05, 0.0, 0.0]))
    got = [
        bool(target_reach.segments_cross_box(o[None], e, np.zeros(3), eye, half)[0])
        for o, e in zip(origins, ends)
    ]
    assert got == [True, False, True, False]
    turned = layout.quat_mat(layout.yaw_quat(np.pi / 4))
    # from inside the turned square's bounding box, out past its corner region and away
    corner_path = (np.array([[0.4, 0.4, 0.0]]), np.array([3.0, 3.0, 0.0]))
    bounding = np.array([0.3 * np.sqrt(2), 0.3 * np.sqrt(2), 1.0])
    assert target_reach.segments_cross_box(*corner_path, np.zeros(3), eye, bounding)[0]
    assert not target_reach.segments_cross_box(
        *corner_path, np.zeros(3), turned, np.array([0.3, 0.3, 1.0])
    )[0]


def _one_wall_layout(wall_alpha: float, wall_top: float):
    """A stand-in layout: a target at (10, 10, 0.5) and a wall at x = 11 from y = 5 to 15."""
    return SimpleNamespace(
        target_pos=np.array([[10.0, 10.0, 0.5]]),
        active=np.array([True, True]),
        geom_target=np.array([0, -1]),
        geom_type=np.array(["sphere", "box"]),
        geom_pos=np.array([[10.0, 10.0, 0.5], [11.0, 10.0, wall_top / 2]]),
        geom_size=np.array([[0.1, 0.0, 0.0], [0.05, 5.0, wall_top / 2]]),
        geom_quat=np.array([[1.0, 0, 0, 0], [1.0, 0, 0, 0]]),
        geom_rgba=np.array([[1.0, 0, 0, 1], [0.5, 0.5, 0.5, wall_alpha]]),
    )


def test_view_area_is_the_ring_less_what_a_wall_hides():
    n = round(SIZE_M / 0.05)
    everywhere = np.ones((n, n), bool)
    ring = np.pi * (3.0**2 - 0.4**2)
    clear = target_reach.view_area(_one_wall_layout(1.0, 2.0), 0, everywhere, 0.05, (0.4, 3.0), 0.9)
    invisible = _one_wall_layout(0.0, 2.0)
    assert target_reach.view_area(invisible, 0, everywhere, 0.05, (0.4, 3.0), 0.9) == pytest.approx(
        ring, rel=0.01
    )
    # the wall (x from 10.95 to 11.05, far longer than the ring) hides the ring's segment
    # beyond x = 10.95: every sight line from there crosses it below its top
    h = 0.95
    segment = 3.0**2 * np.arccos(h / 3.0) - h * np.sqrt(3.0**2 - h**2)
    assert clear == pytest.approx(ring - segment, rel=0.01)
    low = target_reach.view_area(_one_wall_layout(1.0, 0.3), 0, everywhere, 0.05, (0.4, 3.0), 0.9)
    assert low == pytest.approx(ring, rel=0.01)  # the camera looks over a low wall
    only_left = everywhere.copy()
    only_left[:, round(10.0 / 0.05) :] = False
    left = target_reach.view_area(_one_wall_layout(1.0, 2.0), 0, only_left, 0.05, (0.4, 3.0), 0.9)
    assert left == pytest.approx(ring / 2, rel=0.01)  # unreachable cells do not count


def test_view_area_of_a_committed_run_lies_within_the_ring(td150):
    _, run, measures = td150
    ring = np.pi * (run.config.sensor.d_max_m**2 - run.config.sensor.d_min_m**2)
    views = [m["view_m2"] for m in measures.values()]
    assert all(0 < v < ring for v in views)
    assert len(set(views)) > 1


def test_correlations_rank_the_found_shares_against_each_measure():
    keys = [(0, t, 0) for t in range(4)]
    measures = {
        k: {"path_m": 5.0 + 3 * i, "parts": 1 + i // 2, "view_m2": 7.0} for i, k in enumerate(keys)
    }
    rows = []
    for i, (layout_id, target, start) in enumerate(keys):
        for j in range(4):  # configuration i: 4 - i of 4 found
            found = j < 4 - i
            rows.append(
                {
                    "method": "TD",
                    "layout": layout_id,
                    "target": target,
                    "start": start,
                    "found": found,
                }
            )
    run = SimpleNamespace(methods=["TD"], rows=rows)
    table = target_reach.correlations(run, measures)
    cells = [c.strip() for c in table[-1].strip("|").split("|")]
    assert cells[0] == "TD"
    assert cells[1].startswith("-1.00 (p = ")  # more path, fewer found, in rank order
    assert cells[2].startswith("-0.") and "p = " in cells[2]  # the same order, with ties
    assert cells[3] == "-"  # one view area for all: no rank correlation


def test_the_path_cells_step_between_neighbours_and_sum_to_the_length():
    free = np.ones((20, 20), bool)
    free[:15, 10] = False
    lengths, before = target_reach.shortest_paths(free, (0, 0), 1.0)
    np.testing.assert_array_equal(lengths, target_reach.path_lengths(free, (0, 0), 1.0))
    cells = target_reach.path_cells(before, (0, 11))
    assert tuple(cells[0]) == (0, 0) and tuple(cells[-1]) == (0, 11)
    steps = np.diff(cells, axis=0)
    assert np.all(np.abs(steps).max(axis=1) == 1)  # 8-neighbours, no cell twice
    assert all(free[r, c] for r, c in cells)
    assert np.hypot(*steps.T).sum() == pytest.approx(lengths[0, 11])
    assert cells[:, 0].max() >= 15  # round the wall's end
    free[:, 10] = False
    _, cut = target_reach.shortest_paths(free, (0, 0), 1.0)
    np.testing.assert_array_equal(target_reach.path_cells(cut, (0, 11)), [[0, 11]])


def test_parts_on_path_count_each_part_once():
    rooms = np.array([[0.0, 0.0, 10.0, 20.0], [10.0, 0.0, 20.0, 20.0]])
    across = np.array([[5, c] for c in range(5, 15)] + [[5, c] for c in range(14, 4, -1)])
    assert target_reach.parts_on_path(across, rooms, 1.0) == 2  # there and back: still two
    assert target_reach.parts_on_path(across[:4], rooms, 1.0) == 1
    outside = np.array([[5, 25], [5, 26]])  # centres beyond every part
    assert target_reach.parts_on_path(outside, rooms, 1.0) == 0


def test_one_part_on_the_path_means_the_target_is_in_the_start_s_part(td150):
    _, _, measures = td150
    parts = [m["parts"] for m in measures.values()]
    assert all(p >= 1 for p in parts) and max(parts) > 1
    for m in measures.values():
        if m["parts"] == 1:
            assert m["same_part"]
