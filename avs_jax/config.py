"""Typed run configuration: dataclasses, TOML loading, dotted overrides and validation.

A run config has one section per pipeline stage. Every field carries its allowed range in
its metadata; :func:`validate` checks them all and raises :class:`ConfigError` naming the
field, the value and what is allowed, before anything is compiled.

From a validated :class:`Config`, :func:`static_of` gives the hashable shape-determining
part (never traced) and :func:`params_of` the dynamic pytree of floats that can be traced
and vmapped for sweeps.
"""

from __future__ import annotations

import dataclasses
import math
import os
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, get_type_hints

import jax
import jax.numpy as jnp

from avs_jax.methods import METHOD_NAMES as METHODS


class ConfigError(ValueError):
    """A configuration value, key or file that is not allowed."""


def _f(default: Any, **rules: Any) -> Any:
    """A dataclass field with validation rules (gt, ge, lt, le, choices, min_len)."""
    return field(default=default, metadata=rules)


@dataclass(frozen=True)
class GridConfig:
    """The belief grid over the square map."""

    size_m: float = _f(20.0, gt=0.0)
    cell_m: float = _f(1.0, gt=0.0)


@dataclass(frozen=True)
class SensorConfig:
    """Non-detection model P(D̄|s,τ) = 1 - p_dmax · D · A (DESIGN §4)."""

    sigma: float = _f(0.4, ge=0.0)
    d_max_m: float = _f(3.0, gt=0.0)
    d_min_m: float = _f(0.4, ge=0.0)
    alpha_rad: float = _f(1.0, gt=0.0)
    beta: float = _f(100.0, gt=0.0)
    p_dmax: float = _f(0.9, ge=0.0, le=1.0)
    angle_peak_one: bool = _f(False)
    range_cutoff: bool = _f(True)  # P(D̄) = 1 beyond d_max (DESIGN §4 "Range")
    range_cutoff_width_m: float = _f(0.03, gt=0.0)  # the planner's smooth cut-off


@dataclass(frozen=True)
class CameraConfig:
    """The robot's ray-cast camera."""

    width: int = _f(160, ge=4, le=4096)
    height: int = _f(120, ge=4, le=4096)
    fov_deg: float = _f(110.0, gt=0.0, lt=180.0)
    max_range_m: float = _f(30.0, gt=0.0)
    culling: bool = _f(True)  # per-tile culling in front of mjx.ray (sensing/culling.py)
    tiles_x: int = _f(8, ge=1)
    tiles_y: int = _f(6, ge=1)
    quota_box: int = _f(96, ge=0)  # candidates kept per tile and geom type
    quota_ellipsoid: int = _f(24, ge=0)
    quota_capsule: int = _f(24, ge=0)
    quota_sphere: int = _f(8, ge=0)


@dataclass(frozen=True)
class DetectionConfig:
    """Ground-truth detection: visible pixels, range and a Bernoulli draw."""

    min_target_pixels: int = _f(20, ge=1)
    stochastic: bool = _f(True)


@dataclass(frozen=True)
class BeliefConfig:
    """Belief fusion and priors."""

    epsilon: float = _f(0.3, ge=0.0, le=1.0)
    prior_sigma_m: float = _f(3.5, gt=0.0)
    occlusion_aware: bool = _f(False)
    found_clear_radius_m: float = _f(1.0, ge=0.0)


@dataclass(frozen=True)
class AttentionConfig:
    """Bottom-up AIM (host), top-down backprojection (device) and their fusion."""

    basis: str = _f("builtin", min_len=1)
    aim_bins: int = _f(1000, ge=2, le=100000)
    th_aim: float = _f(0.95, ge=0.0, lt=1.0)
    omega_a: float = _f(0.2, ge=0.0, le=1.0)
    omega_b: float = _f(0.8, ge=0.0, le=1.0)
    bp_bins: int = _f(64, ge=1, le=256)
    bp_chromaticity: bool = _f(False)
    bp_binarize: bool = _f(False)
    workers: int = _f(0, ge=0, le=1024)


@dataclass(frozen=True)
class PlannerConfig:
    """The n-step planner: J, its heuristic and the optax multi-start optimiser."""

    horizon: int = _f(3, ge=1, le=16)
    execute: int = _f(2, ge=1, le=16)
    restarts: int = _f(16, ge=1, le=4096)
    seed_plans: int = _f(512, ge=0, le=1_000_000)
    seed_turns: int = _f(8, ge=1, le=360)
    seed_steps: int = _f(1, ge=1, le=100)
    iterations: int = _f(100, ge=1, le=100000)
    optimizer: str = _f("adam", choices=("adam", "sgd", "lbfgs"))
    learning_rate: float = _f(0.05, gt=0.0)
    heuristic_lambda: float = _f(0.9, ge=0.0, le=1.0)
    heuristic_speed_mps: float = _f(0.7, gt=0.0)
    turn_max_deg: float = _f(180.0, gt=0.0, le=180.0)
    step_max_m: float = _f(1.0, gt=0.0)
    obstacle_penalty: float = _f(1.0, ge=0.0)
    bounds_penalty: float = _f(1.0, ge=0.0)
    margin_m: float = _f(0.4, ge=0.0)
    beta_anneal_from: float = _f(0.0, ge=0.0)
    heuristic_distance: str = _f("euclidean", choices=("euclidean", "geodesic"))


@dataclass(frozen=True)
class NavConfig:
    """The navigation stack: laser scan, navigation map, cost-to-go field, path following."""

    enabled: bool = _f(True)  # false: the robot turns, then drives straight until contact
    beams: int = _f(271, ge=3, le=4096)
    fov_deg: float = _f(270.0, gt=0.0, le=360.0)
    range_m: float = _f(30.0, gt=0.0)
    height_m: float = _f(0.3, gt=0.0)
    cell_m: float = _f(0.1, gt=0.0)
    unknown_free: bool = _f(True)
    inflation_m: float = _f(0.1, ge=0.0)
    cost_radius_m: float = _f(1.0, gt=0.0)
    cost_weight: float = _f(3.0, ge=0.0)
    goal_band_m: float = _f(0.2, gt=0.0)
    goal_tolerance_m: float = _f(0.1, gt=0.0)
    lookahead_m: float = _f(0.5, gt=0.0)
    replan_s: float = _f(2.0, gt=0.0)
    max_iterations: int = _f(4000, ge=1, le=1_000_000)
    timeout_s_per_m: float = _f(3.0, gt=0.0)


@dataclass(frozen=True)
class RobotConfig:
    """Pioneer-3-like base: limits of the controller and the MJX physics."""

    v_min_mps: float = _f(0.1, ge=0.0)
    v_max_mps: float = _f(0.7, gt=0.0)
    omega_max_dps: float = _f(45.0, gt=0.0)
    accel_max_mps2: float = _f(2.5, gt=0.0)
    timestep_s: float = _f(0.05, gt=0.0, le=0.2)
    action_timeout_s: float = _f(10.0, gt=0.0)
    radius_m: float = _f(0.3, gt=0.0)
    camera_height_m: float = _f(0.9, gt=0.0)


@dataclass(frozen=True)
class SceneConfig:
    """Scene family and its procedural layout parameters."""

    family: str = _f("room", choices=("room", "office", "disaster"))
    seed: int = _f(0, ge=0)
    furniture: int = _f(8, ge=0, le=64)
    target_size_m: float = _f(0.25, gt=0.0)
    distractors: int = _f(0, ge=0, le=64)
    scene_file: str = _f("", min_len=0)
    robot_file: str = _f("robot.xml", min_len=1)


@dataclass(frozen=True)
class TrialsConfig:
    """The trial grid: layouts x targets x starts x methods x seeds."""

    layouts: int = _f(3, ge=1)
    targets: int = _f(1, ge=1)
    starts: int = _f(3, ge=1)
    methods: tuple[str, ...] = _f(("NOSAL", "PRIOR"), min_len=1, each=METHODS)
    seeds: int = _f(1, ge=1)
    seed: int = _f(0, ge=0)
    max_actions: int = _f(100, ge=1)
    chunk_size: int = _f(32, ge=1)


@dataclass(frozen=True)
class Config:
    """The whole run configuration."""

    grid: GridConfig = field(default_factory=GridConfig)
    sensor: SensorConfig = field(default_factory=SensorConfig)
    camera: CameraConfig = field(default_factory=CameraConfig)
    detection: DetectionConfig = field(default_factory=DetectionConfig)
    belief: BeliefConfig = field(default_factory=BeliefConfig)
    attention: AttentionConfig = field(default_factory=AttentionConfig)
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    robot: RobotConfig = field(default_factory=RobotConfig)
    nav: NavConfig = field(default_factory=NavConfig)
    scene: SceneConfig = field(default_factory=SceneConfig)
    trials: TrialsConfig = field(default_factory=TrialsConfig)


SECTIONS: dict[str, type] = get_type_hints(Config)


def package_dir(name: str) -> Path:
    """The folder ``configs`` or ``scenes``, installed inside the package or beside it."""
    here = Path(__file__).resolve().parent
    for candidate in (here / name, here.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"cannot find the '{name}' folder next to {here}")


def has_folder_part(path: str | Path) -> bool:
    """Whether ``path`` names a folder as well as a file (``configs/smoke.toml``,
    ``./smoke.toml``, an absolute path), unlike a bare name (``smoke.toml``)."""
    text = os.fspath(path)
    return os.path.basename(text) != text or text in (".", "..")


def find_file(path: str | Path, folder: str) -> tuple[Path | None, Path]:
    """(the file ``path`` means, or None; the shipped ``folder`` searched).

    A path with a folder part means exactly that file. A bare name means the file of that
    name in the working folder if there is one, else the one in the shipped ``folder``
    (``configs`` or ``scenes``). A folder is never a file.
    """
    p = Path(path)
    shipped = package_dir(folder)
    candidates = (p,) if has_folder_part(path) else (p, shipped / p.name)
    for candidate in candidates:
        if candidate.is_file():
            return Path(os.path.abspath(candidate)), shipped
    return None, shipped


def missing_reason(path: str | Path, shipped: Path) -> str:
    """Why :func:`find_file` found no file for ``path``: "is a folder, not a file" or
    "not found (...)" with what was searched and what is shipped."""
    p = Path(path)
    if p.is_dir():
        return "is a folder, not a file"
    names = sorted(f.name for f in shipped.iterdir() if f.is_file() and f.suffix == p.suffix)
    if has_folder_part(path):
        hint = (
            f"; for the shipped {p.name} give its bare name '{p.name}'" if p.name in names else ""
        )
        return f"not found (a path with a folder part must exist{hint})"
    return f"not found, here nor in {shipped} (shipped: {', '.join(names) or 'none'})"


def resolve_config_path(path: str | Path) -> Path:
    """The config file ``path`` means (see :func:`find_file`), as an absolute path;
    ConfigError naming it if there is none."""
    found, shipped = find_file(path, "configs")
    if found is None:
        raise ConfigError(f"config file '{path}' {missing_reason(path, shipped)}")
    return found


def _coerce(section: str, name: str, hint: Any, value: Any) -> Any:
    where = f"{section}.{name}"
    if hint is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{where} = {value!r}: expected true or false")
        return value
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where} = {value!r}: expected an integer")
        return value
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{where} = {value!r}: expected a number")
        try:
            return float(value)
        except OverflowError:  # an integer beyond the float range
            raise ConfigError(f"{where} = {value!r} is not allowed: too large") from None
    if hint is str:
        if not isinstance(value, str):
            raise ConfigError(f"{where} = {value!r}: expected a string")
        return value
    if hint == tuple[str, ...]:
        if isinstance(value, str):
            value = [value]
        if not isinstance(value, (list, tuple)) or not all(isinstance(v, str) for v in value):
            raise ConfigError(f"{where} = {value!r}: expected a list of strings")
        return tuple(value)
    raise TypeError(f"unsupported config type {hint} for {where}")


def from_dict(data: dict[str, Any]) -> Config:
    """Build and validate a :class:`Config` from nested dicts, rejecting unknown keys."""
    sections = {}
    for section, values in data.items():
        if section not in SECTIONS:
            raise ConfigError(f"unknown config section '{section}'; allowed: {', '.join(SECTIONS)}")
        if not isinstance(values, dict):
            raise ConfigError(f"config section '{section}' must be a table, got {values!r}")
        cls = SECTIONS[section]
        hints = get_type_hints(cls)
        known = {f.name for f in dataclasses.fields(cls)}
        kwargs = {}
        for name, value in values.items():
            if name not in known:
                raise ConfigError(
                    f"unknown config key '{section}.{name}'; allowed in [{section}]: "
                    f"{', '.join(sorted(known))}"
                )
            kwargs[name] = _coerce(section, name, hints[name], value)
        sections[section] = cls(**kwargs)
    config = Config(**sections)
    validate(config)
    return config


def to_dict(config: Config) -> dict[str, dict[str, Any]]:
    """The config as nested plain dicts (lists for tuples), ready for TOML."""
    out = {}
    for f in dataclasses.fields(config):
        sec = dataclasses.asdict(getattr(config, f.name))
        out[f.name] = {k: list(v) if isinstance(v, tuple) else v for k, v in sec.items()}
    return out


def _check_field(where: str, value: Any, rules: dict[str, Any]) -> None:
    def fail(allowed: str) -> None:
        raise ConfigError(f"{where} = {value!r} is not allowed: must be {allowed}")

    if isinstance(value, float) and not math.isfinite(value):
        fail("a finite number")
    if "gt" in rules and not value > rules["gt"]:
        fail(f"> {rules['gt']}")
    if "ge" in rules and not value >= rules["ge"]:
        fail(f">= {rules['ge']}" + (f" and <= {rules['le']}" if "le" in rules else ""))
    if "lt" in rules and not value < rules["lt"]:
        fail(f"< {rules['lt']}")
    if "le" in rules and not value <= rules["le"]:
        fail(f"<= {rules['le']}" + (f" and >= {rules['ge']}" if "ge" in rules else ""))
    if "choices" in rules and value not in rules["choices"]:
        fail(f"one of {', '.join(map(repr, rules['choices']))}")
    if "min_len" in rules and len(value) < rules["min_len"]:
        fail(f"of length >= {rules['min_len']}")
    if "each" in rules:
        for v in value:
            if v not in rules["each"]:
                raise ConfigError(f"{where} contains {v!r}; allowed: {', '.join(rules['each'])}")


MAX_TRIALS = 1_000_000
"""The most trials a run's grid may hold (layouts x targets x starts x methods x seeds)."""

MAX_CHUNK = 65_536
"""The most worlds ``trials.chunk_size`` may batch."""

MAX_SEED = 2**32 - 1
"""The largest ``trials.seed`` and ``scene.seed``: JAX keys take 32 bits of the seed (a larger
one would silently equal a smaller one)."""


def _check_trials(t: Any) -> None:
    """Bounds of the trial grid: its size, the chunk size, the seed and distinct methods."""
    for i, m in enumerate(t.methods):
        if m in t.methods[:i]:
            raise ConfigError(f"trials.methods = {list(t.methods)!r} lists {m!r} twice")
    counts = (t.layouts, t.targets, t.starts, len(t.methods), t.seeds)
    size = math.prod(counts)
    if size > MAX_TRIALS:
        raise ConfigError(
            f"the trial grid would hold {size:,} trials (layouts {t.layouts} x targets "
            f"{t.targets} x starts {t.starts} x methods {len(t.methods)} x seeds {t.seeds}); "
            f"allowed: at most {MAX_TRIALS:,}"
        )
    if t.chunk_size > MAX_CHUNK:
        raise ConfigError(
            f"trials.chunk_size = {t.chunk_size} is not allowed: must be <= {MAX_CHUNK}"
        )
    if t.seed > MAX_SEED:
        raise ConfigError(f"trials.seed = {t.seed} is not allowed: must be <= {MAX_SEED} (32 bits)")


def validate(config: Config) -> None:
    """Check every field's range and the cross-field constraints; raise ConfigError."""
    for section in dataclasses.fields(config):
        sec = getattr(config, section.name)
        for f in dataclasses.fields(sec):
            _check_field(f"{section.name}.{f.name}", getattr(sec, f.name), dict(f.metadata))
    s, p, r, g = config.sensor, config.planner, config.robot, config.grid
    if s.d_min_m >= s.d_max_m:
        raise ConfigError(f"sensor.d_min_m = {s.d_min_m} must be < sensor.d_max_m = {s.d_max_m}")
    if p.execute > p.horizon:
        raise ConfigError(f"planner.execute = {p.execute} must be <= planner.horizon = {p.horizon}")
    if r.v_min_mps > r.v_max_mps:
        raise ConfigError(
            f"robot.v_min_mps = {r.v_min_mps} must be <= robot.v_max_mps = {r.v_max_mps}"
        )
    cells = g.size_m / g.cell_m
    if abs(cells - round(cells)) > 1e-6 or round(cells) < 2:
        raise ConfigError(f"grid.size_m / grid.cell_m = {cells:g} must be a whole number >= 2")
    _check_trials(config.trials)
    if config.scene.seed > MAX_SEED:
        raise ConfigError(
            f"scene.seed = {config.scene.seed} is not allowed: must be <= {MAX_SEED} (32 bits)"
        )
    n = config.nav
    nav_cells = g.size_m / n.cell_m
    if abs(nav_cells - round(nav_cells)) > 1e-6 or round(nav_cells) < 4:
        raise ConfigError(f"grid.size_m / nav.cell_m = {nav_cells:g} must be a whole number >= 4")
    if round(nav_cells) > 2000:
        raise ConfigError(f"nav.cell_m = {n.cell_m}: {round(nav_cells)} cells a side; at most 2000")
    lethal = r.radius_m + n.inflation_m
    if n.cost_radius_m <= lethal:
        raise ConfigError(
            f"nav.cost_radius_m = {n.cost_radius_m} must be > robot.radius_m + nav.inflation_m "
            f"= {lethal:g}"
        )
    ratio = g.cell_m / n.cell_m
    if p.heuristic_distance == "geodesic" and abs(ratio - round(ratio)) > 1e-6:
        raise ConfigError(
            f"grid.cell_m / nav.cell_m = {ratio:g} must be a whole number for "
            'planner.heuristic_distance = "geodesic"'
        )
    if n.lookahead_m < n.cell_m:
        raise ConfigError(f"nav.lookahead_m = {n.lookahead_m} must be >= nav.cell_m = {n.cell_m}")


def parse_override(text: str) -> tuple[str, str, Any]:
    """Parse ``section.key=value`` (value in TOML syntax, bare words taken as strings)."""
    if "=" not in text:
        raise ConfigError(f"override '{text}' must look like section.key=value")
    key, raw = text.split("=", 1)
    parts = key.strip().split(".")
    if len(parts) != 2 or not all(parts):
        raise ConfigError(f"override key '{key}' must look like section.key")
    try:
        value = tomllib.loads(f"v = {raw.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw.strip()
    return parts[0], parts[1], value


def _merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    out = {k: dict(v) if isinstance(v, dict) else v for k, v in base.items()}
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = {**out[k], **v}
        else:
            out[k] = v
    return out


def _load_chain(path: str | Path, chain: tuple[Path, ...] = ()) -> tuple[dict, tuple[Path, ...]]:
    """(the merged TOML data of ``path`` and its bases, the files read: ``path`` first, then
    its base, its base's base, ...). ``chain``: the files that named ``path`` as their base.

    A base with a folder part is relative to the file naming it; a bare base name is the
    file of that name beside it, else the shipped one.
    """
    p = resolve_config_path(path)
    if p in chain:
        cycle = " -> ".join(str(f) for f in (*chain[chain.index(p) :], p))
        raise ConfigError(f"config file '{chain[0]}': its bases form a cycle: {cycle}")
    try:
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError as e:
        raise ConfigError(f"config file '{p}' is not UTF-8 text: {e}") from None
    except OSError as e:
        raise ConfigError(f"config file '{p}' cannot be read: {e.strerror}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(f"config file '{p}' is not valid TOML: {e}") from e
    base = data.pop("base", None)
    if base is None:
        return data, (p,)
    if not isinstance(base, str) or not base:
        raise ConfigError(f"config file '{p}': base = {base!r}: expected a config file name")
    beside = p.parent / base
    if not has_folder_part(base) and not beside.is_file():
        beside = Path(base)  # a bare name: the shipped file of that name
    base_data, files = _load_chain(beside, (*chain, p))
    return _merge(base_data, data), (p, *files)


def load_toml(path: str | Path) -> dict[str, Any]:
    """Read a config TOML, following its optional top-level ``base = "other.toml"``."""
    return _load_chain(path)[0]


def config_files(path: str | Path) -> tuple[Path, ...]:
    """The absolute paths of the files a config is read from: ``path`` (resolved as by
    :func:`resolve_config_path`), then its base, its base's base, ..."""
    return _load_chain(path)[1]


def load_config(path: str | Path | None = None, overrides: list[str] | tuple = ()) -> Config:
    """Load a TOML config (or the defaults) and apply ``section.key=value`` overrides."""
    data = load_toml(path) if path is not None else {}
    for text in overrides:
        section, key, value = parse_override(text)
        data.setdefault(section, {})
        if not isinstance(data[section], dict):
            raise ConfigError(f"config section '{section}' must be a table")
        data[section][key] = value
    return from_dict(data)


def dump_toml(config: Config) -> str:
    """The resolved config as TOML text."""

    def fmt(v: Any) -> str:
        if isinstance(v, bool):
            return "true" if v else "false"
        if isinstance(v, str):
            return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
        if isinstance(v, list):
            return "[" + ", ".join(fmt(x) for x in v) + "]"
        return repr(v)

    lines = []
    for section, values in to_dict(config).items():
        lines.append(f"[{section}]")
        lines += [f"{k} = {fmt(v)}" for k, v in values.items()]
        lines.append("")
    return "\n".join(lines)


@dataclass(frozen=True)
class Static:
    """Hashable, shape-determining settings: never traced, part of the jit cache key."""

    grid_side: int
    cell_m: float
    size_m: float
    image_width: int
    image_height: int
    fov_rad: float
    max_range_m: float
    horizon: int
    execute: int
    restarts: int
    seed_plans: int
    seed_turns: int
    seed_steps: int
    iterations: int
    optimizer: str
    learning_rate: float
    max_actions: int
    physics_steps_per_action: int
    timestep_s: float
    camera_height_m: float
    stochastic_detection: bool
    angle_peak_one: bool
    occlusion_aware: bool
    bp_bins: int
    bp_chromaticity: bool
    bp_binarize: bool
    range_cutoff: bool = False
    heuristic_distance: str = "euclidean"
    nav_enabled: bool = False
    nav_side: int = 200
    nav_cell_m: float = 0.1
    nav_beams: int = 271
    nav_fov_rad: float = 4.71238898
    nav_range_m: float = 30.0
    nav_height_m: float = 0.3
    nav_unknown_free: bool = True
    nav_replan_steps: int = 40
    nav_lookahead_cells: int = 5
    nav_max_iterations: int = 4000
    nav_cost_cells: int = 11
    """Cells of the distance transform's reach (nav.cost_radius_m, rounded up, plus one)."""
    camera_culling: bool = False
    cull_tiles: tuple[int, int] = (8, 6)
    cull_quotas: tuple[int, int, int, int] = (96, 24, 24, 8)
    """Per tile: boxes, ellipsoids, capsules, spheres (avs_jax.sensing.culling)."""

    @property
    def n_cells(self) -> int:
        return self.grid_side * self.grid_side


@jax.tree_util.register_dataclass
@dataclass(frozen=True)
class Params:
    """Dynamic parameters (float32 scalars): traced, so one compile serves a sweep."""

    sigma: jax.Array
    d_max: jax.Array
    d_min: jax.Array
    alpha: jax.Array
    beta: jax.Array
    p_dmax: jax.Array
    epsilon: jax.Array
    omega_a: jax.Array
    omega_b: jax.Array
    prior_sigma: jax.Array
    found_clear_radius: jax.Array
    heuristic_lambda: jax.Array
    heuristic_speed: jax.Array
    turn_max: jax.Array
    step_max: jax.Array
    obstacle_penalty: jax.Array
    bounds_penalty: jax.Array
    margin: jax.Array
    beta_anneal_from: jax.Array
    min_target_pixels: jax.Array
    v_min: jax.Array
    v_max: jax.Array
    omega_max: jax.Array
    accel_max: jax.Array
    robot_radius: jax.Array
    range_cutoff_width: jax.Array
    nav_inflation: jax.Array
    nav_cost_radius: jax.Array
    nav_cost_weight: jax.Array
    nav_goal_band: jax.Array
    nav_goal_tolerance: jax.Array
    nav_timeout_per_m: jax.Array
    action_timeout: jax.Array


def static_of(config: Config) -> Static:
    """The static (shape) part of a config."""
    c = config
    return Static(
        grid_side=round(c.grid.size_m / c.grid.cell_m),
        cell_m=c.grid.cell_m,
        size_m=c.grid.size_m,
        image_width=c.camera.width,
        image_height=c.camera.height,
        fov_rad=math.radians(c.camera.fov_deg),
        max_range_m=c.camera.max_range_m,
        horizon=c.planner.horizon,
        execute=c.planner.execute,
        restarts=c.planner.restarts,
        seed_plans=c.planner.seed_plans,
        seed_turns=c.planner.seed_turns,
        seed_steps=c.planner.seed_steps,
        iterations=c.planner.iterations,
        optimizer=c.planner.optimizer,
        learning_rate=c.planner.learning_rate,
        max_actions=c.trials.max_actions,
        physics_steps_per_action=max(1, math.ceil(c.robot.action_timeout_s / c.robot.timestep_s)),
        timestep_s=c.robot.timestep_s,
        camera_height_m=c.robot.camera_height_m,
        stochastic_detection=c.detection.stochastic,
        angle_peak_one=c.sensor.angle_peak_one,
        occlusion_aware=c.belief.occlusion_aware,
        bp_bins=c.attention.bp_bins,
        bp_chromaticity=c.attention.bp_chromaticity,
        bp_binarize=c.attention.bp_binarize,
        range_cutoff=c.sensor.range_cutoff,
        heuristic_distance=c.planner.heuristic_distance,
        nav_enabled=c.nav.enabled,
        nav_side=round(c.grid.size_m / c.nav.cell_m),
        nav_cell_m=c.nav.cell_m,
        nav_beams=c.nav.beams,
        nav_fov_rad=math.radians(c.nav.fov_deg),
        nav_range_m=c.nav.range_m,
        nav_height_m=c.nav.height_m,
        nav_unknown_free=c.nav.unknown_free,
        nav_replan_steps=max(1, math.ceil(c.nav.replan_s / c.robot.timestep_s)),
        nav_lookahead_cells=max(1, round(c.nav.lookahead_m / c.nav.cell_m)),
        nav_max_iterations=c.nav.max_iterations,
        nav_cost_cells=math.ceil(c.nav.cost_radius_m / c.nav.cell_m) + 1,
        camera_culling=c.camera.culling,
        cull_tiles=(c.camera.tiles_x, c.camera.tiles_y),
        cull_quotas=(
            c.camera.quota_box,
            c.camera.quota_ellipsoid,
            c.camera.quota_capsule,
            c.camera.quota_sphere,
        ),
    )


def params_of(config: Config) -> Params:
    """The dynamic parameters of a config as float32 scalars."""
    c = config
    values = dict(
        sigma=c.sensor.sigma,
        d_max=c.sensor.d_max_m,
        d_min=c.sensor.d_min_m,
        alpha=c.sensor.alpha_rad,
        beta=c.sensor.beta,
        p_dmax=c.sensor.p_dmax,
        epsilon=c.belief.epsilon,
        omega_a=c.attention.omega_a,
        omega_b=c.attention.omega_b,
        prior_sigma=c.belief.prior_sigma_m,
        found_clear_radius=c.belief.found_clear_radius_m,
        heuristic_lambda=c.planner.heuristic_lambda,
        heuristic_speed=c.planner.heuristic_speed_mps,
        turn_max=math.radians(c.planner.turn_max_deg),
        step_max=c.planner.step_max_m,
        obstacle_penalty=c.planner.obstacle_penalty,
        bounds_penalty=c.planner.bounds_penalty,
        margin=c.planner.margin_m,
        beta_anneal_from=c.planner.beta_anneal_from,
        min_target_pixels=c.detection.min_target_pixels,
        v_min=c.robot.v_min_mps,
        v_max=c.robot.v_max_mps,
        omega_max=math.radians(c.robot.omega_max_dps),
        accel_max=c.robot.accel_max_mps2,
        robot_radius=c.robot.radius_m,
        range_cutoff_width=c.sensor.range_cutoff_width_m,
        nav_inflation=c.nav.inflation_m,
        nav_cost_radius=c.nav.cost_radius_m,
        nav_cost_weight=c.nav.cost_weight,
        nav_goal_band=c.nav.goal_band_m,
        nav_goal_tolerance=c.nav.goal_tolerance_m,
        nav_timeout_per_m=c.nav.timeout_s_per_m,
        action_timeout=c.robot.action_timeout_s,
    )
    return Params(**{k: jnp.asarray(v, jnp.float32) for k, v in values.items()})
