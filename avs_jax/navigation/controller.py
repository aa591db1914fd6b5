"""Acting with the navigation stack: drive to a goal pose in MJX physics.

An action is a goal pose (x, y, φ). It runs in segments of ``nav.replan_s``: each segment
takes a laser scan, folds it into the navigation map, inflates the map, snaps the goal to
the nearest free cell if it lies in an obstacle, and computes the cost-to-go field; then
the controller follows the field's descent for the segment's physics steps: it heads for a
carrot ``nav.lookahead_m`` down the field (the goal itself once nearer than that), turning
in place while the heading error is large, within the robot's speed, turn-rate and
acceleration limits, and at the goal turns to φ. MJX physics executes every step and its
contacts are ground truth. The action ends at the goal pose, when the goal is unreachable
on the map as known at a segment's start (the robot may have driven towards it until the
map showed otherwise), on a stall (0.5 s pushing without moving; with ``nav.bumper`` cells
ahead, or those where probes touch what stopped it, are then pinned occupied in the map), or
at a timeout of ``robot.action_timeout_s`` plus ``nav.timeout_s_per_m`` per metre of the
first field's path.
"""

from __future__ import annotations

from typing import NamedTuple

import jax
import jax.numpy as jnp
import numpy as np
from mujoco import mjx

from avs_jax.config import Params, Static
from avs_jax.navigation.costmap import cell_of, inflate, mark_bump, mark_contact, update_map
from avs_jax.navigation.field import cost_to_go, descend, snap_goal
from avs_jax.navigation.scan import Scan, contact_probe, laser_scan

TURN_GAIN = 3.0
TURN_TOLERANCE_RAD = 0.02
TURN_IN_PLACE_RAD = np.pi / 4
"""Heading errors above this turn the robot in place; below, speed falls linearly with it."""
STALL_S = 0.5
HARD_TIMEOUT_S = 600.0
"""No action runs longer than this, whatever its path."""
TRAIL_POINTS = 48
TRAIL_EVERY = 5
"""The driven path is sampled every 5 physics steps into 48 points (later samples of a
longer action overwrite the last point, which ends as the final position)."""


class NavMotion(NamedTuple):
    """What one navigated action did (scalars): elapsed_s, path_m (driven), stalled,
    unreachable (no path to the goal; the robot did not move), reached (at the goal pose),
    sweeps (relaxation sweeps of the action's fields, summed), segments, and trail:
    (:data:`TRAIL_POINTS`, 2) float32 positions along the driven path."""

    elapsed_s: jax.Array
    path_m: jax.Array
    stalled: jax.Array
    unreachable: jax.Array
    reached: jax.Array
    sweeps: jax.Array
    segments: jax.Array
    trail: jax.Array


def wrap(a: jax.Array) -> jax.Array:
    """Angles wrapped to [-π, π)."""
    return (a + jnp.pi) % (2 * jnp.pi) - jnp.pi


def scan_and_map(
    model: mjx.Model,
    data: mjx.Data,
    log_odds: jax.Array,
    geoms: tuple,
    static: Static,
) -> tuple[jax.Array, Scan]:
    """Scan from the robot's pose in ``data`` and fold it into the (S, S) log-odds."""
    pose = data.qpos[:3]
    scan = laser_scan(model, data, pose, geoms, static)
    return update_map(log_odds, scan, pose, static), scan


class _Segment(NamedTuple):
    data: mjx.Data
    log_odds: jax.Array
    elapsed: jax.Array
    timeout: jax.Array
    path: jax.Array
    v_cmd: jax.Array
    stall: jax.Array
    at_goal: jax.Array
    finished: jax.Array
    stalled: jax.Array
    unreachable: jax.Array
    reached: jax.Array
    sweeps: jax.Array
    segments: jax.Array
    steps: jax.Array
    trail: jax.Array


def navigate(
    model: mjx.Model,
    data: mjx.Data,
    log_odds: jax.Array,
    goal: jax.Array,
    active: jax.Array,
    geoms: tuple,
    params: Params,
    static: Static,
) -> tuple[mjx.Data, jax.Array, NavMotion]:
    """Drive to the (3,) float32 ``goal`` pose (x, y, φ); an inactive world takes no step.

    Args:
      log_odds: (S, S) float32 navigation map, updated by every segment's scan.
      geoms: the laser's collision geoms (:func:`avs_jax.navigation.scan.collision_geoms`).
    Returns:
      (data with the robot at rest, the updated log-odds, :class:`NavMotion`).
    """
    dt = static.timestep_s

    def bump(d: mjx.Data, log_odds: jax.Array) -> jax.Array:
        pose = d.qpos[:3]
        if static.nav_bumper_marks == "arc":
            return mark_bump(log_odds, pose, params, static)
        reach = params.robot_radius + static.nav_cell_m
        points, hit = contact_probe(model, d, pose, geoms, reach, static)
        return mark_contact(log_odds, pose, points, hit, params, static)

    def segment(c: _Segment) -> _Segment:
        log_odds, _ = scan_and_map(model, c.data, c.log_odds, geoms, static)
        costmap = inflate(log_odds, params, static)
        goal_cell, goal_xy, any_free = snap_goal(goal[:2], costmap, static)
        robot_cell, _ = cell_of(c.data.qpos[:2], static)
        field = cost_to_go(costmap, goal_cell, robot_cell, params, static)
        unreachable = ~any_free | ~field.reachable
        first = c.segments == 0
        path_estimate = jnp.where(field.reachable, field.values[robot_cell[0], robot_cell[1]], 0.0)
        timeout = jnp.where(
            first,
            jnp.minimum(
                params.action_timeout + params.nav_timeout_per_m * path_estimate, HARD_TIMEOUT_S
            ),
            c.timeout,
        )
        blocked = unreachable

        def step(s):
            d, n, elapsed, path, v_cmd, stall, at_goal, done, stalled, total, trail = s
            xy, phi = d.qpos[:2], d.qpos[2]
            to_goal = goal_xy - xy
            dist = jnp.linalg.norm(to_goal)
            at_goal = at_goal | (dist <= params.nav_goal_tolerance)
            cell, _ = cell_of(xy, static)
            carrot_cell = descend(field.values, cell, static.nav_lookahead_cells)
            carrot = (carrot_cell[::-1].astype(jnp.float32) + 0.5) * static.nav_cell_m
            near = (dist <= static.nav_lookahead_cells * static.nav_cell_m) | jnp.all(
                carrot_cell == field.goal
            )
            aim = jnp.where(near, goal_xy, carrot)
            heading = jnp.arctan2(aim[1] - xy[1], aim[0] - xy[0])
            err = wrap(jnp.where(at_goal, goal[2], heading) - phi)
            omega = jnp.clip(TURN_GAIN * err, -params.omega_max, params.omega_max)
            brake = jnp.sqrt(
                2 * params.accel_max * jnp.maximum(dist - 0.5 * params.nav_goal_tolerance, 0.0)
            )
            align = jnp.clip(1.0 - jnp.abs(err) / TURN_IN_PLACE_RAD, 0.0, 1.0)
            v_goal = jnp.clip(jnp.minimum(params.v_max * align, brake), params.v_min, params.v_max)
            v_goal = jnp.where(at_goal | (align <= 0), 0.0, v_goal)
            dv = params.accel_max * dt
            v_cmd = jnp.clip(v_goal, v_cmd - dv, v_cmd + dv)
            ctrl = jnp.stack([v_cmd * jnp.cos(phi), v_cmd * jnp.sin(phi), omega])
            d = mjx.step(model, d.replace(ctrl=ctrl))
            path = path + jnp.linalg.norm(d.qpos[:2] - xy)
            speed = jnp.linalg.norm(d.qvel[:2])
            pushing = (v_cmd > 0.05) & (speed < 0.25 * v_cmd)
            stall = jnp.where(pushing, stall + dt, 0.0)
            stalled = stall >= STALL_S
            turned = at_goal & (jnp.abs(wrap(goal[2] - d.qpos[2])) < TURN_TOLERANCE_RAD)
            done = turned | stalled
            slot = jnp.minimum((total + 1) // TRAIL_EVERY, TRAIL_POINTS - 1)
            trail = jnp.where((total + 1) % TRAIL_EVERY == 0, trail.at[slot].set(d.qpos[:2]), trail)
            return (
                d,
                n + 1,
                elapsed + dt,
                path,
                v_cmd,
                stall,
                at_goal,
                done,
                stalled,
                total + 1,
                trail,
            )

        def step_cond(s):
            n, elapsed, done = s[1], s[2], s[7]
            return (n < static.nav_replan_steps) & (elapsed < timeout) & ~done

        init = (
            c.data,
            jnp.int32(0),
            c.elapsed,
            c.path,
            c.v_cmd,
            c.stall,
            c.at_goal,
            blocked,
            jnp.asarray(False),
            c.steps,
            c.trail,
        )
        d, _, elapsed, path, v_cmd, stall, at_goal, done, stalled, total, trail = (
            jax.lax.while_loop(step_cond, step, init)
        )
        reached = done & ~stalled & ~blocked
        if static.nav_bumper:
            log_odds = jnp.where(stalled, bump(d, log_odds), log_odds)
        return _Segment(
            data=d,
            log_odds=log_odds,
            elapsed=elapsed,
            timeout=timeout,
            path=path,
            v_cmd=v_cmd,
            stall=stall,
            at_goal=at_goal,
            finished=done | (elapsed >= timeout),
            stalled=stalled,
            unreachable=c.unreachable | blocked,
            reached=reached,
            sweeps=c.sweeps + field.sweeps,
            segments=c.segments + 1,
            steps=total,
            trail=trail,
        )

    zero = jnp.zeros((), jnp.float32)
    no = jnp.asarray(False)
    init = _Segment(
        data,
        log_odds,
        zero,
        jnp.float32(HARD_TIMEOUT_S),
        zero,
        zero,
        zero,
        no,
        ~active,
        no,
        no,
        no,
        jnp.int32(0),
        jnp.int32(0),
        jnp.int32(0),
        jnp.broadcast_to(data.qpos[:2], (TRAIL_POINTS, 2)),
    )
    out = jax.lax.while_loop(lambda c: ~c.finished, segment, init)
    last = jnp.minimum(out.steps // TRAIL_EVERY, TRAIL_POINTS - 1)
    trail = jnp.where(jnp.arange(TRAIL_POINTS)[:, None] >= last, out.data.qpos[:2], out.trail)
    d = out.data.replace(qvel=jnp.zeros_like(out.data.qvel), ctrl=jnp.zeros_like(out.data.ctrl))
    d = mjx.forward(model, d)
    return (
        d,
        out.log_odds,
        NavMotion(
            out.elapsed,
            out.path,
            out.stalled,
            out.unreachable,
            out.reached,
            out.sweeps,
            out.segments,
            trail,
        ),
    )
