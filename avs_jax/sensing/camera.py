"""The robot's ray-cast camera on ``mjx.ray``: shaded RGB, range and geom-id segmentation.

The camera sits at ``Static.camera_height_m`` above the robot's (x, y), looks along its
heading φ with a pinhole of horizontal field of view ``Static.fov_rad`` and square pixels.
One ray per pixel centre; rays ignore the robot's own body. RGB is Lambert shading (a sun
and a head-light) of the hit geom's colour, with procedural surface texture, a floor tile
pattern and distance attenuation, so that images have edges and texture for saliency.
"""

from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
from mujoco import mjx

from avs_jax.config import Static

_SUN = np.array([0.35, 0.25, 1.0]) / np.linalg.norm([0.35, 0.25, 1.0])
_SKY = np.array([0.78, 0.8, 0.84], np.float32)

FULL = jax.lax.Precision.HIGHEST
"""The precision of the sensing's float32 products: JAX's default lets a recent GPU (an H100)
multiply float32 in TF32, which keeps 11 significant bits; on a CPU both are float32."""


class Observation(NamedTuple):
    """One camera image (H, W rows x columns).

    rgb: (H, W, 3) uint8; range_m: (H, W) float32 distance along each ray (inf on a miss);
    geom: (H, W) int32 hit geom id (-1 on a miss); points: (H, W, 3) float32 world hits.
    """

    rgb: jax.Array
    range_m: jax.Array
    geom: jax.Array
    points: jax.Array


def pixel_directions(static: Static) -> np.ndarray:
    """(H·W, 3) float32 unit ray directions in the camera frame (x forward, y left, z up)."""
    w, h = static.image_width, static.image_height
    f = (w / 2) / np.tan(static.fov_rad / 2)
    cols = (np.arange(w) + 0.5 - w / 2) / f
    rows = (np.arange(h) + 0.5 - h / 2) / f
    cc, rr = np.meshgrid(cols, rows)
    dirs = np.stack([np.ones_like(cc), -cc, -rr], axis=-1).reshape(-1, 3)
    return (dirs / np.linalg.norm(dirs, axis=1, keepdims=True)).astype(np.float32)


def camera_frame(pose: jax.Array, height: float) -> tuple[jax.Array, jax.Array]:
    """Camera origin (3,) and rotation (3, 3) (columns: forward, left, up) for a pose."""
    c, s = jnp.cos(pose[2]), jnp.sin(pose[2])
    rot = jnp.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]], jnp.float32)
    origin = jnp.stack([pose[0], pose[1], jnp.asarray(height, jnp.float32)])
    return origin, rot


def world_directions(rot: jax.Array, static: Static) -> jax.Array:
    """(H·W, 3) float32 unit ray directions of the pixels in the world, for the camera's
    (3, 3) rotation ``rot`` (columns forward, left, up) from :func:`camera_frame`."""
    return jnp.matmul(jnp.asarray(pixel_directions(static)), rot.T, precision=FULL)


def rays_in_geom_frames(
    data: mjx.Data, gid: jax.Array, origin: jax.Array, dirs: jax.Array
) -> tuple[jax.Array, jax.Array]:
    """Ray origin (..., K, 3) and directions (..., P, K, 3) in the frames of geoms ``gid``
    (..., K), for a world ``origin`` (3,) and world directions ``dirs`` (..., P, 3), as
    mjx.ray maps them before its per-type tests."""
    xmat = data.geom_xmat[gid]
    pnt = jnp.einsum("...kji,...kj->...ki", xmat, origin - data.geom_xpos[gid], precision=FULL)
    vec = jnp.einsum("...kji,...pj->...pki", xmat, dirs, precision=FULL)
    return pnt, vec


def _hash(ijk: jax.Array) -> jax.Array:
    """A value in [0, 1) per integer lattice point (..., 3): exact uint32 bit mixing, so the
    texture is the same on every backend and batch shape (a sin-based hash is not)."""
    h = ijk.astype(jnp.int32).astype(jnp.uint32) * jnp.array(
        [73856093, 19349663, 83492791], jnp.uint32
    )
    h = h[..., 0] ^ h[..., 1] ^ h[..., 2]
    h = (h ^ (h >> 15)) * jnp.uint32(0x2C1B3C6D)
    h = (h ^ (h >> 12)) * jnp.uint32(0x297A2D39)
    h = h ^ (h >> 15)
    return (h >> 8).astype(jnp.float32) / float(1 << 24)


def surface_normals(
    model: mjx.Model, data: mjx.Data, geom: jax.Array, points: jax.Array
) -> jax.Array:
    """World-frame unit normals (P, 3) at hit ``points`` (P, 3) on geoms ``geom`` (P,)."""
    g = jnp.maximum(geom, 0)
    rot = data.geom_xmat[g]
    local = jnp.einsum("pji,pj->pi", rot, points - data.geom_xpos[g], precision=FULL)
    size = model.geom_size[g]
    gtype = jnp.asarray(np.asarray(model.geom_type))[g]
    ratio = jnp.abs(local) / jnp.maximum(size, 1e-6)
    axis = jnp.argmax(ratio, axis=-1)
    box = jax.nn.one_hot(axis, 3) * jnp.sign(jnp.take_along_axis(local, axis[:, None], 1))
    capsule = local.at[:, 2].set(local[:, 2] - jnp.clip(local[:, 2], -size[:, 1], size[:, 1]))
    ellipsoid = local / jnp.maximum(size, 1e-6) ** 2
    plane = jnp.broadcast_to(jnp.array([0.0, 0.0, 1.0]), local.shape)
    t = mujoco.mjtGeom
    n = jnp.select(
        [
            gtype[:, None] == int(t.mjGEOM_BOX),
            gtype[:, None] == int(t.mjGEOM_SPHERE),
            gtype[:, None] == int(t.mjGEOM_CAPSULE),
            gtype[:, None] == int(t.mjGEOM_ELLIPSOID),
        ],
        [box, local, capsule, ellipsoid],
        plane,
    )
    n = n / jnp.maximum(jnp.linalg.norm(n, axis=-1, keepdims=True), 1e-9)
    return jnp.einsum("pij,pj->pi", rot, n, precision=FULL)


def shade(
    model: mjx.Model,
    data: mjx.Data,
    geom: jax.Array,
    points: jax.Array,
    dirs: jax.Array,
    dist: jax.Array,
    floor_id: int,
) -> jax.Array:
    """(P, 3) float32 RGB in [0, 1] for hits; the sky colour on misses."""
    normal = surface_normals(model, data, geom, points)
    base = model.geom_rgba[jnp.maximum(geom, 0), :3]
    light = 0.32 + 0.5 * jnp.maximum(
        jnp.matmul(normal, jnp.asarray(_SUN, jnp.float32), precision=FULL), 0.0
    )
    light = light + 0.25 * jnp.maximum(-jnp.sum(normal * dirs, axis=-1), 0.0)
    fine = _hash(jnp.floor(points * 9.0) + geom[:, None])
    coarse = _hash(jnp.floor(points * 2.5) + 7.0 * geom[:, None])
    texture = 1.0 + 0.14 * (fine - 0.5) + 0.1 * (coarse - 0.5)
    tiles = jnp.floor(points[:, 0] * 2.0) + jnp.floor(points[:, 1] * 2.0)
    texture = texture * jnp.where((geom == floor_id) & (tiles % 2 == 0), 0.86, 1.0)
    fog = jnp.exp(-dist / 40.0)
    rgb = base * (light * texture * fog)[:, None] + (1 - fog)[:, None] * _SKY
    return jnp.where((geom >= 0)[:, None], jnp.clip(rgb, 0.0, 1.0), _SKY)


def render(
    model: mjx.Model,
    data: mjx.Data,
    pose: jax.Array,
    static: Static,
    floor_id: int,
    robot_body: int,
) -> Observation:
    """Ray-cast one image of one world from (3,) ``pose``. Vmap it over worlds."""
    origin, rot = camera_frame(pose, static.camera_height_m)
    dirs = world_directions(rot, static)
    dist, geom = jax.vmap(lambda v: mjx.ray(model, data, origin, v, bodyexclude=robot_body))(dirs)
    return observation_of_hits(model, data, origin, dirs, dist, geom, static, floor_id)


def observation_of_hits(
    model: mjx.Model,
    data: mjx.Data,
    origin: jax.Array,
    dirs: jax.Array,
    dist: jax.Array,
    geom: jax.Array,
    static: Static,
    floor_id: int,
) -> Observation:
    """The image of one ray per pixel: the rays leave ``origin`` (3,) along world-frame unit
    ``dirs`` (H·W, 3) (row-major pixels) and hit geoms ``geom`` (H·W,) int32 at distances
    ``dist`` (H·W,) float32, as mjx.ray reports them (-1 on a miss). Hits beyond
    ``static.max_range_m`` become misses; hits are shaded (:func:`shade`)."""
    hit = (geom >= 0) & (dist <= static.max_range_m)
    geom = jnp.where(hit, geom, -1).astype(jnp.int32)
    dist = jnp.where(hit, dist, jnp.inf)
    points = origin + jnp.where(hit, dist, 0.0)[:, None] * dirs
    rgb = shade(model, data, geom, points, dirs, jnp.where(hit, dist, 0.0), floor_id)
    h, w = static.image_height, static.image_width
    return Observation(
        rgb=jnp.round(rgb * 255).astype(jnp.uint8).reshape(h, w, 3),
        range_m=dist.reshape(h, w),
        geom=geom.reshape(h, w),
        points=points.reshape(h, w, 3),
    )
