"""The committed results: ``avs-jax report results/NAME`` gives, byte for byte, the committed
report.md, report.csv and report.json of every run under results/ (a sweep's variants are
runs in its folder: results/SWEEP/VARIANT)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from avs_jax import report

RESULTS = Path(__file__).resolve().parent.parent / "results"
RUNS = sorted(p.parent for p in RESULTS.glob("**/report.md"))


def test_results_folder_holds_reported_runs():
    if not RESULTS.is_dir():
        pytest.skip("no results/ folder beside the tests (an installed copy of the tests)")
    assert RUNS, "results/ holds no run with a report.md"


@pytest.mark.parametrize("run", RUNS, ids=[p.relative_to(RESULTS).as_posix() for p in RUNS])
def test_report_of_a_committed_run_is_reproduced_byte_for_byte(run, tmp_path, monkeypatch):
    name = run.relative_to(RESULTS).as_posix()
    copy = tmp_path / "results" / name
    shutil.copytree(run, copy, ignore=shutil.ignore_patterns("report.*", "figures"))
    monkeypatch.chdir(tmp_path)
    assert report.main([f"results/{name}", "--no-figures"]) == 0
    for file in ("report.md", "report.csv", "report.json"):
        assert (copy / file).read_bytes() == (run / file).read_bytes(), file
