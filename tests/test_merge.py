"""avs-jax merge: runs made method by method, layout range by layout range, or seed range by
seed range, give the run made with all of them at once, row for row and report for report;
and the refusals."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from avs_jax import cli, report, sharding
from avs_jax.config import load_config
from avs_jax.experiments import read_csv, trial_grid

from .test_cli_errors import fails
from .test_report import SYNTHETIC, synthetic_rows, write_run


def part_run(folder: Path, rows: list[dict], *overrides: str) -> Path:
    """The rows of the grid that ``overrides`` (on the synthetic grid) give, as a run of
    their own (trial ids of its own grid)."""
    config = load_config("paper.toml", [*SYNTHETIC, *overrides])
    ids = {(t.method, t.layout, t.target, t.start, t.seed): t.trial_id for t in trial_grid(config)}
    key = ("method", "layout", "target", "start", "seed")
    mine = [{**r, "trial_id": ids[k]} for r in rows if (k := tuple(r[c] for c in key)) in ids]
    return write_run(folder, config, sorted(mine, key=lambda r: r["trial_id"]))


def one_method_run(folder: Path, method: str, rows: list[dict], *extra: str) -> Path:
    """The rows of ``method`` as a run of that method alone."""
    return part_run(folder, rows, f"trials.methods=['{method}']", *extra)


def same_report(a: Path, b: Path) -> bool:
    """Whether two run folders give the same report, the folders' own names aside."""
    reports = [report.build_report(report.load_run(d), n_boot=200, n_perm=200) for d in (a, b)]
    reports = [json.loads(report.to_json(r)) for r in reports]
    for r in reports:
        r.pop("run"), r.pop("sources")
    return reports[0] == reports[1]


def merges_into_whole(run_dirs, config, whole: Path, capsys) -> Path:
    """``avs-jax merge RUN_DIRS --out merged``: check that it gives the whole run (config, rows
    and report) and return the merged folder."""
    assert cli.main(["merge", *map(str, run_dirs), "--out", "merged"]) == 0
    assert "72 trials of NOSAL, PRIOR, TD" in capsys.readouterr().out
    merged = Path("merged")
    assert load_config(merged / "config.toml") == config
    assert read_csv(merged / "trials.csv") == read_csv(whole / "trials.csv")
    assert same_report(merged, whole)
    return merged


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
    assert same_report(merged, whole)


def test_runs_of_layout_ranges_merge_into_the_run_over_all_layouts(runs, capsys):
    config, rows, whole, _ = runs
    first = part_run(Path("first"), rows, "trials.layouts=1")
    nosal = part_run(
        Path("nosal"),
        rows,
        *("trials.first_layout=1", "trials.layouts=1"),
        "trials.methods=['NOSAL']",
    )
    rest = part_run(
        Path("rest"),
        rows,
        *("trials.first_layout=1", "trials.layouts=1"),
        "trials.methods=['PRIOR', 'TD']",
        "trials.chunk_size=7",  # batching changes no record; the merge keeps the first's
    )
    assert {r["layout"] for r in read_csv(nosal / "trials.csv")} == {1}
    merges_into_whole([first, nosal, rest], config, whole, capsys)


def test_runs_of_seed_ranges_merge_into_the_run_over_all_seeds(runs, capsys):
    """A run extended by later seeds (``trials.first_seed``) merges into the run that had
    them all."""
    config, rows, whole, _ = runs
    first = part_run(Path("first"), rows, "trials.seeds=1")
    later = part_run(Path("later"), rows, "trials.first_seed=1", "trials.seeds=1")
    assert {r["seed"] for r in read_csv(later / "trials.csv")} == {1}
    merged = merges_into_whole([first, later], config, whole, capsys)
    assert "seeds 1-1 from later" in (merged / "config.toml").read_text()


def test_runs_of_start_ranges_merge_into_the_run_over_all_starts(runs, capsys):
    """A grid run start draw by start draw (``trials.first_start``), with the methods split
    differently in each part, merges into the run that had every start."""
    config, rows, whole, _ = runs
    first = part_run(Path("first"), rows, "trials.starts=1")
    later_nosal = part_run(
        Path("later_nosal"),
        rows,
        *("trials.first_start=1", "trials.starts=2"),
        "trials.methods=['NOSAL']",
    )
    later_rest = part_run(
        Path("later_rest"),
        rows,
        *("trials.first_start=1", "trials.starts=2"),
        "trials.methods=['PRIOR', 'TD']",
    )
    assert {r["start"] for r in read_csv(later_nosal / "trials.csv")} == {1, 2}
    merged = merges_into_whole([first, later_nosal, later_rest], config, whole, capsys)
    assert "starts 1-2 from later_nosal" in (merged / "config.toml").read_text()
    msg = fails(capsys, ["merge", str(first), str(whole), "--out", "again"])
    assert msg.startswith("method NOSAL on layout 0, start 0, seed 0 is in both")


def test_a_run_made_in_shards_merges_as_its_shards_together_would(runs, capsys):
    """A multi-process run (shard-K-of-N folders, no trials.csv of its own) merges with a
    run of later seeds, as ``avs-jax report`` reads it."""
    config, rows, whole, _ = runs
    first = part_run(Path("first"), rows, "trials.seeds=1")
    first_rows = read_csv(first / "trials.csv")
    sharded = Path("sharded")
    for k in range(2):
        write_run(
            sharding.shard_dir(sharded, k, 2), load_config(first / "config.toml"), first_rows[k::2]
        )
    later = part_run(Path("later"), rows, "trials.first_seed=1", "trials.seeds=1")
    assert not (sharded / "trials.csv").exists()
    merges_into_whole([sharded, later], config, whole, capsys)


def test_a_method_missing_on_some_layouts_is_reported_as_missing_trials(runs):
    config, rows, _, _ = runs
    both = part_run(Path("both"), rows, "trials.methods=['NOSAL']")
    td = part_run(Path("td"), rows, "trials.methods=['TD']", "trials.layouts=1")
    assert cli.main(["merge", str(both), str(td), "--out", "merged"]) == 0
    got = report.build_report(report.load_run("merged"), n_boot=50, n_perm=50)
    assert got["trials"] == 24 + 12 and got["expected_trials"] == 48
    assert load_config(Path("merged/config.toml")).trials.layouts == 2


def test_merge_keeps_the_order_the_runs_are_given_in(runs):
    _, _, _, (nosal, prior, td) = runs
    assert cli.main(["merge", str(td), str(nosal), str(prior), "--out", "merged"]) == 0
    assert load_config(Path("merged/config.toml")).trials.methods == ("TD", "NOSAL", "PRIOR")


def test_methods_taken_from_a_merged_run_join_other_runs_as_their_own_runs_would(runs, capsys):
    """``--methods`` takes a run apart: NOSAL and TD taken from the whole run, with the
    later seeds of the same methods, give the merge of the one-method runs of all seeds."""
    config, rows, whole, _ = runs
    first = part_run(Path("first"), rows, "trials.seeds=1")
    later = part_run(Path("later"), rows, "trials.first_seed=1", "trials.seeds=1")
    argv = ["merge", str(first), str(later), "--methods", "TD", "NOSAL", "--out", "picked"]
    assert cli.main(argv) == 0
    assert "48 trials of NOSAL, TD" in capsys.readouterr().out
    picked = Path("picked")
    assert load_config(picked / "config.toml").trials.methods == ("TD", "NOSAL")
    td, nosal = (one_method_run(Path(f"only_{m}"), m, rows) for m in ("TD", "NOSAL"))
    assert cli.main(["merge", str(td), str(nosal), "--out", "parts"]) == 0
    assert read_csv(picked / "trials.csv") == read_csv(Path("parts/trials.csv"))
    assert same_report(picked, Path("parts"))
    assert cli.main(["merge", str(whole), "--methods", "PRIOR", "--out", "prior"]) == 0
    assert read_csv(Path("prior/trials.csv")) == read_csv(
        one_method_run(Path("only_prior"), "PRIOR", rows) / "trials.csv"
    )


def test_runs_that_sum_saliency_in_another_order_merge_and_say_so(runs, capsys):
    """``belief.saliency_sum`` changes a record only as another card does, so runs made with
    different sums merge (a GPU run's scatter seeds with its later product seeds), and the
    merged config's notes say which run summed how."""
    config, rows, whole, _ = runs
    first = part_run(Path("first"), rows, "trials.seeds=1", "belief.saliency_sum=scatter")
    later = part_run(Path("later"), rows, "trials.first_seed=1", "trials.seeds=1")
    assert cli.main(["merge", str(first), str(later), "--out", "merged"]) == 0
    text = Path("merged/config.toml").read_text()
    assert ", belief.saliency_sum scatter from first" in text
    assert "seeds 1-1, belief.saliency_sum auto from later" in text
    assert load_config(Path("merged/config.toml")).belief.saliency_sum == "scatter"
    assert read_csv(Path("merged/trials.csv")) == read_csv(whole / "trials.csv")


def test_a_merge_of_merges_keeps_the_notes_of_its_parts(runs):
    """Seeds added to a merged run: the new notes name the merged run and, under it, the
    parts it was made of."""
    _, _, _, (nosal, prior, td) = runs
    first = Path("first")
    assert cli.main(["merge", str(nosal), str(td), "--out", str(first)]) == 0
    assert cli.main(["merge", str(first), str(prior), "--out", "again"]) == 0
    notes = [line for line in Path("again/config.toml").read_text().splitlines() if "#" in line]
    assert notes == [
        "# merged: NOSAL, TD, layouts 0-1 from first",
        f"#   merged: NOSAL, layouts 0-1 from {nosal}",
        f"#   merged: TD, layouts 0-1 from {td}",
        f"# merged: PRIOR, layouts 0-1 from {prior}",
    ]


def test_methods_that_no_run_holds_are_refused(runs, capsys):
    _, _, whole, (nosal, _, td) = runs
    msg = fails(capsys, ["merge", str(whole), "--methods", "BU", "--out", "merged"])
    assert msg == "--methods holds 'BU', which none of the runs ran; allowed: NOSAL, PRIOR, TD"
    msg = fails(capsys, ["merge", str(nosal), str(td), "--methods", "TD", "--out", "merged"])
    assert msg == f"{nosal} holds none of --methods TD (it ran NOSAL); leave it out"
    msg = fails(capsys, ["merge", str(whole), "--methods", "TD", "TD", "--out", "merged"])
    assert msg == "--methods names TD more than once"
    assert not Path("merged").exists()


def test_a_merge_of_unequal_seeds_takes_the_missing_seeds_from_another_run(runs, capsys, tmp_path):
    config, rows, whole, (nosal, prior, td) = runs
    td0 = part_run(tmp_path / "td0", rows, "trials.methods=['TD']", "trials.seeds=1")
    td1 = part_run(
        tmp_path / "td1", rows, "trials.methods=['TD']", "trials.first_seed=1", "trials.seeds=1"
    )
    parts = [str(nosal), str(prior), str(td0)]
    assert cli.main(["merge", *parts, "--out", str(tmp_path / "uneven")]) == 0
    capsys.readouterr()
    uneven = report.load_run(tmp_path / "uneven")
    assert uneven.config.trials.seeds == 2  # its config spans TD's seed 1, which it lacks
    assert {r["seed"] for r in uneven.rows if r["method"] == "TD"} == {0}
    merges_into_whole([tmp_path / "uneven", td1], config, whole, capsys)
    msg = fails(capsys, ["merge", str(tmp_path / "uneven"), str(td), "--out", "again"])
    assert msg.startswith("method TD on layout 0, start 0, seed 0 is in both")


def test_runs_that_cannot_be_merged_are_refused(runs, capsys, tmp_path):
    _, rows, _, (nosal, prior, td) = runs
    msg = fails(capsys, ["merge", str(nosal), "--out", "merged"])
    assert msg == "merge needs at least two run folders, got 1"
    longer = one_method_run(tmp_path / "longer", "TD", rows, "trials.max_actions=301")
    msg = fails(capsys, ["merge", str(nosal), str(longer), "--out", "merged"])
    only = (
        "(only trials.methods, trials.first_layout, trials.layouts, trials.first_start, "
        "trials.starts, trials.first_seed, trials.seeds, trials.chunk_size, trials.trace, "
        "belief.saliency_sum may)"
    )
    assert f"trials.max_actions differ {only}" in msg
    msg = fails(capsys, ["merge", str(nosal), str(td), str(td), "--out", "merged"])
    assert msg.startswith("method TD on layout 0, start 0, seed 0 is in both")
    layout1 = part_run(tmp_path / "layout1", rows, "trials.first_layout=1", "trials.layouts=1")
    msg = fails(capsys, ["merge", str(nosal), str(layout1), "--out", "merged"])
    assert msg.startswith("method NOSAL on layout 1, start 0, seed 0 is in both")
    seed1 = part_run(tmp_path / "seed1", rows, "trials.first_seed=1", "trials.seeds=1")
    msg = fails(capsys, ["merge", str(nosal), str(seed1), "--out", "merged"])
    assert msg.startswith("method NOSAL on layout 0, start 0, seed 1 is in both")
    seed0 = part_run(tmp_path / "seed0", rows, "trials.seeds=1")
    start0 = part_run(tmp_path / "start0", rows, "trials.starts=1")
    gaps = (
        ("layout", nosal, 1, "0, 1, 3"),
        ("start", start0, 0, "0, 3"),
        ("seed", seed0, 0, "0, 3"),
    )
    for name, near, gap, held in gaps:
        far = load_config("paper.toml", [*SYNTHETIC, f"trials.first_{name}=3", f"trials.{name}s=1"])
        far_run = write_run(tmp_path / f"far_{name}", far, synthetic_rows(far))
        msg = fails(capsys, ["merge", str(near), str(far_run), "--out", "merged"])
        assert msg == (
            f"the runs' {name}s leave a gap after {name} {gap} (they hold {name}s "
            f"{held}); the merged {name}s must be consecutive"
        )
    msg = fails(capsys, ["merge", str(nosal), str(prior), "--out", str(nosal)])
    assert "already holds a run" in msg
    msg = fails(capsys, ["merge", str(nosal), str(tmp_path / "none"), "--out", "merged"])
    assert "does not exist" in msg
