"""The search rebuilt of stages gives, with navigation and the range cut-off off, exactly the
records the search had before: the CSV committed in tests/data/legacy_records was written by
the earlier search on this config (``bench/legacy_records.py`` checks the smoke runs).

Float rounding in XLA's CPU code depends on the processor, and a search's decisions amplify
it, so the records are exact only on a processor like the one that wrote them
(``machine.txt``: model, vector extension, jaxlib). Elsewhere the test skips and says why.
The CSV was written by the pre-stages search (commit f14c985's parent) on the machine in
``machine.txt``; the records of the machine before it are in the repository's history.
``bench/legacy_records.py`` compares smoke runs with records of that earlier machine."""

from __future__ import annotations

import csv
from pathlib import Path

import jaxlib
import pytest

from avs_jax import provenance
from avs_jax.config import load_config
from avs_jax.experiments import Runner, chunk_trials, trial_grid

DATA = Path(__file__).parent / "data" / "legacy_records"
LEGACY = ["nav.enabled=false", "sensor.range_cutoff=false"]


def machine() -> str:
    """``model | widest vector extension | jaxlib version`` of this machine, as
    :mod:`avs_jax.provenance` reads them."""
    return f"{provenance.cpu_model()} | {provenance.cpu_isa()} | jaxlib {jaxlib.__version__}"


def test_records_without_navigation_equal_the_earlier_search():
    recorded = (DATA / "machine.txt").read_text().strip()
    if machine() != recorded:
        pytest.skip(f"the records were written on {recorded!r}, this is {machine()!r}")
    config = load_config(DATA / "tiny_nosal_td.toml", LEGACY)
    runner = Runner(config)
    rows = []
    for chunk in chunk_trials(trial_grid(config), config.trials.chunk_size):
        rows += runner.run_trials(chunk)
    with open(DATA / "tiny_nosal_td.csv", newline="") as f:
        earlier = list(csv.DictReader(f))
    assert len(rows) == len(earlier) == 8
    for old, new in zip(earlier, sorted(rows, key=lambda r: r["trial_id"])):
        assert {k: str(new[k]) for k in old} == old
