"""The search's state, nested by stage: the belief, the navigation map, the trial's
progress and what one observation or one action changed. Pure data and the small pure
functions that book it; :mod:`avs_jax.search` holds the stages that change it."""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from mujoco import mjx

from avs_jax.sensing.camera import Observation
from avs_jax.world.batch import WorldInfo

ERROR_NONE = 0
ERROR_BELIEF = 1
"""Error codes in :attr:`Progress.error`: the belief summed to 0 or was not finite."""


def _replace(self, **changes):
    return dataclasses.replace(self, **changes)


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class BeliefState:
    """belief: (G,) float32 sums to 1; inhibition: (G,) float32 the inhibition map I
    (starts at 1); saliency: (H, W) float32 the last f (zeros without attention)."""

    belief: jax.Array
    inhibition: jax.Array
    saliency: jax.Array
    replace = _replace


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class NavState:
    """The robot's maps. log_odds: (S, S) float32 navigation map (``nav_side`` cells; (0, 0)
    with navigation off); occupancy: (n, n) float32 in [0, 1] the camera's occupancy of the
    belief cells below robot height, which the planner reads with navigation off ((0, 0)
    otherwise)."""

    log_odds: jax.Array
    occupancy: jax.Array
    replace = _replace


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class Progress:
    """The trial's bookkeeping (scalars unless noted).

    found: (T,) bool; found_at: (T,) int32 actions taken when found (-1: not yet); done,
    truncated: bool; error: int32 (ERROR_*); actions: int32 executed actions; sim_time_s,
    path_length_m (driven), planned_path_m (sum of the executed actions' lengths ℓ):
    float32; stalls: int32 actions ended by contact; unreachable: int32 actions whose goal
    had no path; rooms_entered: (R,) bool the rooms of :attr:`WorldInfo.rooms` the robot's
    centre has been in.
    """

    found: jax.Array
    found_at: jax.Array
    done: jax.Array
    truncated: jax.Array
    error: jax.Array
    actions: jax.Array
    sim_time_s: jax.Array
    path_length_m: jax.Array
    planned_path_m: jax.Array
    stalls: jax.Array
    unreachable: jax.Array
    rooms_entered: jax.Array
    replace = _replace


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class Sighting:
    """What one observation's detections change (one world).

    new: (T,) bool targets seen for the first time; found: (T,) bool found so far;
    found_at: (T,) int32 actions taken when found (-1: not yet); all_found: () bool every
    active target found.
    """

    new: jax.Array
    found: jax.Array
    found_at: jax.Array
    all_found: jax.Array


def sighting(progress: Progress, detected: jax.Array, target_active: jax.Array) -> Sighting:
    """The detections ``detected`` ((T,) bool) booked against ``progress``; targets that are
    not ``target_active`` ((T,) bool, padding) count as found."""
    new = detected & ~progress.found
    found = progress.found | detected
    found_at = jnp.where(new, progress.actions, progress.found_at)
    return Sighting(new, found, found_at, jnp.all(found | ~target_active))


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class SearchState:
    """Everything that changes during one world's search (leading world axis when batched).

    data: mjx.Data; belief: :class:`BeliefState`; nav: :class:`NavState`; progress:
    :class:`Progress`; warm_start: (N, 2) float32 the next plan's warm start; obs: the last
    :class:`Observation`; pixels: (T,) int32 last visible target pixels; trail: (E, P, 2)
    float32 positions sampled along the driven paths of the last E actions (oldest first);
    key: PRNG key.
    """

    data: mjx.Data
    belief: BeliefState
    nav: NavState
    progress: Progress
    warm_start: jax.Array
    obs: Observation
    pixels: jax.Array
    trail: jax.Array
    key: jax.Array
    replace = _replace

    @property
    def done(self) -> jax.Array:
        """() bool (per world when batched): the trial has ended."""
        return self.progress.done

    @property
    def terminated(self) -> jax.Array:
        """() bool: all targets found, or the trial ended in error."""
        return self.progress.done & ~self.progress.truncated

    @property
    def pose(self) -> jax.Array:
        """(..., 3) float32 robot pose (x, y, φ), per world when batched."""
        return self.data.qpos[..., :3]


class Motion(NamedTuple):
    """What one action did: elapsed_s, path_m (driven), stalled, unreachable (scalars) and
    trail: (P, 2) float32 positions sampled along the driven path."""

    elapsed_s: jax.Array
    path_m: jax.Array
    stalled: jax.Array
    unreachable: jax.Array
    trail: jax.Array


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
    "unreachable",
    "planned_path_m",
    "rooms_entered",
)


def wrapped_heading(phi: np.ndarray) -> np.ndarray:
    """Headings (rad, any shape) wrapped into [-π, π), as the records give them."""
    return (phi + np.pi) % (2 * np.pi) - np.pi


def records(state: SearchState, info: WorldInfo) -> dict[str, np.ndarray]:
    """Per-trial metrics of a batched final state as numpy arrays (one entry per world)."""
    p = state.progress
    found = np.asarray(p.found)
    active = np.asarray(info.target_active)
    pose = np.asarray(state.data.qpos[:, :3])
    found_at = np.asarray(p.found_at)
    return {
        "actions": np.asarray(p.actions).astype(np.int64),
        "sim_time_s": np.asarray(p.sim_time_s, np.float64),
        "path_length_m": np.asarray(p.path_length_m, np.float64),
        "found": np.all(found | ~active, axis=1),
        "targets_found": np.sum(found & active, axis=1).astype(np.int64),
        "truncated": np.asarray(p.truncated),
        "error": np.asarray(p.error).astype(np.int64),
        "stalls": np.asarray(p.stalls).astype(np.int64),
        "found_at": np.array([";".join(str(int(a)) for a in row) for row in found_at]),
        "final_x": pose[:, 0].astype(np.float64),
        "final_y": pose[:, 1].astype(np.float64),
        "final_phi": wrapped_heading(pose[:, 2]).astype(np.float64),
        "unreachable": np.asarray(p.unreachable).astype(np.int64),
        "planned_path_m": np.asarray(p.planned_path_m, np.float64),
        "rooms_entered": np.sum(np.asarray(p.rooms_entered), axis=1).astype(np.int64),
    }
