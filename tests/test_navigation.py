"""The navigation stack against references: the laser scan against C MuJoCo's mj_ray, the
distance transform and inflation against numpy/scipy, the cost-to-go field against scipy's
Dijkstra, and the controller in hand-made room worlds (a U-shaped obstacle, two rooms joined
by a door, an enclosed goal, a box below the scan plane)."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest
from mujoco import mjx
from scipy import ndimage
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import dijkstra

from avs_jax.config import load_config, params_of, static_of
from avs_jax.navigation.controller import navigate
from avs_jax.navigation.costmap import (
    HIT_DEPTH_M,
    Costmap,
    cell_centres,
    distance_to_occupied,
    empty_map,
    inflate,
    mark_bump,
    mark_contact,
    pin_occupied,
    update_map,
)
from avs_jax.navigation.field import (
    NEIGHBOURS,
    belief_cell_geodesic,
    cost_to_go,
    departure_cells,
    reach_sweeps,
    reachable_cells,
    reachable_goal_cost,
)
from avs_jax.navigation.scan import (
    PROBE_ARC_RAD,
    PROBE_BEARINGS,
    PROBE_DEPTH_M,
    PROBE_LEVELS,
    Scan,
    beam_angles,
    collision_geoms,
    contact_probe,
    laser_scan,
    scan_heights,
)
from avs_jax.world.batch import make_batch, world_mj_model, world_model
from avs_jax.world.families import family_template
from avs_jax.world.physics import place_robot
from avs_jax.world.room import layout_from_boxes

SLOTS = 8
WALL_H = 1.0
DOOR = [((4.5, 10.0, WALL_H), (4.5, 0.1, WALL_H)), ((15.6, 10.0, WALL_H), (4.4, 0.1, WALL_H))]
"""A wall across the room at y = 10 with a 1.2 m door at x in [9, 10.2]."""
U_SHAPE = [
    ((10.0, 3.0, 0.5), (1.5, 0.1, 0.5)),
    ((8.6, 2.2, 0.5), (0.1, 0.9, 0.5)),
    ((11.4, 2.2, 0.5), (0.1, 0.9, 0.5)),
]
"""A U open towards -y around (10, 2.2): the way to (10, 4.5) leads out of it and around."""
ENCLOSURE = [
    ((16.0, 14.0, 0.5), (1.0, 0.1, 0.5)),
    ((16.0, 16.0, 0.5), (1.0, 0.1, 0.5)),
    ((15.0, 15.0, 0.5), (0.1, 1.0, 0.5)),
    ((17.0, 15.0, 0.5), (0.1, 1.0, 0.5)),
]
"""A closed square pen around (16, 15)."""
LOW_BOX = [((10.0, 4.0, 0.1), (0.3, 0.2, 0.1))]
"""A box 0.2 m tall in the way, below the laser's 0.3 m scan plane: no scan shows it."""
OUTER_WALLS = [
    ((10, -0.1, 1), (10, 0.1, 1)),
    ((10, 20.1, 1), (10, 0.1, 1)),
    ((-0.1, 10, 1), (0.1, 10, 1)),
    ((20.1, 10, 1), (0.1, 10, 1)),
]
"""The room's four walls, as (centre, half size) boxes."""


@pytest.fixture(scope="module")
def setup():
    config = load_config("paper.toml", [f"scene.furniture={SLOTS}"])
    template = family_template(config)
    return config, static_of(config), params_of(config), template


def world(setup, boxes, start=(10.0, 2.2, 0.0), target=(18.0, 18.0, 0.2)):
    _, _, _, template = setup
    layout = layout_from_boxes(boxes, np.array(target), np.array([start]), SLOTS, 0.3)
    batch = make_batch(template, [layout], [0])
    model = world_model(batch, 0)
    data = place_robot(model, mjx.make_data(model), batch.info.start[0])
    return layout, model, data


def box_distance(points: np.ndarray, boxes) -> np.ndarray:
    """(P,) distance (m) from (P, 2) points to the nearest axis-aligned box footprint."""
    out = np.full(len(points), np.inf)
    for centre, half in boxes:
        d = np.maximum(np.abs(points - np.asarray(centre[:2])) - np.asarray(half[:2]), 0.0)
        out = np.minimum(out, np.linalg.norm(d, axis=1))
    return out


def box_depth(points: np.ndarray, boxes) -> np.ndarray:
    """(P,) how deep (m) each of (P, 2) points lies inside a box footprint (0 outside)."""
    out = np.zeros(len(points))
    for centre, half in boxes:
        inner = np.asarray(half[:2]) - np.abs(points - np.asarray(centre[:2]))
        out = np.maximum(out, np.where(np.all(inner > 0, axis=1), inner.min(axis=1), 0.0))
    return out


def c_ray_distances(setup, layout, pose, height: float, bearings: np.ndarray) -> np.ndarray:
    """(R,) float64 distance from (x, y, ``height``) of the robot at ``pose`` along each
    level world bearing to the first wall or colliding slot (not targets), by C MuJoCo's
    mj_ray; inf where none is met."""
    _, _, _, template = setup
    mj = world_mj_model(template, layout)
    mjd = mujoco.MjData(mj)
    mjd.qpos[:3] = np.asarray(pose)
    mujoco.mj_forward(mj, mjd)
    group, gid = np.array([1, 0, 0, 0, 0, 0], np.uint8), np.zeros(1, np.int32)
    origin = np.array([pose[0], pose[1], height], np.float64)
    out = []
    for a in np.asarray(bearings, np.float64):
        vec = np.array([np.cos(a), np.sin(a), 0.0])
        dist = mujoco.mj_ray(mj, mjd, origin, vec, group, 1, template.robot_body, gid)
        out.append(dist if dist >= 0 else np.inf)
    return np.array(out)


def test_laser_scan_equals_mj_ray_on_the_collision_geoms(setup):
    config, static, _, template = setup
    boxes = DOOR + U_SHAPE
    layout, model, data = world(setup, boxes, start=(6.0, 6.0, 0.7))
    geoms = collision_geoms(template.model, template.robot_body)
    pose = jnp.asarray([6.0, 6.0, 0.7], jnp.float32)
    scan = jax.jit(lambda d: laser_scan(model, d, pose, geoms, static))(data)

    origin = np.array([6.0, 6.0, static.nav_height_m])
    bearings = beam_angles(static).astype(np.float64) + 0.7
    expected = c_ray_distances(setup, layout, pose, static.nav_height_m, bearings)
    hit = np.isfinite(expected) & (expected <= static.nav_range_m)
    assert hit.sum() > 200
    assert scan.hit.shape == scan.ranges.shape == (1, static.nav_beams)  # one plane
    np.testing.assert_array_equal(np.asarray(scan.hit[0]), hit)
    np.testing.assert_allclose(np.asarray(scan.ranges[0])[hit], expected[hit], atol=1e-4)

    log_odds = np.asarray(update_map(empty_map(static), scan, pose, static))
    side, cell = static.nav_side, static.nav_cell_m
    iy, ix = np.nonzero(log_odds > 0)
    centres = np.stack([(ix + 0.5) * cell, (iy + 0.5) * cell], axis=1)
    # every occupied cell holds a surface the C ray caster hit (within its half diagonal)
    assert box_distance(centres, boxes + OUTER_WALLS).max() <= cell * np.sqrt(0.5) + 1e-6
    ends = origin[:2] + (expected[hit, None] + HIT_DEPTH_M) * np.stack(
        [np.cos(beam_angles(static)[hit] + 0.7), np.sin(beam_angles(static)[hit] + 0.7)], axis=1
    )
    cells = np.clip(np.floor(ends / cell).astype(int), 0, side - 1)
    assert np.all(log_odds[cells[:, 1], cells[:, 0]] > 0)
    fy, fx = np.nonzero(log_odds < 0)
    crossed = np.stack([(fx + 0.5) * cell, (fy + 0.5) * cell], axis=1)
    # a crossed cell overlaps free space (a beam may graze an obstacle's corner cell)
    assert len(crossed) > 1000
    assert box_depth(crossed, boxes + OUTER_WALLS).max() <= cell * np.sqrt(0.5) + 1e-6


@pytest.fixture(scope="module")
def low_laser_static():
    """The setup's :class:`Static` with a second scan plane at 0.1 m."""
    return static_of(
        load_config("paper.toml", [f"scene.furniture={SLOTS}", "nav.low_height_m=0.1"])
    )


def test_a_low_scan_plane_sees_what_the_upper_one_passes_over(setup, low_laser_static):
    """With ``nav.low_height_m`` the scan has a second plane, equal to C mj_ray at that
    height; the low box's cells are hit, and the upper plane, which crosses them, does not
    clear them."""
    _, _, _, template = setup
    static = low_laser_static
    assert scan_heights(static) == (static.nav_height_m, 0.1)
    layout, model, data = world(setup, LOW_BOX, start=(10.0, 2.2, np.pi / 2))
    geoms = collision_geoms(template.model, template.robot_body)
    pose = jnp.asarray([10.0, 2.2, np.pi / 2], jnp.float32)
    scan = jax.jit(lambda d: laser_scan(model, d, pose, geoms, static))(data)
    assert scan.hit.shape == (2, static.nav_beams)
    bearings = beam_angles(static).astype(np.float64) + np.pi / 2
    for plane, height in enumerate(scan_heights(static)):
        expected = c_ray_distances(setup, layout, pose, height, bearings)
        hit = np.isfinite(expected) & (expected <= static.nav_range_m)
        np.testing.assert_array_equal(np.asarray(scan.hit[plane]), hit)
        np.testing.assert_allclose(np.asarray(scan.ranges[plane])[hit], expected[hit], atol=1e-4)

    cell = static.nav_cell_m
    centres = cell_centres(static).reshape(-1, 2).astype(np.float64)
    facing = (box_depth(centres, LOW_BOX) > 0) & (centres[:, 1] < 3.8 + cell)
    facing = facing.reshape(static.nav_side, static.nav_side)  # the box's row seen from y=2.2
    upper_only = Scan(scan.ranges[:1], scan.hit[:1])
    upper = np.asarray(update_map(empty_map(static), upper_only, pose, static))
    both = np.asarray(update_map(empty_map(static), scan, pose, static))
    assert facing.sum() == 6
    assert np.all(upper[facing] < 0)  # crossed: the upper laser sees past the box
    assert np.all(both[facing] > 0)
    marked = np.nonzero(both.ravel() > 0)[0]
    assert box_distance(centres[marked], LOW_BOX + OUTER_WALLS).max() <= cell * np.sqrt(0.5) + 1e-6


def test_distance_transform_and_inflation_match_numpy(setup):
    _, static, params, _ = setup
    rng = np.random.default_rng(3)
    occupied = rng.random((static.nav_side, static.nav_side)) < 0.004
    reach = static.nav_cost_cells
    got = np.asarray(distance_to_occupied(jnp.asarray(occupied), reach))
    want = np.minimum(ndimage.distance_transform_edt(~occupied), reach)
    np.testing.assert_allclose(got, want, atol=1e-5)

    log_odds = jnp.where(jnp.asarray(occupied), 2.0, -0.4)
    cm = inflate(log_odds, params, static)
    clearance = want * static.nav_cell_m
    lethal = float(params.robot_radius + params.nav_inflation)
    radius = float(params.nav_cost_radius)
    fall = np.clip((radius - clearance) / (radius - lethal), 0, 1) ** 2
    np.testing.assert_allclose(
        np.asarray(cm.cost), np.where(clearance <= lethal, 1.0, fall), atol=1e-5
    )
    band = np.clip(
        (lethal + float(params.nav_goal_band) - clearance) / float(params.nav_goal_band), 0, 1
    )
    np.testing.assert_allclose(
        np.asarray(cm.goal_cost), np.where(clearance <= lethal, 1.0, band**2), atol=1e-5
    )
    robot = float(params.robot_radius)
    want_passable = clearance >= robot - static.nav_cell_m - 1e-4
    assert np.array_equal(np.asarray(cm.passable), want_passable)


def grid_graph(through: np.ndarray, weight: np.ndarray | None = None, cell: float = 1.0):
    """The 8-connected moves between ``through`` cells as a scipy graph: each move costs
    ``cell`` x its length in cells x the mean ``weight`` of its ends, or 1 without weights."""
    side = through.shape[0]
    rows, cols, costs = [], [], []
    for dy, dx in NEIGHBOURS:
        for y in range(side):
            for x in range(side):
                ny, nx = y + dy, x + dx
                if 0 <= ny < side and 0 <= nx < side and through[y, x] and through[ny, nx]:
                    rows.append(y * side + x)
                    cols.append(ny * side + nx)
                    if weight is None:
                        costs.append(1.0)
                    else:
                        mean = 0.5 * (weight[y, x] + weight[ny, nx])
                        costs.append(cell * np.hypot(dy, dx) * mean)
    return csr_matrix((costs, (rows, cols)), shape=(side * side, side * side))


def reference_field(passable: np.ndarray, weight: np.ndarray, goal, robot, cell: float):
    """Dijkstra (scipy, float64) on the 8-connected grid with the field's step costs."""
    side = passable.shape[0]
    through = passable.copy()
    through[robot] = True
    graph = grid_graph(through, weight, cell)
    return dijkstra(graph, indices=goal[0] * side + goal[1]).reshape(side, side)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_cost_to_go_equals_dijkstra_on_random_grids(setup, seed):
    _, static, params, _ = setup
    import dataclasses

    small = dataclasses.replace(static, nav_cell_m=0.5, nav_max_iterations=100_000)
    assert small.nav_side == 40
    rng = np.random.default_rng(seed)
    passable = rng.random((40, 40)) > 0.25
    cost = rng.random((40, 40)).astype(np.float32) * 0.8
    goal, robot = (2, 3), (37, 35)
    passable[goal] = True
    cm = Costmap(jnp.zeros((40, 40)), jnp.asarray(cost), jnp.zeros((40, 40)), jnp.asarray(passable))
    field = jax.jit(lambda c: cost_to_go(c, jnp.array(goal), jnp.array(robot), params, small))(cm)
    weight = 1.0 + float(params.nav_cost_weight) * cost.astype(np.float64)
    want = reference_field(passable, weight, goal, robot, small.nav_cell_m)
    got = np.asarray(field.values)
    assert np.isfinite(want[robot])
    assert bool(field.reachable)
    # the loop stops once the robot's value is exact; every cell at most as far is exact too
    settled = want <= want[robot]
    np.testing.assert_allclose(got[settled], want[settled], rtol=2e-5)
    assert np.all(got[np.isfinite(want)] >= want[np.isfinite(want)] * (1 - 2e-5))


@pytest.mark.parametrize("seed", [0, 1])
def test_reachable_cells_are_those_within_so_many_steps(seed):
    """The flood equals scipy's unit-weight shortest paths: a cell is reached after k sweeps
    exactly when a path of at most k moves through passable cells joins it to the robot,
    whose own cell counts as passable; with enough sweeps it is the robot's component."""
    rng = np.random.default_rng(seed)
    passable = rng.random((40, 40)) > 0.35
    robot = (20, 17)
    passable[robot] = False  # the robot may stand in a cell it could not enter
    cm = Costmap(*(jnp.zeros((40, 40)),) * 3, jnp.asarray(passable))
    through = passable.copy()
    through[robot] = True
    hops = dijkstra(grid_graph(through), indices=robot[0] * 40 + robot[1]).reshape(40, 40)
    flood = jax.jit(reachable_cells, static_argnums=2)
    for sweeps in (0, 3, 10, 200):
        got = np.asarray(flood(cm, jnp.array(robot), sweeps))
        assert np.array_equal(got, hops <= sweeps), sweeps
    assert 0 < np.isfinite(hops).sum() < 40 * 40  # some cells are cut off, some reached


def test_a_reachability_aware_goal_cost_closes_a_pen(setup):
    """The closed pen's inside, free on the map, gets goal cost 1; outside it the map's own
    goal cost is kept. The flood covers twice the plan's reach."""
    _, static, params, _ = setup
    assert reach_sweeps(static) == round(2 * static.horizon * static.step_max_m / static.nav_cell_m)
    centres = np.asarray(cell_centres(static))
    log_odds = np.full((static.nav_side,) * 2, -0.4, np.float32)
    inside = (np.abs(centres[..., 0] - 15.0) < 1.0) & (np.abs(centres[..., 1] - 15.0) < 1.0)
    ring = (np.abs(centres[..., 0] - 15.0) < 1.1) & (np.abs(centres[..., 1] - 15.0) < 1.1)
    log_odds[ring & ~inside] = 2.0
    cm = inflate(jnp.asarray(log_odds), params, static)
    robot = jnp.array([13.0, 15.0], jnp.float32)  # 2 m from the pen's centre, outside it
    cost = np.asarray(jax.jit(lambda c, r: reachable_goal_cost(c, r, params, static))(cm, robot))
    assert np.all(cost[inside] == 1.0)
    outside = ~ring & (np.linalg.norm(centres - np.asarray(robot), axis=-1) < 3.0)
    np.testing.assert_array_equal(cost[outside], np.asarray(cm.goal_cost)[outside])
    assert np.asarray(cm.goal_cost)[inside].min() == 0.0  # the pen's centre alone is free


def test_footprint_escape_frees_a_robot_the_map_has_closed_in(setup):
    """Four occupied cells two cells from the robot, one each way (as bumper arcs can leave
    them): every neighbour of its cell is impassable, so no path leaves it. With
    ``nav.footprint_escape`` a path may start through the cells under the robot, and the
    goal 5 m away is reachable, at about its distance."""
    import dataclasses

    _, static, params, _ = setup
    log_odds = np.full((static.nav_side,) * 2, -0.4, np.float32)
    robot, goal = np.array([100, 100]), np.array([100, 150])
    for dy, dx in ((0, 2), (0, -2), (2, 0), (-2, 0)):
        log_odds[robot[0] + dy, robot[1] + dx] = 8.0
    cm = inflate(jnp.asarray(log_odds), params, static)
    around = np.asarray(cm.passable)[robot[0] - 1 : robot[0] + 2, robot[1] - 1 : robot[1] + 2]
    assert not around[np.arange(9).reshape(3, 3) != 4].any()  # all 8 neighbours closed
    for escape in (False, True):
        s = dataclasses.replace(static, nav_footprint_escape=escape)
        field = cost_to_go(cm, jnp.asarray(goal), jnp.asarray(robot), params, s)
        xy = jnp.asarray((robot[::-1] + 0.5) * s.nav_cell_m, jnp.float32)
        cost = np.asarray(reachable_goal_cost(cm, xy, params, s))
        departure = departure_cells(jnp.asarray(robot), params, s)
        reached = np.asarray(reachable_cells(cm, jnp.asarray(robot), 100, departure))
        assert bool(field.reachable) == escape
        assert (cost[goal[0], goal[1]] < 1.0) == escape
        if not escape:
            assert reached.sum() == 1  # the robot's own cell
        else:
            assert reached.sum() > 100**2
            value = float(field.values[robot[0], robot[1]])
            assert 5.0 <= value < 5.0 * (1 + float(params.nav_cost_weight))


@pytest.fixture(scope="module")
def drive(setup):
    _, static, params, template = setup
    geoms = collision_geoms(template.model, template.robot_body)

    def run(boxes, start, goal):
        _, model, data = world(setup, boxes, start=start)
        fn = jax.jit(
            lambda d, g: navigate(
                model, d, empty_map(static), g, jnp.asarray(True), geoms, params, static
            )
        )
        return fn(data, jnp.asarray(goal, jnp.float32))

    return run


def assert_no_contact(trail: np.ndarray, boxes, radius: float) -> None:
    clearance = box_distance(trail, boxes + OUTER_WALLS)
    assert clearance.min() > radius, clearance.min()


@pytest.mark.parametrize(
    "boxes, start, goal",
    [
        (U_SHAPE, (10.0, 2.2, 0.0), (10.0, 4.5, 1.0)),
        (DOOR, (4.0, 5.0, 0.0), (4.0, 15.0, -2.0)),
    ],
    ids=["behind a U", "through a door"],
)
def test_controller_reaches_the_goal_without_contact(setup, drive, boxes, start, goal):
    _, static, params, _ = setup
    data, log_odds, motion = drive(boxes, start, goal)
    pose = np.asarray(data.qpos[:3])
    assert bool(motion.reached) and not bool(motion.stalled) and not bool(motion.unreachable)
    assert np.hypot(*(pose[:2] - goal[:2])) <= float(params.nav_goal_tolerance) + 1e-3
    assert abs((pose[2] - goal[2] + np.pi) % (2 * np.pi) - np.pi) < 0.03
    direct = np.hypot(goal[0] - start[0], goal[1] - start[1])
    assert float(motion.path_m) > direct + 1.0  # it went around, not through
    assert_no_contact(np.asarray(motion.trail), boxes, float(params.robot_radius) - 0.02)


def test_an_enclosed_goal_is_reported_unreachable(setup, drive):
    """The pen's far walls are hidden at first (unknown space is free), so the robot sets
    off; once its scans close the pen the action ends as unreachable, well before its
    timeout and without contact."""
    _, _, params, _ = setup
    data, _, motion = drive(ENCLOSURE, (10.0, 5.0, 0.0), (16.0, 15.0, 0.0))
    assert bool(motion.unreachable) and not bool(motion.reached) and not bool(motion.stalled)
    assert float(motion.elapsed_s) < float(params.action_timeout) + 30.0
    assert_no_contact(np.asarray(motion.trail), ENCLOSURE, float(params.robot_radius) - 0.02)


def test_belief_cell_geodesic_goes_round_walls(setup):
    """All-pairs distances on the 1 m belief grid: straight where open, around a wall with
    one gap otherwise, and reaching a closed cell (a target on furniture) from its side."""
    _, static, _, _ = setup
    side = static.nav_side
    passable = np.ones((side, side), bool)
    passable[90:110, :] = False  # a wall across y in [9, 11] m
    passable[90:110, 0:10] = True  # with a gap at x in [0, 1] m
    passable[20:30, 150:160] = False  # a closed belief cell at (15.5, 2.5)
    cm = Costmap(
        jnp.zeros((side, side)),
        jnp.zeros((side, side)),
        jnp.zeros((side, side)),
        jnp.asarray(passable),
    )
    geo = np.asarray(jax.jit(lambda c: belief_cell_geodesic(c, static))(cm))
    n = static.grid_side

    def cell(x, y):
        return y * n + x

    assert geo.shape == (n * n, n * n)
    np.testing.assert_allclose(geo, geo.T, atol=1e-4)
    assert geo[cell(3, 3), cell(8, 3)] == pytest.approx(5.0)
    # across the wall: (10, 8) -> (10, 11) must go round through the gap at x = 0
    detour = geo[cell(10, 8), cell(10, 11)]
    assert detour > 18.0
    # the gap's own cells are open: straight through
    assert geo[cell(0, 8), cell(0, 11)] == pytest.approx(3.0)
    assert geo[cell(15, 0), cell(15, 2)] == pytest.approx(2.0)
    assert geo[cell(15, 2), cell(15, 4)] == pytest.approx(2.0)


def test_contact_probe_equals_mj_ray_and_marks_only_what_is_there(setup):
    """A robot pressed against the end of the door's wall, heading into the door. The probe's
    rays equal C MuJoCo's mj_ray at the same heights (the low box beside it included); its
    marks all lie on the wall, while the bumper arc also marks cells in the open door."""
    _, static, params, template = setup
    boxes = DOOR + [((9.3, 9.375, 0.1), (0.1, 0.075, 0.1))]  # a low box to its right
    pose = (8.95, 9.6, np.pi / 3)
    layout, model, data = world(setup, boxes, start=pose)
    geoms = collision_geoms(template.model, template.robot_body)
    reach = float(params.robot_radius) + static.nav_cell_m
    pose_j = jnp.asarray(pose, jnp.float32)
    points, hit = jax.jit(lambda d: contact_probe(model, d, pose_j, geoms, reach, static))(data)

    bearings = pose[2] + np.linspace(-PROBE_ARC_RAD, PROBE_ARC_RAD, PROBE_BEARINGS)
    dist = np.concatenate(
        [
            c_ray_distances(setup, layout, pose, level * static.nav_height_m, bearings)
            for level in PROBE_LEVELS
        ]
    )
    expected_hit = dist <= reach
    level_dir = np.tile(
        np.stack([np.cos(bearings), np.sin(bearings)], axis=1), (len(PROBE_LEVELS), 1)
    )
    expected_points = np.asarray(pose[:2]) + (dist[:, None] + PROBE_DEPTH_M) * level_dir
    np.testing.assert_array_equal(np.asarray(hit), expected_hit)
    assert expected_hit[:PROBE_BEARINGS].sum() > expected_hit[-PROBE_BEARINGS:].sum() > 0
    np.testing.assert_allclose(
        np.asarray(points)[expected_hit], expected_points[expected_hit], atol=1e-4
    )

    cell = static.nav_cell_m

    def marked_centres(log_odds):
        iy, ix = np.nonzero(np.asarray(log_odds) > 0)
        return np.stack([(ix + 0.5) * cell, (iy + 0.5) * cell], axis=1)

    contact_map = mark_contact(empty_map(static), pose_j, points, hit, params, static)
    contact = marked_centres(contact_map)
    cells = np.floor(np.asarray(points)[expected_hit] / cell).astype(int)
    assert set(map(tuple, contact.round(2))) == {
        (round((ix + 0.5) * cell, 2), round((iy + 0.5) * cell, 2)) for ix, iy in cells
    }
    twice = jnp.asarray([[9.95, 9.95], [9.95, 9.95]], jnp.float32)
    for mask in ([True, False], [False, True]):  # a point left out does not undo one kept
        pinned = pin_occupied(empty_map(static), twice, jnp.asarray(mask), static)
        assert float(pinned[99, 99]) > 0 and int((np.asarray(pinned) != 0).sum()) == 1
    arc_map = mark_bump(empty_map(static), pose_j, params, static)
    arc = marked_centres(arc_map)
    assert len(contact) >= 3
    assert box_distance(contact, boxes + OUTER_WALLS).max() <= cell * np.sqrt(0.5) + 1e-6
    assert box_distance(arc, boxes + OUTER_WALLS).max() > 0.15  # the arc reaches into the door
    nothing = mark_contact(empty_map(static), pose_j, points, hit & False, params, static)
    np.testing.assert_array_equal(np.asarray(nothing), np.asarray(arc_map))


@pytest.mark.parametrize(
    "bumper, marks",
    [(True, "arc"), (True, "contact"), (False, "arc")],
    ids=["bumper arc", "bumper contact", "no bumper"],
)
def test_a_stall_against_what_the_laser_misses_is_remembered(setup, bumper, marks):
    """The robot drives into a box below the scan plane and stalls. With ``nav.bumper`` the
    stall pins cells occupied (an arc ahead, or where the contact probe touches the box), so
    a later action to the same goal goes round; without it every action pushes into the box
    again."""
    config, _, params, template = setup
    overrides = [f"nav.bumper={str(bumper).lower()}", f"nav.bumper_marks={marks}"]
    static = static_of(load_config("paper.toml", [f"scene.furniture={SLOTS}", *overrides]))
    geoms = collision_geoms(template.model, template.robot_body)
    _, model, data = world(setup, LOW_BOX, start=(10.0, 2.2, np.pi / 2))
    goal = jnp.asarray((10.0, 6.0, np.pi / 2), jnp.float32)
    fn = jax.jit(lambda d, m: navigate(model, d, m, goal, jnp.asarray(True), geoms, params, static))
    log_odds, motions = empty_map(static), []
    for _ in range(4):
        data, log_odds, motion = fn(data, log_odds)
        motions.append(motion)
        if bool(motion.reached):
            break
    assert bool(motions[0].stalled)  # the map could not show the box
    if bumper:
        assert bool(motions[-1].reached) and len(motions) <= 3
        assert np.hypot(*(np.asarray(data.qpos[:2]) - np.asarray(goal[:2]))) <= 0.11
        assert_no_contact(np.asarray(motions[-1].trail), LOW_BOX, float(params.robot_radius) - 0.05)
    else:
        assert all(bool(m.stalled) and not bool(m.reached) for m in motions)


def test_a_low_laser_goes_round_the_box_without_a_stall(setup, low_laser_static):
    """The same box and goal with a second scan plane at 0.1 m: the first action's map shows
    the box, and the robot reaches the goal round it without touching it."""
    _, _, params, template = setup
    static = low_laser_static
    geoms = collision_geoms(template.model, template.robot_body)
    _, model, data = world(setup, LOW_BOX, start=(10.0, 2.2, np.pi / 2))
    goal = jnp.asarray((10.0, 6.0, np.pi / 2), jnp.float32)
    data, _, motion = jax.jit(
        lambda d, m: navigate(model, d, m, goal, jnp.asarray(True), geoms, params, static)
    )(data, empty_map(static))
    assert not bool(motion.stalled) and bool(motion.reached)
    assert np.hypot(*(np.asarray(data.qpos[:2]) - np.asarray(goal[:2]))) <= 0.11
    assert_no_contact(np.asarray(motion.trail), LOW_BOX, float(params.robot_radius) - 0.05)
