"""Profiling and the planner study: ``avs-jax bench step`` and ``avs-jax bench planner-study``.

``bench step CONFIG`` times one search step stage by stage: each stage is its own jitted,
vmapped function composed from the public module functions (the camera, detection,
attention, belief, planner and physics modules), the same calls one step of
:class:`avs_jax.search.Search` makes, run on the state reached after a few real search
cycles. Each stage is compiled before it is timed and its result blocked on; the medians,
the whole-step total and each stage's share are printed with the device. ``--trace DIR``
records the timed runs with :func:`jax.profiler.trace` (TensorBoard's profile plugin or
Perfetto open ``DIR/plugins/profile/*/``), each stage named by a trace annotation and a
``jax.named_scope``.

``bench planner-study`` runs the planner study (:func:`run_study`; ``python
bench/planner_study.py`` runs the same command): decision problems captured from real
searches of a config (plus synthetic blob beliefs) are solved by every planner, each answer
compared on the same utility J with the exhaustive lattice optimum, and whole searches are
run with each planner plugged into :class:`avs_jax.search.SearchEnv`.
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import statistics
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

from avs_jax import belief as bel
from avs_jax.attention.saliency import mode_of, needs_aim, saliency_map
from avs_jax.config import METHODS, Config, ConfigError, load_config
from avs_jax.planner import PlanProblem, plan_optax
from avs_jax.sensing.camera import Observation
from avs_jax.sensing.culling import renderer
from avs_jax.sensing.detection import detect
from avs_jax.world.batch import BATCHED_FIELDS
from avs_jax.world.physics import execute_action, pose_of

STAGES = (
    "render",
    "detection",
    "attention (host AIM)",
    "attention (device)",
    "belief update",
    "plan",
    "physics",
)
"""Stages of one search step, in the order a step runs them (plan: one decision)."""


def device_description() -> str:
    """The default device, e.g. 'cpu (cpu)' or 'NVIDIA H100 80GB HBM3 (gpu)'."""
    d = jax.devices()[0]
    count = jax.device_count()
    kind = getattr(d, "device_kind", d.platform)
    return f"{kind}{f' x{count}' if count > 1 else ''} ({d.platform})"


def stages_of(method: str) -> tuple[str, ...]:
    """The stages a method's step runs (the attention stages only where it has them)."""
    mode = mode_of(method)
    skip = set()
    if mode == "none":
        skip = {"attention (host AIM)", "attention (device)"}
    elif not needs_aim(mode):
        skip = {"attention (host AIM)"}
    return tuple(s for s in STAGES if s not in skip)


def median_seconds(fn: Callable[[], Any], repeats: int, name: str) -> float:
    """Median wall seconds of ``fn()`` blocked until ready, each run annotated ``name``."""
    times = []
    for _ in range(repeats):
        with jax.profiler.TraceAnnotation(name):
            t = time.perf_counter()
            jax.block_until_ready(fn())
            times.append(time.perf_counter() - t)
    return statistics.median(times)


# --- bench step ------------------------------------------------------------------------------


class UsageError(ValueError):
    """Bad command-line input (reported before anything is compiled)."""


def _positive(option: str, value: int, allowed: str = ">= 1") -> None:
    if value < 1:
        raise UsageError(f"{option} = {value} is not allowed: must be an integer {allowed}")


def step_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="avs-jax bench step",
        description="Median time of each stage of one search step (see avs_jax.profiling).",
    )
    p.add_argument("config", help="config file (or the name of a shipped one)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="S.K=V")
    p.add_argument("--method", default="NOSAL", help=f"search method: {', '.join(METHODS)}")
    p.add_argument("--worlds", type=int, default=8, help="worlds in the batch (B >= 1)")
    p.add_argument("--repeats", type=int, default=10, help="timed runs per stage (>= 1)")
    p.add_argument("--cycles", type=int, default=2, help="search cycles run before timing")
    p.add_argument("--trace", default=None, metavar="DIR", help="write a jax.profiler trace")
    return p


def check_step_args(args: argparse.Namespace) -> None:
    """Raise on bad ``bench step`` options, naming the option, the value and what is allowed."""
    if args.method not in METHODS:
        raise UsageError(
            f"--method = {args.method!r} is not allowed: must be one of {', '.join(METHODS)}"
        )
    _positive("--worlds", args.worlds)
    _positive("--repeats", args.repeats)
    if args.cycles < 0:
        raise UsageError(f"--cycles = {args.cycles} is not allowed: must be an integer >= 0")


def _model_axes(model: mjx.Model):
    """vmap in_axes of a batched mjx.Model: 0 on the per-world fields, None elsewhere."""
    return jax.tree.map(lambda _: None, model).tree_replace({k: 0 for k in BATCHED_FIELDS})


@dataclasses.dataclass(frozen=True)
class StepStages:
    """Each stage of one step as a jitted function of batched inputs (leading world axis).

    Built from a :class:`avs_jax.search.Search` and its batch; every function mirrors what
    ``Search`` does in that stage for one world, vmapped over the B worlds.
    """

    render: Callable
    detection: Callable
    attention_host: Callable | None
    attention_device: Callable | None
    belief: Callable
    plan: Callable
    physics: Callable


def make_stages(search, batch, params) -> StepStages:
    """The stage functions of ``search`` (a :class:`avs_jax.search.Search`) on ``batch``."""
    from avs_jax.search import occupancy_update

    s, tpl, mode = search.static, search.template, search.mode
    centres = bel.cell_centres(s.grid_side, s.cell_m)
    geom_target = jnp.asarray(tpl.geom_target)
    axes = getattr(batch, "in_axes", None)
    axes = _model_axes(batch.model) if axes is None else axes

    def render_one(model, data):
        with jax.named_scope("render"):
            return renderer(s)(model, data, pose_of(data), s, tpl.floor_id, tpl.robot_body)

    def detect_one(key, data, geom, found, info):
        with jax.named_scope("detection"):
            detected, pixels = detect(
                key,
                pose_of(data),
                geom,
                geom_target,
                info.target_xyz,
                info.target_active,
                params,
                s,
            )
            return found | detected, detected & ~found, pixels

    def aim_one(rgb, active):
        with jax.named_scope("attention_host_aim"):
            shape = jax.ShapeDtypeStruct((s.image_height, s.image_width), jnp.float32)
            return jax.pure_callback(search.aim, shape, rgb, active, vmap_method="expand_dims")

    def saliency_one(rgb, info_prime, info):
        with jax.named_scope("attention_device"):
            hist = search.hist
            if hist is not None and hist.ndim == 4:  # one histogram per target template
                hist = hist[info.template_index]
            return saliency_map(
                mode,
                rgb,
                info_prime,
                hist,
                params.omega_a,
                params.omega_b,
                s.bp_binarize,
                s.bp_chromaticity,
            )

    def belief_one(belief, inhibition, occupancy, obs: Observation, f, data, new, info):
        with jax.named_scope("belief_update"):
            pose = pose_of(data)
            b = belief
            for t in range(info.target_xyz.shape[0]):
                cleared, _ = bel.clear_around(
                    b, centres, info.target_xyz[t, :2], params.found_clear_radius
                )
                b = jnp.where(new[t], cleared, b)
            if mode != "none":
                stimulus = bel.project_saliency(
                    f, obs.points, obs.geom, tpl.floor_id, s.grid_side, s.cell_m
                )
                inhibition = bel.inhibit(
                    inhibition, stimulus, pose, centres, params.d_max, params.d_min
                )
                b, _ = bel.fuse_stimulus(b, stimulus, inhibition, params.epsilon)
            hidden = None
            if s.occlusion_aware:
                middle = obs.range_m[s.image_height // 2]
                hidden = bel.hidden_cells(middle, pose, centres, s.fov_rad, s.cell_m)
            b, _ = bel.negative_update(b, pose, centres, params, s.angle_peak_one, hidden)
            return b, inhibition, occupancy_update(occupancy, obs, tpl.floor_id, s)

    def plan_one(key, data, belief, occupancy, warm):
        with jax.named_scope("plan"):
            problem = PlanProblem(pose_of(data), belief, centres, occupancy)
            return plan_optax(key, problem, warm, params, s)

    def physics_one(model, data, action, active):
        with jax.named_scope("physics"):
            return execute_action(model, data, action, active, params, s)

    def batched(fn, model_first=False):
        if model_first:
            return jax.jit(
                lambda model, *a: jax.vmap(fn, in_axes=(axes,) + (0,) * len(a))(model, *a)
            )
        return jax.jit(jax.vmap(fn))

    return StepStages(
        render=batched(render_one, model_first=True),
        detection=batched(detect_one),
        attention_host=batched(aim_one) if needs_aim(mode) else None,
        attention_device=batched(saliency_one) if mode != "none" else None,
        belief=batched(belief_one),
        plan=batched(plan_one),
        physics=batched(physics_one, model_first=True),
    )


def _keys(seed: int, count: int) -> jax.Array:
    return jax.random.split(jax.random.key(seed), count)


def _warm_state(env, stages: StepStages, keys: jax.Array, cycles: int, execute: int):
    """Reset and run ``cycles`` search cycles (plan with the stage's planner, execute E)."""
    state = env.reset(keys)
    for c in range(cycles):
        plan = stages.plan(
            _keys(1000 + c, keys.shape[0]),
            state.data,
            state.belief,
            state.occupancy,
            state.warm_start,
        )
        for e in range(execute):
            state = env.step(state, plan.actions[:, e])
    return state


def stage_calls(stages: StepStages, batch, state, method: str) -> dict[str, Callable[[], Any]]:
    """One zero-argument call per stage on ``state``, inputs computed by the earlier stages.

    Every stage function is compiled (``lower().compile()``) here, before any timing.
    """
    worlds = state.belief.shape[0]
    model, info = batch.model, batch.info
    keys = _keys(7, worlds)
    obs = stages.render(model, state.data)
    _, new, _ = stages.detection(keys, state.data, obs.geom, state.found, info)
    info_prime = None
    active = ~state.done
    if stages.attention_host is not None:
        info_prime = stages.attention_host(obs.rgb, active)
    f = state.saliency
    if stages.attention_device is not None:
        f = stages.attention_device(obs.rgb, info_prime, info)
    plan = stages.plan(keys, state.data, state.belief, state.occupancy, state.warm_start)
    calls = {
        "render": (stages.render, (model, state.data)),
        "detection": (stages.detection, (keys, state.data, obs.geom, state.found, info)),
        "attention (host AIM)": (stages.attention_host, (obs.rgb, active)),
        "attention (device)": (stages.attention_device, (obs.rgb, info_prime, info)),
        "belief update": (
            stages.belief,
            (state.belief, state.inhibition, state.occupancy, obs, f, state.data, new, info),
        ),
        "plan": (stages.plan, (keys, state.data, state.belief, state.occupancy, state.warm_start)),
        "physics": (stages.physics, (model, state.data, plan.actions[:, 0], active)),
    }
    out = {}
    for name in stages_of(method):
        fn, args = calls[name]
        compiled = fn.lower(*args).compile()
        out[name] = lambda compiled=compiled, args=args: compiled(*args)
    return out


def profile_step(
    config: Config,
    method: str = "NOSAL",
    worlds: int = 8,
    repeats: int = 10,
    cycles: int = 2,
    trace_dir: str | Path | None = None,
) -> dict[str, Any]:
    """Median seconds per stage of one step of ``worlds`` worlds of ``method``.

    Returns {"stages": {stage: seconds}, "total": seconds (sum of the stages, one decision
    and one action), "per_action": seconds with the plan shared by the E executed actions,
    "fused_step": seconds of ``Search.step`` (physics + observation; None without cycles),
    "device", "method", "worlds", "execute"}.
    """
    from avs_jax.experiments import Runner, trial_grid, trial_key
    from avs_jax.search import SearchEnv

    config = dataclasses.replace(
        config, trials=dataclasses.replace(config.trials, methods=(method,))
    )
    runner = Runner(config)
    search = runner.search_for(method)
    trials = [t for t in trial_grid(config) if t.method == method]
    trials = [trials[i % len(trials)] for i in range(worlds)]
    batch = runner.batch(trials)
    keys = jnp.stack([trial_key(config.trials.seed, t) for t in trials])
    env = SearchEnv(search, batch, runner.params, method)
    stages = make_stages(search, batch, runner.params)
    execute = search.static.execute
    state = _warm_state(env, stages, keys, cycles, execute)
    calls = stage_calls(stages, batch, state, method)
    action = stages.plan(keys, state.data, state.belief, state.occupancy, state.warm_start)
    action = action.actions[:, 0]
    fused = None
    if cycles > 0:
        jax.block_until_ready(env.step(state, action))
    tracing = jax.profiler.trace(str(trace_dir)) if trace_dir is not None else nullcontext()
    with tracing:
        times = {name: median_seconds(call, repeats, name) for name, call in calls.items()}
        if cycles > 0:
            fused = median_seconds(lambda: env.step(state, action), repeats, "search.step")
    total = sum(times.values())
    per_action = total - times["plan"] + times["plan"] / execute
    return {
        "stages": times,
        "total": total,
        "per_action": per_action,
        "fused_step": fused,
        "device": device_description(),
        "method": method,
        "worlds": worlds,
        "execute": execute,
    }


def step_table(result: dict[str, Any]) -> str:
    """The ``bench step`` result as a Markdown table (milliseconds and shares)."""
    total = result["total"]
    lines = [
        f"search step, {result['method']}, {result['worlds']} worlds, on {result['device']}",
        "",
        "| stage | median ms | share of step |",
        "| --- | ---: | ---: |",
    ]
    for name, t in result["stages"].items():
        lines.append(f"| {name} | {t * 1e3:.3f} | {100 * t / total:.1f} % |")
    lines.append(f"| **step total** (sum) | {total * 1e3:.3f} | 100 % |")
    e = result["execute"]
    lines.append(
        f"| per executed action (plan / E, E = {e}) | {result['per_action'] * 1e3:.3f} | |"
    )
    if result["fused_step"] is not None:
        lines.append(
            f"| Search.step, fused (physics + observation) | {result['fused_step'] * 1e3:.3f} | |"
        )
    return "\n".join(lines)


def step_main(argv: list[str]) -> int:
    """``avs-jax bench step``; returns the exit status."""
    args = step_parser().parse_args(argv)
    try:
        check_step_args(args)
        config = load_config(args.config, args.overrides)
    except (UsageError, ConfigError) as e:
        print(f"avs-jax bench step: error: {e}", file=sys.stderr)
        return 2
    result = profile_step(config, args.method, args.worlds, args.repeats, args.cycles, args.trace)
    print(step_table(result))
    if args.trace:
        print(f"\ntrace written under {Path(args.trace) / 'plugins' / 'profile'}")
    return 0


# --- the planner study ---------------------------------------------------------------------

SEARCH_PLANNERS = ("adam", "sgd", "lbfgs", "adam-fd", "adam-anneal", "greedy", "lattice", "scipy")
"""Planners the study can run whole searches with (``--search-planners``)."""

TIME_GRIDS = ("full", "diagonal", "none")


@dataclasses.dataclass(frozen=True)
class StudyOptions:
    """What the planner study runs; K0, M0, N0 are the config's restarts, iterations, horizon.

    problems: decision problems captured from real searches; synthetic: blob-belief ones.
    optimizers: run over restarts x iterations at N0; horizon_optimizers: also at every N of
    ``horizons``. fd_rel_step: relative step of the finite-difference gradients (the optax
    loop's and scipy's). anneal_from: β0 of the annealed rows (β0 -> β). scipy_*: the
    trust-constr rows (K in scipy_restarts, on the first scipy_problems problems).
    lattice_budget: most plans of the exhaustive reference per problem (headings chosen to
    fit, lattice_steps lengths). greedy_turns x greedy_steps: the greedy planner's lattice.
    time_grid: which optax rows are timed (full: all; diagonal: K0 or M0 or N0 held).
    search_trials: worlds of the whole searches (and of the capture run).
    """

    problems: int = 12
    synthetic: int = 4
    seed: int = 0
    optimizers: tuple[str, ...] = ("adam", "sgd", "lbfgs")
    horizon_optimizers: tuple[str, ...] = ("adam", "sgd", "lbfgs")
    restarts: tuple[int, ...] = (1, 4, 16, 64)
    iterations: tuple[int, ...] = (10, 30, 100, 300)
    horizons: tuple[int, ...] = (2, 3, 4, 5)
    fd_rel_step: float = 1e-3
    anneal_from: tuple[float, ...] = (2.0,)
    scipy_restarts: tuple[int, ...] = (1, 4, 16)
    scipy_maxiter: int = 100
    scipy_problems: int = 8
    lattice_budget: int = 120_000
    lattice_steps: int = 3
    greedy_turns: int = 72
    greedy_steps: int = 5
    time_grid: str = "diagonal"
    timing_problems: int = 3
    repeats: int = 3
    search_trials: int = 8
    search_planners: tuple[str, ...] = (
        "adam",
        "sgd",
        "lbfgs",
        "adam-fd",
        "adam-anneal",
        "greedy",
    )


QUICK = dict(
    problems=4,
    synthetic=2,
    optimizers=("adam", "lbfgs"),
    horizon_optimizers=("adam",),
    restarts=(1, 4, 16),
    iterations=(10, 30, 100),
    horizons=(2, 3),
    scipy_restarts=(4,),
    scipy_maxiter=30,
    scipy_problems=2,
    lattice_budget=20_000,
    timing_problems=2,
    search_trials=2,
    search_planners=("adam", "greedy"),
)
"""``--quick``: a small subset (for a first look; options given explicitly still win)."""


def check_study_options(o: StudyOptions) -> None:
    """Raise on bad study options, naming the option, the value and what is allowed."""
    from avs_jax.planner import OPTIMIZERS

    def each(option, values, allowed):
        for v in values:
            if v not in allowed:
                raise UsageError(
                    f"{option} contains {v!r}, which is not allowed: use {', '.join(allowed)}"
                )

    each("--optimizers", o.optimizers, OPTIMIZERS)
    each("--horizon-optimizers", o.horizon_optimizers, OPTIMIZERS)
    each("--search-planners", o.search_planners, SEARCH_PLANNERS)
    if o.time_grid not in TIME_GRIDS:
        raise UsageError(
            f"--time-grid = {o.time_grid!r} is not allowed: use {', '.join(TIME_GRIDS)}"
        )
    for option, values in (
        ("--restarts", o.restarts),
        ("--iterations", o.iterations),
        ("--horizons", o.horizons),
        ("--scipy-restarts", o.scipy_restarts),
    ):
        if not values or min(values) < 1:
            raise UsageError(
                f"{option} = {list(values)} is not allowed: integers >= 1, at least one"
            )
    for option, value, low in (
        ("--problems", o.problems, 0),
        ("--synthetic", o.synthetic, 0),
        ("--scipy-maxiter", o.scipy_maxiter, 1),
        ("--scipy-problems", o.scipy_problems, 0),
        ("--lattice-budget", o.lattice_budget, 1),
        ("--lattice-steps", o.lattice_steps, 1),
        ("--timing-problems", o.timing_problems, 1),
        ("--repeats", o.repeats, 1),
        ("--search-trials", o.search_trials, 0),
    ):
        if value < low:
            raise UsageError(f"{option} = {value} is not allowed: must be an integer >= {low}")
    if o.greedy_turns < 1 or o.greedy_steps < 1:
        raise UsageError(
            f"--greedy-lattice = {o.greedy_turns} {o.greedy_steps} is not allowed: integers >= 1"
        )
    if o.problems + o.synthetic < 1:
        raise UsageError("--problems + --synthetic = 0 is not allowed: the study needs a problem")
    if o.problems > 0 and o.search_trials < 1:
        raise UsageError(
            f"--search-trials = {o.search_trials} is not allowed with --problems = {o.problems}:"
            " real problems are captured from searches, so it must be >= 1"
        )
    if not o.fd_rel_step > 0:
        raise UsageError(f"--fd-rel-step = {o.fd_rel_step} is not allowed: must be > 0")
    if any(not b > 0 for b in o.anneal_from):
        raise UsageError(
            f"--anneal-from = {list(o.anneal_from)} is not allowed: values must be > 0"
        )


class ProblemSet(NamedTuple):
    """P decision problems: batched :class:`PlanProblem` (leading axis P), (P, N0, 2) float32
    warm starts (the captured plan tails; zeros for synthetic), and each one's source."""

    problems: PlanProblem
    warm: np.ndarray
    source: tuple[str, ...]


def warm_for(warm: np.ndarray, horizon: int) -> np.ndarray:
    """(..., N0, 2) warm starts cut or zero-padded to (..., horizon, 2)."""
    n0 = warm.shape[-2]
    if horizon <= n0:
        return warm[..., :horizon, :]
    pad = np.zeros((*warm.shape[:-2], horizon - n0, 2), np.float32)
    return np.concatenate([warm, pad], axis=-2)


def synthetic_problems(count: int, static, seed: int) -> dict[str, np.ndarray]:
    """``count`` blob-belief problems: 1-3 Gaussian blobs, 5 % random obstacles, free pose."""
    rng = np.random.default_rng(seed)
    n, cell = static.grid_side, static.cell_m
    centres = np.asarray(bel.cell_centres(n, cell))
    size = n * cell
    out = {"pose": [], "belief": [], "occupancy": []}
    for _ in range(count):
        blobs = int(rng.integers(1, 4))
        means = rng.uniform(0, size, (blobs, 2))
        widths = rng.uniform(1.0, 4.0, blobs) * size / 20.0
        w = sum(np.exp(-0.5 * np.sum((centres - m) ** 2, 1) / s**2) for m, s in zip(means, widths))
        w = w + 1e-3
        pose = np.array([*rng.uniform(2, size - 2, 2), rng.uniform(-np.pi, np.pi)], np.float32)
        occ = (rng.random((n, n)) < 0.05).astype(np.float32)
        occ[min(int(pose[1] / cell), n - 1), min(int(pose[0] / cell), n - 1)] = 0.0
        out["pose"].append(pose)
        out["belief"].append((w / w.sum()).astype(np.float32))
        out["occupancy"].append(occ)
    return {k: np.stack(v) if v else np.zeros((0,)) for k, v in out.items()}


def batched_problems(pose, belief, occupancy, static) -> PlanProblem:
    """A batched :class:`PlanProblem` from (P, 3) poses, (P, G) beliefs, (P, n, n) grids."""
    centres = bel.cell_centres(static.grid_side, static.cell_m)
    count = pose.shape[0]
    return PlanProblem(
        jnp.asarray(pose, jnp.float32),
        jnp.asarray(belief, jnp.float32),
        jnp.broadcast_to(centres, (count, *centres.shape)),
        jnp.asarray(occupancy, jnp.float32),
    )


def take(problems: PlanProblem, index) -> PlanProblem:
    """Problem(s) ``index`` of a batched :class:`PlanProblem`."""
    return jax.tree.map(lambda x: x[index], problems)


# --- planners as batched functions -----------------------------------------------------------


def _lattice_shape(horizon: int, budget: int, steps: int) -> tuple[int, int]:
    """(headings, lengths) of the largest reference lattice with (h·l)^N <= budget."""
    per_step = max(1, int(np.floor(budget ** (1.0 / horizon) + 1e-9)))
    return max(1, per_step // steps), min(steps, per_step)


def _single_lattice(params, turns: int, steps: int) -> np.ndarray:
    from avs_jax.study import action_lattice

    return action_lattice(float(params.turn_max), float(params.step_max), turns, steps)


@functools.cache
def _optax_fn(static, fd_step: float | None, batched: bool):
    """(key, problem, warm, params) -> Plan: the optax decision of ``static``, with autodiff
    or forward-difference gradients."""
    from avs_jax import planner as pl

    def one(key, problem, warm, params):
        if fd_step is None:
            return pl.plan_optax(key, problem, warm, params, static)
        grid = _grid_one(static, (static.restarts,), (static.iterations,), fd_step)(
            key, problem, warm, params
        )
        return pl.Plan(grid.actions[0, 0], grid.utility[0, 0])

    return jax.jit(jax.vmap(one, in_axes=(0, 0, 0, None)) if batched else one)


def _grid_one(static, restarts, checkpoints, fd_step):
    from avs_jax import planner as pl
    from avs_jax import study as st

    def one(key, problem, warm, params):
        grad_fn, cost = None, 1
        if fd_step is not None:

            def objective(z):
                return pl.utility(pl.to_actions(z, params), problem, params, static)

            grad_fn = st.fd_value_and_grad(objective, fd_step)
            cost = st.fd_evaluations(static.horizon)
        return st.plan_optax_grid(
            key, problem, warm, params, static, restarts, checkpoints, grad_fn, cost
        )

    return one


@functools.cache
def _grid_fn(static, restarts, checkpoints, fd_step):
    """Batched :func:`avs_jax.study.plan_optax_grid` over problems (params shared)."""
    one = _grid_one(static, restarts, checkpoints, fd_step)
    return jax.jit(jax.vmap(one, in_axes=(0, 0, 0, None)))


@functools.cache
def _lattice_fn(static):
    from avs_jax import study as st

    return jax.jit(lambda problem, plans, params: st.plan_lattice(problem, plans, params, static))


@functools.cache
def _greedy_fn(static, batched: bool):
    from avs_jax import study as st

    def one(problem, single, params):
        return st.plan_greedy_sequence(problem, single, params, static)

    return jax.jit(jax.vmap(one, in_axes=(0, None, None)) if batched else one)


@functools.cache
def _greedy_step_fn(static):
    from avs_jax import study as st

    def one(problem, single, params):
        return st.plan_greedy(problem, single, params, static)

    return jax.jit(jax.vmap(one, in_axes=(0, None, None)))


@functools.cache
def _seeds_fn(static, batched: bool):
    """The best of the K restart starts, before any iteration."""
    from avs_jax import planner as pl

    def one(key, problem, warm, params):
        starts = pl.restart_plans(key, problem, warm, params, static)
        js = jax.vmap(lambda a: pl.utility(a, problem, params, static))(starts)
        best = jnp.argmax(js)
        return pl.Plan(starts[best], js[best])

    return jax.jit(jax.vmap(one, in_axes=(0, 0, 0, None)) if batched else one)


@functools.cache
def _restarts_fn(static):
    from avs_jax import planner as pl

    return jax.jit(
        jax.vmap(
            lambda k, p, w, params: pl.restart_plans(k, p, w, params, static),
            in_axes=(0, 0, 0, None),
        )
    )


def _time_decision(fn, args_of, count: int, repeats: int, name: str) -> float:
    """Median seconds of one decision: compiled first, then ``repeats`` runs on each of the
    first ``count`` problems (``args_of(i)`` gives problem i's arguments), blocked."""
    times = []
    compiled = None
    for i in range(count):
        args = args_of(i)
        if compiled is None:
            compiled = fn.lower(*args).compile()
        jax.block_until_ready(compiled(*args))
        for _ in range(repeats):
            with jax.profiler.TraceAnnotation(name):
                t = time.perf_counter()
                jax.block_until_ready(compiled(*args))
                times.append(time.perf_counter() - t)
    return statistics.median(times)


# --- the study --------------------------------------------------------------------------------


@dataclasses.dataclass
class StudyResult:
    """Decision rows, whole-search rows, metadata, and per decision row the returned
    actions (P_row, N, 2), their reported J (P_row,) and the problem indices used."""

    rows: list[dict[str, Any]]
    searches: list[dict[str, Any]]
    meta: dict[str, Any]
    details: dict[str, dict[str, np.ndarray]]
    problems: ProblemSet | None = None


TIMING_COLUMNS = ("time_ms", "wall_s")
"""Columns that vary from run to run; everything else is determined by the seeds."""


def gap_stats(j: np.ndarray, reference: np.ndarray) -> dict[str, float]:
    """Relative gaps (J_ref - J) / |J_ref| per problem: median, p95 and worst (largest)."""
    gaps = (reference - j) / np.abs(reference)
    return {
        "gap_median": float(np.median(gaps)),
        "gap_p95": float(np.quantile(gaps, 0.95)),
        "gap_worst": float(np.max(gaps)),
    }


def _keys_for(seed: int, count: int, salt: int = 0) -> jax.Array:
    base = jax.random.fold_in(jax.random.key(seed), salt)
    return jnp.stack([jax.random.fold_in(base, i) for i in range(count)])


class _Study:
    """One study run: holds config, options, problems, references and the rows so far."""

    def __init__(self, config: Config, options: StudyOptions, runner=None):
        from avs_jax.config import params_of, static_of

        self.config, self.o = config, options
        self.static0, self.params = static_of(config), params_of(config)
        self.runner = runner
        self.rows: list[dict[str, Any]] = []
        self.details: dict[str, dict[str, np.ndarray]] = {}
        self.searches: list[dict[str, Any]] = []
        self.lattice: dict[int, dict[str, Any]] = {}

    # ---- shapes ----

    def static(self, **changes):
        return dataclasses.replace(self.static0, **changes)

    def home(self) -> tuple[int, int, int]:
        s = self.static0
        return s.restarts, s.iterations, s.horizon

    def timed(self, k: int, m: int, n: int) -> bool:
        if self.o.time_grid == "none":
            return False
        if self.o.time_grid == "full":
            return True
        k0, m0, n0 = self.home()
        return (n == n0 and (k == k0 or m == m0)) or (k == k0 and m == m0)

    # ---- problems ----

    def problem_args(self, horizon: int, index=slice(None)):
        ps = self.ps
        keys = _keys_for(self.o.seed, len(ps.source), salt=horizon)
        warm = jnp.asarray(warm_for(ps.warm, horizon))
        return keys[index], take(ps.problems, index), warm[index]

    def set_problems(self, ps: ProblemSet) -> None:
        self.ps = ps

    # ---- rows ----

    def add(self, label: str, fields: dict, actions, utility, index, time_ms=None) -> None:
        n = int(np.asarray(actions).shape[-2])
        ref = self.lattice[n]["utility"][index] if n in self.lattice else None
        utility = np.asarray(utility, np.float64)
        row = {"label": label, **fields, "N": n, "problems": int(len(utility))}
        row.update(gap_stats(utility, ref) if ref is not None else {})
        row["j_mean"] = float(np.mean(utility))
        row["time_ms"] = None if time_ms is None else float(time_ms)
        self.rows.append(row)
        self.details[label] = {
            "actions": np.asarray(actions),
            "utility": np.asarray(utility, np.float32),
            "index": np.arange(len(self.ps.source))[index],
        }

    def run_lattice(self, horizon: int, timed: bool) -> None:
        from avs_jax import planner as pl

        turns, steps = _lattice_shape(horizon, self.o.lattice_budget, self.o.lattice_steps)
        single = _single_lattice(self.params, turns, steps)
        plans = jnp.asarray(pl.lattice_plans(single, horizon))
        static = self.static(horizon=horizon)
        fn = _lattice_fn(static)
        _, probs, _ = self.problem_args(horizon)
        out = [fn(take(probs, i), plans, self.params) for i in range(len(self.ps.source))]
        actions = np.stack([np.asarray(p.actions) for p in out])
        utility = np.array([float(p.utility) for p in out])
        self.lattice[horizon] = {"utility": utility, "turns": turns, "steps": steps}
        t = None
        if timed:
            t = 1e3 * _time_decision(
                fn,
                lambda i: (take(probs, i), plans, self.params),
                self.o.timing_problems,
                self.o.repeats,
                "lattice",
            )
        fields = dict(method="lattice", optimizer="-", gradient="-", K=None, M=None)
        fields.update(beta=self.beta_label(None), evals=float(len(plans)), grads=0.0)
        self.add(f"lattice {turns}x{steps} N={horizon}", fields, actions, utility, slice(None), t)

    def beta_label(self, anneal_from: float | None) -> str:
        beta = float(self.params.beta)
        return f"{beta:g}" if anneal_from is None else f"{anneal_from:g}->{beta:g}"

    def run_grid(self, optimizer: str, horizon: int, fd_step: float | None = None) -> None:
        o = self.o
        restarts = o.restarts if fd_step is None else (self.static0.restarts,)
        checkpoints = tuple(sorted(o.iterations))
        static = self.static(horizon=horizon, optimizer=optimizer)
        keys, probs, warm = self.problem_args(horizon)
        grid = _grid_fn(static, tuple(sorted(restarts)), checkpoints, fd_step)(
            keys, probs, warm, self.params
        )
        grid = jax.tree.map(np.asarray, grid)
        method = "optax" if fd_step is None else "optax+fd"
        gradient = "autodiff" if fd_step is None else f"forward diff, rel {fd_step:g}"
        name = optimizer if fd_step is None else f"{optimizer}+fd"
        for a, k in enumerate(sorted(restarts)):
            for c, m in enumerate(checkpoints):
                t = None
                if self.timed(k, m, horizon) or (fd_step is not None and o.time_grid != "none"):
                    s = dataclasses.replace(static, restarts=k, iterations=m)
                    t = 1e3 * _time_decision(
                        _optax_fn(s, fd_step, False),
                        lambda i: (*jax.tree.map(lambda x: x[i], (keys, probs, warm)), self.params),
                        o.timing_problems,
                        o.repeats,
                        f"{name} K={k} M={m}",
                    )
                fields = dict(method=method, optimizer=optimizer, gradient=gradient, K=k, M=m)
                fields.update(
                    beta=self.beta_label(None),
                    evals=float(np.median(grid.evals[:, a, c])),
                    grads=float(np.median(grid.grads[:, a, c])),
                )
                self.add(
                    f"{name} K={k} M={m} N={horizon}",
                    fields,
                    grid.actions[:, a, c],
                    grid.utility[:, a, c],
                    slice(None),
                    t,
                )

    def run_anneal(self, anneal_from: float) -> None:
        from avs_jax import study as st

        k0, _, n0 = self.home()
        params = dataclasses.replace(self.params, beta_anneal_from=jnp.float32(anneal_from))
        keys, probs, warm = self.problem_args(n0)
        for m in sorted(self.o.iterations):
            static = self.static(iterations=m)
            plan = _optax_fn(static, None, True)(keys, probs, warm, params)
            t = None
            if self.o.time_grid != "none":
                t = 1e3 * _time_decision(
                    _optax_fn(static, None, False),
                    lambda i: (*jax.tree.map(lambda x: x[i], (keys, probs, warm)), params),
                    self.o.timing_problems,
                    self.o.repeats,
                    f"anneal M={m}",
                )
            evals = st.seed_evaluations(static) + k0 * (2 * m + 1)
            fields = dict(method="optax", optimizer="adam", gradient="autodiff", K=k0, M=m)
            fields.update(beta=self.beta_label(anneal_from), evals=float(evals), grads=k0 * m)
            label = f"adam beta {anneal_from:g}->{float(self.params.beta):g} K={k0} M={m} N={n0}"
            self.add(label, fields, plan.actions, plan.utility, slice(None), t)

    def run_reference_planners(self) -> None:
        from avs_jax import study as st

        k0, _, n0 = self.home()
        o = self.o
        keys, probs, warm = self.problem_args(n0)
        single = jnp.asarray(_single_lattice(self.params, o.greedy_turns, o.greedy_steps))
        static = self.static()
        greedy = _greedy_fn(static, True)(probs, single, self.params)
        t = None
        if o.time_grid != "none":
            t = 1e3 * _time_decision(
                _greedy_fn(static, False),
                lambda i: (take(probs, i), single, self.params),
                o.timing_problems,
                o.repeats,
                "greedy",
            )
        fields = dict(method="greedy", optimizer="-", gradient="-", K=None, M=None)
        fields.update(beta=self.beta_label(None), evals=float(len(single) * n0 + 1), grads=0.0)
        label = f"greedy {o.greedy_turns}x{o.greedy_steps} N={n0}"
        self.add(label, fields, greedy.actions, greedy.utility, slice(None), t)

        seeds = _seeds_fn(static, True)(keys, probs, warm, self.params)
        t = None
        if o.time_grid != "none":
            t = 1e3 * _time_decision(
                _seeds_fn(static, False),
                lambda i: (*jax.tree.map(lambda x: x[i], (keys, probs, warm)), self.params),
                o.timing_problems,
                o.repeats,
                "seeds",
            )
        fields = dict(method="seeds only", optimizer="-", gradient="-", K=k0, M=0)
        evals = st.seed_evaluations(static) + k0
        fields.update(beta=self.beta_label(None), evals=float(evals), grads=0.0)
        self.add(
            f"seed lattice K={k0} M=0 N={n0}", fields, seeds.actions, seeds.utility, slice(None), t
        )

    def run_scipy(self) -> None:
        from avs_jax import study as st

        o = self.o
        _, _, n0 = self.home()
        count = min(o.scipy_problems, len(self.ps.source))
        if count == 0:
            return
        kmax = max(o.scipy_restarts)
        static = self.static(restarts=kmax)
        keys, probs, warm = self.problem_args(n0)
        starts = np.asarray(_restarts_fn(static)(keys, probs, warm, self.params))
        # compile the float32 J once before anything is timed
        st.utility_jit(jnp.asarray(starts[0, 0]), take(probs, 0), self.params, static)
        per = []  # per problem, per start: (actions, J, evals, seconds)
        for p in range(count):
            prob = take(probs, p)
            runs = []
            for i in range(kmax):
                t = time.perf_counter()
                plan, evals = st.plan_scipy_fd(
                    prob, starts[p, i : i + 1], self.params, static, o.fd_rel_step, o.scipy_maxiter
                )
                runs.append(
                    (np.asarray(plan.actions), float(plan.utility), evals, time.perf_counter() - t)
                )
            per.append(runs)
        for k in sorted(o.scipy_restarts):
            best = [max(runs[:k], key=lambda r: r[1]) for runs in per]
            fields = dict(
                method="scipy trust-constr",
                optimizer="trust-constr",
                gradient=f"2-point, rel {o.fd_rel_step:g}",
                K=k,
                M=o.scipy_maxiter,
            )
            fields.update(
                beta=self.beta_label(None),
                evals=float(np.median([sum(r[2] for r in runs[:k]) for runs in per])),
                grads=0.0,
            )
            t = 1e3 * float(np.median([sum(r[3] for r in runs[:k]) for runs in per]))
            self.add(
                f"scipy-fd K={k} maxiter={o.scipy_maxiter} N={n0}",
                fields,
                np.stack([b[0] for b in best]),
                np.array([b[1] for b in best]),
                slice(0, count),
                t,
            )


# --- searches with a chosen planner ------------------------------------------------------------


def search_planner(name: str, params, static, options: StudyOptions):
    """(plan, execute) for whole searches: ``plan(keys (B,), problems, warm (B, N, 2))`` gives
    (B, N', 2) actions, of which the first ``execute`` run (greedy plans and runs one)."""
    from avs_jax import planner as pl
    from avs_jax import study as st

    if name in ("adam", "sgd", "lbfgs"):
        fn = _optax_fn(dataclasses.replace(static, optimizer=name), None, True)
        return (lambda k, p, w: fn(k, p, w, params).actions), static.execute
    if name == "adam-fd":
        fn = _optax_fn(static, options.fd_rel_step, True)
        return (lambda k, p, w: fn(k, p, w, params).actions), static.execute
    if name == "adam-anneal":
        annealed = dataclasses.replace(params, beta_anneal_from=jnp.float32(options.anneal_from[0]))
        fn = _optax_fn(static, None, True)
        return (lambda k, p, w: fn(k, p, w, annealed).actions), static.execute
    if name == "greedy":
        single = jnp.asarray(_single_lattice(params, options.greedy_turns, options.greedy_steps))
        fn = _greedy_step_fn(static)
        return (lambda k, p, w: fn(p, single, params).actions), 1
    if name == "lattice":
        turns, steps = _lattice_shape(static.horizon, options.lattice_budget, options.lattice_steps)
        plans = jnp.asarray(pl.lattice_plans(_single_lattice(params, turns, steps), static.horizon))
        fn = _lattice_fn(static)

        def lattice(k, p, w):
            out = [fn(take(p, i), plans, params).actions for i in range(p.pose.shape[0])]
            return jnp.stack(out)

        return lattice, static.execute
    if name == "scipy":
        kmax = max(options.scipy_restarts)
        s = dataclasses.replace(static, restarts=kmax)
        starts_fn = _restarts_fn(s)

        def scipy_plan(k, p, w):
            starts = np.asarray(starts_fn(k, p, w, params))
            out = [
                st.plan_scipy_fd(
                    take(p, i), starts[i], params, s, options.fd_rel_step, options.scipy_maxiter
                )[0].actions
                for i in range(p.pose.shape[0])
            ]
            return jnp.stack(out)

        return scipy_plan, static.execute
    raise ValueError(f"search planner {name!r} is unknown; allowed: {', '.join(SEARCH_PLANNERS)}")


def run_search(env, keys: jax.Array, plan, execute: int, static, seed: int, capture=None):
    """Run B searches to the end, planning with ``plan`` (see :func:`search_planner`).

    Mirrors :meth:`avs_jax.search.Search.cycle`: plan from the current pose, belief and
    occupancy with the last plan's unexecuted tail as warm start, execute the first
    ``execute`` actions (observing after each), until every world is done. ``capture``, a
    list, receives each active world's decision problem (pose, belief, occupancy, warm).
    Returns (final batched state, decisions made).
    """
    import math

    state = env.reset(keys)
    worlds = keys.shape[0]
    warm = np.zeros((worlds, static.horizon, 2), np.float32)
    decisions = 0
    for c in range(math.ceil(static.max_actions / execute) + 1):
        active = ~np.asarray(state.done)
        if not active.any():
            break
        problems = batched_problems(state.pose, state.belief, state.occupancy, static)
        if capture is not None:
            pose, belief, occ = (np.asarray(x) for x in (state.pose, state.belief, state.occupancy))
            for w in np.flatnonzero(active):
                capture.append((pose[w], belief[w], occ[w], warm[w].copy()))
        actions = np.asarray(
            plan(_keys_for(seed, worlds, salt=10_000 + c), problems, jnp.asarray(warm))
        )
        decisions += int(active.sum())
        for e in range(execute):
            state = env.step(state, jnp.asarray(actions[:, e]))
        tail = actions[:, execute:]
        warm = warm_for(tail, static.horizon) if tail.shape[1] else np.zeros_like(warm)
    return state, decisions


@functools.lru_cache(maxsize=4)
def _runner_for(config: Config):
    from avs_jax.experiments import Runner

    return Runner(config)


def _search_batch(runner, trials_count: int):
    from avs_jax.experiments import trial_grid, trial_key
    from avs_jax.search import SearchEnv

    config = runner.config
    trials = [t for t in trial_grid(config) if t.method == "NOSAL"]
    trials = [trials[i % len(trials)] for i in range(trials_count)]
    batch = runner.batch(trials)
    keys = jnp.stack([trial_key(config.trials.seed, t) for t in trials])
    return SearchEnv(runner.search_for("NOSAL"), batch, runner.params, "NOSAL"), keys


def _search_row(name: str, state, info, decisions: int, seconds: float) -> dict[str, Any]:
    from avs_jax.search import records

    rec = records(state, info)
    return {
        "planner": name,
        "trials": int(len(rec["actions"])),
        "mean_actions": float(np.mean(rec["actions"])),
        "found": float(np.mean(rec["found"])),
        "mean_sim_time_s": float(np.mean(rec["sim_time_s"])),
        "mean_path_m": float(np.mean(rec["path_length_m"])),
        "decisions": int(decisions),
        "wall_s": float(seconds),
    }


def capture_problem_set(
    captured: list, count: int, synthetic: int, static, seed: int
) -> ProblemSet:
    """``count`` problems drawn (seeded, without replacement) from the captured ones, in
    capture order, then ``synthetic`` blob problems."""
    rng = np.random.default_rng(seed)
    pick = np.sort(rng.choice(len(captured), size=min(count, len(captured)), replace=False))
    real = [captured[i] for i in pick]
    syn = synthetic_problems(synthetic, static, seed + 1)
    n0 = static.horizon
    pose = np.concatenate(
        [np.stack([r[0] for r in real]).reshape(-1, 3), syn["pose"].reshape(-1, 3)]
    )
    g = static.n_cells
    belief = np.concatenate(
        [np.stack([r[1] for r in real]).reshape(-1, g), syn["belief"].reshape(-1, g)]
    )
    side = static.grid_side
    occ = np.concatenate(
        [
            np.stack([r[2] for r in real]).reshape(-1, side, side),
            syn["occupancy"].reshape(-1, side, side),
        ]
    )
    warm = np.concatenate(
        [
            np.stack([r[3] for r in real]).reshape(-1, n0, 2),
            np.zeros((synthetic, n0, 2), np.float32),
        ]
    )
    source = ("search",) * len(real) + ("synthetic",) * synthetic
    return ProblemSet(batched_problems(pose, belief, occ, static), warm.astype(np.float32), source)


def run_study(
    config: Config, options: StudyOptions, runner=None, progress: bool = False
) -> StudyResult:
    """Run the planner study (see :class:`StudyOptions`); ``runner`` reuses compiled searches;
    ``progress`` prints each part's elapsed time to stderr."""
    check_study_options(options)
    t0 = time.perf_counter()

    def log(text: str) -> None:
        if progress:
            print(f"[{time.perf_counter() - t0:7.1f} s] {text}", file=sys.stderr, flush=True)

    config = dataclasses.replace(
        config, trials=dataclasses.replace(config.trials, methods=("NOSAL",))
    )
    study = _Study(config, options)
    o, static, params = options, study.static0, study.params
    started = time.perf_counter()
    captured: list = []
    env = keys = None
    if runner is not None and runner.static != static:
        raise ValueError("run_study: the runner was built for another config")
    if o.search_trials > 0:
        runner = runner or _runner_for(config)
        env, keys = _search_batch(runner, o.search_trials)
        plan, execute = search_planner("adam", params, static, o)
        t = time.perf_counter()
        state, decisions = run_search(env, keys, plan, execute, static, o.seed, captured)
        first = _search_row(
            f"{static.optimizer} (config)",
            state,
            env.batch.info,
            decisions,
            time.perf_counter() - t,
        )
    count = o.problems if captured else 0
    ps = capture_problem_set(captured, count, o.synthetic, static, o.seed)
    study.set_problems(ps)
    log(f"{len(captured)} decision problems captured, {len(ps.source)} in the study")

    _, _, n0 = study.home()
    horizons = sorted(set(o.horizons) | {n0})
    for n in horizons:
        study.run_lattice(n, timed=o.time_grid != "none" and n == n0)
        log(f"lattice N={n}")
    for opt in o.optimizers:
        for n in horizons if opt in o.horizon_optimizers else [n0]:
            if n in o.horizons or n == n0:
                study.run_grid(opt, n)
                log(f"{opt} grid N={n}")
    study.run_grid("adam", n0, fd_step=o.fd_rel_step)
    log("adam with finite differences")
    for b0 in o.anneal_from:
        study.run_anneal(b0)
        log(f"annealed from beta {b0:g}")
    study.run_reference_planners()
    study.run_scipy()
    log("greedy, seeds, scipy")

    if env is not None:
        for name in o.search_planners:
            plan, execute = search_planner(name, params, static, o)
            t = time.perf_counter()
            state, decisions = run_search(env, keys, plan, execute, static, o.seed)
            study.searches.append(
                _search_row(name, state, env.batch.info, decisions, time.perf_counter() - t)
            )
            log(f"searches with {name}")
        study.searches.insert(0, first)
    meta = {
        "device": device_description(),
        "config": {
            "family": config.scene.family,
            "camera": f"{config.camera.width}x{config.camera.height}",
            "K0": static.restarts,
            "M0": static.iterations,
            "N0": static.horizon,
            "E": static.execute,
            "seed_plans": static.seed_plans,
            "learning_rate": static.learning_rate,
            "beta": float(params.beta),
            "max_actions": static.max_actions,
        },
        "options": {
            k: list(v) if isinstance(v, tuple) else v for k, v in dataclasses.asdict(o).items()
        },
        "problems": {
            "search": ps.source.count("search"),
            "synthetic": ps.source.count("synthetic"),
        },
        "lattice": {str(n): f"{v['turns']}x{v['steps']}" for n, v in study.lattice.items()},
        "wall_s": time.perf_counter() - started,
    }
    return StudyResult(study.rows, study.searches, meta, study.details, ps)


# --- study output ----------------------------------------------------------------------------

ROW_COLUMNS = (
    "label",
    "method",
    "optimizer",
    "gradient",
    "beta",
    "K",
    "M",
    "N",
    "problems",
    "gap_median",
    "gap_p95",
    "gap_worst",
    "j_mean",
    "evals",
    "grads",
    "time_ms",
)
SEARCH_COLUMNS = (
    "planner",
    "trials",
    "mean_actions",
    "found",
    "mean_sim_time_s",
    "mean_path_m",
    "decisions",
    "wall_s",
)


def _fmt(v, digits: int = 4) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def study_markdown(result: StudyResult, command: str = "") -> str:
    """The study's tables as Markdown (decision rows, then whole searches)."""
    m = result.meta
    c = m["config"]
    lines = [
        f"# Planner study on {m['device']}",
        "",
        f"Command: `{command}`" if command else "",
        "",
        f"Config: family {c['family']}, camera {c['camera']}, K0 = {c['K0']}, M0 = {c['M0']},"
        f" N0 = {c['N0']}, E = {c['E']}, {c['seed_plans']} seed plans, lr {c['learning_rate']},"
        f" beta {c['beta']:g}. Problems: {m['problems']['search']} from searches,"
        f" {m['problems']['synthetic']} synthetic. Reference lattice (headings x lengths) per N:"
        f" {', '.join(f'N={n}: {v}' for n, v in m['lattice'].items())}.",
        "",
        "gap = (J_lattice - J) / |J_lattice| over the problems (negative: better than the"
        " lattice); evals: J evaluations per decision (an autodiff J+gradient counts one);"
        " grads: autodiff gradients among them; ms: median wall time of one decision"
        " (compiled first, blocked; blank: not timed).",
        "",
        "| planner | gradient | beta | K | M | N | gap median | gap p95 | gap worst | J mean"
        " | evals | grads | ms |",
        "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for r in result.rows:
        name = r["optimizer"] if r["method"] in ("optax", "optax+fd") else r["method"]
        if r["method"] == "optax+fd":
            name += " (fd)"
        if r["method"] in ("lattice", "greedy"):
            name = r["label"].rsplit(" N=", 1)[0]
        cells = [
            name,
            r["gradient"],
            r["beta"],
            _fmt(r["K"]),
            _fmt(r["M"]),
            _fmt(r["N"]),
            _fmt(r.get("gap_median"), 3),
            _fmt(r.get("gap_p95"), 3),
            _fmt(r.get("gap_worst"), 3),
            _fmt(r["j_mean"], 4),
            _fmt(r["evals"], 6),
            _fmt(r["grads"], 6),
            _fmt(r["time_ms"], 3),
        ]
        lines.append("| " + " | ".join(cells) + " |")
    if result.searches:
        lines += [
            "",
            "Whole searches (same worlds and keys for every planner; greedy executes 1 action"
            " per decision, the others E):",
            "",
            "| planner | trials | mean actions | found | mean sim time s | mean path m"
            " | decisions | wall s |",
            "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
        ]
        for s in result.searches:
            lines.append("| " + " | ".join(_fmt(s[k], 4) for k in SEARCH_COLUMNS) + " |")
    return "\n".join(lines) + "\n"


def pareto_front(points: list[tuple[float, float]]) -> list[int]:
    """Indices of the (time, gap) points no other point beats in both (lower is better)."""
    front = []
    for i, (t, g) in enumerate(points):
        if not any((t2 <= t and g2 <= g) and (t2 < t or g2 < g) for t2, g2 in points):
            front.append(i)
    return front


def write_study(result: StudyResult, out: str | Path, command: str = "") -> list[Path]:
    """Write study.md, study.csv (decision rows), study_searches.csv, study.json and, with
    matplotlib installed, pareto.png (median gap vs time per decision); returns the paths."""
    import csv
    import json

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = [out / "study.md", out / "study.csv", out / "study_searches.csv", out / "study.json"]
    paths[0].write_text(study_markdown(result, command))
    for path, columns, rows in (
        (paths[1], ROW_COLUMNS, result.rows),
        (paths[2], SEARCH_COLUMNS, result.searches),
    ):
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
            w.writeheader()
            w.writerows(rows)
    doc = {"command": command, "meta": result.meta, "rows": result.rows}
    doc["searches"] = result.searches
    paths[3].write_text(json.dumps(doc, indent=1))
    png = pareto_plot(result, out / "pareto.png")
    return paths + ([png] if png else [])


def pareto_plot(result: StudyResult, path: Path) -> Path | None:
    """Median gap vs time per decision of the timed rows, Pareto front joined; None when
    matplotlib is not installed."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    rows = [r for r in result.rows if r["time_ms"] and r.get("gap_median") is not None]
    if not rows:
        return None
    fig, ax = plt.subplots(figsize=(8, 5.5))
    families = sorted({(r["method"], r["optimizer"]) for r in rows})
    for method, opt in families:
        sel = [r for r in rows if (r["method"], r["optimizer"]) == (method, opt)]
        name = opt if method == "optax" else f"{method} {opt}".replace(" -", "")
        ax.scatter([r["time_ms"] for r in sel], [r["gap_median"] for r in sel], label=name, s=18)
    points = [(r["time_ms"], r["gap_median"]) for r in rows]
    front = sorted(pareto_front(points), key=lambda i: points[i][0])
    ax.plot([points[i][0] for i in front], [points[i][1] for i in front], "k--", lw=0.8)
    for i in front:
        ax.annotate(
            rows[i]["label"], points[i], fontsize=6, xytext=(3, 3), textcoords="offset points"
        )
    ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.set_xlabel("time per decision (ms)")
    ax.set_ylabel("median gap to the lattice optimum")
    ax.set_title(f"planner study on {result.meta['device']}")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path


def study_parser() -> argparse.ArgumentParser:
    d = StudyOptions()
    p = argparse.ArgumentParser(
        prog="avs-jax bench planner-study",
        description="The planner study: optax (Adam, SGD, L-BFGS) over K x M x N, finite"
        " differences, scipy trust-constr, greedy and the exhaustive lattice on one problem"
        " set, and whole searches with each planner (see avs_jax.profiling).",
    )
    p.add_argument("--config", default="smoke.toml", help="config (default smoke.toml)")
    p.add_argument("--set", dest="overrides", action="append", default=[], metavar="S.K=V")
    p.add_argument("--quick", action="store_true", help="a small subset (options given win)")
    p.add_argument("--out", default=None, metavar="DIR", help="write study.md/csv/json/png")
    lists = {
        "optimizers": str,
        "horizon_optimizers": str,
        "restarts": int,
        "iterations": int,
        "horizons": int,
        "anneal_from": float,
        "scipy_restarts": int,
        "search_planners": str,
    }
    for f in dataclasses.fields(StudyOptions):
        flag = "--" + f.name.replace("_", "-")
        default = getattr(d, f.name)
        if f.name in ("greedy_turns", "greedy_steps"):
            continue
        if f.name in lists:
            p.add_argument(
                flag,
                nargs="+",
                type=lists[f.name],
                default=None,
                help=f"default {' '.join(map(str, default))}",
            )
        else:
            p.add_argument(flag, type=type(default), default=None, help=f"default {default}")
    p.add_argument(
        "--greedy-lattice",
        nargs=2,
        type=int,
        default=None,
        metavar=("TURNS", "STEPS"),
        help=f"default {d.greedy_turns} {d.greedy_steps}",
    )
    return p


def options_from_args(args: argparse.Namespace) -> StudyOptions:
    """StudyOptions from parsed arguments: explicit values, else --quick's, else defaults."""
    values = {}
    for f in dataclasses.fields(StudyOptions):
        given = getattr(args, f.name, None)
        if f.name in ("greedy_turns", "greedy_steps") and args.greedy_lattice is not None:
            given = args.greedy_lattice[0 if f.name == "greedy_turns" else 1]
        if given is not None:
            values[f.name] = tuple(given) if isinstance(given, list) else given
        elif args.quick and f.name in QUICK:
            values[f.name] = QUICK[f.name]
    return StudyOptions(**values)


def study_main(argv: list[str]) -> int:
    """``avs-jax bench planner-study``; returns the exit status."""
    args = study_parser().parse_args(argv)
    try:
        options = options_from_args(args)
        check_study_options(options)
        config = load_config(args.config, args.overrides)
    except (UsageError, ConfigError, TypeError) as e:
        print(f"avs-jax bench planner-study: error: {e}", file=sys.stderr)
        return 2
    result = run_study(config, options, progress=True)
    command = "avs-jax bench planner-study " + " ".join(argv)
    print(study_markdown(result, command))
    if args.out:
        for path in write_study(result, args.out, command):
            print(f"wrote {path}")
    return 0


# --- the command -----------------------------------------------------------------------------

COMMANDS = ("step", "planner-study")


def main(argv: list[str]) -> int:
    """``avs-jax bench step ...`` or ``avs-jax bench planner-study ...``; the exit status."""
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: avs-jax bench {step,planner-study} ... (-h after either for its options)")
        return 0 if argv else 2
    if argv[0] == "step":
        return step_main(argv[1:])
    if argv[0] == "planner-study":
        return study_main(argv[1:])
    print(
        f"avs-jax bench: error: subcommand {argv[0]!r} is unknown; allowed: {', '.join(COMMANDS)}",
        file=sys.stderr,
    )
    return 2
