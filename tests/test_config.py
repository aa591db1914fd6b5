"""Config loading, overrides and validation: every bad value fails before any compile."""

import math

import jax
import pytest

from avs_jax.config import (
    Config,
    ConfigError,
    dump_toml,
    from_dict,
    load_config,
    params_of,
    parse_override,
    static_of,
)
from avs_jax.world import room
from avs_jax.world.scene import build_template


def test_paper_toml_holds_the_paper_table():
    c = load_config("paper.toml")
    assert (c.grid.size_m, c.grid.cell_m) == (20.0, 1.0)
    assert (c.sensor.sigma, c.sensor.d_max_m) == (0.4, 3.0)
    assert (c.sensor.beta, c.sensor.alpha_rad, c.camera.fov_deg) == (100.0, 1.0, 110.0)
    assert (c.sensor.p_dmax, c.sensor.d_min_m) == (0.9, 0.4)
    assert (c.planner.horizon, c.planner.execute) == (3, 2)
    assert (c.robot.v_min_mps, c.robot.v_max_mps, c.robot.omega_max_dps) == (0.1, 0.7, 45.0)
    assert c.robot.accel_max_mps2 == 2.5
    assert c.belief.prior_sigma_m == 3.5


def test_overrides_and_round_trip():
    c = load_config("smoke.toml", ["sensor.sigma=0.5", "trials.methods=['PRIOR']"])
    assert c.sensor.sigma == 0.5 and c.trials.methods == ("PRIOR",)
    assert c.camera.width == 48  # from smoke.toml over its base paper.toml
    assert from_dict(__import__("tomllib").loads(dump_toml(c))) == c
    assert parse_override("planner.optimizer=sgd") == ("planner", "optimizer", "sgd")


def test_static_is_hashable_and_params_are_a_pytree():
    c = Config()
    s = static_of(c)
    assert hash(s) == hash(static_of(c)) and s.grid_side == 20
    p = params_of(c)
    leaves = jax.tree.leaves(p)
    assert all(x.dtype == "float32" and x.shape == () for x in leaves)
    assert math.isclose(float(p.turn_max), math.pi, rel_tol=1e-6)


@pytest.mark.parametrize(
    "override, match",
    [
        ("sensor.sigmaa=1", r"unknown config key 'sensor.sigmaa'.*allowed in \[sensor\]"),
        ("sensr.sigma=1", r"unknown config section 'sensr'"),
        ("sensor.p_dmax=1.5", r"sensor.p_dmax = 1.5 is not allowed: must be <= 1.0"),
        ("sensor.p_dmax=-0.1", r"sensor.p_dmax = -0.1 is not allowed: must be >= 0.0"),
        ("belief.epsilon=2", r"belief.epsilon = 2.0 is not allowed"),
        ("grid.size_m=0", r"grid.size_m = 0.0 is not allowed: must be > 0.0"),
        ("grid.cell_m=-1", r"grid.cell_m = -1.0 is not allowed: must be > 0.0"),
        ("grid.cell_m=0.3", r"grid.size_m / grid.cell_m = 66.6667 must be a whole number"),
        ("camera.width='wide'", r"camera.width = 'wide': expected an integer"),
        ("trials.methods=['NOSAL','FOO']", r"trials.methods contains 'FOO'; allowed: NOSAL"),
        ("planner.execute=5", r"planner.execute = 5 must be <= planner.horizon = 3"),
        ("planner.optimizer=newton", r"planner.optimizer = 'newton' is not allowed: must be one"),
    ],
)
def test_bad_values_name_the_field_and_the_allowed_range(override, match):
    with pytest.raises(ConfigError, match=match):
        load_config("paper.toml", [override])


def test_missing_config_file():
    with pytest.raises(ConfigError, match="config file 'nope.toml' not found"):
        load_config("nope.toml")


def test_missing_scene_file_fails_before_compilation():
    with pytest.raises(ConfigError, match="scene.scene_file = 'missing.xml': scene file not found"):
        build_template("missing.xml", "robot.xml", room.inventory(2), 0.05, 0.3)


def test_malformed_mjcf_fails_with_its_name(tmp_path):
    bad = tmp_path / "bad.xml"
    bad.write_text("<mujoco><worldbody><geom type='bx'/></worldbody></mujoco>")
    with pytest.raises(ConfigError, match=r"scene.scene_file = '.*bad.xml': malformed MJCF"):
        build_template(str(bad), "robot.xml", room.inventory(2), 0.05, 0.3)


def test_cylinders_are_refused(tmp_path):
    xml = tmp_path / "cyl.xml"
    xml.write_text(
        "<mujoco><worldbody><geom name='floor' type='plane' size='5 5 .1'/>"
        "<geom name='pillar' type='cylinder' size='.2 1' pos='3 3 1'/>"
        "</worldbody></mujoco>"
    )
    with pytest.raises(ConfigError, match="geom 'pillar' is a cylinder"):
        build_template(str(xml), "robot.xml", room.inventory(2), 0.05, 0.3)


def test_static_and_params_are_derived_from_the_field_declarations():
    import dataclasses

    from avs_jax.config import SECTIONS

    c = Config()
    s, p = static_of(c), params_of(c)
    placed = {"static": set(), "traced": set()}
    for section, cls in SECTIONS.items():
        for f in dataclasses.fields(cls):
            value = getattr(getattr(c, section), f.name)
            if f.metadata.get("unit") == "deg":
                value = math.radians(value)
            if "static" in f.metadata:
                placed["static"].add(f.metadata["static"])
                assert getattr(s, f.metadata["static"]) == value, f"{section}.{f.name}"
            if "traced" in f.metadata:
                placed["traced"].add(f.metadata["traced"])
                assert math.isclose(float(getattr(p, f.metadata["traced"])), value, rel_tol=1e-6)
    assert placed["static"] == {f.name for f in dataclasses.fields(s)}
    assert placed["traced"] == {f.name for f in dataclasses.fields(p)}
    # a traced value leaves the compile key alone; a static one changes it
    swept = load_config("paper.toml", ["sensor.sigma=0.7", "robot.omega_max_dps=30"])
    assert static_of(swept) == static_of(load_config("paper.toml"))
    resized = static_of(load_config("paper.toml", ["nav.cell_m=0.2", "robot.timestep_s=0.1"]))
    assert (resized.nav_side, resized.physics_steps_per_action) == (100, 100)
    assert math.isclose(float(params_of(swept).omega_max), math.radians(30), rel_tol=1e-6)
