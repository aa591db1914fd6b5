"""Whole searches with a chosen planner: the search's own stages, with the planner swapped.

:func:`run_search` runs B worlds to the end as :meth:`avs_jax.search.Search.cycle` does,
with one difference: the plan comes from the study's planner (:func:`search_planner`),
called on the decision problem :meth:`Search.plan_problem` builds. Execution is the
search's: each planned action runs through :meth:`Search.step_to` towards its planned pose
(:func:`avs_jax.planner.rollout`), batched by :meth:`Search.batched`.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import jax
import jax.numpy as jnp
import numpy as np

from avs_jax.config import Params, Static
from avs_jax.planner import PlanProblem, lattice_plans, rollout
from avs_jax.search import Search, SearchEnv, SearchState
from avs_jax.search_state import records
from avs_jax.study import decisions as dc
from avs_jax.study.problems import take, warm_for
from avs_jax.study.references import plan_scipy_fd
from avs_jax.world.batch import WorldBatch, WorldInfo

if TYPE_CHECKING:
    from avs_jax.study.planner_study import StudyOptions

SEARCH_PLANNERS = ("adam", "sgd", "lbfgs", "adam-fd", "adam-anneal", "greedy", "lattice", "scipy")
"""Planners the study can run whole searches with (``--search-planners``)."""

Planner = Callable[[jax.Array, PlanProblem, jax.Array], jax.Array]
"""(keys (B,), batched problems, warm starts (B, N, 2)) -> (B, N', 2) actions."""


def search_planner(
    name: str, params: Params, static: Static, options: StudyOptions
) -> tuple[Planner, int]:
    """(plan, execute) for whole searches: ``plan`` gives (B, N', 2) actions of which the
    first ``execute`` run (greedy plans and runs one action, the others N and E)."""
    if name in ("adam", "sgd", "lbfgs"):
        fn = dc.optax_decision(dataclasses.replace(static, optimizer=name), None, True)
        return (lambda k, p, w: fn(k, p, w, params).actions), static.execute
    if name == "adam-fd":
        fn = dc.optax_decision(static, options.fd_rel_step, True)
        return (lambda k, p, w: fn(k, p, w, params).actions), static.execute
    if name == "adam-anneal":
        annealed = dataclasses.replace(params, beta_anneal_from=jnp.float32(options.anneal_from[0]))
        fn = dc.optax_decision(static, None, True)
        return (lambda k, p, w: fn(k, p, w, annealed).actions), static.execute
    if name == "greedy":
        single = jnp.asarray(dc.single_lattice(params, options.greedy_turns, options.greedy_steps))
        fn = dc.greedy_decision(static, True, sequence=False)
        return (lambda k, p, w: fn(p, single, params).actions), 1
    if name == "lattice":
        turns, steps = dc.lattice_shape(
            static.horizon, options.lattice_budget, options.lattice_steps
        )
        single = dc.single_lattice(params, turns, steps)
        plans = jnp.asarray(lattice_plans(single, static.horizon))
        fn = dc.lattice_decision(static)

        def lattice(k, p, w):
            out = [fn(take(p, i), plans, params).actions for i in range(p.pose.shape[0])]
            return jnp.stack(out)

        return lattice, static.execute
    if name == "scipy":
        s = dataclasses.replace(static, restarts=max(options.scipy_restarts))
        starts_fn = dc.restart_starts(s)

        def scipy_plan(k, p, w):
            starts = np.asarray(starts_fn(k, p, w, params))
            out = [
                plan_scipy_fd(
                    take(p, i), starts[i], params, s, options.fd_rel_step, options.scipy_maxiter
                )[0].actions
                for i in range(p.pose.shape[0])
            ]
            return jnp.stack(out)

        return scipy_plan, static.execute
    raise ValueError(f"search planner {name!r} is unknown; allowed: {', '.join(SEARCH_PLANNERS)}")


@functools.cache
def _stages(search: Search) -> tuple[Callable, Callable, Callable]:
    """The batched stages a study search composes (built once per search)."""
    b = search.batched
    return (
        b(search.plan_problem, 1, with_model=False),
        b(rollout, 2, with_model=False),
        b(search.step_to, 2, with_info=True),
    )


def run_search(
    search: Search,
    batch: WorldBatch,
    keys: jax.Array,
    params: Params,
    plan: Planner,
    execute: int,
    capture: list | None = None,
) -> tuple[SearchState, int]:
    """Run B searches (NOSAL's uniform prior) to the end, planning with ``plan``.

    Each cycle is :meth:`Search.cycle` with the planner swapped: split each world's key
    (a subkey for the planner), build the decision problems, plan, execute the first
    ``execute`` actions towards their planned poses (observing after each), keep the
    unexecuted tail, zero-padded to N, as the next warm start; until every world is done.
    With the production planner (``search_planner("adam", ...)`` on the search's static)
    this is exactly :func:`avs_jax.search.run_batch`. ``capture``, a list, receives each
    active world's (problem, (N, 2) warm start) as numpy, in order.

    Returns (the final batched state, decisions made by active worlds).
    """
    problems_of, poses_of, step_to = _stages(search)
    horizon = search.static.horizon
    state = SearchEnv(search, batch, params, "NOSAL").reset(keys)
    decisions = 0
    for _ in range(math.ceil(search.static.max_actions / execute) + 1):
        active = ~np.asarray(state.done)
        if not active.any():
            break
        pairs = jax.vmap(jax.random.split)(state.key)
        state = state.replace(key=pairs[:, 0])
        problems = problems_of(batch, state, params)
        if capture is not None:
            host = jax.tree.map(np.asarray, problems)
            warm = np.asarray(state.warm_start)
            capture += [(take(host, w), warm[w]) for w in np.flatnonzero(active)]
        actions = plan(pairs[:, 1], problems, state.warm_start)
        goals = poses_of(batch, problems.pose, actions)
        for e in range(execute):
            state = step_to(batch, state, params, actions[:, e], goals[:, e])
        tail = warm_for(np.asarray(actions)[:, execute:], horizon)
        state = state.replace(warm_start=jnp.asarray(tail))
        decisions += int(active.sum())
    return state, decisions


def search_row(
    name: str, state: SearchState, info: WorldInfo, decisions: int, seconds: float
) -> dict[str, Any]:
    """One row of the whole-search table: means over the B trials of a final state."""
    rec = records(state, info)
    return {
        "planner": name,
        "trials": int(len(rec["actions"])),
        "mean_actions": float(np.mean(rec["actions"])),
        "found": float(np.mean(rec["found"])),
        "mean_sim_time_s": float(np.mean(rec["sim_time_s"])),
        "mean_path_m": float(np.mean(rec["path_length_m"])),
        "mean_stalls": float(np.mean(rec["stalls"])),
        "mean_unreachable": float(np.mean(rec["unreachable"])),
        "decisions": int(decisions),
        "wall_s": float(seconds),
    }


def search_batch(runner, trials_count: int) -> tuple[Search, WorldBatch, jax.Array]:
    """(NOSAL's search, the batch, (B,) keys) of the config's first ``trials_count`` NOSAL
    trials (repeated cyclically when there are fewer)."""
    from avs_jax.experiments import trial_grid, trial_key

    config = runner.config
    trials = [t for t in trial_grid(config) if t.method == "NOSAL"]
    trials = [trials[i % len(trials)] for i in range(trials_count)]
    keys = jnp.stack([trial_key(config.trials.seed, t) for t in trials])
    return runner.search_for("NOSAL"), runner.batch(trials), keys
