"""The building both procedural families share: outer walls with windows, partitions with
doors, four rooms, and helpers to place composite pieces of furniture in them.

Coordinates are metres in a 20 x 20 m footprint with the floor at z = 0. A :class:`Piece`
places primitives in its own frame (origin on the floor, yaw a multiple of 90° for
furniture), adds invisible upright collision boxes and records support surfaces.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from avs_jax.world.layout import SIZE_M, LayoutBuilder, quat_mul, yaw_quat

WALL_HALF_T = 0.06
WALL_HEIGHT = 2.5
SILL, LINTEL = 0.9, 2.1
WINDOW_CENTRES = (2.5, 5.5, 14.5, 17.5)
WINDOW_HALF = 0.8
DOOR_HALF = 0.6
PASSAGE = 0.85
"""Least gap (m) between two pieces' footprints, so that the robot passes between them."""

WALL_COLOURS = [(0.86, 0.85, 0.8), (0.8, 0.82, 0.84), (0.84, 0.8, 0.74)]
WOOD = [(0.55, 0.38, 0.22), (0.62, 0.45, 0.28), (0.45, 0.3, 0.18)]


def jitter(rng: np.random.Generator, colour, amount: float = 0.06) -> np.ndarray:
    """(3,) colour scaled by a random factor in 1 ± amount, clipped to [0, 1]."""
    return np.clip(np.asarray(colour) * rng.uniform(1 - amount, 1 + amount), 0, 1)


@dataclass
class Support:
    """A horizontal surface items can stand on: world centre (2,), half-size (2,) (world
    axes), height ``z``, free height above it, and the rectangles already taken."""

    centre: np.ndarray
    half: np.ndarray
    z: float
    headroom: float
    kind: str
    taken: list = field(default_factory=list)

    def spot(self, rng: np.random.Generator, half_xy, tries: int = 60) -> np.ndarray | None:
        """(2,) centre of a free rectangle of (2,) ``half_xy`` on this surface, or None."""
        half_xy = np.asarray(half_xy, float)
        room = self.half - half_xy - 0.015
        if np.any(room < 0):
            return None
        for _ in range(tries):
            xy = self.centre + rng.uniform(-room, room)
            if all(np.any(np.abs(xy - c) >= half_xy + h + 0.01) for c, h in self.taken):
                return xy
        return None

    def take(self, xy, half_xy) -> None:
        self.taken.append((np.asarray(xy, float), np.asarray(half_xy, float)))


class Piece:
    """One object's frame: origin (x, y) on the floor (plus ``z0``), rotated by ``yaw``."""

    def __init__(self, builder: LayoutBuilder, label: str, origin, yaw: float, z0: float = 0.0):
        self.b, self.label = builder, label
        self.id = builder.new_piece()
        self.origin = np.array([origin[0], origin[1], z0], float)
        self.yaw = yaw
        c, s = np.cos(yaw), np.sin(yaw)
        self.rot = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])

    def world(self, local) -> np.ndarray:
        return self.origin + self.rot @ np.asarray(local, float)

    def add(self, part: str, kind: str, local, size, rgba, quat=(1.0, 0, 0, 0)) -> None:
        """A visual primitive at ``local`` (3,) in the piece frame."""
        q = quat_mul(yaw_quat(self.yaw), np.asarray(quat, float))
        self.b.add(self.id, f"{self.label}/{part}", kind, self.world(local), size, rgba, q)

    def box(self, part: str, local, half, rgba) -> None:
        self.add(part, "box", local, half, rgba)

    def proxy(self, local_xy, half_xy, height: float) -> None:
        """An invisible colliding box (rotated with the piece) over a local footprint, from
        the floor to ``height``."""
        centre = self.world([local_xy[0], local_xy[1], 0.0])
        self.b.add(
            self.id,
            f"{self.label}/proxy",
            "box",
            [centre[0], centre[1], height / 2],
            [half_xy[0], half_xy[1], height / 2],
            (0.0, 0.0, 0.0, 0.0),
            yaw_quat(self.yaw),
            collides=True,
        )

    def support(self, local_xy, half_xy, z: float, headroom: float, kind: str) -> Support:
        centre = self.world([local_xy[0], local_xy[1], 0.0])[:2]
        half = np.abs(self.rot[:2, :2]) @ np.asarray(half_xy, float)
        return Support(centre, half, self.origin[2] + z, headroom, kind)


def wall(builder: LayoutBuilder, label: str, lo, hi, z0: float, z1: float, rgba) -> None:
    """A colliding, visible axis-aligned wall box from corner (2,) lo to (2,) hi, z0 to z1."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    centre = (lo + hi) / 2
    half = np.maximum((hi - lo) / 2, WALL_HALF_T)
    builder.add(
        builder.new_piece(),
        label,
        "box",
        [centre[0], centre[1], (z0 + z1) / 2],
        [half[0], half[1], (z1 - z0) / 2],
        rgba,
        collides=True,
    )


@dataclass(frozen=True)
class Plan:
    """The building's plan: partition x, the west and east cross partitions' y, door gaps
    (centre (2,), along 'x' or 'y'), the four rooms (x0, y0, x1, y1) and their names."""

    x: float
    y_west: float
    y_east: float
    doors: tuple
    rooms: tuple


def draw_plan(rng: np.random.Generator) -> Plan:
    """A random plan: a north-south partition and one cross partition on each side."""
    x = rng.uniform(8.5, 11.5)
    yw, ye = rng.uniform(7.5, 12.5), rng.uniform(7.5, 12.5)
    doors = (
        ((x, rng.uniform(2.5, yw - 1.5)), "y"),
        ((x, rng.uniform(ye + 1.5, SIZE_M - 2.5)), "y"),
        ((rng.uniform(2.0, x - 2.0), yw), "x"),
        ((rng.uniform(x + 2.0, SIZE_M - 2.0), ye), "x"),
    )
    rooms = ((0.0, 0.0, x, yw), (0.0, yw, x, SIZE_M), (x, 0.0, SIZE_M, ye), (x, ye, SIZE_M, SIZE_M))
    return Plan(x, yw, ye, doors, rooms)


def outer_walls(builder: LayoutBuilder, rng: np.random.Generator) -> None:
    """Four outer walls; the south and north ones have four windows each."""
    t = 2 * WALL_HALF_T
    for y0 in (-t, SIZE_M):
        colour = jitter(rng, WALL_COLOURS[0], 0.03)
        wall(builder, "wall/sill", (0, y0), (SIZE_M, y0 + t), 0.0, SILL, colour)
        wall(builder, "wall/lintel", (0, y0), (SIZE_M, y0 + t), LINTEL, WALL_HEIGHT, colour)
        edges = [0.0] + [e for c in WINDOW_CENTRES for e in (c - WINDOW_HALF, c + WINDOW_HALF)]
        edges.append(SIZE_M)
        for a, b in zip(edges[::2], edges[1::2]):
            wall(builder, "wall/pier", (a, y0), (b, y0 + t), SILL, LINTEL, colour)
    for x0 in (-t, SIZE_M):
        colour = jitter(rng, WALL_COLOURS[1], 0.03)
        wall(builder, "wall/outer", (x0, 0), (x0 + t, SIZE_M), 0.0, WALL_HEIGHT, colour)


def partition_segments(plan: Plan) -> list[tuple[np.ndarray, np.ndarray]]:
    """(lo (2,), hi (2,)) corners of every partition segment between door gaps."""
    t = WALL_HALF_T
    segs = []
    gaps_x = sorted(c[1] for c, axis in plan.doors if axis == "y")
    ys = [0.0] + [e for g in gaps_x for e in (g - DOOR_HALF, g + DOOR_HALF)] + [SIZE_M]
    segs += [((plan.x - t, a), (plan.x + t, b)) for a, b in zip(ys[::2], ys[1::2])]
    for (c, _axis), (x0, x1, y) in zip(
        plan.doors[2:], ((0.0, plan.x - t, plan.y_west), (plan.x + t, SIZE_M, plan.y_east))
    ):
        segs += [((x0, y - t), (c[0] - DOOR_HALF, y + t)), ((c[0] + DOOR_HALF, y - t), (x1, y + t))]
    return [(np.array(a), np.array(b)) for a, b in segs]


def door_zones(plan: Plan, depth: float = 1.4) -> list[tuple[np.ndarray, np.ndarray]]:
    """(centre (2,), half (2,)) keep-out rectangles on both sides of each door gap."""
    zones = []
    for c, axis in plan.doors:
        half = (depth, DOOR_HALF + 0.3) if axis == "y" else (DOOR_HALF + 0.3, depth)
        zones.append((np.array(c, float), np.array(half)))
    return zones


def window_poses(inset: float = 1.0) -> list[np.ndarray]:
    """(3,) poses ``inset`` m inside each window, facing into the building."""
    poses = []
    for c in WINDOW_CENTRES:
        poses.append(np.array([c, inset, np.pi / 2]))
        poses.append(np.array([c, SIZE_M - inset, -np.pi / 2]))
    return poses


def door_poses(plan: Plan, inset: float = 1.0) -> list[np.ndarray]:
    """(3,) poses ``inset`` m from each door gap, on its south or west side, facing it."""
    poses = []
    for c, axis in plan.doors:
        if axis == "y":
            poses.append(np.array([c[0] - inset, c[1], 0.0]))
        else:
            poses.append(np.array([c[0], c[1] - inset, np.pi / 2]))
    return poses


class Floor:
    """Footprints taken on the floor of one room, for rejection-sampled placement."""

    def __init__(self, rect, keep_out):
        self.rect = np.asarray(rect, float)
        self.taken = [(np.asarray(c, float), np.asarray(h, float), 0.0) for c, h in keep_out]

    def fits(self, centre, half, gap: float = PASSAGE) -> bool:
        x0, y0, x1, y1 = self.rect
        m = WALL_HALF_T + 0.02
        if centre[0] - half[0] < x0 + m or centre[0] + half[0] > x1 - m:
            return False
        if centre[1] - half[1] < y0 + m or centre[1] + half[1] > y1 - m:
            return False
        for c, h, g in self.taken:
            if np.all(np.abs(centre - c) < half + h + max(gap, g)):
                return False
        return True

    def take(self, centre, half, gap: float = PASSAGE) -> None:
        self.taken.append((np.asarray(centre, float), np.asarray(half, float), gap))

    def place(
        self,
        rng: np.random.Generator,
        half,
        against_wall: bool = False,
        gap: float = PASSAGE,
        tries: int = 300,
    ) -> tuple[np.ndarray, float] | None:
        """A free (centre (2,), yaw) for a piece of local half-size (2,) ``half`` (its back
        along local -y); ``against_wall`` puts the back against a wall facing the room."""
        half = np.asarray(half, float)
        x0, y0, x1, y1 = self.rect
        m = WALL_HALF_T + 0.03
        for _ in range(tries):
            if against_wall:
                side = int(rng.integers(4))
                yaw = (0.0, np.pi, np.pi / 2, -np.pi / 2)[side]
                w = half[::-1] if side >= 2 else half
                if side == 0:
                    c = (rng.uniform(x0 + m + w[0], x1 - m - w[0]), y0 + m + w[1])
                elif side == 1:
                    c = (rng.uniform(x0 + m + w[0], x1 - m - w[0]), y1 - m - w[1])
                elif side == 2:
                    c = (x1 - m - w[0], rng.uniform(y0 + m + w[1], y1 - m - w[1]))
                else:
                    c = (x0 + m + w[0], rng.uniform(y0 + m + w[1], y1 - m - w[1]))
                if x1 - x0 < 2 * (m + w[0]) or y1 - y0 < 2 * (m + w[1]):
                    continue
            else:
                yaw = float(rng.integers(4)) * np.pi / 2
                w = half[::-1] if int(round(yaw / (np.pi / 2))) % 2 else half
                lo, hi = np.array([x0, y0]) + m + w, np.array([x1, y1]) - m - w
                if np.any(hi <= lo):
                    return None
                c = rng.uniform(lo, hi)
            c = np.asarray(c, float)
            if self.fits(c, w, gap):
                self.take(c, w, gap)
                return c, yaw
        return None


def place_piece(
    builder: LayoutBuilder,
    rng: np.random.Generator,
    floor: Floor,
    label: str,
    half,
    against_wall: bool = False,
    gap: float = PASSAGE,
) -> Piece | None:
    """A :class:`Piece` on a free spot of ``floor`` for local half-size (2,) ``half`` (see
    :meth:`Floor.place`), or None where there is no room."""
    spot = floor.place(rng, half, against_wall=against_wall, gap=gap)
    if spot is None:
        return None
    return Piece(builder, label, spot[0], spot[1])
