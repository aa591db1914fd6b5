"""bench/gpu_methods.sh, bench/gpu_shards.sh, bench/gpu_sweep.sh, bench/gpu_exp1_shards.sh,
bench/gpu_exp1_seeds.sh and bench/gpu_exp1_ablations.sh with stand-ins for `python` and
`nvidia-smi`.

The stand-in `python` writes the run folder that `avs-jax run --out DIR` would (a config, one
chunk, trials.csv) and logs its arguments, so that the scripts' packing, resuming and input
checks run in a second, without a GPU or a search.
"""

from __future__ import annotations

import os
import re
import subprocess
import tarfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
BENCH = ROOT / "bench"

FAKE_PYTHON = """#!/bin/bash
echo "$*" >> "$FAKE_CALLS"
echo "stand-in run: $*"
if [ -n "${FAKE_CACHES:-}" ]; then echo "${AVS_JAX_COMPILE_CACHE:-}" >> "$FAKE_CACHES"; fi
while [ $# -gt 0 ]; do [ "$1" = --out ] && out=$2; shift; done
mkdir -p "$out/chunks"
echo cfg > "$out/config.toml"
echo chunk > "$out/chunks/chunk_00000.csv"
echo trials > "$out/trials.csv"
if [ -n "${FAKE_STATE_BYTES:-}" ]; then
  head -c "$FAKE_STATE_BYTES" /dev/urandom > "$out/chunks/chunk_00001.state.npz"
fi
if [ -n "${FAKE_SLEEP_S:-}" ]; then sleep "$FAKE_SLEEP_S"; fi
"""


@pytest.fixture
def fake_env(tmp_path: Path) -> dict[str, str]:
    """An environment whose PATH puts the stand-ins first; FAKE_CALLS collects the calls."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for name, text in (("python", FAKE_PYTHON), ("nvidia-smi", "#!/bin/sh\necho 'Stand-in GPU'\n")):
        path = bin_dir / name
        path.write_text(text)
        path.chmod(0o755)
    env = dict(os.environ)
    env["PATH"] = f"{bin_dir}{os.pathsep}{env['PATH']}"
    env["FAKE_CALLS"] = str(tmp_path / "calls.txt")
    return env


def _bash(
    script: str, env: dict[str, str], cwd: Path | None = None, args: tuple[str, ...] = ()
) -> subprocess.CompletedProcess:
    """Runs bench/SCRIPT ARGS under ``env`` in ``cwd`` (this process's folder if None)."""
    return subprocess.run(
        ["bash", str(BENCH / script), *args],
        env=env,
        cwd=cwd,
        capture_output=True,
        text=True,
        timeout=60,
    )


def _methods(
    env: dict[str, str], tmp_path: Path, cwd: Path | None = None, **extra: str
) -> subprocess.CompletedProcess:
    env = {
        **env,
        "CONFIG": str(ROOT / "configs" / "smoke.toml"),
        "RUN_PREFIX": str(tmp_path / "runs" / "smoke_"),
        "OUT": str(tmp_path / "out"),
        "METHODS": "NOSAL BU+BU*TD",
        "DEADLINE_S": "100",
        "MIN_S": "10",
        **extra,
    }
    return _bash("gpu_methods.sh", env, cwd)


def test_gpu_methods_packs_one_file_with_every_run_and_log(fake_env, tmp_path):
    result = _methods(fake_env, tmp_path)
    assert result.returncode == 0, result.stderr
    out = sorted(p.name for p in (tmp_path / "out").iterdir())
    assert out == ["smoke_methods.tar.gz"]
    with tarfile.open(tmp_path / "out" / "smoke_methods.tar.gz") as tar:
        names = set(tar.getnames())
    for slug in ("NOSAL", "BUpBUmTD"):
        assert f"smoke_{slug}/config.toml" in names
        assert f"smoke_{slug}/chunks/chunk_00000.csv" in names
        assert f"smoke_{slug}/trials.csv" in names
        assert f"smoke_logs/{slug}/shard0.log" in names
        assert f"smoke_logs/{slug}/shards.txt" in names
    assert not any(name.endswith(".tar.gz") for name in names)
    calls = Path(fake_env["FAKE_CALLS"]).read_text().splitlines()
    assert len(calls) == 2
    assert 'trials.methods=["NOSAL"]' in calls[0]
    assert 'trials.methods=["BU+BU*TD"]' in calls[1]
    assert not any("--resume" in call for call in calls)


def test_gpu_methods_packs_run_folders_given_relative_to_the_working_folder(fake_env, tmp_path):
    result = _methods(fake_env, tmp_path, cwd=tmp_path, RUN_PREFIX="runs/smoke_", OUT="out")
    assert result.returncode == 0, result.stderr
    with tarfile.open(tmp_path / "out" / "smoke_methods.tar.gz") as tar:
        names = set(tar.getnames())
    assert {"smoke_NOSAL/trials.csv", "smoke_BUpBUmTD/trials.csv"} <= names
    assert "smoke_logs/NOSAL/shard0.log" in names


def test_gpu_methods_fails_when_packing_fails(fake_env, tmp_path):
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "smoke_methods.tar.gz").mkdir()
    result = _methods(fake_env, tmp_path, METHODS="TD")
    assert result.returncode == 1
    assert "packing smoke_TD into" in result.stderr
    assert "packed" not in result.stdout


def test_gpu_methods_resumes_a_run_folder_that_holds_a_config(fake_env, tmp_path):
    assert _methods(fake_env, tmp_path, METHODS="TD").returncode == 0
    assert _methods(fake_env, tmp_path, METHODS="TD").returncode == 0
    calls = Path(fake_env["FAKE_CALLS"]).read_text().splitlines()
    assert ["--resume" in call for call in calls] == [False, True]


def test_gpu_methods_skips_a_method_with_too_little_time_left(fake_env, tmp_path):
    result = _methods(fake_env, tmp_path, METHODS="TD", DEADLINE_S="5", MIN_S="10")
    assert result.returncode == 0
    assert "TD: not started" in result.stdout
    assert not (tmp_path / "out" / "smoke_methods.tar.gz").exists()


@pytest.mark.parametrize("name, value", [("DEADLINE_S", "soon"), ("MIN_S", "0")])
def test_gpu_methods_rejects_a_bad_number(fake_env, tmp_path, name, value):
    result = _methods(fake_env, tmp_path, **{name: value})
    assert result.returncode == 2
    assert f"{name} = '{value}'" in result.stderr
    assert not Path(fake_env["FAKE_CALLS"]).exists()


def _shards(
    env: dict[str, str], tmp_path: Path, pack: str, out: str
) -> subprocess.CompletedProcess:
    env = {
        **env,
        "CONFIG": str(ROOT / "configs" / "smoke.toml"),
        "RUN": str(tmp_path / "runs" / "one"),
        "BUDGET_S": "30",
        "PACK": pack,
        "OUT": str(tmp_path / out),
    }
    return _bash("gpu_shards.sh", env)


def test_gpu_shards_packs_its_run_unless_told_not_to(fake_env, tmp_path):
    for pack, out in (("1", "packed"), ("0", "unpacked")):
        result = _shards(fake_env, tmp_path, pack, out)
        assert result.returncode == 0, result.stderr
    assert (tmp_path / "packed" / "one.tar.gz").exists()
    assert not list((tmp_path / "packed").glob("*.checkpoints.tar.part*"))  # none in flight
    assert not list((tmp_path / "unpacked").glob("*.tar.gz"))
    assert "stand-in run: " in (tmp_path / "unpacked" / "shard0.log").read_text()
    # packed, the log is in shards.txt, so that the call returns fewer files
    assert not (tmp_path / "packed" / "shard0.log").exists()
    shards = (tmp_path / "packed" / "shards.txt").read_text()
    assert "== shard 0 log\nstand-in run: " in shards


def test_gpu_shards_packs_checkpoints_apart_in_parts_and_counts_them(fake_env, tmp_path):
    """The chunk in flight's checkpoint (here 20 MB) stays out of the run's tar file and comes
    in parts of at most 15 MiB that join into a tar holding it; shards.txt names the card and
    counts finished and checkpointed chunks apart."""
    env = {**fake_env, "FAKE_STATE_BYTES": str(20_000_000)}
    result = _shards(env, tmp_path, "1", "packed")
    assert result.returncode == 0, result.stderr
    out = tmp_path / "packed"
    with tarfile.open(out / "one.tar.gz") as tar:
        names = set(tar.getnames())
    assert "one/chunks/chunk_00000.csv" in names
    assert not any(n.endswith(".state.npz") for n in names)
    parts = sorted(out.glob("one.checkpoints.tar.part*"))
    assert [p.name for p in parts] == ["one.checkpoints.tar.part00", "one.checkpoints.tar.part01"]
    assert all(p.stat().st_size <= 15 * 2**20 for p in parts)
    joined = tmp_path / "joined.tar"
    joined.write_bytes(b"".join(p.read_bytes() for p in parts))
    with tarfile.open(joined) as tar:
        (member,) = tar.getmembers()
    assert member.name == "one/chunks/chunk_00001.state.npz"
    assert member.size == 20_000_000
    shards = (out / "shards.txt").read_text()
    assert "card: Stand-in GPU" in shards
    assert "shard 0: 1 chunks finished, 1 checkpointed" in shards


def _sweep(env: dict[str, str], tmp_path: Path, **extra: str) -> subprocess.CompletedProcess:
    env = {
        **env,
        "CONFIG": str(ROOT / "configs" / "exp0_horizon_cpu.toml"),
        "RUN": str(tmp_path / "runs" / "horizon"),
        "BUDGET_S": "30",
        "OUT": str(tmp_path / "out"),
        **extra,
    }
    return _bash("gpu_sweep.sh", env, args=("--set", "trials.seeds=1"))


def test_gpu_sweep_packs_the_sweep_and_resumes_it_on_the_next_call(fake_env, tmp_path):
    first = _sweep({**fake_env, "FAKE_STATE_BYTES": "64"}, tmp_path)
    assert first.returncode == 0, first.stderr
    out = tmp_path / "out"
    assert sorted(p.name for p in out.iterdir()) == [
        "horizon.checkpoints.tar.part00",
        "horizon.tar.gz",
        "sweep.txt",
    ]
    with tarfile.open(out / "horizon.tar.gz") as tar:
        names = set(tar.getnames())
    assert "horizon/chunks/chunk_00000.csv" in names
    assert not any(n.endswith(".state.npz") for n in names)
    text = (out / "sweep.txt").read_text()
    assert text.startswith("card: Stand-in GPU\n")
    assert "sweep stopped after" in text and "(exit 0)" in text
    assert "stand-in run: -m avs_jax sweep" in text
    second = _sweep(fake_env, tmp_path)
    assert second.returncode == 0, second.stderr
    calls = Path(fake_env["FAKE_CALLS"]).read_text().splitlines()
    assert ["--resume" in call for call in calls] == [False, True]
    assert all("trials.seeds=1 --set attention.workers=4" in call for call in calls)


def test_gpu_sweep_stopped_at_its_budget_still_packs_what_finished(fake_env, tmp_path):
    result = _sweep({**fake_env, "FAKE_SLEEP_S": "5"}, tmp_path, BUDGET_S="1")
    assert result.returncode == 0, result.stderr
    assert "(exit 124)" in (tmp_path / "out" / "sweep.txt").read_text()
    with tarfile.open(tmp_path / "out" / "horizon.tar.gz") as tar:
        assert "horizon/chunks/chunk_00000.csv" in tar.getnames()


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        ({"BUDGET_S": "soon"}, "BUDGET_S = 'soon'"),
        ({"WORKERS": "0"}, "WORKERS = '0'"),
        ({"CONFIG": "no_such.toml"}, "CONFIG = 'no_such.toml': no such file"),
    ],
)
def test_gpu_sweep_rejects_bad_input_before_running(fake_env, tmp_path, extra, message):
    result = _sweep(fake_env, tmp_path, **extra)
    assert result.returncode == 2
    assert message in result.stderr
    assert not Path(fake_env["FAKE_CALLS"]).exists()


def test_gpu_shards_rejects_a_pack_that_is_not_0_or_1(fake_env, tmp_path):
    result = _shards(fake_env, tmp_path, "no", "out")
    assert result.returncode == 2
    assert "PACK = 'no': must be 0 (no packing) or 1" in result.stderr
    assert not Path(fake_env["FAKE_CALLS"]).exists()


@pytest.mark.parametrize(
    "script, name, value",
    [
        ("gpu_shards.sh", "P", "two"),
        ("gpu_shards.sh", "WORKERS", "0"),
        ("gpu_shards.sh", "BUDGET_S", "-5"),
        ("gpu_exp1_shards.sh", "SEEDS", "1.5"),
    ],
)
def test_the_shard_scripts_reject_a_bad_number_before_running(
    fake_env, tmp_path, script, name, value
):
    env = {**fake_env, "CONFIG": str(ROOT / "configs" / "smoke.toml"), "OUT": str(tmp_path)}
    env.update(RUN=str(tmp_path / "runs" / "one"), **{name: value})
    result = _bash(script, env)
    assert result.returncode == 2
    assert result.stderr.strip() == f"{script}: {name} = '{value}': must be an integer >= 1"
    assert not Path(fake_env["FAKE_CALLS"]).exists()


def test_gpu_exp1_shards_passes_its_arguments_to_the_run(fake_env, tmp_path):
    env = {**fake_env, "RUN": str(tmp_path / "runs" / "turned"), "OUT": str(tmp_path / "out")}
    env.update(P="1", SEEDS="3", BUDGET_S="30", AVS_JAX_COMPILE_CACHE=str(tmp_path / "cache"))
    result = _bash("gpu_exp1_shards.sh", env, args=("--set", "trials.start_turn_deg=180"))
    assert result.returncode == 0, result.stderr
    (call,) = Path(fake_env["FAKE_CALLS"]).read_text().splitlines()
    assert "configs/exp1_office.toml" in call
    assert "--set trials.seeds=3" in call
    assert "--set trials.start_turn_deg=180" in call
    assert (tmp_path / "out" / "turned.tar.gz").exists()


def _seeds(env: dict[str, str], tmp_path: Path, **extra: str) -> subprocess.CompletedProcess:
    env = {
        **env,
        "ROOT": str(tmp_path / "runs"),
        "OUT": str(tmp_path / "out"),
        "FIRST": "12",
        "LAST": "15",
        "BUDGET_S": "100",
        "AVS_JAX_COMPILE_CACHE": str(tmp_path / "cache"),
        **extra,
    }
    return _bash("gpu_exp1_seeds.sh", env)


def _calls(fake_env: dict[str, str]) -> list[str]:
    calls = Path(fake_env["FAKE_CALLS"])
    return calls.read_text().splitlines() if calls.exists() else []


def _first_seeds(fake_env: dict[str, str]) -> list[str]:
    return [
        next(w for w in line.split() if w.startswith("trials.first_seed="))
        for line in _calls(fake_env)
    ]


def test_gpu_exp1_seeds_stops_after_a_pair_left_unfinished(fake_env, tmp_path):
    """The stand-in run leaves one chunk of the pair's 12, as a run cut at its budget would:
    the next pair is not begun."""
    result = _seeds(fake_env, tmp_path)
    assert result.returncode == 0, result.stderr
    assert _first_seeds(fake_env) == ["trials.first_seed=12"] * 4  # four shards
    assert "seeds 12 and 13: 1 of 12 chunks after this call; stopping" in result.stdout
    assert (tmp_path / "out" / "s12" / "exp1_turn_s12_13.tar.gz").exists()
    assert not (tmp_path / "out" / "s14").exists()


def test_gpu_exp1_seeds_skips_finished_pairs_and_goes_on_to_the_next(fake_env, tmp_path):
    done = tmp_path / "runs" / "exp1_turn_s12_13" / "shard-0-of-4" / "chunks"
    done.mkdir(parents=True)
    (done / "chunk_00000.csv").write_text("chunk\n")
    result = _seeds(fake_env, tmp_path, CHUNKS="1", LAST="17")
    assert result.returncode == 0, result.stderr
    assert "seeds 12 and 13: finished" in result.stdout
    assert _first_seeds(fake_env) == ["trials.first_seed=14"] * 4 + ["trials.first_seed=16"] * 4
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["s14", "s16"]


def test_gpu_exp1_seeds_passes_a_chunk_size_and_counts_a_pair_s_chunks_at_it(fake_env, tmp_path):
    result = _seeds(fake_env, tmp_path, CHUNK_SIZE="54", P="2")
    assert result.returncode == 0, result.stderr
    calls = Path(fake_env["FAKE_CALLS"]).read_text().splitlines()
    assert len(calls) == 2  # P = 2 shards
    assert all("trials.chunk_size=54" in c and "trials.first_seed=12" in c for c in calls)
    assert "seeds 12 and 13: 1 of 6 chunks after this call; stopping" in result.stdout
    unset = _seeds(fake_env, tmp_path / "plain")
    assert "trials.chunk_size" not in Path(fake_env["FAKE_CALLS"]).read_text().splitlines()[-1]
    assert "1 of 12 chunks" in unset.stdout


def test_gpu_exp1_seeds_refuses_to_resume_a_pair_with_another_process_count(fake_env, tmp_path):
    (tmp_path / "runs" / "exp1_turn_s12_13" / "shard-0-of-4").mkdir(parents=True)
    result = _seeds(fake_env, tmp_path, P="2")
    assert result.returncode == 2
    assert "P = 2, but " in result.stderr and "was begun with P = 4" in result.stderr
    alone = tmp_path / "runs" / "exp1_turn_s14_15"  # one process: the run folder itself
    alone.mkdir()
    (alone / "config.toml").write_text("cfg\n")
    result = _seeds(fake_env, tmp_path, FIRST="14", LAST="15")
    assert result.returncode == 2
    assert "P = 4, but " in result.stderr and "was begun with P = 1" in result.stderr
    assert not Path(fake_env["FAKE_CALLS"]).exists()


def test_gpu_exp1_seeds_begins_no_pair_with_too_little_time_left(fake_env, tmp_path):
    result = _seeds(fake_env, tmp_path, BUDGET_S="30", MIN_S="60")
    assert result.returncode == 0, result.stderr
    # The script counts from its own start, so a loaded machine may have let a second pass.
    left = re.search(r"seeds 12 and 13: not begun, (\d+) s left \(MIN_S = 60\)", result.stdout)
    assert left is not None, result.stdout
    assert 0 < int(left.group(1)) <= 30
    assert _first_seeds(fake_env) == []


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        ({"FIRST": "-2"}, "FIRST = '-2', LAST = '15': FIRST must be a whole number"),
        ({"FIRST": "15"}, "LAST >= FIRST + 1 (pairs of seeds)"),
        ({"BUDGET_S": "0"}, "gpu_exp1_seeds.sh: BUDGET_S = '0': must be an integer >= 1"),
        ({"CHUNKS": "x"}, "gpu_exp1_seeds.sh: CHUNKS = 'x': must be an integer >= 1"),
        ({"CHUNK_SIZE": "0"}, "gpu_exp1_seeds.sh: CHUNK_SIZE = '0': must be an integer >= 1"),
    ],
)
def test_gpu_exp1_seeds_rejects_bad_input_before_running(fake_env, tmp_path, extra, message):
    result = _seeds(fake_env, tmp_path, **extra)
    assert result.returncode == 2
    assert message in result.stderr
    assert not Path(fake_env["FAKE_CALLS"]).exists()


def _ablations(env: dict[str, str], tmp_path: Path, **extra: str) -> subprocess.CompletedProcess:
    env = {
        **env,
        "ROOT": str(tmp_path / "runs"),
        "OUT": str(tmp_path / "out"),
        "BUDGET_S": "100",
        "AVS_JAX_COMPILE_CACHE": str(tmp_path / "cache"),
        **extra,
    }
    return _bash("gpu_exp1_ablations.sh", env)


def test_gpu_exp1_ablations_runs_each_switch_in_its_own_folder(fake_env, tmp_path):
    """CHUNKS = 1 (one seed in one chunk of 27) lets the stand-in finish each run, so all four
    run in order, each with its switch, TD only, and each packs into a folder of its own."""
    result = _ablations(fake_env, tmp_path, SEEDS="1", CHUNK_SIZE="27", P="1")
    assert result.returncode == 0, result.stderr
    calls = _calls(fake_env)
    assert len(calls) == 4
    switches = [
        "--set sensor.range_cutoff=false",
        "--set belief.occlusion_aware=true --set planner.occlusion_aware=true",
        '--set planner.heuristic_distance="geodesic"',
        "--set sensor.angle_peak_one=true",
    ]
    for call, switch, name in zip(calls, switches, ["nocutoff", "occlusion", "geodesic", "peak1"]):
        assert switch in call
        assert f"--out {tmp_path / 'runs' / ('exp1_abl_' + name)} " in call
        assert '--set trials.methods=["TD"]' in call and "--set trials.seeds=1" in call
        assert "--set trials.start_turn_deg=180" in call and "trials.chunk_size=27" in call
        assert (tmp_path / "out" / name / f"exp1_abl_{name}.tar.gz").exists()
    assert sum("range_cutoff" in c for c in calls) == 1  # each switch in its own run only
    again = _ablations(fake_env, tmp_path, SEEDS="1", CHUNK_SIZE="27", P="1")
    assert "nocutoff: finished" in again.stdout and "peak1: finished" in again.stdout
    assert len(_calls(fake_env)) == 4


def test_gpu_exp1_ablations_names_the_folders_of_other_methods(fake_env, tmp_path):
    """A run of NOSAL and BU+BU*TD gets folders of its own beside TD's finished one, which it
    neither resumes nor counts as its own."""
    done = tmp_path / "runs" / "exp1_abl_nocutoff" / "shard-0-of-1" / "chunks"
    done.mkdir(parents=True)
    (done / "chunk_00000.csv").write_text("trial_id\n")
    methods = '["NOSAL","BU+BU*TD"]'
    extra = {"SEEDS": "1", "CHUNK_SIZE": "27", "P": "1", "ABLATIONS": "nocutoff"}
    result = _ablations(fake_env, tmp_path, METHODS=methods, **extra)
    assert result.returncode == 0, result.stderr
    assert "nocutoff_nosal_bubutd: running" in result.stdout
    (call,) = _calls(fake_env)
    assert f"--out {tmp_path / 'runs' / 'exp1_abl_nocutoff_nosal_bubutd'} " in call
    assert f"--set trials.methods={methods}" in call
    pack = tmp_path / "out" / "nocutoff_nosal_bubutd" / "exp1_abl_nocutoff_nosal_bubutd.tar.gz"
    assert pack.exists()
    assert "nocutoff: finished" in _ablations(fake_env, tmp_path, **extra).stdout  # TD's


def test_gpu_exp1_ablations_stops_after_a_run_left_unfinished(fake_env, tmp_path):
    """TD, 8 seeds in the default chunks of 54: 4 chunks, of which the stand-in's two
    processes leave 1 (both write the same chunk file): peak1 is not begun."""
    result = _ablations(fake_env, tmp_path, SEEDS="8", ABLATIONS="geodesic peak1")
    assert result.returncode == 0, result.stderr
    calls = _calls(fake_env)
    assert len(calls) == 2 and all("heuristic_distance" in c for c in calls)  # P = 2
    assert "geodesic: 1 of 4 chunks after this call; stopping" in result.stdout
    assert not (tmp_path / "out" / "peak1").exists()


@pytest.mark.parametrize(
    ("extra", "message"),
    [
        ({"ABLATIONS": "nocutoff peak"}, "ABLATIONS holds 'peak': each must be one of"),
        ({"METHODS": "TD"}, "METHODS = 'TD': must be a JSON list of method names"),
        ({"METHODS": "[]"}, "METHODS = '[]': must be a JSON list"),
        ({"FIRST_SEED": "-1"}, "FIRST_SEED = '-1': must be a whole number"),
        ({"SEEDS": "0"}, "gpu_exp1_ablations.sh: SEEDS = '0': must be an integer >= 1"),
        ({"CHUNK_SIZE": "x"}, "gpu_exp1_ablations.sh: CHUNK_SIZE = 'x': must be an integer >= 1"),
    ],
)
def test_gpu_exp1_ablations_rejects_bad_input_before_running(fake_env, tmp_path, extra, message):
    result = _ablations(fake_env, tmp_path, **extra)
    assert result.returncode == 2
    assert message in result.stderr
    assert _calls(fake_env) == []


def test_gpu_exp1_ablations_refuses_to_resume_with_another_process_count(fake_env, tmp_path):
    (tmp_path / "runs" / "exp1_abl_nocutoff" / "shard-0-of-4").mkdir(parents=True)
    result = _ablations(fake_env, tmp_path)
    assert result.returncode == 2
    assert "P = 2, but " in result.stderr and "was begun with P = 4" in result.stderr
    assert _calls(fake_env) == []


def test_gpu_determinism_rejects_an_unknown_mode_before_running(fake_env, tmp_path):
    env = {**fake_env, "OUT": str(tmp_path / "out"), "MODES": "default atomic"}
    result = _bash("gpu_determinism.sh", env)
    assert result.returncode == 2
    assert "MODES holds 'atomic': allowed default, deterministic, matmul, auto" in result.stderr
    assert not Path(fake_env["FAKE_CALLS"]).exists()
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("mode", ["matmul", "auto"])
def test_gpu_determinism_runs_each_mode_twice_with_its_sum(fake_env, tmp_path, mode):
    env = {**fake_env, "OUT": str(tmp_path / "out"), "MODES": mode, "ACTIONS": "3"}
    result = _bash("gpu_determinism.sh", env, cwd=ROOT)
    assert result.returncode == 0, result.stderr
    calls = Path(fake_env["FAKE_CALLS"]).read_text().splitlines()
    assert len(calls) == 2  # no scatter bench in these modes, two runs
    assert all(f"--set belief.saliency_sum={mode}" in c and "max_actions=3" in c for c in calls)
    runs = (tmp_path / "out" / "determinism" / "runs.txt").read_text()
    assert f"{mode}: the two runs' trials.csv are identical" in runs


def test_gpu_determinism_rejects_an_unknown_compiles_value_before_running(fake_env, tmp_path):
    env = {**fake_env, "OUT": str(tmp_path / "out"), "MODES": "matmul", "COMPILES": "fresh"}
    result = _bash("gpu_determinism.sh", env)
    assert result.returncode == 2
    assert "COMPILES = 'fresh': allowed shared, separate" in result.stderr
    assert not Path(fake_env["FAKE_CALLS"]).exists()


@pytest.mark.parametrize("compiles, caches_used", [("shared", 1), ("separate", 2)])
def test_gpu_determinism_shares_or_separates_the_two_runs_compile_caches(
    fake_env, tmp_path, compiles, caches_used
):
    caches = tmp_path / "caches.txt"
    env = {
        **fake_env,
        "OUT": str(tmp_path / "out"),
        "MODES": "auto",
        "ACTIONS": "3",
        "COMPILES": compiles,
        "FAKE_CACHES": str(caches),
    }
    result = _bash("gpu_determinism.sh", env, cwd=ROOT)
    assert result.returncode == 0, result.stderr
    used = caches.read_text().splitlines()
    assert len(used) == 2 and all(used)
    assert len(set(used)) == caches_used
    runs = (tmp_path / "out" / "determinism" / "runs.txt").read_text()
    assert f"(compiles {compiles})" in runs


def _pack(call: Path, name: str, chunks: list[int], states: dict[int, bytes]) -> None:
    """What bench/gpu_shards.sh returns for run NAME: NAME.tar.gz with the chunks' files and,
    for the chunks in flight, their checkpoints in NAME.checkpoints.tar.part00, part01."""
    call.mkdir(parents=True, exist_ok=True)
    src = call.parent / f"{call.name}_{name}_src"
    (src / name / "shard-0-of-1" / "chunks").mkdir(parents=True)
    for k in chunks:
        (src / name / "shard-0-of-1" / "chunks" / f"chunk_{k:05d}.csv").write_text(f"chunk {k}\n")
    with tarfile.open(call / f"{name}.tar.gz", "w:gz") as tar:
        tar.add(src / name, arcname=name)
    if states:
        for k, data in states.items():
            path = src / "state" / name / "shard-0-of-1" / "chunks" / f"chunk_{k:05d}.state.npz"
            path.parent.mkdir(parents=True, exist_ok=True)
            path.write_bytes(data)
        joined = call / "joined.tar"
        with tarfile.open(joined, "w") as tar:
            tar.add(src / "state" / name, arcname=name)
        whole = joined.read_bytes()
        half = len(whole) // 2
        (call / f"{name}.checkpoints.tar.part00").write_bytes(whole[:half])
        (call / f"{name}.checkpoints.tar.part01").write_bytes(whole[half:])
        joined.unlink()


def test_gpu_unpack_joins_the_parts_and_keeps_only_the_latest_checkpoints(fake_env, tmp_path):
    """Two calls of one run, then a call of a pair packed one level down (gpu_exp1_seeds.sh's
    s<A>/): the second call's pack finishes chunk 1, so its checkpoint from the first call
    goes, chunk 2's new one comes from the joined parts; each run's counts are printed."""
    first, second = tmp_path / "call1", tmp_path / "call2"
    _pack(first, "exp_a", [0], {1: b"old 1"})
    _pack(second, "exp_a", [0, 1], {2: b"new 2"})
    _pack(second / "s16", "exp_b", [], {0: b"b 0"})
    root = tmp_path / "runs" / "gpu"
    result = _bash("gpu_unpack.sh", {**fake_env, "ROOT": str(root)}, args=(str(first), str(second)))
    assert result.returncode == 0, result.stderr
    chunks = root / "exp_a" / "shard-0-of-1" / "chunks"
    assert sorted(p.name for p in chunks.iterdir()) == [
        "chunk_00000.csv",
        "chunk_00001.csv",
        "chunk_00002.state.npz",
    ]
    assert (chunks / "chunk_00002.state.npz").read_bytes() == b"new 2"
    b_state = root / "exp_b" / "shard-0-of-1" / "chunks" / "chunk_00000.state.npz"
    assert b_state.read_bytes() == b"b 0"
    assert result.stdout.splitlines() == [
        f"{root}/exp_a: 2 chunks finished, 1 checkpointed",
        f"{root}/exp_b: 0 chunks finished, 1 checkpointed",
    ]


def test_gpu_unpack_takes_each_run_of_a_methods_pack(fake_env, tmp_path):
    """Two calls of bench/gpu_methods.sh: the first leaves a checkpoint in each method's run,
    the second (its chunks since finished there) none. Unpacked oldest first, the runs carry
    no stale checkpoint, and each run is printed, the folder of logs not."""
    first = _methods({**fake_env, "FAKE_STATE_BYTES": "16"}, tmp_path, OUT=str(tmp_path / "c1"))
    assert first.returncode == 0, first.stderr
    for state in (tmp_path / "runs").rglob("*.state.npz"):
        state.unlink()
    second = _methods(fake_env, tmp_path, OUT=str(tmp_path / "c2"))
    assert second.returncode == 0, second.stderr
    root = tmp_path / "unpacked"
    args = (str(tmp_path / "c1"), str(tmp_path / "c2"))
    result = _bash("gpu_unpack.sh", {**fake_env, "ROOT": str(root)}, args=args)
    assert result.returncode == 0, result.stderr
    assert not list(root.rglob("*.state.npz"))
    assert (root / "smoke_logs" / "NOSAL" / "shard0.log").exists()
    assert result.stdout.splitlines() == [
        f"{root}/smoke_BUpBUmTD: 1 chunks finished, 0 checkpointed",
        f"{root}/smoke_NOSAL: 1 chunks finished, 0 checkpointed",
    ]


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (None, "give the folders the GPU calls returned"),
        ("missing", "is not a folder"),
        ("empty", "holds no NAME.tar.gz"),
    ],
)
def test_gpu_unpack_rejects_what_is_not_a_returned_call(fake_env, tmp_path, make, message):
    args: tuple[str, ...] = ()
    if make is not None:
        path = tmp_path / make
        if make == "empty":
            path.mkdir()
        args = (str(path),)
    root = tmp_path / "root"
    result = _bash("gpu_unpack.sh", {**fake_env, "ROOT": str(root)}, args=args)
    assert result.returncode == 2
    assert message in result.stderr
    assert not root.exists()
