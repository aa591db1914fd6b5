"""The planner study's tables and files: Markdown, CSV, JSON and the Pareto plot of median gap
against time per decision (matplotlib, when installed)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from avs_jax.study.planner_study import StudyResult

ROW_COLUMNS = (
    "label",
    "method",
    "optimizer",
    "gradient",
    "beta",
    "K",
    "M",
    "N",
    "problems",
    "gap_median",
    "gap_p95",
    "gap_worst",
    "j_mean",
    "evals",
    "grads",
    "time_ms",
)
SEARCH_COLUMNS = (
    "planner",
    "trials",
    "mean_actions",
    "found",
    "mean_sim_time_s",
    "mean_path_m",
    "mean_stalls",
    "mean_unreachable",
    "decisions",
    "wall_s",
)


def _fmt(v, digits: int = 4) -> str:
    if v is None:
        return ""
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def study_markdown(result: StudyResult, command: str = "") -> str:
    """The study's tables as Markdown (decision rows, then whole searches)."""
    m = result.meta
    c = m["config"]
    lines = [
        f"# Planner study on {m['device']}",
        "",
        f"Command: `{command}`" if command else "",
        "",
        f"Config: family {c['family']}, camera {c['camera']}, K0 = {c['K0']}, M0 = {c['M0']},"
        f" N0 = {c['N0']}, E = {c['E']}, {c['seed_plans']} seed plans, lr {c['learning_rate']},"
        f" beta {c['beta']:g}, navigation {'on' if c['navigation'] else 'off'}, heuristic"
        f" distance {c['heuristic_distance']}. Problems: {m['problems']['search']} from searches,"
        f" {m['problems']['synthetic']} synthetic. Reference lattice (headings x lengths) per N:"
        f" {', '.join(f'N={n}: {v}' for n, v in m['lattice'].items())}.",
        "",
        "gap = (J_lattice - J) / |J_lattice| over the problems (negative: better than the"
        " lattice); evals: J evaluations per decision (an autodiff J+gradient counts one);"
        " grads: autodiff gradients among them; ms: median wall time of one decision"
        " (compiled first, blocked; blank: not timed).",
        "",
        "| planner | gradient | beta | K | M | N | gap median | gap p95 | gap worst | J mean"
        " | evals | grads | ms |",
        "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for r in result.rows:
        name = r["optimizer"] if r["method"] in ("optax", "optax+fd") else r["method"]
        if r["method"] == "optax+fd":
            name += " (fd)"
        if r["method"] in ("lattice", "greedy"):
            name = r["label"].rsplit(" N=", 1)[0]
        cells = [
            name,
            r["gradient"],
            r["beta"],
            _fmt(r["K"]),
            _fmt(r["M"]),
            _fmt(r["N"]),
            _fmt(r.get("gap_median"), 3),
            _fmt(r.get("gap_p95"), 3),
            _fmt(r.get("gap_worst"), 3),
            _fmt(r["j_mean"], 4),
            _fmt(r["evals"], 6),
            _fmt(r["grads"], 6),
            _fmt(r["time_ms"], 3),
        ]
        lines.append("| " + " | ".join(cells) + " |")
    if result.searches:
        lines += [
            "",
            "Whole searches (same worlds and keys for every planner, each planner in place of"
            " the search's own; greedy executes 1 action per decision, the others E):",
            "",
            "| planner | trials | mean actions | found | mean sim time s | mean path m"
            " | mean stalls | mean unreachable | decisions | wall s |",
            "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
        ]
        for s in result.searches:
            lines.append("| " + " | ".join(_fmt(s[k], 4) for k in SEARCH_COLUMNS) + " |")
    return "\n".join(lines) + "\n"


def pareto_front(points: list[tuple[float, float]]) -> list[int]:
    """Indices of the (time, gap) points no other point beats in both (lower is better)."""
    front = []
    for i, (t, g) in enumerate(points):
        if not any((t2 <= t and g2 <= g) and (t2 < t or g2 < g) for t2, g2 in points):
            front.append(i)
    return front


def write_study(result: StudyResult, out: str | Path, command: str = "") -> list[Path]:
    """Write study.md, study.csv (decision rows), study_searches.csv, study.json and, with
    matplotlib installed, pareto.png (median gap vs time per decision); returns the paths."""
    import csv
    import json

    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    paths = [out / "study.md", out / "study.csv", out / "study_searches.csv", out / "study.json"]
    paths[0].write_text(study_markdown(result, command))
    for path, columns, rows in (
        (paths[1], ROW_COLUMNS, result.rows),
        (paths[2], SEARCH_COLUMNS, result.searches),
    ):
        with open(path, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=columns, extrasaction="ignore")
            w.writeheader()
            w.writerows(rows)
    doc = {"command": command, "meta": result.meta, "rows": result.rows}
    doc["searches"] = result.searches
    paths[3].write_text(json.dumps(doc, indent=1))
    png = pareto_plot(result, out / "pareto.png")
    return paths + ([png] if png else [])


def pareto_plot(result: StudyResult, path: Path) -> Path | None:
    """Median gap vs time per decision of the timed rows, Pareto front joined; None when
    matplotlib is not installed."""
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    rows = [r for r in result.rows if r["time_ms"] and r.get("gap_median") is not None]
    if not rows:
        return None
    fig, ax = plt.subplots(figsize=(8, 5.5))
    families = sorted({(r["method"], r["optimizer"]) for r in rows})
    for method, opt in families:
        sel = [r for r in rows if (r["method"], r["optimizer"]) == (method, opt)]
        name = opt if method == "optax" else f"{method} {opt}".replace(" -", "")
        ax.scatter([r["time_ms"] for r in sel], [r["gap_median"] for r in sel], label=name, s=18)
    points = [(r["time_ms"], r["gap_median"]) for r in rows]
    front = sorted(pareto_front(points), key=lambda i: points[i][0])
    ax.plot([points[i][0] for i in front], [points[i][1] for i in front], "k--", lw=0.8)
    for i in front:
        ax.annotate(
            rows[i]["label"], points[i], fontsize=6, xytext=(3, 3), textcoords="offset points"
        )
    ax.set_xscale("log")
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.set_xlabel("time per decision (ms)")
    ax.set_ylabel("median gap to the lattice optimum")
    ax.set_title(f"planner study on {result.meta['device']}")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
