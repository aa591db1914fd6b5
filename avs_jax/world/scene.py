"""Scene templates: one MJCF structure per family, with slots that layouts fill.

A template is the family's fixed MJCF (floor, walls, lights, materials) plus ``F`` furniture
slots (boxes that collide with the robot) and ``T`` target slots (visual boxes), with the
robot attached. Every world of a batch shares this structure; per-world layouts only change
the slots' positions, orientations, sizes and colours.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from avs_jax.config import ConfigError, find_file

ROBOT_BODY = "robot"
ROBOT_PREFIX = "robot/"
FLOOR_GEOM = "floor"


def resolve_scene_path(name: str, field: str) -> Path:
    """A scene file as given, else one of that name in the shipped ``scenes`` folder."""
    found, shipped = find_file(name, "scenes")
    if found is None:
        raise ConfigError(f"{field} = '{name}': scene file not found (nor in {shipped})")
    return found


def load_spec(name: str, field: str) -> mujoco.MjSpec:
    """Parse an MJCF file into an MjSpec; a malformed file raises ConfigError naming it."""
    path = resolve_scene_path(name, field)
    try:
        return mujoco.MjSpec.from_file(str(path))
    except ValueError as e:
        raise ConfigError(f"{field} = '{path}': malformed MJCF: {e}") from e


@dataclass(frozen=True)
class SceneTemplate:
    """A compiled template and the geom ids that layouts address.

    furniture_ids: (F,) int; target_ids: (T,) int; distractor_ids: (D,) int (visual boxes
    of the targets' colour); geom_target: (ngeom,) int32, the target slot a geom belongs to
    or -1; floor_id, robot_body: ints.
    """

    model: mujoco.MjModel
    furniture_ids: np.ndarray
    target_ids: np.ndarray
    distractor_ids: np.ndarray
    geom_target: np.ndarray
    floor_id: int
    robot_body: int


def _add_slots(spec: mujoco.MjSpec, kind: str, count: int, row: float, collides: bool) -> None:
    """Box geoms ``{kind}_{i}`` parked outside the map; layouts move and size them. Colliding
    slots (furniture) touch only the robot: contype 1 / conaffinity 2 against its 2 / 1."""
    for i in range(count):
        spec.worldbody.add_geom(
            name=f"{kind}_{i}",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[0.05, 0.05, 0.05],
            pos=[-5.0 - i, row, 0.05],
            contype=1 if collides else 0,
            conaffinity=2 if collides else 0,
        )


def build_template(
    scene_file: str,
    robot_file: str,
    n_furniture: int,
    n_targets: int,
    timestep: float,
    robot_radius: float,
    n_distractors: int = 0,
) -> SceneTemplate:
    """Compile the family MJCF with furniture and target slots and the robot attached."""
    spec = load_spec(scene_file, "scene.scene_file")
    robot = load_spec(robot_file, "scene.robot_file")
    if not any(True for _ in spec.materials):
        spec.add_material(name="default", rgba=[1, 1, 1, 1])  # mjx.ray needs one material
    spec.option.timestep = timestep
    body = robot.body(ROBOT_BODY)
    if body is None:
        raise ConfigError(f"scene.robot_file = '{robot_file}': has no body named '{ROBOT_BODY}'")
    spec.worldbody.add_frame().attach_body(body, ROBOT_PREFIX, "")
    _add_slots(spec, "furniture", n_furniture, row=-5.0, collides=True)
    _add_slots(spec, "target", n_targets, row=-6.0, collides=False)
    _add_slots(spec, "distractor", n_distractors, row=-7.0, collides=False)
    try:
        model = spec.compile()
    except ValueError as e:
        raise ConfigError(f"scene.scene_file = '{scene_file}': does not compile: {e}") from e
    for g in range(model.ngeom):
        if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_CYLINDER:
            raise ConfigError(
                f"scene.scene_file = '{scene_file}': geom '{model.geom(g).name}' is a "
                "cylinder, which mjx.ray cannot see; use a capsule, box or ellipsoid"
            )
    robot_geoms = np.nonzero(model.geom_bodyid == model.body(ROBOT_PREFIX + ROBOT_BODY).id)[0]
    colliding = [g for g in robot_geoms if model.geom_contype[g] or model.geom_conaffinity[g]]
    if len(colliding) != 1 or model.geom_type[colliding[0]] != mujoco.mjtGeom.mjGEOM_SPHERE:
        raise ConfigError(
            f"scene.robot_file = '{robot_file}': the robot needs exactly one "
            "colliding geom, a sphere"
        )
    model.geom_size[colliding[0], 0] = robot_radius
    model.geom_pos[colliding[0], 2] = robot_radius
    model.geom_rbound[colliding[0]] = robot_radius
    name_id = {model.geom(i).name: i for i in range(model.ngeom)}
    if FLOOR_GEOM not in name_id:
        raise ConfigError(f"scene.scene_file = '{scene_file}': has no geom named '{FLOOR_GEOM}'")
    furniture = np.array([name_id[f"furniture_{i}"] for i in range(n_furniture)], np.int32)
    targets = np.array([name_id[f"target_{i}"] for i in range(n_targets)], np.int32)
    distractors = np.array([name_id[f"distractor_{i}"] for i in range(n_distractors)], np.int32)
    geom_target = np.full(model.ngeom, -1, np.int32)
    geom_target[targets] = np.arange(n_targets)
    return SceneTemplate(
        model,
        furniture,
        targets,
        distractors,
        geom_target,
        name_id[FLOOR_GEOM],
        model.body(ROBOT_PREFIX + ROBOT_BODY).id,
    )
