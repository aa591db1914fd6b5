"""The search rebuilt of stages gives, with navigation and the range cut-off off, exactly the
records the search had before: the CSV committed in tests/data/legacy_records was written by
the earlier search on this config (``bench/legacy_records.py`` checks the smoke runs)."""

from __future__ import annotations

import csv
from pathlib import Path

from avs_jax.config import load_config
from avs_jax.experiments import Runner, chunk_trials, trial_grid

DATA = Path(__file__).parent / "data" / "legacy_records"
LEGACY = ["nav.enabled=false", "sensor.range_cutoff=false"]


def test_records_without_navigation_equal_the_earlier_search():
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
