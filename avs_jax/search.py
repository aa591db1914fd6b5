"""The search: state, one observation, one action, one plan-and-act cycle, the batched loop.

All functions here are written for one world and vmapped over the world axis by
:class:`Search`. A step of the search is: execute an action in physics, observe (render,
detect), and, if the trial goes on, update the belief; a cycle plans N actions and executes
the first E of them. NOSAL and PRIOR run entirely on device.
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
from avs_jax.attention.saliency import needs_aim, saliency_map
from avs_jax.config import Params, Static
from avs_jax.planner import PlanProblem, plan_optax
from avs_jax.sensing.camera import Observation
from avs_jax.sensing.culling import renderer
from avs_jax.sensing.detection import detect
from avs_jax.sharding import per_device, worlds_mesh
from avs_jax.world.batch import BATCHED_FIELDS, WorldBatch, WorldInfo
from avs_jax.world.physics import execute_action, place_robot, pose_of
from avs_jax.world.scene import SceneTemplate

ERROR_NONE = 0
ERROR_BELIEF = 1
"""Error codes in :attr:`SearchState.error`: the belief summed to 0 or was not finite."""

OCCUPANCY_MAX_HEIGHT_M = 1.2
OCCUPANCY_MIN_HEIGHT_M = 0.05


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class SearchState:
    """Everything that changes during one world's search (leading world axis when batched).

    data: mjx.Data of the world; belief: (G,) float32; occupancy: (n, n) float32 in [0, 1]
    (cells seen occupied below robot height); warm_start: (N, 2) float32 next plan's warm
    start; found: (T,) bool; found_at: (T,) int32 actions taken when found (-1: not yet);
    done, truncated: () bool; error: () int32 (ERROR_*); actions: () int32 executed actions;
    sim_time_s, path_length_m: () float32; stalls: () int32 actions ended by contact;
    key: PRNG key; obs: the last :class:`Observation`; pixels: (T,) int32 last visible
    target pixels; inhibition: (G,) float32 inhibition map I (starts at 1); saliency: (H, W)
    float32 the last saliency map f (zeros without attention).
    """

    data: mjx.Data
    belief: jax.Array
    occupancy: jax.Array
    warm_start: jax.Array
    found: jax.Array
    found_at: jax.Array
    done: jax.Array
    truncated: jax.Array
    error: jax.Array
    actions: jax.Array
    sim_time_s: jax.Array
    path_length_m: jax.Array
    stalls: jax.Array
    key: jax.Array
    obs: Observation
    pixels: jax.Array
    inhibition: jax.Array
    saliency: jax.Array

    @property
    def terminated(self) -> jax.Array:
        """() bool: all targets found, or the trial ended in error."""
        return self.done & ~self.truncated

    @property
    def pose(self) -> jax.Array:
        """(..., 3) float32 robot pose (x, y, φ), per world when batched."""
        return self.data.qpos[..., :3]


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


@dataclass(frozen=True)
class Search:
    """The jitted, vmapped search functions for one template and one static config.

    Methods take the batched model and world info of a :class:`WorldBatch`, a
    :class:`SearchState` (or PRNG keys), and :class:`Params`; compiled once per shape. When the
    batch's worlds are split over a device mesh (:func:`avs_jax.sharding.shard_batch`), the
    state and further arguments are split likewise and each device runs the same vmapped
    function on its own worlds (:func:`avs_jax.sharding.per_device`), compiled once per shape
    and mesh. ``hist``: (K, bins, bins, bins) float32 top-down templates, one per
    :attr:`WorldInfo.template_index` (TD modes).
    """

    template: SceneTemplate
    static: Static
    mode: str = "none"
    aim: Callable | None = None
    hist: jax.Array | None = None

    def __post_init__(self):
        if needs_aim(self.mode) and self.aim is None:
            raise ValueError(f"attention mode {self.mode!r} needs a host AIM function")
        if self.mode in ("TD", "BU+TD", "BU+BU*TD") and self.hist is None:
            raise ValueError(f"attention mode {self.mode!r} needs a template histogram")
        centres = bel.cell_centres(self.static.grid_side, self.static.cell_m)
        object.__setattr__(self, "_centres", centres)
        object.__setattr__(self, "_geom_target", jnp.asarray(self.template.geom_target))
        base = mjx.put_model(self.template.model, impl="jax")
        in_axes = jax.tree.map(lambda _: None, base).tree_replace({k: 0 for k in BATCHED_FIELDS})
        object.__setattr__(self, "_in_axes", in_axes)
        for name in ("reset", "step", "cycle"):
            fn = getattr(self, f"_{name}_one")
            object.__setattr__(self, name, self._batched(fn, name))

    def _batched(self, fn: Callable, name: str) -> Callable:
        def run(batch_model, info, x, params, *rest):
            axes = (self._in_axes, 0, 0, None) + (0,) * len(rest)
            return jax.vmap(fn, in_axes=axes)(batch_model, info, x, params, *rest)

        jitted = jax.jit(run)
        split: dict = {}

        def call(batch: WorldBatch, x, params: Params, *rest):
            fn, mesh = jitted, worlds_mesh(batch.info.start)
            if mesh is not None:
                if mesh not in split:
                    split[mesh] = jax.jit(per_device(run, mesh, self._in_axes, len(rest)))
                fn = split[mesh]
                x, rest = jax.device_put((x, rest), batch.info.start.sharding)
            return fn(batch.model, batch.info, x, params, *rest)

        call.jitted = jitted
        call.split = split
        call.__name__ = name
        return call

    # --- one world -------------------------------------------------------------------------

    def _observe(self, model, info: WorldInfo, state: SearchState, params: Params) -> SearchState:
        """Render, detect, and update found flags, belief and occupancy."""
        s = self.static
        key, k_detect = jax.random.split(state.key)
        pose = pose_of(state.data)
        obs = renderer(s)(
            model, state.data, pose, s, self.template.floor_id, self.template.robot_body
        )
        detected, pixels = detect(
            k_detect,
            pose,
            obs.geom,
            self._geom_target,
            info.target_xyz,
            info.target_active,
            params,
            s,
        )
        new = detected & ~state.found
        found = state.found | detected
        found_at = jnp.where(new, state.actions, state.found_at)
        all_found = jnp.all(found | ~info.target_active)

        b, ok_clear = state.belief, jnp.asarray(True)
        for t in range(info.target_xyz.shape[0]):
            cleared, ok = bel.clear_around(
                b, self._centres, info.target_xyz[t, :2], params.found_clear_radius
            )
            b = jnp.where(new[t], cleared, b)
            ok_clear &= ~new[t] | ok | all_found
        inhibition, f, ok_stim = state.inhibition, state.saliency, jnp.asarray(True)
        if self.mode != "none":
            f = self._saliency(obs, ~state.done & ~all_found, params, info.template_index)
            stimulus = bel.project_saliency(
                f, obs.points, obs.geom, self.template.floor_id, s.grid_side, s.cell_m
            )
            inhibited = bel.inhibit(
                inhibition, stimulus, pose, self._centres, params.d_max, params.d_min
            )
            fused, ok_stim = bel.fuse_stimulus(b, stimulus, inhibited, params.epsilon)
            b = jnp.where(all_found, b, fused)
            inhibition = jnp.where(all_found, inhibition, inhibited)
        hidden = None
        if s.occlusion_aware:
            middle = obs.range_m[s.image_height // 2]
            hidden = bel.hidden_cells(middle, pose, self._centres, s.fov_rad, s.cell_m)
        updated, ok_neg = bel.negative_update(
            b, pose, self._centres, params, s.angle_peak_one, hidden
        )
        ok = ok_clear & ((ok_neg & ok_stim) | all_found)
        b = jnp.where(all_found, b, updated)
        error = jnp.where(ok, state.error, ERROR_BELIEF)
        occupancy = occupancy_update(state.occupancy, obs, self.template.floor_id, s)
        return SearchState(
            data=state.data,
            belief=b,
            occupancy=occupancy,
            warm_start=state.warm_start,
            found=found,
            found_at=found_at,
            done=state.done | all_found | ~ok,
            truncated=state.truncated,
            error=error,
            actions=state.actions,
            sim_time_s=state.sim_time_s,
            path_length_m=state.path_length_m,
            stalls=state.stalls,
            key=key,
            obs=obs,
            pixels=pixels,
            inhibition=inhibition,
            saliency=f,
        )

    def _saliency(
        self, obs: Observation, active: jax.Array, params: Params, template: jax.Array
    ) -> jax.Array:
        """f for one image; AIM (if the mode needs it) crosses to the host, once per batch.
        ``template`` () int32 picks the world's row of a (K, bins, bins, bins) ``hist``."""
        s = self.static
        info = None
        if needs_aim(self.mode):
            shape = jax.ShapeDtypeStruct((s.image_height, s.image_width), jnp.float32)
            info = jax.pure_callback(self.aim, shape, obs.rgb, active, vmap_method="expand_dims")
        return saliency_map(
            self.mode,
            obs.rgb,
            info,
            None if self.hist is None else self.hist[template],
            params.omega_a,
            params.omega_b,
            s.bp_binarize,
            s.bp_chromaticity,
        )

    def _reset_one(
        self, model, info: WorldInfo, key: jax.Array, params: Params, belief: jax.Array
    ) -> SearchState:
        """Place the robot at the start, take the first observation; ``belief`` (G,) prior."""
        s = self.static
        data = place_robot(model, mjx.make_data(model), info.start)
        n_targets = info.target_xyz.shape[0]
        blank = Observation(
            rgb=jnp.zeros((s.image_height, s.image_width, 3), jnp.uint8),
            range_m=jnp.zeros((s.image_height, s.image_width), jnp.float32),
            geom=jnp.full((s.image_height, s.image_width), -1, jnp.int32),
            points=jnp.zeros((s.image_height, s.image_width, 3), jnp.float32),
        )
        state = SearchState(
            data=data,
            belief=belief,
            occupancy=jnp.zeros((s.grid_side, s.grid_side), jnp.float32),
            warm_start=jnp.zeros((s.horizon, 2), jnp.float32),
            found=jnp.zeros(n_targets, bool),
            found_at=jnp.full(n_targets, -1, jnp.int32),
            done=jnp.asarray(False),
            truncated=jnp.asarray(False),
            error=jnp.int32(ERROR_NONE),
            actions=jnp.int32(0),
            sim_time_s=jnp.float32(0),
            path_length_m=jnp.float32(0),
            stalls=jnp.int32(0),
            key=key,
            obs=blank,
            pixels=jnp.zeros(n_targets, jnp.int32),
            inhibition=jnp.ones(s.n_cells, jnp.float32),
            saliency=jnp.zeros((s.image_height, s.image_width), jnp.float32),
        )
        return self._observe(model, info, state, params)

    def _step_one(
        self, model, info: WorldInfo, state: SearchState, params: Params, action: jax.Array
    ) -> SearchState:
        """Execute one (2,) action and observe; a finished world is left unchanged."""
        active = ~state.done
        data, motion = execute_action(model, state.data, action, active, params, self.static)
        moved = dataclasses.replace(
            state,
            **{
                "data": data,
                "actions": state.actions + 1,
                "sim_time_s": state.sim_time_s + motion.elapsed_s,
                "path_length_m": state.path_length_m + motion.path_m,
                "stalls": state.stalls + motion.stalled.astype(jnp.int32),
            },
        )
        observed = self._observe(model, info, moved, params)
        out_of_actions = (observed.actions >= self.static.max_actions) & ~observed.done
        observed = dataclasses.replace(
            observed,
            **{
                "done": observed.done | out_of_actions,
                "truncated": observed.truncated | out_of_actions,
            },
        )
        return _where(active, observed, state)

    def _cycle_one(self, model, info: WorldInfo, state: SearchState, params: Params) -> SearchState:
        """Plan N actions from the current belief, execute the first E (observing after each)."""
        s = self.static
        key, k_plan = jax.random.split(state.key)
        state = dataclasses.replace(state, **{"key": key})
        problem = PlanProblem(pose_of(state.data), state.belief, self._centres, state.occupancy)
        plan = plan_optax(k_plan, problem, state.warm_start, params, s)

        def body(st, action):
            return self._step_one(model, info, st, params, action), None

        state = jax.lax.scan(body, state, plan.actions[: s.execute])[0]
        tail = jnp.concatenate([plan.actions[s.execute :], jnp.zeros((s.execute, 2), jnp.float32)])[
            : s.horizon
        ]
        return dataclasses.replace(state, **{"warm_start": tail})


def max_cycles(static: Static) -> int:
    """Cycles needed to reach ``max_actions``."""
    return math.ceil(static.max_actions / static.execute)


@functools.partial(jax.jit, static_argnums=(0, 2))
def prior_beliefs(method: str, info: WorldInfo, static: Static, params: Params) -> jax.Array:
    """(B, G) float32 initial beliefs: uniform, or for PRIOR a Gaussian (σ = prior_sigma) on
    the true target positions (a mixture over the active targets)."""
    centres = bel.cell_centres(static.grid_side, static.cell_m)
    batch = info.start.shape[0]
    if method != "PRIOR":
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
    method: str = "NOSAL",
    on_cycle: Callable[[int, int], None] | None = None,
) -> SearchState:
    """Run B searches of one method to the end (all found, error, or max actions).

    Args:
      method: "NOSAL" (uniform prior) or "PRIOR" (Gaussian prior on the true target).
      keys: (B,) PRNG keys, one per trial.
      on_cycle: optional progress callback (cycle, worlds still searching).
    """
    state = SearchEnv(search, batch, params, method).reset(keys)
    for c in range(max_cycles(search.static)):
        remaining = int(np.sum(~np.asarray(state.done)))
        if on_cycle is not None:
            on_cycle(c, remaining)
        if remaining == 0:
            break
        state = search.cycle(batch, state, params)
    return state


RECORD_FIELDS = (
    "actions",
    "sim_time_s",
    "path_length_m",
    "found",
    "targets_found",
    "truncated",
    "error",
    "stalls",
    "found_at",
    "final_x",
    "final_y",
    "final_phi",
)


def records(state: SearchState, info: WorldInfo) -> dict[str, np.ndarray]:
    """Per-trial metrics of a batched final state as numpy arrays (one entry per world)."""
    found = np.asarray(state.found)
    active = np.asarray(info.target_active)
    pose = np.asarray(state.data.qpos[:, :3])
    found_at = np.asarray(state.found_at)
    return {
        "actions": np.asarray(state.actions).astype(np.int64),
        "sim_time_s": np.asarray(state.sim_time_s, np.float64),
        "path_length_m": np.asarray(state.path_length_m, np.float64),
        "found": np.all(found | ~active, axis=1),
        "targets_found": np.sum(found & active, axis=1).astype(np.int64),
        "truncated": np.asarray(state.truncated),
        "error": np.asarray(state.error).astype(np.int64),
        "stalls": np.asarray(state.stalls).astype(np.int64),
        "found_at": np.array([";".join(str(int(a)) for a in row) for row in found_at]),
        "final_x": pose[:, 0].astype(np.float64),
        "final_y": pose[:, 1].astype(np.float64),
        "final_phi": ((pose[:, 2] + np.pi) % (2 * np.pi) - np.pi).astype(np.float64),
    }


class SearchEnv:
    """An environment view of a batch for users who bring their own planner.

    ``reset(keys)`` takes the first observation; ``step(state, actions)`` executes one
    (B, 2) action per world (Δφ, ℓ) and observes. The state's ``obs`` holds the last images,
    ``terminated`` and ``truncated`` say which worlds have ended; ended worlds ignore actions.
    """

    def __init__(self, search: Search, batch: WorldBatch, params: Params, method: str = "NOSAL"):
        self.search, self.batch, self.params, self.method = search, batch, params, method

    def reset(self, keys: jax.Array) -> SearchState:
        """(B,) keys -> the batched state after the first observation."""
        prior = prior_beliefs(self.method, self.batch.info, self.search.static, self.params)
        return self.search.reset(self.batch, keys, self.params, prior)

    def step(self, state: SearchState, actions: jax.Array) -> SearchState:
        """Execute (B, 2) float32 actions and observe."""
        return self.search.step(self.batch, state, self.params, jnp.asarray(actions, jnp.float32))
