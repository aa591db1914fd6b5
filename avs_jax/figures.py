"""Summary figures of a run's report (matplotlib, the ``plots`` extra).

- ``actions_by_target.png`` and ``time_by_target.png``: the paper's bar charts, the mean
  number of actions and the mean search time per target and method, with the report's 95 %
  bootstrap intervals as error bars (plus an "all targets" group when there are several);
- ``actions_distribution.png``: the distribution of actions per method, a box plot with every
  trial drawn over it as a jittered point;
- ``belief_in_reach.png`` (traced runs only): the belief mass within d_max of the robot over
  the decisions, median and quartiles per method over the trials still searching.

matplotlib is imported only when a figure is drawn; it draws through the Agg canvas directly,
so no global pyplot state is touched. Each figure is written as an 8-bit palette PNG (at most
256 colours, median cut, no dithering; Pillow, which matplotlib depends on): the committed
results hold hundreds of figures, and as palette PNGs they take 39 % of the RGBA files' bytes.
"""

from __future__ import annotations

import importlib
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from matplotlib.figure import Figure
    from PIL.Image import Image as PILImage

HINT = "figures need matplotlib: pip install 'avs-jax[plots]' (or pass --no-figures)"

QUANTITY_LABELS = {"actions": "mean number of actions", "time": "mean search time (s)"}


class MatplotlibMissingError(ImportError):
    """matplotlib is not installed."""


def require_matplotlib():
    """The matplotlib module, or :class:`MatplotlibMissingError` with an install hint."""
    try:
        return importlib.import_module("matplotlib")
    except ImportError as e:
        raise MatplotlibMissingError(HINT) from e


def _figure(width: float, height: float):
    require_matplotlib()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height), dpi=120, layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def palette_image(fig: Figure) -> PILImage:
    """``fig`` rendered on the Agg canvas and reduced to a palette image.

    Returns:
      a Pillow image of mode "P" (at most 256 colours) of the figure's size in pixels; the
      figure's opaque face makes the alpha channel constant, so it is dropped.
    """
    from PIL import Image

    fig.canvas.draw()
    rgb = np.ascontiguousarray(np.asarray(fig.canvas.buffer_rgba())[..., :3])
    return Image.fromarray(rgb).quantize(
        colors=256, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE
    )


def save_png(fig: Figure, path: str | Path) -> Path:
    """Writes ``fig`` to ``path`` as a palette PNG (:func:`palette_image`) at its dpi."""
    palette_image(fig).save(path, format="PNG", optimize=True, dpi=(fig.dpi, fig.dpi))
    return Path(path)


def bar_groups(report: dict) -> list[dict]:
    """The scopes drawn as bar groups: each target, and all targets when there are several."""
    scopes = report["scopes"]
    return scopes[1:] + scopes[:1] if len(scopes) > 2 else scopes[1:]


def bar_values(report: dict, quantity: str) -> tuple[list[str], list[str], np.ndarray]:
    """Means and interval bounds for a bar chart.

    Returns:
      (groups, methods, values): values is float64 of shape (groups, methods, 3) holding
      (mean, low, high); NaN where a method has no trials in a group.
    """
    groups = bar_groups(report)
    methods = list(report["methods"])
    values = np.full((len(groups), len(methods), 3), np.nan)
    for g, scope in enumerate(groups):
        for m, method in enumerate(methods):
            block = scope["methods"][method][quantity]
            lo, hi = block["ci"]
            values[g, m] = [block["mean"], lo, hi]
    return [s["scope"] for s in groups], methods, values


def bar_chart(report: dict, quantity: str, path: Path) -> Path:
    """Grouped bars of the mean ``quantity`` ("actions" or "time") per target and method,
    with the bootstrap intervals as error bars; written to ``path`` (PNG)."""
    groups, methods, values = bar_values(report, quantity)
    fig = _figure(max(5.0, 2.4 + 0.45 * len(groups) * max(1, len(methods))), 3.6)
    ax = fig.add_subplot()
    width = 0.8 / max(1, len(methods))
    x = np.arange(len(groups), dtype=np.float64)
    for m, method in enumerate(methods):
        mean, lo, hi = values[:, m, 0], values[:, m, 1], values[:, m, 2]
        err = np.vstack([mean - lo, hi - mean])
        err = np.where(np.isfinite(err), np.maximum(err, 0.0), 0.0)
        pos = x - 0.4 + width * (m + 0.5)
        ax.bar(pos, np.nan_to_num(mean), width, yerr=err, capsize=3, label=method)
    ax.set_xticks(x, groups)
    ax.set_ylabel(QUANTITY_LABELS[quantity])
    ax.set_title("per target, with 95 % bootstrap intervals", fontsize="medium")
    ax.legend(fontsize="small", loc="upper left", bbox_to_anchor=(1.0, 1.0))
    return save_png(fig, path)


def actions_distribution(rows: list[dict], methods: list[str], path: Path, seed: int = 0) -> Path:
    """Box plot of the actions of each method with every trial drawn as a jittered point
    (jitter seeded by ``seed``); written to ``path`` (PNG)."""
    data = [np.array([r["actions"] for r in rows if r["method"] == m], np.float64) for m in methods]
    fig = _figure(max(4.0, 1.0 + 0.9 * len(methods)), 3.6)
    ax = fig.add_subplot()
    shown = [i for i, d in enumerate(data) if d.size]
    ax.boxplot([data[i] for i in shown], positions=[i + 1 for i in shown], widths=0.5)
    rng = np.random.default_rng(seed)
    for i in shown:
        jitter = rng.uniform(-0.15, 0.15, data[i].size)
        ax.plot(i + 1 + jitter, data[i], "o", ms=3, alpha=0.5, color="C0")
    ax.set_xticks(np.arange(1, len(methods) + 1), methods)
    ax.set_xlim(0.4, len(methods) + 0.6)
    ax.set_ylabel("actions")
    ax.set_title("actions per trial")
    return save_png(fig, path)


def belief_in_reach(curves: dict[str, np.ndarray], path: Path) -> Path:
    """The belief in reach over the decisions per method (``curves`` from
    :func:`avs_jax.trace.reach_curves`: rows of cycle, median, quartiles, count), the
    quartiles shaded, on a log axis; written to ``path`` (PNG)."""
    fig = _figure(5.6, 3.6)
    ax = fig.add_subplot()
    for m, c in curves.items():
        floor = 1e-6  # an empty reach drawn at the axis' floor
        (line,) = ax.plot(c[:, 0], np.maximum(c[:, 1], floor), label=f"{m} (median)")
        lo, hi = np.maximum(c[:, 2], floor), np.maximum(c[:, 3], floor)
        ax.fill_between(c[:, 0], lo, hi, color=line.get_color(), alpha=0.2, linewidth=0)
    ax.set_yscale("log")
    ax.set_xlabel("decision (cycle)")
    ax.set_ylabel("belief within d_max of the robot")
    ax.set_title("belief in reach, trials still searching (quartiles shaded)", fontsize="medium")
    ax.legend(fontsize="small")
    return save_png(fig, path)


def write_figures(
    report: dict,
    rows: list[dict],
    out_dir: str | Path,
    seed: int = 0,
    curves: dict[str, np.ndarray] | None = None,
) -> list[Path]:
    """Write the summary figures of ``report`` (from :func:`avs_jax.report.build_report`)
    and its trial ``rows`` into ``out_dir``, and with ``curves`` (a traced run's
    :func:`avs_jax.trace.reach_curves`) the belief in reach; returns the paths written."""
    require_matplotlib()
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    extra = [belief_in_reach(curves, out_dir / "belief_in_reach.png")] if curves else []
    return extra + [
        bar_chart(report, "actions", out_dir / "actions_by_target.png"),
        bar_chart(report, "time", out_dir / "time_by_target.png"),
        actions_distribution(
            rows, list(report["methods"]), out_dir / "actions_distribution.png", seed
        ),
    ]
