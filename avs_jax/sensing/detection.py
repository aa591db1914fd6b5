"""Ground-truth detection (the paper's "recognition algorithm").

A target counts as detected at an observation when (a) at least ``min_target_pixels`` of
its pixels are visible in the segmentation image, (b) its distance from the camera is in
[d_min, d_max], and (c) a Bernoulli draw with probability p_dmax · D · A succeeds (or
always, with deterministic detection). The draw's angle model A is the robot's own
(``sensor.angle_peak_one``) unless ``detection.angle_peak`` fixes it, so that the world's
detector can differ from the robot's model of it.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp

from avs_jax.config import Params, Static
from avs_jax.sensing.model import detection_probability, peak_one_of


def target_pixels(geom: jax.Array, geom_target: jax.Array, n_targets: int) -> jax.Array:
    """(T,) int32 visible pixel count per target from an (H, W) int32 geom-id image."""
    owner = jnp.where(geom >= 0, geom_target[jnp.maximum(geom, 0)], -1)
    return jnp.sum(owner.reshape(-1, 1) == jnp.arange(n_targets), axis=0).astype(jnp.int32)


def draw_peak_one(static: Static) -> bool:
    """Whether the ground-truth draw uses the peak-1 angle model (``detection.angle_peak``)."""
    return peak_one_of(static.detection_angle_peak, static.angle_peak_one)


def detect(
    key: jax.Array,
    pose: jax.Array,
    geom: jax.Array,
    geom_target: jax.Array,
    target_xyz: jax.Array,
    target_active: jax.Array,
    params: Params,
    static: Static,
) -> tuple[jax.Array, jax.Array]:
    """Which targets are detected now.

    Args:
      pose: (3,) camera state; geom: (H, W) int32; geom_target: (ngeom,) int32;
      target_xyz: (T, 3); target_active: (T,) bool.
    Returns:
      ((T,) bool detected, (T,) int32 visible pixels).
    """
    n_targets = target_xyz.shape[0]
    pixels = target_pixels(geom, geom_target, n_targets)
    d = jnp.linalg.norm(target_xyz[:, :2] - pose[:2], axis=-1)
    in_range = (d >= params.d_min) & (d <= params.d_max)
    visible = pixels >= params.min_target_pixels
    if static.stochastic_detection:
        p = detection_probability(
            pose,
            target_xyz[:, :2],
            params.sigma,
            params.d_max,
            params.d_min,
            params.alpha,
            params.beta,
            params.p_dmax,
            draw_peak_one(static),
        )
        draw = jax.random.uniform(key, (n_targets,)) < p
    else:
        draw = jnp.ones((n_targets,), bool)
    return visible & in_range & draw & target_active, pixels
