"""avs-jax report: numbers against a direct float64 computation from trials.csv, the
statistics against hand-computed values, refusals, partial runs and figures."""

from __future__ import annotations

import csv
import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

from avs_jax import report, statistics
from avs_jax.config import dump_toml, load_config
from avs_jax.experiments import (
    CSV_FIELDS,
    expected_trials,
    rows_to_csv,
    run_experiment,
    trial_grid,
)
from avs_jax.world.families import target_names

from .conftest import TINY

SYNTHETIC = [
    "trials.methods=['NOSAL', 'PRIOR', 'TD']",
    "trials.layouts=2",
    "trials.targets=2",
    "trials.starts=3",
    "trials.seeds=2",
]


def synthetic_rows(config, seed: int = 1, scale: dict | None = None) -> list[dict]:
    """Random trial rows for the config's grid; ``scale[method]`` makes that method's
    actions and time exact multiples of NOSAL's on the same configuration."""
    rng = np.random.default_rng(seed)
    base: dict[tuple, tuple[int, float]] = {}
    rows = []
    for t in trial_grid(config):
        key = (t.layout, t.target, t.start, t.seed)
        if key not in base:
            base[key] = (2 * int(rng.integers(1, 60)), float(rng.uniform(10.0, 900.0)))
        if scale and t.method in scale:
            actions = int(base[key][0] * scale[t.method][0])
            time = base[key][1] * scale[t.method][1]
        elif t.method == "NOSAL":
            actions, time = base[key]
        else:
            actions, time = int(rng.integers(0, 120)), float(rng.uniform(0.0, 1500.0))
        truncated = actions >= 110
        rows.append(
            {
                "trial_id": t.trial_id,
                "method": t.method,
                "layout": t.layout,
                "target": t.target,
                "start": t.start,
                "seed": t.seed,
                "actions": actions,
                "sim_time_s": time,
                "path_length_m": 0.5 * actions,
                "found": not truncated,
                "targets_found": int(not truncated),
                "truncated": truncated,
                "error": int(rng.random() < 0.1),
                "stalls": 0,
                "found_at": str(actions) if not truncated else "-1",
                "final_x": 0.0,
                "final_y": 0.0,
                "final_phi": 0.0,
                "unreachable": 0,
                "planned_path_m": 0.5 * actions,
                "rooms_entered": 1,
            }
        )
    return rows


def write_run(folder: Path, config, rows: list[dict] | None) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "config.toml").write_text(dump_toml(config))
    if rows is not None:
        (folder / "trials.csv").write_text(rows_to_csv(rows))
    return folder


def direct(path: Path) -> list[dict]:
    """trials.csv read with the csv module alone (not the package's reader)."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def column(rows: list[dict], name: str, method: str, target: int | None = None) -> np.ndarray:
    return np.array(
        [
            float(r[name])
            for r in rows
            if r["method"] == method and (target is None or int(r["target"]) == target)
        ],
        np.float64,
    )


def paired(rows: list[dict], name: str, method: str, target: int | None = None):
    """(method, NOSAL) values of ``name`` on the configurations both ran."""

    def by_key(m):
        return {
            (r["layout"], r["target"], r["start"], r["seed"]): float(r[name])
            for r in rows
            if r["method"] == m and (target is None or int(r["target"]) == target)
        }

    mine, base = by_key(method), by_key("NOSAL")
    keys = sorted(mine.keys() & base.keys())
    return np.array([mine[k] for k in keys]), np.array([base[k] for k in keys])


def run_report(folder: Path, *extra: str) -> dict:
    assert report.main([str(folder), "--no-figures", *extra]) == 0
    return json.loads((folder / "report.json").read_text())


def scope(rep: dict, name: str) -> dict:
    return next(s for s in rep["scopes"] if s["scope"] == name)["methods"]


@pytest.fixture(scope="module")
def synthetic_config():
    return load_config("paper.toml", SYNTHETIC)


def check_against_csv(rep: dict, trials_csv: Path, target_names: dict) -> None:
    """Every mean, std, median, improvement, count of the report equals a direct float64
    numpy computation from the CSV; every interval contains its point estimate."""
    rows = direct(trials_csv)
    for scope_name, target in target_names.items():
        blocks = scope(rep, scope_name)
        for method, block in blocks.items():
            for q, col in (("actions", "actions"), ("time", "sim_time_s")):
                x = column(rows, col, method, target)
                assert block[q]["n"] == x.size
                assert block[q]["mean"] == pytest.approx(np.mean(x), rel=1e-12)
                assert block[q]["std"] == pytest.approx(np.std(x), rel=1e-12)
                assert block[q]["median"] == pytest.approx(np.median(x), rel=1e-12)
                lo, hi = block[q]["ci"]
                assert lo <= block[q]["mean"] <= hi
            sel = [r for r in rows if r["method"] == method]
            sel = [r for r in sel if target is None or int(r["target"]) == target]
            assert block["trials"] == len(sel)
            assert block["found_pct"] == pytest.approx(
                100.0 * np.mean([r["found"] == "True" for r in sel]), rel=1e-12
            )
            assert block["targets_found_mean"] == pytest.approx(
                np.mean([int(r["targets_found"]) for r in sel]), rel=1e-12
            )
            assert block["truncated"] == sum(r["truncated"] == "True" for r in sel)
            assert block["errors"] == sum(int(r["error"]) != 0 for r in sel)
            if method == "NOSAL":
                assert block["vs_baseline"] is None
                continue
            vs = block["vs_baseline"]
            for q, col in (("actions", "actions"), ("time", "sim_time_s")):
                m, b = paired(rows, col, method, target)
                assert vs["pairs"] == m.size
                want = 100.0 * (1.0 - np.mean(m) / np.mean(b))
                assert vs[q]["improvement_pct"] == pytest.approx(want, rel=1e-12, abs=1e-12)
                lo, hi = vs[q]["ci"]
                assert lo <= vs[q]["improvement_pct"] <= hi
            m, b = paired(rows, "actions", method, target)
            test = vs["paired_test"]
            assert test["mean_difference"] == pytest.approx(np.mean(m - b), rel=1e-12, abs=1e-12)
            lo, hi = test["ci"]
            assert lo <= test["mean_difference"] <= hi
            want_p = statistics.wilcoxon_signed_rank(m - b)["p"]
            got_p = test["wilcoxon"]["p"]
            assert got_p == want_p or (got_p is None and math.isnan(want_p))


# ----------------------------------------------------------------------------- (a) synthetic


def test_synthetic_report_matches_a_direct_computation(tmp_path, synthetic_config, capsys):
    folder = write_run(tmp_path / "run", synthetic_config, synthetic_rows(synthetic_config))
    rep = run_report(folder, "--bootstrap", "500")
    names = report.target_labels(synthetic_config)
    assert len(set(names)) == 2 and names[0] == target_names(synthetic_config)[0]
    assert rep["trials"] == expected_trials(synthetic_config) == 72
    check_against_csv(rep, folder / "trials.csv", {"all targets": None, names[0]: 0, names[1]: 1})
    md = (folder / "report.md").read_text()
    assert md == capsys.readouterr().out
    assert f"## Target: {names[0]}" in md and f"## Target: {names[1]}" in md
    assert "| TD |" in md and "Wilcoxon p" in md
    flat = list(csv.DictReader(open(folder / "report.csv")))
    assert len(flat) == 3 * 3  # (all targets, 2 targets) x 3 methods
    td = next(r for r in flat if r["scope"] == "all targets" and r["method"] == "TD")
    want = scope(rep, "all targets")["TD"]
    assert float(td["actions_mean"]) == want["actions"]["mean"]
    assert float(td["improvement_time_pct"]) == want["vs_baseline"]["time"]["improvement_pct"]


def test_navigation_table_matches_a_direct_computation(tmp_path, synthetic_config, capsys):
    rows = synthetic_rows(synthetic_config)
    rng = np.random.default_rng(5)
    for r in rows:
        r["path_length_m"] = float(rng.uniform(0.0, 2.0)) * r["actions"]
        r["stalls"] = int(rng.integers(0, 4))
        r["unreachable"] = int(rng.integers(0, 3))
        r["rooms_entered"] = int(rng.integers(1, 5))
    folder = write_run(tmp_path / "run", synthetic_config, rows)
    rep = run_report(folder, "--bootstrap", "50")
    table = direct(folder / "trials.csv")
    for method in ("NOSAL", "PRIOR", "TD"):
        mine = [r for r in table if r["method"] == method]
        actions = sum(float(r["actions"]) for r in mine)
        nav = scope(rep, "all targets")[method]["navigation"]
        want = sum(float(r["path_length_m"]) for r in mine) / actions
        assert nav["path_per_action_m"] == pytest.approx(want, rel=1e-12)
        want = 100 * sum(float(r["stalls"]) for r in mine) / actions
        assert nav["stalls_pct"] == pytest.approx(want, rel=1e-12)
        want = 100 * sum(float(r["unreachable"]) for r in mine) / actions
        assert nav["unreachable_pct"] == pytest.approx(want, rel=1e-12)
        rooms = [int(r["rooms_entered"]) for r in mine]
        assert nav["rooms_entered_mean"] == pytest.approx(np.mean(rooms), rel=1e-12)
        assert nav["rooms_entered_trials"] == {str(k): rooms.count(k) for k in set(rooms)}
    md = capsys.readouterr().out
    assert md.count("| Method | path per action (m) |") == 3  # all targets and each target
    folder = write_run(tmp_path / "older", synthetic_config, None)
    fields = [f for f in CSV_FIELDS if f != "rooms_entered"]  # recorded before it existed
    with open(folder / "trials.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=fields, extrasaction="ignore")
        writer.writeheader()
        writer.writerows(rows)
    rep = run_report(folder, "--bootstrap", "50")
    assert scope(rep, "all targets")["NOSAL"]["navigation"] is None
    assert "path per action" not in (folder / "report.md").read_text()


def test_bootstrap_is_seeded_and_about_the_right_width(tmp_path, synthetic_config):
    folder = write_run(tmp_path / "run", synthetic_config, synthetic_rows(synthetic_config))
    first = run_report(folder, "--seed", "3")
    again = run_report(folder, "--seed", "3")
    other = run_report(folder, "--seed", "4")
    assert first == again
    a, o = scope(first, "all targets")["PRIOR"], scope(other, "all targets")["PRIOR"]
    assert a["actions"]["ci"] != o["actions"]["ci"]
    assert a["actions"]["mean"] == o["actions"]["mean"]
    # a percentile interval of the mean is close to the normal one, mean ± 1.96 std / sqrt(n)
    x = column(direct(folder / "trials.csv"), "actions", "PRIOR")
    half = 1.96 * np.std(x) / math.sqrt(x.size)
    lo, hi = a["actions"]["ci"]
    assert (hi - lo) / 2 == pytest.approx(half, rel=0.2)


def test_improvement_intervals_resample_configurations_in_pairs(tmp_path, synthetic_config):
    """PRIOR takes exactly half of NOSAL's actions and 0.8 of its time on every configuration:
    a paired resample always gives 50 % and 20 %, so the intervals have no width (an unpaired
    bootstrap would give wide ones)."""
    rows = synthetic_rows(synthetic_config, scale={"PRIOR": (0.5, 0.8)})
    folder = write_run(tmp_path / "run", synthetic_config, rows)
    vs = scope(run_report(folder), "all targets")["PRIOR"]["vs_baseline"]
    assert vs["actions"]["improvement_pct"] == pytest.approx(50.0, abs=1e-12)
    assert vs["actions"]["ci"] == pytest.approx([50.0, 50.0], abs=1e-9)
    assert vs["time"]["ci"] == pytest.approx([20.0, 20.0], abs=1e-9)
    td = scope(run_report(folder), "all targets")["TD"]["vs_baseline"]["actions"]["ci"]
    assert td[1] - td[0] > 10.0


def test_wilcoxon_against_a_hand_computed_example():
    # d = 1, -2, 2, 3, 0, 4: the zero is dropped (n = 5); |d| = 1, 2, 2, 3, 4 has ranks
    # 1, 2.5, 2.5, 4, 5, so W+ = 1 + 2.5 + 4 + 5 = 12.5; E[W+] = 5 * 6 / 4 = 7.5;
    # Var = 5 * 6 * 11 / 24 - (2^3 - 2) / 48 = 13.75 - 0.125 = 13.625.
    out = statistics.wilcoxon_signed_rank(np.array([1, -2, 2, 3, 0, 4]))
    assert out["n"] == 5 and out["w_plus"] == 12.5
    assert out["z"] == pytest.approx(5.0 / math.sqrt(13.625), rel=1e-14)
    assert out["p"] == pytest.approx(math.erfc(5.0 / math.sqrt(13.625) / math.sqrt(2)), rel=1e-14)
    # z = 1.35457; from a normal table, Phi(1.35) = 0.91149 and Phi(1.36) = 0.91309, so
    # Phi(z) ~ 0.91222 by interpolation and p = 2 (1 - Phi(z)) ~ 0.17556
    assert out["p"] == pytest.approx(0.17556, abs=5e-5)
    assert statistics.wilcoxon_signed_rank(-np.array([1, -2, 2, 3, 0, 4]))["p"] == out["p"]
    assert math.isnan(statistics.wilcoxon_signed_rank(np.zeros(4))["p"])


def test_target_labels_are_distinct(monkeypatch, synthetic_config):
    monkeypatch.setattr(report, "target_names", lambda config: ("box", "box"))
    assert report.target_labels(synthetic_config) == ["box (target 0)", "box (target 1)"]
    monkeypatch.setattr(report, "target_names", lambda config: ("box",))
    assert report.target_labels(synthetic_config) == ["box", "target 1"]


def test_average_ranks_of_ties():
    ranks, ties = statistics.average_ranks(np.array([3.0, 1.0, 3.0, 2.0, 3.0]))
    assert ranks.tolist() == [4.0, 1.0, 4.0, 2.0, 4.0]
    assert sorted(ties.tolist()) == [1, 1, 3]


def test_wilcoxon_agrees_with_scipy():
    stats = pytest.importorskip("scipy.stats")
    rng = np.random.default_rng(5)
    d = rng.integers(-6, 9, 40).astype(np.float64)  # many ties and some zeros
    ours = statistics.wilcoxon_signed_rank(d)
    theirs = stats.wilcoxon(d, zero_method="wilcox", correction=False, method="approx")
    assert ours["p"] == pytest.approx(theirs.pvalue, rel=1e-10)


def test_sign_flip_exact_and_monte_carlo():
    # d = 1, 2, 3: the 8 sign patterns give |sum| = 6, 4, 2, 0, 0, 2, 4, 6; two reach 6.
    p, exact = statistics.sign_flip_p(np.array([1.0, 2.0, 3.0]), np.random.default_rng(0))
    assert exact and p == 0.25
    p0, _ = statistics.sign_flip_p(np.array([0.0, 0.0]), np.random.default_rng(0))
    assert p0 == 1.0
    mc = [
        statistics.sign_flip_p(np.array([1.0, 2, 3]), np.random.default_rng(s), 4000, exact_max=0)
        for s in (0, 0, 1)
    ]
    assert mc[0] == mc[1] and not mc[0][1]
    assert mc[0][0] == pytest.approx(0.25, abs=0.03) and mc[0][0] != mc[2][0]


@pytest.mark.parametrize("only_a, only_b", [(0, 0), (1, 0), (3, 3), (14, 3), (0, 7), (2, 9)])
def test_mcnemar_is_the_share_of_discordant_patterns_at_least_as_uneven(only_a, only_b):
    # Each discordant pair falls to A or B with probability 1/2: enumerate all 2^n ways.
    n = only_a + only_b
    to_a = ((np.arange(2**n)[:, None] >> np.arange(n)[None, :]) & 1).sum(axis=1)
    uneven = np.abs(2 * to_a - n)
    expected = float(np.mean(uneven >= abs(only_a - only_b)))
    assert statistics.mcnemar_exact_p(only_a, only_b) == pytest.approx(expected, rel=1e-12)


def test_mcnemar_by_hand_and_its_refusal():
    # 14 against 3 of 17: 2 (1 + 17 + 136 + 680) / 2^17.
    assert statistics.mcnemar_exact_p(14, 3) == 2 * 834 / 2**17
    assert statistics.mcnemar_exact_p(3, 14) == statistics.mcnemar_exact_p(14, 3)
    assert 0.0 < statistics.mcnemar_exact_p(600, 500) < 0.01  # large n: no float overflow
    with pytest.raises(ValueError, match="got -1 and 2"):
        statistics.mcnemar_exact_p(-1, 2)


# ----------------------------------------------------------------------------- (c) refusals


def refusal(folder: Path, capsys) -> str:
    assert report.main([str(folder), "--no-figures"]) == 2
    out, err = capsys.readouterr()
    assert out == "" and len(err.splitlines()) == 1 and str(folder) in err
    assert err.startswith("avs-jax report: error: ") and "error: report:" not in err
    if folder.is_dir():
        assert not any(p.name.startswith("report") for p in folder.iterdir())
        assert not (folder / "figures").exists()
    return err


def test_refusals(tmp_path, synthetic_config, capsys):
    assert "does not exist" in refusal(tmp_path / "nowhere", capsys)
    (tmp_path / "file").write_text("x")
    assert "is not a folder" in refusal(tmp_path / "file", capsys)
    (tmp_path / "empty").mkdir()
    assert "no config.toml" in refusal(tmp_path / "empty", capsys)
    assert "no finished trials" in refusal(
        write_run(tmp_path / "started", synthetic_config, None), capsys
    )
    assert "no finished trials" in refusal(
        write_run(tmp_path / "header", synthetic_config, []), capsys
    )
    mixed = tmp_path / "mixed"
    rows = synthetic_rows(synthetic_config)
    write_run(mixed / "shard-0-of-2", synthetic_config, rows[:10])
    other = load_config("paper.toml", SYNTHETIC + ["sensor.sigma=0.5"])
    write_run(mixed / "shard-1-of-2", other, rows[10:20])
    assert "made with different configs" in refusal(mixed, capsys)
    absent = tmp_path / "absent"
    write_run(absent / "shard-0-of-3", synthetic_config, rows[:10])
    write_run(absent / "shard-2-of-3", synthetic_config, rows[20:30])
    assert "shard 1 of 3 is missing" in refusal(absent, capsys)
    swapped = [dict(r, method="TD") if r["trial_id"] == 3 else r for r in rows]
    assert "trial 3 is not the config's trial 3" in refusal(
        write_run(tmp_path / "swapped", synthetic_config, swapped), capsys
    )


def test_shards_are_merged(tmp_path, synthetic_config):
    rows = synthetic_rows(synthetic_config)
    folder = tmp_path / "run"
    write_run(folder / "shard-0-of-2", synthetic_config, rows[::2])
    write_run(folder / "shard-1-of-2", synthetic_config, rows[1::2])
    rep = run_report(folder)
    assert rep["trials"] == len(rows) and len(rep["sources"]) == 2
    whole = write_run(tmp_path / "whole", synthetic_config, rows)
    assert scope(rep, "all targets") == scope(run_report(whole), "all targets")


def test_partial_run_states_what_is_missing(tmp_path, synthetic_config, capsys):
    rows = synthetic_rows(synthetic_config)
    kept = [r for r in rows if not (r["method"] == "PRIOR" and r["layout"] == 1)]
    kept = [r for r in kept if not (r["method"] == "TD" and r["trial_id"] % 4 == 0)]
    folder = write_run(tmp_path / "run", synthetic_config, kept)
    rep = run_report(folder)
    out = capsys.readouterr().out
    missing = {m: 24 - sum(r["method"] == m for r in kept) for m in ("NOSAL", "PRIOR", "TD")}
    assert missing["NOSAL"] == 0 and missing["PRIOR"] == 12 and missing["TD"] > 0
    total = sum(missing.values())
    assert f"{72 - total} of 72 trials finished; {total} missing" in out
    assert f"PRIOR 12 of 24, TD {missing['TD']} of 24" in out
    blocks = scope(rep, "all targets")
    assert {m: blocks[m]["missing"] for m in blocks} == missing
    assert blocks["PRIOR"]["vs_baseline"]["pairs"] == 12
    names = report.target_labels(synthetic_config)
    check_against_csv(rep, folder / "trials.csv", {"all targets": None, names[0]: 0})


def test_without_nosal_improvements_are_omitted(tmp_path):
    config = load_config("paper.toml", ["trials.methods=['PRIOR', 'TD']"])
    folder = write_run(tmp_path / "run", config, synthetic_rows(config))
    rep = run_report(folder)
    assert rep["baseline"] is None and "NOSAL is not in this run" in rep["notes"][0]
    assert all(b["vs_baseline"] is None for b in scope(rep, "all targets").values())
    assert "NOSAL is not in this run" in (folder / "report.md").read_text()


# ----------------------------------------------------------------------------- (d) figures


def test_figures_are_written(tmp_path, synthetic_config):
    pytest.importorskip("matplotlib")
    folder = write_run(tmp_path / "run", synthetic_config, synthetic_rows(synthetic_config))
    assert report.main([str(folder), "--bootstrap", "200"]) == 0
    names = sorted(p.name for p in (folder / "figures").iterdir())
    assert names == ["actions_by_target.png", "actions_distribution.png", "time_by_target.png"]
    for name in names:
        data = (folder / "figures" / name).read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000


def test_figures_are_written_as_palette_pngs_of_the_figure_size(tmp_path, synthetic_config):
    pytest.importorskip("matplotlib")
    from PIL import Image

    from avs_jax import figures

    rows = synthetic_rows(synthetic_config)
    methods = sorted({r["method"] for r in rows})
    written = Image.open(figures.actions_distribution(rows, methods, tmp_path / "d.png"))
    width_in = max(4.0, 1.0 + 0.9 * len(methods))  # actions_distribution's figure size
    assert written.mode == "P"
    assert written.size == (round(width_in * 120), round(3.6 * 120))


def test_palette_image_stays_close_to_the_full_colour_render():
    pytest.importorskip("matplotlib")
    from avs_jax import figures

    fig = figures._figure(5.0, 3.6)
    ax = fig.add_subplot()
    for k in range(6):  # overlapping translucent markers: more shades than a palette holds
        ax.plot(np.arange(50.0), np.sin(np.arange(50.0) / 4 + k), "o-", alpha=0.4)
    fig.canvas.draw()
    render = np.asarray(fig.canvas.buffer_rgba())
    assert (render[..., 3] == 255).all()  # opaque: the dropped alpha carried nothing
    assert len(np.unique(render[..., :3].reshape(-1, 3), axis=0)) > 256
    reduced = np.asarray(figures.palette_image(fig).convert("RGB")).astype(np.int64)
    error = np.abs(reduced - render[..., :3].astype(np.int64))
    assert error.mean() < 0.5 and error.max() <= 96


def test_without_matplotlib_the_tables_are_written_and_figures_skipped(
    tmp_path, synthetic_config, capsys, monkeypatch
):
    folder = write_run(tmp_path / "run", synthetic_config, synthetic_rows(synthetic_config))
    monkeypatch.setitem(sys.modules, "matplotlib", None)  # import matplotlib raises
    assert report.main([str(folder), "--bootstrap", "100"]) == 0
    out, err = capsys.readouterr()
    assert out == (folder / "report.md").read_text()
    assert (folder / "report.csv").is_file() and (folder / "report.json").is_file()
    assert not (folder / "figures").exists()
    notes = [line for line in err.splitlines() if line.startswith("avs-jax report: note:")]
    assert notes == [report.FIGURES_SKIPPED] and "'plots' extra" in notes[0]
    assert "figures" not in err.splitlines()[-1]  # the "wrote ..." line lists no figures
    assert report.main([str(folder), "--no-figures"]) == 0
    assert "note" not in capsys.readouterr().err
    # the real problem is named first: an empty folder is an empty folder
    (tmp_path / "empty").mkdir()
    assert "no config.toml" in refusal(tmp_path / "empty", capsys)


# ----------------------------------------------------------------------------- (e) bad rows


def bad_rows(tmp_path: Path, config, edit) -> Path:
    """A run folder whose trials.csv is the synthetic one's lines after ``edit(lines)``."""
    folder = write_run(tmp_path / "bad", config, synthetic_rows(config))
    lines = (folder / "trials.csv").read_text().splitlines()
    (folder / "trials.csv").write_text("\n".join(edit(lines)) + "\n")
    return folder


def cell(line: str, column: str, value: str) -> str:
    cells = line.split(",")
    cells[CSV_FIELDS.index(column)] = value
    return ",".join(cells)


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda x: x + [x[5]], r"trials.csv, line 74: trial 4 again \(first at line 6\)"),
        (lambda x: x[:3] + [x[2]] + x[3:], r"line 4: trial 1 again \(first at line 3\)"),
        (
            lambda x: x + [cell(x[1], "trial_id", "72")],
            r"line 74: trial_id 72 is not in the config's grid \(trial ids 0 to 71\)",
        ),
        (
            lambda x: x[:8] + [cell(x[8], "trial_id", "")] + x[9:],
            r"line 9: trial_id = '' is not an integer",
        ),
        (
            lambda x: x[:4] + [cell(x[4], "seed", "1")] + x[5:],
            r"line 5: trial 3 is not the config's trial 3 \(it has seed 1; the config's has "
            r"seed 0\)",
        ),
        (
            lambda x: x[:2] + [cell(x[2], "method", "PRIOR")] + x[3:],
            r"line 3: trial 1 is not the config's trial 1 \(it has method 'PRIOR'",
        ),
        (
            lambda x: x[:-1] + [x[-1][: len(x[-1]) // 2]],
            rf"line 73: \d+ values where the header has {len(CSV_FIELDS)}",
        ),
        (
            lambda x: x[:3] + [x[3] + ",7"] + x[4:],
            rf"line 4: {len(CSV_FIELDS) + 1} values where the header has {len(CSV_FIELDS)}",
        ),
        (
            lambda x: x[:6] + [cell(x[6], "actions", "many")] + x[7:],
            r"line 7: actions = 'many' is not an integer",
        ),
        (
            lambda x: x[:6] + [cell(x[6], "sim_time_s", "1.2.3")] + x[7:],
            r"line 7: sim_time_s = '1.2.3' is not a number",
        ),
        (
            lambda x: x[:6] + [cell(x[6], "found", "yes")] + x[7:],
            r"line 7: found = 'yes' is not True/False",
        ),
        (
            lambda x: [x[0].replace("method", "methode")] + x[1:],
            r"trials.csv: the header lacks the column\(s\) method",
        ),
        (
            lambda x: [x[0].replace("sim_time_s", "time")] + x[1:],
            r"trials.csv: the header lacks the column\(s\) sim_time_s",
        ),
    ],
    ids=[
        "duplicate",
        "duplicate-adjacent",
        "id-outside",
        "missing-id",
        "wrong-seed",
        "wrong-method",
        "truncated",
        "extra-value",
        "bad-int",
        "bad-float",
        "bad-bool",
        "no-method-column",
        "no-time-column",
    ],
)
def test_rows_that_are_not_the_grid_are_refused(tmp_path, synthetic_config, capsys, edit, message):
    import re

    folder = bad_rows(tmp_path, synthetic_config, edit)
    err = refusal(folder, capsys)
    assert re.search(message, err), err
    assert f"{folder / 'trials.csv'}" in err


def test_a_trial_twice_in_one_shard_is_named(tmp_path, synthetic_config, capsys):
    rows = synthetic_rows(synthetic_config)
    folder = tmp_path / "run"
    write_run(folder / "shard-0-of-2", synthetic_config, rows[:10] + rows[3:4])
    write_run(folder / "shard-1-of-2", synthetic_config, rows[10:])
    assert "trial 3 is twice in shard-0-of-2/trials.csv (lines 5 and 12)" in refusal(folder, capsys)
    write_run(folder / "shard-0-of-2", synthetic_config, rows[:10])
    write_run(folder / "shard-1-of-2", synthetic_config, rows[9:])
    assert "trial 9 is in two shards" in refusal(folder, capsys)


def test_a_bad_row_in_a_shard_is_named(tmp_path, synthetic_config, capsys):
    rows = synthetic_rows(synthetic_config)
    folder = tmp_path / "run"
    write_run(folder / "shard-0-of-2", synthetic_config, rows[:10])
    shard = write_run(folder / "shard-1-of-2", synthetic_config, rows[10:])
    text = (shard / "trials.csv").read_text().splitlines()
    text[2] = cell(text[2], "start", "9")
    (shard / "trials.csv").write_text("\n".join(text) + "\n")
    err = refusal(folder, capsys)
    assert f"{shard / 'trials.csv'}, line 3: trial 11 is not the config's trial 11" in err


def test_a_trials_csv_written_by_hand_with_blank_lines_and_lower_case_booleans(
    tmp_path, synthetic_config
):
    """What a person editing the file might do but that is still the grid: accepted."""
    folder = bad_rows(
        tmp_path,
        synthetic_config,
        lambda x: [x[0], ""] + [r.replace("True", "true") for r in x[1:]],
    )
    assert run_report(folder)["trials"] == 72


# ----------------------------------------------------------------------------- (b) end to end


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    config = load_config(
        "paper.toml",
        TINY
        + [
            "trials.layouts=1",
            "trials.starts=2",
            "trials.seeds=1",
            "trials.max_actions=10",
            "trials.chunk_size=2",
        ],
    )
    assert config.trials.methods == ("NOSAL", "PRIOR")
    out = tmp_path_factory.mktemp("tiny_run")
    run_experiment(config, out, progress=False)
    return out


def test_report_of_a_real_run(tiny_run):
    rep = run_report(tiny_run, "--bootstrap", "300")
    assert rep["trials"] == rep["expected_trials"] == 4
    name = target_names(load_config(tiny_run / "config.toml"))[0]
    check_against_csv(rep, tiny_run / "trials.csv", {"all targets": None, name: 0})
    assert (tiny_run / "report.md").read_text().startswith(f"# Search report: {tiny_run}")
