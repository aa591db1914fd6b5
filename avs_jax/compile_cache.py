"""JAX's persistent compilation cache, on by default for every ``avs-jax`` command.

A search compiles for minutes on a CPU; with the cache a second run of the same config (the
same shapes, the same static settings, the same JAX and device) loads the compiled programs
instead. The folder is, in this order:

- ``$AVS_JAX_COMPILE_CACHE`` if set: a folder, or ``off`` (also ``0``, ``false``, ``no`` or
  empty) to run without a cache;
- ``$JAX_COMPILATION_CACHE_DIR`` if set (JAX's own setting, left as it is);
- ``$XDG_CACHE_HOME/avs_jax/jax``, else ``~/.cache/avs_jax/jax``.

``avs-jax cache`` says which folder is used and how large it is; ``avs-jax cache --clear``
empties it. Entries are keyed by JAX on the program, its compile options, the JAX and
jaxlib versions and the device, so a stale entry is never used, only left behind.
"""

from __future__ import annotations

import argparse
import os
import shutil
from pathlib import Path

ENV = "AVS_JAX_COMPILE_CACHE"
"""The environment variable that names the cache folder, or ``off``."""

OFF = ("off", "0", "false", "no", "")
"""Values of :data:`ENV` that turn the cache off (case and surrounding blanks ignored; an empty
value too, which would otherwise mean the working folder)."""

MIN_COMPILE_SECONDS = 0.5
"""Programs that compile faster than this are not written (JAX's default is 1 s; the search's
small stages take a fraction of a second each, but there are many)."""


def cache_dir(environ: dict[str, str] | None = None) -> Path | None:
    """The cache folder the environment asks for (see the module's text), or None for off."""
    env = os.environ if environ is None else environ
    named = env.get(ENV)
    if named is not None:
        return None if named.strip().lower() in OFF else Path(named).expanduser()
    if env.get("JAX_COMPILATION_CACHE_DIR"):
        return Path(env["JAX_COMPILATION_CACHE_DIR"]).expanduser()
    base = env.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base).expanduser() / "avs_jax" / "jax"


def enable(folder: Path | None = None) -> Path | None:
    """Point JAX's persistent compilation cache at ``folder`` (default :func:`cache_dir`);
    returns the folder, or None when the cache is off. Call before the first compile."""
    folder = cache_dir() if folder is None else folder
    if folder is None:
        return None
    import jax

    jax.config.update("jax_compilation_cache_dir", str(folder))
    jax.config.update("jax_persistent_cache_min_compile_time_secs", MIN_COMPILE_SECONDS)
    return folder


def size_of(folder: Path) -> tuple[int, int]:
    """(files, bytes) under ``folder`` (0, 0 if it does not exist)."""
    files = [p for p in folder.rglob("*") if p.is_file()] if folder.is_dir() else []
    return len(files), sum(p.stat().st_size for p in files)


def main(argv: list[str]) -> int:
    """``avs-jax cache [--clear]``: print the cache folder and its size, or empty it."""
    p = argparse.ArgumentParser(
        prog="avs-jax cache",
        description="Show or clear the persistent compilation cache that every avs-jax "
        f"command uses (${ENV}: a folder, or 'off').",
    )
    p.add_argument("--clear", action="store_true", help="delete every cached program")
    args = p.parse_args(argv)
    folder = cache_dir()
    if folder is None:
        print(f"compilation cache: off (${ENV}={os.environ[ENV]})")
        return 0
    files, size = size_of(folder)
    if args.clear:
        if folder.is_dir():
            shutil.rmtree(folder)
        print(f"compilation cache {folder}: cleared ({files} files, {size / 1e6:.1f} MB)")
        return 0
    print(f"compilation cache {folder}: {files} files, {size / 1e6:.1f} MB")
    return 0
