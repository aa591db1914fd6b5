"""Reference layouts as stand-alone MJCF files that open in MuJoCo's viewer.

Reference layout i of a family is the world (layout i, target 0, start 0) of the shipped
``paper.toml`` with ``scene.family`` set: its used slots become named geoms (parked ones are
left out), the robot stands at the start pose (keyframe ``start``). ``python -m
avs_jax.world.export`` rewrites ``scenes/<family>_<i>.xml``; a test checks they are current.
"""

from __future__ import annotations

import sys
from pathlib import Path

import mujoco
import numpy as np

from avs_jax.config import Config, ConfigError, load_config, package_dir
from avs_jax.world.families import FAMILIES, family_of, scene_file
from avs_jax.world.layout import Layout
from avs_jax.world.scene import slot_names, template_spec


def reference_config(family: str) -> Config:
    """The config the reference layouts of ``family`` are drawn with."""
    return load_config("paper.toml", [f"scene.family={family}"])


def reference_layout(family: str, index: int) -> Layout:
    """Reference layout ``index`` of ``family``; ConfigError for an unknown family or an
    index out of range."""
    fam = family_of(family)
    if (
        isinstance(index, bool)
        or not isinstance(index, int)
        or not (0 <= index < fam.reference_layouts)
    ):
        allowed = f"0 to {fam.reference_layouts - 1}" if fam.reference_layouts else "none"
        raise ConfigError(
            f"layout = {index!r}: the {family} family's reference layouts are {allowed}"
        )
    config = reference_config(family)
    return fam.world(config, index, 0, 0)


def layout_xml(config: Config, layout: Layout) -> str:
    """MJCF text of one world: the family's fixed parts, its used slots and the robot."""
    fam = family_of(config)
    spec = template_spec(
        scene_file(config), config.scene.robot_file, fam.inventory(config), config.robot.timestep_s
    )
    names = slot_names(fam.inventory(config))
    for i, name in enumerate(names):
        geom = spec.geom(name)
        if not layout.active[i]:
            spec.delete(geom)
            continue
        geom.pos = layout.geom_pos[i].astype(float)
        geom.quat = layout.geom_quat[i].astype(float)
        geom.size = layout.geom_size[i].astype(float)
        geom.rgba = layout.geom_rgba[i].astype(float)
    qpos = np.zeros(spec.compile().nq)
    qpos[:3] = layout.start[0]
    spec.add_key(name="start", qpos=qpos.tolist())
    return spec.to_xml()


def reference_path(family: str, index: int) -> Path:
    """Where reference layout ``index`` of ``family`` is shipped."""
    return package_dir("scenes") / f"{family}_{index}.xml"


def export_references(out: Path | None = None) -> list[Path]:
    """Write every family's reference layouts; returns the paths written."""
    written = []
    for name, fam in FAMILIES.items():
        for i in range(fam.reference_layouts):
            path = (out / f"{name}_{i}.xml") if out else reference_path(name, i)
            path.write_text(layout_xml(reference_config(name), reference_layout(name, i)))
            written.append(path)
    return written


if __name__ == "__main__":
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else None
    for path in export_references(out):
        model = mujoco.MjModel.from_xml_path(str(path))
        print(f"{path}: {model.ngeom} geoms")
