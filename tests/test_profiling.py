"""``avs-jax bench step``: the stage table on a tiny config, the trace, and bad input."""

from __future__ import annotations

import contextlib
import io
import math

import pytest

from avs_jax import profiling

from .conftest import TINY

STEP_ARGS = ["--method", "TD", "--worlds", "2", "--repeats", "2", "--cycles", "1"]


def overrides() -> list[str]:
    return [a for t in TINY for a in ("--set", t)]


@pytest.fixture(scope="module")
def step_run(tmp_path_factory):
    trace = tmp_path_factory.mktemp("trace")
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        rc = profiling.main(["step", "paper.toml", *overrides(), *STEP_ARGS, "--trace", str(trace)])
    return rc, out.getvalue(), trace


def table_times(text: str) -> dict[str, float]:
    """{row name: milliseconds} of the printed stage table."""
    rows = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 3 and cells[0] not in ("stage", "---"):
            try:
                rows[cells[0]] = float(cells[1])
            except ValueError:
                continue
    return rows


def test_stage_table_has_every_stage_with_positive_times(step_run):
    rc, text, _ = step_run
    assert rc == 0
    times = table_times(text)
    expected = profiling.stages_of("TD")
    assert "attention (device)" in expected and "attention (host AIM)" not in expected
    for stage in expected:
        assert stage in times, f"stage {stage!r} missing from\n{text}"
        assert math.isfinite(times[stage]) and times[stage] > 0
    total = times["**step total** (sum)"]
    assert total == pytest.approx(sum(times[s] for s in expected), rel=1e-3, abs=2e-3)
    assert "(cpu)" in text


def test_trace_writes_a_profile(step_run):
    _, _, trace = step_run
    files = list(trace.glob("plugins/profile/*/*"))
    assert any(f.name.endswith((".xplane.pb", ".trace.json.gz")) for f in files), files


def test_stages_of_a_method_without_and_with_host_attention():
    assert "attention (device)" not in profiling.stages_of("NOSAL")
    assert profiling.stages_of("BU+TD") == profiling.STAGES


@pytest.mark.parametrize(
    "args, words",
    [
        (["--method", "SALIENT"], ["--method", "'SALIENT'", "NOSAL", "BU+BU*TD"]),
        (["--worlds", "0"], ["--worlds", "0", ">= 1"]),
        (["--repeats", "-2"], ["--repeats", "-2", ">= 1"]),
        (["--cycles", "-1"], ["--cycles", "-1", ">= 0"]),
        (["--set", "planner.horizon=0"], ["planner.horizon", "0"]),
    ],
)
def test_bad_input_is_refused_before_anything_compiles(monkeypatch, capsys, args, words):
    def never(*a, **k):
        raise AssertionError("profile_step ran despite bad input")

    monkeypatch.setattr(profiling, "profile_step", never)
    assert profiling.main(["step", "paper.toml", *args]) == 2
    err = capsys.readouterr().err
    for w in words:
        assert w in err, err


def test_unknown_subcommand(capsys):
    assert profiling.main(["steps"]) == 2
    err = capsys.readouterr().err
    assert "'steps'" in err and "planner-study" in err
