"""The search, built of stages: the stage functions and their composition (the state they
change is in :mod:`avs_jax.search_state`).

Every stage is a public function of one world over its own small state: :meth:`Search.render`
(camera → :class:`Observation`), :meth:`Search.detect`, :meth:`Search.attend` (saliency f),
:meth:`Search.update_belief`, :meth:`Search.scan` and :meth:`Search.update_map` (laser scan
→ navigation map), :meth:`Search.plan` and :meth:`Search.act` (navigate to a goal pose in
physics). :meth:`Search.observe`, :meth:`Search.step` and :meth:`Search.cycle` only compose
them; :meth:`Search.batched` wraps any of them (vmap over worlds, jit, and the device mesh
when the batch is sharded), and the profiler times the very same functions.

A step executes one action (navigate to its goal, or with ``nav.enabled = false`` turn and
drive straight), then observes: render, detect, and if the trial goes on, attend and update
the belief; scan and update the map. A cycle plans N actions and executes the first E.
Methods without bottom-up attention run entirely on device.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable
from dataclasses import dataclass

import jax
import jax.numpy as jnp
import numpy as np
from mujoco import mjx

from avs_jax import belief as bel
from avs_jax.attention.saliency import saliency_map
from avs_jax.config import Params, Static
from avs_jax.methods import Method, method_named
from avs_jax.navigation.controller import TRAIL_POINTS, navigate
from avs_jax.navigation.costmap import Costmap, empty_map, inflate, update_map
from avs_jax.navigation.field import belief_cell_geodesic, reachable_goal_cost
from avs_jax.navigation.scan import Scan, collision_geoms, laser_scan
from avs_jax.navigation.visibility import view_table
from avs_jax.planner import Plan, PlanProblem, plan_optax, rollout
from avs_jax.search_state import (
    ERROR_BELIEF,
    ERROR_NONE,
    BeliefState,
    Motion,
    NavState,
    Progress,
    SearchState,
    sighting,
)
from avs_jax.sensing.camera import Observation
from avs_jax.sensing.culling import renderer
from avs_jax.sensing.detection import detect
from avs_jax.sharding import mesh_of, per_device
from avs_jax.world.batch import WorldBatch, WorldInfo
from avs_jax.world.physics import execute_action, place_robot, pose_of
from avs_jax.world.scene import SceneTemplate

OCCUPANCY_MAX_HEIGHT_M = 1.2
OCCUPANCY_MIN_HEIGHT_M = 0.05


def in_rooms(points: jax.Array, rooms: jax.Array) -> jax.Array:
    """(R,) bool: which of the (R, 4) rectangles (x0, y0, x1, y1) hold any of (P, 2) points."""
    x, y = points[:, 0, None], points[:, 1, None]
    inside = (x >= rooms[:, 0]) & (x < rooms[:, 2]) & (y >= rooms[:, 1]) & (y < rooms[:, 3])
    return jnp.any(inside, axis=0)


def _where(cond: jax.Array, new, old):
    return jax.tree.map(lambda a, b: jnp.where(cond, a, b), new, old)


def occupancy_update(
    occupancy: jax.Array, obs: Observation, floor_id: int, static: Static
) -> jax.Array:
    """Mark (n, n) cells where the image hit a non-floor surface below robot height."""
    pts = obs.points.reshape(-1, 3)
    g = obs.geom.reshape(-1)
    solid = (g >= 0) & (g != floor_id)
    solid &= (pts[:, 2] > OCCUPANCY_MIN_HEIGHT_M) & (pts[:, 2] < OCCUPANCY_MAX_HEIGHT_M)
    idx, inside = bel.cell_index(pts[:, :2], static.grid_side, static.cell_m)
    hits = jnp.zeros(static.n_cells, jnp.float32).at[idx].max((solid & inside).astype(jnp.float32))
    return jnp.maximum(occupancy, hits.reshape(static.grid_side, static.grid_side))


@dataclass(frozen=True, eq=False)
class Search:
    """The stages of one search for one template, static config and attention.

    Stage and composition methods are written for one world; :meth:`batched` turns any of
    them into a jitted function over a :class:`WorldBatch` (``reset``, ``step`` and
    ``cycle`` are ready-made). ``method``: whose attention flags the search uses (its prior
    is the initial belief given to ``reset``, so NOSAL and PRIOR share one search);
    ``aim``: the host AIM callback (bottom-up methods); ``hist``:
    (K, bins, bins, bins) float32 top-down templates, one per
    :attr:`WorldInfo.template_index` (top-down methods).
    """

    template: SceneTemplate
    static: Static
    method: Method = method_named("NOSAL")
    aim: Callable | None = None
    hist: jax.Array | None = None

    def __post_init__(self):
        method = method_named(self.method)
        object.__setattr__(self, "method", method)
        if method.bottom_up and self.aim is None:
            raise ValueError(f"method {method.name!r} needs a host AIM function")
        if method.top_down and self.hist is None:
            raise ValueError(f"method {method.name!r} needs a template histogram")

        # constants of the template, numpy so that no trace can capture them
        centres = np.asarray(bel.cell_centres(self.static.grid_side, self.static.cell_m))
        object.__setattr__(self, "cell_centres", centres)
        geoms = collision_geoms(self.template.model, self.template.robot_body)
        object.__setattr__(self, "laser_geoms", geoms)

    cell_centres: np.ndarray = dataclasses.field(init=False, repr=False)
    """(G, 2) float32 belief cell centres (numpy)."""
    laser_geoms: tuple = dataclasses.field(init=False, repr=False)
    """The geoms the laser sees (:func:`avs_jax.navigation.scan.collision_geoms`)."""

    @property
    def centres(self) -> jax.Array:
        """(G, 2) float32 belief cell centres."""
        return jnp.asarray(self.cell_centres)

    @property
    def geom_target(self) -> jax.Array:
        """(ngeom,) int32 the target each geom belongs to, or -1."""
        return jnp.asarray(self.template.geom_target)

    # --- stages (one world) ----------------------------------------------------------------

    def render(self, model: mjx.Model, data: mjx.Data) -> Observation:
        """The robot camera's :class:`Observation` at the pose in ``data``."""
        t = self.template
        return renderer(self.static)(
            model, data, pose_of(data), self.static, t.floor_id, t.robot_body
        )

    def detect(
        self, key: jax.Array, obs: Observation, pose: jax.Array, info: WorldInfo, params: Params
    ) -> tuple[jax.Array, jax.Array]:
        """((T,) bool detected now, (T,) int32 visible target pixels)."""
        return detect(
            key,
            pose,
            obs.geom,
            self.geom_target,
            info.target_xyz,
            info.target_active,
            params,
            self.static,
        )

    def attend(
        self, obs: Observation, active: jax.Array, params: Params, template: jax.Array
    ) -> jax.Array:
        """(H, W) float32 saliency f of the method; AIM (bottom-up) crosses to the host once
        per batch. ``template`` () int32 picks the world's row of ``hist``."""
        s = self.static
        if not self.method.attends:
            return jnp.zeros((s.image_height, s.image_width), jnp.float32)
        info = None
        if self.method.bottom_up:
            shape = jax.ShapeDtypeStruct((s.image_height, s.image_width), jnp.float32)
            info = jax.pure_callback(self.aim, shape, obs.rgb, active, vmap_method="expand_dims")
        return saliency_map(
            self.method,
            obs.rgb,
            info,
            None if self.hist is None else self.hist[template],
            params.omega_a,
            params.omega_b,
            s.bp_binarize,
            s.bp_chromaticity,
        )

    def update_belief(
        self,
        state: BeliefState,
        obs: Observation,
        saliency: jax.Array,
        pose: jax.Array,
        new: jax.Array,
        all_found: jax.Array,
        info: WorldInfo,
        params: Params,
    ) -> tuple[BeliefState, jax.Array]:
        """Clear around newly found targets, fuse the stimuli (attending methods), apply the
        negative observation. ``new``: (T,) bool found at this observation. Returns the new
        state (unchanged but for the clearing once all are found) and () bool ok."""
        s = self.static
        b, ok_clear = state.belief, jnp.asarray(True)
        for t in range(info.target_xyz.shape[0]):
            cleared, ok = bel.clear_around(
                b, self.centres, info.target_xyz[t, :2], params.found_clear_radius
            )
            b = jnp.where(new[t], cleared, b)
            ok_clear &= ~new[t] | ok | all_found
        inhibition, f, ok_stim = state.inhibition, state.saliency, jnp.asarray(True)
        if self.method.attends:
            f = saliency
            stimulus = bel.project_saliency(
                f,
                obs.points,
                obs.geom,
                self.template.floor_id,
                s.grid_side,
                s.cell_m,
                s.saliency_sum,
            )
            inhibited = bel.inhibit(
                inhibition, stimulus, pose, self.centres, params.d_max, params.d_min
            )
            fused, ok_stim = bel.fuse_stimulus(
                b, stimulus, inhibited, params.epsilon, s.stimulus_norm
            )
            b = jnp.where(all_found, b, fused)
            inhibition = jnp.where(all_found, inhibition, inhibited)
        hidden = None
        if s.occlusion_aware:
            middle = obs.range_m[s.image_height // 2]
            hidden = bel.hidden_cells(middle, pose, self.centres, s.fov_rad, s.cell_m)
        updated, ok_neg = bel.negative_update(
            b, pose, self.centres, params, s.angle_peak_one, hidden, s.range_cutoff
        )
        ok = ok_clear & ((ok_neg & ok_stim) | all_found)
        b = jnp.where(all_found, b, updated)
        return BeliefState(b, inhibition, f), ok

    def scan(self, model: mjx.Model, data: mjx.Data) -> Scan:
        """The laser :class:`Scan` at the pose in ``data``."""
        return laser_scan(model, data, pose_of(data), self.laser_geoms, self.static)

    def update_map(
        self, nav: NavState, scan: Scan | None, obs: Observation, pose: jax.Array
    ) -> NavState:
        """Fold the scan into the navigation map (or, with navigation off, the image into the
        camera occupancy)."""
        if self.static.nav_enabled:
            return nav.replace(log_odds=update_map(nav.log_odds, scan, pose, self.static))
        occupancy = occupancy_update(nav.occupancy, obs, self.template.floor_id, self.static)
        return nav.replace(occupancy=occupancy)

    def costmap(self, nav: NavState, params: Params) -> Costmap:
        """The inflated navigation map (navigation on)."""
        return inflate(nav.log_odds, params, self.static)

    def plan_problem(self, state: SearchState, params: Params) -> PlanProblem:
        """The planner's inputs at the current state."""
        s = self.static
        pose = pose_of(state.data)
        geodesic = jnp.zeros((0, 0), jnp.float32)
        if s.nav_enabled:
            costmap = self.costmap(state.nav, params)
            obstacles = costmap.goal_cost
            if s.planner_reachability:
                obstacles = reachable_goal_cost(costmap, pose[:2], params, s)
            if s.heuristic_distance == "geodesic":
                geodesic = belief_cell_geodesic(costmap, s)
        else:
            obstacles = state.nav.occupancy
        view = None
        if s.planner_occlusion:
            view = view_table(state.nav.log_odds, pose[:2], self.centres, s)
        return PlanProblem(pose, state.belief.belief, self.centres, obstacles, geodesic, view)

    def plan(self, key: jax.Array, state: SearchState, params: Params) -> Plan:
        """N actions (:class:`Plan`) from the current belief and map."""
        problem = self.plan_problem(state, params)
        return plan_optax(key, problem, state.warm_start, params, self.static)

    def act(
        self,
        model: mjx.Model,
        data: mjx.Data,
        nav: NavState,
        action: jax.Array,
        goal: jax.Array,
        active: jax.Array,
        params: Params,
    ) -> tuple[mjx.Data, NavState, Motion]:
        """Execute one action in physics: navigate to the (3,) ``goal`` pose, or with
        navigation off turn and drive the (2,) ``action`` (Δφ, ℓ) straight."""
        s = self.static
        if s.nav_enabled:
            data, log_odds, m = navigate(
                model, data, nav.log_odds, goal, active, self.laser_geoms, params, s
            )
            motion = Motion(m.elapsed_s, m.path_m, m.stalled, m.unreachable, m.trail)
            return data, nav.replace(log_odds=log_odds), motion
        start = data.qpos[:2]
        data, m = execute_action(model, data, action, active, params, s)
        fraction = jnp.linspace(0.0, 1.0, TRAIL_POINTS)[:, None]
        trail = start + fraction * (data.qpos[:2] - start)
        return data, nav, Motion(m.elapsed_s, m.path_m, m.stalled, jnp.asarray(False), trail)

    # --- compositions (one world) ----------------------------------------------------------

    def observe(
        self, model: mjx.Model, info: WorldInfo, state: SearchState, params: Params
    ) -> SearchState:
        """Render, detect, attend, update the belief; scan and update the map."""
        key, k_detect = jax.random.split(state.key)
        pose = pose_of(state.data)
        obs = self.render(model, state.data)
        detected, pixels = self.detect(k_detect, obs, pose, info, params)
        p = state.progress
        seen = sighting(p, detected, info.target_active)
        f = self.attend(obs, ~p.done & ~seen.all_found, params, info.template_index)
        belief, ok = self.update_belief(
            state.belief, obs, f, pose, seen.new, seen.all_found, info, params
        )
        scan = self.scan(model, state.data) if self.static.nav_enabled else None
        nav = self.update_map(state.nav, scan, obs, pose)
        progress = p.replace(
            found=seen.found,
            found_at=seen.found_at,
            done=p.done | seen.all_found | ~ok,
            error=jnp.where(ok, p.error, ERROR_BELIEF),
        )
        return state.replace(
            belief=belief, nav=nav, progress=progress, key=key, obs=obs, pixels=pixels
        )

    def reset(
        self, model: mjx.Model, info: WorldInfo, key: jax.Array, params: Params, prior: jax.Array
    ) -> SearchState:
        """Place the robot at the start, take the first observation; ``prior`` (G,) belief."""
        s = self.static
        data = place_robot(model, mjx.make_data(model), info.start)
        n_targets = info.target_xyz.shape[0]
        h, w = s.image_height, s.image_width
        blank = Observation(
            rgb=jnp.zeros((h, w, 3), jnp.uint8),
            range_m=jnp.zeros((h, w), jnp.float32),
            geom=jnp.full((h, w), -1, jnp.int32),
            points=jnp.zeros((h, w, 3), jnp.float32),
        )
        side = (s.grid_side,) * 2
        nav = NavState(
            log_odds=empty_map(s) if s.nav_enabled else jnp.zeros((0, 0), jnp.float32),
            occupancy=jnp.zeros((0, 0) if s.nav_enabled else side, jnp.float32),
        )
        zero_f, zero_i = jnp.float32(0), jnp.int32(0)
        progress = Progress(
            found=jnp.zeros(n_targets, bool),
            found_at=jnp.full(n_targets, -1, jnp.int32),
            done=jnp.asarray(False),
            truncated=jnp.asarray(False),
            error=jnp.int32(ERROR_NONE),
            actions=zero_i,
            sim_time_s=zero_f,
            path_length_m=zero_f,
            planned_path_m=zero_f,
            stalls=zero_i,
            unreachable=zero_i,
            rooms_entered=in_rooms(info.start[None, :2], info.rooms),
        )
        state = SearchState(
            data=data,
            belief=BeliefState(
                prior, jnp.ones(s.n_cells, jnp.float32), jnp.zeros((h, w), jnp.float32)
            ),
            nav=nav,
            progress=progress,
            warm_start=jnp.zeros((s.horizon, 2), jnp.float32),
            obs=blank,
            pixels=jnp.zeros(n_targets, jnp.int32),
            trail=jnp.broadcast_to(info.start[:2], (s.execute, TRAIL_POINTS, 2)),
            key=key,
        )
        return self.observe(model, info, state, params)

    def step_to(
        self,
        model: mjx.Model,
        info: WorldInfo,
        state: SearchState,
        params: Params,
        action: jax.Array,
        goal: jax.Array,
    ) -> SearchState:
        """Execute one action ((2,) ``action``, (3,) ``goal`` pose) and observe; a finished
        world is left unchanged."""
        active = ~state.progress.done
        data, nav, motion = self.act(model, state.data, state.nav, action, goal, active, params)
        p = state.progress
        trail = jnp.concatenate([state.trail[1:], motion.trail[None]])
        moved = state.replace(
            data=data,
            nav=nav,
            trail=trail,
            progress=p.replace(
                actions=p.actions + 1,
                sim_time_s=p.sim_time_s + motion.elapsed_s,
                path_length_m=p.path_length_m + motion.path_m,
                planned_path_m=p.planned_path_m + action[1],
                stalls=p.stalls + motion.stalled.astype(jnp.int32),
                unreachable=p.unreachable + motion.unreachable.astype(jnp.int32),
                rooms_entered=p.rooms_entered | in_rooms(motion.trail, info.rooms),
            ),
        )
        observed = self.observe(model, info, moved, params)
        q = observed.progress
        out_of_actions = (q.actions >= self.static.max_actions) & ~q.done
        observed = observed.replace(
            progress=q.replace(done=q.done | out_of_actions, truncated=q.truncated | out_of_actions)
        )
        return _where(active, observed, state)

    def step(
        self,
        model: mjx.Model,
        info: WorldInfo,
        state: SearchState,
        params: Params,
        action: jax.Array,
    ) -> SearchState:
        """Execute one (2,) action (Δφ, ℓ) from the current pose and observe."""
        goal = rollout(pose_of(state.data), action[None])[0]
        return self.step_to(model, info, state, params, action, goal)

    def cycle(
        self, model: mjx.Model, info: WorldInfo, state: SearchState, params: Params
    ) -> SearchState:
        """Plan N actions from the current belief, execute the first E (observing after each);
        their goals are the planned poses."""
        s = self.static
        key, k_plan = jax.random.split(state.key)
        state = state.replace(key=key)
        plan = self.plan(k_plan, state, params)
        goals = rollout(pose_of(state.data), plan.actions)

        def body(st, x):
            action, goal = x
            return self.step_to(model, info, st, params, action, goal), None

        executed = (plan.actions[: s.execute], goals[: s.execute])
        state = jax.lax.scan(body, state, executed)[0]
        tail = jnp.concatenate([plan.actions[s.execute :], jnp.zeros((s.execute, 2), jnp.float32)])[
            : s.horizon
        ]
        return state.replace(warm_start=tail)

    # --- batching --------------------------------------------------------------------------

    def batched(
        self, fn: Callable, worlds_args: int = 1, with_info: bool = False, with_model: bool = True
    ) -> Callable:
        """``fn([model,] *args)`` of one world -> a jitted ``call(batch, *args)`` over a batch.

        The first ``worlds_args`` of ``args`` carry the world axis and the next one (if any)
        is shared (the :class:`Params`); all further arguments carry the world axis again.
        With ``with_info`` the batch's :class:`WorldInfo` is passed as the first of ``args``
        (and counts among ``worlds_args``); with ``with_model`` (default) the batch's model
        comes first. On a sharded batch each device runs the same vmapped function on its
        own worlds.
        """
        return _Batched(fn, worlds_args, with_info, with_model)

    @functools.cached_property
    def reset_batch(self) -> Callable:
        """``(batch, keys (B,), params, priors (B, G)) -> SearchState``."""
        return self.batched(self.reset, worlds_args=2, with_info=True)

    @functools.cached_property
    def step_batch(self) -> Callable:
        """``(batch, state, params, actions (B, 2)) -> SearchState``."""
        return self.batched(self.step, worlds_args=2, with_info=True)

    @functools.cached_property
    def cycle_batch(self) -> Callable:
        """``(batch, state, params) -> SearchState``."""
        return self.batched(self.cycle, worlds_args=2, with_info=True)


class _Batched:
    """A one-world function vmapped over a :class:`WorldBatch`, jitted once per shape (and
    once per device mesh for sharded batches)."""

    def __init__(self, fn: Callable, worlds_args: int, with_info: bool, with_model: bool):
        self.fn, self.worlds_args = fn, worlds_args
        self.with_info, self.with_model = with_info, with_model
        self.__name__ = getattr(fn, "__name__", "batched")
        self.compiled: dict = {}

    def split_args(self, count: int) -> tuple[bool, ...]:
        """Which of ``count`` arguments carry the world axis."""
        k = self.worlds_args
        return tuple(i != k for i in range(count))

    def jitted(self, batch: WorldBatch, count: int, mesh=None) -> Callable:
        """The jitted function for this batch's vmap axes, argument count and mesh."""
        leaves, tree = jax.tree.flatten(batch.in_axes, is_leaf=lambda x: x is None)
        key = (tree, tuple(leaves), count, mesh)
        if key not in self.compiled:
            split = self.split_args(count)
            axes = tuple(0 if s else None for s in split)
            if self.with_model:
                run = jax.vmap(self.fn, in_axes=(batch.in_axes, *axes))
            else:
                run = jax.vmap(lambda _, *a: self.fn(*a), in_axes=(None, *axes))
            if mesh is not None:
                run = per_device(run, mesh, batch.in_axes, split)
            self.compiled[key] = jax.jit(run)
        return self.compiled[key]

    def __call__(self, batch: WorldBatch, *args):
        if self.with_info:
            args = (batch.info, *args)
        mesh = mesh_of(batch.info.start)
        if mesh is not None:
            split = self.split_args(len(args))
            args = tuple(
                jax.device_put(a, batch.info.start.sharding) if s else a
                for s, a in zip(split, args)
            )
        return self.jitted(batch, len(args), mesh)(batch.model, *args)


def max_cycles(static: Static) -> int:
    """Cycles needed to reach ``max_actions``."""
    return math.ceil(static.max_actions / static.execute)


@functools.partial(jax.jit, static_argnums=(0, 2))
def prior_beliefs(method: Method, info: WorldInfo, static: Static, params: Params) -> jax.Array:
    """(B, G) float32 initial beliefs: uniform, or for a method with the prior flag a Gaussian
    (σ = prior_sigma) on the true target positions (a mixture over the active targets)."""
    centres = bel.cell_centres(static.grid_side, static.cell_m)
    batch = info.start.shape[0]
    if not method.prior:
        return jnp.broadcast_to(bel.uniform_prior(static.grid_side), (batch, static.n_cells))

    def one(target_xyz, active):
        mix = jax.vmap(lambda m: bel.gaussian_prior(centres, m, params.prior_sigma))(
            target_xyz[:, :2]
        )
        w = active.astype(jnp.float32)
        return jnp.sum(w[:, None] * mix, axis=0) / jnp.sum(w)

    return jax.vmap(one)(info.target_xyz, info.target_active)


def run_batch(
    search: Search,
    batch: WorldBatch,
    keys: jax.Array,
    params: Params,
    method: Method | str = "NOSAL",
    on_cycle: Callable[[int, int], None] | None = None,
    on_state: Callable[[int, SearchState], None] | None = None,
    resume_from: Callable[[SearchState], tuple[int, SearchState] | None] | None = None,
) -> SearchState:
    """Run B searches of one method to the end (all found, error, or max actions).

    Args:
      keys: (B,) PRNG keys, one per trial.
      method: the method (its prior; the search's attention must be the method's).
      on_cycle: optional progress callback (cycle, worlds still searching).
      on_state: optional callback (cycle, batched state) with the state after the first
        observation (cycle 0) and after each decision cycle (see :mod:`avs_jax.trace`).
      resume_from: optional; called with the state after the first observation, it returns
        (cycles done, the state after them) to go on from, or None to start there
        (see :mod:`avs_jax.checkpoint`). ``on_state`` is not called for the restored cycle.
    """
    state = SearchEnv(search, batch, params, method).reset(keys)
    first = 0
    restored = resume_from(state) if resume_from is not None else None
    if restored is not None:
        first, state = restored
    elif on_state is not None:
        on_state(0, state)
    for c in range(first, max_cycles(search.static)):
        remaining = int(np.sum(~np.asarray(state.done)))
        if on_cycle is not None:
            on_cycle(c, remaining)
        if remaining == 0:
            break
        state = search.cycle_batch(batch, state, params)
        if on_state is not None:
            on_state(c + 1, state)
    return state


class SearchEnv:
    """An environment view of a batch for users who bring their own planner.

    ``reset(keys)`` takes the first observation; ``step(state, actions)`` executes one
    (B, 2) action per world (Δφ, ℓ) and observes. The state's ``obs`` holds the last images,
    ``terminated`` and ``progress.truncated`` say which worlds have ended; ended worlds
    ignore actions.
    """

    def __init__(
        self, search: Search, batch: WorldBatch, params: Params, method: Method | str = "NOSAL"
    ):
        self.search, self.batch, self.params = search, batch, params
        self.method = method_named(method)
        if self.method.attention != search.method.attention:
            raise ValueError(
                f"method {self.method.name!r} does not attend like the search's "
                f"{search.method.name!r}"
            )

    def reset(self, keys: jax.Array) -> SearchState:
        """(B,) keys -> the batched state after the first observation."""
        s = self.search
        prior = prior_beliefs(self.method, self.batch.info, s.static, self.params)
        return s.reset_batch(self.batch, keys, self.params, prior)

    def step(self, state: SearchState, actions: jax.Array) -> SearchState:
        """Execute (B, 2) float32 actions and observe."""
        actions = jnp.asarray(actions, jnp.float32)
        return self.search.step_batch(self.batch, state, self.params, actions)
