"""Every float32 product the project writes asks for full float32 (``Precision.HIGHEST``).

At JAX's default precision a recent NVIDIA GPU (an H100) may multiply float32 in TF32, which
keeps 11 significant bits; a CPU multiplies in float32 either way, so these checks read the
lowered program, not its numbers. Each dot the lowering traces back to a line of
``avs_jax/`` must carry HIGHEST; MJX's own products (its ray-geom tests) are left as MJX
writes them."""

from __future__ import annotations

import re
from pathlib import Path

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

import avs_jax
from avs_jax import belief as bel
from avs_jax.navigation.scan import collision_geoms, laser_scan
from avs_jax.sensing.camera import render
from avs_jax.sensing.culling import render_culled
from avs_jax.world.batch import make_batch, world_model
from avs_jax.world.physics import place_robot

PACKAGE = str(Path(avs_jax.__file__).resolve().parent)
_LOC_DEF = re.compile(r"^(#loc\d*) = loc\((.*)\)$")
_FILE = re.compile(r'^"([^"]+)":\d+')
_NAMED = re.compile(r'^"[^"]*"\((#loc\d*)\)$')
_CALLSITE = re.compile(r"^callsite\((#loc\d*) at (#loc\d*)\)$")
_OP_LOC = re.compile(r"loc\((#loc\d*)\)\s*$")


def innermost_file(ref: str, defs: dict[str, str]) -> str | None:
    """The source file of the innermost frame of location ``ref`` (None if it has none)."""
    body = defs.get(ref, "")
    if m := _FILE.match(body):
        return m.group(1)
    if m := _NAMED.match(body):
        return innermost_file(m.group(1), defs)
    if m := _CALLSITE.match(body):
        return innermost_file(m.group(1), defs)
    return None


def dots_by_origin(text: str) -> dict[str, list[str]]:
    """The ``stablehlo.dot_general`` lines of a lowered program (``as_text(debug_info=True)``)
    split into ``"ours"`` (innermost frame in the package) and ``"theirs"``."""
    lines = text.splitlines()
    defs = {m.group(1): m.group(2) for line in lines if (m := _LOC_DEF.match(line))}
    out: dict[str, list[str]] = {"ours": [], "theirs": []}
    for line in lines:
        if "stablehlo.dot_general" not in line:
            continue
        m = _OP_LOC.search(line)
        path = innermost_file(m.group(1), defs) if m else None
        ours = path is not None and str(Path(path).resolve()).startswith(PACKAGE)
        out["ours" if ours else "theirs"].append(line)
    return out


def assert_ours_at_full_precision(fn, *args) -> None:
    dots = dots_by_origin(jax.jit(fn).lower(*args).as_text(debug_info=True))
    assert dots["ours"], "the lowering traced no product of the package back to its source"
    low = [d for d in dots["ours"] if "precision = [HIGHEST, HIGHEST]" not in d]
    assert not low, f"{len(low)} of the package's products below full float32:\n" + "\n".join(
        low[:3]
    )


def small_view():
    rng = np.random.default_rng(0)
    f = jnp.asarray(rng.random((6, 8)), jnp.float32)
    points = jnp.asarray(rng.uniform(0.0, 4.0, (6, 8, 3)), jnp.float32)
    geom = jnp.asarray(rng.integers(1, 9, (6, 8)), jnp.int32)
    return f, points, geom


def test_the_location_reader_tells_the_package_from_elsewhere():
    """A dot written here (outside the package) at the default precision is "theirs"; one
    written in the package is "ours"; so the checks below can fail."""

    def here(a, b):
        return a @ b + bel.project_saliency(*small_view(), 0, 4, 1.0, "matmul").sum()

    a = jnp.ones((3, 3), jnp.float32)
    dots = dots_by_origin(jax.jit(here).lower(a, a).as_text(debug_info=True))
    assert len(dots["theirs"]) == 1 and "precision = [DEFAULT, DEFAULT]" in dots["theirs"][0]
    assert len(dots["ours"]) == 1 and "precision = [HIGHEST, HIGHEST]" in dots["ours"][0]


@pytest.fixture(scope="module")
def world(runner):
    tpl = runner.template
    batch = make_batch(tpl, [runner.layout(0, 0, 0)], [0])
    model = world_model(batch, 0)
    pose = jnp.asarray([5.0, 5.0, 0.3], jnp.float32)
    data = place_robot(model, mujoco.mjx.make_data(model), pose)
    return model, data, pose


def test_the_saliency_sum_multiplies_in_full_float32():
    """``"matmul"``, which ``"auto"`` lowers off a CPU (on a CPU it lowers the scatter)."""
    assert_ours_at_full_precision(
        lambda f, p, g: bel.project_saliency(f, p, g, 0, 4, 1.0, "matmul"), *small_view()
    )


@pytest.mark.parametrize("camera", [render, render_culled], ids=["plain", "culled"])
def test_the_camera_rotates_and_shades_in_full_float32(runner, world, camera):
    model, data, pose = world
    tpl = runner.template
    assert_ours_at_full_precision(
        lambda d, p: camera(model, d, p, runner.static, tpl.floor_id, tpl.robot_body), data, pose
    )


def test_the_laser_scan_rotates_in_full_float32(runner, world):
    model, data, pose = world
    geoms = collision_geoms(runner.template.model, runner.template.robot_body)
    assert_ours_at_full_precision(
        lambda d, p: laser_scan(model, d, p, geoms, runner.static), data, pose
    )
