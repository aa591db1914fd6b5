"""The culled camera against the plain mjx.ray render on the shipped reference layouts."""

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from mujoco import mjx

from avs_jax.config import load_config, static_of
from avs_jax.scene_tools import random_poses
from avs_jax.sensing.camera import pixel_directions, render
from avs_jax.sensing.culling import make_tiles, render_culled, render_culled_stats
from avs_jax.world.batch import make_batch, world_model
from avs_jax.world.physics import place_robot

SAME_GEOM_SHARE = 0.999
"""Pixels on a boundary between geoms may go either way in float32."""
RANGE_TOLERANCE_M = 1e-4
RANGE_WITHIN_SHARE = 0.999
"""Share of agreeing pixels whose range is within RANGE_TOLERANCE_M of the plain render."""
RANGE_MAX_M = 1e-3
"""Every agreeing pixel: near-tangent rays on capsules and ellipsoids are ill-conditioned
in float32 (the camera test's tolerance against float64 mj_ray)."""
POSES = 4


def shooter(model, static, tpl, fn):
    """jit(vmap over (P, 3) poses) of a render function on one world."""

    @jax.jit
    @jax.vmap
    def shoot(pose):
        data = place_robot(model, mjx.make_data(model), pose)
        return fn(model, data, pose, static, tpl.floor_id, tpl.robot_body)

    return shoot


@pytest.fixture(scope="module", params=["office", "disaster"])
def world(request):
    from avs_jax.experiments import Runner

    config = load_config(
        "paper.toml", [f"scene.family={request.param}", 'trials.methods=["NOSAL"]']
    )
    runner = Runner(config)
    static = dataclasses.replace(runner.static, image_width=64, image_height=48)
    layout = runner.layout(0, 0, 0)
    model = world_model(make_batch(runner.template, [layout], [0]), 0)
    poses = jnp.asarray(random_poses(layout, POSES, 0.3, 5))
    plain = shooter(model, static, runner.template, render)(poses)
    culled, stats = shooter(model, static, runner.template, render_culled_stats)(poses)
    return dict(
        runner=runner,
        static=static,
        model=model,
        poses=poses,
        plain=plain,
        culled=culled,
        stats=stats,
    )


def test_culled_equals_plain_render(world):
    plain, culled, stats = world["plain"], world["culled"], world["stats"]
    assert np.all(np.asarray(stats.overflow) == 0)
    geom_a, geom_b = np.asarray(plain.geom), np.asarray(culled.geom)
    same = geom_a == geom_b
    assert same.mean() >= SAME_GEOM_SHARE, f"only {same.mean():.5f} of geom ids agree"
    hit = same & (geom_a >= 0)
    err = np.abs(np.asarray(plain.range_m)[hit] - np.asarray(culled.range_m)[hit])
    assert np.mean(err <= RANGE_TOLERANCE_M) >= RANGE_WITHIN_SHARE
    assert err.max() <= RANGE_MAX_M
    assert np.all(np.isinf(np.asarray(culled.range_m)[same & (geom_a < 0)]))
    assert np.mean(np.asarray(plain.rgb) == np.asarray(culled.rgb)) >= SAME_GEOM_SHARE
    pts = np.abs(np.asarray(plain.points) - np.asarray(culled.points))[hit]
    assert pts.max() <= RANGE_MAX_M
    assert culled.rgb.dtype == jnp.uint8 and culled.geom.dtype == jnp.int32


def test_small_quotas_are_flagged_where_they_change_pixels(world):
    static = dataclasses.replace(
        world["static"], quota_box=3, quota_ellipsoid=1, quota_capsule=1, quota_sphere=1
    )
    tpl = world["runner"].template
    obs, stats = shooter(world["model"], static, tpl, render_culled_stats)(world["poses"])
    assert np.all(np.asarray(stats.crowded) > 0)
    tiles = make_tiles(static)
    tile_of_pixel = tiles.slot_of_pixel // tiles.pixels.shape[1]
    wrong = (np.asarray(obs.geom) != np.asarray(world["plain"].geom)).reshape(POSES, -1)
    assert wrong.any(), "quotas this small should drop some hits"
    unsure = np.asarray(stats.unsure)[:, tile_of_pixel]  # (poses, H·W)
    assert not np.any(wrong & ~unsure), "a changed pixel lies in a tile not flagged"
    assert np.array_equal(np.asarray(stats.overflow), np.asarray(stats.unsure).sum(axis=1))


def test_tiles_cover_every_pixel_once_and_bound_its_ray(world):
    static = dataclasses.replace(world["static"], image_width=61, image_height=47)
    tiles = make_tiles(static)
    flat = tiles.pixels.reshape(-1)
    assert np.array_equal(np.sort(flat[tiles.slot_of_pixel]), np.arange(61 * 47))
    assert np.array_equal(flat[tiles.slot_of_pixel], np.arange(61 * 47))
    dirs = pixel_directions(static)
    tile = tiles.slot_of_pixel // tiles.pixels.shape[1]
    inside = np.einsum("pki,pi->pk", tiles.planes[tile], dirs)
    assert inside.min() >= -1e-6


def test_a_batch_of_worlds_equals_single_calls(world):
    runner, static = world["runner"], world["static"]
    tpl = runner.template
    layouts = [runner.layout(i, 0, 0) for i in range(3)]
    batch = make_batch(tpl, layouts, [0, 0, 0])
    poses = jnp.asarray(
        np.stack([random_poses(lay, 1, 0.3, 9, i)[0] for i, lay in enumerate(layouts)])
    )

    def one(model, pose):
        data = place_robot(model, mjx.make_data(model), pose)
        return render_culled(model, data, pose, static, tpl.floor_id, tpl.robot_body)

    both = jax.jit(jax.vmap(one, in_axes=(batch.in_axes, 0)))(batch.model, poses)
    single = jax.jit(one)
    for i in range(3):
        obs = single(world_model(batch, i), poses[i])
        assert np.array_equal(np.asarray(both.geom[i]), np.asarray(obs.geom))
        np.testing.assert_allclose(both.range_m[i], obs.range_m, atol=RANGE_TOLERANCE_M)


def test_culling_is_on_by_default_and_can_be_switched_off():
    assert static_of(load_config("paper.toml")).camera_culling
    off = static_of(load_config("paper.toml", ["camera.culling=false", "camera.quota_box=8"]))
    assert not off.camera_culling and off.cull_quotas[0] == 8
