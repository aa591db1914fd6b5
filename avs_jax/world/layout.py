"""Layouts: what one world puts into its template's geom slots, and how families build them.

A family's template has a fixed pool of slots per (geom type, colliding) pair and a fixed set
of part geoms per target. A :class:`LayoutBuilder` collects a world's primitives (each tagged
with a label and the piece of furniture it belongs to); :meth:`LayoutBuilder.build` assigns
them to slots in template order and parks unused slots (invisible, far below the floor).
Colliding geoms are upright boxes (yaw only), so free-space tests are 2-D.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from avs_jax.config import ConfigError

GEOM_TYPES = ("box", "sphere", "capsule", "ellipsoid")
PARKED_POS = (0.0, 0.0, -50.0)
PARKED_SIZE = 0.01
SIZE_M = 20.0
"""The side of every scene family's square world (m); ``grid.size_m`` must equal it."""
TARGET_PIECE = 10_000
"""Piece id of target t's parts: TARGET_PIECE + t."""


@dataclass(frozen=True)
class Inventory:
    """A family's slots: ``pool`` maps (geom type, colliding) to a count, in template order
    (colliding pools first); ``targets`` lists each target's part geom types."""

    pool: tuple[tuple[str, bool, int], ...]
    targets: tuple[tuple[str, ...], ...]

    def slot_keys(self) -> list[tuple[str, bool, int]]:
        """(type, colliding, target) of every addressed geom, in template order; target is
        -1 for pool slots."""
        keys = []
        for kind, collides, count in self.pool:
            if collides:
                keys += [(kind, True, -1)] * count
        for t, parts in enumerate(self.targets):
            keys += [(kind, False, t) for kind in parts]
        for kind, collides, count in self.pool:
            if not collides:
                keys += [(kind, False, -1)] * count
        return keys


@dataclass(frozen=True)
class Layout:
    """One world's contents, numpy, over the template's S addressed geoms in order.

    geom_pos (S, 3), geom_quat (S, 4) (w, x, y, z), geom_size (S, 3), geom_rgba (S, 4):
    float32; label: (S,) str ('' for a parked slot); piece: (S,) int32 (-1 parked), the
    furniture piece a geom belongs to; target_pos: (T, 3) float32 target centres;
    target_active: (T,) bool; start: (K, 3) float32 start poses (x, y, φ); rooms: (R, 4)
    float32 the rooms' rectangles (x0, y0, x1, y1), for counting the rooms a search entered.
    """

    geom_pos: np.ndarray
    geom_quat: np.ndarray
    geom_size: np.ndarray
    geom_rgba: np.ndarray
    label: np.ndarray
    piece: np.ndarray
    target_pos: np.ndarray
    target_active: np.ndarray
    start: np.ndarray
    geom_type: np.ndarray = field(repr=False, default=None)
    collides: np.ndarray = field(repr=False, default=None)
    geom_target: np.ndarray = field(repr=False, default=None)
    rooms: np.ndarray = field(repr=False, default=None)

    @property
    def active(self) -> np.ndarray:
        """(S,) bool: slots in use."""
        return self.piece >= 0

    def count(self, prefix: str = "") -> int:
        """Number of geoms in use whose label starts with ``prefix``."""
        return int(sum(1 for s, a in zip(self.label, self.active) if a and s.startswith(prefix)))

    def with_only_target(self, target: int, at: np.ndarray | None = None) -> Layout:
        """This layout with every slot parked but target ``target``'s parts, optionally moved so
        its centre is at (3,) ``at``."""
        keep = self.geom_target == target
        pos = np.where(keep[:, None], self.geom_pos, np.float32(PARKED_POS))
        if at is not None:
            pos = np.where(keep[:, None], pos + (at - self.target_pos[target]), pos)
        rgba = np.where(keep[:, None], self.geom_rgba, 0.0).astype(np.float32)
        return _replace(self, geom_pos=pos.astype(np.float32), geom_rgba=rgba)


def _replace(layout: Layout, **changes) -> Layout:
    import dataclasses

    return dataclasses.replace(layout, **changes)


def yaw_quat(yaw: float) -> np.ndarray:
    """(4,) unit quaternion (w, x, y, z) of a rotation by ``yaw`` about z."""
    return np.array([np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])


def axis_quat(axis: np.ndarray, angle: float) -> np.ndarray:
    """(4,) unit quaternion of a rotation by ``angle`` about (3,) ``axis``."""
    axis = np.asarray(axis, float) / np.linalg.norm(axis)
    return np.concatenate([[np.cos(angle / 2)], np.sin(angle / 2) * axis])


def quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product a·b of (4,) quaternions (w, x, y, z)."""
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array(
        [
            w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
            w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
            w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
            w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
        ]
    )


def quat_mat(q: np.ndarray) -> np.ndarray:
    """(3, 3) rotation matrix of a unit quaternion (w, x, y, z)."""
    w, x, y, z = q / np.linalg.norm(q)
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
        ]
    )


def local_extent(kind: str, size: np.ndarray) -> np.ndarray:
    """(3,) half-extents of a geom's bounding box in its own frame."""
    r = size[0]
    if kind == "box" or kind == "ellipsoid":
        return np.asarray(size[:3], float)
    if kind == "sphere":
        return np.array([r, r, r])
    return np.array([r, r, r + size[1]])  # capsule


def world_corners(kind: str, pos: np.ndarray, quat: np.ndarray, size: np.ndarray) -> np.ndarray:
    """(8, 3) corners of a geom's oriented bounding box in the world frame."""
    half = local_extent(kind, size)
    signs = np.array([[i, j, k] for i in (-1, 1) for j in (-1, 1) for k in (-1, 1)], float)
    return pos + (signs * half) @ quat_mat(quat).T


class LayoutBuilder:
    """Collects one world's primitives, then assigns them to a template's slots."""

    def __init__(self, inventory: Inventory):
        self.inventory = inventory
        self.pool: list[dict] = []
        self.parts: dict[int, list[dict]] = {}
        self.boxes: list[tuple[np.ndarray, np.ndarray, float]] = []  # colliding (xy, half, yaw)
        self.pieces = 0
        self.rooms: tuple = ((0.0, 0.0, SIZE_M, SIZE_M),)  # (x0, y0, x1, y1) each

    def new_piece(self) -> int:
        """A fresh piece id for the geoms of one object."""
        self.pieces += 1
        return self.pieces - 1

    def add(
        self,
        piece: int,
        label: str,
        kind: str,
        pos,
        size,
        rgba,
        quat=(1.0, 0.0, 0.0, 0.0),
        collides: bool = False,
    ) -> None:
        """One primitive: ``kind`` in GEOM_TYPES, centre (3,), MuJoCo size (3,), colour (3,)
        or (4,), orientation (4,). Colliding geoms must be upright boxes."""
        rgba = np.clip(np.asarray(rgba, float), 0, 1)
        if len(rgba) == 3:
            rgba = np.append(rgba, 1.0)
        size = np.pad(np.asarray(size, float), (0, 3 - len(size)))
        geom = dict(
            label=label,
            piece=piece,
            kind=kind,
            pos=np.asarray(pos, float),
            size=size,
            rgba=rgba,
            quat=np.asarray(quat, float),
            collides=collides,
        )
        if collides:
            q = geom["quat"]
            if kind != "box" or abs(q[1]) > 1e-9 or abs(q[2]) > 1e-9:
                raise ValueError(f"colliding geom '{label}' must be an upright box")
            self.boxes.append((geom["pos"][:2], size[:2], 2 * np.arctan2(q[3], q[0])))
        self.pool.append(geom)

    def add_target(
        self, target: int, kind: str, pos, size, rgba, quat=(1.0, 0, 0, 0), part: str = ""
    ) -> None:
        """One part of target ``target`` (parts in the order of the inventory), labelled
        ``target<t>/<part>``."""
        size = np.pad(np.asarray(size, float), (0, 3 - len(size)))
        rgba = np.append(np.asarray(rgba, float), 1.0) if len(rgba) == 3 else np.asarray(rgba)
        part = dict(
            label=f"target{target}/{part}" if part else f"target{target}",
            piece=TARGET_PIECE + target,
            kind=kind,
            pos=np.asarray(pos, float),
            size=size,
            rgba=rgba,
            quat=np.asarray(quat, float),
            collides=False,
        )
        self.parts.setdefault(target, []).append(part)

    def is_free(self, xy, clearance: float) -> bool:
        """Whether a disc of radius ``clearance`` at (2,) ``xy`` is inside the map and clear
        of every colliding box added so far."""
        return is_free_of(np.asarray(xy, float), clearance, self.boxes)

    def trim(self, rng: np.random.Generator, single: tuple[str, ...], whole: tuple[str, ...]):
        """Drop clutter until every pool fits the inventory: geoms whose label ends with one
        of ``single`` first, else whole pieces with a label starting with one of ``whole``;
        raises ValueError if that is not enough."""
        for kind, collides, cap in self.inventory.pool:
            mine = [
                i for i, g in enumerate(self.pool) if (g["kind"], g["collides"]) == (kind, collides)
            ]
            excess = len(mine) - cap
            if excess <= 0:
                continue
            loose = [i for i in mine if self.pool[i]["label"].endswith(single)]
            drop = set(rng.choice(loose, min(excess, len(loose)), replace=False).tolist())
            self.pool = [g for i, g in enumerate(self.pool) if i not in drop]
            excess -= len(drop)
            while excess > 0:
                pieces = sorted(
                    {
                        g["piece"]
                        for g in self.pool
                        if (g["kind"], g["collides"]) == (kind, collides)
                        and g["label"].startswith(whole)
                    }
                )
                if not pieces:
                    raise ValueError(f"the '{kind}' pool overflows by {excess} geoms")
                piece = int(rng.choice(pieces))
                excess -= sum(
                    1
                    for g in self.pool
                    if g["piece"] == piece and (g["kind"], g["collides"]) == (kind, collides)
                )
                self.pool = [g for g in self.pool if g["piece"] != piece]

    def build(self, target_pos: np.ndarray, target_active: np.ndarray, start: np.ndarray) -> Layout:
        """The :class:`Layout`; raises ValueError if a pool overflows or a target's parts do
        not match the inventory."""
        keys = self.inventory.slot_keys()
        n = len(keys)
        pos = np.tile(np.float32(PARKED_POS), (n, 1))
        quat = np.tile(np.float32([1, 0, 0, 0]), (n, 1))
        size = np.full((n, 3), PARKED_SIZE, np.float32)
        rgba = np.zeros((n, 4), np.float32)
        label = np.full(n, "", object)
        piece = np.full(n, -1, np.int32)
        free: dict[tuple[str, bool], list[int]] = {}
        for i, (kind, collides, target) in enumerate(keys):
            if target < 0:
                free.setdefault((kind, collides), []).append(i)
        for t, parts in enumerate(self.inventory.targets):
            got = [p["kind"] for p in self.parts.get(t, [])]
            if got and tuple(got) != parts:
                raise ValueError(f"target {t} parts {got} do not match the inventory {parts}")
        for g in self.pool:
            slots = free.get((g["kind"], g["collides"]), [])
            if not slots:
                raise ValueError(
                    f"no free '{g['kind']}' slot (colliding={g['collides']}) for '{g['label']}'"
                )
            self._put(slots.pop(0), g, pos, quat, size, rgba, label, piece)
        target_index = np.array([t for _, _, t in keys])
        for t, parts in self.parts.items():
            for slot, part in zip(np.nonzero(target_index == t)[0], parts):
                self._put(slot, part, pos, quat, size, rgba, label, piece)
        return Layout(
            geom_pos=pos,
            geom_quat=quat,
            geom_size=size,
            geom_rgba=rgba,
            label=label,
            piece=piece,
            target_pos=np.asarray(target_pos, np.float32).reshape(-1, 3),
            target_active=np.asarray(target_active, bool),
            start=np.asarray(start, np.float32).reshape(-1, 3),
            geom_type=np.array([k for k, _, _ in keys]),
            collides=np.array([c for _, c, _ in keys]),
            geom_target=target_index.astype(np.int32),
            rooms=np.asarray(self.rooms, np.float32).reshape(-1, 4),
        )

    @staticmethod
    def _put(i, g, pos, quat, size, rgba, label, piece) -> None:
        pos[i], quat[i], size[i], rgba[i] = g["pos"], g["quat"], g["size"], g["rgba"]
        label[i], piece[i] = g["label"], g["piece"]


def is_free_of(xy: np.ndarray, clearance: float, boxes) -> bool:
    """Whether a disc at (2,) ``xy`` of radius ``clearance`` is in the map and outside every
    (centre (2,), half-size (2,), yaw) box."""
    if not (clearance <= xy[0] <= SIZE_M - clearance and clearance <= xy[1] <= SIZE_M - clearance):
        return False
    for centre, half, yaw in boxes:
        c, s = np.cos(yaw), np.sin(yaw)
        d = xy - centre
        local = np.array([c * d[0] + s * d[1], -s * d[0] + c * d[1]])
        outside = np.maximum(np.abs(local) - half, 0.0)
        if np.linalg.norm(outside) < clearance:
            return False
    return True


def colliding_boxes(layout: Layout) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """The layout's colliding boxes as (centre (2,), half-size (2,), yaw)."""
    out = []
    for i in np.nonzero(layout.collides & layout.active)[0]:
        q = layout.geom_quat[i]
        yaw = 2 * np.arctan2(q[3], q[0])
        out.append((layout.geom_pos[i, :2].astype(float), layout.geom_size[i, :2], yaw))
    return out


def free_pose(
    rng: np.random.Generator,
    boxes,
    clearance: float,
    region: tuple[float, float, float, float] = (0.0, 0.0, SIZE_M, SIZE_M),
    away_from: np.ndarray | None = None,
    min_distance: float = 0.0,
    tries: int = 20000,
) -> np.ndarray:
    """(3,) float32 collision-free pose (x, y, φ) drawn in ``region`` (x0, y0, x1, y1), at
    least ``min_distance`` from every (2,) point of ``away_from``."""
    x0, y0, x1, y1 = region
    for _ in range(tries):
        xy = rng.uniform((x0, y0), (x1, y1))
        if away_from is not None and len(away_from):
            if np.min(np.linalg.norm(np.asarray(away_from)[:, :2] - xy, axis=1)) < min_distance:
                continue
        if is_free_of(xy, clearance, boxes):
            return np.array([xy[0], xy[1], rng.uniform(-np.pi, np.pi)], np.float32)
    raise ConfigError(f"cannot find a free pose in region {region} of this layout")


def check_seed(value: object, field: str = "seed") -> int:
    """A non-negative integer (seed or index), else ConfigError naming the field."""
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 0:
        raise ConfigError(f"{field} = {value!r}: must be a non-negative integer")
    return int(value)


def rng_of(*ids: int) -> np.random.Generator:
    """A generator seeded by a tuple of non-negative integers."""
    return np.random.default_rng(np.random.SeedSequence([int(i) for i in ids]))
