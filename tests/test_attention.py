"""Saliency in the belief: projection, inhibition and fusion against numpy references on
hand-made cases; the saliency modes; the host AIM callback; the bottom-up methods end to
end and the replay of a TD trial."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from avs_jax import belief as bel
from avs_jax.attention.aim import aim_saliency, load_basis, threshold_percentile
from avs_jax.attention.backprojection import backproject, template_histogram
from avs_jax.attention.saliency import (
    BUILTIN_BASIS,
    HostAim,
    load_attention_basis,
    saliency_map,
)
from avs_jax.config import ConfigError
from avs_jax.methods import method_named

N, CELL, FLOOR = 20, 1.0, 0
CENTRES = bel.cell_centres(N, CELL)


def test_a_single_salient_pixel_lands_in_the_right_cell():
    f = np.zeros((4, 5), np.float32)
    f[2, 3] = 0.7
    points = np.zeros((4, 5, 3), np.float32)
    points[2, 3] = [6.4, 13.2, 0.8]
    geom = np.full((4, 5), 5, np.int32)
    stim = np.asarray(
        bel.project_saliency(jnp.asarray(f), jnp.asarray(points), jnp.asarray(geom), FLOOR, N, CELL)
    )
    want = np.zeros(N * N)
    want[13 * N + 6] = 0.7
    np.testing.assert_allclose(stim, want, atol=1e-7)


def test_floor_hits_misses_and_outside_points_are_dropped():
    f = np.ones((1, 4), np.float32)
    points = np.array(
        [[[3.5, 3.5, 0.0], [4.5, 4.5, 1.0], [25.0, 3.0, 1.0], [7.5, 7.5, 0.5]]], np.float32
    )
    geom = np.array([[FLOOR, -1, 3, 4]], np.int32)
    stim = np.asarray(
        bel.project_saliency(jnp.asarray(f), jnp.asarray(points), jnp.asarray(geom), FLOOR, N, CELL)
    )
    assert stim.sum() == 1.0 and stim[7 * N + 7] == 1.0


def crowded_view(seed: int, height: int = 12, width: int = 16):
    """Saliency, hits and geoms of a view whose pixels crowd into a dozen cells, with floor
    hits, misses and points outside the map among them."""
    rng = np.random.default_rng(seed)
    xy = rng.uniform(3.0, 17.0, 2) + rng.uniform(-2.0, 2.0, (height, width, 2))
    xy[0, :3] = [[-0.5, 4.0], [21.0, 3.0], [5.0, 20.5]]
    points = np.concatenate([xy, rng.uniform(0, 2, (height, width, 1))], -1).astype(np.float32)
    f = rng.gamma(0.5, 1.0, (height, width)).astype(np.float32)
    f[rng.random((height, width)) < 0.3] = 0.0
    geom = rng.integers(1, 50, (height, width)).astype(np.int32)
    geom[rng.random((height, width)) < 0.1] = FLOOR
    geom[1, :2] = -1
    return f, points, geom


def reference_projection(f, points, geom) -> np.ndarray:
    """(N·N,) float64 numpy sum of f over the cells of the non-floor hits inside the map."""
    cell = np.floor(points[..., :2].astype(np.float64) / CELL).astype(np.int64)
    keep = (f > 0) & (geom >= 0) & (geom != FLOOR) & np.all((cell >= 0) & (cell < N), -1)
    out = np.zeros(N * N)
    np.add.at(out, cell[keep][:, 1] * N + cell[keep][:, 0], f[keep].astype(np.float64))
    return out


@pytest.mark.parametrize("how", ["scatter", "matmul", "auto"])
def test_every_saliency_sum_matches_a_float64_sum_and_batch_as_single(how):
    views = [crowded_view(seed) for seed in range(3)]
    project = jax.jit(jax.vmap(lambda f, p, g: bel.project_saliency(f, p, g, FLOOR, N, CELL, how)))
    batch = np.asarray(project(*(jnp.asarray(np.stack(x)) for x in zip(*views))))
    for i, view in enumerate(views):
        want = reference_projection(*view)
        assert np.count_nonzero(want) >= 8 and want.sum() > 20
        np.testing.assert_allclose(batch[i], want, rtol=2e-6, atol=1e-5)
        single = bel.project_saliency(*(jnp.asarray(x) for x in view), FLOOR, N, CELL, how)
        np.testing.assert_allclose(batch[i], np.asarray(single), rtol=1e-6, atol=1e-6)
    with pytest.raises(ValueError, match="how = 'atomic'"):
        bel.project_saliency(*(jnp.asarray(x) for x in views[0]), FLOOR, N, CELL, "atomic")


def test_the_auto_saliency_sum_is_the_scatter_on_a_cpu_bit_for_bit():
    """``"auto"`` (the default) lowers to the scatter on a CPU, so every record made on a CPU
    with ``"scatter"`` is the record ``"auto"`` makes; the product differs from it in the
    last bits, which is what makes the check able to fail."""
    if jax.default_backend() != "cpu":
        pytest.skip(f"checks the CPU lowering; JAX runs on {jax.default_backend()}")
    big = (crowded_view(seed, 120, 160) for seed in range(3))  # hundreds of pixels a cell
    views = [jnp.asarray(np.stack(x)) for x in zip(*big)]

    def summed(how: str) -> np.ndarray:
        project = lambda f, p, g: bel.project_saliency(f, p, g, FLOOR, N, CELL, how)  # noqa: E731
        return np.asarray(jax.jit(jax.vmap(project))(*views))

    sums = {how: summed(how) for how in ("auto", "scatter", "matmul")}
    assert sums["auto"].tobytes() == sums["scatter"].tobytes()
    assert sums["matmul"].tobytes() != sums["scatter"].tobytes()


def reference_inhibit_and_fuse(b, stim, inh, pose, eps, d_max=3.0, d_min=0.4, norm="after"):
    c = np.asarray(CENTRES, np.float64)
    d = np.hypot(c[:, 0] - pose[0], c[:, 1] - pose[1])
    factor = np.clip(0.5 * d / (d_max - d_min), 0, 1)
    inh = np.where(stim > 0, inh * factor, inh)
    w = stim * inh
    if w.sum() == 0:
        return b, inh
    b_stim = w / w.sum() if norm == "after" else stim / stim.sum() * inh
    fused = (1 - eps) * b + eps * b_stim
    return fused / fused.sum(), inh


@pytest.mark.parametrize("norm", ["after_inhibition", "before_inhibition"])
def test_inhibition_and_fusion_match_numpy(norm):
    rng = np.random.default_rng(0)
    b = rng.random(N * N)
    b /= b.sum()
    inh = np.ones(N * N)
    pose = np.array([5.0, 5.0, 0.3])
    b32, inh32 = jnp.asarray(b, jnp.float32), jnp.asarray(inh, jnp.float32)
    for _ in range(4):
        stim = np.where(rng.random(N * N) < 0.1, rng.random(N * N), 0.0)
        inh32 = bel.inhibit(
            inh32,
            jnp.asarray(stim, jnp.float32),
            jnp.asarray(pose, jnp.float32),
            CENTRES,
            jnp.float32(3.0),
            jnp.float32(0.4),
        )
        stim32 = jnp.asarray(stim, jnp.float32)
        b32, ok = bel.fuse_stimulus(b32, stim32, inh32, jnp.float32(0.3), norm)
        b, inh = reference_inhibit_and_fuse(b, stim, inh, pose, 0.3, norm=norm.split("_")[0])
        assert bool(ok)
        np.testing.assert_allclose(np.asarray(inh32), inh, rtol=1e-5, atol=1e-7)
        np.testing.assert_allclose(np.asarray(b32), b, rtol=1e-4, atol=1e-8)
        pose = pose + [1.5, 0.5, 0.0]


def test_a_fully_inhibited_cell_gets_no_stimulus_mass():
    cell = 5 * N + 5  # the robot stands on it: distance 0, inhibition factor 0
    stim = jnp.zeros(N * N).at[cell].set(1.0).at[15 * N + 15].set(1.0)
    pose = jnp.array([5.5, 5.5, 0.0])
    inh = bel.inhibit(jnp.ones(N * N), stim, pose, CENTRES, jnp.float32(3.0), jnp.float32(0.4))
    assert float(inh[cell]) == 0.0 and float(inh[15 * N + 15]) == 1.0
    b0 = bel.uniform_prior(N)
    b1, _ = bel.fuse_stimulus(b0, stim, inh, jnp.float32(0.3))
    assert abs(float(b1[cell]) - 0.7 / (N * N)) < 1e-7  # only the (1 - ε) share
    assert float(b1[15 * N + 15]) > float(b0[15 * N + 15])
    only_inhibited = jnp.zeros(N * N).at[cell].set(1.0)
    b2, ok = bel.fuse_stimulus(b0, only_inhibited, inh, jnp.float32(0.3))
    assert bool(ok) and np.array_equal(np.asarray(b2), np.asarray(b0))


def test_only_inhibition_before_normalising_lets_a_lone_stimulus_fade():
    """A lone stimulus cell seen again and again from close by: normalised after the
    inhibition it keeps the whole ε share each time; normalised before, its lift falls with
    its inhibition, by the factor ½ d / (d_max − d_min) (about 0.41 here) per view."""
    cell = 5 * N + 7
    stim = jnp.zeros(N * N).at[cell].set(0.2)
    pose = jnp.array([5.5, 6.2, 0.0])
    d = float(jnp.hypot(CENTRES[cell, 0] - pose[0], CENTRES[cell, 1] - pose[1]))
    lifts = {}
    for norm in ("after_inhibition", "before_inhibition"):
        inh, lift = jnp.ones(N * N), []
        for _ in range(3):
            inh = bel.inhibit(inh, stim, pose, CENTRES, jnp.float32(3.0), jnp.float32(0.4))
            b, ok = bel.fuse_stimulus(bel.uniform_prior(N), stim, inh, jnp.float32(0.3), norm)
            assert bool(ok)
            lift.append(float(b[cell]))
        lifts[norm] = lift
    factor = 0.5 * d / 2.6
    uniform = 1.0 / (N * N)
    for got in lifts["after_inhibition"]:
        assert abs(got - (0.7 * uniform + 0.3)) < 1e-6
    for k, got in enumerate(lifts["before_inhibition"]):
        w = 0.3 * factor ** (k + 1)
        assert abs(got - (0.7 * uniform + w) / (0.7 + w)) < 1e-6


def test_modes_combine_as_documented():
    rng = np.random.default_rng(1)
    rgb = rng.integers(0, 256, (12, 16, 3), np.uint8)
    rgb[4:8, 4:8] = [220, 20, 15]
    hist = template_histogram(np.full((3, 3, 3), [220, 20, 15], np.uint8))
    info = np.zeros((12, 16), np.float32)
    info[2:6, 2:6] = 3.0
    bp = np.asarray(backproject(rgb, hist))
    a, w = jnp.float32(0.2), jnp.float32(0.8)
    td = np.asarray(saliency_map(method_named("TD"), jnp.asarray(rgb), None, hist, a, w))
    np.testing.assert_allclose(td, bp)
    bu = np.asarray(
        saliency_map(method_named("BU"), jnp.asarray(rgb), jnp.asarray(info), None, a, w)
    )
    np.testing.assert_allclose(bu, info / 3.0)
    both = np.asarray(
        saliency_map(method_named("BU+TD"), jnp.asarray(rgb), jnp.asarray(info), hist, a, w)
    )
    want = 0.2 * info / 3.0 + 0.8 * bp
    np.testing.assert_allclose(both, want / want.max(), rtol=1e-6)
    masked = np.asarray(
        saliency_map(method_named("BU+BU*TD"), jnp.asarray(rgb), jnp.asarray(info), hist, a, w)
    )
    want = 0.2 * info / 3.0 + 0.8 * bp * (info > 0)
    np.testing.assert_allclose(masked, want / want.max(), rtol=1e-6)
    assert masked[7, 7] == 0.0 and both[7, 7] > 0  # red outside the AIM mask: only BU+TD


def test_unknown_method_is_refused():
    with pytest.raises(ValueError, match="method 'FOO' is unknown; allowed: NOSAL"):
        method_named("FOO")
    with pytest.raises(ConfigError, match="attention.basis = 'missing.npz'"):
        load_attention_basis("missing.npz")


def test_host_aim_under_vmap_equals_direct_aim_and_skips_inactive_worlds():
    basis = load_basis(BUILTIN_BASIS, dtype=np.float64)
    host = HostAim(basis, bins=100, th_aim=0.9, workers=2)
    rng = np.random.default_rng(2)
    images = rng.integers(0, 256, (3, 30, 40, 3), np.uint8)
    active = np.array([True, False, True])

    def one(rgb, act):
        shape = jax.ShapeDtypeStruct((30, 40), jnp.float32)
        return jax.pure_callback(host, shape, rgb, act, vmap_method="expand_dims")

    out = np.asarray(jax.jit(jax.vmap(one))(images, active))
    for i in (0, 2):
        want = threshold_percentile(aim_saliency(images[i], basis, bins=100), 0.9)
        np.testing.assert_allclose(out[i], want, rtol=1e-6)
    assert not out[1].any() and out[0].any()


def test_the_bottom_up_methods_run_end_to_end(tmp_path):
    """BU, BU+TD and BU+BU*TD through ``avs-jax run`` (NOSAL, PRIOR and TD run end to end
    in the replay test below, tests/test_td_against_nosal.py and tests/test_search.py)."""
    from avs_jax.cli import main
    from avs_jax.experiments import read_csv

    from .conftest import AIM_CAMERA, TINY

    sets = [x for o in TINY + AIM_CAMERA for x in ("--set", o)]
    code = main(
        [
            "run",
            "paper.toml",
            *sets,
            "--set",
            "trials.methods=['BU','BU+TD','BU+BU*TD']",
            "--set",
            "trials.layouts=1",
            "--set",
            "trials.starts=2",
            "--set",
            "trials.seeds=2",
            "--set",
            "trials.max_actions=4",
            "--set",
            "trials.chunk_size=4",
            "--out",
            str(tmp_path / "all"),
            "--quiet",
        ]
    )
    assert code == 0
    rows = read_csv(tmp_path / "all" / "trials.csv")
    assert [r["method"] for r in rows] == [m for m in ("BU", "BU+TD", "BU+BU*TD") for _ in range(4)]
    assert all(r["error"] == 0 and 0 <= r["actions"] <= 4 for r in rows)


def test_the_matmul_saliency_sum_runs_a_search_end_to_end(tmp_path):
    from avs_jax.cli import main
    from avs_jax.config import load_config, static_of
    from avs_jax.experiments import expected_trials, read_csv

    from .conftest import AIM_CAMERA, TINY

    extra = ["belief.saliency_sum=matmul", "trials.methods=['BU+TD']", "trials.layouts=1"]
    extra += ["trials.starts=2", "trials.max_actions=4", "trials.chunk_size=2"]
    config = load_config("paper.toml", TINY + AIM_CAMERA + extra)
    assert static_of(config).saliency_sum == "matmul"
    sets = [x for o in TINY + AIM_CAMERA + extra for x in ("--set", o)]
    assert main(["run", "paper.toml", *sets, "--out", str(tmp_path / "run"), "--quiet"]) == 0
    rows = read_csv(tmp_path / "run" / "trials.csv")
    assert len(rows) == expected_trials(config) >= 2
    assert all(r["error"] == 0 and 1 <= r["actions"] <= 4 for r in rows)


def test_replay_reproduces_a_trial_and_draws_it(tmp_path):
    import cv2

    from avs_jax.experiments import Runner, read_csv, run_experiment, trial_grid
    from avs_jax.viz import record_trial, trial_figure

    from .conftest import tiny_with

    config = tiny_with(
        "trials.methods=['TD', 'PRIOR']",
        "trials.layouts=1",
        "trials.starts=1",
        "trials.seeds=2",
        "trials.max_actions=6",
        "trials.chunk_size=2",
    )
    rows = run_experiment(config, tmp_path / "run", progress=False)
    runner = Runner(config)
    frames = record_trial(runner, trial_grid(config)[1])
    assert frames[0].actions == 0 and frames[-1].actions == rows[1]["actions"]
    np.testing.assert_allclose(
        frames[-1].pose[:2], [rows[1]["final_x"], rows[1]["final_y"]], atol=1e-5
    )
    figure = trial_figure(runner, trial_grid(config)[1], frames, steps=3)
    assert figure.shape[2] == 3 and figure.shape[1] == 3 * 204
    assert cv2.imwrite(str(tmp_path / "fig.png"), figure)
    assert read_csv(tmp_path / "run" / "trials.csv") == rows

    from avs_jax.cli import main

    png, mp4 = tmp_path / "compare.png", tmp_path / "trial.mp4"
    args = ["replay", str(tmp_path / "run"), "--trial", "1", "--steps", "3"]
    assert main(args + ["--out", str(png), "--compare", "--video", str(mp4)]) == 0
    both = cv2.imread(str(png))
    assert both.shape[0] == 2 * figure.shape[0]  # TD and PRIOR on trial 1's configuration
    video = cv2.VideoCapture(str(mp4))
    assert int(video.get(cv2.CAP_PROP_FRAME_COUNT)) == len(frames)
    assert main(args) == 2  # neither --out nor --video
