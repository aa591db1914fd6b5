"""Top-down attention against NOSAL in the room family, 50 trials each: TD needs fewer
actions when the target's colour is unique, and gains less with distractors of its colour.

A module of its own so that the test workers can run it beside tests/test_attention.py:
these are the suite's longest runs.
"""

import numpy as np
import pytest


def _td_vs_nosal(distractors: int) -> dict[str, np.ndarray]:
    from avs_jax.experiments import Runner, chunk_trials, trial_grid

    from .conftest import tiny_with

    config = tiny_with(
        "trials.methods=['NOSAL','TD']",
        f"scene.distractors={distractors}",
        "trials.layouts=5",
        "trials.starts=2",
        "trials.seeds=5",
        "trials.max_actions=40",
    )
    runner = Runner(config)
    rows = [r for c in chunk_trials(trial_grid(config), 10) for r in runner.run_trials(c)]
    return {m: np.array([r["actions"] for r in rows if r["method"] == m]) for m in ("NOSAL", "TD")}


@pytest.fixture(scope="module")
def td_runs():
    return {d: _td_vs_nosal(d) for d in (0, 8)}


def test_td_beats_nosal_when_the_target_colour_is_unique(td_runs):
    a = td_runs[0]
    print(
        f"\nno distractors, mean actions over {len(a['TD'])} trials: NOSAL "
        f"{a['NOSAL'].mean():.2f}, TD {a['TD'].mean():.2f}"
    )
    assert len(a["TD"]) >= 50 and a["TD"].mean() < a["NOSAL"].mean()


def test_td_advantage_shrinks_with_distractors_of_the_target_colour(td_runs):
    gain = {d: 1 - r["TD"].mean() / r["NOSAL"].mean() for d, r in td_runs.items()}
    print(
        f"\nTD improvement over NOSAL: {100 * gain[0]:.1f} % without distractors, "
        f"{100 * gain[8]:.1f} % with 8 red distractors (NOSAL {td_runs[8]['NOSAL'].mean():.2f}"
        f", TD {td_runs[8]['TD'].mean():.2f})"
    )
    assert gain[8] < gain[0]
