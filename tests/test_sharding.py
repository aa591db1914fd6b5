"""Scale-out: worlds split over devices, chunks shared out between processes, shard merging.

The multi-device runs need several XLA host devices, which must be requested before JAX is
imported, so they run as ``avs-jax run`` subprocesses with
``XLA_FLAGS=--xla_force_host_platform_device_count=4`` (this test process keeps its one
device). The subprocesses share a persistent compilation cache, so that each batch shape and
device count compiles once.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from avs_jax import sharding
from avs_jax.config import ConfigError
from avs_jax.experiments import CSV_FIELDS, merge_shards, read_csv, rows_to_csv, run_experiment

from .conftest import TINY

GRID = [
    "trials.layouts=2",
    "trials.starts=2",
    "trials.seeds=2",
    "trials.methods=['NOSAL', 'PRIOR']",
]
"""16 trials, 8 per method."""


# --- no compiling -----------------------------------------------------------------------------


def test_every_chunk_goes_to_exactly_one_process_and_batches_divide_over_devices():
    order = [0, 2, 4, 6, 1, 3, 5]
    methods = ["A", "B", "A", "B", "A", "B", "A"]
    for n in range(1, 5):
        shares = sharding.deal_chunks(order, methods, n)
        assert shares == [sharding.process_chunks(order, methods, k, n) for k in range(n)]
        assert sorted(i for s in shares for i in s) == list(range(7))
        for r in range(0, 7, n):  # each round of n chunks: one to each process
            assert sorted(s[r // n] for s in shares if len(s) > r // n) == sorted(order[r : r + n])
    assert sharding.deal_chunks(order, methods, 1) == [order]
    assert [sharding.padded_size(t, 6, 4) for t in (1, 6)] == [8, 8]
    assert [sharding.padded_size(t, 8, 4) for t in (3, 8, 9)] == [8, 8, 12]
    assert sharding.padded_size(5, 5, 1) == 5


@pytest.mark.parametrize(
    "options, env, message",
    [
        (["--devices", "0"], {}, "--devices = 0 is not allowed: must be in 1..1"),
        (["--devices", "2"], {}, "--devices = 2 is not allowed: must be in 1..1"),
        (
            ["--process-index", "2", "--process-count", "2"],
            {},
            "--process-index = 2 is not allowed: must be in 0..1 (--process-count = 2)",
        ),
        (
            ["--process-index", "-1", "--process-count", "2"],
            {},
            "--process-index = -1 is not allowed: must be in 0..1",
        ),
        (
            ["--process-index", "0", "--process-count", "0"],
            {},
            "--process-count = 0 is not allowed: must be >= 1",
        ),
        (["--process-index", "1"], {}, "--process-index and --process-count go together"),
        (
            [],
            {"JAX_PROCESS_ID": "3", "JAX_NUM_PROCESSES": "2"},
            "JAX_PROCESS_ID = 3 is not allowed: must be in 0..1 (JAX_NUM_PROCESSES = 2)",
        ),
        (
            [],
            {"JAX_PROCESS_ID": "one", "JAX_NUM_PROCESSES": "2"},
            "JAX_PROCESS_ID = 'one' is not allowed: must be an integer",
        ),
        ([], {"JAX_NUM_PROCESSES": "2"}, "JAX_PROCESS_ID and JAX_NUM_PROCESSES go together"),
    ],
)
def test_cli_rejects_bad_scale_out_options(options, env, message, capsys, tmp_path, monkeypatch):
    from avs_jax.cli import main

    for name, value in env.items():
        monkeypatch.setenv(name, value)
    out = tmp_path / "run"
    assert main(["run", "smoke.toml", "--out", str(out), *options]) == 2
    assert message in capsys.readouterr().err
    assert not out.exists()


def _fake_shard(out: Path, k: int, n: int, ids: list[int], config_text: str = "[grid]\n") -> Path:
    folder = sharding.shard_dir(out, k, n)
    folder.mkdir(parents=True)
    (folder / "config.toml").write_text(config_text)
    rows = [{**dict.fromkeys(CSV_FIELDS, 0), "trial_id": i, "actions": 10 + i} for i in ids]
    (folder / "trials.csv").write_text(rows_to_csv(rows))
    return folder


def test_merge_shards_merges_in_trial_order_and_refuses_mixed_or_missing_shards(tmp_path):
    _fake_shard(tmp_path / "ok", 1, 2, [1, 3, 5])
    _fake_shard(tmp_path / "ok", 0, 2, [4, 0, 2])
    rows = merge_shards(tmp_path / "ok")
    assert [r["trial_id"] for r in rows] == list(range(6))
    assert [r["actions"] for r in rows] == [10 + i for i in range(6)]

    _fake_shard(tmp_path / "missing", 0, 3, [0])
    _fake_shard(tmp_path / "missing", 2, 3, [2])
    with pytest.raises(ConfigError, match="shard 1 of 3 is missing"):
        merge_shards(tmp_path / "missing")
    (tmp_path / "unfinished").mkdir()
    _fake_shard(tmp_path / "unfinished", 0, 2, [0])
    _fake_shard(tmp_path / "unfinished", 1, 2, [1])
    (sharding.shard_dir(tmp_path / "unfinished", 1, 2) / "trials.csv").unlink()
    with pytest.raises(ConfigError, match="shard 1 of 2 is missing"):
        merge_shards(tmp_path / "unfinished")
    _fake_shard(tmp_path / "mixed", 0, 2, [0])
    _fake_shard(tmp_path / "mixed", 1, 2, [1], "[grid]\ncell_m = 0.5\n")
    with pytest.raises(ConfigError, match="made with different configs"):
        merge_shards(tmp_path / "mixed")
    _fake_shard(tmp_path / "counts", 0, 1, [0])
    _fake_shard(tmp_path / "counts", 0, 2, [0])
    with pytest.raises(ConfigError, match=r"mixes the shards of runs with \[1, 2\] processes"):
        merge_shards(tmp_path / "counts")
    _fake_shard(tmp_path / "twice", 0, 2, [0, 1])
    _fake_shard(tmp_path / "twice", 1, 2, [1])
    with pytest.raises(ConfigError, match="trial 1 is in two shards"):
        merge_shards(tmp_path / "twice")
    with pytest.raises(ConfigError, match="no trials.csv and no shard"):
        merge_shards(tmp_path / "nothing")


def test_processes_stopped_early_hold_every_method_as_one_process_would():
    """Six methods, two chunks each, four processes: after two chunks each, the processes
    hold the first eight chunks of the run's order, the first of every method and the second
    of two, not all of four methods and none of two."""
    from avs_jax.experiments import Trial, run_order

    methods = ["NOSAL", "TD", "BU+TD", "BU", "BU+BU*TD", "PRIOR"]
    chunks = [
        [Trial(2 * m + seed, name, 0, 0, 0, seed)]
        for m, name in enumerate(methods)
        for seed in (0, 1)
    ]
    order = run_order(chunks)
    shares = sharding.deal_chunks(order, [c[0].method for c in chunks], 4)
    first_two_rounds = [i for share in shares for i in share[:2]]
    assert sorted(first_two_rounds) == sorted(order[:8])
    held = [chunks[i][0].method for i in first_two_rounds]
    assert sorted(set(held)) == sorted(methods)
    assert max(held.count(m) for m in methods) == 2


def _deal_by_loop(order, methods, count):
    """The deal of :func:`sharding.deal_chunks` written as a plain loop over rounds."""
    shares = [[] for _ in range(count)]
    for r in range(0, len(order), count):
        taken = set()
        for i in order[r : r + count]:
            best = None
            for k in range(count):
                if k in taken:
                    continue
                mine = sum(methods[j] == methods[i] for j in shares[k])
                if best is None or mine < best[0]:
                    best = (mine, k)
            taken.add(best[1])
            shares[best[1]].append(i)
    return shares


def test_two_methods_on_two_processes_take_turns_at_each_method():
    """TD and BU, three chunks each, two processes: each process runs both methods (a fixed
    every-second-chunk deal would give one process all of TD and the other all of BU)."""
    from avs_jax.experiments import Trial, run_order

    chunks = [
        [Trial(3 * m + j, name, 0, 0, 0, j)]
        for m, name in enumerate(["TD", "BU"])
        for j in range(3)
    ]
    methods = [c[0].method for c in chunks]
    order = run_order(chunks)
    shares = sharding.deal_chunks(order, methods, 2)
    assert [[methods[i] for i in s] for s in shares] == [["TD", "BU", "TD"], ["BU", "TD", "BU"]]
    rng = np.random.default_rng(0)
    for _ in range(50):
        n_chunks, count = int(rng.integers(1, 20)), int(rng.integers(1, 6))
        methods = [str(m) for m in rng.integers(0, 4, n_chunks)]
        order = [int(i) for i in rng.permutation(n_chunks)]
        assert sharding.deal_chunks(order, methods, count) == _deal_by_loop(order, methods, count)


def test_resumed_shard_skips_chunks_that_another_shard_folder_holds(tmp_path):
    """A run whose chunks were shared out otherwise (an older assignment) resumes without
    running any chunk twice: every chunk is finished in some shard folder, so shard 0 runs
    nothing and the merge holds each trial once."""
    from avs_jax.config import dump_toml, load_config
    from avs_jax.experiments import chunk_trials, trial_grid

    config = load_config("paper.toml", TINY + GRID + ["trials.chunk_size=4"])
    chunks = chunk_trials(trial_grid(config), 4)
    assert [c[0].method for c in chunks] == ["NOSAL", "NOSAL", "PRIOR", "PRIOR"]
    held = {0: [0, 2], 1: [1, 3]}  # chunks i % 2 == k, not this version's shares
    for k, mine in held.items():
        folder = sharding.shard_dir(tmp_path, k, 2)
        (folder / "chunks").mkdir(parents=True)
        (folder / "config.toml").write_text(dump_toml(config))
        rows = []
        for i in mine:
            part = [
                {**dict.fromkeys(CSV_FIELDS, 0), "trial_id": t.trial_id, "method": t.method}
                for t in chunks[i]
            ]
            (folder / "chunks" / f"chunk_{i:05d}.csv").write_text(rows_to_csv(part))
            rows += part
        (folder / "trials.csv").write_text(rows_to_csv(rows))
    methods = [c[0].method for c in chunks]
    assert sharding.process_chunks([0, 2, 1, 3], methods, 0, 2) == [0, 3]  # 3 is shard 1's
    got = run_experiment(config, tmp_path, resume=True, progress=False, process=(0, 2))
    assert [r["trial_id"] for r in got] == [t.trial_id for i in held[0] for t in chunks[i]]
    assert sorted(p.name for p in (sharding.shard_dir(tmp_path, 0, 2) / "chunks").iterdir()) == [
        "chunk_00000.csv",
        "chunk_00002.csv",
    ]
    assert [r["trial_id"] for r in merge_shards(tmp_path)] == list(range(16))


def test_single_and_multi_process_runs_refuse_each_others_folders(tmp_path):
    from avs_jax.config import load_config

    config = load_config("paper.toml", TINY + GRID)
    _fake_shard(tmp_path / "sharded", 0, 2, [0])
    with pytest.raises(ConfigError, match="holds the shards of a multi-process run"):
        run_experiment(config, tmp_path / "sharded", progress=False)
    with pytest.raises(ConfigError, match="holds the shards of a run with --process-count 2"):
        run_experiment(config, tmp_path / "sharded", progress=False, process=(0, 3))
    (tmp_path / "single").mkdir()
    (tmp_path / "single" / "config.toml").write_text("[grid]\n")
    with pytest.raises(ConfigError, match="holds a single-process run"):
        run_experiment(config, tmp_path / "single", progress=False, process=(1, 2))


# --- several host devices, in subprocesses -----------------------------------------------------

FORCED_DEVICES = 4
RUN_SETS = TINY + GRID


def _env(cache: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("JAX_")}
    env["XLA_FLAGS"] = f"--xla_force_host_platform_device_count={FORCED_DEVICES}"
    env["JAX_COMPILATION_CACHE_DIR"] = str(cache)
    env["JAX_PERSISTENT_CACHE_MIN_COMPILE_TIME_SECS"] = "0"
    env["JAX_PERSISTENT_CACHE_MIN_ENTRY_SIZE_BYTES"] = "0"
    return env


def _cli(out: Path, *options: str, extra_sets: tuple[str, ...] = ()) -> list[str]:
    sets = [x for s in RUN_SETS + list(extra_sets) for x in ("--set", s)]
    return [
        sys.executable,
        "-m",
        "avs_jax",
        "run",
        "paper.toml",
        *sets,
        "--out",
        str(out),
        "--quiet",
        *options,
    ]


def _check(proc: subprocess.CompletedProcess | subprocess.Popen, err: str = "") -> None:
    assert proc.returncode == 0, err or proc.stderr


FIRST_OBSERVATION = """
import json, sys
import jax, numpy as np
from avs_jax.config import load_config
from avs_jax.experiments import Runner, chunk_trials, trial_grid, trial_key
from avs_jax.search import SearchEnv
from avs_jax.sharding import replicate, shard_batch, shard_worlds, make_world_mesh

config = load_config("paper.toml", json.loads(sys.argv[1]))
runner = Runner(config)
chunks = chunk_trials(trial_grid(config), 8)
search = runner.search_for("NOSAL")
events = []
jax.monitoring.register_event_duration_secs_listener(lambda name, *a, **k: events.append(name))
for chunk in chunks:  # NOSAL, then PRIOR: traces and compiles
    runner.run_trials(chunk, mesh=make_world_mesh(4))
first_pass = len(events)
for chunk in chunks:  # again: must neither trace nor lower anything
    runner.run_trials(chunk, mesh=make_world_mesh(4))
compiling = [e for e in events if e.startswith("/jax/core/compile/")]
again = [e for e in events[first_pass:] if e.startswith("/jax/core/compile/")]

def first(mesh):
    batch = runner.batch(chunks[0])
    keys = jax.numpy.stack([trial_key(config.trials.seed, t) for t in chunks[0]])
    params = runner.params
    if mesh is not None:
        batch, keys = shard_batch(batch, mesh), shard_worlds(keys, mesh)
        params = replicate(params, mesh)
    state = SearchEnv(search, batch, params).reset(keys)
    return state, {str(x.sharding.spec) for x in jax.tree.leaves(state) if x.size and mesh}

one, _ = first(None)
split, specs = first(make_world_mesh(4))
print(json.dumps({
    "compile_events": len(compiling),
    "again": again,
    "specs": sorted(specs),
    "rgb_differ": float(np.mean(np.asarray(one.obs.rgb) != np.asarray(split.obs.rgb))),
    "geom": bool(np.array_equal(one.obs.geom, split.obs.geom)),
    "pixels": bool(np.array_equal(one.pixels, split.pixels)),
    "found": bool(np.array_equal(one.progress.found, split.progress.found)),
    "belief": float(np.abs(np.asarray(one.belief.belief) - np.asarray(split.belief.belief)).max()),
    "pose": float(np.max(np.abs(np.asarray(one.pose) - np.asarray(split.pose)))),
}))
"""


@pytest.fixture(scope="module")
def forced(tmp_path_factory):
    """Runs of the 16-trial grid on 4 host devices: one process; two processes (run at the
    same time); chunks of 6 worlds (padded to 8); plus a first-observation comparison."""
    import json

    root = tmp_path_factory.mktemp("forced")
    env = _env(root / "cache")
    run = dict(env=env, capture_output=True, text=True, timeout=900)
    sharded = subprocess.run(_cli(root / "sharded", "--devices", "4"), **run)
    _check(sharded)
    procs = [
        subprocess.Popen(
            _cli(root / "multi", "--process-index", str(k), "--process-count", "2"),
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for k in range(2)
    ]
    outputs = [p.communicate(timeout=900) for p in procs]
    for p, (_, err) in zip(procs, outputs):
        _check(p, err)
    uneven = subprocess.run(
        _cli(root / "uneven", "--devices", "4", extra_sets=("trials.chunk_size=6",)), **run
    )
    _check(uneven)
    resumed = subprocess.run(
        _cli(root / "multi", "--process-index", "0", "--process-count", "2", "--resume"), **run
    )
    _check(resumed)
    first = subprocess.run(
        [sys.executable, "-c", FIRST_OBSERVATION, json.dumps(RUN_SETS + ["trials.chunk_size=8"])],
        **run,
    )
    _check(first)
    return {
        "root": root,
        "sharded": sharded,
        "multi": outputs,
        "resumed": resumed,
        "first": json.loads(first.stdout.strip().splitlines()[-1]),
    }


def _grid_rows():
    from avs_jax.config import load_config
    from avs_jax.experiments import trial_grid

    return trial_grid(load_config("paper.toml", RUN_SETS))


def test_sharded_run_has_every_trial_once_and_says_where_it_ran(forced):
    rows = read_csv(forced["root"] / "sharded" / "trials.csv")
    grid = _grid_rows()
    assert [r["trial_id"] for r in rows] == [t.trial_id for t in grid] == list(range(16))
    for row, trial in zip(rows, grid):
        assert (row["method"], row["layout"], row["start"], row["seed"]) == (
            trial.method,
            trial.layout,
            trial.start,
            trial.seed,
        )
    assert "on 4 cpu device(s)" in forced["sharded"].stderr


def test_two_processes_write_shards_that_merge_into_the_one_process_records(forced):
    root = forced["root"]
    single = read_csv(root / "sharded" / "trials.csv")
    resolved = (root / "sharded" / "config.toml").read_text()
    for k in range(2):
        shard = sharding.shard_dir(root / "multi", k, 2)
        assert (shard / "config.toml").read_text() == resolved
        ids = [r["trial_id"] for r in read_csv(shard / "trials.csv")]
        assert ids == list(range(8 * k, 8 * k + 8))  # chunk k of the two chunks
        assert [p.name for p in (shard / "chunks").iterdir()] == [f"chunk_{k:05d}.csv"]
    assert not (root / "multi" / "trials.csv").exists()
    assert merge_shards(root / "multi") == single
    assert "process 1 of 2" in forced["multi"][1][1]
    assert "8 trials in" in forced["resumed"].stdout


def test_uneven_worlds_are_padded_and_the_padding_never_reaches_the_records(forced):
    root = forced["root"]
    chunks = sorted((root / "uneven" / "chunks").iterdir())
    assert [len(read_csv(c)) for c in chunks] == [6, 2, 6, 2]  # 16 trials in chunks of 6
    rows = read_csv(root / "uneven" / "trials.csv")
    assert rows == read_csv(root / "sharded" / "trials.csv")  # each padded to 8 worlds


def test_split_batch_matches_one_device_at_the_first_observation_and_compiles_once(forced):
    """Running the same chunks again traces and lowers nothing; the first observation
    (rendering, detection, the belief up to float rounding) is the one-device one. The
    shading of a few pixels may differ by rounding between the batch shapes (seen on a 2-core
    CPU with mujoco 4.0.1 and 4.1.0 alike: 42 of 10,368 colour values, by up to 14 grey
    levels); what was hit, and so the detection, may not."""
    first = forced["first"]
    assert first["compile_events"] > 0 and first["again"] == []
    assert first["specs"] == ["P('worlds',)"]  # every (non-empty) state field is split
    assert first["geom"] and first["pixels"] and first["found"]
    assert first["rgb_differ"] < 0.01
    assert first["belief"] < 1e-8 and first["pose"] == 0.0


def test_devices_beyond_the_local_ones_are_refused_with_the_range(tmp_path):
    proc = subprocess.run(
        _cli(tmp_path / "run", "--devices", "5"),
        env=_env(tmp_path / "cache"),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 2
    assert "--devices = 5 is not allowed: must be in 1..4" in proc.stderr
    assert not (tmp_path / "run").exists()


def test_coordinator_gives_each_process_its_index_and_only_its_local_devices(tmp_path):
    import socket

    with socket.socket() as s:
        s.bind(("localhost", 0))
        port = s.getsockname()[1]
    script = (
        "import sys, jax\n"
        "from avs_jax.sharding import resolve_processes, make_world_mesh\n"
        "k, n = resolve_processes(coordinator=sys.argv[1])\n"
        "print(k, n, jax.device_count(), make_world_mesh().devices.size)\n"
    )
    env = {k: v for k, v in os.environ.items() if not k.startswith("JAX_") and k != "XLA_FLAGS"}
    procs = [
        subprocess.Popen(
            [sys.executable, "-c", script, f"localhost:{port}"],
            env={**env, "JAX_PROCESS_ID": str(k), "JAX_NUM_PROCESSES": "2"},
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for k in range(2)
    ]
    outs = [p.communicate(timeout=120) for p in procs]
    assert [p.returncode for p in procs] == [0, 0], [err for _, err in outs]
    assert sorted(out.splitlines()[-1].split() for out, _ in outs) == [
        ["0", "2", "2", "1"],
        ["1", "2", "2", "1"],
    ]
