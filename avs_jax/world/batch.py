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

from avs_jax.world.layout import SIZE_M, Layout, local_extent
from avs_jax.world.scene import GEOM_TYPE_IDS, SceneTemplate

BATCHED_FIELDS = ("geom_pos", "geom_quat", "geom_size", "geom_rgba", "geom_rbound", "geom_aabb")


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class WorldInfo:
    """Per-world facts the search needs (leading world axis B when batched).

    target_xyz: (T, 3) float32 target centres; target_active: (T,) bool;
    start: (3,) float32 start pose (x, y, φ); template_index: () int32, which top-down
    colour template the world's target has; rooms: (R, 4) float32 the rooms' rectangles
    (x0, y0, x1, y1).
    """

    target_xyz: jax.Array
    target_active: jax.Array
    start: jax.Array
    template_index: jax.Array
    rooms: jax.Array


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
    """Full per-geom arrays (pos, quat, size, rgba, rbound, aabb) of one world, numpy float32."""
    m = template.model
    slots = template.slot_ids
    if len(layout.geom_pos) != len(slots):
        raise ValueError(f"template has {len(slots)} slots, layout {len(layout.geom_pos)} geoms")
    out = {
        "geom_pos": m.geom_pos.astype(np.float32).copy(),
        "geom_quat": m.geom_quat.astype(np.float32).copy(),
        "geom_size": m.geom_size.astype(np.float32).copy(),
        "geom_rgba": m.geom_rgba.astype(np.float32).copy(),
        "geom_rbound": m.geom_rbound.astype(np.float32).copy(),
        "geom_aabb": m.geom_aabb.astype(np.float32).copy(),
    }
    out["geom_pos"][slots] = layout.geom_pos
    out["geom_quat"][slots] = layout.geom_quat
    out["geom_size"][slots] = layout.geom_size
    out["geom_rgba"][slots] = layout.geom_rgba
    names = {int(v): k for k, v in GEOM_TYPE_IDS.items()}
    for i, g in enumerate(slots):
        half = local_extent(names[int(m.geom_type[g])], layout.geom_size[i])
        out["geom_aabb"][g] = np.concatenate([np.zeros(3), half])
        out["geom_rbound"][g] = (
            np.linalg.norm(half) if m.geom_type[g] == GEOM_TYPE_IDS["box"] else (np.max(half))
        )
    return out


def rooms_of(layout: Layout) -> np.ndarray:
    """(R, 4) float32 rooms of a layout (the whole square for one without)."""
    if layout.rooms is None:
        return np.array([[0.0, 0.0, SIZE_M, SIZE_M]], np.float32)
    return np.asarray(layout.rooms, np.float32)


def make_batch(
    template: SceneTemplate,
    layouts: list[Layout],
    starts: list[int],
    template_index: list[int] | None = None,
) -> WorldBatch:
    """Stack B layouts (each with the index of its start pose to use and of its target's
    colour template, default 0) into one batched model."""
    if len(layouts) != len(starts) or not layouts:
        raise ValueError(f"need one start index per layout, got {len(layouts)} and {len(starts)}")
    base = mjx.put_model(template.model, impl="jax")
    per_world = [layout_geoms(template, lay) for lay in layouts]
    stacked = {k: jnp.asarray(np.stack([w[k] for w in per_world])) for k in BATCHED_FIELDS}
    model = base.tree_replace(stacked)
    in_axes = jax.tree.map(lambda _: None, base).tree_replace({k: 0 for k in BATCHED_FIELDS})
    info = WorldInfo(
        target_xyz=jnp.asarray(np.stack([lay.target_pos for lay in layouts])),
        target_active=jnp.asarray(np.stack([lay.target_active for lay in layouts])),
        start=jnp.asarray(np.stack([lay.start[s] for lay, s in zip(layouts, starts)])),
        template_index=jnp.asarray(template_index or [0] * len(layouts), jnp.int32),
        rooms=jnp.asarray(np.stack([rooms_of(lay) for lay in layouts])),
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
