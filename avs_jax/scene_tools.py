"""``avs-jax scene``: look at a scene family's worlds and measure how hard their targets are.

``avs-jax scene show FAMILY --layout 0 [--target 0] [--start 0] --out F.png`` draws one
world top-down (targets starred, the start pose and a pose looking at the target as arrows)
beside the robot's views from both cameras, the ray-cast one
(:mod:`avs_jax.sensing.camera`) and the OpenGL one (:mod:`avs_jax.sensing.opengl`), at the
start pose and at the pose looking at the target.

``avs-jax scene stats FAMILY [--layouts 1] [--views 16] [--seed 0] [--json F]`` prints, per
target, the share of image pixels whose colour falls in the target's colour bins (the bins
where its top-down template histogram is non-zero, for the disaster family that of the
humans' skin), over ray-cast views from random collision-free poses, the target's own
pixels left out; and clutter counts per layout. This is the paper's contrast: a target
whose colour is common in the scene gains less from top-down colour attention. The defaults
(one layout, 16 views) answer in about a minute on a 2-core CPU, with a progress line on
stderr per layout and target; ``--layouts 3 --views 64`` is the full measurement.

Layout indices: a family with reference layouts (office, disaster) takes 0 to
``reference_layouts - 1`` unless ``--any-layout``; the room family has none and takes any
non-negative integer. Bad input gives a one-line error and exit status 2 before anything is
compiled or rendered.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cv2
import jax
import jax.numpy as jnp
import numpy as np
from mujoco import mjx

from avs_jax.attention.backprojection import backproject
from avs_jax.attention.templates import target_histogram
from avs_jax.command_errors import failed
from avs_jax.config import Config, ConfigError, Static, load_config, static_of
from avs_jax.sensing.camera import render
from avs_jax.sensing.opengl import GLCamera, GLUnavailableError
from avs_jax.usage import UsageError, add_overrides_option
from avs_jax.viz import draw_layout
from avs_jax.world.batch import make_batch, world_mj_model, world_model
from avs_jax.world.disaster import START_POSES
from avs_jax.world.families import FAMILIES, Family, family_of, family_template
from avs_jax.world.layout import Layout, colliding_boxes, free_pose, rng_of
from avs_jax.world.scene import SceneTemplate

PROG = "avs-jax scene"
CHUNK_VIEWS = 8
"""Views ray-cast per compiled call (bounds memory; the last chunk is padded)."""
PANEL_WIDTH = 320
TOP_DOWN_PX = 560
LOOK_CANDIDATES = 24
LOOK_DISTANCE_M = (1.2, 3.0)


# --------------------------------------------------------------------------- arguments


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog=PROG,
        description="Look at a scene family's worlds and measure how hard their targets are.",
    )
    sub = p.add_subparsers(dest="action", required=True)
    for name, text in (("show", "draw one world and its robot views"), ("stats", "statistics")):
        s = sub.add_parser(name, help=text)
        s.add_argument("family", help="room, office or disaster")
        s.add_argument("--config", default="paper.toml", help="config file (default paper.toml)")
        add_overrides_option(s)
        s.add_argument(
            "--any-layout",
            action="store_true",
            help="allow layout indices beyond the family's reference layouts",
        )
        if name == "show":
            s.add_argument("--layout", default="0", help="layout index (default 0)")
            s.add_argument("--target", default="0", help="target index (default 0)")
            s.add_argument("--start", default="0", help="start index (default 0)")
            s.add_argument("--out", required=True, help="PNG file to write")
        else:
            s.add_argument("--layouts", default="1", help="layouts 0..N-1 (default 1)")
            s.add_argument("--views", default="16", help="random views per world (default 16)")
            s.add_argument("--seed", default="0", help="seed of the view poses (default 0)")
            s.add_argument("--json", default=None, help="also write the numbers to this file")
    return p


def parse_count(option: str, value: str, low: int, high: int | None = None, hint: str = "") -> int:
    """``value`` as an integer in [low, high] (high None: unbounded), else UsageError."""
    allowed = (
        f"an integer >= {low}" if high is None else f"an integer from {low} to {high}"
    ) + hint
    try:
        number = int(str(value).strip())
    except ValueError:
        raise UsageError(f"{option} {value!r}: not an integer; allowed: {allowed}") from None
    if number < low or (high is not None and number > high):
        raise UsageError(f"{option} {value!r}: out of range; allowed: {allowed}")
    return number


def check_family(name: str):
    """The :class:`~avs_jax.world.families.Family` of ``name``, else UsageError."""

    if name not in FAMILIES:
        raise UsageError(f"FAMILY {name!r}: unknown; allowed: {', '.join(sorted(FAMILIES))}")
    return FAMILIES[name]


def layout_limit(family, any_layout: bool) -> int | None:
    """The largest layout index allowed (None: any)."""
    if family.reference_layouts == 0 or any_layout:
        return None
    return family.reference_layouts - 1


def _layout_hint(family, any_layout: bool) -> str:
    if layout_limit(family, any_layout) is None:
        return ""
    return f" (the {family.name} family's reference layouts; --any-layout for others)"


def target_limit(family) -> int | None:
    """The largest target index of a family (None: any placement variant)."""
    return None if family.max_targets is None else family.max_targets - 1


def start_limit(family) -> int | None:
    """The largest start index of a family (None: any)."""
    if family.name == "disaster":
        return START_POSES - 1
    return None


def load(args) -> Config:
    """The config with the family set; ConfigError passes through."""
    return load_config(args.config, list(args.overrides) + [f"scene.family={args.family}"])


# --------------------------------------------------------------------------- worlds


@dataclass(frozen=True)
class Scene:
    """A family's compiled template and config (built once per command)."""

    config: Config
    family: Family
    template: SceneTemplate
    static: Static

    def world(self, layout: int, target: int = 0, start: int = 0) -> Layout:
        return self.family.world(self.config, layout, target, start)


def make_scene(config: Config) -> Scene:
    """Build the family's template (MuJoCo compile; no JAX compile yet)."""

    return Scene(config, family_of(config), family_template(config), static_of(config))


def view_shooter(scene: Scene):
    """A jitted ``(model, poses (V, 3)) -> Observation`` with a leading view axis V: the
    ray-cast camera over poses in one unbatched world model (the robot body is excluded
    from the rays, so the world's kinematics are computed once, without the robot moved)."""

    tpl, static = scene.template, scene.static

    def shoot(model, poses):
        data = mjx.forward(model, mjx.make_data(model))
        return jax.vmap(lambda p: render(model, data, p, static, tpl.floor_id, tpl.robot_body))(
            poses
        )

    return jax.jit(shoot)


def world_mjx(scene: Scene, layout):
    """The unbatched mjx.Model of one layout."""

    return world_model(make_batch(scene.template, [layout], [0]), 0)


def shoot_chunks(shooter, model, poses: np.ndarray, chunk: int = CHUNK_VIEWS) -> dict:
    """Ray-cast (V, 3) poses in chunks of ``chunk``: numpy rgb (V, H, W, 3) uint8, geom
    (V, H, W) int32, range_m (V, H, W) float32."""

    out = {"rgb": [], "geom": [], "range_m": []}
    for i in range(0, len(poses), chunk):
        part = poses[i : i + chunk]
        padded = np.concatenate([part, np.repeat(part[-1:], chunk - len(part), 0)])
        obs = shooter(model, jnp.asarray(padded, jnp.float32))
        for k in out:
            out[k].append(np.asarray(getattr(obs, k))[: len(part)])
    return {k: np.concatenate(v) for k, v in out.items()}


def random_poses(layout, count: int, clearance: float, *ids: int) -> np.ndarray:
    """(count, 3) float32 collision-free poses (x, y, φ), drawn from ``rng_of(*ids)``."""

    rng = rng_of(*ids)
    boxes = colliding_boxes(layout)
    return np.stack([free_pose(rng, boxes, clearance) for _ in range(count)])


# --------------------------------------------------------------------------- stats


def stat_targets(scene: Scene) -> list[int]:
    """Target indices with their own colour template: each office object, else just 0."""
    fam = scene.family
    return list(range(fam.max_targets)) if fam.template_per_target else [0]


def colour_hist(scene: Scene, layout, target_index: int):
    """(bins, bins, bins) float32 template histogram of a world's target, as the search
    builds it (parts labelled ``family.template_label``)."""

    slot = int(np.argmax(layout.target_active))
    return target_histogram(scene.template, layout, scene.static, slot, scene.family.template_label)


def in_bins(rgb: np.ndarray, hist: jax.Array, chromaticity_first: bool) -> np.ndarray:
    """(V, H, W) bool: pixels of (V, H, W, 3) uint8 images whose C1C2C3 bin is non-zero
    in the (bins, bins, bins) histogram ``hist`` (binarised backprojection)."""
    bp = jax.vmap(lambda im: backproject(im, hist, chromaticity_first, True))(rgb)
    return np.asarray(bp) > 0


def target_pixels(geom: np.ndarray, geom_target: np.ndarray) -> np.ndarray:
    """(V, H, W) bool: pixels that hit any target part (``geom_target`` (ngeom,) >= 0)."""
    return (geom >= 0) & (geom_target[np.maximum(geom, 0)] >= 0)


def label_counts(layout) -> dict[str, int]:
    """Geoms in use per label prefix (the text before the first '/'), targets left out."""
    kinds = Counter(
        str(s).split("/")[0]
        for s, a in zip(layout.label, layout.active)
        if a and not str(s).startswith("target")
    )
    return dict(sorted(kinds.items()))


def clutter(layout) -> dict:
    """Clutter counts of one world: active geoms, colliding boxes, geoms per label prefix."""

    return {
        "active_geoms": int(np.sum(layout.active)),
        "colliding_boxes": len(colliding_boxes(layout)),
        "labels": label_counts(layout),
    }


def colour_stats(
    scene: Scene,
    layouts: int,
    views: int,
    seed: int,
    targets: list[int] | None = None,
    progress: Callable[[str], None] | None = None,
) -> dict:
    """Per target (``targets``, default :func:`stat_targets`): the share of non-target
    pixels (sky included) whose colour is in the target's colour bins, over ``views`` random
    collision-free views of each of layouts 0..layouts-1 (the same poses for every target);
    per layout: :func:`clutter` counts. Returns a JSON-ready dict. ``progress`` receives a
    line after each (target, layout)."""
    shooter = view_shooter(scene)
    clearance = scene.config.robot.radius_m
    chosen = stat_targets(scene) if targets is None else targets
    started = time.perf_counter()
    rows = []
    for done_targets, k in enumerate(chosen):
        hist = colour_hist(scene, scene.world(0, k, 0), k)
        hits, total, per_layout = 0, 0, []
        for lay_i in range(layouts):
            lay = scene.world(lay_i, k, 0)
            poses = random_poses(lay, views, clearance, seed, lay_i)
            obs = shoot_chunks(shooter, world_mjx(scene, lay), poses)
            keep = ~target_pixels(obs["geom"], scene.template.geom_target)
            match = in_bins(obs["rgb"], hist, scene.static.bp_chromaticity) & keep
            hits, total = hits + int(match.sum()), total + int(keep.sum())
            per_layout.append(float(match.sum() / max(keep.sum(), 1)))
            if progress is not None:
                step = done_targets * layouts + lay_i + 1
                progress(
                    f"[{step}/{len(chosen) * layouts}] target {k}, layout {lay_i}: "
                    f"{views} views ({time.perf_counter() - started:.0f} s)"
                )
        rows.append(
            {
                "target": k,
                "name": scene.family.names(k),
                "colour": scene.family.template_label or "whole target",
                "template_bins": int(np.sum(np.asarray(hist) > 0)),
                "share": hits / max(total, 1),
                "share_per_layout": per_layout,
            }
        )
    st = scene.static
    return {
        "family": scene.family.name,
        "layouts": layouts,
        "views": views,
        "seed": seed,
        "image": [st.image_width, st.image_height],
        "targets": rows,
        "clutter": [clutter(scene.world(i, 0, 0)) for i in range(layouts)],
    }


def stats_table(stats: dict) -> str:
    """The stats as Markdown: a table of targets, then one of clutter per layout."""
    w, h = stats["image"]
    lines = [
        f"### {stats['family']}: {stats['layouts']} layouts x {stats['views']} views "
        f"({w}x{h}, seed {stats['seed']})",
        "",
        "| target | colour | template bins | share of pixels in its colour bins |",
        "|---|---|---:|---:|",
    ]
    for t in stats["targets"]:
        lines.append(
            f"| {t['target']}: {t['name']} | {t['colour']} | {t['template_bins']} | "
            f"{100 * t['share']:.2f} % |"
        )
    layouts = stats["clutter"]
    kinds = sorted({k for c in layouts for k in c["labels"]})
    lines += [
        "",
        "| clutter | " + " | ".join(f"layout {i}" for i in range(len(layouts))) + " |",
        "|---|" + "---:|" * len(layouts),
    ]
    rows = [("active geoms", [c["active_geoms"] for c in layouts])]
    rows.append(("colliding boxes", [c["colliding_boxes"] for c in layouts]))
    rows += [(k, [c["labels"].get(k, 0) for c in layouts]) for k in kinds]
    lines += [f"| {name} | " + " | ".join(str(v) for v in vals) + " |" for name, vals in rows]
    return "\n".join(lines)


# --------------------------------------------------------------------------- show


def look_pose(scene: Scene, shooter, layout, model, seed: int = 0) -> np.ndarray:
    """(3,) float32 free pose 1.2-3 m from the first active target, facing it, that sees
    the most target pixels of ``LOOK_CANDIDATES`` random ones (the start pose if none)."""

    t = int(np.argmax(layout.target_active))
    centre = layout.target_pos[t]
    rng = rng_of(seed, 99)
    lo, hi = LOOK_DISTANCE_M
    region = (centre[0] - hi, centre[1] - hi, centre[0] + hi, centre[1] + hi)
    boxes = colliding_boxes(layout)
    poses = []
    for _ in range(20 * LOOK_CANDIDATES):
        if len(poses) == LOOK_CANDIDATES:
            break
        try:
            p = free_pose(rng, boxes, scene.config.robot.radius_m, region, tries=50)
        except ConfigError:
            continue
        d = np.hypot(*(centre[:2] - p[:2]))
        if lo <= d <= hi:
            p[2] = np.arctan2(centre[1] - p[1], centre[0] - p[0])
            poses.append(p)
    if not poses:
        return layout.start[0]
    poses = np.stack(poses)
    obs = shoot_chunks(shooter, model, poses)
    seen = target_pixels(obs["geom"], scene.template.geom_target).sum(axis=(1, 2))
    return poses[int(np.argmax(seen))]


def _label(img: np.ndarray, text: str) -> np.ndarray:
    """A BGR image with a white caption strip above it."""

    strip = np.full((22, img.shape[1], 3), 255, np.uint8)
    cv2.putText(strip, text, (4, 16), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
    return np.vstack([strip, img])


def _panel(rgb: np.ndarray | None, static, note: str = "") -> np.ndarray:
    """A PANEL_WIDTH-wide BGR panel of an (H, W, 3) RGB view (grey with a note if None)."""

    height = PANEL_WIDTH * static.image_height // static.image_width
    if rgb is None:
        img = np.full((height, PANEL_WIDTH, 3), 200, np.uint8)
        cv2.putText(img, note, (8, height // 2), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 160), 1)
        return img
    return cv2.resize(
        np.ascontiguousarray(rgb[:, :, ::-1]),
        (PANEL_WIDTH, height),
        interpolation=cv2.INTER_NEAREST,
    )


def top_down(layout, poses: dict[str, np.ndarray], size_m: float) -> np.ndarray:
    """(TOP_DOWN_PX, TOP_DOWN_PX, 3) BGR top-down drawing with arrows for named poses."""

    scale = TOP_DOWN_PX / size_m
    img = np.full((TOP_DOWN_PX, TOP_DOWN_PX, 3), 235, np.uint8)

    def px(xy):
        return int(xy[0] * scale), int(TOP_DOWN_PX - 1 - xy[1] * scale)

    draw_layout(img, layout, px)
    colours = [(0, 140, 0), (200, 90, 0), (120, 0, 160)]
    for i, (name, pose) in enumerate(poses.items()):
        x, y, phi = (float(v) for v in pose)
        colour = colours[i % len(colours)]
        tip = (x + 0.9 * np.cos(phi), y + 0.9 * np.sin(phi))
        cv2.circle(img, px((x, y)), 5, colour, -1)
        cv2.arrowedLine(img, px((x, y)), px(tip), colour, 2, tipLength=0.35)
        cv2.putText(img, name, (8, 18 + 16 * i), cv2.FONT_HERSHEY_SIMPLEX, 0.45, colour, 1)
    return img


def gl_views(scene: Scene, layout, poses: list[np.ndarray]) -> tuple[list, str]:
    """OpenGL RGB views at ``poses`` (None each, and the reason, if no GL context)."""

    try:
        with GLCamera(world_mj_model(scene.template, layout), scene.static) as cam:
            return [cam.render(p)[0] for p in poses], ""
    except GLUnavailableError as e:
        print(f"{PROG}: warning: {e}", file=sys.stderr)
        return [None] * len(poses), "OpenGL camera unavailable"


def show_figure(scene: Scene, layout_i: int, target: int, start: int) -> np.ndarray:
    """BGR figure: top-down world beside a 2 x 2 grid of views (ray-cast | OpenGL) at the
    start pose and at a pose looking at the target."""

    layout = scene.world(layout_i, target, start)
    model = world_mjx(scene, layout)
    shooter = view_shooter(scene)
    start_pose = np.asarray(layout.start[0], np.float32)
    look = look_pose(scene, shooter, layout, model)
    poses = {"start": start_pose, "looking at the target": look}
    ray = shoot_chunks(shooter, model, np.stack(list(poses.values())))["rgb"]
    gl, note = gl_views(scene, layout, list(poses.values()))
    rows = []
    for i, name in enumerate(poses):
        left = _label(_panel(ray[i], scene.static), f"ray-cast camera, {name}")
        right = _label(_panel(gl[i], scene.static, note), f"OpenGL camera, {name}")
        rows.append(np.hstack([left, right]))
    views = np.vstack(rows)
    title = f"{scene.family.name} layout {layout_i}, target {target}: {scene.family.names(target)}"
    starts = {f"start {j}": s for j, s in enumerate(layout.start)}
    plan = _label(top_down(layout, {**starts, "look": look}, scene.static.size_m), title)
    height = max(plan.shape[0], views.shape[0])
    pad = [
        np.pad(a, ((0, height - a.shape[0]), (0, 0), (0, 0)), constant_values=255)
        for a in (plan, views)
    ]
    return np.hstack([pad[0], np.full((height, 6, 3), 255, np.uint8), pad[1]])


# --------------------------------------------------------------------------- commands


def run_show(args) -> int:
    family = check_family(args.family)
    layout = parse_count(
        "--layout",
        args.layout,
        0,
        layout_limit(family, args.any_layout),
        _layout_hint(family, args.any_layout),
    )
    target = parse_count("--target", args.target, 0, target_limit(family))
    start = parse_count("--start", args.start, 0, start_limit(family))
    out = Path(args.out)
    if out.suffix.lower() != ".png":
        raise UsageError(f"--out {args.out!r}: not a .png file; allowed: a path ending in .png")
    config = load(args)

    figure = show_figure(make_scene(config), layout, target, start)
    if not cv2.imwrite(str(out), figure):
        raise UsageError(f"--out {args.out!r}: cannot write an image there")
    print(out)
    return 0


def run_stats(args) -> int:
    family = check_family(args.family)
    limit = layout_limit(family, args.any_layout)
    layouts = parse_count(
        "--layouts",
        args.layouts,
        1,
        None if limit is None else limit + 1,
        _layout_hint(family, args.any_layout),
    )
    views = parse_count("--views", args.views, 1)
    seed = parse_count("--seed", args.seed, 0)
    config = load(args)
    stats = colour_stats(
        make_scene(config),
        layouts,
        views,
        seed,
        progress=lambda line: print(f"{PROG} stats: {line}", file=sys.stderr, flush=True),
    )
    print(stats_table(stats))
    if args.json:
        Path(args.json).write_text(json.dumps(stats, indent=2) + "\n")
    return 0


def main(argv: list[str] | None = None) -> int:
    """Run ``avs-jax scene``; returns the exit status (2 for bad input)."""
    try:
        args = _parser().parse_args(sys.argv[1:] if argv is None else argv)
    except SystemExit as e:  # argparse already printed its message
        return int(e.code or 0)
    try:
        return run_show(args) if args.action == "show" else run_stats(args)
    except (UsageError, ConfigError) as e:
        return failed("scene", e)


if __name__ == "__main__":
    sys.exit(main())
