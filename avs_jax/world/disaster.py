"""The "disaster" family: the office building after an earthquake, with four humans to find.

A layout (seed, layout index) draws the building plan with broken partitions, fallen wall
fragments, overturned and broken furniture, rubble piles and scattered small debris and
broken glass, in greys, browns and beiges with many skin-like tones on purpose. The trial's
target index is a placement variant of the four humans lying on the floor (two of them with
a board across their legs, resting on debris blocks); the start index picks one of the
poses by the windows and doors.
"""

from __future__ import annotations

import numpy as np

from avs_jax.config import ConfigError
from avs_jax.world.building import (
    WALL_COLOURS,
    WALL_HALF_T,
    WALL_HEIGHT,
    WOOD,
    Floor,
    Piece,
    door_poses,
    door_zones,
    draw_plan,
    jitter,
    outer_walls,
    partition_segments,
    place_piece,
    wall,
    window_poses,
)
from avs_jax.world.layout import (
    SIZE_M,
    Inventory,
    Layout,
    LayoutBuilder,
    axis_quat,
    check_seed,
    quat_mat,
    quat_mul,
    rng_of,
    yaw_quat,
)

DEBRIS = [
    (0.5, 0.5, 0.5),
    (0.65, 0.63, 0.6),
    (0.38, 0.37, 0.36),
    (0.45, 0.33, 0.22),
    (0.55, 0.4, 0.28),
    (0.8, 0.7, 0.55),
    (0.85, 0.75, 0.62),
    (0.87, 0.67, 0.52),
    (0.76, 0.57, 0.42),
    (0.93, 0.78, 0.65),
    (0.7, 0.5, 0.38),
]
"""Debris colours: greys, browns, beiges and, on purpose, many skin-like tones."""
SKIN = [(0.96, 0.8, 0.69), (0.87, 0.67, 0.52), (0.76, 0.57, 0.42), (0.55, 0.38, 0.26)]
SHIRTS = [(0.2, 0.3, 0.6), (0.7, 0.15, 0.15), (0.3, 0.5, 0.3), (0.85, 0.85, 0.8), (0.9, 0.6, 0.1)]
TROUSERS = [(0.15, 0.15, 0.25), (0.35, 0.3, 0.25), (0.2, 0.25, 0.4), (0.3, 0.3, 0.3)]
GLASS = (0.78, 0.86, 0.9)
HUMANS = 4
HUMAN_PARTS = ("sphere", "ellipsoid", "ellipsoid") + ("capsule",) * 8 + ("sphere", "sphere")
INVENTORY = Inventory(
    pool=(
        ("box", True, 76),
        ("box", False, 240),
        ("capsule", False, 12),
        ("ellipsoid", False, 90),
    ),
    targets=(HUMAN_PARTS,) * HUMANS,
)
REFERENCE_LAYOUTS = 1
START_POSES = 7
UNDER_DEBRIS = 2
HUMAN_SPOT = 1.3
HUMAN_SPOTS = 8
"""Humans 0 and 1 lie with a board across their legs."""


def _colour(rng, palette, amount=0.08):
    return jitter(rng, palette[int(rng.integers(len(palette)))], amount)


def _resting_z(kind: str, size, quat) -> float:
    """Height of the centre of a geom of orientation ``quat`` resting on the floor."""
    r = quat_mat(quat)
    if kind == "ellipsoid":
        return float(np.sqrt(np.sum((r[2] * np.asarray(size)) ** 2)))
    return float(np.sum(np.abs(r[2]) * np.asarray(size)))


def _random_quat(rng) -> np.ndarray:
    q = rng.normal(size=4)
    return q / np.linalg.norm(q)


def start_candidates(plan) -> list[np.ndarray]:
    """The poses by windows and doors, alternating, in a fixed order."""
    windows, doors = window_poses(), door_poses(plan)
    out = []
    for i in range(max(len(windows), len(doors))):
        out += [p for p in (windows[i : i + 1] + doors[i : i + 1])]
    return out


def broken_partitions(b: LayoutBuilder, rng, plan, floor: Floor) -> None:
    colour = WALL_COLOURS[int(rng.integers(len(WALL_COLOURS)))]
    for lo, hi in partition_segments(plan):
        along = int(np.argmax(hi - lo))
        length = hi[along] - lo[along]
        cuts = np.sort(rng.uniform(0, length, int(rng.integers(1, 4))))
        edges = np.concatenate([[0.0], cuts, [length]])
        for a, c in zip(edges[:-1], edges[1:]):
            if c - a < 0.2:
                continue
            top = WALL_HEIGHT if rng.random() < 0.4 else rng.uniform(0.4, 2.2)
            if rng.random() < 0.2:
                continue  # a missing piece
            s_lo, s_hi = lo.copy(), hi.copy()
            s_lo[along], s_hi[along] = lo[along] + a, lo[along] + c
            wall(b, "wall/broken", s_lo, s_hi, 0.0, top, jitter(rng, colour, 0.05))
            floor.take((s_lo + s_hi) / 2, np.maximum((s_hi - s_lo) / 2, WALL_HALF_T), 0.0)


def wall_fragment(b: LayoutBuilder, rng, floor: Floor) -> None:
    half = np.array([rng.uniform(0.3, 0.8), WALL_HALF_T, rng.uniform(0.25, 0.5)])
    p = place_piece(b, rng, floor, "fragment", (half[0] + 0.1, half[2] + 0.1), gap=0.5)
    if p is None:
        return
    tilt = rng.uniform(1.2, 1.5)  # nearly flat, one edge propped up
    q = axis_quat((1, 0, 0), tilt)
    z = _resting_z("box", half, quat_mul(yaw_quat(p.yaw), q))
    p.add("slab", "box", (0, 0, z), half, _colour(rng, [WALL_COLOURS[0], *DEBRIS[:3]]), q)
    p.proxy((0, 0), (half[0] + 0.05, half[2] + 0.05), 2 * z)


def rubble_pile(b: LayoutBuilder, rng, floor: Floor) -> None:
    radius = rng.uniform(0.5, 1.1)
    p = place_piece(b, rng, floor, "rubble", (radius, radius), gap=0.6)
    if p is None:
        return
    height = rng.uniform(0.3, 0.7)
    for _ in range(int(rng.integers(8, 16))):
        r, a = radius * np.sqrt(rng.random()) * 0.8, rng.uniform(0, 2 * np.pi)
        kind = "box" if rng.random() < 0.65 else "ellipsoid"
        size = rng.uniform(0.06, 0.3, 3) * (1 - 0.5 * r / radius)
        q = _random_quat(rng)
        z = max(_resting_z(kind, size, q), height * (1 - r / radius))
        p.add("chunk", kind, (r * np.cos(a), r * np.sin(a), z), size, _colour(rng, DEBRIS), q)
    p.proxy((0, 0), (radius, radius), height)


def overturned_desk(b: LayoutBuilder, rng, floor: Floor) -> None:
    hx, hy = rng.uniform(0.6, 0.8), rng.uniform(0.35, 0.42)
    p = place_piece(b, rng, floor, "desk", (hx, hy), gap=0.7)
    if p is None:
        return
    top = _colour(rng, [WOOD[0], (0.92, 0.92, 0.9), (0.55, 0.56, 0.58)])
    p.box("top", (0, 0, 0.015), (hx, hy, 0.015), top)
    for sx in (-1, 1):
        for sy in (-1, 1):
            if rng.random() < 0.25:
                continue  # a broken-off leg
            p.box(
                "leg",
                (sx * (hx - 0.04), sy * (hy - 0.04), 0.03 + 0.355),
                (0.025, 0.025, 0.355),
                (0.12, 0.12, 0.13),
            )
    p.proxy((0, 0), (hx, hy), 0.75)


def fallen_bookcase(b: LayoutBuilder, rng, floor: Floor) -> None:
    hx, hz, hy = rng.uniform(0.4, 0.6), rng.uniform(0.8, 1.0), 0.17
    p = place_piece(b, rng, floor, "bookcase", (hx + 0.45, hz + 0.45), gap=0.6)
    if p is None:
        return
    wood = _colour(rng, WOOD)
    p.box("carcass", (0, 0, hy), (hx, hz, hy), wood)  # lying on its back
    for _ in range(int(rng.integers(6, 14))):
        half = np.array(
            [rng.uniform(0.08, 0.12), rng.uniform(0.06, 0.09), rng.uniform(0.012, 0.03)]
        )
        q = yaw_quat(rng.uniform(-np.pi, np.pi))
        side = rng.choice([-1, 1])
        xy = (
            rng.uniform(-hx, hx) + side * (hx + 0.25) * (rng.random() < 0.5),
            side * (hz + 0.2 + 0.15 * rng.random()),
        )
        p.add("book", "box", (xy[0], xy[1], half[2]), half, _colour(rng, DEBRIS + SHIRTS), q)
    p.proxy((0, 0), (hx, hz), 2 * hy)


def tipped_chair(b: LayoutBuilder, rng, floor: Floor) -> None:
    p = place_piece(b, rng, floor, "chair", (0.5, 0.45), gap=0.5)
    if p is None:
        return
    colour = _colour(rng, [(0.12, 0.12, 0.13), (0.12, 0.25, 0.7), (0.45, 0.45, 0.48)])
    p.box("seat", (0, 0, 0.23), (0.04, 0.22, 0.23), colour)  # on its back
    p.box("back", (0.32, 0, 0.03), (0.22, 0.22, 0.03), colour)
    p.add(
        "post",
        "capsule",
        (-0.2, 0, 0.2),
        (0.03, 0.16),
        (0.1, 0.1, 0.1),
        axis_quat((0, 1, 0), np.pi / 2),
    )
    p.proxy((0.05, 0), (0.45, 0.25), 0.5)


def tipped_cabinet(b: LayoutBuilder, rng, floor: Floor) -> None:
    hx, hy, hz = rng.uniform(0.3, 0.45), rng.uniform(0.22, 0.3), rng.uniform(0.4, 0.55)
    p = place_piece(b, rng, floor, "cabinet", (hz + 0.1, hx), gap=0.6)
    if p is None:
        return
    colour = _colour(rng, [(0.6, 0.6, 0.62), WOOD[1]])
    p.box("body", (0, 0, hy), (hz, hx, hy), colour)
    p.box("drawer", (hz + 0.12, 0, 0.1), (0.12, hx - 0.05, 0.1), jitter(rng, colour, 0.1))
    p.proxy((0.05, 0), (hz + 0.1, hx), 2 * hy)


def scattered(b: LayoutBuilder, rng, floor: Floor, count: int, glass: bool) -> None:
    """Small debris (or glass shards) lying on free floor, visual only."""
    for _ in range(count):
        xy = rng.uniform(0.3, SIZE_M - 0.3, 2)
        if glass:
            half = np.array([rng.uniform(0.03, 0.08), rng.uniform(0.02, 0.05), 0.003])
            q = yaw_quat(rng.uniform(-np.pi, np.pi))
            kind, colour, label = "box", jitter(rng, GLASS, 0.05), "glass"
        else:
            half = rng.uniform(0.02, 0.08, 3)
            q = _random_quat(rng)
            kind = "box" if rng.random() < 0.6 else "ellipsoid"
            colour, label = _colour(rng, DEBRIS), "debris"
        reach = np.full(2, np.max(half))
        if not floor.fits(xy, reach, gap=0.02):
            continue
        floor.take(xy, reach, 0.02)
        z = _resting_z(kind, half, q)
        b.add(b.new_piece(), f"{label}/piece", kind, (xy[0], xy[1], z), half, colour, q)


def _limb(start, angle, length):
    d = np.array([np.cos(angle), np.sin(angle)])
    return np.asarray(start) + d * length / 2, np.asarray(start) + d * length, d


def human_parts(rng) -> list[tuple[str, str, np.ndarray, np.ndarray, np.ndarray, np.ndarray]]:
    """A human lying on its back along local +x (head first): (kind, part label, local
    centre (3,), size (3,), colour (3,), local quat (4,)) in HUMAN_PARTS order."""
    skin = jitter(rng, SKIN[int(rng.integers(len(SKIN)))], 0.04)
    shirt = _colour(rng, SHIRTS)
    trousers = _colour(rng, TROUSERS)
    flat = np.array([1.0, 0, 0, 0])
    parts = [
        ("sphere", "skin", (0.8, 0, 0.1), (0.1, 0, 0), skin, flat),
        ("ellipsoid", "shirt", (0.42, 0, 0.11), (0.27, 0.19, 0.11), shirt, flat),
        ("ellipsoid", "trousers", (0.06, 0, 0.1), (0.13, 0.17, 0.1), trousers, flat),
    ]

    def capsule(label, centre, d, r, length, colour):
        q = quat_mul(yaw_quat(np.arctan2(d[1], d[0])), axis_quat((0, 1, 0), np.pi / 2))
        return ("capsule", label, (centre[0], centre[1], r), (r, length / 2 - r, 0), colour, q)

    legs, arms, hands = [], [], []
    for side in (-1, 1):
        spread = rng.uniform(0.0, 0.3)
        mid, knee, d = _limb((-0.02, side * 0.09), np.pi - side * spread, 0.42)
        legs.append(capsule("trousers", mid, d, 0.075, 0.42, trousers))
        mid, _, d = _limb(knee, np.pi - side * (spread + rng.uniform(-0.1, 0.15)), 0.42)
        legs.append(capsule("trousers", mid, d, 0.055, 0.42, trousers))
        raise_ = rng.uniform(0.1, 1.8) if rng.random() < 0.5 else rng.uniform(0.0, 0.2)
        angle = np.pi - side * (0.15 + raise_) if raise_ < 1.0 else side * (np.pi - raise_)
        mid, elbow, d = _limb((0.62, side * 0.22), angle, 0.28)
        arms.append(capsule("shirt", mid, d, 0.05, 0.28, shirt))
        angle2 = angle + side * rng.uniform(-0.3, 0.3)
        mid, wrist, d = _limb(elbow, angle2, 0.26)
        arms.append(capsule("skin", mid, d, 0.043, 0.26, skin))
        hand = wrist + d * 0.04
        hands.append(("sphere", "skin", (hand[0], hand[1], 0.045), (0.045, 0, 0), skin, flat))
    return parts + legs + arms + hands


def place_humans(b: LayoutBuilder, rng, spots: list[np.ndarray]) -> np.ndarray:
    """Four humans, each in one of the floor ``spots`` reserved for them (centres (2,),
    squares of half-size HUMAN_SPOT); (4, 3) centres."""
    centres = []
    chosen = rng.choice(len(spots), HUMANS, replace=False)
    for t in range(HUMANS):
        parts = human_parts(rng)
        corners = np.concatenate(
            [
                np.asarray(c)[None, :2]
                + np.array([[-1, -1], [-1, 1], [1, -1], [1, 1]])
                * (np.asarray(s)[:2].max() + (s[1] if k == "capsule" else 0))
                for k, _, c, s, _, _ in parts
            ]
        )
        lo, hi = corners.min(0), corners.max(0)
        under = t < UNDER_DEBRIS
        width = max(abs(lo[1]), abs(hi[1])) + (0.28 if under else 0.0)
        half = np.array([(hi[0] - lo[0]) / 2, width])
        mid = np.array([(hi[0] + lo[0]) / 2, 0.0])
        for _ in range(500):
            yaw = rng.uniform(-np.pi, np.pi)
            rot = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
            if np.all(np.abs(rot) @ half <= HUMAN_SPOT):
                break
        else:
            raise ConfigError("disaster layout: a human does not fit its floor spot")
        c = spots[chosen[t]] - rot @ mid
        p = Piece(b, f"target{t}", c, yaw)
        q0 = yaw_quat(yaw)
        for kind, label, local, size, colour, quat in parts:
            b.add_target(t, kind, p.world(local), size, colour, quat_mul(q0, quat), part=label)
        p.proxy(mid, half - (0.28 if under else 0.0) * np.array([0, 1]), 0.22)
        if under:
            debris = Piece(b, "debris over human", c, yaw)
            x = -0.6
            block = np.array([0.12, 0.1, 0.1])
            y = width - 0.28 + block[1] + 0.03
            for side in (-1, 1):
                debris.box("block", (x, side * y, block[2]), block, _colour(rng, DEBRIS))
                debris.proxy((x, side * y), block[:2], 2 * block[2])
            debris.box(
                "board", (x, 0, 2 * block[2] + 0.02), (0.13, y + block[1], 0.02), _colour(rng, WOOD)
            )
        centres.append(p.world(mid.tolist() + [0.1]))
    return np.array(centres, np.float32)


def _ruined(
    seed: int, layout: int
) -> tuple[LayoutBuilder, Floor, list[np.ndarray], list[np.ndarray]]:
    rng = rng_of(seed, layout, 21)
    b = LayoutBuilder(INVENTORY)
    plan = draw_plan(rng)
    b.rooms = plan.rooms
    outer_walls(b, rng)
    starts = start_candidates(plan)
    keep_out = door_zones(plan, depth=1.0) + [(s[:2], np.array([0.8, 0.8])) for s in starts]
    floor = Floor((0.0, 0.0, SIZE_M, SIZE_M), keep_out)
    broken_partitions(b, rng, plan, floor)
    spots = []
    for _ in range(HUMAN_SPOTS):
        placed = floor.place(rng, (HUMAN_SPOT, HUMAN_SPOT), gap=0.3)
        if placed is not None:
            spots.append(placed[0])
    if len(spots) < HUMANS:
        raise ConfigError(f"disaster layout {layout}: no floor left for {HUMANS} humans")
    for make, count in (
        (rubble_pile, int(rng.integers(5, 8))),
        (wall_fragment, int(rng.integers(4, 7))),
        (overturned_desk, int(rng.integers(4, 7))),
        (fallen_bookcase, int(rng.integers(2, 4))),
        (tipped_chair, int(rng.integers(4, 8))),
        (tipped_cabinet, int(rng.integers(2, 4))),
    ):
        for _ in range(count):
            make(b, rng, floor)
    return b, floor, starts, spots


def make_disaster(seed: int, layout: int, target: int, start: int, robot_radius: float) -> Layout:
    """One disaster world: layout ``layout``'s ruins, human placement variant ``target`` and
    start pose ``start`` (one of the window and door poses)."""
    seed = check_seed(seed, "scene.seed")
    layout = check_seed(layout, "layout")
    b, floor, starts, spots = _ruined(seed, layout)
    if not 0 <= start < START_POSES:
        raise ConfigError(
            f"trials.starts: the disaster family has {START_POSES} start poses, asked for "
            f"start {start}"
        )
    rng = rng_of(seed, layout, 22, target)
    centres = place_humans(b, rng, spots)
    scattered(b, rng, floor, 300, glass=False)
    scattered(b, rng, floor, 150, glass=True)
    b.trim(rng, single=("glass/piece", "debris/piece", "/book", "/chunk"), whole=())
    free = [s for s in starts if b.is_free(s[:2], robot_radius + 0.25)]
    if len(free) < START_POSES:
        raise ConfigError(f"disaster layout {layout}: only {len(free)} free start poses")
    return b.build(centres, np.ones(HUMANS, bool), np.asarray(free[start], np.float32)[None])
