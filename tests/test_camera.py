"""The ray-cast camera against C MuJoCo's mj_ray on the same rays."""

import dataclasses

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from avs_jax.sensing.camera import camera_frame, pixel_directions, render, surface_normals
from avs_jax.world.batch import make_batch, world_mj_model, world_model
from avs_jax.world.physics import place_robot

DEPTH_TOLERANCE_M = 1e-3
"""float32 mjx.ray vs float64 mj_ray distance, on pixels where both hit the same geom."""
SAME_GEOM_SHARE = 0.995
"""Pixels on a boundary between geoms may go either way in float32."""


@pytest.fixture(scope="module")
def scene(runner):
    static = dataclasses.replace(runner.static, image_width=64, image_height=48)
    layout = runner.layout(0, 0, 0)
    batch = make_batch(runner.template, [layout], [0])
    model = world_model(batch, 0)
    tpl = runner.template

    @jax.jit
    def shoot(pose):
        data = place_robot(model, mujoco.mjx.make_data(model), pose)
        return render(model, data, pose, static, tpl.floor_id, tpl.robot_body)

    return static, layout, shoot, world_mj_model(tpl, layout), model


def c_rays(c_model, static, pose, robot_body):
    data = mujoco.MjData(c_model)
    data.qpos[:3] = pose
    mujoco.mj_forward(c_model, data)
    origin, rot = camera_frame(jnp.asarray(pose, jnp.float32), static.camera_height_m)
    dirs = pixel_directions(static) @ np.asarray(rot).T
    dist, geom, normal = [], [], []
    gid, n = np.zeros(1, np.int32), np.zeros(3)
    for v in dirs.astype(np.float64):
        dist.append(
            mujoco.mj_ray(
                c_model, data, np.asarray(origin, np.float64), v, None, True, robot_body, gid, n
            )
        )
        geom.append(gid[0])
        normal.append(n.copy())
    return np.array(dist), np.array(geom), np.array(normal)


def test_depth_and_geom_ids_equal_mj_ray(scene, runner):
    static, layout, shoot, c_model, _ = scene
    rng = np.random.default_rng(0)
    target = layout.target_pos[0]
    poses = [np.array([target[0] - 2.0, target[1] - 0.2, 0.1])]
    poses += [np.array([*rng.uniform(1.5, 18.5, 2), rng.uniform(-np.pi, np.pi)]) for _ in range(3)]
    for pose in poses:
        obs = shoot(jnp.asarray(pose, jnp.float32))
        dist, geom, _ = c_rays(c_model, static, pose, runner.template.robot_body)
        got_geom = np.asarray(obs.geom).ravel()
        got_dist = np.asarray(obs.range_m).ravel()
        same = got_geom == geom
        assert same.mean() >= SAME_GEOM_SHARE, f"only {same.mean():.4f} of geom ids agree"
        hit = same & (geom >= 0)
        assert np.max(np.abs(got_dist[hit] - dist[hit])) <= DEPTH_TOLERANCE_M
        assert np.all(np.isinf(got_dist[same & (geom < 0)]))


def test_shading_normals_match_mj_ray_normals(scene, runner):
    static, layout, shoot, c_model, model = scene
    pose = np.array([layout.target_pos[0][0] - 2.5, layout.target_pos[0][1], 0.0])
    obs = shoot(jnp.asarray(pose, jnp.float32))
    _, geom, normal = c_rays(c_model, static, pose, runner.template.robot_body)
    hit = (np.asarray(obs.geom).ravel() == geom) & (geom >= 0)
    data = place_robot(model, mujoco.mjx.make_data(model), jnp.asarray(pose, jnp.float32))
    ours = np.asarray(surface_normals(model, data, obs.geom.ravel(), obs.points.reshape(-1, 3)))
    agree = np.sum(ours[hit] * normal[hit], axis=1) > 0.999
    assert agree.mean() >= 0.99


def test_a_visible_target_has_pixels_and_the_image_has_texture(scene, runner):
    static, layout, shoot, _, _ = scene
    target = layout.target_pos[0]
    obs = shoot(jnp.asarray([target[0] - 1.5, target[1], 0.0], jnp.float32))
    seg = np.asarray(obs.geom)
    assert np.sum(seg == runner.template.target_ids[0]) >= 20
    rgb = np.asarray(obs.rgb)
    assert rgb.dtype == np.uint8 and rgb.shape == (48, 64, 3)
    floor = seg == runner.template.floor_id
    assert floor.any() and np.std(rgb[floor].astype(float).mean(axis=1)) > 2.0
