"""bench/processes.py: layouts, the timed rounds, the table and the refusals; nothing here
starts a search (a run of the bench takes minutes)."""

from __future__ import annotations

import statistics
import sys

import pytest

from .conftest import bench_module

processes = bench_module("processes")


def test_a_layout_is_processes_by_worlds_and_anything_else_is_refused_naming_it():
    assert processes.parse_layout("4x27") == (4, 27)
    assert processes.parse_layout("2X54") == (2, 54)
    for bad in ("4", "4x", "0x27", "4x0", "x27", "4x27x2", "-1x3", "2.5x4"):
        with pytest.raises(ValueError, match=repr(bad)):
            processes.parse_layout(bad)


def test_every_layout_warms_up_once_untimed_then_the_rounds_rotate_their_order():
    calls = []
    walls = iter(range(1, 100))

    def run_layout(layout, label):
        calls.append((layout, label))
        return float(next(walls))

    layouts = [(4, 27), (2, 54), (1, 108)]
    timed = processes.time_layouts(layouts, 3, run_layout)
    assert calls[:3] == [(layout, "warm-up") for layout in layouts]
    rounds = [[layout for layout, label in calls[3 + 3 * r : 6 + 3 * r]] for r in range(3)]
    assert rounds == [layouts, layouts[1:] + layouts[:1], layouts[2:] + layouts[:2]]
    assert {label for _, label in calls[3:]} == {"round 0", "round 1", "round 2"}
    # The warm-up walls (1, 2, 3) are not among the timed ones.
    assert timed == {
        (4, 27): [4.0, 9.0, 11.0],
        (2, 54): [5.0, 7.0, 12.0],
        (1, 108): [6.0, 8.0, 10.0],
    }


def test_each_process_of_a_layout_runs_its_share_of_the_same_grid_at_the_layout_s_chunk(tmp_path):
    commands = processes.process_commands(
        "exp1_office.toml", ["trials.seeds=4"], (2, 54), tmp_path / "run"
    )
    assert len(commands) == 2
    for k, command in enumerate(commands):
        assert command[:4] == [sys.executable, "-m", "avs_jax", "run"]
        sets = [command[i + 1] for i, a in enumerate(command) if a == "--set"]
        assert sets == ["trials.seeds=4", "trials.chunk_size=54"]
        at = command.index("--process-index")
        assert command[at : at + 4] == ["--process-index", str(k), "--process-count", "2"]
        assert command[command.index("--out") + 1] == str(tmp_path / "run")
        assert command[command.index("--checkpoint-s") + 1] == "-1"


def test_processes_run_at_once_and_a_failing_one_is_reported_with_its_output(tmp_path):
    # Each process writes its own file and waits for the other's: run one after the other,
    # the first would give up after 60 s and exit 1.
    def meet(mine, other):
        code = (
            "import pathlib, sys, time\n"
            f"pathlib.Path({str(tmp_path / mine)!r}).touch()\n"
            "for _ in range(600):\n"
            f"    if pathlib.Path({str(tmp_path / other)!r}).exists(): sys.exit(0)\n"
            "    time.sleep(0.1)\n"
            "sys.exit(1)\n"
        )
        return [sys.executable, "-c", code]

    wall = processes.run_processes([meet("a", "b"), meet("b", "a")], env={})
    assert wall > 0
    fail = [sys.executable, "-c", "print('it broke'); raise SystemExit(3)"]
    with pytest.raises(RuntimeError, match=r"exited with 3:\nit broke"):
        processes.run_processes([meet("c", "c"), fail], env={})


def test_table_and_rows_give_medians_trials_per_second_and_the_speed_up_over_the_first():
    walls = {(4, 27): [100.0, 120.0, 110.0], (2, 54): [50.0, 60.0, 70.0]}
    lines = processes.table_lines(walls, 330)
    assert lines[2] == "| 4 x 27 | 110.0 | 100.0 to 120.0 | 3.000 | 1.00 |"
    assert lines[3] == "| 2 x 54 | 60.0 | 50.0 to 70.0 | 5.500 | 1.83 |"
    rows = processes.result_rows(walls, 330, "gpu: 1 x NVIDIA H200", "exp1_office.toml")
    by = {(r["note"].split(", ")[-1], r["metric"]): r for r in rows}
    wall_54 = by[("2 processes x 54-world chunks", "wall")]["median"]
    assert wall_54 == statistics.median([50.0, 60.0, 70.0])
    assert by[("4 processes x 27-world chunks", "trials/s")]["median"] == pytest.approx(3.0)
    assert {r["device"] for r in rows} == {"gpu: 1 x NVIDIA H200"}
    assert {r["repeats"] for r in rows} == {3}


def test_the_device_is_the_one_the_runs_provenance_names(tmp_path):
    assert processes.device_of(tmp_path).startswith("unknown")
    for k in range(2):
        shard = tmp_path / f"shard-{k}-of-2"
        shard.mkdir()
        (shard / "provenance.csv").write_text("chunk,backend,devices\n0,gpu,1 x NVIDIA H200\n")
    assert processes.device_of(tmp_path) == "gpu: 1 x NVIDIA H200"


@pytest.mark.parametrize(
    "argv, message",
    [
        (["--layouts", "4x27", "4x27"], "a layout is given twice"),
        (["--layouts", "four"], "a layout is PxC"),
        (["--repeats", "0"], "--repeats 0: must be at least 1"),
        (["--set", "trials.seeds=0"], "trials.seeds = 0"),
        (["--config", "no_such_config.toml"], "no_such_config.toml"),
    ],
)
def test_bad_input_is_refused_before_any_process_starts(argv, message, monkeypatch, capsys):
    def never(*args, **kwargs):
        raise AssertionError("a process was started")

    monkeypatch.setattr(processes, "run_processes", never)
    with pytest.raises(SystemExit) as exit_info:
        processes.main(argv)
    assert exit_info.value.code == 2
    assert message in capsys.readouterr().err
