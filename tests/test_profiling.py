"""``avs-jax bench step``: the stage table of a tiny run, the profiled stages composed give the
search's step exactly, the trace, the command, and bad input."""

from __future__ import annotations

import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from avs_jax import profiling
from avs_jax.search_state import ERROR_BELIEF

from .conftest import TINY


@pytest.fixture(scope="module")
def profiled(tmp_path_factory, tiny_config, runner):
    """One profile of TD on 2 worlds right after reset (navigation on, the default)."""
    trace = tmp_path_factory.mktemp("trace")
    result = profiling.profile_step(
        tiny_config, "TD", worlds=2, repeats=2, cycles=0, trace_dir=trace, runner=runner
    )
    return result, trace


def table_times(text: str) -> dict[str, float]:
    """{row name: milliseconds} of the printed stage table."""
    rows = {}
    for line in text.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) == 4 and cells[0] not in ("stage", "---"):
            try:
                rows[cells[0]] = float(cells[1])
            except ValueError:
                continue
    return rows


def test_stage_table_has_every_stage_and_ends_with_the_sum_beside_the_step(profiled):
    result, _ = profiled
    text = profiling.step_table(result)
    times = table_times(text)
    expected = profiling.stages_of("TD")
    assert "attend" in expected and "host AIM" not in expected and "scan" in expected
    for stage in expected:
        assert stage in times, f"stage {stage!r} missing from\n{text}"
        assert math.isfinite(times[stage]) and times[stage] > 0
    parts = [name for name in times if name.startswith("part of act:")]
    assert len(parts) == len(profiling.ACT_PARTS), text
    total = times["**sum of the step's stage medians**"]
    assert total == pytest.approx(sum(times[s] for s in expected), rel=1e-3, abs=2e-3)
    lines = [line for line in text.splitlines() if line.startswith("|")]
    assert "sum of the step's stage medians" in lines[-2]
    assert "measured step" in lines[-1] and times[lines[-1].split("|")[1].strip()] > 0
    assert "(cpu)" in text


def _leaves(tree) -> list[np.ndarray]:
    def host(x):
        if jnp.issubdtype(x.dtype, jax.dtypes.prng_key):
            x = jax.random.key_data(x)
        return np.asarray(x)

    return [host(x) for x in jax.tree.leaves(tree)]


def test_profiled_stages_composed_give_the_search_step_exactly(profiled, runner):
    """Fold the stage outputs into a state as Search.step_to does: bit-equal to its state."""
    result, _ = profiled
    runs = result["runs"]
    start, _, action, _ = runs["step"].args
    info = runs["detect"].args[3]
    assert not np.any(np.asarray(start.progress.done)), "every world must still search"

    data, _, motion = runs["act"].out
    detected, pixels = runs["detect"].out
    belief, ok = runs["update belief"].out
    p = start.progress
    actions = p.actions + 1
    found = p.found | detected
    done = p.done | jnp.all(found | ~info.target_active, axis=1) | ~ok
    out_of_actions = (actions >= runner.static.max_actions) & ~done
    progress = p.replace(
        found=found,
        found_at=jnp.where(detected & ~p.found, actions[:, None], p.found_at),
        done=done | out_of_actions,
        truncated=p.truncated | out_of_actions,
        error=jnp.where(ok, p.error, ERROR_BELIEF),
        actions=actions,
        sim_time_s=p.sim_time_s + motion.elapsed_s,
        path_length_m=p.path_length_m + motion.path_m,
        planned_path_m=p.planned_path_m + action[:, 1],
        stalls=p.stalls + motion.stalled.astype(jnp.int32),
        unreachable=p.unreachable + motion.unreachable.astype(jnp.int32),
    )
    composed = start.replace(
        data=data,
        belief=belief,
        nav=runs["update map"].out,
        progress=progress,
        obs=runs["render"].out,
        pixels=pixels,
        trail=jnp.concatenate([start.trail[:, 1:], motion.trail[:, None]], axis=1),
        key=jax.vmap(jax.random.split)(start.key)[:, 0],
    )
    step = runs["step"].out
    assert jax.tree.structure(composed) == jax.tree.structure(step)
    paths = [jax.tree_util.keystr(k) for k, _ in jax.tree_util.tree_leaves_with_path(step)]
    for path, a, b in zip(paths, _leaves(composed), _leaves(step)):
        assert a.dtype == b.dtype and a.shape == b.shape, path
        np.testing.assert_array_equal(a, b, err_msg=path)
    assert float(np.min(np.asarray(motion.path_m))) > 0, "the robots must have moved"


def test_trace_writes_a_profile(profiled):
    _, trace = profiled
    files = list(trace.glob("plugins/profile/*/*"))
    assert any(f.name.endswith((".xplane.pb", ".trace.json.gz")) for f in files), files


def test_stages_of_each_method():
    assert "attend" not in profiling.stages_of("NOSAL")
    assert profiling.stages_of("BU+TD") == profiling.STEP_STAGES
    assert "scan" not in profiling.stages_of("TD", nav_enabled=False)


def test_the_command_prints_the_table(monkeypatch, capsys, profiled):
    result, _ = profiled
    seen = {}

    def stored(config, method, worlds, repeats, cycles, trace):
        seen.update(method=method, worlds=worlds, repeats=repeats, cycles=cycles)
        return result

    monkeypatch.setattr(profiling, "profile_step", stored)
    args = [a for t in TINY for a in ("--set", t)]
    argv = ["step", "paper.toml", *args, "--method", "TD", "--worlds", "2", "--cycles", "0"]
    assert profiling.main(argv) == 0
    out = capsys.readouterr().out
    assert out.strip() == profiling.step_table(result)
    assert seen == dict(method="TD", worlds=2, repeats=10, cycles=0)


@pytest.mark.parametrize(
    "args, words",
    [
        (["--method", "SALIENT"], ["--method", "'SALIENT'", "NOSAL", "BU+BU*TD"]),
        (["--worlds", "0"], ["--worlds", "0", ">= 1"]),
        (["--repeats", "-2"], ["--repeats", "-2", ">= 1"]),
        (["--cycles", "-1"], ["--cycles", "-1", ">= 0"]),
        (["--set", "planner.horizon=0"], ["planner.horizon", "0"]),
    ],
)
def test_bad_input_is_refused_before_anything_compiles(monkeypatch, capsys, args, words):
    def never(*a, **k):
        raise AssertionError("profile_step ran despite bad input")

    monkeypatch.setattr(profiling, "profile_step", never)
    assert profiling.main(["step", "paper.toml", *args]) == 2
    err = capsys.readouterr().err
    for w in words:
        assert w in err, err


def test_unknown_subcommand(capsys):
    assert profiling.main(["steps"]) == 2
    err = capsys.readouterr().err
    assert "'steps'" in err and "planner-study" in err
