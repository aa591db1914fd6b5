"""The OpenGL camera against the ray-cast camera, the scene colour statistics and the
``avs-jax scene`` command (show, stats, bad input)."""

from __future__ import annotations

import json

import cv2
import numpy as np
import pytest

from avs_jax import scene_tools
from avs_jax.config import load_config
from avs_jax.sensing.opengl import GLCamera, GLUnavailableError
from avs_jax.world.batch import world_mj_model

SMALL = ["camera.width=64", "camera.height=48"]
DEPTH_TOLERANCE_M = 0.02
"""Absolute part of the allowed |GL - ray| range difference (float32 z-buffer)."""
DEPTH_TOLERANCE_REL = 0.005
"""Relative part (per metre of range)."""
REQUIRED_SHARE = 0.9
"""Share of pixels (over all poses) where the two cameras must agree on range (or both miss)."""
RANDOM_POSES = 3
VIEWS = 6
"""Random views per world for the colour statistics (few, to keep the test quick)."""
COMMON_OVER_RARE = 3.0
"""A 'common' colour's share must be at least this many times the rare one's."""
MIN_COMMON_SHARE = 0.002
"""... and at least this share of the non-target pixels."""


def scene_of(family: str, *extra: str) -> scene_tools.Scene:
    return scene_tools.make_scene(
        load_config("paper.toml", SMALL + [f"scene.family={family}", *extra])
    )


@pytest.fixture(scope="module")
def office():
    return scene_of("office")


def agreement(ray: np.ndarray, gl: np.ndarray) -> np.ndarray:
    """(…) bool: both miss, or both hit within the tolerance."""
    both = np.isfinite(ray) & np.isfinite(gl)
    diff = np.abs(np.where(both, ray, 0.0) - np.where(both, gl, 0.0))
    close = both & (diff <= DEPTH_TOLERANCE_M + DEPTH_TOLERANCE_REL * np.where(both, ray, 0.0))
    return close | (np.isinf(ray) & np.isinf(gl))


def test_gl_and_ray_cameras_agree_on_depth(office):
    layout = office.world(0, 0, 0)
    rng = np.random.default_rng(0)
    boxes = scene_tools.colliding_boxes(layout)
    poses = np.stack(
        [layout.start[0]]
        + [
            scene_tools.free_pose(rng, boxes, office.config.robot.radius_m)
            for _ in range(RANDOM_POSES)
        ]
    )
    ray = scene_tools.shoot_chunks(
        scene_tools.view_shooter(office), scene_tools.world_mjx(office, layout), poses
    )["range_m"]
    try:
        cam = GLCamera(world_mj_model(office.template, layout), office.static)
    except GLUnavailableError as e:
        pytest.skip(f"no OpenGL context on this machine: {e}")
    with cam:
        gl = np.stack([cam.render(p)[1] for p in poses])
    ok = agreement(ray, gl)
    per_pose = ok.reshape(len(poses), -1).mean(axis=1)
    hit = np.isfinite(ray).mean()
    print(
        f"\nGL vs ray-cast range agreement (<= {DEPTH_TOLERANCE_M} m + "
        f"{DEPTH_TOLERANCE_REL} x range): {ok.mean():.4f} of pixels "
        f"(per pose {np.round(per_pose, 4).tolist()}, {hit:.2f} of ray pixels hit)"
    )
    assert gl.shape == ray.shape == (len(poses), 48, 64)
    assert hit > 0.3  # the comparison is about hits, not sky
    assert ok.mean() >= REQUIRED_SHARE


def test_gl_view_follows_the_heading(office):
    """Types and shapes, and turning by π changes the view (the pose is used)."""
    layout = office.world(0, 0, 0)
    try:
        cam = GLCamera(world_mj_model(office.template, layout), office.static)
    except GLUnavailableError as e:
        pytest.skip(f"no OpenGL context on this machine: {e}")
    pose = layout.start[0].copy()
    with cam:
        rgb, depth = cam.render(pose)
        pose[2] += np.pi
        rgb2, depth2 = cam.render(pose)
    assert rgb.dtype == np.uint8 and rgb.shape == (48, 64, 3)
    assert depth.dtype == np.float32
    assert np.isfinite(depth).any()
    assert not np.allclose(np.nan_to_num(depth, posinf=0), np.nan_to_num(depth2, posinf=0))


@pytest.fixture(scope="module")
def colour_shares(office):
    glue, figurine = 1, 2
    office_stats = scene_tools.colour_stats(office, 1, VIEWS, 0, [glue, figurine])
    disaster_stats = scene_tools.colour_stats(scene_of("disaster"), 1, VIEWS, 0)
    shares = {t["name"]: t["share"] for t in office_stats["targets"]}
    shares["skin (disaster)"] = disaster_stats["targets"][0]["share"]
    print("\ncolour shares (non-target pixels in the target's colour bins):")
    for name, share in shares.items():
        print(f"  {name}: {100 * share:.3f} %")
    return shares


def test_figurine_colour_is_common_and_glue_colour_rare(colour_shares):
    blue, green = colour_shares["blue figurine"], colour_shares["green glue bottle"]
    assert blue >= MIN_COMMON_SHARE
    assert blue >= COMMON_OVER_RARE * green


def test_skin_colour_is_common_in_the_disaster_scene(colour_shares):
    skin, green = colour_shares["skin (disaster)"], colour_shares["green glue bottle"]
    assert skin >= MIN_COMMON_SHARE
    assert skin >= COMMON_OVER_RARE * green


TINY_CLI = ["--set", "camera.width=32", "--set", "camera.height=24"]


def test_scene_show_writes_a_png(tmp_path):
    out = tmp_path / "room.png"
    assert scene_tools.main(["show", "room", "--layout", "1", "--out", str(out)] + TINY_CLI) == 0
    img = cv2.imread(str(out))
    assert img is not None and img.shape[0] >= scene_tools.TOP_DOWN_PX
    assert img.shape[1] > scene_tools.TOP_DOWN_PX + 2 * scene_tools.PANEL_WIDTH - 1


def test_scene_stats_prints_a_table(tmp_path, capsys):
    path = tmp_path / "stats.json"
    argv = ["stats", "room", "--layouts", "1", "--views", "2", "--json", str(path)]
    assert scene_tools.main(argv + TINY_CLI) == 0
    captured = capsys.readouterr()
    text = captured.out
    print(text)
    progress = [line for line in captured.err.splitlines() if " stats: [" in line]
    assert len(progress) == 1 and "[1/1] target 0, layout 0: 2 views" in progress[0]
    assert "| target | colour | template bins |" in text
    assert "| 0: red box |" in text
    assert "| colliding boxes |" in text
    stats = json.loads(path.read_text())
    assert stats["family"] == "room" and stats["views"] == 2 and stats["image"] == [32, 24]
    assert 0.0 <= stats["targets"][0]["share"] <= 1.0
    assert stats["clutter"][0]["active_geoms"] > 0


@pytest.mark.parametrize(
    ("argv", "names"),
    [
        (["stats", "kitchen"], ["FAMILY", "'kitchen'", "office"]),
        (["show", "office", "--layout", "3", "--out", "x.png"], ["--layout", "'3'", "0 to 2"]),
        (["stats", "disaster", "--layouts", "2"], ["--layouts", "'2'", "1 to 1"]),
        (["show", "room", "--layout", "-1", "--out", "x.png"], ["--layout", "'-1'", ">= 0"]),
        (["stats", "office", "--seed", "-3"], ["--seed", "'-3'", ">= 0"]),
        (["stats", "office", "--seed", "two"], ["--seed", "'two'", "integer"]),
        (["show", "office", "--target", "3", "--out", "x.png"], ["--target", "'3'", "0 to 2"]),
        (["stats", "room", "--views", "0"], ["--views", "'0'", ">= 1"]),
    ],
)
def test_bad_input_is_one_line_exit_2_before_building(monkeypatch, capsys, argv, names):
    def boom(*_):
        raise AssertionError("built a scene for bad input")

    monkeypatch.setattr(scene_tools, "make_scene", boom)
    assert scene_tools.main(argv) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1, err
    for name in names:
        assert name in err


def test_stats_defaults_are_a_quick_look():
    args = scene_tools._parser().parse_args(["stats", "office"])
    assert (args.layouts, args.views) == ("1", "16")


def test_any_layout_lifts_the_reference_limit(monkeypatch):
    calls = []
    monkeypatch.setattr(scene_tools, "make_scene", lambda c: calls.append(c) or 1 / 0)
    with pytest.raises(ZeroDivisionError):
        scene_tools.main(["stats", "office", "--layouts", "5", "--any-layout", "--views", "1"])
    assert calls and calls[0].scene.family == "office"
