"""Top-down templates: the target's colour histogram, rendered from the target model.

The target is rendered alone (every other slot parked) by our own
ray-cast camera from four sides at several distances; its pixels (by segmentation) form the
template. Far views matter: distance attenuation and pixel mixing desaturate a small far
target, and with 64 bins per C1C2C3 channel that moves its colour by several bins.
"""

from __future__ import annotations

import dataclasses
import functools

import jax
import jax.numpy as jnp
import numpy as np
from mujoco import mjx

from avs_jax.attention.backprojection import template_histogram
from avs_jax.config import Static
from avs_jax.sensing.culling import renderer
from avs_jax.world.batch import make_batch, world_model
from avs_jax.world.layout import Layout, world_corners
from avs_jax.world.physics import place_robot
from avs_jax.world.scene import SceneTemplate

VIEW_DISTANCES_M = (1.2, 2.5, 4.0, 6.0, 8.0, 11.0, 15.0, 20.0)
HEADINGS = 4
TEMPLATE_WIDTH, TEMPLATE_HEIGHT = 320, 240


@functools.partial(jax.jit, static_argnums=(2, 3, 4))
def _shoot(model, pose: jax.Array, static: Static, floor_id: int, robot_body: int):
    """One image of a world (the model is an argument, so every world of a template shares
    one compile)."""
    data = place_robot(model, mjx.make_data(model), pose)
    return renderer(static)(model, data, pose, static, floor_id, robot_body)


def render_target(
    template: SceneTemplate, layout: Layout, static: Static, target: int = 0, label: str = ""
) -> tuple[np.ndarray, np.ndarray]:
    """Images of target ``target`` alone, standing on the floor at the map's centre, from
    ``HEADINGS`` sides at each of ``VIEW_DISTANCES_M``.

    Returns ((V, H, W, 3) uint8 images, (V, H, W) bool masks of the target's parts whose
    label is ``target<t>/<label>``, or of all its parts if ``label`` is '').
    """
    at = np.array([10.0, 10.0, -_lowest(layout, target)], np.float32)
    alone = layout.with_only_target(target, at)
    model = world_model(make_batch(template, [alone], [0]), 0)
    wanted = f"target{target}/{label}" if label else f"target{target}"
    parts = template.slot_ids[[str(s).startswith(wanted) for s in layout.label]]
    # a fixed, fine camera, so that far views still cover the target with pixels
    static = dataclasses.replace(static, image_width=TEMPLATE_WIDTH, image_height=TEMPLATE_HEIGHT)
    angle, dist = np.meshgrid(2 * np.pi * np.arange(HEADINGS) / HEADINGS, VIEW_DISTANCES_M)
    angle, dist = angle.ravel(), dist.ravel()
    poses = np.stack([10.0 - dist * np.cos(angle), 10.0 - dist * np.sin(angle), angle], axis=1)

    images, masks = [], []
    for pose in jnp.asarray(poses, jnp.float32):
        obs = _shoot(model, pose, static, template.floor_id, template.robot_body)
        images.append(np.asarray(obs.rgb))
        masks.append(np.isin(np.asarray(obs.geom), parts))
    return np.stack(images), np.stack(masks)


def _lowest(layout: Layout, target: int) -> float:
    """Height of target ``target``'s lowest point relative to its centre (<= 0)."""
    mine = np.nonzero(layout.geom_target == target)[0]
    low = min(
        np.min(
            world_corners(
                str(layout.geom_type[i]),
                layout.geom_pos[i],
                layout.geom_quat[i],
                layout.geom_size[i],
            )[:, 2]
        )
        for i in mine
    )
    return float(low - layout.target_pos[target, 2])


def target_histogram(
    template: SceneTemplate, layout: Layout, static: Static, target: int = 0, label: str = ""
) -> jax.Array:
    """(bins, bins, bins) float32 C1C2C3 histogram of a target (or its parts labelled
    ``label``), rendered alone."""
    images, masks = render_target(template, layout, static, target, label)
    w = images.shape[2]
    mosaic = images.reshape(-1, w, 3)
    return template_histogram(mosaic, masks.reshape(-1, w), static.bp_bins, static.bp_chromaticity)
