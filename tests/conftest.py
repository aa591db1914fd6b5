"""Shared fixtures: one tiny config and one runner per session, so that the MJX functions
compile once and every test module reuses them."""

from __future__ import annotations

import importlib.util
import math
import os
import tempfile
from pathlib import Path

import numpy as np
import pytest

from avs_jax import compile_cache
from avs_jax.config import load_config

_RUN = os.environ.get("PYTEST_XDIST_TESTRUNUID") or f"pid{os.getpid()}"
_CACHE_DIR = os.path.join(tempfile.gettempdir(), f"avs-jax-test-cache-{_RUN}")
os.environ[compile_cache.ENV] = _CACHE_DIR
compile_cache.enable()
"""The tests (every xdist worker of one run), and the ``avs-jax`` commands they start, share
one persistent compilation cache of their own, never the user's: a program the suite compiled
once loads in later processes."""


def reference_non_detection(
    pose, pts, peak_one=False, sigma=0.4, d_max=3.0, d_min=0.4, alpha=1.0, beta=100.0, p_dmax=0.9
):
    """P(D̄ | s, τ) = 1 - p_dmax · D · A in numpy float64 for (n, 2) points ``pts`` from the
    pose (x, y, φ), 1 closer than d_min, no range cut-off."""
    d = np.hypot(pts[:, 0] - pose[0], pts[:, 1] - pose[1])
    theta = np.arctan2(pts[:, 1] - pose[1], pts[:, 0] - pose[0]) - pose[2]
    theta = (theta + np.pi) % (2 * np.pi) - np.pi
    D = np.exp(-sigma * d**2 / d_max**2)
    with np.errstate(over="ignore"):
        shape = np.exp(-((np.abs(theta) / alpha) ** beta))
    A = shape if peak_one else beta / (2 * alpha * math.gamma(1 / beta)) * shape
    return np.where(d < d_min, 1.0, 1.0 - p_dmax * D * A)


ANGLE_PEAK_PAIRINGS = [
    (False, "model", False),
    (True, "model", True),
    (True, "as_written", False),
    (False, "one", True),
]
"""(sensor.angle_peak_one, a part's angle_peak choice, whether that part is peak 1)."""

TINY = [
    "camera.width=24",
    "camera.height=18",
    "detection.min_target_pixels=2",
    "planner.restarts=4",
    "planner.iterations=20",
    "planner.seed_plans=64",
    "planner.seed_turns=4",
    "scene.furniture=4",
    "nav.cell_m=0.2",
    "nav.beams=181",
    "scene.target_size_m=0.35",
    "trials.layouts=5",
    "trials.starts=4",
    "trials.seeds=3",
    "trials.max_actions=40",
    "trials.chunk_size=10",
]


AIM_CAMERA = ["camera.width=40", "camera.height=30"]
"""The smallest camera the 21 x 21 AIM basis fits, for tests of the saliency methods."""


RESULTS = Path(__file__).resolve().parents[1] / "results"
"""The committed runs (absent from an installed copy of the tests)."""


def committed_run(name: str) -> Path:
    """``results/<name>``, or the calling test skipped where it is absent."""
    path = RESULTS / name
    if not path.is_dir():
        pytest.skip(f"results/{name} is absent (an installed copy of the tests)")
    return path


def bench_module(name: str):
    """``bench/<name>.py`` as a module (bench/ is not a package)."""
    path = Path(__file__).resolve().parents[1] / "bench" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def tiny_with(*extra: str):
    """The tiny config with a 40 x 30 camera and further ``section.key=value`` overrides."""
    return load_config("paper.toml", TINY + AIM_CAMERA + list(extra))


@pytest.fixture(scope="session")
def tiny_config():
    return load_config("paper.toml", TINY)


@pytest.fixture(scope="session")
def runner(tiny_config):
    from avs_jax.experiments import Runner

    return Runner(tiny_config)


_COMPILE_SECONDS: dict[str, float] = {}
_CURRENT = ["(collection)"]


def _on_duration(event: str, seconds: float, **_) -> None:
    if event.startswith("/jax/core/compile/") or event.startswith("/jax/compilation_cache/"):
        _COMPILE_SECONDS[_CURRENT[0]] = _COMPILE_SECONDS.get(_CURRENT[0], 0.0) + seconds


def pytest_configure(config):
    import jax

    jax.monitoring.register_event_duration_secs_listener(_on_duration)


def pytest_runtest_setup(item):
    _CURRENT[0] = item.nodeid


def pytest_terminal_summary(terminalreporter):
    """The tests that spent longest tracing, lowering and compiling (fixtures included)."""
    if not _COMPILE_SECONDS:
        return
    total = sum(_COMPILE_SECONDS.values())
    terminalreporter.write_sep("=", f"JAX compile time: {total:.0f} s in this process")
    for name, seconds in sorted(_COMPILE_SECONDS.items(), key=lambda kv: -kv[1])[:15]:
        terminalreporter.write_line(f"{seconds:8.1f} s  {name}")
