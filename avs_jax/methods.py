"""The search methods: one registry entry of flags per method, asked by every caller.

A method is a combination of a prior (uniform or the Gaussian on the true target), a
bottom-up map (AIM, on the host), a top-down map (colour backprojection, on device) and
whether the top-down map is computed on the image masked by the bottom-up one.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Method:
    """One search method: name and flags (prior, bottom_up, top_down, masked)."""

    name: str
    prior: bool = False
    bottom_up: bool = False
    top_down: bool = False
    masked: bool = False

    @property
    def attends(self) -> bool:
        """Whether the method computes a saliency map f."""
        return self.bottom_up or self.top_down

    @property
    def attention(self) -> tuple[bool, bool, bool]:
        """(bottom_up, top_down, masked): what the search computes per image; methods that
        share it share one compiled search."""
        return (self.bottom_up, self.top_down, self.masked)

    @property
    def on_device(self) -> bool:
        """Whether it runs entirely on device (no host AIM round trip)."""
        return not self.bottom_up


REGISTRY: dict[str, Method] = {
    m.name: m
    for m in (
        Method("NOSAL"),
        Method("PRIOR", prior=True),
        Method("BU", bottom_up=True),
        Method("TD", top_down=True),
        Method("BU+TD", bottom_up=True, top_down=True),
        Method("BU+BU*TD", bottom_up=True, top_down=True, masked=True),
    )
}
"""Every method by name. ``BU+BU*TD`` is the paper's BU+BU⊙TD."""

METHOD_NAMES = tuple(REGISTRY)


def method_named(name: str | Method) -> Method:
    """The registry entry of a method name (a Method passes through); ValueError if unknown."""
    if isinstance(name, Method):
        return name
    if name not in REGISTRY:
        raise ValueError(f"method {name!r} is unknown; allowed: {', '.join(REGISTRY)}")
    return REGISTRY[name]
