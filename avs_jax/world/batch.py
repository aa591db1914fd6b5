"""Batched worlds: one compiled template, per-world layouts as arrays in one mjx.Model.

Following the domain-randomisation pattern, only the slot geoms' fields differ between
worlds; they carry a leading world axis and :attr:`WorldBatch.in_axes` says so to ``vmap``.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
from mujoco import mjx

from avs_jax.world.room import Layout
from avs_jax.world.scene import SceneTemplate

BATCHED_FIELDS = ("geom_pos", "geom_size", "geom_rgba", "geom_rbound", "geom_aabb")


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class WorldInfo:
    """Per-world facts the search needs (leading world axis B when batched).

    target_xyz: (T, 3) float32 target centres; target_active: (T,) bool;
    start: (3,) float32 start pose (x, y, φ).
    """

    target_xyz: jax.Array
    target_active: jax.Array
    start: jax.Array


@dataclass(frozen=True)
class WorldBatch:
    """B worlds of one template: the batched model, its vmap axes and per-world info."""

    template: SceneTemplate
    model: mjx.Model
    in_axes: mjx.Model
    info: WorldInfo

    @property
    def size(self) -> int:
        return int(self.info.start.shape[0])


def layout_geoms(template: SceneTemplate, layout: Layout) -> dict[str, np.ndarray]:
    """Full per-geom arrays (pos, size, rgba, rbound, aabb) of one world, numpy float32."""
    m = template.model
    pos = m.geom_pos.astype(np.float32).copy()
    size = m.geom_size.astype(np.float32).copy()
    rgba = m.geom_rgba.astype(np.float32).copy()
    f, t = template.furniture_ids, template.target_ids
    pos[f], size[f], rgba[f] = layout.furniture_pos, layout.furniture_size, layout.furniture_rgba
    pos[t], size[t], rgba[t] = layout.target_pos, layout.target_size, layout.target_rgba
    d = template.distractor_ids
    if len(d) != len(layout.distractor_pos):
        raise ValueError(
            f"template has {len(d)} distractor slots, layout "
            f"{len(layout.distractor_pos)} distractors"
        )
    pos[d], size[d], rgba[d] = layout.distractor_pos, layout.distractor_size, layout.distractor_rgba
    rbound = m.geom_rbound.astype(np.float32).copy()
    aabb = m.geom_aabb.astype(np.float32).copy()
    slots = np.concatenate([f, t, d])
    rbound[slots] = np.linalg.norm(size[slots], axis=1)
    aabb[slots] = np.concatenate([np.zeros_like(size[slots]), size[slots]], axis=1)
    return {
        "geom_pos": pos,
        "geom_size": size,
        "geom_rgba": rgba,
        "geom_rbound": rbound,
        "geom_aabb": aabb,
    }


def make_batch(template: SceneTemplate, layouts: list[Layout], starts: list[int]) -> WorldBatch:
    """Stack B layouts (each with the start index to use) into one batched model."""
    if len(layouts) != len(starts) or not layouts:
        raise ValueError(f"need one start index per layout, got {len(layouts)} and {len(starts)}")
    base = mjx.put_model(template.model, impl="jax")
    per_world = [layout_geoms(template, lay) for lay in layouts]
    stacked = {k: jnp.asarray(np.stack([w[k] for w in per_world])) for k in BATCHED_FIELDS}
    model = base.tree_replace(stacked)
    in_axes = jax.tree.map(lambda _: None, base).tree_replace({k: 0 for k in BATCHED_FIELDS})
    info = WorldInfo(
        target_xyz=jnp.asarray(np.stack([lay.target_pos for lay in layouts])),
        target_active=jnp.ones((len(layouts), len(template.target_ids)), bool),
        start=jnp.asarray(np.stack([lay.start[s] for lay, s in zip(layouts, starts)])),
    )
    return WorldBatch(template, model, in_axes, info)


def select(batch: WorldBatch, index: np.ndarray) -> WorldBatch:
    """The sub-batch of worlds ``index`` (e.g. one world, for batch-equals-single checks)."""
    idx = jnp.asarray(index)
    fields = {k: getattr(batch.model, k)[idx] for k in BATCHED_FIELDS}
    info = jax.tree.map(lambda x: x[idx], batch.info)
    return WorldBatch(batch.template, batch.model.tree_replace(fields), batch.in_axes, info)


def world_model(batch: WorldBatch, index: int) -> mjx.Model:
    """The unbatched mjx.Model of one world of the batch."""
    return batch.model.tree_replace({k: getattr(batch.model, k)[index] for k in BATCHED_FIELDS})


def world_mj_model(template: SceneTemplate, layout: Layout) -> mujoco.MjModel:
    """A C MuJoCo model of one world (for the viewer, mj_ray cross-checks and figures)."""
    model = copy.copy(template.model)
    for k, v in layout_geoms(template, layout).items():
        getattr(model, k)[:] = v
    return model
