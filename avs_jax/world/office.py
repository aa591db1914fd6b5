"""The "office" family: a cluttered office floor with three small targets.

A layout (seed, layout index) draws the building plan, gives the four rooms the roles open
office, lounge, library and meeting room, and fills them with composite furniture: desks
with chairs, monitors, keyboards and desk clutter; green sofas around a coffee table;
bookcases full of books of many colours; cabinets, plants, blue bins and vases, beer
bottles, lamps and cardboard boxes. The trial's target index picks the object (red biscuit
box, green glue bottle, blue figurine); the start index draws its placement on a free spot
of a support surface (a desk, a table, a shelf or the coffee table) and the robot's start.

Dimensions are in metres. A part is given by its centre in its piece's frame (x, y
horizontal, a piece against a wall has its back towards -y; z up from the floor) and its
size: half-extents for boxes and ellipsoids, (radius, half-length) for capsules, (radius,)
for spheres; small items on a support are placed in world axes.

The module runs over 600 lines because every furniture builder spells out its parts;
splitting the builders up would only scatter one scene family over several files.
"""

from __future__ import annotations

import numpy as np

from avs_jax.config import ConfigError
from avs_jax.world.building import (
    PASSAGE,
    WALL_COLOURS,
    WALL_HEIGHT,
    WOOD,
    Floor,
    Piece,
    Support,
    door_zones,
    draw_plan,
    jitter,
    outer_walls,
    partition_segments,
    place_piece,
    wall,
)
from avs_jax.world.layout import (
    Inventory,
    Layout,
    LayoutBuilder,
    axis_quat,
    check_seed,
    free_pose,
    quat_mul,
    rng_of,
)

BLUE = (0.12, 0.25, 0.78)
FIGURINE_BLUE = (0.1, 0.24, 0.82)
GLUE_GREEN = (0.3, 0.78, 0.12)
BISCUIT_RED = (0.86, 0.1, 0.07)
TOP_COLOURS = [WOOD[0], (0.92, 0.92, 0.9), (0.55, 0.56, 0.58), (0.2, 0.32, 0.62)]
SOFA_GREEN = (0.12, 0.36, 0.24)
FOLIAGE = [(0.12, 0.3, 0.1), (0.18, 0.35, 0.14), (0.1, 0.25, 0.15)]
BOOK_COLOURS = [
    (0.75, 0.12, 0.1),
    (0.1, 0.2, 0.6),
    (0.15, 0.45, 0.2),
    (0.85, 0.75, 0.2),
    (0.9, 0.9, 0.85),
    (0.15, 0.15, 0.15),
    (0.55, 0.3, 0.15),
    (0.5, 0.2, 0.45),
    (0.2, 0.55, 0.7),
    (0.85, 0.45, 0.15),
    (0.12, 0.3, 0.75),
]
CARDBOARD = (0.68, 0.52, 0.33)
BOTTLE_BROWN = (0.35, 0.18, 0.05)
DARK = (0.12, 0.12, 0.13)

TARGET_PARTS = (
    ("box", "box"),
    ("capsule", "capsule"),
    ("box", "capsule", "capsule", "ellipsoid", "capsule", "capsule", "sphere"),
)
TARGET_HALF = (np.array([0.09, 0.035]), np.array([0.035, 0.035]), np.array([0.06, 0.06]))
TARGET_HEIGHT = (0.24, 0.22, 0.3)
INVENTORY = Inventory(
    pool=(
        ("box", True, 100),
        ("box", False, 460),
        ("capsule", False, 48),
        ("ellipsoid", False, 64),
        ("sphere", False, 2),
    ),
    targets=TARGET_PARTS,
)
REFERENCE_LAYOUTS = 3
TARGET_NAMES = ("red biscuit box", "green glue bottle", "blue figurine")
CLUTTER = ("mug", "bottle", "vase", "lamp", "papers", "book", "bin", "keyboard", "monitor")
MIN_START_DISTANCE = 4.0
MAX_SUPPORT_Z = 1.0
"""Targets stand on surfaces at most this high (the camera is at 0.9 m)."""
TARGET_TRIES = 400
"""Draws of a support surface and spot before a target is declared unplaceable."""
TARGET_MARGIN = 0.02
"""Free border around a target's footprint on its support."""
TARGET_HEADROOM = 0.03
"""Free height a support needs above a target."""
START_CLEARANCE = 0.25
"""Added to the robot's radius for the clearance of its start pose from the boxes."""
FURNITURE_STREAM, TRIAL_STREAM = 11, 12
"""Ids of the random streams for a layout's furniture and for a trial's target and start."""

DESK_HEIGHT = 0.74
"""Height of desk and table tops."""
CHAIR_ROOM = 0.55
"""Added to a desk's half-depth for its floor footprint, which holds its chair too."""
SMALL_GAP = 0.6
"""Free floor kept around small pieces (plants, lamps, boxes, bins), less than a passage."""
SHELF_SPACING = 0.38
"""Vertical distance between a bookcase's boards."""
BOARD_HALF_T = 0.018
"""Half-thickness of bookcase sides, top and boards (the bottom board's is 0.06)."""


def _down(rng, colour, amount: float = 0.08):
    return jitter(rng, colour, amount)


def desk_unit(b: LayoutBuilder, rng, floor: Floor, supports: list[Support]) -> bool:
    """A desk (top half-size hx x hy) with legs, a modesty panel, a drawer pedestal on one
    side, a chair in front, a monitor, a keyboard and 1 to 3 clutter items."""
    hx, hy, h = rng.uniform(0.6, 0.8), rng.uniform(0.35, 0.42), DESK_HEIGHT
    p = place_piece(b, rng, floor, "desk", (hx, hy + CHAIR_ROOM))
    if p is None:
        return False
    top = _down(rng, TOP_COLOURS[rng.integers(len(TOP_COLOURS))])
    dy = 0.275  # the desk sits at the back of the footprint, the chair in front
    p.box("top", (0, dy, h - 0.015), (hx, hy, 0.015), top)  # a 3 cm top
    for sx in (-1, 1):
        for sy in (-1, 1):
            p.box(  # 5 cm square legs, 4 cm in from the corners, up to the top
                "leg",
                (sx * (hx - 0.04), dy + sy * (hy - 0.04), (h - 0.03) / 2),
                (0.025, 0.025, (h - 0.03) / 2),
                DARK,
            )
    # modesty panel on the side away from the chair, 0.2-0.7 m up; drawer pedestal 0.03-0.63 m
    # up under one end
    p.box("panel", (0, dy + hy - 0.03, 0.45), (hx - 0.07, 0.01, 0.25), _down(rng, top))
    side = rng.choice([-1, 1])
    p.box(
        "drawers",
        (side * (hx - 0.25), dy, 0.33),
        (0.2, hy - 0.06, 0.3),
        _down(rng, (0.6, 0.6, 0.62)),
    )
    p.proxy((0, dy), (hx, hy), h)
    # the chair's centre 0.15 m beyond the desk's edge, up to 0.2 m off-centre (the drawn turn
    # is not applied by chair())
    chair(p, rng, (rng.uniform(-0.2, 0.2), dy - hy - 0.15), np.pi * rng.uniform(-0.1, 0.1))
    p.proxy((0, dy - hy - 0.17), (0.28, 0.25), 0.5)
    s = p.support((0, dy), (hx, hy), h, 1.0, "desk")  # 1 m free above the top
    supports.append(s)
    items = [monitor, keyboard]
    items += list(
        rng.choice([mug, beer_bottle, papers, book_stack, desk_lamp, vase], size=rng.integers(1, 4))
    )
    for item in items:
        item(b, rng, s)
    return True


def chair(p: Piece, rng, local_xy, turn: float) -> None:
    """An office chair at ``local_xy`` of piece ``p``, its backrest towards local -y: seat
    0.42-0.5 m up, backrest up to 0.97 m, a post and a round foot. ``turn`` is not applied."""
    colour = _down(rng, [DARK, BLUE, (0.45, 0.45, 0.48), (0.5, 0.1, 0.1)][rng.integers(4)])
    x, y = local_xy
    p.add("seat", "box", (x, y, 0.46), (0.23, 0.22, 0.04), colour)
    p.add("back", "box", (x, y - 0.2, 0.75), (0.22, 0.03, 0.22), colour)
    p.add("post", "capsule", (x, y, 0.24), (0.03, 0.16), DARK)
    p.add("base", "ellipsoid", (x, y, 0.04), (0.26, 0.26, 0.035), DARK)


def monitor(b, rng, s: Support) -> None:
    """A screen (0.54 x 0.34 m) on a stand and foot, on a 0.28 x 0.1 m half-footprint."""
    xy = s.spot(rng, (0.28, 0.1))
    if xy is None:
        return
    s.take(xy, (0.28, 0.1))
    q = (1.0, 0, 0, 0)
    piece = b.new_piece()
    z = s.z
    b.add(piece, "monitor/foot", "box", (xy[0], xy[1], z + 0.01), (0.12, 0.09, 0.01), DARK, q)
    b.add(piece, "monitor/stand", "box", (xy[0], xy[1], z + 0.12), (0.02, 0.02, 0.1), DARK, q)
    b.add(piece, "monitor/screen", "box", (xy[0], xy[1], z + 0.36), (0.27, 0.02, 0.17), DARK, q)


def keyboard(b, rng, s: Support) -> None:
    """A keyboard (0.44 x 0.14 m) and a mouse 0.3 m from it along x, light grey 30 % of the
    time."""
    xy = s.spot(rng, (0.3, 0.09))
    if xy is None:
        return
    s.take(xy, (0.3, 0.09))
    colour = (0.85, 0.85, 0.85) if rng.random() < 0.3 else DARK
    piece = b.new_piece()
    b.add(piece, "keyboard", "box", (xy[0] - 0.06, xy[1], s.z + 0.012), (0.22, 0.07, 0.012), colour)
    b.add(
        piece, "mouse", "ellipsoid", (xy[0] + 0.24, xy[1], s.z + 0.015), (0.03, 0.05, 0.015), colour
    )


def mug(b, rng, s: Support) -> None:
    """A mug: an upright capsule of radius 4 cm, 0.12 m high."""
    xy = s.spot(rng, (0.05, 0.05))
    if xy is None:
        return
    s.take(xy, (0.05, 0.05))
    colour = _down(rng, BOOK_COLOURS[rng.integers(len(BOOK_COLOURS))])
    b.add(b.new_piece(), "mug", "capsule", (xy[0], xy[1], s.z + 0.06), (0.04, 0.02), colour)


def beer_bottle(b, rng, s: Support) -> None:
    """A bottle 0.26 m high (body and neck), brown 70 % of the time, else green; needs 0.3 m
    of headroom."""
    xy = s.spot(rng, (0.04, 0.04))
    if xy is None or s.headroom < 0.3:
        return
    s.take(xy, (0.04, 0.04))
    colour = _down(rng, BOTTLE_BROWN if rng.random() < 0.7 else (0.1, 0.3, 0.12))
    piece = b.new_piece()
    b.add(piece, "bottle/body", "capsule", (xy[0], xy[1], s.z + 0.1), (0.032, 0.068), colour)
    b.add(piece, "bottle/neck", "capsule", (xy[0], xy[1], s.z + 0.215), (0.013, 0.035), colour)


def papers(b, rng, s: Support) -> None:
    """A 2 cm pile of A4-sized paper (0.3 x 0.21 m), turned up to 0.4 rad."""
    xy = s.spot(rng, (0.16, 0.16))
    if xy is None:
        return
    s.take(xy, (0.16, 0.16))
    q = axis_quat((0, 0, 1), rng.uniform(-0.4, 0.4))
    b.add(
        b.new_piece(),
        "papers",
        "box",
        (xy[0], xy[1], s.z + 0.01),
        (0.15, 0.105, 0.01),
        (0.95, 0.95, 0.93),
        q,
    )


def book_stack(b, rng, s: Support) -> None:
    """2 to 4 books (0.24 x 0.18 m, 3 to 6 cm thick) lying on each other, each turned a
    little."""
    xy = s.spot(rng, (0.16, 0.16))
    if xy is None:
        return
    s.take(xy, (0.16, 0.16))
    piece, z = b.new_piece(), s.z
    for _ in range(int(rng.integers(2, 5))):
        t = rng.uniform(0.015, 0.03)
        colour = _down(rng, BOOK_COLOURS[rng.integers(len(BOOK_COLOURS))])
        q = axis_quat((0, 0, 1), rng.uniform(-0.3, 0.3))
        b.add(piece, "book", "box", (xy[0], xy[1], z + t), (0.12, 0.09, t), colour, q)
        z += 2 * t


def desk_lamp(b, rng, s: Support) -> None:
    """A lamp 0.45 m high: round foot, arm and shade; needs 0.5 m of headroom."""
    xy = s.spot(rng, (0.09, 0.09))
    if xy is None or s.headroom < 0.5:
        return
    s.take(xy, (0.09, 0.09))
    piece, z = b.new_piece(), s.z
    colour = _down(rng, [(0.9, 0.9, 0.88), DARK, (0.8, 0.6, 0.1)][rng.integers(3)])
    b.add(piece, "lamp/base", "ellipsoid", (xy[0], xy[1], z + 0.015), (0.08, 0.08, 0.015), colour)
    b.add(piece, "lamp/arm", "capsule", (xy[0], xy[1], z + 0.2), (0.012, 0.17), colour)
    b.add(piece, "lamp/shade", "ellipsoid", (xy[0], xy[1], z + 0.4), (0.09, 0.09, 0.05), colour)


def vase(b, rng, s: Support) -> None:
    """A vase 0.28 m high, blue 60 % of the time, else off-white; needs 0.3 m of headroom."""
    xy = s.spot(rng, (0.07, 0.07))
    if xy is None or s.headroom < 0.3:
        return
    s.take(xy, (0.07, 0.07))
    colour = _down(rng, BLUE if rng.random() < 0.6 else (0.85, 0.85, 0.8))
    piece = b.new_piece()
    b.add(piece, "vase/body", "ellipsoid", (xy[0], xy[1], s.z + 0.1), (0.065, 0.065, 0.1), colour)
    b.add(piece, "vase/neck", "capsule", (xy[0], xy[1], s.z + 0.22), (0.03, 0.03), colour)


def bookcase(b, rng, floor: Floor, supports: list[Support], low: bool = False) -> bool:
    """A bookcase against a wall, 0.34 m deep, with 4 or 5 shelves of books (``low``: a
    3-shelf "shelf" whose shelves carry small items half of the time)."""
    hx, hy = rng.uniform(0.4, 0.6), 0.17
    levels = 3 if low else int(rng.integers(4, 6))
    spacing = SHELF_SPACING
    height = 0.08 + levels * spacing  # 0.38 m per shelf and 8 cm more for plinth and top
    p = place_piece(
        b, rng, floor, "bookcase" if not low else "shelf", (hx, hy), against_wall=True, gap=PASSAGE
    )
    if p is None:
        return False
    wood = _down(rng, WOOD[rng.integers(len(WOOD))] if rng.random() < 0.7 else (0.9, 0.9, 0.88))
    t = BOARD_HALF_T
    for sx in (-1, 1):
        p.box("side", (sx * (hx - t), 0, height / 2), (t, hy, height / 2), wood)
    p.box("back", (0, -hy + 0.005, height / 2), (hx - 2 * t, 0.005, height / 2), _down(rng, wood))
    p.box("top", (0, 0, height - t), (hx - 2 * t, hy, t), wood)
    for k in range(levels):
        z = 0.06 + k * spacing  # board centre; the bottom board is a 0.12 m plinth
        p.box("board", (0, 0, z), (hx - 2 * t, hy, t if k else 0.06), wood)
        top = z + (t if k else 0.06)
        # headroom: the spacing less two half-boards and 2 cm; books get 2 cm less again
        s = p.support((0, 0.005), (hx - 2 * t, hy - 0.01), top, spacing - 2 * t - 0.02, "shelf")
        supports.append(s)
        if low and rng.random() < 0.5:
            for item in rng.choice([vase, beer_bottle, book_stack, storage_bin], size=2):
                item(b, rng, s)
        else:
            books_on(b, rng, p, hx - 2 * t, hy - 0.01, top, spacing - 2 * t - 0.04, s)
    p.proxy((0, 0), (hx, hy), height)
    return True


def books_on(b, rng, p: Piece, half_w: float, half_d: float, z: float, room: float, s: Support):
    """Books standing side by side along a shelf, with a few gaps left free.

    Each book is 2.4 to 6 cm thick, 50 to 95 % of ``room`` high and 60 to 100 % of the
    shelf deep (``half_d`` is its half-depth), flush with its front (+y); books are 2 mm
    apart, and about one place in 8 is a 0.22-0.34 m gap.
    """
    x = -half_w + 0.01
    while x < half_w - 0.03:
        if rng.random() < 0.12:
            x += rng.uniform(0.22, 0.34)  # a free gap
            continue
        w = rng.uniform(0.012, 0.03)
        if x + 2 * w > half_w:
            break
        h = rng.uniform(0.5, 0.95) * room / 2
        d = rng.uniform(0.6, 1.0) * half_d
        colour = _down(
            rng,
            BOOK_COLOURS[rng.integers(len(BOOK_COLOURS))],
        )
        p.box("book", (x + w, half_d - d, z + h), (w, d, h), colour)
        world = p.world((x + w, half_d - d, 0))[:2]
        s.take(world, np.abs(p.rot[:2, :2]) @ np.array([w, d]))
        x += 2 * w + 0.002


def storage_bin(b, rng, s: Support) -> None:
    """A blue storage box 0.26 x 0.22 x 0.18 m on a shelf or cabinet."""
    xy = s.spot(rng, (0.14, 0.12))
    if xy is None or s.headroom < 0.25:
        return
    s.take(xy, (0.14, 0.12))
    b.add(
        b.new_piece(),
        "bin",
        "box",
        (xy[0], xy[1], s.z + 0.09),
        (0.13, 0.11, 0.09),
        _down(rng, BLUE),
    )


def cabinet(b, rng, floor: Floor, supports: list[Support]) -> bool:
    """A cabinet against a wall, 0.75 to 1.1 m high, with 2 or 3 drawer fronts and handles
    and up to 2 items on top."""
    hx, hy, h = rng.uniform(0.3, 0.45), rng.uniform(0.22, 0.3), rng.uniform(0.75, 1.1)
    p = place_piece(b, rng, floor, "cabinet", (hx, hy), against_wall=True)
    if p is None:
        return False
    colour = _down(rng, [(0.6, 0.6, 0.62), WOOD[1], (0.85, 0.85, 0.82)][rng.integers(3)])
    p.box("body", (0, 0, h / 2), (hx, hy, h / 2), colour)
    drawers = int(rng.integers(2, 4))
    for k in range(drawers):
        z = h * (k + 0.5) / drawers
        p.box(  # 1 cm drawer fronts, 3 cm apart
            "front",
            (0, hy + 0.005, z),
            (hx - 0.02, 0.005, h / drawers / 2 - 0.015),
            _down(rng, colour),
        )
        p.box("handle", (0, hy + 0.015, z), (0.06, 0.008, 0.01), (0.75, 0.75, 0.78))
    p.proxy((0, 0), (hx, hy + 0.02), h)
    s = p.support((0, 0), (hx, hy), h, 1.0, "cabinet")
    supports.append(s)
    for item in rng.choice(
        [vase, beer_bottle, book_stack, storage_bin, mug], size=rng.integers(0, 3)
    ):
        item(b, rng, s)
    return True


def plant(b, rng, floor: Floor) -> bool:
    """A potted plant: a 0.4 m pot, soil, a stem and 4 to 6 leaf clusters 0.65 to 1.1 m up."""
    p = place_piece(b, rng, floor, "plant", (0.25, 0.25), gap=SMALL_GAP)
    if p is None:
        return False
    pot = _down(rng, [(0.7, 0.35, 0.2), (0.5, 0.5, 0.52), (0.9, 0.9, 0.88)][rng.integers(3)])
    p.add("pot", "box" if rng.random() < 0.5 else "ellipsoid", (0, 0, 0.2), (0.18, 0.18, 0.2), pot)
    p.add("soil", "ellipsoid", (0, 0, 0.38), (0.15, 0.15, 0.03), (0.25, 0.17, 0.1))
    p.add("stem", "capsule", (0, 0, 0.6), (0.02, 0.2), (0.3, 0.22, 0.1))
    for _k in range(int(rng.integers(4, 7))):
        a = rng.uniform(0, 2 * np.pi)
        r = rng.uniform(0.05, 0.18)
        size = rng.uniform(0.08, 0.16, 3)
        colour = _down(rng, FOLIAGE[rng.integers(len(FOLIAGE))])
        p.add(
            "leaves",
            "ellipsoid",
            (r * np.cos(a), r * np.sin(a), rng.uniform(0.65, 1.1)),
            size,
            colour,
        )
    p.proxy((0, 0), (0.22, 0.22), 0.45)
    return True


def floor_lamp(b, rng, floor: Floor) -> bool:
    """A standing lamp about 1.7 m high: round foot, pole and shade."""
    p = place_piece(b, rng, floor, "lamp", (0.2, 0.2), gap=SMALL_GAP)
    if p is None:
        return False
    colour = _down(rng, [DARK, (0.85, 0.85, 0.8), (0.7, 0.55, 0.2)][rng.integers(3)])
    p.add("base", "ellipsoid", (0, 0, 0.025), (0.18, 0.18, 0.025), colour)
    p.add("pole", "capsule", (0, 0, 0.8), (0.015, 0.75), colour)
    p.add("shade", "ellipsoid", (0, 0, 1.6), (0.2, 0.2, 0.14), _down(rng, (0.95, 0.9, 0.75)))
    p.proxy((0, 0), (0.18, 0.18), 1.6)
    return True


def cardboard_stack(b, rng, floor: Floor, supports: list[Support]) -> bool:
    """1 to 3 taped cardboard boxes stacked a little askew (each 0.24 to 0.5 m high)."""
    p = place_piece(b, rng, floor, "boxes", (0.35, 0.3), gap=SMALL_GAP)
    if p is None:
        return False
    z = 0.0
    for _k in range(int(rng.integers(1, 4))):
        half = np.array([rng.uniform(0.2, 0.33), rng.uniform(0.18, 0.28), rng.uniform(0.12, 0.25)])
        off = rng.uniform(-0.03, 0.03, 2)
        p.add(
            "box",
            "box",
            (off[0], off[1], z + half[2]),
            half,
            _down(rng, CARDBOARD),
            axis_quat((0, 0, 1), rng.uniform(-0.15, 0.15)),
        )
        p.add(
            "tape",
            "box",
            (off[0], off[1], z + 2 * half[2] + 0.002),
            (half[0] * 0.9, 0.03, 0.003),
            (0.8, 0.7, 0.5),
            axis_quat((0, 0, 1), 0.0),
        )
        z += 2 * half[2] + 0.004  # the box and its tape
    p.proxy((0, 0), (0.38, 0.33), z)
    return True


def bin_or_vase(b, rng, floor: Floor) -> bool:
    """A blue waste bin 0.42 m high with a rim (60 % of the time) or a blue floor vase."""
    p = place_piece(b, rng, floor, "bin", (0.18, 0.18), gap=SMALL_GAP)
    if p is None:
        return False
    if rng.random() < 0.6:
        p.box("body", (0, 0, 0.2), (0.16, 0.16, 0.2), _down(rng, BLUE))
        p.box("rim", (0, 0, 0.41), (0.17, 0.17, 0.012), _down(rng, (0.1, 0.18, 0.6)))
    else:
        p.add("body", "ellipsoid", (0, 0, 0.25), (0.15, 0.15, 0.25), _down(rng, BLUE))
        p.add("neck", "capsule", (0, 0, 0.55), (0.06, 0.05), _down(rng, BLUE))
    p.proxy((0, 0), (0.17, 0.17), 0.45)
    return True


def table(b, rng, floor: Floor, supports: list[Support], chairs: int) -> bool:
    """A table (top half-size hx x hy) with ``chairs`` chairs on its long sides (0.5 m of
    footprint around it for them) and 2 to 5 items on top."""
    hx, hy, h = rng.uniform(0.9, 1.4), rng.uniform(0.5, 0.7), DESK_HEIGHT
    p = place_piece(b, rng, floor, "table", (hx + 0.5, hy + 0.5))
    if p is None:
        return False
    top = _down(rng, TOP_COLOURS[rng.integers(len(TOP_COLOURS))])
    p.box("top", (0, 0, h - 0.02), (hx, hy, 0.02), top)  # a 4 cm top
    for sx in (-1, 1):
        for sy in (-1, 1):
            p.box(  # 6 cm square legs, 6 cm in from the corners
                "leg",
                (sx * (hx - 0.06), sy * (hy - 0.06), (h - 0.04) / 2),
                (0.03, 0.03, (h - 0.04) / 2),
                DARK,
            )
    p.proxy((0, 0), (hx, hy), h)
    for k in range(chairs):
        # chairs alternate between the two long sides, 0.25 m beyond the edge, facing the
        # table; with more than 2 they are spread along the sides
        sx = (k // 2) * 2 / max(chairs // 2, 1) - 0.5 if chairs > 2 else 0.0
        side = 1 if k % 2 else -1
        x = (sx + 0.25) * hx if chairs > 2 else 0.0
        q = Piece(
            b, "chair", p.world((x, side * (hy + 0.25), 0))[:2], p.yaw + (0 if side < 0 else np.pi)
        )
        chair(q, rng, (0, 0), 0.0)
        q.proxy((0, 0), (0.25, 0.25), 0.5)
    s = p.support((0, 0), (hx, hy), h, 1.0, "table")
    supports.append(s)
    for item in rng.choice(
        [beer_bottle, papers, book_stack, mug, vase, keyboard], size=rng.integers(2, 6)
    ):
        item(b, rng, s)
    return True


def sofa_set(b, rng, floor: Floor, supports: list[Support]) -> bool:
    """Three green sofas around a coffee table: a three-seater at the back, a two-seater on
    each side facing inwards, with 2 or 3 items on the table."""
    p = place_piece(b, rng, floor, "sofas", (1.8, 1.6))
    if p is None:
        return False
    green = _down(rng, SOFA_GREEN)
    for k, (x, y, turn) in enumerate(
        ((0, -1.1, 0.0), (-1.35, 0.2, -np.pi / 2), (1.35, 0.2, np.pi / 2))  # (x, y, yaw)
    ):
        s = Piece(b, "sofa", p.world((x, y, 0))[:2], p.yaw + turn)
        w = 0.9 if k == 0 else 0.7  # half-width of the seat
        s.box("base", (0, 0, 0.22), (w, 0.4, 0.2), green)
        s.box("back", (0, -0.32, 0.6), (w, 0.09, 0.2), _down(rng, green))
        for sx in (-1, 1):
            s.box("arm", (sx * (w + 0.08), 0, 0.32), (0.08, 0.4, 0.3), green)
        for cx in np.linspace(-w / 2, w / 2, 2 if k else 3):
            s.box(
                "cushion",
                (cx, 0.02, 0.47),
                (w / (2 if k else 3) - 0.02, 0.32, 0.06),
                _down(rng, green, 0.1),
            )
        s.proxy((0, 0), (w + 0.16, 0.42), 0.8)
    t = Piece(b, "coffee table", p.world((0, 0.1, 0))[:2], p.yaw)  # 1.1 x 0.7 m, 0.455 m high
    wood = _down(rng, WOOD[rng.integers(len(WOOD))])
    t.box("top", (0, 0, 0.43), (0.55, 0.35, 0.025), wood)
    for sx in (-1, 1):
        for sy in (-1, 1):
            t.box("leg", (sx * 0.5, sy * 0.3, 0.2), (0.025, 0.025, 0.2), wood)
    t.proxy((0, 0), (0.55, 0.35), 0.45)
    s = t.support((0, 0), (0.55, 0.35), 0.455, 1.0, "coffee table")
    supports.append(s)
    for item in rng.choice([beer_bottle, papers, book_stack, vase, mug], size=rng.integers(2, 4)):
        item(b, rng, s)
    return True


ROLES = ("open office", "lounge", "library", "meeting room")


def furnish(b: LayoutBuilder, rng, role: str, floor: Floor, supports: list[Support]) -> None:
    """Fill one room according to its role (pieces that do not fit are skipped)."""
    if role == "open office":
        for _ in range(int(rng.integers(6, 10))):
            desk_unit(b, rng, floor, supports)
        for _ in range(2):
            cabinet(b, rng, floor, supports)
        plant(b, rng, floor)
        bin_or_vase(b, rng, floor)
        bin_or_vase(b, rng, floor)
        cardboard_stack(b, rng, floor, supports)
    elif role == "lounge":
        sofa_set(b, rng, floor, supports)
        for _ in range(2):
            bookcase(b, rng, floor, supports, low=True)
        for _ in range(3):
            plant(b, rng, floor)
        floor_lamp(b, rng, floor)
        bin_or_vase(b, rng, floor)
        bin_or_vase(b, rng, floor)
        table(b, rng, floor, supports, chairs=2)
    elif role == "library":
        for _ in range(int(rng.integers(5, 8))):
            bookcase(b, rng, floor, supports)
        for _ in range(2):
            table(b, rng, floor, supports, chairs=2)
        cabinet(b, rng, floor, supports)
        cardboard_stack(b, rng, floor, supports)
        cardboard_stack(b, rng, floor, supports)
        floor_lamp(b, rng, floor)
        plant(b, rng, floor)
    else:
        table(b, rng, floor, supports, chairs=int(rng.integers(4, 7)))
        for _ in range(2):
            cabinet(b, rng, floor, supports)
            plant(b, rng, floor)
        for _ in range(3):
            cardboard_stack(b, rng, floor, supports)
        bookcase(b, rng, floor, supports, low=True)
        bin_or_vase(b, rng, floor)
        bin_or_vase(b, rng, floor)
        desk_unit(b, rng, floor, supports)


def target_geoms(b: LayoutBuilder, target: int, xy, z: float, yaw: float) -> np.ndarray:
    """Add target ``target``'s parts standing at (2,) ``xy`` on height ``z``; (3,) centre."""
    p = Piece(b, f"target{target}", xy, yaw, z)
    q = np.array([np.cos(yaw / 2), 0, 0, np.sin(yaw / 2)])

    def part(kind, local, size, rgba, quat=(1.0, 0, 0, 0)):
        b.add_target(target, kind, p.world(local), size, rgba, quat_mul(q, np.asarray(quat)))

    if target == 0:
        part("box", (0, 0, 0.12), (0.09, 0.035, 0.12), BISCUIT_RED)
        part("box", (0, 0, 0.17), (0.092, 0.037, 0.025), (0.95, 0.82, 0.3))
    elif target == 1:
        part("capsule", (0, 0, 0.1), (0.035, 0.065), GLUE_GREEN)
        part("capsule", (0, 0, 0.19), (0.014, 0.017), (0.95, 0.55, 0.1))
    else:
        arm = axis_quat((1, 0, 0), 0.35)
        part("box", (0, 0, 0.01), (0.06, 0.06, 0.01), FIGURINE_BLUE)
        part("capsule", (0, -0.022, 0.078), (0.018, 0.04), FIGURINE_BLUE)
        part("capsule", (0, 0.022, 0.078), (0.018, 0.04), FIGURINE_BLUE)
        part("ellipsoid", (0, 0, 0.17), (0.03, 0.045, 0.055), FIGURINE_BLUE)
        part("capsule", (0, -0.055, 0.17), (0.012, 0.035), FIGURINE_BLUE, arm)
        part("capsule", (0, 0.055, 0.17), (0.012, 0.035), FIGURINE_BLUE, (arm[0], -arm[1], 0, 0))
        part("sphere", (0, 0, 0.256), (0.032,), FIGURINE_BLUE)
    return np.array([xy[0], xy[1], z + TARGET_HEIGHT[target] / 2], np.float32)


def _furnished(seed: int, layout: int) -> tuple[LayoutBuilder, list[Support], list]:
    rng = rng_of(seed, layout, FURNITURE_STREAM)
    b = LayoutBuilder(INVENTORY)
    plan = draw_plan(rng)
    b.rooms = plan.rooms
    outer_walls(b, rng)
    colour = WALL_COLOURS[int(rng.integers(len(WALL_COLOURS)))]
    for lo, hi in partition_segments(plan):
        wall(b, "partition", lo, hi, 0.0, WALL_HEIGHT, jitter(rng, colour, 0.03))
    zones = door_zones(plan)
    supports: list[Support] = []
    for rect, role in zip(plan.rooms, rng.permutation(ROLES)):
        furnish(b, rng, str(role), Floor(rect, zones), supports)
    b.trim(rng, single=("/book", "/leaves"), whole=CLUTTER)
    return b, supports, zones


def make_office(seed: int, layout: int, target: int, start: int, robot_radius: float) -> Layout:
    """One office world: layout ``layout``'s furniture, target ``target`` (0 biscuit box,
    1 glue bottle, 2 figurine) on a free support spot and a start pose, both drawn from
    ``start``; the other targets' slots are parked."""
    if not 0 <= target < len(TARGET_PARTS):
        raise ConfigError(
            f"trials.targets: the office has targets 0 to {len(TARGET_PARTS) - 1}, got {target}"
        )
    seed = check_seed(seed, "scene.seed")
    layout = check_seed(layout, "layout")
    b, supports, _ = _furnished(seed, layout)
    rng = rng_of(seed, layout, TRIAL_STREAM, target, start)
    half, height = TARGET_HALF[target], TARGET_HEIGHT[target]
    centre = None
    for _ in range(TARGET_TRIES):
        s = supports[int(rng.integers(len(supports)))]
        if s.headroom < height + TARGET_HEADROOM or s.z > MAX_SUPPORT_Z:
            continue
        xy = s.spot(rng, half + TARGET_MARGIN)
        if xy is not None:
            centre = target_geoms(b, target, xy, s.z, float(rng.uniform(-np.pi, np.pi)))
            break
    if centre is None:
        raise ConfigError(f"office layout {layout}: no free support spot for target {target}")
    clearance = robot_radius + START_CLEARANCE
    pose = free_pose(
        rng, b.boxes, clearance, away_from=centre[None], min_distance=MIN_START_DISTANCE
    )
    active = np.arange(len(TARGET_PARTS)) == target
    positions = np.zeros((len(TARGET_PARTS), 3), np.float32)
    positions[target] = centre
    return b.build(positions, active, pose[None])
