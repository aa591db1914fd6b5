"""avs-jax contrast: the difference of two paired effects against a direct float64
computation, exact cases, seed means, and its refusals."""

from __future__ import annotations

import json

import numpy as np
import pytest

from avs_jax import contrast, report
from avs_jax.config import load_config

from .test_report import SYNTHETIC, synthetic_rows, write_run

SWITCH = "sensor.range_cutoff=false"
SETTING = "planner.restarts=8"


def config_of(*overrides: str):
    return load_config("paper.toml", [*SYNTHETIC, "trials.methods=['NOSAL', 'TD']", *overrides])


@pytest.fixture(scope="module")
def four(tmp_path_factory):
    """Runs A (switch, first setting), B (first setting), C (switch), D (neither), each of
    its own random rows on the same synthetic grid."""
    root = tmp_path_factory.mktemp("contrast")
    specs = {"A": (SWITCH, SETTING), "B": (SETTING,), "C": (SWITCH,), "D": ()}
    return {
        side: write_run(root / side, config_of(*o), synthetic_rows(config_of(*o), seed=s))
        for s, (side, o) in enumerate(specs.items(), start=3)
    }


def contrast_json(capsys, *argv: str) -> dict:
    assert contrast.main([*argv, "--json"]) == 0
    return json.loads(capsys.readouterr().out)


def block_of(result: dict, scope: str, method: str) -> dict:
    s = next(s for s in result["scopes"] if s["scope"] == scope)
    return next(m for m in s["methods"] if m["method"] == method)


def by_key(folder, method: str, column: str) -> dict[tuple, float]:
    rows = report.load_run(folder).rows
    return {report.pair_key(r): float(r[column]) for r in rows if r["method"] == method}


def test_contrast_matches_a_direct_computation(four, capsys):
    stats = pytest.importorskip("scipy.stats")
    result = contrast_json(capsys, *(str(four[s]) for s in "ABCD"))
    assert result["methods"] == ["NOSAL", "TD"]
    assert result["differences"] == {
        "A against B": [{"value": "sensor.range_cutoff", "run": False, "against": True}],
        "C against D": [{"value": "sensor.range_cutoff", "run": False, "against": True}],
        "A against C": [{"value": "planner.restarts", "run": 8, "against": 16}],
    }
    for method in ("NOSAL", "TD"):
        block = block_of(result, "all targets", method)
        actions = [by_key(four[s], method, "actions") for s in "ABCD"]
        keys = sorted(actions[0])
        a, b, c, d = (np.array([v[k] for k in keys]) for v in actions)
        e = (a - b) - (c - d)
        assert block["pairs"] == e.size == 24
        assert block["effect_ab"]["mean"] == pytest.approx((a - b).mean(), rel=1e-12)
        assert block["effect_cd"]["mean"] == pytest.approx((c - d).mean(), rel=1e-12)
        assert block["contrast"]["mean"] == pytest.approx(e.mean(), rel=1e-12)
        lo, hi = block["contrast"]["ci"]
        assert lo <= e.mean() <= hi and lo < hi
        theirs = stats.wilcoxon(e, zero_method="wilcox", correction=False, method="approx")
        assert block["contrast"]["wilcoxon"]["p"] == pytest.approx(theirs.pvalue, rel=1e-10)
        found = [by_key(four[s], method, "found") for s in "ABCD"]
        fa, fb, fc, fd = (np.array([v[k] for k in keys]) for v in found)
        assert [block["found"][s] for s in "ABCD"] == [int(f.sum()) for f in (fa, fb, fc, fd)]
        finds = (fa - fb) - (fc - fd)
        assert block["found"]["contrast"]["mean"] == pytest.approx(finds.mean(), abs=1e-12)
        assert np.any(finds != 0)  # the rows disagree in finds, so the counts are tested


def test_a_pair_against_itself_contrasts_to_zero(four, capsys):
    result = contrast_json(capsys, *(str(four[s]) for s in "ABAB"))
    for scope in result["scopes"]:
        for block in scope["methods"]:
            assert block["contrast"]["mean"] == 0.0 and block["contrast"]["ci"] == [0.0, 0.0]
            assert block["contrast"]["wilcoxon"]["n"] == 0
            assert block["contrast"]["sign_flip_p"] == 1.0
            assert block["effect_ab"] == block["effect_cd"]


def test_a_constant_shift_is_the_contrast_with_a_point_interval(four, tmp_path, capsys):
    config = config_of(SWITCH, SETTING)
    rows = [dict(r) for r in report.load_run(four["B"]).rows]
    for r in rows:
        r["actions"] = int(r["actions"]) + 10
    shifted = write_run(tmp_path / "shifted", config, rows)
    result = contrast_json(capsys, str(shifted), str(four["B"]), str(four["D"]), str(four["D"]))
    block = block_of(result, "all targets", "TD")
    assert block["effect_ab"]["mean"] == pytest.approx(10.0, rel=1e-12)
    assert block["effect_cd"]["mean"] == 0.0
    assert block["contrast"]["ci"] == pytest.approx([10.0, 10.0], rel=1e-12)
    assert block["contrast"]["sign_flip_p"] < 1e-3


def test_seed_means_pair_configurations(four, capsys):
    result = contrast_json(capsys, *(str(four[s]) for s in "ABCD"), "--seed-means")
    assert result["paired_on"] == "seed means of configurations"
    block = block_of(result, "all targets", "TD")
    actions = [by_key(four[s], "TD", "actions") for s in "ABCD"]

    def per_configuration(values):
        out: dict[tuple, list[float]] = {}
        for k, v in values.items():
            out.setdefault(k[:3], []).append(v)
        return {k: np.mean(v) for k, v in sorted(out.items())}

    a, b, c, d = (per_configuration(v) for v in actions)
    e = np.array([(a[k] - b[k]) - (c[k] - d[k]) for k in a])
    assert block["pairs"] == e.size == 12
    assert block["contrast"]["mean"] == pytest.approx(e.mean(), rel=1e-12)
    assert block["found"]["trials"] == 24  # finds stay counted on trials


def test_a_seed_range_cuts_all_four(four, capsys):
    result = contrast_json(capsys, *(str(four[s]) for s in "ABCD"), "--seeds", "1")
    assert result["seeds"] == [1, 1]
    assert block_of(result, "all targets", "TD")["pairs"] == 12


def test_markdown_names_the_runs_their_differences_and_one_table_per_scope(four, capsys):
    assert contrast.main([str(four[s]) for s in "ABCD"]) == 0
    text = capsys.readouterr().out
    assert text.startswith("# Contrast of two effects: (A − B) − (C − D)")
    assert f"- C: {four['C']}" in text
    assert "- A against C: planner.restarts = 8 (A) against 16 (C)." in text
    assert text.count("| method | pairs |") == 1 + 2  # all targets and the two targets
    assert "| TD | 24 |" in text and "| TD | 12 |" in text


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--methods", "PRIOR"], "--methods: PRIOR not finished in all four runs"),
        (["--methods", "TD", "TD"], "names a method twice"),
        (["--bootstrap", "0"], "--bootstrap = 0: must be >= 1"),
        (["--permutations", "-3"], "--permutations = -3: must be >= 1"),
        (["--seeds", "4-2"], "--seeds = '4-2' is not allowed"),
        (["--seeds", "7"], "has no finished trial of seed 7"),
    ],
)
def test_refusals(four, capsys, extra, message):
    assert contrast.main([*(str(four[s]) for s in "ABCD"), *extra]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.startswith("avs-jax contrast: error: ")
    assert message in captured.err


def test_runs_of_other_trials_are_refused(four, tmp_path, capsys):
    turned = {}
    for side, overrides in (("C", (SWITCH,)), ("D", ())):
        other = config_of(*overrides, "trials.start_turn_deg=90")
        turned[side] = write_run(tmp_path / side, other, synthetic_rows(other))
    assert contrast.main([str(four["A"]), str(turned["C"]), str(turned["C"]), str(four["D"])]) == 2
    err = capsys.readouterr().err
    assert f"B = {turned['C']}: its trials.start_turn_deg differs from {four['A']}'s" in err
    assert contrast.main([str(four["A"]), str(four["B"]), str(turned["C"]), str(turned["D"])]) == 2
    err = capsys.readouterr().err
    assert f"C = {turned['C']}: its trials.start_turn_deg differs from {four['A']}'s" in err
    bu = config_of("trials.methods=['BU']")
    folder = write_run(tmp_path / "bu", bu, synthetic_rows(bu))
    assert contrast.main([str(four["A"]), str(four["B"]), str(four["C"]), str(folder)]) == 2
    assert "no method with finished trials in all of them" in capsys.readouterr().err


def test_runs_without_a_common_trial_give_empty_rows(four, tmp_path, capsys):
    later = config_of("trials.first_seed=2")
    folder = write_run(tmp_path / "later", later, synthetic_rows(later))
    argv = [str(four["A"]), str(four["B"]), str(four["C"]), str(folder)]
    block = block_of(contrast_json(capsys, *argv), "all targets", "TD")
    assert block["pairs"] == 0 and block["found"]["trials"] == 0
    assert block["contrast"]["mean"] is None and block["contrast"]["wilcoxon"]["n"] == 0
    assert contrast.main(argv) == 0
    assert "| TD | 0 | - [-, -] | - [-, -] | - [-, -] | - | - | 0 \\ 0 \\ 0 \\ 0 |" in (
        capsys.readouterr().out
    )


def test_cd_methods_contrast_a_switch_on_two_methods(four, capsys):
    result = contrast_json(
        capsys, *(str(four[s]) for s in "ABAB"), "--methods", "TD", "--cd-methods", "NOSAL"
    )
    assert result["methods"] == ["TD"] and result["cd_methods"] == ["NOSAL"]
    block = block_of(result, "all targets", "TD")
    assert block["cd_method"] == "NOSAL"
    a_td, b_td, a_nosal, b_nosal = (
        by_key(four[s], m, "actions")
        for s, m in (("A", "TD"), ("B", "TD"), ("A", "NOSAL"), ("B", "NOSAL"))
    )
    keys = sorted(a_td)
    gap_with, gap_without = (
        np.array([x[k] - y[k] for k in keys]) for x, y in ((a_td, a_nosal), (b_td, b_nosal))
    )
    e = np.array([(a_td[k] - b_td[k]) - (a_nosal[k] - b_nosal[k]) for k in keys])
    assert block["pairs"] == e.size == 24
    assert block["contrast"]["mean"] == pytest.approx(e.mean(), rel=1e-12)
    # the contrast is the switch's change of the gap TD - NOSAL, and it is not 0 here
    assert e == pytest.approx(gap_with - gap_without, abs=1e-12) and np.any(e != 0)
    assert (
        contrast.main([*(str(four[s]) for s in "ABAB"), "--methods", "TD", "--cd-methods", "NOSAL"])
        == 0
    )
    assert "| TD \\ NOSAL | 24 |" in capsys.readouterr().out


def test_cd_methods_equal_to_methods_give_the_plain_contrast(four, capsys):
    plain = contrast_json(capsys, *(str(four[s]) for s in "ABCD"), "--methods", "TD")
    same = contrast_json(
        capsys, *(str(four[s]) for s in "ABCD"), "--methods", "TD", "--cd-methods", "TD"
    )
    assert block_of(same, "all targets", "TD")["contrast"]["mean"] == pytest.approx(
        block_of(plain, "all targets", "TD")["contrast"]["mean"], rel=1e-12
    )


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--cd-methods", "TD"], "--cd-methods needs --methods"),
        (["--methods", "TD", "--cd-methods", "TD", "NOSAL"], "names 2 method(s) for the 1"),
        (["--methods", "TD", "--cd-methods", "PRIOR"], "--cd-methods: PRIOR not finished"),
        (["--methods", "PRIOR", "--cd-methods", "TD"], "PRIOR not finished in A and B"),
    ],
)
def test_cd_methods_refusals(four, capsys, extra, message):
    assert contrast.main([*(str(four[s]) for s in "ABCD"), *extra]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and message in captured.err
