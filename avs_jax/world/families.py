"""The scene families: their scene files, slots, targets and how a trial's world is drawn.

A trial is (layout, target, start). ``room``: target is a placement of its one red box and
start a start pose. ``office``: target picks the object (0 red biscuit box, 1 green glue
bottle, 2 blue figurine) and start draws that object's placement and the robot's start.
``disaster``: target is a placement variant of the four humans, all of which must be found,
and start picks one of the poses by the windows and doors.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from avs_jax.config import Config, ConfigError
from avs_jax.world import disaster, office, room
from avs_jax.world.layout import SIZE_M, Inventory, Layout
from avs_jax.world.scene import SceneTemplate, build_template


@dataclass(frozen=True)
class Family:
    """A scene family.

    scene_file: its shipped fixed MJCF; reference_layouts: how many layouts are exported as
    ``scenes/<name>_<i>.xml``; max_targets: the largest ``trials.targets`` (None: any);
    max_starts: how many start indices it has (None: any, each index a draw of its own);
    template_per_target: whether each target index has its own top-down colour template;
    template_label: the target parts (label prefix after ``target<t>/``) the template is
    made of ('' for all).
    """

    name: str
    scene_file: str
    reference_layouts: int
    max_targets: int | None
    max_starts: int | None
    template_per_target: bool
    template_label: str
    inventory: Callable[[Config], Inventory]
    world: Callable[[Config, int, int, int], Layout]
    names: Callable[[int], str]


def _room_world(config: Config, layout: int, target: int, start: int) -> Layout:
    sc = config.scene
    return room.make_layout(
        sc.seed,
        layout,
        target,
        [start],
        sc.furniture,
        sc.target_size_m,
        config.robot.radius_m,
        n_distractors=sc.distractors,
    )


FAMILIES = {
    "room": Family(
        name="room",
        scene_file="room.xml",
        reference_layouts=0,
        max_targets=None,
        max_starts=None,
        template_per_target=False,
        template_label="",
        inventory=lambda c: room.inventory(c.scene.furniture, c.scene.distractors),
        world=_room_world,
        names=lambda t: "red box" if t == 0 else f"red box (placement {t})",
    ),
    "office": Family(
        name="office",
        scene_file="office.xml",
        reference_layouts=office.REFERENCE_LAYOUTS,
        max_targets=len(office.TARGET_PARTS),
        max_starts=None,
        template_per_target=True,
        template_label="",
        inventory=lambda c: office.INVENTORY,
        world=lambda c, layout, target, start: office.make_office(
            c.scene.seed, layout, target, start, c.robot.radius_m
        ),
        names=lambda t: office.TARGET_NAMES[t],
    ),
    "disaster": Family(
        name="disaster",
        scene_file="disaster.xml",
        reference_layouts=disaster.REFERENCE_LAYOUTS,
        max_targets=None,
        max_starts=disaster.START_POSES,
        template_per_target=False,
        template_label="skin",
        inventory=lambda c: disaster.INVENTORY,
        world=lambda c, layout, target, start: disaster.make_disaster(
            c.scene.seed, layout, target, start, c.robot.radius_m
        ),
        names=lambda t: "four humans" if t == 0 else f"four humans (placement {t})",
    ),
}


def family_of(config: Config | str) -> Family:
    """The family of a config (or a family name); ConfigError for an unknown name."""
    name = config if isinstance(config, str) else config.scene.family
    if name not in FAMILIES:
        raise ConfigError(f"scene.family = {name!r}: unknown; choose one of {sorted(FAMILIES)}")
    return FAMILIES[name]


def scene_file(config: Config) -> str:
    """The config's scene file: ``scene.scene_file`` if set, else its family's."""
    return config.scene.scene_file or family_of(config).scene_file


def target_names(config: Config) -> tuple[str, ...]:
    """The name of each of the config's target indices (``trials.targets`` of them)."""
    fam = family_of(config)
    return tuple(fam.names(t) for t in range(config.trials.targets))


def check_trials(config: Config) -> None:
    """ConfigError if the trial grid asks for more targets or starts than the family has."""
    fam = family_of(config)
    t = config.trials
    if fam.max_targets is not None and t.targets > fam.max_targets:
        raise ConfigError(
            f"trials.targets = {t.targets}: the {fam.name} family has "
            f"{fam.max_targets} targets (allowed: 1 to {fam.max_targets})"
        )
    if fam.max_starts is not None and t.first_start + t.starts > fam.max_starts:
        raise ConfigError(
            f"trials.first_start = {t.first_start} with trials.starts = {t.starts}: the "
            f"{fam.name} family has {fam.max_starts} start poses (0 to {fam.max_starts - 1}); "
            f"allowed: first_start + starts <= {fam.max_starts}"
        )


def check_world_size(config: Config) -> None:
    """ConfigError unless ``grid.size_m`` is the scene families' world side."""
    if abs(config.grid.size_m - SIZE_M) > 1e-9:
        raise ConfigError(
            f"grid.size_m = {config.grid.size_m}: the scene families' worlds are {SIZE_M:g} m "
            f"a side; allowed: {SIZE_M:g}"
        )


def family_template(config: Config) -> SceneTemplate:
    """The config's family template: its scene file, its inventory's slots and the robot."""
    check_world_size(config)
    rc = config.robot
    return build_template(
        scene_file(config),
        config.scene.robot_file,
        family_of(config).inventory(config),
        rc.timestep_s,
        rc.radius_m,
    )
