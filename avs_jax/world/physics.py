"""Acting in MJX physics: a turn-then-drive controller on the robot's velocity actuators.

An action (Δφ, ℓ) turns in place towards φ + Δφ at up to ω_max, then drives forward ℓ with
speeds in [v_min, v_max] ramped by the acceleration limit, holding the heading. Contacts
stop the robot; the action ends when reached, when the robot stalls for 0.5 s against an
obstacle, or after the timeout (``Static.physics_steps_per_action`` steps).
"""

from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp
from mujoco import mjx

from avs_jax.config import Params, Static

TURN_TOLERANCE_RAD = 0.02
POSITION_TOLERANCE_M = 0.01
TURN_GAIN = 3.0
STALL_S = 0.5


class Motion(NamedTuple):
    """What one action did: elapsed simulated seconds, path length (m), whether it stalled."""

    elapsed_s: jax.Array
    path_m: jax.Array
    stalled: jax.Array


def pose_of(data: mjx.Data) -> jax.Array:
    """(3,) float32 robot pose (x, y, φ) from the planar joints."""
    return data.qpos[:3]


def place_robot(model: mjx.Model, data: mjx.Data, pose: jax.Array) -> mjx.Data:
    """Data with the robot at (3,) ``pose``, at rest, kinematics up to date."""
    data = data.replace(
        qpos=data.qpos.at[:3].set(pose),
        qvel=jnp.zeros_like(data.qvel),
        ctrl=jnp.zeros_like(data.ctrl),
    )
    return mjx.forward(model, data)


def execute_action(
    model: mjx.Model,
    data: mjx.Data,
    action: jax.Array,
    active: jax.Array,
    params: Params,
    static: Static,
) -> tuple[mjx.Data, Motion]:
    """Execute one (2,) action (Δφ, ℓ) in physics; an inactive world takes no step.

    Returns the new data (robot at rest) and the :class:`Motion`.
    """
    dt = static.timestep_s
    start_xy = data.qpos[:2]
    heading_goal = data.qpos[2] + action[0]
    length = action[1]

    def control(d, v_cmd, turned):
        err = heading_goal - d.qpos[2]
        turned = turned | (jnp.abs(err) < TURN_TOLERANCE_RAD)
        omega = jnp.clip(TURN_GAIN * err, -params.omega_max, params.omega_max)
        remaining = length - jnp.linalg.norm(d.qpos[:2] - start_xy)
        v_goal = jnp.clip(
            jnp.sqrt(2 * params.accel_max * jnp.maximum(remaining, 0.0)), params.v_min, params.v_max
        )
        v_goal = jnp.where(turned & (remaining > POSITION_TOLERANCE_M), v_goal, 0.0)
        dv = params.accel_max * dt
        v_cmd = jnp.clip(v_goal, v_cmd - dv, v_cmd + dv)
        phi = d.qpos[2]
        ctrl = jnp.stack([v_cmd * jnp.cos(phi), v_cmd * jnp.sin(phi), omega])
        return ctrl, v_cmd, turned, remaining

    def cond(carry):
        step, done = carry[1], carry[-1]
        return (step < static.physics_steps_per_action) & ~done

    def body(carry):
        d, step, v_cmd, turned, stall, path, _ = carry
        ctrl, v_cmd, turned, _ = control(d, v_cmd, turned)
        xy = d.qpos[:2]
        d = mjx.step(model, d.replace(ctrl=ctrl))
        path = path + jnp.linalg.norm(d.qpos[:2] - xy)
        speed = jnp.linalg.norm(d.qvel[:2])
        pushing = turned & (v_cmd > 0.05) & (speed < 0.25 * v_cmd)
        stall = jnp.where(pushing, stall + dt, 0.0)
        remaining = length - jnp.linalg.norm(d.qpos[:2] - start_xy)
        turned_now = turned | (jnp.abs(heading_goal - d.qpos[2]) < TURN_TOLERANCE_RAD)
        done = (turned_now & (remaining <= POSITION_TOLERANCE_M)) | (stall >= STALL_S)
        return d, step + 1, v_cmd, turned, stall, path, done

    zero = jnp.zeros((), jnp.float32)
    init = (data, jnp.int32(0), zero, jnp.asarray(False), zero, zero, ~active)
    d, steps, _, _, stall, path, _ = jax.lax.while_loop(cond, body, init)
    d = d.replace(qvel=jnp.zeros_like(d.qvel), ctrl=jnp.zeros_like(d.ctrl))
    d = mjx.forward(model, d)
    return d, Motion(steps.astype(jnp.float32) * dt, path, stall >= STALL_S)
