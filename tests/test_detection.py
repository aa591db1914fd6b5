"""Ground-truth detection: the Bernoulli draw of each target against a numpy float64
p_dmax · D · A, with the draw's angle model the robot's own or fixed by
``detection.angle_peak``."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from avs_jax.config import load_config, params_of, static_of
from avs_jax.sensing.detection import detect, draw_peak_one

from .conftest import ANGLE_PEAK_PAIRINGS, reference_non_detection

KEYS = 400
POSE = np.array([1.0, 2.0, 0.3], np.float32)
# three targets in view (in range, within the field of view) and one behind the camera
TARGETS = np.array(
    [[2.5, 2.4, 0.5], [3.0, 3.0, 0.5], [1.8, 3.3, 0.5], [-0.5, 1.0, 0.5]], np.float32
)
H, W = 6, 8


def segmentation() -> tuple[np.ndarray, np.ndarray]:
    """A geom-id image that shows every target with 12 pixels, and each geom's target."""
    geom = np.full((H, W), -1, np.int32)
    geom[:, :2] = 0
    geom[:, 2:4] = 1
    geom[:, 4:6] = 2
    geom[:, 6:] = 3
    return geom, np.arange(4, dtype=np.int32)


def p_reference(cfg, peak_one: bool) -> np.ndarray:
    """p_dmax · D · A per target in float64, 0 outside [d_min, d_max]."""
    s = cfg.sensor
    points, pose = TARGETS[:, :2].astype(np.float64), POSE.astype(np.float64)
    p = 1.0 - reference_non_detection(
        pose, points, peak_one, s.sigma, s.d_max_m, s.d_min_m, s.alpha_rad, s.beta, s.p_dmax
    )
    d = np.hypot(points[:, 0] - pose[0], points[:, 1] - pose[1])
    return np.where(d <= s.d_max_m, p, 0.0)


def detection_rates(cfg) -> tuple[np.ndarray, np.ndarray]:
    """The draws of KEYS keys (KEYS, 4) bool, and the uniforms they were drawn from."""
    static, params = static_of(cfg), params_of(cfg)
    geom, geom_target = (jnp.asarray(a) for a in segmentation())
    keys = jax.random.split(jax.random.PRNGKey(7), KEYS)
    active = jnp.ones(4, bool)

    def one(key):
        found, _ = detect(key, POSE, geom, geom_target, TARGETS, active, params, static)
        return found

    found = np.asarray(jax.jit(jax.vmap(one))(keys))
    uniforms = np.asarray(jax.vmap(lambda k: jax.random.uniform(k, (4,)))(keys))
    return found, uniforms


@pytest.mark.parametrize(
    ("robot_peak_one", "draw", "draw_is_peak_one"),
    ANGLE_PEAK_PAIRINGS,
)
def test_the_draw_follows_its_angle_model(robot_peak_one, draw, draw_is_peak_one):
    cfg = load_config(
        "configs/smoke.toml",
        [
            f"sensor.angle_peak_one={str(robot_peak_one).lower()}",
            f'detection.angle_peak="{draw}"',
            "detection.min_target_pixels=10",
        ],
    )
    assert draw_peak_one(static_of(cfg)) is draw_is_peak_one
    found, uniforms = detection_rates(cfg)
    p = p_reference(cfg, draw_is_peak_one)
    assert p[3] == 0.0 and np.all(p[:3] > 0.1)  # the check below sees both outcomes
    decided = np.abs(uniforms - p) > 1e-5  # away from float32's rounding of p
    assert np.array_equal(found[decided], (uniforms < p)[decided])
    assert decided.mean() > 0.99
    # the two angle models differ by about 2x at the peak, so the rates tell them apart
    other = p_reference(cfg, not draw_is_peak_one)
    assert np.any((uniforms < other) != found)
