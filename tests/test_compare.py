"""avs-jax compare: every pair of methods against a direct float64 computation, the pairs
with NOSAL against the report's own numbers, and its refusals."""

from __future__ import annotations

import json

import numpy as np
import pytest

from avs_jax import compare, report, statistics
from avs_jax.config import load_config

from .test_report import SYNTHETIC, paired, synthetic_rows, write_run

SCALE = {"PRIOR": (0.5, 0.5), "TD": (2.0, 3.0)}
"""PRIOR's actions and time are half NOSAL's on every configuration; TD's are 2 and 3 times."""


@pytest.fixture(scope="module")
def config():
    return load_config("paper.toml", SYNTHETIC)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory, config):
    return write_run(tmp_path_factory.mktemp("compare"), config, synthetic_rows(config))


def compare_json(folder, capsys, *extra: str) -> dict:
    assert compare.main([str(folder), "--json", *extra]) == 0
    return json.loads(capsys.readouterr().out)


def pairs_of(comparison: dict, scope: str) -> dict:
    block = next(s for s in comparison["scopes"] if s["scope"] == scope)
    return {(p["method"], p["against"]): p for p in block["pairs"]}


def test_pairs_are_ordered_with_nosal_always_second():
    assert compare.method_pairs(["NOSAL", "TD", "BU"]) == [
        ("TD", "NOSAL"),
        ("BU", "NOSAL"),
        ("TD", "BU"),
    ]
    assert compare.method_pairs(["BU", "NOSAL"]) == [("BU", "NOSAL")]


def test_pairs_with_nosal_are_the_reports_numbers(run_dir, capsys):
    ours = compare_json(run_dir, capsys)
    assert report.main([str(run_dir), "--no-figures"]) == 0
    rep = json.loads((run_dir / "report.json").read_text())
    for scope in rep["scopes"]:
        mine = pairs_of(ours, scope["scope"])
        for method in ("PRIOR", "TD"):
            theirs = scope["methods"][method]["vs_baseline"]
            pair = {k: v for k, v in mine[(method, "NOSAL")].items() if k in theirs}
            assert pair == theirs


def test_a_pair_of_two_methods_matches_a_direct_computation(run_dir, config, capsys):
    stats = pytest.importorskip("scipy.stats")
    rows = synthetic_rows(config)
    ours = compare_json(run_dir, capsys, "--methods", "TD", "PRIOR")
    assert list(ours["methods"]) == ["TD", "PRIOR"]
    for scope, target in [
        ("all targets", None),
        *[(s["scope"], i) for i, s in enumerate(ours["scopes"][1:])],
    ]:
        pair = pairs_of(ours, scope)[("TD", "PRIOR")]
        td, td_base = paired(rows, "actions", "TD", target)
        prior, prior_base = paired(rows, "actions", "PRIOR", target)
        assert np.array_equal(td_base, prior_base)  # the same configurations, in key order
        d = td - prior
        assert pair["pairs"] == d.size
        assert pair["paired_test"]["mean_difference"] == pytest.approx(d.mean(), rel=1e-12)
        lo, hi = pair["paired_test"]["ci"]
        assert lo <= d.mean() <= hi
        theirs = stats.wilcoxon(d, zero_method="wilcox", correction=False, method="approx")
        assert pair["paired_test"]["wilcoxon"]["p"] == pytest.approx(theirs.pvalue, rel=1e-10)
        improvement = 100.0 * (1.0 - td.mean() / prior.mean())
        assert pair["actions"]["improvement_pct"] == pytest.approx(improvement, rel=1e-12)
        td_t, _ = paired(rows, "sim_time_s", "TD", target)
        prior_t, _ = paired(rows, "sim_time_s", "PRIOR", target)
        improvement_t = 100.0 * (1.0 - td_t.mean() / prior_t.mean())
        assert pair["time"]["improvement_pct"] == pytest.approx(improvement_t, rel=1e-9)


@pytest.fixture(scope="module")
def scaled_dir(tmp_path_factory, config):
    rows = synthetic_rows(config, scale=SCALE)
    return write_run(tmp_path_factory.mktemp("compare_scaled"), config, rows)


def test_scaled_methods_give_their_exact_ratio(scaled_dir, capsys):
    pair = pairs_of(compare_json(scaled_dir, capsys), "all targets")[("PRIOR", "TD")]
    assert pair["actions"]["improvement_pct"] == pytest.approx(75.0, rel=1e-12)
    assert pair["time"]["improvement_pct"] == pytest.approx(100 * (1 - 0.5 / 3.0), rel=1e-12)
    assert pair["paired_test"]["mean_difference"] < 0
    # Every resample keeps the ratio 0.5 / 2, so the interval is the point.
    assert pair["actions"]["ci"] == pytest.approx([75.0, 75.0], rel=1e-12)


def test_only_the_configurations_both_ran_are_paired(tmp_path, config, capsys):
    rows = synthetic_rows(config)
    td = [r for r in rows if r["method"] == "TD"]
    dropped = {r["trial_id"] for r in td[:5]}
    folder = write_run(tmp_path, config, [r for r in rows if r["trial_id"] not in dropped])
    pair = pairs_of(compare_json(folder, capsys), "all targets")[("PRIOR", "TD")]
    assert pair["pairs"] == len(td) - 5


def test_markdown_has_one_table_per_scope(run_dir, capsys):
    assert compare.main([str(run_dir)]) == 0
    text = capsys.readouterr().out
    assert text.startswith("# Paired comparisons: ")
    assert text.count("| A | B | pairs |") == 1 + 2  # all targets and the two targets
    assert "| PRIOR | NOSAL | 24 |" in text and "| PRIOR | TD | 12 |" in text  # all; one target


def test_a_run_of_one_target_has_one_table_named_for_it(tmp_path, capsys):
    config = load_config("paper.toml", [*SYNTHETIC[:2], "trials.targets=1", *SYNTHETIC[3:]])
    folder = write_run(tmp_path, config, synthetic_rows(config))
    assert compare.main([str(folder)]) == 0
    text = capsys.readouterr().out
    target = report.target_labels(config)[0]
    assert text.count("| A | B | pairs |") == 1
    assert f"## All targets (one: {target})" in text and "## Target:" not in text


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--methods", "TD", "FOO"], "--methods: FOO not in"),
        (["--methods", "TD", "TD"], "names a method twice"),
        (["--methods", "TD"], "compare needs two methods with finished trials, found TD"),
        (["--bootstrap", "0"], "--bootstrap = 0: must be >= 1"),
        (["--permutations", "-3"], "--permutations = -3: must be >= 1"),
    ],
)
def test_refusals(run_dir, capsys, extra, message):
    assert compare.main([str(run_dir), *extra]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("avs-jax compare: error: ")
    assert message in captured.err


def test_a_run_of_one_method_is_refused(tmp_path, capsys):
    config = load_config("paper.toml", [*SYNTHETIC[1:], "trials.methods=['TD']"])
    folder = write_run(tmp_path, config, synthetic_rows(config))
    assert compare.main([str(folder)]) == 2
    assert "found TD" in capsys.readouterr().err


def test_seed_means_average_each_configurations_seeds(config):
    rows = [r for r in synthetic_rows(config) if r["method"] == "TD"]
    means = compare.seed_means(rows)
    assert len(means) == 2 * 2 * 3  # layouts x targets x starts
    for m in means:
        group = [
            r
            for r in rows
            if (r["layout"], r["target"], r["start"]) == (m["layout"], m["target"], m["start"])
        ]
        assert m["seeds"] == len(group) == 2 and m["seed"] == compare.SEED_MEAN
        assert m["actions"] == pytest.approx(np.mean([float(r["actions"]) for r in group]))
        assert m["sim_time_s"] == pytest.approx(np.mean([r["sim_time_s"] for r in group]))
    with pytest.raises(report.ReportError, match="one method"):
        compare.seed_means(synthetic_rows(config))


def test_seed_means_pair_configurations_not_trials(run_dir, config, capsys):
    stats = pytest.importorskip("scipy.stats")
    ours = compare_json(run_dir, capsys, "--seed-means", "--methods", "TD", "NOSAL")
    assert ours["paired_on"] == "seed means of configurations"
    pair = pairs_of(ours, "all targets")[("TD", "NOSAL")]
    rows = synthetic_rows(config)

    def per_configuration(method):
        out = {}
        for r in rows:
            if r["method"] == method:
                out.setdefault((r["layout"], r["target"], r["start"]), []).append(r["actions"])
        return {k: np.mean(np.array(v, np.float64)) for k, v in sorted(out.items())}

    td, nosal = per_configuration("TD"), per_configuration("NOSAL")
    d = np.array([td[k] - nosal[k] for k in td])
    assert pair["pairs"] == 12
    assert pair["paired_test"]["mean_difference"] == pytest.approx(d.mean(), rel=1e-12)
    theirs = stats.wilcoxon(d, zero_method="wilcox", correction=False, method="approx")
    assert pair["paired_test"]["wilcoxon"]["p"] == pytest.approx(theirs.pvalue, rel=1e-10)
    by_trial = pairs_of(compare_json(run_dir, capsys, "--methods", "TD", "NOSAL"), "all targets")
    assert by_trial[("TD", "NOSAL")]["pairs"] == 24
    assert compare.main([str(run_dir), "--seed-means"]) == 0
    assert "averaged over the seeds of a configuration first" in capsys.readouterr().out


def test_seed_means_average_only_the_seeds_both_methods_ran(config):
    rows = synthetic_rows(config)
    td = [r for r in rows if r["method"] == "TD"]
    nosal = [r for r in rows if r["method"] == "NOSAL" and r["seed"] == 0]
    td_common, nosal_common = compare.common_trials(td, nosal)
    assert {r["seed"] for r in td_common} == {0} and len(td_common) == len(nosal) == 12
    assert nosal_common == nosal
    means = compare.seed_means(td_common)
    assert all(m["seeds"] == 1 for m in means)


@pytest.fixture(scope="module")
def ablated_dir(tmp_path_factory, config):
    """NOSAL and TD on the synthetic grid with the angle model's peak at 1 and other rows."""
    ablated = load_config(
        "paper.toml", [*SYNTHETIC, "trials.methods=['NOSAL', 'TD']", "sensor.angle_peak_one=true"]
    )
    return write_run(tmp_path_factory.mktemp("ablated"), ablated, synthetic_rows(ablated, seed=2))


def by_key(rows: list[dict], method: str, column: str) -> dict[tuple, float]:
    return {report.pair_key(r): float(r[column]) for r in rows if r["method"] == method}


def test_a_run_against_another_pairs_each_method_with_itself(ablated_dir, run_dir, config, capsys):
    stats = pytest.importorskip("scipy.stats")
    ours = compare_json(ablated_dir, capsys, "--against", str(run_dir))
    assert ours["methods"] == ["NOSAL", "TD"]  # PRIOR: not in the ablated run
    assert ours["differences"] == [
        {"value": "sensor.angle_peak_one", "run": True, "against": False}
    ]
    mine = report.load_run(ablated_dir).rows
    theirs = synthetic_rows(config)
    for method in ("NOSAL", "TD"):
        pair = pairs_of(ours, "all targets")[(method, method)]
        a, b = (by_key(rows, method, "actions") for rows in (mine, theirs))
        keys = sorted(a)
        d = np.array([a[k] - b[k] for k in keys], np.float64)
        assert pair["pairs"] == d.size == 24
        assert pair["paired_test"]["mean_difference"] == pytest.approx(d.mean(), rel=1e-12)
        expected = stats.wilcoxon(d, zero_method="wilcox", correction=False, method="approx")
        assert pair["paired_test"]["wilcoxon"]["p"] == pytest.approx(expected.pvalue, rel=1e-10)
        mean_a, mean_b = np.mean([a[k] for k in keys]), np.mean([b[k] for k in keys])
        assert pair["actions"]["improvement_pct"] == pytest.approx(
            100.0 * (1.0 - mean_a / mean_b), rel=1e-12
        )
        found_a, found_b = (by_key(rows, method, "found") for rows in (mine, theirs))
        only_a = sum(bool(found_a[k]) and not found_b[k] for k in keys)
        only_b = sum(bool(found_b[k]) and not found_a[k] for k in keys)
        assert pair["found"] == {
            "pairs": 24,
            "found_a": int(sum(found_a[k] for k in keys)),
            "found_b": int(sum(found_b[k] for k in keys)),
            "only_a": only_a,
            "only_b": only_b,
            "mcnemar_p": statistics.mcnemar_exact_p(only_a, only_b),
        }
        assert only_a + only_b > 0  # the synthetic rows do disagree, so the counts are tested
    assert compare.main([str(ablated_dir), "--against", str(run_dir)]) == 0
    text = capsys.readouterr().out
    assert "differ in: sensor.angle_peak_one = true (A) against false (B)." in text
    assert "| TD | TD | 24 |" in text and "| NOSAL | NOSAL | 12 |" in text
    td = pairs_of(ours, "all targets")[("TD", "TD")]["found"]
    cell = f"| {td['found_a']} \\ {td['found_b']} ({td['only_a']} \\ {td['only_b']}), p = "
    assert cell in text


def test_a_run_against_itself_differs_in_nothing(run_dir, capsys):
    ours = compare_json(run_dir, capsys, "--against", str(run_dir), "--seed-means")
    assert ours["differences"] == [] and ours["methods"] == ["NOSAL", "PRIOR", "TD"]
    for scope in ours["scopes"]:
        for pair in scope["pairs"]:
            assert pair["paired_test"]["mean_difference"] == 0.0
            assert pair["actions"]["improvement_pct"] == 0.0


@pytest.mark.parametrize(
    ("override", "extra", "message"),
    [
        (
            "trials.start_turn_deg=90",
            [],
            "its trials.start_turn_deg differs from",
        ),
        ("trials.methods=['BU']", [], "have no method with finished trials in common"),
        ("trials.methods=['TD']", ["--methods", "PRIOR"], "--methods: PRIOR not finished in both"),
    ],
)
def test_runs_that_cannot_be_paired_are_refused(
    run_dir, tmp_path, capsys, override, extra, message
):
    other = load_config("paper.toml", [*SYNTHETIC, override])
    folder = write_run(tmp_path / "other", other, synthetic_rows(other))
    assert compare.main([str(folder), "--against", str(run_dir), *extra]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.startswith("avs-jax compare: error: ")
    assert message in captured.err


def test_one_seed_range_gives_the_numbers_of_a_run_of_those_seeds_alone(
    run_dir, config, tmp_path, capsys
):
    alone = write_run(
        tmp_path / "seed1", config, [r for r in synthetic_rows(config) if r["seed"] == 1]
    )
    cut = compare_json(run_dir, capsys, "--seeds", "1")
    whole = compare_json(alone, capsys)
    assert cut["seeds"] == [1, 1] and "seeds" not in whole
    assert cut["scopes"] == whole["scopes"]
    assert pairs_of(cut, "all targets")[("TD", "NOSAL")]["pairs"] == 12
    assert (
        compare_json(run_dir, capsys, "--seeds", "0-1")["scopes"]
        == (compare_json(run_dir, capsys)["scopes"])
    )
    assert compare.main([str(run_dir), "--seeds", "1", "--seed-means"]) == 0
    assert "averaged over the seeds of a configuration first, of seed 1 only." in (
        capsys.readouterr().out
    )
    assert compare.main([str(run_dir), "--seeds", "0-1"]) == 0
    assert "(layout, target, start, seed) both ran, of seeds 0 to 1 only." in (
        capsys.readouterr().out
    )


def test_a_seed_range_cuts_both_runs_of_an_ablation(ablated_dir, run_dir, capsys):
    ours = compare_json(ablated_dir, capsys, "--against", str(run_dir), "--seeds", "0")
    assert ours["seeds"] == [0, 0]
    assert pairs_of(ours, "all targets")[("TD", "TD")]["pairs"] == 12


@pytest.mark.parametrize(
    ("value", "message"),
    [
        ("2-1", "--seeds = '2-1' is not allowed: one seed (8) or a range FIRST-LAST"),
        ("a", "--seeds = 'a' is not allowed"),
        ("-1", "--seeds = '-1' is not allowed"),
        ("1-", "--seeds = '1-' is not allowed"),
        ("5-9", "has no finished trial of seeds 5 to 9 (its seeds: 0 to 1)"),
        ("7", "has no finished trial of seed 7 (its seeds: 0 to 1)"),
    ],
)
def test_a_bad_seed_range_is_refused(run_dir, capsys, value, message):
    assert compare.main([str(run_dir), "--seeds", value]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.startswith("avs-jax compare: error: ")
    assert message in captured.err


def test_seeds_are_named_in_spans_of_consecutive_ones():
    assert compare.seed_spans([0, 1, 2, 5, 7, 8]) == "0 to 2, 5, 7 to 8"
    assert compare.seed_spans([3]) == "3" and compare.seed_spans([]) == "none"
