"""A miniature planner study: every planner's reported J is the J of its actions, actions
respect the bounds, the lattice is exhaustive, grid entries are real decisions, problems are
the searches' own, a search with the production planner is the search itself, the table is
deterministic, and bad options are refused before anything compiles."""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from avs_jax import planner as pl
from avs_jax import profiling
from avs_jax.config import params_of, static_of
from avs_jax.search import run_batch
from avs_jax.search_state import records
from avs_jax.study import action_lattice, fd_evaluations, searches
from avs_jax.study import planner_study as ps
from avs_jax.study.options import StudyOptions
from avs_jax.study.output import write_study
from avs_jax.study.problems import take

OPTIONS = StudyOptions(
    problems=3,
    synthetic=2,
    optimizers=("adam", "sgd", "lbfgs"),
    horizon_optimizers=("adam",),
    restarts=(1, 4),
    iterations=(5, 10),
    horizons=(2, 3),
    anneal_from=(2.0,),
    scipy_restarts=(1, 2),
    scipy_maxiter=5,
    scipy_problems=2,
    lattice_budget=600,
    greedy_turns=8,
    greedy_steps=3,
    time_grid="none",
    search_trials=2,
    search_planners=("adam", "greedy"),
)


@pytest.fixture(scope="module")
def study(tiny_config, runner):
    return tiny_config, ps.run_study(tiny_config, OPTIONS, runner=runner)


def rows_by_label(result) -> dict:
    return {r["label"]: r for r in result.rows}


def test_every_planner_reports_the_utility_of_its_actions_within_bounds(study):
    config, result = study
    params, static = params_of(config), static_of(config)
    problems = result.problems.problems
    methods = {r["method"] for r in result.rows}
    assert {"lattice", "optax", "optax+fd", "greedy", "seeds only", "scipy trust-constr"} <= methods
    for label, d in result.details.items():
        n = d["actions"].shape[-2]
        s = dataclasses.replace(static, horizon=n)
        again = jax.vmap(lambda a, p, s=s: pl.utility(a, p, params, s))(
            jnp.asarray(d["actions"]), take(problems, d["index"])
        )
        np.testing.assert_allclose(np.asarray(again), d["utility"], atol=2e-5, err_msg=label)
        a = d["actions"]
        assert np.all(np.abs(a[..., 0]) <= float(params.turn_max) + 1e-6), label
        assert np.all((a[..., 1] >= 0) & (a[..., 1] <= float(params.step_max) + 1e-6)), label


def test_lattice_row_is_the_best_of_its_own_lattice(study):
    config, result = study
    params, static = params_of(config), static_of(config)
    turns, steps = (int(v) for v in result.meta["lattice"]["3"].split("x"))
    single = action_lattice(float(params.turn_max), float(params.step_max), turns, steps)
    plans = jnp.asarray(pl.lattice_plans(single, 3))
    assert plans.shape[0] <= OPTIONS.lattice_budget
    label = f"lattice {turns}x{steps} N=3"
    d = result.details[label]
    for i in range(len(result.problems.source)):
        p = take(result.problems.problems, i)
        brute = np.asarray(
            jax.jit(jax.vmap(lambda a, p=p: pl.utility(a, p, params, static)))(plans)
        )
        assert abs(float(d["utility"][i]) - brute.max()) < 1e-6
    assert rows_by_label(result)[label]["gap_median"] == 0.0


def test_grid_entries_are_the_decisions_of_that_restart_count_and_length(study):
    config, result = study
    params, static = params_of(config), static_of(config)
    s = dataclasses.replace(static, restarts=4, iterations=5)
    d = result.details["adam K=4 M=5 N=3"]
    keys, probs, warm = _holder(config, result).problem_args(3)
    decide = jax.jit(jax.vmap(lambda k, p, w: pl.plan_optax(k, p, w, params, s)))
    plan = decide(keys, probs, warm)
    np.testing.assert_allclose(np.asarray(plan.utility), d["utility"], atol=1e-4)


def _holder(config, result):
    h = ps._Study(config, OPTIONS)
    h.set_problems(result.problems)
    return h


def test_evaluation_counts(study):
    _, result = study
    rows = rows_by_label(result)
    one = rows["adam K=1 M=10 N=3"]
    assert (one["evals"], one["grads"]) == (11, 10)
    four = rows["adam K=4 M=10 N=3"]
    assert four["evals"] > 4 * 11 and four["grads"] == 40
    fd = rows["adam+fd K=4 M=10 N=3"]
    assert fd["grads"] == 0 and fd["evals"] > 4 * 10 * fd_evaluations(3)
    lbfgs = rows["lbfgs K=1 M=10 N=3"]
    assert lbfgs["evals"] == lbfgs["grads"] + 1 and lbfgs["grads"] >= 10


def test_whole_searches_ran_with_each_planner(study):
    _, result = study
    names = [s["planner"] for s in result.searches]
    assert names[1:] == ["adam", "greedy"] and len(names) == 3
    for s in result.searches:
        assert s["trials"] == 2 and 0 <= s["mean_actions"] <= 40 and s["decisions"] >= 1


def test_problems_are_the_searches_decision_problems(study, runner):
    config, result = study
    static = runner.static
    problems, source = result.problems.problems, result.problems.source
    assert source == ("search",) * 3 + ("synthetic",) * 2
    side = static.nav_side if static.nav_enabled else static.grid_side
    assert problems.obstacles.shape == (5, side, side)
    assert problems.belief.shape == (5, static.n_cells)
    np.testing.assert_allclose(np.asarray(problems.belief).sum(axis=1), 1.0, rtol=1e-5)
    assert result.problems.warm.shape == (5, static.horizon, 2)


def test_a_search_with_the_production_planner_is_the_search_itself(study, runner):
    """run_search swaps only the planner: with plan_optax it gives run_batch's records."""
    config, _ = study
    search, batch, keys = searches.search_batch(runner, OPTIONS.search_trials)
    plan, execute = searches.search_planner("adam", runner.params, runner.static, OPTIONS)
    state, _ = searches.run_search(search, batch, keys, runner.params, plan, execute)
    reference = run_batch(search, batch, keys, runner.params)
    ours, theirs = records(state, batch.info), records(reference, batch.info)
    for name in ours:
        np.testing.assert_array_equal(ours[name], theirs[name], err_msg=name)


def test_table_is_deterministic_except_timing(study, runner):
    config, result = study
    again = ps.run_study(config, OPTIONS, runner=runner)
    strip = ps.TIMING_COLUMNS
    assert [{k: v for k, v in r.items() if k not in strip} for r in result.rows] == [
        {k: v for k, v in r.items() if k not in strip} for r in again.rows
    ]
    assert [{k: v for k, v in r.items() if k not in strip} for r in result.searches] == [
        {k: v for k, v in r.items() if k not in strip} for r in again.searches
    ]


def test_outputs_are_written(study, tmp_path):
    _, result = study
    paths = write_study(result, tmp_path, "avs-jax bench planner-study --quick")
    names = {p.name for p in paths}
    assert {"study.md", "study.csv", "study_searches.csv", "study.json"} <= names
    text = (tmp_path / "study.md").read_text()
    assert "| lbfgs |" in text and "Whole searches" in text


@pytest.mark.parametrize(
    "args, words",
    [
        (["--optimizers", "newton"], ["--optimizers", "'newton'", "adam", "lbfgs"]),
        (["--restarts", "0", "4"], ["--restarts", "[0, 4]", ">= 1"]),
        (["--search-planners", "magic"], ["--search-planners", "'magic'", "scipy"]),
        (["--time-grid", "some"], ["--time-grid", "'some'", "diagonal"]),
        (["--problems", "0", "--synthetic", "0"], ["--problems", "--synthetic"]),
        (["--problems", "4", "--search-trials", "0"], ["--search-trials", "0", ">= 1"]),
    ],
)
def test_bad_options_are_refused_before_anything_compiles(monkeypatch, capsys, args, words):
    def never(*a, **k):
        raise AssertionError("run_study ran despite bad input")

    monkeypatch.setattr(ps, "run_study", never)
    assert profiling.main(["planner-study", *args]) == 2
    err = capsys.readouterr().err
    for w in words:
        assert w in err, err
