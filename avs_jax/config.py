"""Typed run configuration: one dataclass per pipeline stage, validation, and the derived
compile-time and traced views.

Each field is declared once. Its metadata holds its allowed range (checked by
:func:`validate`, which raises :class:`ConfigError` naming the field, the value and what is
allowed, before anything is compiled) and, for the fields the device functions read, where
they go:

- ``static="name"``: a field of :class:`Static`, the hashable, shape-determining settings
  that are part of the jit cache key;
- ``traced="name"``: a float32 leaf of :class:`Params`, the pytree that is traced, so one
  compile serves a sweep;
- ``unit="deg"``: the value is converted to radians on the way.

A field may go to both (the action timeout sizes the physics loop and bounds it at run
time). Fields with neither are host-side only (AIM's basis, the trial grid, the scene).
:class:`Static` and :class:`Params` are built from these declarations, so a new field is
added in one place.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, get_type_hints

import jax
import jax.numpy as jnp

from avs_jax.config_files import (
    ConfigError,
    config_files,
    find_file,
    load_toml,
    missing_reason,
    package_dir,
    parse_override,
    resolve_config_path,
)
from avs_jax.methods import METHOD_NAMES as METHODS

__all__ = [
    "ConfigError",
    "config_files",
    "find_file",
    "load_toml",
    "missing_reason",
    "package_dir",
    "parse_override",
    "resolve_config_path",
]


def _f(
    default: Any,
    *,
    static: str | None = None,
    traced: str | None = None,
    unit: str | None = None,
    **rules: Any,
) -> Any:
    """A dataclass field: its validation rules (gt, ge, lt, le, choices, min_len, each), and
    its name in :class:`Static` and/or :class:`Params` with an optional unit conversion."""
    placement = {"static": static, "traced": traced, "unit": unit}
    return field(default=default, metadata={**rules, **{k: v for k, v in placement.items() if v}})


@dataclass(frozen=True)
class GridConfig:
    """The belief grid over the square map."""

    size_m: float = _f(20.0, static="size_m", gt=0.0)
    cell_m: float = _f(1.0, static="cell_m", gt=0.0)


@dataclass(frozen=True)
class SensorConfig:
    """Non-detection model P(D̄|s,τ) = 1 - p_dmax · D · A (DESIGN §4)."""

    sigma: float = _f(0.4, traced="sigma", ge=0.0)
    d_max_m: float = _f(3.0, traced="d_max", gt=0.0)
    d_min_m: float = _f(0.4, traced="d_min", ge=0.0)
    alpha_rad: float = _f(1.0, traced="alpha", gt=0.0)
    beta: float = _f(100.0, traced="beta", gt=0.0)
    p_dmax: float = _f(0.9, traced="p_dmax", ge=0.0, le=1.0)
    angle_peak_one: bool = _f(False, static="angle_peak_one")
    range_cutoff: bool = _f(True, static="range_cutoff")  # P(D̄) = 1 beyond d_max (DESIGN §4)
    range_cutoff_width_m: float = _f(0.03, traced="range_cutoff_width", gt=0.0)  # planner's


@dataclass(frozen=True)
class CameraConfig:
    """The robot's ray-cast camera."""

    width: int = _f(160, static="image_width", ge=4, le=4096)
    height: int = _f(120, static="image_height", ge=4, le=4096)
    fov_deg: float = _f(110.0, static="fov_rad", unit="deg", gt=0.0, lt=180.0)
    max_range_m: float = _f(30.0, static="max_range_m", gt=0.0)
    culling: bool = _f(True, static="camera_culling")  # per-tile culling (sensing/culling.py)
    tiles_x: int = _f(8, static="cull_tiles_x", ge=1)
    tiles_y: int = _f(6, static="cull_tiles_y", ge=1)
    quota_box: int = _f(96, static="quota_box", ge=0)  # candidates kept per tile and geom type
    quota_ellipsoid: int = _f(24, static="quota_ellipsoid", ge=0)
    quota_capsule: int = _f(24, static="quota_capsule", ge=0)
    quota_sphere: int = _f(8, static="quota_sphere", ge=0)


ANGLE_PEAKS = ("model", "as_written", "one")
"""The angle models ``detection.angle_peak`` may give the ground-truth draw and
``planner.angle_peak`` J: the robot's own (``sensor.angle_peak_one``, which the negative
update always uses), the one as written (peak ≈ 0.503) or the peak-1 one."""


@dataclass(frozen=True)
class DetectionConfig:
    """Ground-truth detection: visible pixels, range and a Bernoulli draw."""

    min_target_pixels: int = _f(20, traced="min_target_pixels", ge=1)
    stochastic: bool = _f(True, static="stochastic_detection")
    # the angle model of the draw's p_dmax · D · A: "model" (the robot's, as DESIGN has it),
    # or "as_written" / "one" whatever the robot's model is, so the world's detector and the
    # robot's model of it can differ (avs_jax.sensing.detection.detect)
    angle_peak: str = _f("model", static="detection_angle_peak", choices=ANGLE_PEAKS)


SALIENCY_SUMS = ("auto", "scatter", "matmul")
"""The ways ``belief.saliency_sum`` may sum saliency into cells."""


@dataclass(frozen=True)
class BeliefConfig:
    """Belief fusion and priors."""

    epsilon: float = _f(0.3, traced="epsilon", ge=0.0, le=1.0)
    prior_sigma_m: float = _f(3.5, traced="prior_sigma", gt=0.0)
    occlusion_aware: bool = _f(False, static="occlusion_aware")
    stimulus_norm: str = _f(
        "after_inhibition",
        static="stimulus_norm",
        choices=("after_inhibition", "before_inhibition"),
    )  # b_stim = η(P(τ|f)·I), or η(P(τ|f))·I (avs_jax.belief.fuse_stimulus)
    found_clear_radius_m: float = _f(1.0, traced="found_clear_radius", ge=0.0)
    # how P(τ|f) sums pixels into cells: "scatter" (a scatter-add, whose order of addition a
    # GPU changes between runs), "matmul" (a one-hot matrix product: one order on every run)
    # or "auto" (the scatter on a CPU, where it repeats, the product elsewhere;
    # avs_jax.belief.project_saliency)
    saliency_sum: str = _f("auto", static="saliency_sum", choices=SALIENCY_SUMS)


@dataclass(frozen=True)
class AttentionConfig:
    """Bottom-up AIM (host), top-down backprojection (device) and their fusion."""

    basis: str = _f("builtin", min_len=1)
    aim_bins: int = _f(1000, ge=2, le=100000)
    th_aim: float = _f(0.95, ge=0.0, lt=1.0)
    omega_a: float = _f(0.2, traced="omega_a", ge=0.0, le=1.0)
    omega_b: float = _f(0.8, traced="omega_b", ge=0.0, le=1.0)
    bp_bins: int = _f(64, static="bp_bins", ge=1, le=256)
    bp_chromaticity: bool = _f(False, static="bp_chromaticity")
    bp_binarize: bool = _f(False, static="bp_binarize")
    workers: int = _f(0, ge=0, le=1024)


@dataclass(frozen=True)
class PlannerConfig:
    """The n-step planner: J, its heuristic and the optax multi-start optimiser."""

    horizon: int = _f(3, static="horizon", ge=1, le=16)
    execute: int = _f(2, static="execute", ge=1, le=16)
    restarts: int = _f(16, static="restarts", ge=1, le=4096)
    seed_plans: int = _f(512, static="seed_plans", ge=0, le=1_000_000)
    seed_turns: int = _f(8, static="seed_turns", ge=1, le=360)
    seed_steps: int = _f(1, static="seed_steps", ge=1, le=100)
    iterations: int = _f(100, static="iterations", ge=1, le=100000)
    optimizer: str = _f("adam", static="optimizer", choices=("adam", "sgd", "lbfgs"))
    learning_rate: float = _f(0.05, static="learning_rate", gt=0.0)
    heuristic_lambda: float = _f(0.9, traced="heuristic_lambda", ge=0.0, le=1.0)
    heuristic_speed_mps: float = _f(0.7, traced="heuristic_speed", gt=0.0)
    turn_max_deg: float = _f(180.0, traced="turn_max", unit="deg", gt=0.0, le=180.0)
    step_max_m: float = _f(1.0, static="step_max_m", traced="step_max", gt=0.0)
    obstacle_penalty: float = _f(1.0, traced="obstacle_penalty", ge=0.0)
    bounds_penalty: float = _f(1.0, traced="bounds_penalty", ge=0.0)
    margin_m: float = _f(0.4, traced="margin", ge=0.0)
    beta_anneal_from: float = _f(0.0, traced="beta_anneal_from", ge=0.0)
    heuristic_distance: str = _f(
        "euclidean", static="heuristic_distance", choices=("euclidean", "geodesic")
    )
    # J sees only cells in line of sight over the navigation map (navigation/visibility.py)
    occlusion_aware: bool = _f(False, static="planner_occlusion")
    # J's goal cost is 1 at poses the navigation stack cannot reach from the robot
    reachability_aware: bool = _f(False, static="planner_reachability")
    # J's angle model: "model" (the robot's, sensor.angle_peak_one, as the update's), or
    # "as_written" / "one" whatever the update uses (avs_jax.planner.utility_terms)
    angle_peak: str = _f("model", static="planner_angle_peak", choices=ANGLE_PEAKS)


@dataclass(frozen=True)
class NavConfig:
    """The navigation stack: laser scan, navigation map, cost-to-go field, path following."""

    enabled: bool = _f(True, static="nav_enabled")  # false: turn, then drive until contact
    beams: int = _f(271, static="nav_beams", ge=3, le=4096)
    fov_deg: float = _f(270.0, static="nav_fov_rad", unit="deg", gt=0.0, le=360.0)
    range_m: float = _f(30.0, static="nav_range_m", gt=0.0)
    height_m: float = _f(0.3, static="nav_height_m", gt=0.0)
    # a second scan plane below the first (0: none), for what lies under it
    low_height_m: float = _f(0.0, static="nav_low_height_m", ge=0.0)
    cell_m: float = _f(0.1, static="nav_cell_m", gt=0.0)
    unknown_free: bool = _f(True, static="nav_unknown_free")
    inflation_m: float = _f(0.1, traced="nav_inflation", ge=0.0)
    cost_radius_m: float = _f(1.0, static="nav_cost_radius_m", traced="nav_cost_radius", gt=0.0)
    cost_weight: float = _f(3.0, traced="nav_cost_weight", ge=0.0)
    goal_band_m: float = _f(0.2, traced="nav_goal_band", gt=0.0)
    goal_tolerance_m: float = _f(0.1, traced="nav_goal_tolerance", gt=0.0)
    lookahead_m: float = _f(0.5, static="nav_lookahead_m", gt=0.0)
    replan_s: float = _f(2.0, static="nav_replan_s", gt=0.0)
    max_iterations: int = _f(4000, static="nav_max_iterations", ge=1, le=1_000_000)
    timeout_s_per_m: float = _f(3.0, traced="nav_timeout_per_m", gt=0.0)
    bumper: bool = _f(True, static="nav_bumper")  # a stall pins the cells ahead occupied
    # which: "arc" (±45° just ahead) or "contact" (where probes below the scan plane touch)
    bumper_marks: str = _f("arc", static="nav_bumper_marks", choices=("arc", "contact"))
    # paths may start through the robot's own footprint, however the map has marked it
    footprint_escape: bool = _f(True, static="nav_footprint_escape")


@dataclass(frozen=True)
class RobotConfig:
    """Pioneer-3-like base: limits of the controller and the MJX physics."""

    v_min_mps: float = _f(0.1, traced="v_min", ge=0.0)
    v_max_mps: float = _f(0.7, traced="v_max", gt=0.0)
    omega_max_dps: float = _f(45.0, traced="omega_max", unit="deg", gt=0.0)
    accel_max_mps2: float = _f(2.5, traced="accel_max", gt=0.0)
    timestep_s: float = _f(0.05, static="timestep_s", gt=0.0, le=0.2)
    action_timeout_s: float = _f(10.0, static="action_timeout_s", traced="action_timeout", gt=0.0)
    radius_m: float = _f(0.3, traced="robot_radius", gt=0.0)
    camera_height_m: float = _f(0.9, static="camera_height_m", gt=0.0)


@dataclass(frozen=True)
class SceneConfig:
    """Scene family and its procedural layout parameters (host-side)."""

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
    first_layout: int = _f(0, ge=0)  # layouts first_layout .. first_layout + layouts - 1
    targets: int = _f(1, ge=1)
    starts: int = _f(3, ge=1)
    first_start: int = _f(0, ge=0)  # starts first_start .. first_start + starts - 1
    methods: tuple[str, ...] = _f(("NOSAL", "PRIOR"), min_len=1, each=METHODS)
    seeds: int = _f(1, ge=1)
    first_seed: int = _f(0, ge=0)  # seeds first_seed .. first_seed + seeds - 1
    seed: int = _f(0, ge=0)
    # each trial turns its start heading by a uniform draw in +-start_turn_deg, from the run
    # seed and the trial's (layout, target, start, seed): 0 keeps the configuration's heading
    start_turn_deg: float = _f(0.0, ge=0.0, le=180.0)
    max_actions: int = _f(100, static="max_actions", ge=1)
    chunk_size: int = _f(32, ge=1)
    trace: bool = _f(False)  # write per-cycle rows to OUT/chunks/trace_*.csv (avs_jax.trace)


@dataclass(frozen=True)
class SweepConfig:
    """Config values a sweep varies (``avs-jax sweep``): each entry ``section.key=[v1, v2]``
    with a TOML list; every combination is one run. Empty for a plain run."""

    vary: tuple[str, ...] = _f(())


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
    sweep: SweepConfig = field(default_factory=SweepConfig)


SECTIONS: dict[str, type] = get_type_hints(Config)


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
    for name, first, count in (
        ("layout", t.first_layout, t.layouts),
        ("start", t.first_start, t.starts),
        ("seed", t.first_seed, t.seeds),
    ):
        last = first + count - 1
        if last > MAX_SEED:
            raise ConfigError(
                f"trials.first_{name} = {first} with trials.{name}s = {count} is not "
                f"allowed: the last {name}, {last}, must be <= {MAX_SEED} (32 bits)"
            )


def sweep_axes(vary: tuple[str, ...]) -> list[tuple[str, str, list]]:
    """(section, key, values) of each ``sweep.vary`` entry, checked: a known key of a
    section other than ``sweep``, given once, with a non-empty TOML list of values."""
    axes, seen = [], set()
    for entry in vary:
        try:
            section, key, values = parse_override(entry)
        except ConfigError as e:
            raise ConfigError(f"sweep.vary entry {entry!r}: {e}") from None
        where = f"sweep.vary entry {entry!r}"
        if section not in SECTIONS or section == "sweep":
            allowed = ", ".join(x for x in SECTIONS if x != "sweep")
            raise ConfigError(f"{where}: unknown section '{section}'; allowed: {allowed}")
        known = {f.name for f in dataclasses.fields(SECTIONS[section])}
        if key not in known:
            raise ConfigError(
                f"{where}: unknown key '{section}.{key}'; allowed in [{section}]: "
                f"{', '.join(sorted(known))}"
            )
        if not isinstance(values, list) or not values:
            raise ConfigError(f"{where}: the values must be a non-empty list, like {key}=[1, 2]")
        if (section, key) in seen:
            raise ConfigError(f"{where}: '{section}.{key}' is varied twice")
        seen.add((section, key))
        axes.append((section, key, values))
    return axes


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
    sweep_axes(config.sweep.vary)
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
    if p.occlusion_aware and not n.enabled:
        raise ConfigError(
            "planner.occlusion_aware = true needs the navigation map: nav.enabled = false is "
            "not allowed with it"
        )
    if p.reachability_aware and not n.enabled:
        raise ConfigError(
            "planner.reachability_aware = true needs the navigation map: nav.enabled = false is "
            "not allowed with it"
        )
    if p.occlusion_aware and p.horizon * p.step_max_m > g.size_m:
        raise ConfigError(
            f"planner.horizon x planner.step_max_m = {p.horizon * p.step_max_m:g} m must be <= "
            f"grid.size_m = {g.size_m:g} with planner.occlusion_aware = true (the view table "
            "covers every pose a plan can reach)"
        )
    if n.low_height_m > 0 and n.low_height_m >= n.height_m:
        raise ConfigError(
            f"nav.low_height_m = {n.low_height_m} must be 0 (no second plane) or < "
            f"nav.height_m = {n.height_m}"
        )
    if n.lookahead_m < n.cell_m:
        raise ConfigError(f"nav.lookahead_m = {n.lookahead_m} must be >= nav.cell_m = {n.cell_m}")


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


def toml_value(v: Any) -> str:
    """A config value (bool, int, float, str or a list of them) as TOML text."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return repr(v)


def dump_toml(config: Config) -> str:
    """The resolved config as TOML text."""

    lines = []
    for section, values in to_dict(config).items():
        lines.append(f"[{section}]")
        lines += [f"{k} = {toml_value(v)}" for k, v in values.items()]
        lines.append("")
    return "\n".join(lines)


# --- the device functions' views: derived from the field declarations above -----------------


def _placements(kind: str) -> list[tuple[str, str, str, type, str | None]]:
    """(name in the view, section, field, type, unit) of every field placed in ``kind``
    ("static" or "traced"), in declaration order."""
    out = []
    for section, cls in SECTIONS.items():
        hints = get_type_hints(cls)
        for f in dataclasses.fields(cls):
            if kind in f.metadata:
                out.append(
                    (f.metadata[kind], section, f.name, hints[f.name], f.metadata.get("unit"))
                )
    names = [p[0] for p in out]
    repeated = sorted({n for n in names if names.count(n) > 1})
    if repeated:
        raise TypeError(f"config fields share the {kind} name(s) {repeated}")
    return out


def _converted(value: Any, unit: str | None) -> Any:
    if unit is None:
        return value
    if unit == "deg":
        return math.radians(value)
    raise TypeError(f"unknown config unit {unit!r}")


class _StaticDerived:
    """Sizes computed from the declared static fields (shapes and loop counts)."""

    size_m: float
    cell_m: float
    timestep_s: float
    action_timeout_s: float
    nav_cell_m: float
    nav_replan_s: float
    nav_lookahead_m: float
    nav_cost_radius_m: float
    horizon: int
    step_max_m: float
    cull_tiles_x: int
    cull_tiles_y: int
    quota_box: int
    quota_ellipsoid: int
    quota_capsule: int
    quota_sphere: int

    @property
    def grid_side(self) -> int:
        """Belief cells a side."""
        return round(self.size_m / self.cell_m)

    @property
    def n_cells(self) -> int:
        return self.grid_side * self.grid_side

    @property
    def physics_steps_per_action(self) -> int:
        return max(1, math.ceil(self.action_timeout_s / self.timestep_s))

    @property
    def nav_side(self) -> int:
        """Navigation-map cells a side."""
        return round(self.size_m / self.nav_cell_m)

    @property
    def nav_replan_steps(self) -> int:
        """Physics steps between two navigation replans."""
        return max(1, math.ceil(self.nav_replan_s / self.timestep_s))

    @property
    def nav_lookahead_cells(self) -> int:
        return max(1, round(self.nav_lookahead_m / self.nav_cell_m))

    @property
    def nav_cost_cells(self) -> int:
        """Cells of the distance transform's reach (the cost radius, rounded up, plus one)."""
        return math.ceil(self.nav_cost_radius_m / self.nav_cell_m) + 1

    @property
    def cull_tiles(self) -> tuple[int, int]:
        return (self.cull_tiles_x, self.cull_tiles_y)

    @property
    def cull_quotas(self) -> tuple[int, int, int, int]:
        """Per tile: boxes, ellipsoids, capsules, spheres (avs_jax.sensing.culling)."""
        return (self.quota_box, self.quota_ellipsoid, self.quota_capsule, self.quota_sphere)


_STATIC_FIELDS = _placements("static")
_TRACED_FIELDS = _placements("traced")

Static = dataclasses.make_dataclass(
    "Static",
    [(name, hint) for name, _, _, hint, _ in _STATIC_FIELDS],
    bases=(_StaticDerived,),
    frozen=True,
)
Static.__module__ = __name__
Static.__doc__ = (
    "Hashable, shape-determining settings: never traced, part of the jit cache key. "
    "Fields: the config fields declared ``static=``; sizes derived from them are properties."
)

Params = jax.tree_util.register_dataclass(
    dataclasses.make_dataclass(
        "Params",
        [(name, jax.Array) for name, *_ in _TRACED_FIELDS],
        frozen=True,
    )
)
Params.__module__ = __name__
Params.__doc__ = (
    "Dynamic parameters, float32 scalars: traced, so one compile serves a sweep. Fields: the "
    "config fields declared ``traced=`` (angles in radians)."
)


def static_of(config: Config) -> Static:
    """The static (shape) part of a config."""
    values = {
        name: _converted(getattr(getattr(config, section), key), unit)
        for name, section, key, _, unit in _STATIC_FIELDS
    }
    return Static(**values)


def params_of(config: Config) -> Params:
    """The dynamic parameters of a config as float32 scalars."""
    return Params(
        **{
            name: jnp.asarray(_converted(getattr(getattr(config, section), key), unit), jnp.float32)
            for name, section, key, _, unit in _TRACED_FIELDS
        }
    )
