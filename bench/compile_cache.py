"""A first and a second ``avs-jax run`` of one config with a fresh persistent compilation
cache: wall times side by side, the cache's size, and whether the records are identical.

    python bench/compile_cache.py [--config smoke.toml] [--set trials.seeds=1 ...]

Both runs are subprocesses with ``AVS_JAX_COMPILE_CACHE`` pointing at a new temporary folder,
so the first compiles everything and the second can load it.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from common import append_rows, device_description  # noqa: E402

from avs_jax import compile_cache  # noqa: E402
from avs_jax.usage import add_overrides_option  # noqa: E402


def timed_run(config: str, overrides: list[str], out: Path, cache: Path) -> float:
    sets = [x for o in overrides for x in ("--set", o)]
    env = {**os.environ, compile_cache.ENV: str(cache)}
    command = [sys.executable, "-m", "avs_jax", "run", config, *sets, "--out", str(out)]
    started = time.perf_counter()
    subprocess.run(command + ["--quiet"], env=env, check=True, capture_output=True)
    return time.perf_counter() - started


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--config", default="smoke.toml")
    add_overrides_option(ap)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        root = Path(tmp)
        first = timed_run(args.config, args.overrides, root / "first", root / "cache")
        files, size = compile_cache.size_of(root / "cache")
        second = timed_run(args.config, args.overrides, root / "second", root / "cache")
        same = (root / "first" / "trials.csv").read_bytes() == (
            root / "second" / "trials.csv"
        ).read_bytes()
    device = device_description()
    note = f"{args.config} {' '.join(args.overrides)}".strip()
    append_rows(
        [
            dict(
                bench="compile_cache",
                device=device,
                metric=f"run wall, {which}",
                size=1,
                median=f"{t:.1f}",
                unit="s",
                repeats=1,
                note=note,
            )
            for which, t in (("empty cache", first), ("second run", second))
        ]
    )
    print(f"device: {device}")
    print("| config | first run (empty cache) | second run | cache | records |")
    print("| --- | --- | --- | --- | --- |")
    print(
        f"| {args.config} | {first:.1f} s | {second:.1f} s | {files} files, {size / 1e6:.1f} MB "
        f"| {'identical' if same else 'DIFFER'} |"
    )


if __name__ == "__main__":
    main()
