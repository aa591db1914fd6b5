"""Per-trial figures: re-run one trial of a finished run and draw its search, step by step.

A trial is re-run exactly as it ran (same config, key and padded batch shape), recording the
state after the first observation and after every planning cycle. The figure has one column
per chosen step and four rows: the top-down map (the inflated navigation map, furniture,
target, the driven path, robot), the robot's view, the saliency map f and the belief. Drawn
with OpenCV only.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import cv2
import jax
import jax.numpy as jnp
import numpy as np

from avs_jax.config import ConfigError, load_config
from avs_jax.experiments import Runner, Trial, trial_grid, trial_key
from avs_jax.search import SearchEnv, max_cycles
from avs_jax.world.layout import Layout, world_corners

TILE = 200


@dataclass(frozen=True)
class Frame:
    """One recorded moment: actions so far, pose (3,), rgb (H, W, 3) uint8, saliency (H, W),
    belief (n, n) float32, whether the trial had ended, trail: (E·P, 2) float32 positions
    along the driven path of the actions since the previous frame, and cost: (S, S) float32
    the inflated navigation map's cost (None with navigation off)."""

    actions: int
    pose: np.ndarray
    rgb: np.ndarray
    saliency: np.ndarray
    belief: np.ndarray
    done: bool
    trail: np.ndarray
    cost: np.ndarray | None


def nav_cost(search, state, params) -> np.ndarray | None:
    """(S, S) float32 inflation cost of world 0's navigation map (None without navigation)."""
    if not search.static.nav_enabled:
        return None
    nav = jax.tree.map(lambda x: x[0], state.nav)
    return np.asarray(search.costmap(nav, params).cost)


def record_trial(runner: Runner, trial: Trial) -> list[Frame]:
    """Frames of one trial, re-run in a batch padded with copies of it (as in the run)."""
    pad = runner.config.trials.chunk_size
    batch = runner.batch([trial] * pad)
    keys = jnp.stack([trial_key(runner.config.trials.seed, trial)] * pad)
    search = runner.search_for(trial.method)
    state = SearchEnv(search, batch, runner.params, trial.method).reset(keys)
    n = runner.static.grid_side

    def frame(st) -> Frame:
        one = jax.tree.map(lambda x: np.asarray(x[0]), dataclasses.replace(st, key=None))
        return Frame(
            int(one.progress.actions),
            np.asarray(st.data.qpos[0, :3]),
            one.obs.rgb,
            one.belief.saliency,
            one.belief.belief.reshape(n, n),
            bool(one.progress.done),
            one.trail.reshape(-1, 2),
            nav_cost(search, st, runner.params),
        )

    frames = [frame(state)]
    for _ in range(max_cycles(runner.static)):
        if frames[-1].done:
            break
        state = search.cycle_batch(batch, state, runner.params)
        frames.append(frame(state))
    return frames


def _colour(values: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    v = values.astype(np.float64)
    top = v.max()
    v = (255 * v / top).astype(np.uint8) if top > 0 else np.zeros(v.shape, np.uint8)
    img = cv2.applyColorMap(v, cv2.COLORMAP_INFERNO)
    return cv2.resize(img, size, interpolation=cv2.INTER_NEAREST)


def _top_down(runner: Runner, trial: Trial, frames: list[Frame]) -> np.ndarray:
    """The world from above: the last frame's inflated navigation map (grey: lethal, tinted:
    inflation cost), the layout, the driven path (blue) and the robot (green arrow)."""
    size_m = runner.static.size_m
    scale = TILE / size_m
    img = np.full((TILE, TILE, 3), 235, np.uint8)

    def px(xy):
        return int(xy[0] * scale), int(TILE - 1 - xy[1] * scale)

    cost = frames[-1].cost
    if cost is not None:
        shade = cv2.resize(
            cost[::-1].astype(np.float32), (TILE, TILE), interpolation=cv2.INTER_AREA
        )
        tint = np.array([180, 140, 235], np.float32)  # BGR of a fully inflated cell
        img = (img * (1 - shade[..., None]) + tint * shade[..., None]).astype(np.uint8)
    layout = runner.trial_world(trial)
    draw_layout(img, layout, px)
    trail = np.concatenate([f.trail for f in frames])
    pts = np.array([px(p) for p in trail], np.int32)
    cv2.polylines(img, [pts], False, (200, 90, 0), 1)
    x, y, phi = frames[-1].pose
    tip = (x + 0.8 * np.cos(phi), y + 0.8 * np.sin(phi))
    cv2.arrowedLine(img, px((x, y)), px(tip), (0, 120, 0), 2, tipLength=0.4)
    return img


def draw_layout(img: np.ndarray, layout: Layout, px: Callable) -> None:
    """Draw a layout's visible geoms top-down (lowest first) and star its active targets on
    a BGR image; ``px`` maps world (x, y) to pixel (column, row)."""
    shown = np.nonzero(layout.active & (layout.geom_rgba[:, 3] > 0))[0]
    corners = {
        i: world_corners(
            str(layout.geom_type[i]), layout.geom_pos[i], layout.geom_quat[i], layout.geom_size[i]
        )
        for i in shown
    }
    for i in sorted(shown, key=lambda i: corners[i][:, 2].max()):
        hull = cv2.convexHull(np.array([px(c[:2]) for c in corners[i]], np.int32))
        bgr = tuple(int(255 * c) for c in layout.geom_rgba[i, 2::-1])
        cv2.fillConvexPoly(img, hull, bgr)
    for pos, active in zip(layout.target_pos, layout.target_active):
        if active:
            cv2.drawMarker(img, px(pos[:2]), (0, 0, 255), cv2.MARKER_STAR, 14, 2)


def trial_figure(runner: Runner, trial: Trial, frames: list[Frame], steps: int = 6) -> np.ndarray:
    """(4·TILE + labels, columns·TILE, 3) uint8 BGR figure of chosen frames."""
    pick = np.unique(np.linspace(0, len(frames) - 1, min(steps, len(frames))).round().astype(int))
    columns = []
    for i in pick:
        f = frames[i]
        view = cv2.resize(f.rgb[:, :, ::-1], (TILE, TILE * 3 // 4), interpolation=cv2.INTER_AREA)
        view = cv2.copyMakeBorder(
            view, 0, TILE - view.shape[0], 0, 0, cv2.BORDER_CONSTANT, value=(255, 255, 255)
        )
        sal = _colour(f.saliency, (TILE, TILE * 3 // 4))
        sal = cv2.copyMakeBorder(
            sal, 0, TILE - sal.shape[0], 0, 0, cv2.BORDER_CONSTANT, value=(255, 255, 255)
        )
        belief = _colour(f.belief[::-1], (TILE, TILE))
        label = np.full((24, TILE, 3), 255, np.uint8)
        cv2.putText(
            label,
            f"{trial.method}: {f.actions} actions",
            (4, 17),
            cv2.FONT_HERSHEY_SIMPLEX,
            0.45,
            (0, 0, 0),
            1,
            cv2.LINE_AA,
        )
        top = _top_down(runner, trial, frames[: i + 1])
        column = np.vstack([label, top, view, sal, belief])
        columns.append(
            cv2.copyMakeBorder(column, 2, 2, 2, 2, cv2.BORDER_CONSTANT, value=(255, 255, 255))
        )
    return np.hstack(columns)


def video_frame(runner: Runner, trial: Trial, frames: list[Frame], i: int) -> np.ndarray:
    """(TILE + 24, 4·TILE, 3) uint8 BGR: top-down map, view, saliency and belief at frame i."""
    f = frames[i]
    size = (TILE, TILE * 3 // 4)
    pad = TILE - size[1]
    view = cv2.resize(f.rgb[:, :, ::-1], size, interpolation=cv2.INTER_AREA)
    panels = [
        _top_down(runner, trial, frames[: i + 1]),
        cv2.copyMakeBorder(view, 0, pad, 0, 0, cv2.BORDER_CONSTANT, value=(255, 255, 255)),
        cv2.copyMakeBorder(
            _colour(f.saliency, size), 0, pad, 0, 0, cv2.BORDER_CONSTANT, value=(255, 255, 255)
        ),
        _colour(f.belief[::-1], (TILE, TILE)),
    ]
    label = np.full((24, 4 * TILE, 3), 255, np.uint8)
    text = f"{trial.method}, trial {trial.trial_id}: {f.actions} actions" + (
        " (done)" if f.done else ""
    )
    cv2.putText(label, text, (4, 17), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (0, 0, 0), 1, cv2.LINE_AA)
    return np.vstack([label, np.hstack(panels)])


def write_video(
    runner: Runner, trial: Trial, frames: list[Frame], out: Path, fps: float = 2.0
) -> Path:
    """An MP4 (OpenCV's mp4v codec) of a trial, one video frame per recorded moment."""
    images = [video_frame(runner, trial, frames, i) for i in range(len(frames))]
    h, w = images[0].shape[:2]
    writer = cv2.VideoWriter(str(out), cv2.VideoWriter_fourcc(*"mp4v"), fps, (w, h))
    if not writer.isOpened():
        raise ConfigError(f"--video {out}: cannot write a video there")
    for image in images:
        writer.write(image)
    writer.release()
    return out


def _run_of(run_dir: str | Path) -> tuple:
    run_dir = Path(run_dir)
    config_file = run_dir / "config.toml"
    if not config_file.is_file():
        raise ConfigError(f"replay: {run_dir} holds no run (no config.toml)")
    config = load_config(config_file)
    return config, trial_grid(config)


def replay(
    run_dir: str | Path,
    trial_id: int,
    out: str | Path | None = None,
    steps: int = 6,
    video: str | Path | None = None,
    compare: bool = False,
) -> list[Path]:
    """Re-run trial ``trial_id`` of the run in ``run_dir``; write its figure to ``out`` (with
    ``compare``: one block of rows per method of the run, all on this trial's configuration
    and seed) and/or an MP4 of it to ``video``. Returns the paths written."""
    config, trials = _run_of(run_dir)
    if not 0 <= trial_id < len(trials):
        raise ConfigError(f"--trial {trial_id}: this run has trials 0 to {len(trials) - 1}")
    if out is None and video is None:
        raise ConfigError("replay: give --out PNG, --video MP4 or both")
    trial = trials[trial_id]
    runner = Runner(config)
    written = []
    frames = record_trial(runner, trial)
    if out is not None:
        same = [
            t
            for t in trials
            if (t.layout, t.target, t.start, t.seed)
            == (trial.layout, trial.target, trial.start, trial.seed)
        ]
        chosen = same if compare else [trial]
        blocks = [
            trial_figure(runner, t, frames if t == trial else record_trial(runner, t), steps)
            for t in chosen
        ]
        width = max(b.shape[1] for b in blocks)
        blocks = [
            cv2.copyMakeBorder(
                b, 0, 0, 0, width - b.shape[1], cv2.BORDER_CONSTANT, value=(255,) * 3
            )
            for b in blocks
        ]
        if not cv2.imwrite(str(out), np.vstack(blocks)):
            raise ConfigError(f"--out {out}: cannot write an image there")
        written.append(Path(out))
    if video is not None:
        written.append(write_video(runner, trial, frames, Path(video)))
    return written
