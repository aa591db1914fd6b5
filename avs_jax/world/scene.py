"""Scene templates: one MJCF structure per family, with slots that layouts fill.

A template is the family's fixed MJCF (floor, lights, materials) plus the slots of its
:class:`~avs_jax.world.layout.Inventory` (pools of boxes, spheres, capsules and ellipsoids,
colliding or visual only, and each target's part geoms), with the robot attached. Every
world of a batch shares this structure; per-world layouts only change the slots' positions,
orientations, sizes and colours.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np

from avs_jax.config_files import ConfigError, find_file, missing_reason
from avs_jax.world.layout import Inventory

ROBOT_BODY = "robot"
ROBOT_PREFIX = "robot/"
FLOOR_GEOM = "floor"


def resolve_scene_path(name: str, field: str) -> Path:
    """The scene file ``name`` means, as an absolute path: a path with a folder part exactly
    that file; a bare name the file of that name in the working folder, else the shipped one
    in ``scenes`` (:func:`avs_jax.config_files.find_file`). ConfigError naming ``field`` if none."""
    found, shipped = find_file(name, "scenes")
    if found is None:
        raise ConfigError(f"{field} = '{name}': scene file {missing_reason(name, shipped)}")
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

    slot_ids: (S,) int32 geom ids of the addressed geoms, in the inventory's order;
    target_ids: (P,) int32 geom ids of all targets' parts; geom_target: (ngeom,) int32, the
    target a geom belongs to or -1; floor_id, robot_body: ints.
    """

    model: mujoco.MjModel
    inventory: Inventory
    slot_ids: np.ndarray
    target_ids: np.ndarray
    geom_target: np.ndarray
    floor_id: int
    robot_body: int

    @property
    def n_targets(self) -> int:
        return len(self.inventory.targets)


GEOM_TYPE_IDS = {
    "box": mujoco.mjtGeom.mjGEOM_BOX,
    "sphere": mujoco.mjtGeom.mjGEOM_SPHERE,
    "capsule": mujoco.mjtGeom.mjGEOM_CAPSULE,
    "ellipsoid": mujoco.mjtGeom.mjGEOM_ELLIPSOID,
}
TARGET_GROUP = 2
"""Geom group of target parts (other slots are in group 0)."""


def slot_names(inventory: Inventory) -> list[str]:
    """Geom names of the inventory's slots, in template order."""
    names, counters = [], {}
    for kind, collides, target in inventory.slot_keys():
        if target >= 0:
            key = f"target{target}"
        else:
            key = f"{kind}_c" if collides else kind
        names.append(f"{key}_{counters.get(key, 0)}")
        counters[key] = counters.get(key, 0) + 1
    return names


def _add_slots(spec: mujoco.MjSpec, inventory: Inventory) -> None:
    """The inventory's geoms, parked below the floor; layouts move, orient and size them.
    Colliding slots touch only the robot: contype 1 / conaffinity 2 against its 2 / 1."""
    for i, (name, (kind, collides, target)) in enumerate(
        zip(slot_names(inventory), inventory.slot_keys())
    ):
        spec.worldbody.add_geom(
            name=name,
            type=GEOM_TYPE_IDS[kind],
            size=[0.05, 0.05, 0.05],
            pos=[-5.0 - 0.01 * i, -5.0, -50.0],
            contype=1 if collides else 0,
            conaffinity=2 if collides else 0,
            group=TARGET_GROUP if target >= 0 else 0,
        )


def template_spec(
    scene_file: str, robot_file: str, inventory: Inventory, timestep: float
) -> mujoco.MjSpec:
    """The uncompiled template: the family MJCF, the robot attached, the inventory's slots."""
    spec = load_spec(scene_file, "scene.scene_file")
    robot = load_spec(robot_file, "scene.robot_file")
    if not any(True for _ in spec.materials):
        spec.add_material(name="default", rgba=[1, 1, 1, 1])  # mjx.ray needs one material
    spec.option.timestep = timestep
    body = robot.body(ROBOT_BODY)
    if body is None:
        raise ConfigError(f"scene.robot_file = '{robot_file}': has no body named '{ROBOT_BODY}'")
    spec.worldbody.add_frame().attach_body(body, ROBOT_PREFIX, "")
    _add_slots(spec, inventory)
    return spec


def build_template(
    scene_file: str,
    robot_file: str,
    inventory: Inventory,
    timestep: float,
    robot_radius: float,
) -> SceneTemplate:
    """Compile the family MJCF with the inventory's slots and the robot attached."""
    spec = template_spec(scene_file, robot_file, inventory, timestep)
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
    slots = np.array([name_id[n] for n in slot_names(inventory)], np.int32)
    # slots are moved and turned per world: never take their frame from the body's
    model.geom_sameframe[slots] = mujoco.mjtSameFrame.mjSAMEFRAME_NONE
    slot_target = np.array([t for _, _, t in inventory.slot_keys()], np.int32)
    geom_target = np.full(model.ngeom, -1, np.int32)
    geom_target[slots] = slot_target
    return SceneTemplate(
        model,
        inventory,
        slots,
        slots[slot_target >= 0],
        geom_target,
        name_id[FLOOR_GEOM],
        model.body(ROBOT_PREFIX + ROBOT_BODY).id,
    )
