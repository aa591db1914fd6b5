"""Miniatures of the two experiment configs, end to end on CPU: run, report, and the report's
numbers against a direct computation from trials.csv."""

from __future__ import annotations

import pytest

from avs_jax.config import load_config
from avs_jax.experiments import expected_trials, run_experiment
from avs_jax.world.families import target_names

from .test_report import check_against_csv, run_report

SMALL = [
    "camera.width=40",
    "camera.height=30",
    "detection.min_target_pixels=2",
    "planner.restarts=4",
    "planner.iterations=20",
    "planner.seed_plans=64",
    "planner.seed_turns=4",
    "trials.seeds=1",
    "trials.max_actions=6",
]
MINIATURES = {
    "exp1_office.toml": SMALL
    + [
        "trials.layouts=1",
        "trials.targets=2",
        "trials.starts=1",
        "trials.chunk_size=2",
        "trials.methods=['NOSAL', 'PRIOR']",  # one compile: the attention runs in test_attention
    ],
    "exp2_disaster.toml": SMALL
    + ["trials.starts=2", "trials.chunk_size=2", "trials.methods=['NOSAL', 'TD']"],
}


def test_experiment_configs_are_the_papers():
    one = load_config("exp1_office.toml")
    assert one.scene.family == "office"
    assert (one.trials.layouts, one.trials.targets, one.trials.starts) == (3, 3, 3)
    assert one.trials.methods == ("NOSAL", "BU", "TD", "BU+TD", "BU+BU*TD", "PRIOR")
    assert (one.planner.horizon, one.planner.execute) == (3, 2)
    assert one.belief.prior_sigma_m == 3.5
    assert expected_trials(one) == 27 * 6
    assert expected_trials(load_config("exp1_office.toml", ["trials.seeds=40"])) == 1080 * 6
    varied = load_config("exp1_office_layouts.toml")
    assert (varied.trials.layouts, varied.trials.seeds) == (30, 4)
    assert expected_trials(varied) == 1080 * 6 and varied.scene == one.scene
    varied_cpu = load_config("exp1_office_layouts_cpu.toml")  # one start and seed per layout
    assert varied_cpu.scene == one.scene and varied_cpu.trials.layouts == 30
    assert expected_trials(varied_cpu) == 90 * 6 and varied_cpu.camera.width == 64
    two = load_config("exp2_disaster.toml")
    assert two.scene.family == "disaster" and two.trials.starts == 7
    assert two.trials.methods == ("NOSAL", "BU", "TD", "BU+TD", "BU+BU*TD")
    assert (two.planner.horizon, two.planner.execute) == (3, 2)
    for full, cpu in ((one, "exp1_office_cpu.toml"), (two, "exp2_disaster_cpu.toml")):
        small = load_config(cpu)  # same grid and methods, a smaller camera and planner
        assert small.scene == full.scene and small.belief == full.belief
        assert small.trials.methods == full.trials.methods
        assert expected_trials(small) == expected_trials(full)
        assert (small.camera.width, small.trials.max_actions) == (64, 100)


@pytest.mark.parametrize("name", sorted(MINIATURES))
def test_miniature_runs_and_reports(tmp_path, name):
    config = load_config(name, MINIATURES[name])
    rows = run_experiment(config, tmp_path, progress=False)
    assert len(rows) == expected_trials(config)
    assert all(r["error"] == 0 for r in rows)
    rep = run_report(tmp_path, "--bootstrap", "200")
    assert rep["trials"] == rep["expected_trials"] == len(rows)
    names = target_names(config)
    scopes = {"all targets": None}
    if len(names) > 1:
        scopes.update({n: t for t, n in enumerate(names)})
    check_against_csv(rep, tmp_path / "trials.csv", scopes)
