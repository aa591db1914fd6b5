"""The search loop: behaviour over many trials, batch == single, determinism, no retrace,
and the environment API."""

import dataclasses

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
import pytest

from avs_jax.config import load_config
from avs_jax.experiments import chunk_trials, trial_grid, trial_key
from avs_jax.search import SearchEnv, run_batch
from avs_jax.search_state import records
from avs_jax.sensing.camera import camera_frame, pixel_directions
from avs_jax.world.batch import world_mj_model


@pytest.fixture(scope="module")
def all_rows(runner, tiny_config):
    """Every trial of the tiny grid (60 per method), run in chunks of 10 worlds."""
    rows = []
    for chunk in chunk_trials(trial_grid(tiny_config), tiny_config.trials.chunk_size):
        rows += runner.run_trials(chunk)
    return rows


def test_prior_needs_fewer_actions_than_nosal(all_rows):
    nosal = np.array([r["actions"] for r in all_rows if r["method"] == "NOSAL"])
    prior = np.array([r["actions"] for r in all_rows if r["method"] == "PRIOR"])
    assert len(nosal) >= 50 and len(prior) >= 50
    print(
        f"\nmean actions over {len(nosal)} trials: NOSAL {nosal.mean():.2f}, "
        f"PRIOR {prior.mean():.2f}"
    )
    assert prior.mean() < nosal.mean()


def test_every_finished_nosal_trial_ended_with_the_target_truly_visible(
    all_rows, runner, tiny_config
):
    """Re-check each find independently with C MuJoCo's ray caster at the final pose."""
    static, params = runner.static, runner.params
    finished = [r for r in all_rows if r["method"] == "NOSAL" and not r["truncated"]]
    assert finished and all(r["found"] and r["error"] == 0 for r in finished)
    dirs = pixel_directions(static).astype(np.float64)
    for r in finished:
        layout = runner.layout(r["layout"], r["target"], r["start"])
        model = world_mj_model(runner.template, layout)
        data = mujoco.MjData(model)
        pose = np.array([r["final_x"], r["final_y"], r["final_phi"]])
        data.qpos[:3] = pose
        mujoco.mj_forward(model, data)
        origin, rot = camera_frame(jnp.asarray(pose, jnp.float32), static.camera_height_m)
        origin = np.asarray(origin, np.float64)
        gid = np.zeros(1, np.int32)
        pixels = 0
        for v in dirs @ np.asarray(rot, np.float64).T:
            mujoco.mj_ray(model, data, origin, v, None, True, runner.template.robot_body, gid)
            pixels += int(gid[0] == runner.template.target_ids[0])
        distance = np.hypot(*(layout.target_pos[0, :2] - pose[:2]))
        assert pixels >= tiny_config.detection.min_target_pixels, r
        assert float(params.d_min) <= distance <= float(params.d_max), r


def test_batch_equals_single_runs_and_same_seed_same_records(runner, tiny_config, all_rows):
    """Each single run is the trial alone in a batch (padded with copies of itself to the
    chunk size, as every run is): its record equals the record it got among other trials."""
    chunk = chunk_trials(trial_grid(tiny_config), tiny_config.trials.chunk_size)[1][:4]
    batched = runner.run_trials(chunk)
    singles = [runner.run_trials([t])[0] for t in chunk]
    by_id = {r["trial_id"]: r for r in all_rows}
    for b, s in zip(batched, singles):
        assert b == s
        assert b == by_id[b["trial_id"]]  # same seed, other chunk position: same record


def assert_records_of_the_whole_run(runner, picked, all_rows):
    """Run ``picked`` (trials of a part of the grid, with that part's trial ids) and check
    that each record is the whole grid's record of the same (method, layout, target, start,
    seed), its trial id aside."""

    def key(r):
        return r["method"], r["layout"], r["target"], r["start"], r["seed"]

    whole = {key(r): r for r in all_rows}
    for r in runner.run_trials(picked):
        assert {**r, "trial_id": whole[key(r)]["trial_id"]} == whole[key(r)]


def test_a_grid_of_later_layouts_gives_those_layouts_records(runner, tiny_config, all_rows):
    """``trials.first_layout``: a run over layouts 3-4 alone gives the records the run over
    layouts 0-4 gave them (a layout is keyed by its index), so such runs can be merged."""
    later = dataclasses.replace(tiny_config.trials, first_layout=3, layouts=2)
    grid = trial_grid(dataclasses.replace(tiny_config, trials=later))
    assert {t.layout for t in grid} == {3, 4} and len(grid) == len(trial_grid(tiny_config)) * 2 // 5
    picked = [t for t in grid if t.method == "NOSAL" and t.seed == 1][2:6]  # layouts 3 and 4
    assert {t.layout for t in picked} == {3, 4}
    assert_records_of_the_whole_run(runner, picked, all_rows)


def test_a_grid_of_later_starts_gives_those_starts_records(runner, tiny_config, all_rows):
    """``trials.first_start``: a run over starts 2-3 alone gives the records the run over
    starts 0-3 gave them (a start is keyed by its index), so a grid's start draws can be run
    in parts and merged."""
    later = dataclasses.replace(tiny_config.trials, first_start=2, starts=2)
    grid = trial_grid(dataclasses.replace(tiny_config, trials=later))
    assert {t.start for t in grid} == {2, 3} and len(grid) == len(trial_grid(tiny_config)) // 2
    picked = [t for t in grid if t.method == "NOSAL" and t.seed == 0][:4]
    assert {t.start for t in picked} == {2, 3}
    assert_records_of_the_whole_run(runner, picked, all_rows)


def test_a_grid_of_later_seeds_gives_those_seeds_records(runner, tiny_config, all_rows):
    """``trials.first_seed``: a run over seed 2 alone gives the records the run over seeds
    0-2 gave it (a seed is keyed by its index), so a finished run can be extended by seeds."""
    later = dataclasses.replace(tiny_config.trials, first_seed=2, seeds=1)
    grid = trial_grid(dataclasses.replace(tiny_config, trials=later))
    assert {t.seed for t in grid} == {2} and len(grid) == len(trial_grid(tiny_config)) // 3
    picked = [t for t in grid if t.method == "PRIOR"][5:9]
    assert_records_of_the_whole_run(runner, picked, all_rows)


def test_one_world_compiled_alone_starts_exactly_like_in_a_batch(runner, tiny_config):
    """A batch of one (its own compile) gives the same first observation, and the same belief
    and hit points up to float32 rounding at each array's scale (XLA may fuse differently for
    another batch shape; such last-bit differences can grow over a search, which is why every
    run pads to the chunk size). The shading of the colour image may differ by such rounding
    in a few values (on an AVX2 CPU, against one it was first checked on); what each pixel
    hit (geom ids, ranges) may not."""
    trials = chunk_trials(trial_grid(tiny_config), tiny_config.trials.chunk_size)[0]
    keys = jnp.stack([trial_key(0, t) for t in trials])
    many = SearchEnv(runner.search, runner.batch(trials), runner.params).reset(keys)
    one = SearchEnv(runner.search, runner.batch(trials[3:4]), runner.params).reset(keys[3:4])
    for a, b in zip(jax.tree.leaves(jax.tree.map(lambda x: x[3:4], many)), jax.tree.leaves(one)):
        if jnp.issubdtype(a.dtype, jax.dtypes.prng_key):
            a, b = jax.random.key_data(a), jax.random.key_data(b)
        if jnp.issubdtype(a.dtype, jnp.floating):
            finite = np.abs(np.asarray(b)[np.isfinite(b)])  # misses have range inf
            scale = max(1.0, float(np.max(finite, initial=0.0)))
            np.testing.assert_allclose(np.asarray(a), np.asarray(b), rtol=1e-6, atol=1e-6 * scale)
        elif a.dtype == jnp.uint8:  # the colour image
            assert np.mean(np.asarray(a) != np.asarray(b)) < 0.01
        else:
            np.testing.assert_array_equal(np.asarray(a), np.asarray(b))


def test_jitted_functions_do_not_retrace(runner, tiny_config, all_rows):
    fns = [runner.search.reset_batch, runner.search.cycle_batch]
    sizes = [[f._cache_size() for f in fn.compiled.values()] for fn in fns]
    assert all(sizes)
    chunk = chunk_trials(trial_grid(tiny_config), tiny_config.trials.chunk_size)[2]
    runner.run_trials(chunk)
    assert [[f._cache_size() for f in fn.compiled.values()] for fn in fns] == sizes


def test_belief_stays_normalised_and_finite(runner, tiny_config, all_rows):
    trials = chunk_trials(trial_grid(tiny_config), tiny_config.trials.chunk_size)[0]
    batch = runner.batch(trials)
    keys = jnp.stack([trial_key(0, t) for t in trials])
    final = run_batch(runner.search, batch, keys, runner.params, "NOSAL")
    b = np.asarray(final.belief.belief)
    assert np.all(np.isfinite(b)) and np.allclose(b.sum(axis=1), 1.0, atol=1e-4)
    assert np.all(np.asarray(final.progress.error) == 0)


def test_environment_api(runner, tiny_config, all_rows):
    trials = chunk_trials(trial_grid(tiny_config), tiny_config.trials.chunk_size)[0]
    env = SearchEnv(runner.search, runner.batch(trials), runner.params)
    state = env.reset(jnp.stack([trial_key(0, t) for t in trials]))
    assert state.obs.rgb.shape == (10, 18, 24, 3) and state.obs.rgb.dtype == jnp.uint8
    start = np.asarray(state.pose)
    state = env.step(state, jnp.tile(jnp.array([[0.5, 0.0]]), (10, 1)))
    turned = np.asarray(state.pose)
    active = ~np.asarray(state.terminated)
    assert np.all(np.asarray(state.progress.actions)[active] == 1)
    np.testing.assert_allclose((turned - start)[active, 2], 0.5, atol=0.03)
    np.testing.assert_allclose((turned - start)[active, :2], 0.0, atol=0.02)
    for _ in range(3):
        state = env.step(state, jnp.tile(jnp.array([[0.0, 1.0]]), (10, 1)))
    assert np.asarray(state.progress.truncated).dtype == bool
    assert np.all(np.asarray(state.progress.sim_time_s)[active] > 0)


TWO_ROOMS = [((4.5, 5.0, 1.0), (4.5, 0.1, 1.0)), ((15.6, 5.0, 1.0), (4.4, 0.1, 1.0))]
"""A wall across the room at y = 5 m with a 1.2 m door at x in [9, 10.2]."""


def two_room_records(runner, tiny_config) -> dict:
    """NOSAL in two rooms, the robot starting in the small one and the target in the large
    one (2 targets x 2 starts, padded to the chunk size): the first four records."""
    from avs_jax.world.batch import make_batch
    from avs_jax.world.room import layout_from_boxes

    targets = [(12.0, 9.0, 0.2), (6.0, 10.0, 0.2)]
    starts = [(3.0, 2.0, 0.0), (17.0, 2.5, 1.5)]
    layouts = [
        layout_from_boxes(TWO_ROOMS, np.array(t), np.array([s]), tiny_config.scene.furniture, 0.35)
        for t in targets
        for s in starts
    ]
    pad = tiny_config.trials.chunk_size  # the compiled batch shape of the other tests
    batch = make_batch(runner.template, layouts + [layouts[-1]] * (pad - 4), [0] * pad)
    keys = jax.random.split(jax.random.key(7), pad)
    final = run_batch(runner.search, batch, keys, runner.params, "NOSAL")
    rec = jax.tree.map(lambda x: x[:4], records(final, batch.info))
    found, actions, final_y = rec["found"], rec["actions"], np.round(rec["final_y"], 2)
    print(f"\ntwo rooms: found {found.tolist()}, actions {actions.tolist()}, final y {final_y}")
    return rec


def test_nosal_leaves_its_room_through_the_door_and_finds_the_target(runner, tiny_config):
    """The navigation stack takes the robot through the door (the straight-driving robot
    could not). Every robot ends in the far room; whether it finds the target within the tiny
    config's 40 actions is the search's part and varies with float rounding between
    processors."""
    rec = two_room_records(runner, tiny_config)
    assert np.all(rec["stalls"] == 0) and np.all(rec["error"] == 0)
    assert np.all(rec["final_y"] > 5.1)  # every robot went through the door
    assert rec["found"].sum() >= 2  # 2 of 4 on an AVX2 CPU, 3 of 4 where first checked


def test_an_occlusion_and_reachability_aware_search_runs_and_leaves_its_room():
    """With ``belief.occlusion_aware`` (the belief keeps what walls hid),
    ``planner.occlusion_aware`` (J reads its view table over the navigation map) and
    ``planner.reachability_aware`` (J's goal cost closes what the stack cannot reach) the
    search runs without error and every robot goes through the door. In this small world
    the robots also leave without J's two switches, so this checks the whole step (batch
    equals single, no retrace), not J's parts (tests/test_visibility.py,
    tests/test_planner.py and tests/test_navigation.py do that)."""
    from avs_jax.experiments import Runner

    from .conftest import TINY

    occlusion = ["belief.occlusion_aware=true", "planner.occlusion_aware=true"]
    config = load_config("paper.toml", TINY + occlusion + ["planner.reachability_aware=true"])
    occluded = Runner(config)
    rec = two_room_records(occluded, config)
    assert np.all(rec["error"] == 0)
    assert np.all(rec["final_y"] > 5.1)
    chunk = chunk_trials(trial_grid(config), config.trials.chunk_size)[0][:2]
    batched = occluded.run_trials(chunk)  # batch equals single with the view table too
    assert batched == [occluded.run_trials([t])[0] for t in chunk]
    fns = [occluded.search_for("NOSAL").reset_batch, occluded.search_for("NOSAL").cycle_batch]
    assert all(f._cache_size() == 1 for fn in fns for f in fn.compiled.values())
