"""avs-jax power: the run's own p-values are compare's, constant differences give exact
powers against a float64 reference (shifted to a given mean difference too), more seeds
raise the power of a consistent lead on trial pairs, the draws are seeded and paired, and
bad input is refused before any draw."""

from __future__ import annotations

import json

import numpy as np
import pytest

from avs_jax import compare, power
from avs_jax.config import load_config
from avs_jax.report import load_run

from .test_report import SYNTHETIC, synthetic_rows, write_run

SHIFTS = np.array([5, -4, 3, -2, 6, 1, 7, -1, 2, 8, -3, 4], np.float64)
"""TD − NOSAL in actions of each of the 12 configurations (2 layouts x 2 targets x 3
starts): the Wilcoxon p of these 12 is 0.099, of them repeated twice 0.019."""


@pytest.fixture(scope="module")
def config():
    return load_config("paper.toml", SYNTHETIC)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory, config):
    return write_run(tmp_path_factory.mktemp("power"), config, synthetic_rows(config))


def rows_of(method: str, actions: dict[tuple, float]) -> list[dict]:
    """Trial rows of one method from {(layout, target, start, seed): actions}."""
    return [
        dict(method=method, layout=k[0], target=k[1], start=k[2], seed=k[3], actions=a)
        for k, a in actions.items()
    ]


def shifted(seeds: int, noise: float = 0.0, rng_seed: int = 0) -> tuple[list[dict], list[dict]]:
    """(TD rows, NOSAL rows) on the 12 configurations x ``seeds``: TD = NOSAL + the
    configuration's shift in :data:`SHIFTS`, plus Gaussian noise of std ``noise``."""
    rng = np.random.default_rng(rng_seed)
    keys = [(la, t, s) for la in range(2) for t in range(2) for s in range(3)]
    nosal, td = {}, {}
    for c, key in enumerate(keys):
        for seed in range(seeds):
            base = float(rng.integers(50, 250))
            nosal[(*key, seed)] = base
            td[(*key, seed)] = base + SHIFTS[c] + (noise * rng.standard_normal() if noise else 0.0)
    return rows_of("TD", td), rows_of("NOSAL", nosal)


def test_constant_differences_give_exact_powers(capsys):
    stats = pytest.importorskip("scipy.stats")
    td, nosal = shifted(seeds=3)
    counts = [1, 2, 4, 8]
    out = power.pair_power(td, nosal, counts, 50, 0.05, np.random.default_rng(0))
    assert out["configurations"] == 12 and out["seeds_now"] == [3, 3]
    means_p = stats.wilcoxon(SHIFTS, correction=False, method="approx").pvalue
    assert out["p_now"]["configuration_means"] == pytest.approx(means_p, rel=1e-12)
    for s, row in zip(counts, out["by_seeds"], strict=True):
        trials_p = stats.wilcoxon(np.repeat(SHIFTS, s), correction=False, method="approx").pvalue
        assert row["seeds"] == s
        assert row["median_p_configuration_means"] == pytest.approx(means_p, rel=1e-12)
        assert row["median_p_trials"] == pytest.approx(trials_p, rel=1e-12)
        assert row["power_configuration_means"] == 0.0  # 0.099: never below 0.05
        assert row["power_trials"] == float(trials_p < 0.05)
    assert [r["power_trials"] for r in out["by_seeds"]] == [0.0, 1.0, 1.0, 1.0]


def test_a_consistent_noisy_lead_is_found_more_often_with_more_seeds_on_trial_pairs():
    td, nosal = shifted(seeds=6, noise=20.0, rng_seed=3)
    td = [{**r, "actions": r["actions"] + 6.0} for r in td]  # every configuration leads
    out = power.pair_power(td, nosal, [2, 32, 2000], 200, 0.05, np.random.default_rng(1))
    few, many, endless = out["by_seeds"]
    assert many["power_trials"] > few["power_trials"] + 0.3
    assert many["power_trials"] >= 0.9 and endless["power_trials"] == 1.0
    # The configuration means tend to the run's own means, whose p (0.18: six seeds of noise
    # of std 20 leave some below zero) is not below the level, however many seeds are drawn.
    own = out["p_now"]["configuration_means"]
    assert own > 0.05
    assert endless["median_p_configuration_means"] == pytest.approx(own, rel=1e-9)
    assert endless["power_configuration_means"] == 0.0


def test_drawing_at_the_run_s_own_mean_difference_changes_nothing():
    td, nosal = shifted(seeds=4, noise=15.0, rng_seed=5)
    own = power.pair_power(td, nosal, [4, 8], 60, 0.05, np.random.default_rng(2))
    at_own = power.pair_power(
        td, nosal, [4, 8], 60, 0.05, np.random.default_rng(2), [own["mean_difference_now"]]
    )
    assert own["mean_difference_now"] == pytest.approx(np.mean(SHIFTS), abs=7.5)  # noise: se 2.2
    assert [b["mean_difference"] for b in own["by_seeds"]] == [None, None]
    for a, b in zip(own["by_seeds"], at_own["by_seeds"], strict=True):
        assert b["mean_difference"] == own["mean_difference_now"]
        assert {k: v for k, v in a.items() if k != "mean_difference"} == {
            k: v for k, v in b.items() if k != "mean_difference"
        }


def test_shifted_constant_differences_give_exact_powers_per_mean_difference():
    stats = pytest.importorskip("scipy.stats")
    td, nosal = shifted(seeds=3)
    out = power.pair_power(td, nosal, [1, 4], 30, 0.05, np.random.default_rng(0), [0.0, 100.0])
    assert out["mean_difference_now"] == pytest.approx(float(np.mean(SHIFTS)), rel=1e-12)
    assert [(b["mean_difference"], b["seeds"]) for b in out["by_seeds"]] == [
        (0.0, 1),
        (0.0, 4),
        (100.0, 1),
        (100.0, 4),
    ]
    centred = SHIFTS - SHIFTS.mean()
    means_p = stats.wilcoxon(centred, correction=False, method="approx").pvalue
    for row in out["by_seeds"][:2]:
        trials_p = stats.wilcoxon(
            np.repeat(centred, row["seeds"]), correction=False, method="approx"
        ).pvalue
        assert row["median_p_configuration_means"] == pytest.approx(means_p, rel=1e-12)
        assert row["median_p_trials"] == pytest.approx(trials_p, rel=1e-12)
    for row in out["by_seeds"][2:]:  # every configuration 94 to 106 ahead: always rejected
        assert row["power_configuration_means"] == row["power_trials"] == 1.0


def test_a_shift_leaves_tied_pairs_tied_and_reaches_the_mean_difference():
    differences = [np.array([0.0, -30.0, 10.0]), np.array([0.0, 0.0]), np.array([5.0])]
    means = np.array([d.mean() for d in differences])
    for target in (-20.0, 0.0, 12.5):
        moved = power.shifted_to(differences, means, target)
        assert np.mean([d.mean() for d in moved]) == pytest.approx(target, rel=1e-12, abs=1e-12)
        for d, m in zip(differences, moved, strict=True):
            assert np.all((m == 0) == (d == 0))
            moved_by = m[d != 0] - d[d != 0]
            assert np.allclose(moved_by, moved_by[0] if moved_by.size else 0.0, atol=1e-12)
    zeros = [np.zeros(2), np.zeros(3)]
    assert [d.tolist() for d in power.shifted_to(zeros, np.zeros(2), 5.0)] == [[0, 0], [0, 0, 0]]


def test_an_uneven_spread_with_no_mean_lead_is_rejected_by_the_wilcoxon_test():
    stats = pytest.importorskip("scipy.stats")
    uneven = np.array([1.0] * 11 + [-11.0])  # mean 0, but 11 of 12 configurations ahead
    keys = [(la, t, s) for la in range(2) for t in range(2) for s in range(3)]
    base = {(*k, seed): 100.0 for k in keys for seed in range(2)}
    a = rows_of("TD", {k: v + uneven[keys.index(k[:3])] for k, v in base.items()})
    out = power.pair_power(
        a, rows_of("NOSAL", base), [2], 20, 0.05, np.random.default_rng(0), [0.0]
    )
    (row,) = out["by_seeds"]
    assert out["mean_difference_now"] == 0.0
    assert stats.wilcoxon(uneven, correction=False, method="approx").pvalue < 0.05
    assert row["power_configuration_means"] == 1.0


def test_draws_keep_trials_paired_and_one_seed_repeats():
    one = [np.array([4.0]), np.array([-1.0]), np.array([2.0])]
    p_means, p_trials = power.resampled_p_values(one, 5, 20, np.random.default_rng(0))
    assert p_means.shape == p_trials.shape == (20,)
    assert np.all(p_means == p_means[0]) and np.all(p_trials == p_trials[0])
    differences, means = power.configuration_differences(*shifted(seeds=2))
    assert [d.tolist() for d in differences] == [[s, s] for s in SHIFTS]
    assert means.tolist() == SHIFTS.tolist()


def test_zero_differences_count_as_not_below_the_level():
    assert power.rejection_rate(np.array([np.nan, 0.01, 0.2, 0.04]), 0.05) == 0.5
    assert power.median_p(np.array([np.nan, 0.01, 0.2, 0.04])) == 0.04
    same = rows_of("NOSAL", {(0, 0, 0, s): 5.0 for s in range(3)})
    out = power.pair_power(
        [{**r, "method": "TD"} for r in same], same, [4], 10, 0.05, np.random.default_rng(0)
    )
    (row,) = out["by_seeds"]
    assert row["power_trials"] == row["power_configuration_means"] == 0.0
    assert np.isnan(row["median_p_trials"]) and np.isnan(row["median_p_configuration_means"])


def test_the_run_s_own_p_values_are_compare_s(run_dir, config):
    run = load_run(run_dir)
    methods = ["TD", "PRIOR", "NOSAL"]
    ours = power.build_power(run, methods, [2], resamples=10)
    by_trials = compare.build_comparison(run, methods, n_boot=10, n_perm=10)
    by_means = compare.build_comparison(run, methods, n_boot=10, n_perm=10, by_seed_means=True)
    for mine, trials, means in zip(
        ours["scopes"], by_trials["scopes"], by_means["scopes"], strict=True
    ):
        assert mine["scope"] == trials["scope"] == means["scope"]
        for p, t, m in zip(mine["pairs"], trials["pairs"], means["pairs"], strict=True):
            assert (p["method"], p["against"]) == (t["method"], t["against"])
            assert p["p_now"]["trials"] == pytest.approx(
                t["paired_test"]["wilcoxon"]["p"], rel=1e-12
            )
            assert p["p_now"]["configuration_means"] == pytest.approx(
                m["paired_test"]["wilcoxon"]["p"], rel=1e-12
            )


def test_the_draws_are_seeded(run_dir, capsys):
    def printed(*extra: str) -> dict:
        assert power.main([str(run_dir), "--json", "--resamples", "40", *extra]) == 0
        return json.loads(capsys.readouterr().out)

    first, again, other = printed(), printed(), printed("--seed", "1")
    assert first == again
    assert first["seeds_per_configuration"] == [2, 4, 8]  # the run's 2 seeds, x2, x4
    rows = [
        (b["median_p_trials"], b["median_p_configuration_means"])
        for doc in (first, other)
        for s in doc["scopes"]
        for p in s["pairs"]
        for b in p["by_seeds"]
    ]
    half = len(rows) // 2
    assert rows[:half] != rows[half:]


def test_markdown_has_one_table_per_scope_with_a_column_per_seed_count(run_dir, capsys):
    args = [str(run_dir), "--resamples", "20", "--seeds-per-configuration", "3", "10"]
    assert power.main([*args, "--methods", "TD", "NOSAL"]) == 0
    text = capsys.readouterr().out
    assert text.startswith(f"# Seed-resampling power: {run_dir}")
    assert text.count("\n## ") == 3  # all targets and each of the two targets
    header = "| A | B | configurations | seeds now | p now | power, 3 seeds | power, 10 seeds |"
    assert header in text
    assert "\n| TD | NOSAL | 12 | 2 | " in text


def markdown_of(run_dir, capsys, *extra: str) -> tuple[str, list[str]]:
    """``avs-jax power`` of TD against NOSAL at 2 seeds and 10 draws with ``extra``: its
    markdown and the TD-NOSAL rows of every scope."""
    args = [str(run_dir), "--resamples", "10", "--seeds-per-configuration", "2"]
    assert power.main([*args, "--methods", "TD", "NOSAL", *extra]) == 0
    text = capsys.readouterr().out
    return text, [line for line in text.splitlines() if line.startswith("| TD | NOSAL |")]


def test_markdown_has_a_row_per_mean_difference(run_dir, capsys):
    text, rows = markdown_of(run_dir, capsys, "--mean-difference", "0", "-5")
    assert "nonzero differences are first shifted by one constant" in text
    header = (
        "| A | B | configurations | seeds now | p now | mean A − B now | drawn mean A − B "
        "| power, 2 seeds |"
    )
    assert text.count(header) == 3
    assert len(rows) == 6 and [r.split(" | ")[6] for r in rows[:2]] == ["0", "-5"]
    args = [str(run_dir), "--resamples", "10", "--seeds-per-configuration", "2"]
    assert power.main([*args, "--json", "--mean-difference", "-5"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["mean_differences"] == [-5.0]
    assert {
        b["mean_difference"] for s in doc["scopes"] for p in s["pairs"] for b in p["by_seeds"]
    } == {-5.0}


def test_drawn_configurations_take_whole_configurations_and_seeds_within_each():
    differences = [np.array([1.0, 2.0, 3.0]), np.array([10.0, 20.0]), np.array([100.0])]
    draws = power.drawn_configurations(differences, 6, 5, 400, np.random.default_rng(0))
    assert draws.shape == (400, 6, 5) and draws.dtype == np.float64
    owners = [{1.0, 2.0, 3.0}, {10.0, 20.0}, {100.0}]
    which = np.array(
        [[next(k for k, o in enumerate(owners) if set(c) <= o) for c in r] for r in draws]
    )  # every drawn configuration's seeds come from one configuration
    shares = np.bincount(which.ravel(), minlength=3) / which.size
    assert np.all(np.abs(shares - 1 / 3) < 0.03)  # 2,400 draws: 3.5 standard errors
    first = draws[which == 0].ravel()
    assert set(first) == owners[0]
    assert np.all(np.abs(np.bincount(first.astype(int))[1:] / first.size - 1 / 3) < 0.03)


def test_more_configurations_lift_the_configuration_mean_test_and_none_changes_nothing():
    # Four configurations lead by about 30 actions, two trail by 10: six configuration means
    # with two against are never significant; sixty drawn from them nearly always are.
    rng = np.random.default_rng(7)
    a, b = {}, {}
    for c, lead in enumerate([-30.0, -30.0, -30.0, -30.0, 10.0, 10.0]):
        for seed in range(4):
            base = float(rng.integers(100, 200))
            b[(0, 0, c, seed)] = base
            a[(0, 0, c, seed)] = base + lead + float(rng.normal(0.0, 3.0))
    rows_a, rows_b = rows_of("TD", a), rows_of("BU", b)
    out = power.pair_power(rows_a, rows_b, [4], 200, 0.05, np.random.default_rng(1), None, [6, 60])
    six, sixty = out["by_seeds"]
    assert (six["configurations_drawn"], sixty["configurations_drawn"]) == (6, 60)
    assert out["p_now"]["configuration_means"] > 0.05
    assert six["power_configuration_means"] < 0.5
    assert sixty["power_configuration_means"] > 0.9
    plain = power.pair_power(rows_a, rows_b, [4], 50, 0.05, np.random.default_rng(2))
    assert plain["by_seeds"][0]["configurations_drawn"] is None


def test_markdown_and_json_have_a_row_per_number_of_configurations_drawn(run_dir, capsys):
    extra = ["--mean-difference", "0", "-5", "--configurations", "12", "40"]
    text, rows = markdown_of(run_dir, capsys, *extra)
    assert "each draw first takes that many of the run's configurations" in text
    header = (
        "| A | B | configurations | seeds now | p now | mean A − B now | drawn mean A − B "
        "| configurations drawn | power, 2 seeds |"
    )
    assert text.count(header) == 3
    assert len(rows) == 12 and [tuple(r.split(" | ")[6:8]) for r in rows[:4]] == [
        ("0", "12"),
        ("0", "40"),
        ("-5", "12"),
        ("-5", "40"),
    ]
    args = [str(run_dir), "--resamples", "10", "--seeds-per-configuration", "2"]
    assert power.main([*args, "--json", "--configurations", "30"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["configurations_drawn"] == [30]
    assert {
        b["configurations_drawn"] for s in doc["scopes"] for p in s["pairs"] for b in p["by_seeds"]
    } == {30}


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        (["--resamples", "0"], "--resamples = 0: must be >= 1"),
        (["--alpha", "0"], "--alpha = 0: must be between 0 and 1"),
        (["--alpha", "1.5"], "--alpha = 1.5: must be between 0 and 1"),
        (["--seeds-per-configuration", "4", "0"], "--seeds-per-configuration: 0 is not a count"),
        (["--mean-difference", "0", "nan"], "--mean-difference: nan is not a finite number"),
        (["--configurations", "30", "1"], "--configurations 1: each must be >= 2"),
        (
            ["--resamples", "1000", "--configurations", "2000", "--seeds-per-configuration", "28"],
            "--resamples 1000 x --configurations 2000 x --seeds-per-configuration 28 = "
            "56,000,000 drawn trials; allowed: at most 54,000,000",
        ),
        (["--methods", "TD", "FOO"], "--methods: FOO not in"),
        (["--methods", "TD"], "power needs two methods with finished trials, found TD"),
        (
            ["--resamples", "1000", "--seeds-per-configuration", "40", "2001"],
            "--resamples 1000 x --seeds-per-configuration 2001 = 2,001,000 draws per "
            "configuration; allowed: at most 2,000,000",
        ),
    ],
)
def test_refusals(run_dir, capsys, extra, message):
    assert power.main([str(run_dir), *extra]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    assert captured.err.startswith("avs-jax power: error: ")
    assert message in captured.err


def test_a_run_of_one_seed_is_refused(tmp_path, capsys):
    config = load_config("paper.toml", [*SYNTHETIC[:-1], "trials.seeds=1"])
    folder = write_run(tmp_path, config, synthetic_rows(config))
    assert power.main([str(folder)]) == 2
    err = capsys.readouterr().err
    assert "PRIOR and NOSAL have fewer than 2 common seeds in 12 of 12 configurations" in err
