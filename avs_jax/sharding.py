"""Scale-out: worlds sharded over local devices, trial chunks shared out between processes.

**Devices.** A batch's world axis (the model's batched geom fields, :class:`WorldInfo`, the
PRNG keys and so the :class:`SearchState` computed from them) is split over a 1-D
:class:`jax.sharding.Mesh` of local devices with the axis name :data:`WORLDS`; everything else
(the unbatched model fields, :class:`Params`) is replicated. Inputs are placed with
:func:`jax.device_put`; the search functions see the split (:func:`mesh_of`) and run their
vmapped one-world program on every device for its own B / N worlds (:func:`per_device`), with
no communication between devices; a batch compiles once per (shape, mesh), and the outputs stay
split like the inputs, so the next call does not compile again.

**Processes.** The run's order of chunks is dealt out a round of n chunks at a time, one
chunk of each round to each of the n processes, each chunk to the process that holds the
fewest chunks of its method so far (:func:`deal_chunks`); process k runs its share on its own
local devices (no communication between processes), into
``OUT/shard-{k}-of-{n}/``, a normal run folder. The process index and count come from
``--process-index``/``--process-count``, else from the environment variables
``JAX_PROCESS_ID``/``JAX_NUM_PROCESSES``, else (with ``--coordinator ADDR``) from
:func:`jax.distributed.initialize`, which can also detect them on SLURM, Open MPI and other
cluster environments.
"""

from __future__ import annotations

import os
import re
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

import jax
import numpy as np
from jax.sharding import Mesh, NamedSharding, PartitionSpec

from avs_jax.config import ConfigError
from avs_jax.world.batch import BATCHED_FIELDS, WorldBatch

WORLDS = "worlds"
"""Name of the mesh axis the worlds are split over."""

SHARD_DIR = re.compile(r"^shard-(\d+)-of-(\d+)$")
"""Folder name of one process's result shard inside a run's output folder."""


# --- devices --------------------------------------------------------------------------------


def check_devices(devices: int | None) -> int:
    """The number of local devices to use: ``devices``, or all of them for None.

    Raises:
      ConfigError: naming ``--devices``, the value and the allowed range, if ``devices`` is not
        in 1..jax.local_device_count().
    """
    available = jax.local_device_count()
    if devices is None:
        return available
    if isinstance(devices, bool) or not isinstance(devices, int) or not 1 <= devices <= available:
        kind = jax.local_devices()[0].platform
        raise ConfigError(
            f"--devices = {devices!r} is not allowed: must be in 1..{available} "
            f"(this process sees {available} local {kind} device{'s' * (available > 1)})"
        )
    return devices


def make_world_mesh(devices: int | None = None) -> Mesh:
    """A 1-D mesh with axis :data:`WORLDS` over the first ``devices`` local devices (all for
    None), checked by :func:`check_devices`."""
    n = check_devices(devices)
    return Mesh(np.array(jax.local_devices()[:n]), (WORLDS,))


def mesh_size(mesh: Mesh | None) -> int:
    """Devices in the mesh (1 without one)."""
    return 1 if mesh is None else int(mesh.devices.size)


def padded_size(trials: int, pad_to: int, devices: int) -> int:
    """Batch size for ``trials`` worlds: at least ``pad_to`` and ``trials``, rounded up to a
    multiple of ``devices`` so that every device gets the same number of worlds."""
    size = max(trials, pad_to, 1)
    return -(-size // devices) * devices


def worlds_sharding(mesh: Mesh) -> NamedSharding:
    """Leading (world) axis split over the mesh, other axes whole."""
    return NamedSharding(mesh, PartitionSpec(WORLDS))


def replicated(mesh: Mesh) -> NamedSharding:
    """A full copy on every device of the mesh."""
    return NamedSharding(mesh, PartitionSpec())


def shard_worlds(tree, mesh: Mesh):
    """Place every array leaf (leading axis B, a multiple of the mesh size) split over the
    mesh along that axis; PRNG key arrays included."""
    return jax.device_put(tree, worlds_sharding(mesh))


def replicate(tree, mesh: Mesh):
    """Place every array leaf of ``tree`` (e.g. :class:`Params`) on every device of the mesh."""
    return jax.device_put(tree, replicated(mesh))


def shard_batch(batch: WorldBatch, mesh: Mesh) -> WorldBatch:
    """The batch with its world axis split over the mesh.

    The model's :data:`BATCHED_FIELDS` (B, ngeom, ...) and every :class:`WorldInfo` field
    (B, ...) are split along B; the model's other fields are replicated.
    """
    if batch.size % mesh_size(mesh):
        raise ValueError(f"{batch.size} worlds do not divide over {mesh_size(mesh)} devices")
    model = replicate(batch.model, mesh)
    model = model.tree_replace(
        {k: shard_worlds(getattr(batch.model, k), mesh) for k in BATCHED_FIELDS}
    )
    info = shard_worlds(batch.info, mesh)
    return WorldBatch(batch.template, model, batch.in_axes, info)


def mesh_of(x: jax.Array) -> Mesh | None:
    """The mesh ``x``'s leading (world) axis is split over, or None if it is not split."""
    sharding = x.sharding
    if isinstance(sharding, NamedSharding) and sharding.spec[:1] == (WORLDS,):
        return sharding.mesh
    return None


def per_device(fn: Callable, mesh: Mesh, model_axes, split_args: tuple[bool, ...]) -> Callable:
    """``fn(model, *args)`` (vmapped over worlds) run by every device of the mesh on its own
    worlds, with :func:`jax.shard_map`.

    ``model_axes`` is the model's vmap axes (0: batched, None: shared); the batched model
    fields and each argument whose ``split_args`` entry is true are split along their leading
    axis, the others (the params) and the shared model fields are whole on every device, and
    every output is split along its leading axis. Each device thus runs the one-world program
    vmapped over its B / N worlds, with no communication between devices (jit's own
    propagation through the vmapped while loops would instead synchronise all devices at
    every iteration to combine their loop conditions).
    """
    split, whole = PartitionSpec(WORLDS), PartitionSpec()
    model_specs = jax.tree.map(
        lambda a: whole if a is None else split, model_axes, is_leaf=lambda a: a is None
    )
    in_specs = (model_specs,) + tuple(split if s else whole for s in split_args)
    return jax.shard_map(fn, mesh=mesh, in_specs=in_specs, out_specs=split, check_vma=False)


# --- processes ------------------------------------------------------------------------------


def _int_option(value, name: str) -> int:
    try:
        return int(value)
    except (TypeError, ValueError):
        raise ConfigError(f"{name} = {value!r} is not allowed: must be an integer") from None


def check_processes(index, count, index_name="--process-index", count_name="--process-count"):
    """(k, n) checked: n >= 1 and 0 <= k < n; errors name the option and the allowed range."""
    k, n = _int_option(index, index_name), _int_option(count, count_name)
    if n < 1:
        raise ConfigError(f"{count_name} = {n} is not allowed: must be >= 1")
    if not 0 <= k < n:
        raise ConfigError(
            f"{index_name} = {k} is not allowed: must be in 0..{n - 1} ({count_name} = {n})"
        )
    return k, n


def resolve_processes(
    index: int | None = None,
    count: int | None = None,
    coordinator: str | None = None,
    env: Mapping[str, str] | None = None,
) -> tuple[int, int]:
    """This process's (index k, count n) for a multi-process run; (0, 1) for a plain run.

    Given both ``index`` and ``count`` (the command-line options) they are used; else the
    environment's ``JAX_PROCESS_ID`` and ``JAX_NUM_PROCESSES``. With ``coordinator``
    (host:port of process 0), :func:`jax.distributed.initialize` is called with them (None
    lets JAX detect them from a cluster environment) and JAX's process index and count are
    returned. Must run before anything else touches a JAX backend.
    """
    env = os.environ if env is None else env
    if (index is None) != (count is None):
        raise ConfigError("--process-index and --process-count go together: give both or neither")
    names = ("--process-index", "--process-count")
    if index is None and ("JAX_PROCESS_ID" in env or "JAX_NUM_PROCESSES" in env):
        if "JAX_PROCESS_ID" not in env or "JAX_NUM_PROCESSES" not in env:
            raise ConfigError(
                "JAX_PROCESS_ID and JAX_NUM_PROCESSES go together: set both or neither"
            )
        index, count = env["JAX_PROCESS_ID"], env["JAX_NUM_PROCESSES"]
        names = ("JAX_PROCESS_ID", "JAX_NUM_PROCESSES")
    if index is not None:
        index, count = check_processes(index, count, *names)
    if coordinator is None:
        return (0, 1) if index is None else (index, count)
    jax.distributed.initialize(coordinator, num_processes=count, process_id=index)
    return jax.process_index(), jax.process_count()


def deal_chunks(order: Sequence[int], methods: Sequence[str], count: int) -> list[list[int]]:
    """Each of ``count`` processes' chunks, in the order it runs them.

    ``order`` holds chunk indices as :func:`avs_jax.experiments.run_order` gives them,
    ``methods[i]`` is chunk i's method. The order is dealt a round of ``count`` chunks at a
    time, one chunk of each round to each process, so the chunks that the processes together
    have finished after ``r`` rounds are the run's first ``r * count`` chunks: a sharded run
    stopped early holds about as many trials of each method as a single-process run does.
    Within a round each chunk, in the run's order, goes to the process (of those not yet
    dealt one in this round) holding the fewest chunks of its method so far, the lowest index
    on a tie. Where the methods are as many as the processes (two methods, two processes),
    dealing every ``count``-th chunk would give each process one method's chunks, and the
    process of the slowest method would finish last; this way each takes its turn at each.
    Every process computes the same deal from the same grid."""
    shares: list[list[int]] = [[] for _ in range(count)]
    held: list[dict[str, int]] = [{} for _ in range(count)]
    for first in range(0, len(order), count):
        free = list(range(count))
        for i in order[first : first + count]:
            method = methods[i]
            k = min(free, key=lambda p: (held[p].get(method, 0), p))
            free.remove(k)
            shares[k].append(i)
            held[k][method] = held[k].get(method, 0) + 1
    return shares


def process_chunks(
    order: Sequence[int], methods: Sequence[str], index: int, count: int
) -> list[int]:
    """The chunks process ``index`` of ``count`` runs, in the order it runs them: its share
    of :func:`deal_chunks`."""
    return deal_chunks(order, methods, count)[index]


def shard_dir(out: Path, index: int, count: int) -> Path:
    """``out/shard-{index}-of-{count}``: one process's run folder."""
    return Path(out) / f"shard-{index}-of-{count}"


def shard_dirs(out: Path) -> dict[tuple[int, int], Path]:
    """The shard folders in ``out`` by (index, count)."""
    found = {}
    if Path(out).is_dir():
        for p in Path(out).iterdir():
            m = SHARD_DIR.match(p.name)
            if m and p.is_dir():
                found[int(m.group(1)), int(m.group(2))] = p
    return dict(sorted(found.items()))
