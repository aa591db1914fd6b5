"""Attention speed: AIM maps per second on the host (1 worker vs all cores; FFT vs direct
cv2.filter2D correlation, side by side) for the robot's image size, and the backprojection's
rate on the default device.

    python bench/aim.py [--width 160 --height 120] [--images 32]
"""

from __future__ import annotations

import argparse
import itertools
import os
import sys
import time
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import append_rows, device_description, median_seconds, print_table  # noqa: E402

from avs_jax.attention.aim import CORRELATIONS, AimPool, load_basis  # noqa: E402
from avs_jax.attention.backprojection import backproject, template_histogram  # noqa: E402
from avs_jax.attention.saliency import BUILTIN_BASIS  # noqa: E402


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--width", type=int, default=160)
    ap.add_argument("--height", type=int, default=120)
    ap.add_argument("--images", type=int, default=32)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--batches", type=int, nargs="+", default=[1, 256, 4096])
    args = ap.parse_args()
    rng = np.random.default_rng(0)
    images = rng.integers(0, 256, (args.images, args.height, args.width, 3), np.uint8)
    basis = load_basis(BUILTIN_BASIS, dtype=np.float64)
    size = f"{args.width}x{args.height}"
    host = f"{os.cpu_count()} host cores"
    rows = []
    for correlation, workers in itertools.product(CORRELATIONS, sorted({1, os.cpu_count() or 1})):
        with AimPool(basis, workers=workers, correlation=correlation) as pool:
            pool(images[:2])
            times = []
            for _ in range(args.repeats):
                t = time.perf_counter()
                pool(images)
                times.append(time.perf_counter() - t)
        t = float(np.median(times))
        rows.append(
            dict(
                bench="aim",
                device=host,
                metric="AIM maps/s",
                size=workers,
                median=args.images / t,
                unit="1/s",
                repeats=args.repeats,
                note=f"{size}, workers={workers}, {correlation} correlation, 25 filters 21x21x3",
            )
        )
    hist = template_histogram(np.full((4, 4, 3), [220, 20, 15], np.uint8))
    bp = jax.jit(jax.vmap(lambda im: backproject(im, hist)))
    for batch in args.batches:
        ims = jnp.asarray(rng.integers(0, 256, (batch, args.height, args.width, 3), np.uint8))
        bp.lower(ims).compile()
        t = median_seconds(lambda ims=ims: bp(ims), args.repeats * 3)
        rows.append(
            dict(
                bench="aim",
                device=device_description(),
                metric="backprojections/s",
                size=batch,
                median=batch / t,
                unit="1/s",
                repeats=args.repeats * 3,
                note=f"{size}, 64 bins",
            )
        )
    print_table("attention", rows)
    append_rows(rows)


if __name__ == "__main__":
    main()
