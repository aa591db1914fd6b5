"""Checkpoints inside a chunk: a chunk's batched search state saved while it runs, so that a
run killed mid-chunk (a time limit, a lost machine) goes on from its last checkpoint instead
of starting the chunk again.

A chunk's state is a pytree of arrays (:class:`avs_jax.search_state.SearchState`), and a
decision cycle is a pure function of it, so the state after ``k`` cycles, saved and loaded
bit for bit, continues exactly as the uninterrupted run would on the same compiled program:
same records, same traces. The file is ``chunks/chunk_NNNNN.state.npz`` beside the chunk's
CSV (compressed, as the belief grids and masks are mostly constant, and written atomically,
so a kill leaves the previous checkpoint whole); it holds every leaf
of the state (PRNG keys as their key data), the cycles done, the chunk's trial ids and
method, and, for a traced run, the trace rows so far. It is deleted once the chunk's CSV is
written.
"""

from __future__ import annotations

import io
import json
import time
import zipfile
from collections.abc import Callable, Sequence
from pathlib import Path

import jax
import numpy as np

from avs_jax.config import ConfigError
from avs_jax.files import write_atomic
from avs_jax.search_state import SearchState

FORMAT = 1
"""Version of the checkpoint file's layout; a file of another version is refused."""


def _is_key(leaf: jax.Array) -> bool:
    return jax.dtypes.issubdtype(leaf.dtype, jax.dtypes.prng_key)


def _plain(leaf):
    """A leaf as plain numbers: a PRNG key array as its key data, anything else as it is."""
    return jax.random.key_data(leaf) if _is_key(leaf) else leaf


def state_arrays(state: SearchState) -> list[np.ndarray]:
    """The state's leaves in tree order, copied to the host (keys as their uint32 data)."""
    return [np.asarray(_plain(x)) for x in jax.tree.leaves(state)]


def state_from_arrays(arrays: Sequence[np.ndarray], like: SearchState, where: str) -> SearchState:
    """A state with ``like``'s structure, placement and key type holding ``arrays``.
    ``like`` comes out of a jitted function, so every leaf is a ``jax.Array``.

    Raises:
      ConfigError: the arrays do not fit ``like`` (count, shapes or dtypes), naming ``where``.
    """
    leaves, tree = jax.tree.flatten(like)
    if len(arrays) != len(leaves):
        raise ConfigError(
            f"{where} holds {len(arrays)} arrays, the search state has {len(leaves)}: it was "
            "saved by another version; delete it to run the chunk again from its start"
        )
    out = []
    for i, (a, leaf) in enumerate(zip(arrays, leaves)):
        want = _plain(leaf)
        if a.shape != want.shape or a.dtype != want.dtype:
            raise ConfigError(
                f"{where}: array {i} is {a.dtype}{list(a.shape)}, the search state's is "
                f"{want.dtype}{list(want.shape)}; delete it to run the chunk again from its start"
            )
        placed = jax.device_put(a, want.sharding)
        if _is_key(leaf):
            placed = jax.random.wrap_key_data(placed, impl=jax.random.key_impl(leaf))
        out.append(placed)
    return jax.tree.unflatten(tree, out)


class ChunkCheckpoint:
    """Saves one chunk's state at most every ``every_s`` seconds of wall time, and loads it.

    Args:
      path: the checkpoint file (``chunks/chunk_NNNNN.state.npz``).
      trial_ids: the chunk's trial ids in batch order (padding left out); method: its method.
        Both are checked when the file is loaded.
      every_s: seconds of wall time between saves (0: after every cycle).
      clock: the time source (for tests).
    """

    def __init__(
        self,
        path: Path,
        trial_ids: Sequence[int],
        method: str,
        every_s: float,
        clock: Callable[[], float] = time.monotonic,
    ):
        self.path, self.every_s, self.clock = Path(path), float(every_s), clock
        self.ident = {"trial_ids": [int(t) for t in trial_ids], "method": method}
        self.saved_at = clock()
        self.saves = 0

    def due(self) -> bool:
        """Whether ``every_s`` has passed since the last save (or since the chunk began)."""
        return self.clock() - self.saved_at >= self.every_s

    def save(self, cycles: int, state: SearchState, extra: dict | None = None) -> None:
        """Write the state after ``cycles`` decision cycles (and JSON-able ``extra``)."""
        meta = {"format": FORMAT, "cycles": int(cycles), **self.ident, "extra": extra or {}}
        arrays = {f"leaf_{i:04d}": a for i, a in enumerate(state_arrays(state))}
        buffer = io.BytesIO()
        np.savez_compressed(buffer, meta=np.array(json.dumps(meta)), **arrays)
        write_atomic(self.path, buffer.getvalue())
        self.saved_at = self.clock()
        self.saves += 1

    def load(self, like: SearchState) -> tuple[int, SearchState, dict] | None:
        """(cycles done, state, extra) from the file, shaped and placed like ``like`` (the
        chunk's state after its first observation); None without a file.

        Raises:
          ConfigError: a file that does not open, or of another format, chunk or state.
        """
        if not self.path.exists():
            return None
        where = str(self.path)
        try:
            with np.load(self.path, allow_pickle=False) as f:
                meta = json.loads(str(f["meta"]))
                names = sorted(k for k in f.files if k.startswith("leaf_"))
                arrays = [f[k] for k in names]
        except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile) as e:
            raise ConfigError(
                f"{where} is not a chunk checkpoint ({e}); delete it to run the chunk again "
                "from its start"
            ) from None
        if meta.get("format") != FORMAT:
            raise ConfigError(
                f"{where} has checkpoint format {meta.get('format')!r}, this version reads "
                f"{FORMAT}; delete it to run the chunk again from its start"
            )
        held = {k: meta.get(k) for k in self.ident}
        if held != self.ident:
            raise ConfigError(
                f"{where} is the checkpoint of {held['method']} trials {held['trial_ids']}, not "
                f"of this chunk's {self.ident['method']} trials {self.ident['trial_ids']}; "
                "delete it to run the chunk again from its start"
            )
        return int(meta["cycles"]), state_from_arrays(arrays, like, where), meta["extra"]

    def remove(self) -> None:
        """Delete the file (the chunk has finished)."""
        self.path.unlink(missing_ok=True)
