"""The scene families and facts about them that do not need a compiled scene."""

from __future__ import annotations

from avs_jax.config import Config

TARGET_NAMES = {
    "room": ("red box",),
    "office": ("red biscuit box", "green glue bottle", "blue figurine"),
    "disaster": ("human 1", "human 2", "human 3", "human 4"),
}
"""Per family, the name of each target index (``trials.target`` in the trial grid)."""


def target_names(config: Config) -> tuple[str, ...]:
    """The names of the config's family's targets, by target index."""
    return TARGET_NAMES[config.scene.family]
