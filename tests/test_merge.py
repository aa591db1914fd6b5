"""avs-jax merge: runs made method by method give the run made with all methods at once,
row for row and report for report; and the refusals."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from avs_jax import cli, report
from avs_jax.config import load_config
from avs_jax.experiments import read_csv, trial_grid

from .test_cli_errors import fails
from .test_report import SYNTHETIC, synthetic_rows, write_run

GRID = [o for o in SYNTHETIC if not o.startswith("trials.methods")]


def one_method_run(folder: Path, method: str, rows: list[dict], *extra: str) -> Path:
    """The rows of ``method`` as a run of that method alone (trial ids of its own grid)."""
    config = load_config("paper.toml", [*GRID, f"trials.methods=['{method}']", *extra])
    ids = {(t.layout, t.target, t.start, t.seed): t.trial_id for t in trial_grid(config)}
    mine = [
        {**r, "trial_id": ids[(r["layout"], r["target"], r["start"], r["seed"])]}
        for r in rows
        if r["method"] == method
    ]
    return write_run(folder, config, sorted(mine, key=lambda r: r["trial_id"]))


@pytest.fixture
def runs(tmp_path, monkeypatch):
    """The synthetic run with NOSAL, PRIOR and TD, and the same rows as three runs."""
    monkeypatch.chdir(tmp_path)
    config = load_config("paper.toml", SYNTHETIC)
    rows = synthetic_rows(config)
    whole = write_run(tmp_path / "whole", config, rows)
    parts = [one_method_run(tmp_path / m, m, rows) for m in ("NOSAL", "PRIOR", "TD")]
    return config, rows, whole, parts


def test_merged_runs_are_the_run_with_every_method(runs, capsys):
    config, rows, whole, parts = runs
    assert cli.main(["merge", *map(str, parts), "--out", "merged"]) == 0
    assert "72 trials of NOSAL, PRIOR, TD" in capsys.readouterr().out
    merged = Path("merged")
    assert load_config(merged / "config.toml") == config
    got = read_csv(merged / "trials.csv")
    assert got == read_csv(whole / "trials.csv")
    assert [r["trial_id"] for r in got] == [t.trial_id for t in trial_grid(config)]
    a = report.build_report(report.load_run(merged), n_boot=200, n_perm=200)
    b = report.build_report(report.load_run(whole), n_boot=200, n_perm=200)
    a, b = (json.loads(report.to_json(r)) for r in (a, b))
    for key in ("run", "sources"):  # the folders' own names
        a.pop(key), b.pop(key)
    assert a == b


def test_merge_keeps_the_order_the_runs_are_given_in(runs):
    _, _, _, (nosal, prior, td) = runs
    assert cli.main(["merge", str(td), str(nosal), str(prior), "--out", "merged"]) == 0
    assert load_config(Path("merged/config.toml")).trials.methods == ("TD", "NOSAL", "PRIOR")


def test_runs_that_cannot_be_merged_are_refused(runs, capsys, tmp_path):
    _, rows, _, (nosal, prior, td) = runs
    msg = fails(capsys, ["merge", str(nosal), "--out", "merged"])
    assert msg == "merge needs at least two run folders, got 1"
    longer = one_method_run(tmp_path / "longer", "TD", rows, "trials.max_actions=301")
    msg = fails(capsys, ["merge", str(nosal), str(longer), "--out", "merged"])
    assert "trials.max_actions differ (only trials.methods may)" in msg
    msg = fails(capsys, ["merge", str(nosal), str(td), str(td), "--out", "merged"])
    assert msg.startswith("method TD is in both")
    msg = fails(capsys, ["merge", str(nosal), str(prior), "--out", str(nosal)])
    assert "already holds a run" in msg
    msg = fails(capsys, ["merge", str(nosal), str(tmp_path / "none"), "--out", "merged"])
    assert "does not exist" in msg
