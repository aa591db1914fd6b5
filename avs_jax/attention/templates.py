"""Top-down templates: the target's colour histogram, rendered from the target model.

The target is rendered alone (furniture and distractors moved out of the room) by our own
ray-cast camera from a few views around it; its pixels (by segmentation) form the template.
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
from mujoco import mjx

from avs_jax.attention.backprojection import template_histogram
from avs_jax.config import Static
from avs_jax.sensing.camera import render
from avs_jax.world.batch import make_batch, world_model
from avs_jax.world.physics import place_robot
from avs_jax.world.room import Layout
from avs_jax.world.scene import SceneTemplate

VIEW_DISTANCE_M = 1.2
VIEWS = 4


def render_target(
    template: SceneTemplate, layout: Layout, static: Static
) -> tuple[np.ndarray, np.ndarray]:
    """Images of target 0 alone from ``VIEWS`` headings around it.

    Returns ((V, H, W, 3) uint8 images, (V, H, W) bool target masks).
    """
    far = np.full_like(layout.furniture_pos, -50.0)
    dfar = np.full_like(layout.distractor_pos, -60.0)
    alone = dataclasses.replace(layout, furniture_pos=far, distractor_pos=dfar)
    target = alone.target_pos.copy()
    target[:, :2] = 10.0
    target[:, 2] = alone.target_size[:, 2]
    alone = dataclasses.replace(alone, target_pos=target)
    model = world_model(make_batch(template, [alone], [0]), 0)
    angles = 2 * np.pi * np.arange(VIEWS) / VIEWS
    poses = np.stack(
        [10.0 - VIEW_DISTANCE_M * np.cos(angles), 10.0 - VIEW_DISTANCE_M * np.sin(angles), angles],
        axis=1,
    )

    @jax.jit
    def shoot(pose):
        data = place_robot(model, mjx.make_data(model), pose)
        return render(model, data, pose, static, template.floor_id, template.robot_body)

    images, masks = [], []
    for pose in jnp.asarray(poses, jnp.float32):
        obs = shoot(pose)
        images.append(np.asarray(obs.rgb))
        masks.append(np.isin(np.asarray(obs.geom), template.target_ids[:1]))
    return np.stack(images), np.stack(masks)


def target_histogram(template: SceneTemplate, layout: Layout, static: Static) -> jax.Array:
    """(bins, bins, bins) float32 C1C2C3 histogram of target 0, rendered alone."""
    images, masks = render_target(template, layout, static)
    w = images.shape[2]
    mosaic = images.reshape(-1, w, 3)
    return template_histogram(mosaic, masks.reshape(-1, w), static.bp_bins, static.bp_chromaticity)
