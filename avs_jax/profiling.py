"""The step profiler, ``avs-jax bench step``; ``avs-jax bench planner-study`` is the planner
study (:mod:`avs_jax.study.planner_study`).

``bench step CONFIG`` times one search step stage by stage. Every stage is the stage function
of :class:`avs_jax.search.Search` itself, batched over the worlds by :meth:`Search.batched`,
and runs on the state reached after reset and ``--cycles`` search cycles, each on the outputs
of the stages before it, as the first step of a cycle runs them (:func:`step_runs`): plan,
act (navigate to the plan's first pose), then render, detect, attend, update the belief,
scan and update the map. Bottom-up methods cross to the host inside attend; the host AIM
(``Search.aim``) is timed on its own on the host, and attend is timed with AIM's stored
answer played back, so the two rows add up to attend's cost.

The parts of act (per segment: scan and map update, inflation, the cost-to-go field; the
physics following in between) are timed alone and multiplied by how often one act runs them
(the physics steps of the act's slowest world, since a vmapped loop runs until every world
is done; segments from those steps and ``nav.replan_s``); they are part of act's time and
are not added to the sum. The last lines print the sum of the step's stage
medians beside the measured whole step (``Search.step_to``, batched) on the same state and
action. Each function is called once before timing (which compiles it; that first call's
seconds are printed) and every timed run is blocked until ready. ``--trace DIR`` records the
timed runs with :func:`jax.profiler.trace`, each named by its stage.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import math
import sys
import time
from collections.abc import Callable
from contextlib import nullcontext
from pathlib import Path
from typing import Any, NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from mujoco import mjx

from avs_jax.command_errors import failed
from avs_jax.config import Config, ConfigError, Params, Static, load_config, static_of
from avs_jax.methods import METHOD_NAMES, method_named
from avs_jax.navigation.costmap import Costmap, cell_of, inflate
from avs_jax.navigation.field import Field, cost_to_go, reachable_goal_cost, snap_goal
from avs_jax.navigation.visibility import view_table
from avs_jax.planner import rollout
from avs_jax.search import Search, SearchEnv, SearchState, sighting
from avs_jax.timing import device_description, median_seconds
from avs_jax.usage import UsageError, add_overrides_option
from avs_jax.world.batch import WorldBatch

STEP_STAGES = (
    "act",
    "render",
    "detect",
    "attend",
    "host AIM",
    "update belief",
    "scan",
    "update map",
)
"""The stages of one step (``Search.step_to``), in the order it runs them."""

ACT_PARTS = ("scan + update map", "costmap (inflation)", "cost-to-go field", "physics following")
"""The parts of act, timed alone (not added to the step's sum)."""


def stages_of(method: str, nav_enabled: bool = True) -> tuple[str, ...]:
    """The step stages a method runs: attend where it attends, the host AIM where it is
    bottom-up, the scan only with navigation."""
    m = method_named(method)
    skip = set()
    if not m.attends:
        skip.add("attend")
    if not m.bottom_up:
        skip.add("host AIM")
    if not nav_enabled:
        skip.add("scan")
    return tuple(s for s in STEP_STAGES if s not in skip)


# --- the stages on one state ---------------------------------------------------------------


class StageRun(NamedTuple):
    """One batched stage call: ``fn(batch, *args)`` gave ``out``; ``first_s`` seconds for
    that first call (compilation included)."""

    fn: Callable
    args: tuple
    out: Any
    first_s: float


def _run(batch: WorldBatch, fn: Callable, *args) -> StageRun:
    t = time.perf_counter()
    out = jax.block_until_ready(fn(batch, *args))
    return StageRun(fn, args, out, time.perf_counter() - t)


def goal_field(
    costmap: Costmap, goal: jax.Array, pose: jax.Array, params: Params, static: Static
) -> Field:
    """The cost-to-go :class:`Field` one segment of act computes: to the (3,) ``goal``
    snapped to a free cell, relaxed for the robot's (3,) ``pose``."""
    cell, _, _ = snap_goal(goal[:2], costmap, static)
    robot, _ = cell_of(pose[:2], static)
    return cost_to_go(costmap, cell, robot, params, static)


class _Replay:
    """A host AIM stand-in that answers with a stored (B, H, W) float32 map."""

    def __init__(self, answer: np.ndarray):
        self.answer = answer

    def __call__(self, rgb: np.ndarray, active: np.ndarray) -> np.ndarray:
        return self.answer


def _split(keys: jax.Array) -> tuple[jax.Array, jax.Array]:
    """(B,) keys -> ((B,) kept keys, (B,) subkeys), as each world's stage splits its key."""
    pairs = jax.vmap(jax.random.split)(keys)
    return pairs[:, 0], pairs[:, 1]


def step_runs(
    search: Search, batch: WorldBatch, state: SearchState, params: Params
) -> dict[str, StageRun]:
    """Run each stage of a cycle's first step once on the batched ``state``, every stage on
    the outputs of the stages before it, as :meth:`Search.cycle` and :meth:`Search.step_to`
    run them; also ``"step"``, the whole ``Search.step_to`` on the same state and action.

    Keys: ``"plan"``, ``"goals"`` (the plan's poses), ``"act"`` (out: data, nav,
    :class:`~avs_jax.search_state.Motion`), ``"render"``, ``"detect"``, ``"attend"``, ``"update
    belief"``, ``"scan"`` (with navigation), ``"update map"``, ``"step"``. ``state`` in
    ``"step"``'s args is the state the step starts from (its key already split off for the
    plan, as in a cycle).
    """
    b, s, info = search.batched, search.static, batch.info
    key, k_plan = _split(state.key)
    state = state.replace(key=key)
    runs = {"plan": _run(batch, b(search.plan, 2, with_model=False), k_plan, state, params)}
    actions = runs["plan"].out.actions
    runs["goals"] = _run(batch, b(rollout, 2, with_model=False), state.pose, actions)
    action, goal = actions[:, 0], runs["goals"].out[:, 0]
    active = ~state.progress.done
    act = b(search.act, 5)
    runs["act"] = _run(batch, act, state.data, state.nav, action, goal, active, params)
    data, nav, _ = runs["act"].out

    # observe, as Search.observe composes it
    key, k_detect = _split(state.key)
    pose = data.qpos[:, :3]
    runs["render"] = _run(batch, b(search.render), data)
    obs = runs["render"].out
    runs["detect"] = _run(
        batch, b(search.detect, 4, with_model=False), k_detect, obs, pose, info, params
    )
    detected, _ = runs["detect"].out
    p = state.progress
    seen = jax.vmap(sighting)(p, detected, info.target_active)
    new, all_found = seen.new, seen.all_found
    attending = ~p.done & ~all_found
    attend = b(search.attend, 2, with_model=False)
    runs["attend"] = _run(batch, attend, obs, attending, params, info.template_index)
    runs["update belief"] = _run(
        batch,
        b(search.update_belief, 7, with_model=False),
        state.belief,
        obs,
        runs["attend"].out,
        pose,
        new,
        all_found,
        info,
        params,
    )
    scan = None
    if s.nav_enabled:
        runs["scan"] = _run(batch, b(search.scan), data)
        scan = runs["scan"].out
    runs["update map"] = _run(
        batch, b(search.update_map, 4, with_model=False), nav, scan, obs, pose
    )
    step = b(search.step_to, 2, with_info=True)
    runs["step"] = _run(batch, step, state, params, action, goal)
    return runs


def act_part_runs(
    search: Search, batch: WorldBatch, runs: dict[str, StageRun], params: Params
) -> dict[str, StageRun]:
    """The parts of act, each on the inputs of the step's act: the inflated map of its
    starting navigation map, the cost-to-go field to its goal, and one segment's physics
    steps (:func:`physics_steps`, ``nav_replan_steps`` of them)."""
    b, s = search.batched, search.static
    state = runs["step"].args[0]
    out = {
        "costmap (inflation)": _run(
            batch, b(search.costmap, 1, with_model=False), state.nav, params
        )
    }
    field = b(functools.partial(goal_field, static=s), 3, with_model=False)
    goal = runs["goals"].out[:, 0]
    costmap = out["costmap (inflation)"].out
    out["cost-to-go field"] = _run(batch, field, costmap, goal, state.pose, params)
    steps = functools.partial(physics_steps, count=s.nav_replan_steps)
    out["physics following"] = _run(batch, b(steps), state.data)
    return out


def physics_steps(model: mjx.Model, data: mjx.Data, count: int) -> mjx.Data:
    """``count`` MJX physics steps with the controls in ``data`` (what act's path following
    runs between two segments, without the controller's own arithmetic)."""
    return jax.lax.fori_loop(0, count, lambda _, d: mjx.step(model, d), data)


def _attend_on_device(
    search: Search, batch: WorldBatch, runs: dict[str, StageRun], answer: np.ndarray
) -> StageRun:
    """Attend of a copy of ``search`` whose host AIM plays back ``answer``."""
    twin = dataclasses.replace(search, aim=_Replay(answer))
    return _run(batch, twin.batched(twin.attend, 2, with_model=False), *runs["attend"].args)


# --- timing ------------------------------------------------------------------------------------


def _warm_state(
    search: Search, batch: WorldBatch, keys: jax.Array, params: Params, method: str, cycles: int
) -> SearchState:
    state = SearchEnv(search, batch, params, method).reset(keys)
    for _ in range(cycles):
        state = search.cycle_batch(batch, state, params)
    return jax.block_until_ready(state)


def _per_act_counts(search: Search, runs: dict[str, StageRun]) -> tuple[float, float]:
    """(physics steps, segments) of the step's act in its slowest world: a vmapped loop runs
    until every world is done. Segments are counted from the steps (all but the last run
    ``nav_replan_steps``; at least one)."""
    s = search.static
    _, _, motion = runs["act"].out
    steps = float(np.max(np.round(np.asarray(motion.elapsed_s) / s.timestep_s)))
    return steps, max(1.0, math.ceil(steps / s.nav_replan_steps))


def profile_step(
    config: Config,
    method: str = "NOSAL",
    worlds: int = 8,
    repeats: int = 10,
    cycles: int = 2,
    trace_dir: str | Path | None = None,
    runner=None,
) -> dict[str, Any]:
    """Median seconds of each stage of one step of ``worlds`` worlds of ``method``.

    ``runner`` (an :class:`avs_jax.experiments.Runner` of ``config``) reuses its template,
    worlds and searches. Returns {"stages": {stage: s}, "parts": {part of act: s per act},
    "part_calls": {part: (calls per act, s per call)} (the following: per physics step),
    "plan": s, "sum": s (the step's stage medians), "step": s (the measured
    ``Search.step_to``), "first_s": {name: s}, "runs": the :func:`step_runs`, "device",
    "method", "worlds", "execute", "cycles"}.
    """
    from avs_jax.experiments import Runner, trial_grid, trial_key

    config = dataclasses.replace(
        config, trials=dataclasses.replace(config.trials, methods=(method,))
    )
    runner = runner or Runner(config)
    if runner.static != static_of(config):
        raise ValueError("profile_step: the runner was built for another config")
    search, params, s = runner.search_for(method), runner.params, runner.static
    trials = [t for t in trial_grid(config) if t.method == method]
    trials = [trials[i % len(trials)] for i in range(worlds)]
    batch = runner.batch(trials)
    keys = jnp.stack([trial_key(config.trials.seed, t) for t in trials])
    state = _warm_state(search, batch, keys, params, method, cycles)

    runs = step_runs(search, batch, state, params)
    names = stages_of(method, s.nav_enabled)
    calls = {n: runs[n] for n in names if n != "host AIM"}
    calls["plan"] = runs["plan"]
    if search.method.bottom_up:
        obs, attending = runs["attend"].args[:2]
        rgb, attending = np.asarray(obs.rgb), np.asarray(attending)
        answer = search.aim(rgb, attending)
        calls["attend"] = _attend_on_device(search, batch, runs, answer)
    parts = act_part_runs(search, batch, runs, params) if s.nav_enabled else {}
    calls.update(parts)
    state_now = runs["plan"].args[1]
    plan_parts = []
    if s.planner_occlusion:
        table = functools.partial(view_table, centres=search.centres, static=s)
        calls["view table"] = _run(
            batch,
            search.batched(table, 2, with_model=False),
            state_now.nav.log_odds,
            state_now.pose[:, :2],
        )
        plan_parts.append("view table")
    if s.planner_reachability:

        def closed_goal_cost(log_odds, xy, p):
            return reachable_goal_cost(inflate(log_odds, p, s), xy, p, s)

        calls["reachability"] = _run(
            batch,
            search.batched(closed_goal_cost, 2, with_model=False),
            state_now.nav.log_odds,
            state_now.pose[:, :2],
            params,
        )
        plan_parts.append("reachability")
    calls["step"] = runs["step"]

    tracing = jax.profiler.trace(str(trace_dir)) if trace_dir is not None else nullcontext()
    with tracing:
        times = {
            n: median_seconds(lambda r=r: r.fn(batch, *r.args), repeats, 0, n)
            for n, r in calls.items()
        }
        if search.method.bottom_up:
            times["host AIM"] = median_seconds(
                lambda: search.aim(rgb, attending), repeats, 1, "host AIM"
            )
    stages = {n: times[n] for n in names}
    result = {
        "stages": stages,
        "plan": times["plan"],
        "plan_parts": {n: times[n] for n in plan_parts},
        "sum": sum(stages.values()),
        "step": times["step"],
        "parts": {},
        "part_calls": {},
        "first_s": {n: r.first_s for n, r in calls.items()},
        "runs": runs,
        "device": device_description(),
        "method": method,
        "worlds": worlds,
        "execute": s.execute,
        "cycles": cycles,
    }
    if parts:
        steps, segments = _per_act_counts(search, runs)
        per_call = {
            "scan + update map": stages["scan"] + stages["update map"],
            **{n: times[n] for n in parts},
        }
        per_call["physics following"] /= s.nav_replan_steps
        counts = {n: segments for n in per_call}
        counts["physics following"] = steps
        result["part_calls"] = {n: (counts[n], per_call[n]) for n in per_call}
        result["parts"] = {n: counts[n] * per_call[n] for n in per_call}
    return result


def step_table(result: dict[str, Any]) -> str:
    """The ``bench step`` result as a Markdown table: median ms per stage, each one's share
    of the step's sum, and the first (compiling) call's seconds."""
    total = result["sum"]
    first = result["first_s"]
    lines = [
        f"search step, {result['method']}, {result['worlds']} worlds, after"
        f" {result['cycles']} cycles, on {result['device']}",
        "",
        "| stage | median ms | share of step | first call s |",
        "| --- | ---: | ---: | ---: |",
    ]

    def row(name: str, seconds: float, share: str, first_s: float | None) -> None:
        f = "" if first_s is None else f"{first_s:.1f}"
        lines.append(f"| {name} | {seconds * 1e3:.3f} | {share} | {f} |")

    for name, t in result["stages"].items():
        row(name, t, f"{100 * t / total:.1f} %", first.get(name))
        if name == "act":
            for part, t_part in result["parts"].items():
                calls, each = result["part_calls"][part]
                unit = "steps" if part == "physics following" else "segments"
                label = f"  part of act: {part} ({calls:.1f} {unit} x {each * 1e3:.3f} ms)"
                row(label, t_part, f"({100 * t_part / total:.1f} %)", first.get(part))
    row(f"plan (once per {result['execute']} actions)", result["plan"], "", first["plan"])
    for part, t_part in result.get("plan_parts", {}).items():
        row(f"  part of plan: {part}", t_part, "", first[part])
    row("**sum of the step's stage medians**", total, "100 %", None)
    row("**measured step** (Search.step_to, batched)", result["step"], "", first["step"])
    return "\n".join(lines)


# --- the command ---------------------------------------------------------------------------


def _positive(option: str, value: int, low: int = 1) -> None:
    if value < low:
        raise UsageError(f"{option} = {value} is not allowed: must be an integer >= {low}")


def step_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="avs-jax bench step",
        description="Median time of each stage of one search step (see avs_jax.profiling).",
    )
    p.add_argument("config", help="config file (or the name of a shipped one)")
    add_overrides_option(p)
    p.add_argument("--method", default="NOSAL", help=f"search method: {', '.join(METHOD_NAMES)}")
    p.add_argument("--worlds", type=int, default=8, help="worlds in the batch (B >= 1)")
    p.add_argument("--repeats", type=int, default=10, help="timed runs per stage (>= 1)")
    p.add_argument("--cycles", type=int, default=2, help="search cycles run before timing")
    p.add_argument("--trace", default=None, metavar="DIR", help="write a jax.profiler trace")
    return p


def check_step_args(args: argparse.Namespace) -> None:
    """Raise on bad ``bench step`` options, naming the option, the value and what is allowed."""
    if args.method not in METHOD_NAMES:
        raise UsageError(
            f"--method = {args.method!r} is not allowed: must be one of {', '.join(METHOD_NAMES)}"
        )
    _positive("--worlds", args.worlds)
    _positive("--repeats", args.repeats)
    _positive("--cycles", args.cycles, 0)


def step_main(argv: list[str]) -> int:
    """``avs-jax bench step``; returns the exit status."""
    args = step_parser().parse_args(argv)
    try:
        check_step_args(args)
        config = load_config(args.config, args.overrides)
    except (UsageError, ConfigError) as e:
        return failed("bench step", e)
    result = profile_step(config, args.method, args.worlds, args.repeats, args.cycles, args.trace)
    print(step_table(result))
    if args.trace:
        print(f"\ntrace written under {Path(args.trace) / 'plugins' / 'profile'}")
    return 0


COMMANDS = ("step", "planner-study")


def main(argv: list[str]) -> int:
    """``avs-jax bench step ...`` or ``avs-jax bench planner-study ...``; the exit status."""
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: avs-jax bench {step,planner-study} ... (-h after either for its options)")
        return 0 if argv else 2
    if argv[0] == "step":
        return step_main(argv[1:])
    if argv[0] == "planner-study":
        from avs_jax.study.planner_study import study_main

        return study_main(argv[1:])
    print(
        f"avs-jax bench: error: subcommand {argv[0]!r} is unknown; allowed: {', '.join(COMMANDS)}",
        file=sys.stderr,
    )
    return 2
