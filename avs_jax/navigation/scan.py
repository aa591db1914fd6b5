"""The laser scan: a planar fan of rays at ``nav.height_m`` against the collision geoms, and
with ``nav.low_height_m`` > 0 a second fan below it (a low laser) for what lies under the first.

Only the geoms the robot can collide with are cast against (walls, furniture footprints,
debris piles), so the navigation map shows what the robot can actually hit; visual clutter,
which has no contacts, is invisible to it. The rays use mjx's per-type ray functions.
The contact probe casts the same rays, short and below the scan plane, where a stalled robot
touches something the laser does not see.
"""

from __future__ import annotations

import functools
from typing import NamedTuple

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
from mujoco import mjx
from mujoco.mjx._src.ray import ray_geom

from avs_jax.config import Static
from avs_jax.sensing.camera import rays_in_geom_frames

RAY_TYPES = (mjx.GeomType.SPHERE, mjx.GeomType.CAPSULE, mjx.GeomType.ELLIPSOID, mjx.GeomType.BOX)
"""Collision geom types the laser sees (planes are floors: a level scan never meets them)."""


PROBE_ARC_RAD = np.pi / 2
PROBE_BEARINGS = 19
PROBE_LEVELS = (1 / 6, 1 / 2, 5 / 6)
PROBE_DEPTH_M = 0.02
"""The contact probe: 19 bearings over ±90° (10° apart) at three heights below the scan
plane; a hit point is moved 2 cm into the surface before it is binned."""


class Scan(NamedTuple):
    """One laser scan over L planes (:func:`scan_heights`). ranges: (L, R) float32 distance to
    the first hit along each beam (``nav.range_m`` where nothing was hit); hit: (L, R) bool."""

    ranges: jax.Array
    hit: jax.Array


def collision_geoms(model: mujoco.MjModel, robot_body: int) -> tuple[tuple[int, np.ndarray], ...]:
    """The geoms the robot's collision geom can touch, grouped by type: ((type, (K,) int32
    ids), ...) in :data:`RAY_TYPES` order. Raises ValueError for a colliding geom of
    another type (a cylinder, a mesh), which the laser could not see."""
    on_robot = model.geom_bodyid == robot_body
    robot = np.nonzero(on_robot & ((model.geom_contype != 0) | (model.geom_conaffinity != 0)))[0]
    touch = np.zeros(model.ngeom, bool)
    for r in robot:
        touch |= (model.geom_contype & model.geom_conaffinity[r]) != 0
        touch |= (model.geom_conaffinity & model.geom_contype[r]) != 0
    touch &= ~on_robot & (model.geom_type != mujoco.mjtGeom.mjGEOM_PLANE)
    known = np.isin(model.geom_type, [int(t) for t in RAY_TYPES])
    if np.any(touch & ~known):
        bad = model.geom(int(np.nonzero(touch & ~known)[0][0])).name
        raise ValueError(f"collision geom '{bad}' is not a sphere, capsule, ellipsoid or box")
    return tuple(
        (int(t), np.nonzero(touch & (model.geom_type == t))[0].astype(np.int32))
        for t in RAY_TYPES
        if np.any(touch & (model.geom_type == t))
    )


def scan_heights(static: Static) -> tuple[float, ...]:
    """The heights (m) of the scan planes: ``nav.height_m``, then ``nav.low_height_m`` if set."""
    if static.nav_low_height_m > 0:
        return (static.nav_height_m, static.nav_low_height_m)
    return (static.nav_height_m,)


def beam_angles(static: Static) -> np.ndarray:
    """(R,) float32 beam bearings relative to the robot's heading, evenly over the fan."""
    fov = static.nav_fov_rad
    if fov >= 2 * np.pi - 1e-6:
        return (-np.pi + 2 * np.pi * np.arange(static.nav_beams) / static.nav_beams).astype(
            np.float32
        )
    return np.linspace(-fov / 2, fov / 2, static.nav_beams).astype(np.float32)


def nearest_hits(
    model: mjx.Model,
    data: mjx.Data,
    origin: jax.Array,
    dirs: jax.Array,
    geoms: tuple[tuple[int, np.ndarray], ...],
) -> jax.Array:
    """(R,) float32 distance from the (3,) ``origin`` along each of the (R, 3) unit ``dirs``
    to the first of ``geoms`` (inf where none is met)."""
    nearest = jnp.full(dirs.shape[0], jnp.inf, jnp.float32)
    for gtype, ids in geoms:
        local_origin, local_dirs = rays_in_geom_frames(data, ids, origin, dirs)  # (K,3), (R,K,3)
        size = model.geom_size[ids]
        fn = jax.vmap(functools.partial(ray_geom, geomtype=mjx.GeomType(gtype)))  # over K
        dist = jax.vmap(lambda v, fn=fn, s=size, p=local_origin: fn(s, p, v))(local_dirs)
        nearest = jnp.minimum(nearest, jnp.min(dist, axis=1))
    return nearest


def level_dirs(bearing: jax.Array) -> jax.Array:
    """(R, 3) float32 horizontal unit vectors at the (R,) world bearings."""
    return jnp.stack([jnp.cos(bearing), jnp.sin(bearing), jnp.zeros_like(bearing)], axis=-1)


def laser_scan(
    model: mjx.Model,
    data: mjx.Data,
    pose: jax.Array,
    geoms: tuple[tuple[int, np.ndarray], ...],
    static: Static,
) -> Scan:
    """Cast the fan from (3,) ``pose`` at each of :func:`scan_heights`; ``geoms`` from
    :func:`collision_geoms`. Needs ``data``'s geom frames to be current (after a step or
    ``mjx.forward``)."""
    dirs = level_dirs(pose[2] + jnp.asarray(beam_angles(static)))
    nearest = jnp.stack(
        [
            nearest_hits(model, data, jnp.stack([pose[0], pose[1], jnp.float32(h)]), dirs, geoms)
            for h in scan_heights(static)
        ]
    )
    hit = nearest <= static.nav_range_m
    return Scan(jnp.where(hit, nearest, jnp.float32(static.nav_range_m)), hit)


def contact_probe(
    model: mjx.Model,
    data: mjx.Data,
    pose: jax.Array,
    geoms: tuple[tuple[int, np.ndarray], ...],
    reach_m: float | jax.Array,
    static: Static,
) -> tuple[jax.Array, jax.Array]:
    """Where a stalled robot touches what stopped it: short level rays from the robot's
    centre over ±:data:`PROBE_ARC_RAD` of its heading, at :data:`PROBE_LEVELS` fractions of
    ``nav.height_m`` (below the scan plane, which the laser covers), out to ``reach_m``.

    Returns (P, 2) float32 hit points (x, y), moved :data:`PROBE_DEPTH_M` into the surface,
    and (P,) bool, whether each ray met a collision geom within ``reach_m``.
    """
    bearing = pose[2] + jnp.linspace(-PROBE_ARC_RAD, PROBE_ARC_RAD, PROBE_BEARINGS)
    dirs = level_dirs(bearing)
    points, hits = [], []
    for level in PROBE_LEVELS:
        origin = jnp.stack([pose[0], pose[1], jnp.float32(level * static.nav_height_m)])
        dist = nearest_hits(model, data, origin, dirs, geoms)
        hit = dist <= reach_m
        depth = jnp.where(hit, dist, 0.0) + PROBE_DEPTH_M
        points.append(pose[:2] + depth[:, None] * dirs[:, :2])
        hits.append(hit)
    return jnp.concatenate(points), jnp.concatenate(hits)
