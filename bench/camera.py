"""Camera: plain mjx.ray render vs the culled render, images per second vs worlds and size.

For each image size and world count, B reference layouts of the scene family are batched
(``make_batch``), one random free pose per world is drawn, and both renders are vmapped over
the worlds, compiled (``.lower().compile()``) and timed (median of ``--repeats``, results
blocked until ready). The culled render's overflow (tiles where culling may have dropped a
hit) and crowded tiles (more candidates than the quota) are printed with it.

    python bench/camera.py [--family office] [--worlds 1 9] [--sizes 160x120 64x48]
                           [--repeats 3] [--set camera.quota_box=64]
"""

from __future__ import annotations

import argparse
import dataclasses
import functools
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import jax  # noqa: E402
import jax.numpy as jnp  # noqa: E402
import numpy as np  # noqa: E402
from common import append_rows, device_description, median_seconds, print_table  # noqa: E402
from mujoco import mjx  # noqa: E402

from avs_jax.config import Static, load_config  # noqa: E402
from avs_jax.experiments import Runner  # noqa: E402
from avs_jax.scene_tools import random_poses  # noqa: E402
from avs_jax.sensing.camera import render  # noqa: E402
from avs_jax.sensing.culling import render_culled_stats  # noqa: E402
from avs_jax.usage import add_overrides_option  # noqa: E402
from avs_jax.world.batch import WorldBatch, make_batch  # noqa: E402
from avs_jax.world.physics import place_robot  # noqa: E402


def batch_of(runner: Runner, worlds: int) -> tuple[WorldBatch, jax.Array]:
    """Reference layouts 0..worlds-1 batched, and one (B, 3) random free pose per world."""
    layouts = [runner.layout(i, 0, 0) for i in range(worlds)]
    poses = np.stack([random_poses(lay, 1, 0.3, 11, i)[0] for i, lay in enumerate(layouts)])
    return make_batch(runner.template, layouts, [0] * worlds), jnp.asarray(poses)


def shooter(batch: WorldBatch, static: Static, culled: bool):
    """A jitted function (model, (B, 3) poses) -> (Observation, overflow, crowded) per world;
    overflow and crowded are zeros for the plain render."""
    tpl = batch.template

    def one(model: mjx.Model, pose: jax.Array):
        data = place_robot(model, mjx.make_data(model), pose)
        if not culled:
            zero = jnp.zeros((), jnp.int32)
            return render(model, data, pose, static, tpl.floor_id, tpl.robot_body), zero, zero
        obs, stats = render_culled_stats(model, data, pose, static, tpl.floor_id, tpl.robot_body)
        return obs, stats.overflow, stats.crowded

    return jax.jit(jax.vmap(one, in_axes=(batch.in_axes, 0)))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--config", default="paper.toml")
    ap.add_argument("--family", default="office")
    ap.add_argument("--worlds", type=int, nargs="+", default=[1, 9])
    ap.add_argument("--sizes", nargs="+", default=["160x120", "64x48"], help="WxH")
    ap.add_argument("--repeats", type=int, default=3)
    add_overrides_option(ap)
    args = ap.parse_args()
    config = load_config(
        args.config,
        args.overrides
        + [
            f"scene.family={args.family}",
            'trials.methods=["NOSAL"]',
            f"trials.layouts={max(args.worlds)}",
        ],
    )
    runner = Runner(config)
    rows = []
    for size in args.sizes:
        w, h = (int(v) for v in size.split("x"))
        static = dataclasses.replace(runner.static, image_width=w, image_height=h)
        for worlds in args.worlds:
            batch, poses = batch_of(runner, worlds)
            seconds, outs = {}, {}
            for culled in (False, True):
                fn = shooter(batch, static, culled).lower(batch.model, poses).compile()
                call = functools.partial(fn, batch.model, poses)
                seconds[culled] = median_seconds(call, args.repeats)
                outs[culled] = call()
            overflow, crowded = int(outs[True][1].sum()), int(outs[True][2].sum())
            same = float(np.mean(np.asarray(outs[True][0].geom) == np.asarray(outs[False][0].geom)))
            note = (
                f"{args.family}, tiles {static.cull_tiles}, quotas {static.cull_quotas}, "
                f"speed-up {seconds[False] / seconds[True]:.2f}x, overflow {overflow}, "
                f"crowded {crowded}, same geom {same:.5f}"
            )
            for culled, name in ((False, "plain"), (True, "culled")):
                rows.append(
                    dict(
                        bench="camera",
                        device=device_description(),
                        metric=f"{name} render s, {w}x{h}",
                        size=worlds,
                        median=seconds[culled],
                        unit="s",
                        repeats=args.repeats,
                        note=note,
                    )
                )
            print(f"{w}x{h}, {worlds} worlds: {note}", flush=True)
    print_table("camera", rows)
    append_rows(rows)


if __name__ == "__main__":
    main()
