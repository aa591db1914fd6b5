"""The "room" scene family: a 20 x 20 m room with box furniture and one target.

A layout is drawn from a seed: furniture kinds (tables, shelves, cabinets, crates) with
sizes and colours, axis-aligned with clearance for the robot between them; each target slot
is placed on a low piece of furniture's top (or the floor when there is none); starts are
collision-free poses at least ``min_start_distance`` from the target.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from avs_jax.config import ConfigError
from avs_jax.world.layout import SIZE_M, Inventory, Layout, LayoutBuilder, check_seed

# kind: (half-size x range, half-size y range, height range, colours)
_KINDS = {
    "table": (
        (0.55, 0.9),
        (0.3, 0.45),
        (0.72, 0.78),
        [(0.55, 0.38, 0.22), (0.9, 0.9, 0.88), (0.5, 0.5, 0.52), (0.2, 0.3, 0.6)],
    ),
    "shelf": ((0.4, 0.6), (0.15, 0.2), (1.6, 2.0), [(0.45, 0.3, 0.18), (0.7, 0.7, 0.7)]),
    "cabinet": ((0.25, 0.45), (0.25, 0.45), (0.8, 1.1), [(0.6, 0.6, 0.62), (0.35, 0.25, 0.2)]),
    "crate": ((0.2, 0.4), (0.2, 0.4), (0.3, 0.7), [(0.7, 0.55, 0.35), (0.3, 0.45, 0.3)]),
}
_TARGET_RGBA = (0.85, 0.08, 0.06, 1.0)
WALL_CLEARANCE = 1.0
GAP = 0.9


def _rng(*ids: int) -> np.random.Generator:
    return np.random.default_rng(np.random.SeedSequence([int(i) for i in ids]))


def _free(xy: np.ndarray, pos: np.ndarray, size: np.ndarray, clearance: float) -> bool:
    if not (clearance <= xy[0] <= SIZE_M - clearance and clearance <= xy[1] <= SIZE_M - clearance):
        return False
    if len(pos) == 0:
        return True
    d = np.abs(xy[None] - pos[:, :2]) - size[:, :2]
    return bool(np.all(np.max(d, axis=1) > clearance))


def furniture(seed: int, layout: int, count: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(F, 3) centres, (F, 3) half-sizes and (F, 4) colours of one layout's furniture."""
    rng = _rng(seed, layout, 1)
    kinds = list(_KINDS)
    pos, size, rgba = [], [], []
    tries = 0
    while len(pos) < count:
        tries += 1
        if tries > 20000:
            raise ConfigError(f"scene.furniture = {count}: cannot place that many in the room")
        kind = kinds[rng.integers(len(kinds))]
        (ax, ay, h, colours) = _KINDS[kind]
        half = np.array([rng.uniform(*ax), rng.uniform(*ay), rng.uniform(*h) / 2])
        if rng.random() < 0.5:
            half[[0, 1]] = half[[1, 0]]
        lo = WALL_CLEARANCE + half[:2]
        xy = rng.uniform(lo, SIZE_M - lo)
        p_arr, s_arr = np.array(pos).reshape(-1, 3), np.array(size).reshape(-1, 3)
        if len(pos):
            gap = np.abs(xy[None] - p_arr[:, :2]) - s_arr[:, :2] - half[None, :2]
            if not np.all(np.max(gap, axis=1) > GAP):
                continue
        pos.append([xy[0], xy[1], half[2]])
        size.append(half)
        c = np.array(colours[rng.integers(len(colours))]) * rng.uniform(0.9, 1.1)
        rgba.append([*np.clip(c, 0, 1), 1.0])
    f32 = np.float32
    return (
        np.array(pos, f32).reshape(-1, 3),
        np.array(size, f32).reshape(-1, 3),
        np.array(rgba, f32).reshape(-1, 4),
    )


def place_target(
    seed: int,
    layout: int,
    target: int,
    pos: np.ndarray,
    size: np.ndarray,
    half: float,
    stream: int = 2,
) -> np.ndarray:
    """(3,) centre of a target cube of half-size ``half`` on a low furniture top or the floor."""
    rng = _rng(seed, layout, stream, target)
    low = np.nonzero(2 * size[:, 2] <= 1.2)[0]
    if len(low) == 0:
        while True:
            xy = rng.uniform(WALL_CLEARANCE, SIZE_M - WALL_CLEARANCE, 2)
            if _free(xy, pos, size, 0.3):
                return np.array([xy[0], xy[1], half], np.float32)
    k = low[rng.integers(len(low))]
    inset = np.maximum(size[k, :2] - half - 0.02, 0.0)
    xy = pos[k, :2] + rng.uniform(-inset, inset)
    return np.array([xy[0], xy[1], 2 * size[k, 2] + half], np.float32)


def start_pose(
    seed: int,
    layout: int,
    start: int,
    pos: np.ndarray,
    size: np.ndarray,
    target_xy: np.ndarray,
    clearance: float,
    min_distance: float,
) -> np.ndarray:
    """(3,) collision-free start pose at least ``min_distance`` from every target."""
    rng = _rng(seed, layout, 3, start)
    for _ in range(20000):
        xy = rng.uniform(clearance, SIZE_M - clearance, 2)
        far = np.all(np.linalg.norm(target_xy - xy, axis=1) >= min_distance)
        if far and _free(xy, pos, size, clearance):
            return np.array([xy[0], xy[1], rng.uniform(-np.pi, np.pi)], np.float32)
    raise ConfigError("cannot find a free start pose in this layout")


def inventory(n_furniture: int, n_distractors: int = 0) -> Inventory:
    """The room's slots: colliding furniture boxes, one box target, visual distractor boxes."""
    return Inventory(
        pool=(("box", True, n_furniture), ("box", False, n_distractors)), targets=(("box",),)
    )


def make_layout(
    seed: int,
    layout: int,
    target: int,
    starts: int | Sequence[int],
    n_furniture: int,
    target_size: float,
    robot_radius: float,
    min_start_distance: float = 4.0,
    n_distractors: int = 0,
) -> Layout:
    """One world's layout from (seed, layout index, target placement index), with start
    poses and D distractors (boxes of the target's colour and size, on furniture or the
    floor, at least 1 m from the target). ``starts``: the start indices, or S for 0 .. S - 1;
    each pose is drawn from its own index alone, so pose s is the same in every list."""
    seed = check_seed(seed, "scene.seed")
    pos, size, rgba = furniture(seed, layout, n_furniture)
    half = target_size / 2
    tpos = place_target(seed, layout, target, pos, size, half)[None]
    clearance = robot_radius + 0.25
    start = np.stack(
        [
            start_pose(seed, layout, s, pos, size, tpos[:, :2], clearance, min_start_distance)
            for s in (range(starts) if isinstance(starts, int) else starts)
        ]
    )
    dpos = []
    for i in range(n_distractors):
        for attempt in range(100):
            p = place_target(seed, layout, 1000 * i + attempt, pos, size, half, stream=4)
            if np.linalg.norm(p[:2] - tpos[0, :2]) >= 1.0:
                break
        dpos.append(p)
    builder = LayoutBuilder(inventory(n_furniture, n_distractors))
    for p, h, c in zip(pos, size, rgba):
        builder.add(builder.new_piece(), "furniture", "box", p, h, c, collides=True)
    builder.add_target(0, "box", tpos[0], np.full(3, half), _TARGET_RGBA)
    for p in dpos:
        builder.add(builder.new_piece(), "distractor", "box", p, np.full(3, half), _TARGET_RGBA)
    return builder.build(tpos, np.ones(1, bool), start)


def layout_from_boxes(
    boxes: list[tuple[np.ndarray, np.ndarray]],
    target_xyz: np.ndarray,
    starts: np.ndarray,
    n_furniture: int,
    target_size: float,
) -> Layout:
    """A hand-made room world: colliding boxes given as ((3,) centre, (3,) half-size) (walls,
    partitions, obstacles; at most ``n_furniture`` of them), the target's (3,) centre and
    (K, 3) start poses. For scenarios such as two rooms joined by a door."""
    if len(boxes) > n_furniture:
        raise ValueError(f"{len(boxes)} boxes, but the template has {n_furniture} furniture slots")
    builder = LayoutBuilder(inventory(n_furniture))
    grey = np.array([0.6, 0.6, 0.62, 1.0], np.float32)
    for centre, half in boxes:
        builder.add(
            builder.new_piece(),
            "furniture",
            "box",
            np.asarray(centre),
            np.asarray(half),
            grey,
            collides=True,
        )
    half = target_size / 2
    builder.add_target(0, "box", np.asarray(target_xyz), np.full(3, half), _TARGET_RGBA)
    return builder.build(
        np.asarray(target_xyz, np.float32)[None], np.ones(1, bool), np.asarray(starts, np.float32)
    )
