"""bench/lead_difference.py and the two-sample permutation test it uses: against exact
enumeration and plain numpy, and on the committed runs whose numbers REPRODUCTION.md quotes."""

from __future__ import annotations

import csv
import dataclasses
import itertools
from pathlib import Path

import numpy as np
import pytest

from avs_jax.compare import build_comparison
from avs_jax.report import ReportError, load_run
from avs_jax.statistics import two_sample_permutation_p

from .conftest import RESULTS, bench_module, committed_run

lead_difference = bench_module("lead_difference")


def _exact_p(x: np.ndarray, y: np.ndarray) -> float:
    pooled = np.concatenate([x, y])
    observed = abs(x.mean() - y.mean())
    splits = list(itertools.combinations(range(pooled.size), x.size))
    hits = 0
    for chosen in splits:
        mask = np.zeros(pooled.size, bool)
        mask[list(chosen)] = True
        hits += abs(pooled[mask].mean() - pooled[~mask].mean()) >= observed - 1e-12
    return hits / len(splits)


@pytest.mark.parametrize("shift", [0.0, 1.0, 3.0])
def test_two_sample_permutation_p_agrees_with_exact_enumeration(shift):
    rng = np.random.default_rng(7)
    x = rng.normal(shift, 1.0, 5)
    y = rng.normal(0.0, 1.0, 6)
    exact = _exact_p(x, y)
    drawn = two_sample_permutation_p(x, y, np.random.default_rng(0), n_perm=20_000)
    assert abs(drawn - exact) < 0.015, (drawn, exact)


def test_two_sample_permutation_p_edges():
    rng = np.random.default_rng(0)
    assert np.isnan(two_sample_permutation_p(np.array([]), np.array([1.0]), rng))
    assert two_sample_permutation_p(np.full(4, 2.0), np.full(3, 2.0), rng, n_perm=50) == 1.0
    far = two_sample_permutation_p(np.arange(10.0) + 100, np.arange(10.0), rng, n_perm=999)
    assert far == pytest.approx(1 / 1000)
    first = two_sample_permutation_p(np.arange(6.0), np.arange(5.0) * 0.5, np.random.default_rng(3))
    again = two_sample_permutation_p(np.arange(6.0), np.arange(5.0) * 0.5, np.random.default_rng(3))
    assert first == again


def _configuration_leads(run_dir: Path, a: str, b: str) -> np.ndarray:
    """A − B over configuration means, from the trials.csv files alone."""
    means: dict[tuple, list[float]] = {}
    for path in sorted(run_dir.glob("**/trials.csv")):
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                key = (row["method"], int(row["layout"]), int(row["target"]), int(row["start"]))
                means.setdefault(key, []).append(float(row["actions"]))
    keys = sorted({k[1:] for k in means if k[0] == a} & {k[1:] for k in means if k[0] == b})
    return np.array([np.mean(means[(a, *k)]) - np.mean(means[(b, *k)]) for k in keys])


@pytest.fixture(scope="module")
def committed_runs():
    return load_run(committed_run("exp1_gpu_layouts_oos")), load_run(
        committed_run("exp1_gpu_turn180_seeds24")
    )


def test_lead_comparison_on_the_committed_runs(committed_runs):
    oos, reference = committed_runs
    rows = lead_difference.lead_comparison(oos, reference, "TD", "BU", True, 500, 500, 0)
    overall = rows[0]
    assert overall["scope"] == "all targets"
    x = _configuration_leads(RESULTS / "exp1_gpu_layouts_oos", "TD", "BU")
    y = _configuration_leads(RESULTS / "exp1_gpu_turn180_seeds24", "TD", "BU")
    assert (overall["run"]["pairs"], overall["other"]["pairs"]) == (x.size, y.size) == (81, 27)
    assert overall["run"]["mean"] == pytest.approx(x.mean(), abs=1e-9)
    assert overall["other"]["mean"] == pytest.approx(y.mean(), abs=1e-9)
    assert overall["difference"] == pytest.approx(x.mean() - y.mean(), abs=1e-9)
    lo, hi = overall["difference_ci"]
    assert lo < overall["difference"] < hi
    assert 0.0 < overall["permutation_p"] <= 1.0
    assert [r["scope"] for r in rows[1:]] == [
        "red biscuit box",
        "green glue bottle",
        "blue figurine",
    ]
    assert sum(r["run"]["pairs"] for r in rows[1:]) == 81


def test_each_runs_interval_is_the_one_compare_gives(committed_runs):
    oos, reference = committed_runs
    rows = lead_difference.lead_comparison(oos, reference, "TD", "BU", True, 300, 200, 0)
    for run, side in ((oos, "run"), (reference, "other")):
        scopes = build_comparison(run, ["TD", "BU"], 300, 0, 200, by_seed_means=True)["scopes"]
        for row, scope in zip(rows, scopes, strict=True):
            test = scope["pairs"][0]["paired_test"]
            assert row[side]["mean"] == pytest.approx(test["mean_difference"], abs=1e-9)
            assert list(row[side]["ci"]) == pytest.approx(test["ci"], abs=1e-9)


def test_lead_comparison_refuses_a_missing_method_and_other_targets(committed_runs):
    oos, reference = committed_runs
    with pytest.raises(
        ReportError, match=r"--methods: NOSAL not in .*exp1_gpu_layouts_oos, whose finished trials"
    ):
        lead_difference.lead_comparison(oos, reference, "TD", "NOSAL")
    one_target = dataclasses.replace(
        reference.config, trials=dataclasses.replace(reference.config.trials, targets=1)
    )
    disaster = dataclasses.replace(
        reference.config, scene=dataclasses.replace(reference.config.scene, family="disaster")
    )
    with pytest.raises(ReportError, match="scene.family"):
        lead_difference.lead_comparison(
            oos, dataclasses.replace(reference, config=disaster), "TD", "BU"
        )
    with pytest.raises(ReportError, match="trials.targets"):
        lead_difference.lead_comparison(
            oos, dataclasses.replace(reference, config=one_target), "TD", "BU"
        )


def test_main_refuses_bad_arguments(capsys):
    with pytest.raises(SystemExit) as stop:
        lead_difference.main(["a", "b", "--methods", "TD", "TD"])
    assert stop.value.code == 2
    assert "two different methods" in capsys.readouterr().err
    with pytest.raises(SystemExit) as stop:
        lead_difference.main(["a", "b", "--methods", "TD", "BU", "--bootstrap", "0"])
    assert stop.value.code == 2
    assert "--bootstrap 0" in capsys.readouterr().err
    assert (
        lead_difference.main(["/nonexistent/run", "/nonexistent/other", "--methods", "TD", "BU"])
        == 2
    )
    assert "lead_difference.py: error:" in capsys.readouterr().err
