"""Bad input to every ``avs-jax`` command: exit status 2, one ``avs-jax COMMAND: error: ...``
line on stderr, nothing on stdout and nothing written, before anything is compiled."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from avs_jax import cli, command_errors, experiments
from avs_jax.config import MAX_SEED, MAX_TRIALS, ConfigError, dump_toml, load_config
from avs_jax.experiments import rows_to_csv

ROOT = Path(__file__).resolve().parents[1]

CYLINDER = (
    "<mujoco><worldbody><geom name='floor' type='plane' size='10 10 .1'/>"
    "<geom name='pillar' type='cylinder' size='.2 1' pos='3 3 1'/></worldbody></mujoco>"
)


@pytest.fixture
def workdir(tmp_path, monkeypatch):
    """An empty working folder (the default ``runs/`` would appear in it)."""
    work = tmp_path / "work"
    work.mkdir()
    monkeypatch.chdir(work)
    return work


def files_in(folder: Path) -> set[Path]:
    return {p.relative_to(folder) for p in folder.rglob("*")}


def fails(capsys, argv: list[str], command: str | None = None) -> str:
    """Run ``avs-jax argv`` in this process; check exit 2, one error line on stderr, nothing on
    stdout and nothing written in the working folder; return the message after the prefix."""
    before = files_in(Path.cwd())
    assert cli.main(argv) == 2
    out, err = capsys.readouterr()
    assert out == ""
    lines = err.splitlines()
    assert len(lines) == 1, err
    prefix = f"avs-jax {command or argv[0]}: error: "
    assert lines[0].startswith(prefix), lines[0]
    assert files_in(Path.cwd()) == before
    message = lines[0][len(prefix) :]
    assert not message.startswith(f"{command or argv[0]}:")  # no doubled prefix
    return message


def run_args(*overrides: str, out: str = "out") -> list[str]:
    return ["run", "smoke.toml", *(x for o in overrides for x in ("--set", o)), "--out", out]


# ----------------------------------------------------------------------------- the cases


def test_a_huge_trial_grid_is_refused_with_its_size(workdir, capsys):
    msg = fails(capsys, run_args("trials.layouts=100000000"))
    assert "would hold 800,000,000 trials" in msg and f"at most {MAX_TRIALS:,}" in msg
    assert not (workdir / "out").exists()


def test_trial_grid_refuses_a_config_built_past_validation():
    import dataclasses

    config = load_config("smoke.toml")
    big = dataclasses.replace(config, trials=dataclasses.replace(config.trials, layouts=10**9))
    with pytest.raises(experiments.ConfigError, match="would hold 8,000,000,000 trials"):
        experiments.trial_grid(big)


@pytest.mark.parametrize("command", ["run", "config"])
def test_a_config_path_with_a_folder_must_exist(workdir, capsys, command):
    msg = fails(capsys, [command, "/nowhere/smoke.toml"])
    assert msg.startswith("config file '/nowhere/smoke.toml' not found")
    assert "give its bare name 'smoke.toml'" in msg


def test_a_config_path_that_is_a_folder(workdir, capsys):
    (workdir / "configs").mkdir()
    assert fails(capsys, ["run", "configs"]) == "config file 'configs' is a folder, not a file"
    assert "is a folder, not a file" in fails(capsys, ["config", str(ROOT / "configs")])


def test_a_scene_path_with_a_folder_must_exist(workdir, capsys):
    msg = fails(capsys, run_args("scene.scene_file=/home/me/typo/room.xml"))
    assert msg.startswith("scene.scene_file = '/home/me/typo/room.xml': scene file not found")
    msg = fails(capsys, ["config", "smoke.toml", "--set", "scene.robot_file=typo/robot.xml"])
    assert msg.startswith("scene.robot_file = 'typo/robot.xml': scene file not found")


def test_bare_names_mean_the_working_folder_then_the_shipped_files(workdir, capsys):
    assert cli.main(["config", "smoke.toml"]) == 0
    out = capsys.readouterr().out
    assert f"# config: {ROOT / 'configs' / 'smoke.toml'}\n" in out
    assert f"# base: {ROOT / 'configs' / 'paper.toml'}\n" in out
    assert f"# scene file: {ROOT / 'scenes' / 'room.xml'}\n" in out
    mine = workdir / "smoke.toml"
    mine.write_text('base = "paper.toml"\n[trials]\nlayouts = 5\n')
    assert cli.main(["config", "smoke.toml"]) == 0
    out = capsys.readouterr().out
    assert f"# config: {mine}\n" in out and "layouts = 5\n" in out
    assert f"# base: {ROOT / 'configs' / 'paper.toml'}\n" in out  # no paper.toml beside it


def test_resume_of_a_folder_that_does_not_exist(workdir, capsys):
    msg = fails(capsys, [*run_args(out="gone"), "--resume"])
    assert msg == "--resume: gone does not exist; there is nothing to resume"
    (workdir / "empty").mkdir()
    msg = fails(capsys, [*run_args(out="empty"), "--resume"])
    assert msg == "--resume: empty holds no run (no config.toml); there is nothing to resume"


def test_base_cycle(workdir, capsys):
    (workdir / "a.toml").write_text('base = "b.toml"\n')
    (workdir / "b.toml").write_text('base = "./a.toml"\n')
    msg = fails(capsys, ["run", "a.toml"])
    a, b = workdir / "a.toml", workdir / "b.toml"
    assert msg == f"config file '{a}': its bases form a cycle: {a} -> {b} -> {a}"
    (workdir / "self.toml").write_text('base = "self.toml"\n')
    assert "its bases form a cycle" in fails(capsys, ["config", "self.toml"])
    (workdir / "num.toml").write_text("base = 3\n")
    assert "base = 3: expected a config file name" in fails(capsys, ["config", "num.toml"])


def test_out_is_an_existing_file(workdir, capsys):
    (workdir / "taken").write_text("x")
    assert fails(capsys, run_args(out="taken")) == "--out taken is a file, not a folder"
    assert (
        fails(capsys, run_args(out="taken/run")) == "--out taken/run: taken is a file, not a folder"
    )


def test_out_in_a_read_only_folder(workdir, capsys, monkeypatch):
    locked = workdir / "locked"
    locked.mkdir()
    real = os.access

    def access(path, mode, *args, **kwargs):
        if os.path.abspath(path) == str(locked):
            return False
        return real(path, mode, *args, **kwargs)

    monkeypatch.setattr(experiments.os, "access", access)
    assert fails(capsys, run_args(out="locked/run")) == "--out locked/run: locked is not writable"
    assert not (locked / "run").exists()


@pytest.mark.skipif(os.name != "posix" or os.geteuid() == 0, reason="root writes anywhere")
def test_out_in_a_read_only_folder_for_real(workdir, capsys):
    locked = workdir / "locked"
    locked.mkdir()
    locked.chmod(0o555)
    try:
        assert "locked is not writable" in fails(capsys, run_args(out="locked/run"))
    finally:
        locked.chmod(0o755)


def test_seeds_beyond_32_bits(workdir, capsys):
    msg = fails(capsys, run_args(f"trials.seed={2**64}"))
    assert msg == f"trials.seed = {2**64} is not allowed: must be <= {MAX_SEED} (32 bits)"
    assert "scene.seed = 4294967296 is not allowed" in fails(
        capsys, run_args("scene.seed=4294967296")
    )
    load_config("smoke.toml", [f"trials.seed={MAX_SEED}"])  # the largest is fine
    for name in ("layout", "start", "seed"):
        msg = fails(capsys, run_args(f"trials.first_{name}={MAX_SEED}", f"trials.{name}s=2"))
        assert msg == (
            f"trials.first_{name} = {MAX_SEED} with trials.{name}s = 2 is not allowed: the "
            f"last {name}, {MAX_SEED + 1}, must be <= {MAX_SEED} (32 bits)"
        )
        assert f"trials.first_{name} = -1 is not allowed" in fails(
            capsys, run_args(f"trials.first_{name}=-1")
        )


def test_a_corrupt_basis_file(workdir, capsys):
    bad = workdir.parent / "basis.npz"
    bad.write_bytes(np.random.default_rng(0).bytes(400))
    msg = fails(capsys, run_args("trials.methods=['BU']", f"attention.basis={bad}"))
    assert msg.startswith(f"attention.basis = '{bad}': basis file '{bad}' is not an .npz")
    assert "pickle" not in msg
    objects = workdir.parent / "objects.npz"
    np.savez(objects, basis=np.array([{"a": 1}], dtype=object))
    msg = fails(capsys, run_args("trials.methods=['BU']", f"attention.basis={objects}"))
    assert "key 'basis' holds Python objects" in msg and "allow_pickle" not in msg


@pytest.mark.parametrize("command", ["report", "compare", "power"])
def test_report_errors_have_one_prefix(workdir, capsys, command):
    assert fails(capsys, [command, "nowhere"]) == "nowhere does not exist"
    (workdir / "empty").mkdir()
    assert fails(capsys, [command, "empty"]) == "empty holds no run (no config.toml)"
    (workdir / "file").write_text("x")
    assert fails(capsys, [command, "file"]) == "file is not a folder"


def test_replay_errors_have_one_prefix(workdir, capsys):
    (workdir / "empty").mkdir()
    msg = fails(capsys, ["replay", "empty", "--trial", "0", "--out", "x.png"])
    assert msg == "empty holds no run (no config.toml)"


def test_a_report_refuses_no_resamples_naming_the_option(workdir, capsys):
    (workdir / "empty").mkdir()
    msg = fails(capsys, ["report", "empty", "--permutations", "0"])
    assert msg == "--permutations = 0: must be >= 1 (resamples drawn)"


def test_a_report_without_matplotlib_writes_the_tables(tmp_path, monkeypatch, capsys):
    config = load_config("paper.toml", ["trials.layouts=1", "trials.starts=2"])
    run = tmp_path / "run"
    run.mkdir()
    (run / "config.toml").write_text(dump_toml(config))
    rows = [
        {f: 0 for f in experiments.CSV_FIELDS}
        | {"trial_id": t.trial_id, "method": t.method, "start": t.start, "found": True}
        | {"actions": 3 + t.trial_id, "sim_time_s": 1.5 * t.trial_id, "found_at": "1"}
        for t in experiments.trial_grid(config)
    ]
    (run / "trials.csv").write_text(rows_to_csv(rows))
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    assert cli.main(["report", str(run), "--bootstrap", "50"]) == 0
    out, err = capsys.readouterr()
    assert out == (run / "report.md").read_text() and "| PRIOR |" in out
    notes = [line for line in err.splitlines() if "note" in line]
    assert len(notes) == 1 and "'plots' extra" in notes[0] and "matplotlib" in notes[0]
    assert (run / "report.csv").is_file() and (run / "report.json").is_file()
    assert not (run / "figures").exists()


def test_the_banner_follows_validation_and_the_run_says_which_files(workdir, capsys, monkeypatch):
    """A run that passes every check announces itself and saves which files it read (the
    search itself replaced by a stub: this is about the command, not the search)."""
    calls = []

    def fake_run_trials(
        self, trials, pad_to=None, on_cycle=None, mesh=None, trace=None, checkpoint=None
    ):
        calls.append(len(trials))
        return [
            {f: getattr(t, f) for f in experiments.ID_FIELDS}
            | {f: 0 for f in experiments.RECORD_FIELDS}
            | {"found": False, "truncated": True, "found_at": "-1"}
            for t in trials
        ]

    monkeypatch.setattr(experiments.Runner, "__init__", lambda self, config: None)
    monkeypatch.setattr(experiments.Runner, "run_trials", fake_run_trials)
    argv = run_args("trials.seeds=1", out="ok") + ["--quiet"]
    assert cli.main(argv) == 0
    err = capsys.readouterr().err.splitlines()
    assert err[0].startswith("avs-jax run: 8 trials on 1 ") and err[0].endswith("-> ok")
    assert err[1] == (
        f"avs-jax run: config {ROOT / 'configs' / 'smoke.toml'}; "
        f"base {ROOT / 'configs' / 'paper.toml'}; scene file {ROOT / 'scenes' / 'room.xml'}; "
        f"robot file {ROOT / 'scenes' / 'robot.xml'}"
    )
    saved = (workdir / "ok" / "config.toml").read_text()
    assert saved.startswith(dump_toml(load_config("smoke.toml", ["trials.seeds=1"])))
    assert f"#   config: {ROOT / 'configs' / 'smoke.toml'}\n" in saved
    assert "#   overrides: --set trials.seeds=1\n" in saved
    assert f"#   scene file: {ROOT / 'scenes' / 'room.xml'}\n" in saved
    assert load_config(workdir / "ok" / "config.toml") == load_config(
        "smoke.toml", ["trials.seeds=1"]
    )
    assert sum(calls) == 8
    # the comments do not stop a resume of the same config (or let another config in)
    assert cli.main([*argv, "--resume"]) == 0
    capsys.readouterr()
    msg = fails(capsys, [*run_args("trials.seeds=1", "sensor.sigma=0.5", out="ok"), "--resume"])
    assert "was made with another config" in msg


# ----------------------------------------------------------------------------- cases that pass


def _cylinder(folder: Path) -> str:
    (folder / "cyl.xml").write_text(CYLINDER)
    return f"scene.scene_file={folder / 'cyl.xml'}"


def _bad_toml(folder: Path) -> str:
    (folder / "bad.toml").write_text("[grid\nsize_m = 3\n")
    return str(folder / "bad.toml")


def _bad_mjcf(folder: Path) -> str:
    (folder / "bad.xml").write_text("<mujoco><worldbody><geom type='bx'/></worldbody></mujoco>")
    return f"scene.scene_file={folder / 'bad.xml'}"


PASSING = [
    # (argv after "run smoke.toml" or a callable giving the config path, message fragment)
    (["--set", "sensor.sigmaa=1"], "unknown config key 'sensor.sigmaa'"),
    (["--set", "sensr.sigma=1"], "unknown config section 'sensr'"),
    (["--set", "sensor.sigma=nan"], "sensor.sigma = nan is not allowed: must be a finite number"),
    (["--set", "sensor.p_dmax=1.5"], "sensor.p_dmax = 1.5 is not allowed: must be <= 1.0"),
    (["--set", "grid.size_m=0"], "grid.size_m = 0.0 is not allowed: must be > 0.0"),
    (["--set", "camera.width=0"], "camera.width = 0 is not allowed: must be >= 4"),
    (["--set", "trials.layouts=0"], "trials.layouts = 0 is not allowed: must be >= 1"),
    (["--set", "trials.chunk_size=0"], "trials.chunk_size = 0 is not allowed: must be >= 1"),
    (["--set", "trials.chunk_size=100000000"], "trials.chunk_size = 100000000 is not allowed"),
    (["--set", "camera.width='wide'"], "camera.width = 'wide': expected an integer"),
    (["--set", "sensor.sigma=1" + "0" * 400], "is not allowed: too large"),
    (["--set", "trials.methods=['NOSAL','FOO']"], "trials.methods contains 'FOO'"),
    (["--set", "trials.methods=['PRIOR','PRIOR']"], "lists 'PRIOR' twice"),
    (["--set", "planner.execute=9"], "planner.execute = 9 must be <= planner.horizon"),
    (["--set", "sensor.sigma"], "override 'sensor.sigma' must look like section.key=value"),
    (["--set", "sigma=1"], "override key 'sigma' must look like section.key"),
    (["--set", "trials.targets=9", "--set", "scene.family=office"], "the office family has 3"),
    (["--set", "scene.scene_file=nope.xml"], "scene.scene_file = 'nope.xml': scene file not found"),
    (_cylinder, "geom 'pillar' is a cylinder"),
    (_bad_mjcf, "malformed MJCF"),
    (
        ["--set", "trials.methods=['BU']", "--set", "attention.basis=nope.npz"],
        "attention.basis = 'nope.npz': basis file nope.npz not found",
    ),
    (
        ["--set", "trials.methods=['BU']", "--set", "camera.width=16"],
        "camera.width = 16 is smaller than the AIM basis filters (21 x 21)",
    ),
    (["--devices", "0"], "--devices = 0 is not allowed: must be in 1.."),
    (["--process-index", "0"], "--process-index and --process-count go together"),
    (["--process-index", "3", "--process-count", "2"], "--process-index = 3 is not allowed"),
]


@pytest.mark.parametrize("extra, fragment", PASSING, ids=[p[1][:40] for p in PASSING])
def test_bad_run_input(workdir, capsys, extra, fragment):
    if callable(extra):
        extra = ["--set", extra(workdir.parent)]
    assert fragment in fails(capsys, ["run", "smoke.toml", *extra])
    assert not (workdir / "runs").exists()


def test_bad_config_files(workdir, capsys):
    assert "is not valid TOML" in fails(capsys, ["run", _bad_toml(workdir.parent)])
    assert fails(capsys, ["config", "nope.toml"]).startswith("config file 'nope.toml' not found")
    (workdir.parent / "latin.toml").write_bytes(b"# caf\xe9\n")
    assert "is not UTF-8 text" in fails(capsys, ["config", str(workdir.parent / "latin.toml")])


def test_the_command_line_entry_point_is_quiet(tmp_path):
    """In a fresh interpreter: no Warp import noise on stdout for help or errors, and a bad
    input ends with one error line and exit 2."""
    env = {**os.environ, "JAX_PLATFORMS": "cpu"}

    def avs_jax(*argv: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [sys.executable, "-m", "avs_jax", *argv],
            capture_output=True,
            text=True,
            cwd=tmp_path,
            env=env,
            timeout=300,
        )

    for command in sorted(cli.SUBCOMMANDS):
        helped = avs_jax(command, "--help")
        assert helped.returncode == 0 and helped.stdout.startswith(f"usage: avs-jax {command}")
        assert "Failed to import" not in helped.stdout + helped.stderr
        assert ":data:" not in helped.stdout and "``" not in helped.stdout
    top = avs_jax("--help")
    assert top.returncode == 0 and ":data:" not in top.stdout and "``" not in top.stdout
    bad = avs_jax("run", "smoke.toml", "--set", "trials.layouts=100000000", "--out", "x")
    assert bad.returncode == 2 and bad.stdout == ""
    assert bad.stderr.splitlines() == [
        "avs-jax run: error: the trial grid would hold 800,000,000 trials (layouts 100000000 "
        "x targets 1 x starts 2 x methods 2 x seeds 2); allowed: at most 1,000,000"
    ]
    assert list(tmp_path.iterdir()) == []


def test_import_mjx_quietly_keeps_other_lines(tmp_path, monkeypatch, capsys):
    """Only the two Warp lines are dropped; anything else printed during the import stays."""
    (tmp_path / "noisy_module.py").write_text(
        "print('Failed to import warp: No module named warp')\n"
        "print('something else')\n"
        "print('Failed to import mujoco_warp:', ImportError('no warp'))\n"
        "print('Failed to import numpy, says a line that is not Warp noise')\n"
    )
    monkeypatch.syspath_prepend(str(tmp_path))
    cli.import_mjx_quietly("noisy_module")
    assert "noisy_module" in sys.modules
    monkeypatch.delitem(sys.modules, "noisy_module")
    assert capsys.readouterr().out == (
        "something else\nFailed to import numpy, says a line that is not Warp noise\n"
    )


def test_error_line():
    error_line = command_errors.error_line
    assert error_line("report", ValueError("report: x\n  y")) == "avs-jax report: error: x y"
    err = FileNotFoundError(2, "No such file or directory", "a/b")
    assert error_line("run", err) == "avs-jax run: error: a/b: No such file or directory"


def test_print_result_prints_the_rendered_result_or_one_error_line(capsys):
    render = lambda result: f"<{result}>"  # noqa: E731
    assert command_errors.print_result("compare", lambda: 7, render) == 0
    assert capsys.readouterr() == ("<7>", "")

    def bad_input():
        raise ConfigError("compare: trials.seeds = -1:\n must be >= 1")

    assert command_errors.print_result("compare", bad_input, render) == 2
    out, err = capsys.readouterr()
    assert out == ""
    assert err == "avs-jax compare: error: trials.seeds = -1: must be >= 1\n"

    def missing_file():
        raise FileNotFoundError(2, "No such file or directory", "runs/x")

    assert command_errors.print_result("power", missing_file, render) == 2
    assert capsys.readouterr().err == "avs-jax power: error: runs/x: No such file or directory\n"

    def a_bug():
        raise KeyError("not the input's fault")

    with pytest.raises(KeyError):  # only the input's errors become an exit status
        command_errors.print_result("compare", a_bug, render)


def test_a_grid_other_than_the_worlds_size_is_refused(workdir, capsys):
    msg = fails(capsys, run_args("grid.size_m=30"))
    assert msg.startswith("grid.size_m = 30.0:") and "allowed: 20" in msg


@pytest.mark.parametrize(
    "override, field",
    [
        ("nav.cell_m=0.3", "grid.size_m / nav.cell_m"),
        ("nav.cost_radius_m=0.3", "nav.cost_radius_m"),
        ("nav.lookahead_m=0.01", "nav.lookahead_m"),
        ("nav.beams=2", "nav.beams"),
        ("nav.low_height_m=0.3", "nav.low_height_m = 0.3 must be 0 (no second plane) or <"),
        ("nav.low_height_m=-0.1", "nav.low_height_m = -0.1 is not allowed"),
        ("planner.heuristic_distance=manhattan", "planner.heuristic_distance"),
    ],
)
def test_bad_navigation_values_are_refused(workdir, capsys, override, field):
    assert fails(capsys, run_args(override)).startswith(field)


@pytest.mark.parametrize(
    "overrides, says",
    [
        (["nav.enabled=false"], "nav.enabled = false is not allowed"),
        (["planner.step_max_m=7"], "planner.horizon x planner.step_max_m = 21 m must be <="),
    ],
)
def test_an_occlusion_aware_planner_needs_the_map_and_a_reach_within_it(
    workdir, capsys, overrides, says
):
    msg = fails(capsys, run_args("planner.occlusion_aware=true", *overrides))
    assert msg.startswith("planner.") and says in msg


def test_a_reachability_aware_planner_needs_the_map(workdir, capsys):
    msg = fails(capsys, run_args("planner.reachability_aware=true", "nav.enabled=false"))
    assert msg.startswith("planner.reachability_aware") and "nav.enabled = false" in msg


@pytest.mark.parametrize(
    ("argv", "command", "expected"),
    [
        (["ica", "show", "--out", "b.png", "--basis", "none.npz"], "ica", "basis file 'none.npz'"),
        (["scene", "stats", "nosuch"], "scene", "FAMILY 'nosuch': unknown"),
        (["scene", "show", "office", "--out", "x.txt"], "scene", "--out 'x.txt': not a .png file"),
        (["bench", "step", "smoke.toml", "--worlds", "0"], "bench step", "--worlds = 0"),
        (["bench", "planner-study", "--restarts", "0"], "bench planner-study", "--restarts"),
    ],
)
def test_the_subcommands_with_their_own_main_give_the_same_error_line(
    workdir, capsys, argv, command, expected
):
    assert fails(capsys, argv, command=command).startswith(expected)
