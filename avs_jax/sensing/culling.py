"""A faster exact ray-cast camera: per-tile frustum culling in front of mjx's ray primitives.

:func:`avs_jax.sensing.camera.render` tests every pixel's ray against every geom of the
scene. Here the image is split into ``tiles_x`` x ``tiles_y`` tiles; for each tile the
geoms that any ray of the tile can hit (visible, not on the robot's body, not beyond the
camera's range) are found with an exact separating-plane test of each geom's support
function against the tile's four side planes (all through the camera centre). Each tile
keeps at most a fixed *quota* of candidates per primitive type, the nearest first, and
each ray of the tile is intersected only with its tile's candidates (and with every plane
geom) using mjx's per-type ray functions. Shapes are static, so it jits and vmaps over
worlds like ``render``.

Exactness: while no tile has more candidates of a type than its quota, the result equals
``render`` (same nearest hit, the same ray arithmetic, ties broken in mjx's order: planes,
spheres, capsules, ellipsoids, boxes, then geom id). When a tile does overflow, its
farthest candidates of that type are dropped and a ray may miss a geom it should have hit;
:func:`render_culled_stats` returns :class:`CullStats` with the number of overflowing
(tile, type) pairs so that callers can tell.
"""

from __future__ import annotations

import functools
from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from mujoco import mjx
from mujoco.mjx._src.ray import ray_geom

from avs_jax.config import Static
from avs_jax.sensing.camera import (
    FULL,
    Observation,
    camera_frame,
    observation_of_hits,
    rays_in_geom_frames,
    render,
    world_directions,
)

CULL_TYPES = (mjx.GeomType.SPHERE, mjx.GeomType.CAPSULE, mjx.GeomType.ELLIPSOID, mjx.GeomType.BOX)
"""Culled primitive types, in the order mjx.ray concatenates them (planes come first)."""

QUOTA_ORDER = (mjx.GeomType.BOX, mjx.GeomType.ELLIPSOID, mjx.GeomType.CAPSULE, mjx.GeomType.SPHERE)
"""The order of ``Static.cull_quotas``: boxes, ellipsoids, capsules, spheres."""

_MARGIN_M = 1e-3
"""Slack in the plane and range tests, so float32 rounding never culls a hittable geom."""


class CullStats(NamedTuple):
    """Culling diagnostics of one image (leading world axis when vmapped).

    counts: (T, 4) int32 candidates per tile (row-major over tiles) and type, in
    :data:`QUOTA_ORDER`; crowded: () int32 tiles with more candidates of some type than
    its quota (the farthest were left out); overflow: () int32 tiles where a left-out
    candidate is nearer than one of the tile's hits (or than the camera's range, for a ray
    that missed), so that it might have been hit. ``overflow == 0`` means the image
    equals the plain ``render``; a crowded tile without overflow is still exact.
    unsure: (T,) bool, the overflowing tiles (pixel p is in tile
    ``make_tiles(static).slot_of_pixel[p] // P``).
    """

    counts: jax.Array
    crowded: jax.Array
    overflow: jax.Array
    unsure: jax.Array


class Tiles(NamedTuple):
    """Static tiling of an H x W image into T tiles of at most P pixels (numpy).

    pixels: (T, P) int32 flat pixel index of each tile slot (padding repeats a pixel of
    the tile); slot_of_pixel: (H·W,) int32 flat (tile, slot) index of each pixel;
    planes: (T, 4, 3) float32 inward unit normals (camera frame) of the tile's side
    planes through the camera centre.
    """

    pixels: np.ndarray
    slot_of_pixel: np.ndarray
    planes: np.ndarray


def _splits(n: int, parts: int) -> list[np.ndarray]:
    """``parts`` (at most n) contiguous, near-equal index ranges covering range(n)."""
    return [s for s in np.array_split(np.arange(n), min(parts, n)) if s.size]


def make_tiles(static: Static) -> Tiles:
    """The tiling and sub-frusta for ``static``'s image size and ``cull_tiles``."""
    w, h = static.image_width, static.image_height
    tiles_x, tiles_y = static.cull_tiles
    f = (w / 2) / np.tan(static.fov_rad / 2)
    left = -(np.arange(w) + 0.5 - w / 2) / f  # direction (1, left, up) per column / row
    up = -(np.arange(h) + 0.5 - h / 2) / f
    cols, rows = _splits(w, tiles_x), _splits(h, tiles_y)
    size = max(len(c) for c in cols) * max(len(r) for r in rows)
    pixels, planes = [], []
    slot_of_pixel = np.zeros(h * w, np.int32)
    for r in rows:
        for c in cols:
            idx = (r[:, None] * w + c[None, :]).ravel()
            slot_of_pixel[idx] = len(pixels) * size + np.arange(idx.size)
            pixels.append(np.concatenate([idx, np.full(size - idx.size, idx[0])]))
            a0, a1, b0, b1 = left[c].min(), left[c].max(), up[r].min(), up[r].max()
            n = np.array([[-a0, 1, 0], [a1, -1, 0], [-b0, 0, 1], [b1, 0, -1]], np.float64)
            planes.append(n / np.linalg.norm(n, axis=1, keepdims=True))
    return Tiles(
        pixels=np.asarray(pixels, np.int32),
        slot_of_pixel=slot_of_pixel,
        planes=np.asarray(planes, np.float32),
    )


def _visible(model: mjx.Model) -> jax.Array:
    """(N,) bool: geoms mjx.ray can hit (alpha > 0, or a material that is not transparent)."""
    matid, alpha = model.geom_matid, model.geom_rgba[:, 3]
    if model.mat_rgba.shape[0] == 0:
        return alpha != 0
    mat_alpha = model.mat_rgba[jnp.maximum(matid, 0), 3]
    return ((matid != -1) | (alpha != 0)) & ((matid == -1) | (mat_alpha != 0))


def type_ids(model: mjx.Model, robot_body: int) -> dict[int, np.ndarray]:
    """Static geom ids per type (planes and :data:`CULL_TYPES`) that rays may hit: not on
    the robot's body. Ascending ids, as mjx.ray orders them."""
    gtype, body = np.asarray(model.geom_type), np.asarray(model.geom_bodyid)
    keep = body != robot_body
    types = (mjx.GeomType.PLANE, *CULL_TYPES)
    return {int(t): np.nonzero(keep & (gtype == int(t)))[0] for t in types}


def _support(gtype: int, proj: jax.Array, size: jax.Array) -> jax.Array:
    """Support extent (..., N) of geoms along unit directions whose components on the geom
    axes are ``proj`` (..., N, 3), for geom half-sizes ``size`` (N, 3)."""
    if gtype == mjx.GeomType.BOX:
        return jnp.sum(jnp.abs(proj) * size, axis=-1)
    if gtype == mjx.GeomType.ELLIPSOID:
        return jnp.sqrt(jnp.sum(jnp.square(proj * size), axis=-1))
    if gtype == mjx.GeomType.CAPSULE:
        return size[:, 0] + size[:, 1] * jnp.abs(proj[..., 2])
    return jnp.broadcast_to(size[:, 0], proj.shape[:-1])


def _bound_radius(gtype: int, size: jax.Array) -> jax.Array:
    """(N,) radius of a sphere about the geom centre that holds the geom."""
    if gtype == mjx.GeomType.BOX:
        return jnp.linalg.norm(size, axis=-1)
    if gtype == mjx.GeomType.ELLIPSOID:
        return jnp.max(size, axis=-1)
    if gtype == mjx.GeomType.CAPSULE:
        return size[:, 0] + size[:, 1]
    return size[:, 0]


def candidates(
    model: mjx.Model,
    data: mjx.Data,
    ids: np.ndarray,
    gtype: int,
    origin: jax.Array,
    rot: jax.Array,
    planes: np.ndarray,
    max_range: float,
) -> tuple[jax.Array, jax.Array]:
    """Which geoms ``ids`` (N,) of type ``gtype`` a tile's rays may hit.

    Returns (T, N) bool hittable and (N,) float32 lower bound on the distance from the
    camera ``origin`` (3,) (rotation ``rot`` (3, 3), columns forward, left, up); ``planes``
    is :attr:`Tiles.planes` (T, 4, 3).
    """
    size = model.geom_size[ids]
    centre = jnp.matmul(data.geom_xpos[ids] - origin, rot, precision=FULL)  # (N, 3) camera
    axes = jnp.einsum("ji,njk->nik", rot, data.geom_xmat[ids], precision=FULL)  # geom axes
    proj = jnp.einsum("tpi,nik->tpnk", jnp.asarray(planes), axes, precision=FULL)  # (T,4,N,3)
    reach = jnp.einsum("tpi,ni->tpn", jnp.asarray(planes), centre, precision=FULL)
    reach = reach + _support(gtype, proj, size)
    near = jnp.linalg.norm(centre, axis=-1) - _bound_radius(gtype, size)
    inside = jnp.all(reach >= -_MARGIN_M, axis=1)
    hittable = inside & (near <= max_range + _MARGIN_M) & _visible(model)[ids]
    return hittable, near


def _nearest_hit(
    dist: jax.Array, gid: jax.Array, best: tuple[jax.Array, jax.Array]
) -> tuple[jax.Array, jax.Array]:
    """Fold one type's (..., K) distances and geom ids into the running (dist, id) best,
    as mjx.ray's argmin does: within a type the lowest id wins a tie; a later type only
    wins when strictly nearer."""
    d = jnp.min(dist, axis=-1)
    i = jnp.min(jnp.where(dist == d[..., None], gid, jnp.iinfo(jnp.int32).max), axis=-1)
    take = d < best[0]
    return jnp.where(take, d, best[0]), jnp.where(take, i, best[1])


def cast(
    model: mjx.Model,
    data: mjx.Data,
    origin: jax.Array,
    rot: jax.Array,
    dirs: jax.Array,
    tiles: Tiles,
    quotas: dict[int, int],
    robot_body: int,
    max_range: float,
) -> tuple[jax.Array, jax.Array, jax.Array, jax.Array]:
    """Nearest hit of each tile slot's ray ``dirs`` (T, P, 3) (world frame).

    Returns (T, P) float32 distance (-1 on a miss, as mjx.ray), (T, P) int32 geom id
    (-1 on a miss), (T, 4) int32 candidate counts in :data:`QUOTA_ORDER` and (T,) float32
    cutoff: the smallest distance bound of a candidate left out by a quota (inf if none).
    A ray whose hit is nearer than its tile's cutoff is exact.
    """
    ids = type_ids(model, robot_body)
    best = (jnp.full(dirs.shape[:2], jnp.inf), jnp.full(dirs.shape[:2], -1, jnp.int32))
    planes = ids[int(mjx.GeomType.PLANE)]
    if planes.size:
        pnt, vec = rays_in_geom_frames(data, jnp.asarray(planes), origin, dirs)
        fn = jax.vmap(functools.partial(ray_geom, geomtype=mjx.GeomType.PLANE))
        d = jax.vmap(jax.vmap(lambda v: fn(model.geom_size[planes], pnt, v)))(vec)
        d = jnp.where(_visible(model)[planes], d, jnp.inf)
        best = _nearest_hit(d, jnp.broadcast_to(jnp.asarray(planes, jnp.int32), d.shape), best)
    counts, cutoff = {}, jnp.full(dirs.shape[0], jnp.inf)
    for gtype in CULL_TYPES:
        gids = ids[int(gtype)]
        k = min(quotas[int(gtype)], gids.size)
        if gids.size == 0:
            counts[int(gtype)] = jnp.zeros(dirs.shape[0], jnp.int32)
            continue
        hittable, near = candidates(
            model, data, gids, int(gtype), origin, rot, tiles.planes, max_range
        )
        counts[int(gtype)] = jnp.sum(hittable, axis=1, dtype=jnp.int32)
        kept = min(k + 1, gids.size)  # one more than the quota: the first one left out
        score, slot = jax.lax.top_k(jnp.where(hittable, -near, -jnp.inf), kept)  # (T, kept)
        if kept > k:
            cutoff = jnp.minimum(cutoff, -score[:, k])
        if k == 0:
            continue
        score, slot = score[:, :k], slot[:, :k]
        valid = score > -jnp.inf
        gid = jnp.asarray(gids, jnp.int32)[slot]
        pnt, vec = rays_in_geom_frames(data, gid, origin, dirs)
        size = model.geom_size[gid]
        fn = jax.vmap(functools.partial(ray_geom, geomtype=gtype))  # over K
        d = jax.vmap(jax.vmap(fn, in_axes=(None, None, 0)))(size, pnt, vec)  # (T, P, K)
        d = jnp.where(valid[:, None, :], d, jnp.inf)
        best = _nearest_hit(d, jnp.broadcast_to(gid[:, None, :], d.shape), best)
    dist, gid = best
    miss = jnp.isinf(dist)
    counts = jnp.stack([counts[int(t)] for t in QUOTA_ORDER], axis=1)
    return jnp.where(miss, -1.0, dist), jnp.where(miss, -1, gid), counts, cutoff


def quota_map(static: Static) -> dict[int, int]:
    """``Static.cull_quotas`` keyed by geom type id."""
    return {int(t): int(q) for t, q in zip(QUOTA_ORDER, static.cull_quotas)}


def render_culled_stats(
    model: mjx.Model,
    data: mjx.Data,
    pose: jax.Array,
    static: Static,
    floor_id: int,
    robot_body: int,
) -> tuple[Observation, CullStats]:
    """Ray-cast one image from (3,) ``pose`` with culling; also its :class:`CullStats`."""
    tiles = make_tiles(static)
    origin, rot = camera_frame(pose, static.camera_height_m)
    flat_dirs = world_directions(rot, static)  # (H·W, 3), as render
    dirs = flat_dirs[tiles.pixels]
    dist, geom, counts, cutoff = cast(
        model, data, origin, rot, dirs, tiles, quota_map(static), robot_body, static.max_range_m
    )
    reach = jnp.where(geom >= 0, jnp.minimum(dist, static.max_range_m), static.max_range_m)
    unsure = jnp.any(reach >= cutoff[:, None] - _MARGIN_M, axis=1)  # (T,)
    dist = dist.reshape(-1)[tiles.slot_of_pixel]
    geom = geom.reshape(-1)[tiles.slot_of_pixel]
    obs = observation_of_hits(model, data, origin, flat_dirs, dist, geom, static, floor_id)
    quotas = jnp.asarray([quota_map(static)[int(t)] for t in QUOTA_ORDER], jnp.int32)
    crowded = jnp.sum(jnp.any(counts > quotas, axis=1), dtype=jnp.int32)
    return obs, CullStats(
        counts=counts,
        crowded=crowded,
        overflow=jnp.sum(unsure, dtype=jnp.int32),
        unsure=unsure,
    )


def render_culled(
    model: mjx.Model,
    data: mjx.Data,
    pose: jax.Array,
    static: Static,
    floor_id: int,
    robot_body: int,
) -> Observation:
    """Drop-in for :func:`avs_jax.sensing.camera.render` with culling (``camera.culling``).

    Equal to it while :attr:`CullStats.overflow` is 0 (see :func:`render_culled_stats`).
    """
    return render_culled_stats(model, data, pose, static, floor_id, robot_body)[0]


def renderer(static: Static):
    """The camera ``static`` asks for: :func:`render_culled` if ``camera_culling`` is set,
    else the plain :func:`avs_jax.sensing.camera.render` (same signature)."""
    return render_culled if static.camera_culling else render


def candidate_counts(
    model: mjx.Model, data: mjx.Data, pose: jax.Array, static: Static, robot_body: int
) -> jax.Array:
    """(T, 4) int32 candidates per tile and type (:data:`QUOTA_ORDER`) from (3,) ``pose``,
    without casting rays: for choosing quotas (a count above the quota is an overflow)."""
    tiles = make_tiles(static)
    origin, rot = camera_frame(pose, static.camera_height_m)
    ids = type_ids(model, robot_body)
    out = []
    for gtype in QUOTA_ORDER:
        gids = ids[int(gtype)]
        if gids.size == 0:
            out.append(jnp.zeros(tiles.planes.shape[0], jnp.int32))
            continue
        hittable, _ = candidates(
            model, data, gids, int(gtype), origin, rot, tiles.planes, static.max_range_m
        )
        out.append(jnp.sum(hittable, axis=1, dtype=jnp.int32))
    return jnp.stack(out, axis=1)
