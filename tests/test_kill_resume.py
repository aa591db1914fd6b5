"""``avs-jax run`` killed with SIGKILL between chunks and resumed gives every trial once, with
records byte for byte those of an uninterrupted run."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from avs_jax import compile_cache
from avs_jax.experiments import config_body

from .conftest import TINY

SETTINGS = [
    *(o for o in TINY if not o.startswith("trials.")),
    "trials.layouts=1",
    "trials.starts=2",
    "trials.seeds=1",
    "trials.max_actions=3",
    "trials.chunk_size=1",
]
"""4 trials (NOSAL and PRIOR on 2 starts) in 4 chunks of one."""


def avs_jax_run(out: Path, *extra: str) -> subprocess.Popen:
    """``avs-jax run`` of :data:`SETTINGS` into ``out``; it compiles into the suite's cache
    (conftest), so the later runs load the first's programs."""
    sets = [x for o in SETTINGS for x in ("--set", o)]
    env = {**os.environ, "JAX_PLATFORMS": "cpu"}
    return subprocess.Popen(
        [sys.executable, "-m", "avs_jax", "run", "paper.toml", *sets, "--out", str(out), *extra],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )


@pytest.mark.skipif(not hasattr(signal, "SIGKILL"), reason="needs SIGKILL")
def test_sigkill_between_chunks_then_resume_matches_an_uninterrupted_run(tmp_path):
    whole = avs_jax_run(tmp_path / "whole")
    _, err = whole.communicate(timeout=900)
    assert whole.returncode == 0, err
    files, _ = compile_cache.size_of(compile_cache.cache_dir())
    assert files > 0, "avs-jax run wrote nothing to the compilation cache"

    killed = avs_jax_run(tmp_path / "killed")
    for line in killed.stderr:  # a progress line follows each chunk written to disk
        if line.startswith("[") and " done, " in line:
            killed.send_signal(signal.SIGKILL)
            break
    assert killed.wait(timeout=900) == -signal.SIGKILL
    chunks = sorted(p.name for p in (tmp_path / "killed" / "chunks").glob("chunk_*.csv"))
    assert 1 <= len(chunks) < 4, chunks

    resumed = avs_jax_run(tmp_path / "killed", "--resume")
    _, err = resumed.communicate(timeout=900)
    assert resumed.returncode == 0, err
    for name in ("trials.csv", *(f"chunks/chunk_{i:05d}.csv" for i in range(4))):
        assert (tmp_path / "killed" / name).read_bytes() == (tmp_path / "whole" / name).read_bytes()
    lines = (tmp_path / "whole" / "trials.csv").read_text().splitlines()
    assert [line.split(",")[0] for line in lines[1:]] == ["0", "1", "2", "3"]
    texts = [(tmp_path / run / "config.toml").read_text() for run in ("whole", "killed")]
    assert config_body(texts[0]) == config_body(texts[1])
