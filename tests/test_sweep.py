"""``avs-jax sweep``: the variants of a config, their checks, and a tiny sweep end to end."""

from __future__ import annotations

import csv
import re

import numpy as np
import pytest

from avs_jax import sweep
from avs_jax.cli import main as cli_main
from avs_jax.config import ConfigError, load_config
from avs_jax.experiments import read_csv

from .conftest import TINY


def test_the_horizon_study_has_every_plan_and_execute_pair_with_execute_at_most_plan():
    runs, skipped = sweep.variants("exp0_horizon.toml", [])
    pairs = [(v.config.planner.horizon, v.config.planner.execute) for v in runs]
    assert pairs == [(n, e) for n in (2, 3, 4) for e in range(1, n + 1)]
    assert [v.name for v in runs][:2] == ["horizon=2_execute=1", "horizon=2_execute=2"]
    assert [name for name, _ in skipped] == [
        "horizon=2_execute=3",
        "horizon=2_execute=4",
        "horizon=3_execute=4",
    ]
    assert all("must be <= planner.horizon" in reason for _, reason in skipped)
    for v in runs:  # each variant is a plain run of the base config with its two values
        assert v.config.sweep.vary == ()
        assert v.config.trials == load_config("exp0_horizon.toml").trials
        assert v.config.trials.starts == 1 and v.config.scene.family == "office"


def test_the_cpu_horizon_study_is_the_same_sweep_with_the_cpu_camera_and_planner():
    full, _ = sweep.variants("exp0_horizon.toml", [])
    cpu, _ = sweep.variants("exp0_horizon_cpu.toml", [])
    assert [v.name for v in cpu] == [v.name for v in full]
    small = load_config("exp1_office_cpu.toml")
    for v in cpu:
        assert (v.config.camera, v.config.detection) == (small.camera, small.detection)
        assert v.config.planner.restarts == small.planner.restarts
        assert v.config.trials.max_actions == small.trials.max_actions


def test_vary_on_the_command_line_replaces_the_configs_entry_of_that_key():
    runs, skipped = sweep.variants(
        "exp0_horizon.toml", [], ["planner.horizon=[3, 4]", "planner.execute=[3]"]
    )
    assert [(v.config.planner.horizon, v.config.planner.execute) for v in runs] == [(3, 3), (4, 3)]
    assert skipped == []
    with pytest.raises(ConfigError, match="planner.execute = 4 is accepted by no combination"):
        sweep.variants("exp0_horizon.toml", [], ["planner.horizon=[3]"])


@pytest.mark.parametrize(
    "vary, message",
    [
        ([], "nothing to vary"),
        (["planner.horizonx=[2]"], "unknown key 'planner.horizonx'"),
        (["plan.horizon=[2]"], "unknown section 'plan'"),
        (["sweep.vary=[[]]"], "unknown section 'sweep'"),
        (["planner.horizon=2"], "must be a non-empty list"),
        (["planner.horizon=[]"], "must be a non-empty list"),
        (["planner.horizon=[2]", "planner.horizon=[3]"], "varied twice"),
        (["planner.horizon=[0, 2]"], "planner.horizon = 0 is accepted by no combination"),
        (["sensor.sigma=['a']"], "sensor.sigma = 'a' is accepted by no combination"),
    ],
)
def test_bad_sweeps_are_refused_with_the_entry_and_what_is_allowed(vary, message):
    in_config = ["sweep.vary=[" + ", ".join(f'"{v}"' for v in vary) + "]"]
    for overrides, extra in ((in_config, None), ([], vary)):  # [sweep] vary, then --vary
        if len(set(v.split("=")[0] for v in vary)) < len(vary) and extra is not None:
            continue  # --vary of a key given twice keeps the last
        with pytest.raises(ConfigError, match=re.escape(message)):
            sweep.variants("paper.toml", overrides, extra)


def test_run_refuses_a_sweep_config_and_names_the_command_to_use(capsys):
    assert cli_main(["run", "exp0_horizon.toml", "--out", "/nonexistent/x"]) == 2
    err = capsys.readouterr().err
    assert "avs-jax run: error:" in err and "run it with avs-jax sweep" in err


def test_config_shows_a_sweep_config_with_its_sweep(capsys):
    assert cli_main(["config", "exp0_horizon.toml"]) == 0
    out = capsys.readouterr().out
    assert 'vary = ["planner.horizon=[2, 3, 4]", "planner.execute=[1, 2, 3, 4]"]' in out


SWEPT = TINY + [
    "trials.layouts=1",
    "trials.starts=2",
    "trials.seeds=1",
    "trials.methods=['NOSAL']",
    "trials.max_actions=4",
]


@pytest.fixture(scope="module")
def tiny_sweep(tmp_path_factory):
    """A sweep of a traced value (one compile for both variants), then resumed."""
    out = tmp_path_factory.mktemp("sweep") / "out"
    argv = ["paper.toml", "--out", str(out), "--quiet"]
    argv += [x for s in SWEPT for x in ("--set", s)]
    argv += ["--vary", "planner.heuristic_lambda=[0.5, 0.9]"]
    assert cli_main(["sweep", *argv]) == 0
    first = (out / "sweep.md").read_text()
    assert cli_main(["sweep", *argv, "--resume"]) == 0
    return out, first


def test_each_variant_is_a_run_with_its_value_and_the_table_is_computed_from_its_trials(
    tiny_sweep,
):
    out, _ = tiny_sweep
    names = ["heuristic_lambda=0.5", "heuristic_lambda=0.9"]
    assert sorted(p.name for p in out.iterdir() if p.is_dir()) == names
    table = list(csv.DictReader(open(out / "sweep.csv")))
    assert [r["variant"] for r in table] == names
    for name, lam, row in zip(names, (0.5, 0.9), table):
        assert load_config(out / name / "config.toml").planner.heuristic_lambda == lam
        trials = read_csv(out / name / "trials.csv")
        assert len(trials) == int(row["trials"]) == 2
        actions = np.array([t["actions"] for t in trials], float)
        times = np.array([t["sim_time_s"] for t in trials], float)
        assert float(row["actions_mean"]) == pytest.approx(actions.mean())
        assert float(row["actions_median"]) == pytest.approx(np.median(actions))
        assert float(row["sim_time_std_s"]) == pytest.approx(times.std())
        assert float(row["found_share"]) == pytest.approx(np.mean([t["found"] for t in trials]))


def test_a_resumed_sweep_runs_nothing_again_and_gives_the_same_table(tiny_sweep):
    out, first = tiny_sweep
    assert (out / "sweep.md").read_text() == first
    assert "| heuristic_lambda=0.9 | NOSAL | 2 |" in first


def test_a_sweep_into_a_used_folder_without_resume_is_refused(tiny_sweep):
    out, _ = tiny_sweep
    with pytest.raises(ConfigError, match="is not empty; pass --resume"):
        sweep.main(["paper.toml", "--out", str(out), "--vary", "planner.heuristic_lambda=[0.5]"])


def test_a_run_folder_saved_before_the_sweep_section_still_resumes(tmp_path):
    from avs_jax.config import dump_toml
    from avs_jax.experiments import same_config

    config = load_config("exp1_office.toml")
    old = dump_toml(config).replace("[sweep]\nvary = []\n", "")
    assert "[sweep]" not in old
    (tmp_path / "config.toml").write_text("# resolved by an earlier version\n" + old)
    assert same_config(tmp_path / "config.toml", config)
    assert not same_config(tmp_path / "config.toml", load_config("exp1_office_cpu.toml"))
