"""The office and disaster scene families: valid layouts, determinism, reference files, bad
input. Geometry is checked with C MuJoCo (mj_geomDistance, mj_forward contacts, mj_ray)."""

from __future__ import annotations

import itertools

import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from avs_jax.config import ConfigError, load_config, static_of
from avs_jax.experiments import Runner
from avs_jax.sensing.camera import camera_frame, pixel_directions
from avs_jax.world import disaster, office, room
from avs_jax.world.batch import layout_geoms, make_batch, world_mj_model
from avs_jax.world.export import layout_xml, reference_config, reference_layout, reference_path
from avs_jax.world.families import check_trials, family_of
from avs_jax.world.layout import TARGET_PIECE, world_corners
from avs_jax.world.scene import TARGET_GROUP

PENETRATION_TOLERANCE_M = 0.005
"""Largest overlap allowed between geoms of different pieces (touching is distance 0)."""
REST_TOLERANCE_M = 0.005
"""A target's lowest point is at most this far above the surface below it."""
MIN_VISIBLE_PIXELS = 20

OFFICE_WORLDS = [(lay, t, s) for lay in (0, 1, 2, 17) for t in range(3) for s in (0, 1)]
DISASTER_WORLDS = [(0, 0, s) for s in range(disaster.START_POSES)] + [(5, 1, 3)]


@pytest.fixture(scope="module")
def runners():
    out = {}
    for name in ("office", "disaster"):
        config = load_config("paper.toml", [f"scene.family={name}", 'trials.methods=["NOSAL"]'])
        out[name] = Runner(config)
    return out


def worlds():
    return [("office", w) for w in OFFICE_WORLDS] + [("disaster", w) for w in DISASTER_WORLDS]


def _c_world(runner, layout):
    model = world_mj_model(runner.template, layout)
    data = mujoco.MjData(model)
    data.qpos[:3] = layout.start[0]
    mujoco.mj_forward(model, data)
    return model, data


def _boxes(layout, index):
    corners = {
        i: world_corners(
            str(layout.geom_type[i]), layout.geom_pos[i], layout.geom_quat[i], layout.geom_size[i]
        )
        for i in index
    }
    return {i: (c.min(0), c.max(0)) for i, c in corners.items()}


def _overlapping_pairs(layout, index):
    """Pairs of slots of different pieces whose world bounding boxes overlap."""
    boxes = _boxes(layout, index)
    pairs = []
    for a, b in itertools.combinations(index, 2):
        if layout.piece[a] == layout.piece[b]:
            continue
        (lo_a, hi_a), (lo_b, hi_b) = boxes[a], boxes[b]
        if np.all(lo_a < hi_b + 1e-6) and np.all(lo_b < hi_a + 1e-6):
            pairs.append((a, b))
    return pairs


@pytest.mark.parametrize("family,world", worlds())
def test_layouts_are_physically_valid(runners, family, world):
    """No interpenetration between pieces, a free start, targets resting on a surface."""
    runner = runners[family]
    layout = runner.layout(*world)
    model, data = _c_world(runner, layout)
    slots = runner.template.slot_ids
    visible = layout.active & (layout.geom_rgba[:, 3] > 0)
    proxies = layout.active & layout.collides & (layout.geom_rgba[:, 3] == 0)
    worst = 0.0
    for index in (np.nonzero(visible)[0], np.nonzero(proxies)[0]):
        for a, b in _overlapping_pairs(layout, index):
            d = mujoco.mj_geomDistance(model, data, int(slots[a]), int(slots[b]), 0.1, None)
            worst = min(worst, d)
            assert d >= -PENETRATION_TOLERANCE_M, (
                f"{layout.label[a]} and {layout.label[b]} overlap by {-d:.3f} m"
            )
    assert data.ncon == 0, f"the start pose {layout.start[0]} touches {data.ncon} geoms"

    not_targets = np.ones(6, np.uint8)
    not_targets[TARGET_GROUP] = 0
    gid = np.zeros(1, np.int32)
    for t in np.nonzero(layout.target_active)[0]:
        parts = np.nonzero(layout.piece == TARGET_PIECE + t)[0]
        assert len(parts) == len(runner.template.inventory.targets[t])
        lows = [_boxes(layout, [i])[i][0][2] for i in parts]
        low = parts[int(np.argmin(lows))]
        corners = world_corners(
            str(layout.geom_type[low]),
            layout.geom_pos[low],
            layout.geom_quat[low],
            layout.geom_size[low],
        )
        bottom = corners[np.argmin(corners[:, 2])]
        origin = np.array([bottom[0], bottom[1], min(lows) + 0.02])
        down = np.array([0.0, 0.0, -1.0])
        dist = mujoco.mj_ray(model, data, origin, down, not_targets, 1, -1, gid)
        assert 0.02 - 1e-4 <= dist <= 0.02 + REST_TOLERANCE_M, (t, dist, gid[0])
        others = np.nonzero(visible & (layout.piece != TARGET_PIECE + t))[0]
        boxes = _boxes(layout, list(parts) + list(others))
        for a in parts:
            for b in others:
                (lo_a, hi_a), (lo_b, hi_b) = boxes[a], boxes[b]
                if np.all(lo_a < hi_b) and np.all(lo_b < hi_a):
                    d = mujoco.mj_geomDistance(model, data, int(slots[a]), int(slots[b]), 0.1, None)
                    assert d >= -PENETRATION_TOLERANCE_M, (t, layout.label[b], d)
    print(f"{family} {world}: deepest contact {-worst * 1000:.1f} mm")


def _target_pixels(model, data, static, pose, robot_body, target_geoms, corners):
    """Target pixels of the camera at ``pose``: C mj_ray on the pixels inside the target's
    projected bounding box (every other pixel cannot see it)."""
    origin, rot = camera_frame(jnp.asarray(pose, jnp.float32), static.camera_height_m)
    origin, rot = np.asarray(origin, np.float64), np.asarray(rot, np.float64)
    local = (corners - origin) @ rot
    if np.any(local[:, 0] <= 0.05):
        return 0
    w, h = static.image_width, static.image_height
    f = (w / 2) / np.tan(static.fov_rad / 2)
    cols = -local[:, 1] / local[:, 0] * f + w / 2 - 0.5
    rows = -local[:, 2] / local[:, 0] * f + h / 2 - 0.5
    c0, c1 = max(int(np.floor(cols.min())), 0), min(int(np.ceil(cols.max())), w - 1)
    r0, r1 = max(int(np.floor(rows.min())), 0), min(int(np.ceil(rows.max())), h - 1)
    dirs = (pixel_directions(static) @ rot.T).astype(np.float64).reshape(h, w, 3)
    gid, count = np.zeros(1, np.int32), 0
    for r in range(r0, r1 + 1):
        for c in range(c0, c1 + 1):
            dist = mujoco.mj_ray(model, data, origin, dirs[r, c], None, 1, robot_body, gid)
            count += int(gid[0] in target_geoms and dist <= static.max_range_m)
    return count


@pytest.mark.parametrize("family,world", [w for w in worlds() if w[1][2] == 0])
def test_every_target_is_visible_from_a_free_pose(runners, family, world):
    """At the paper's camera, >= 20 target pixels from some free pose in detection range."""
    runner = runners[family]
    config = runner.config
    static = static_of(config)
    layout = runner.layout(*world)
    model, data = _c_world(runner, layout)
    d_min, d_max = config.sensor.d_min_m, config.sensor.d_max_m
    robot = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "robot/robot")
    for t in np.nonzero(layout.target_active)[0]:
        parts = np.nonzero(layout.piece == TARGET_PIECE + t)[0]
        geoms = set(runner.template.slot_ids[parts].tolist())
        corners = np.concatenate(
            [
                world_corners(
                    str(layout.geom_type[i]),
                    layout.geom_pos[i],
                    layout.geom_quat[i],
                    layout.geom_size[i],
                )
                for i in parts
            ]
        )
        centre = layout.target_pos[t]
        best = 0
        for r, a in itertools.product(np.linspace(d_min + 0.3, d_max - 0.3, 4), range(16)):
            angle = 2 * np.pi * a / 16
            xy = centre[:2] + r * np.array([np.cos(angle), np.sin(angle)])
            pose = np.array([xy[0], xy[1], angle + np.pi])
            data.qpos[:3] = pose
            mujoco.mj_forward(model, data)
            if data.ncon or not (0.5 < xy[0] < 19.5 and 0.5 < xy[1] < 19.5):
                continue
            best = max(best, _target_pixels(model, data, static, pose, robot, geoms, corners))
            if best >= MIN_VISIBLE_PIXELS:
                break
        assert best >= MIN_VISIBLE_PIXELS, f"target {t} of {family} {world}: {best} pixels"


def test_office_is_cluttered_and_disaster_has_its_contents(runners):
    for lay in range(3):
        layout = runners["office"].layout(lay, 0, 0)
        assert layout.count() >= 300
        for prefix in ("desk", "chair", "sofa", "coffee table", "bookcase", "cabinet", "plant"):
            assert layout.count(prefix) > 0, (lay, prefix)
        books = sum(1 for s in layout.label if str(s).endswith("/book"))
        assert books >= 40
    ruin = runners["disaster"].layout(0, 0, 0)
    for prefix in ("rubble", "debris", "glass", "fragment", "desk", "wall/broken"):
        assert ruin.count(prefix) > 0, prefix
    assert ruin.target_active.sum() == 4
    under = [ruin.count("debris over human") > 0]
    assert all(under)
    print(f"office geoms: {[runners['office'].layout(i, 0, 0).count() for i in range(3)]}")
    print(f"disaster geoms: {ruin.count()}")


def test_disaster_starts_are_by_windows_and_doors(runners):
    runner = runners["disaster"]
    starts = np.array([runner.layout(0, 0, s).start[0] for s in range(disaster.START_POSES)])
    assert len({tuple(p) for p in starts.round(3)}) == disaster.START_POSES
    near_window = (starts[:, 1] < 1.5) | (starts[:, 1] > 18.5)
    assert near_window.sum() >= 3 and (~near_window).sum() >= 2


def test_same_seed_same_layout_and_batch_equals_single_draws(runners):
    runner = runners["office"]
    config = runner.config
    fam = family_of(config)
    a = fam.world(config, 4, 1, 2)
    b = fam.world(config, 4, 1, 2)
    for field in ("geom_pos", "geom_quat", "geom_size", "geom_rgba", "target_pos", "start"):
        np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
    other = fam.world(load_config("paper.toml", ["scene.family=office", "scene.seed=1"]), 4, 1, 2)
    assert not np.array_equal(a.geom_pos, other.geom_pos)
    layouts = [fam.world(config, lay, t, 0) for lay, t in ((0, 0), (3, 1), (8, 2))]
    batch = make_batch(runner.template, layouts, [0, 0, 0], [0, 1, 2])
    for i, lay in enumerate(layouts):
        single = layout_geoms(runner.template, lay)
        for field, value in single.items():
            np.testing.assert_array_equal(np.asarray(getattr(batch.model, field)[i]), value)
    np.testing.assert_array_equal(np.asarray(batch.info.template_index), [0, 1, 2])


def test_a_room_start_pose_is_drawn_from_its_index_alone():
    """``room.make_layout`` with start indices gives the poses that a count gives at those
    indices, and the room family's world of start 3 is that pose (drawn without 0 to 2)."""
    args = (0, 2, 0)
    rest = (8, 0.25, 0.3)
    counted = room.make_layout(*args, 5, *rest)
    listed = room.make_layout(*args, [3, 1], *rest)
    np.testing.assert_array_equal(listed.start, counted.start[[3, 1]])
    for field in ("geom_pos", "geom_size", "target_pos"):
        np.testing.assert_array_equal(getattr(listed, field), getattr(counted, field))
    config = load_config("paper.toml", [])
    world = family_of(config).world(config, 2, 0, 3)
    np.testing.assert_array_equal(world.start, counted.start[3:4])


@pytest.mark.parametrize(
    "family,index", [("office", 0), ("office", 1), ("office", 2), ("disaster", 0)]
)
def test_shipped_reference_layouts_are_current_and_open(family, index):
    path = reference_path(family, index)
    text = layout_xml(reference_config(family), reference_layout(family, index))
    assert path.read_text() == text, f"{path} is stale: run python -m avs_jax.world.export"
    model = mujoco.MjModel.from_xml_path(str(path))
    layout = reference_layout(family, index)
    assert model.ngeom >= layout.count()
    assert not np.any(model.geom_type == mujoco.mjtGeom.mjGEOM_CYLINDER)


def test_bad_input_is_refused():
    with pytest.raises(ConfigError, match="scene.family = 'forest'"):
        load_config("paper.toml", ["scene.family=forest"])
    with pytest.raises(
        ConfigError, match="layout = 3: the office family's reference layouts are 0 to 2"
    ):
        reference_layout("office", 3)
    with pytest.raises(ConfigError, match="scene.family = 'forest': unknown"):
        reference_layout("forest", 0)
    with pytest.raises(ConfigError, match=r"scene.seed = 1.5: must be a non-negative integer"):
        office.make_office(1.5, 0, 0, 0, 0.3)
    with pytest.raises(ConfigError, match=r"scene.seed = '0': must be a non-negative integer"):
        disaster.make_disaster("0", 0, 0, 0, 0.3)
    with pytest.raises(ConfigError, match="scene.seed"):
        load_config("paper.toml", ["scene.family=office", "scene.seed=-1"])
    with pytest.raises(ConfigError, match="trials.targets = 4: the office family has 3 targets"):
        Runner(load_config("paper.toml", ["scene.family=office", "trials.targets=4"]))
    with pytest.raises(ConfigError, match="the disaster family has 7 start poses"):
        disaster.make_disaster(0, 0, 0, 7, 0.3)
    with pytest.raises(
        ConfigError,
        match=r"trials.first_start = 5 with trials.starts = 3: the disaster family has 7 start "
        r"poses \(0 to 6\); allowed: first_start \+ starts <= 7",
    ):
        check_trials(
            load_config(
                "paper.toml", ["scene.family=disaster", "trials.first_start=5", "trials.starts=3"]
            )
        )
    check_trials(load_config("paper.toml", ["scene.family=disaster", "trials.first_start=4"]))
