"""Where a run's records came from: the code, the packages and the machine of each chunk.

A search's records repeat bit for bit only on the same code, the same JAX and XLA, and the
same kind of processor: XLA compiles for the CPU it runs on (an AVX-512 and an AVX2 machine
round differently) and a GPU's card sets its own rounding. ``avs-jax run`` therefore writes,
beside ``trials.csv``, a ``provenance.csv`` with one row per finished chunk (this module's
:data:`FIELDS`, written with :func:`avs_jax.experiments.rows_to_csv`), and ``avs-jax report``
and ``avs-jax merge`` say when a run's chunks came from more than one environment.

``source`` is a digest of the package's own files (its Python modules, configs and scenes),
so two installs of the same code agree on it without a git checkout. ``search_source`` is a
digest of the part of them that makes the records (:func:`record_modules`): the reports
group chunks by it, so that a change to, say, the report alone does not split a run into
two environments. Rows written before that column group by ``source``.
"""

from __future__ import annotations

import ast
import csv
import hashlib
import os
import platform
from collections import Counter
from collections.abc import Iterable
from datetime import UTC, datetime
from importlib import metadata
from pathlib import Path

import jax

from avs_jax.config import ConfigError
from avs_jax.config_files import package_dir

PACKAGES = (
    "avs-jax",
    "jax",
    "jaxlib",
    "mujoco",
    "mujoco-mjx",
    "numpy",
    "opencv-python-headless",
    "optax",
    "scipy",
)
"""The distributions whose versions a row records (a column each, named as here)."""

MACHINE_FIELDS = ("backend", "devices", "cpu", "cpu_isa", "xla_flags", "matmul_precision")
"""What of the machine and of XLA's settings a row records."""

RECORD_FIELDS = ("search_source", "jax", "jaxlib", *MACHINE_FIELDS)
"""The fields that can change a search's records: rows that differ in any of them need not
give the same records for the same trial (``XLA_FLAGS=--xla_cpu_max_isa=AVX`` alone changed
every record of a 9-trial TD run on an AVX2 machine). A row without ``search_source``
(written before the column) stands for its code by ``source``, :func:`record_fields`."""

RECORDS_MODULE = "avs_jax.experiments"
"""The module that runs the trials and writes their records: :func:`record_modules` starts
from it."""

ENVIRONMENT_FIELDS = ("source", "search_source", *PACKAGES, "python", *MACHINE_FIELDS)
"""The columns of one environment (:func:`environment`)."""

FIELDS = ("chunk", "method", "trials", "from_checkpoint", "finished_utc", *ENVIRONMENT_FIELDS)
"""The columns of ``provenance.csv``: the chunk's index in the run, its method and number of
trials, whether it went on from a checkpoint (``yes``: an earlier process, perhaps on another
machine, ran its first cycles), when it finished (ISO 8601, UTC, seconds) and the
environment that finished it. ``avs-jax merge`` writes a ``run`` column before them: the
run folder the chunk belongs to."""

FILE = "provenance.csv"


def _package_root() -> Path:
    return Path(__file__).resolve().parent


def _module_files(root: Path) -> dict[str, Path]:
    """Module name (``avs_jax.sensing.camera``; a package by its ``__init__``) -> its file,
    for every ``*.py`` under ``root``, the folder of the ``avs_jax`` package."""
    modules = {}
    for path in root.rglob("*.py"):
        if "__pycache__" in path.parts:
            continue
        parts = ("avs_jax", *path.relative_to(root).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        modules[".".join(parts)] = path
    return modules


def _imported(name: str, path: Path, known: set[str]) -> set[str]:
    """The modules of ``known`` that module ``name`` (file ``path``) imports, by its source
    text (absolute and relative imports, ``from package import submodule`` too), each with
    the packages above it, whose ``__init__`` runs first."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, *([base] if base else [])])
            found.add(base)
            found.update(f"{base}.{alias.name}" for alias in node.names)
    with_parents = set()
    for module in found:
        parts = module.split(".")
        with_parents.update(".".join(parts[:i]) for i in range(1, len(parts) + 1))
    return with_parents & known


def record_modules(root: Path | None = None) -> list[str]:
    """The package's modules that make a run's records: :data:`RECORDS_MODULE` and every
    package module it imports, directly or not, except this one (which only describes the
    records); sorted. ``root`` is the folder of the ``avs_jax`` package (default: this
    install's)."""
    return _closure(_module_files(root or _package_root()))


def _closure(modules: dict[str, Path]) -> list[str]:
    """:func:`record_modules` over the listing ``modules`` (:func:`_module_files`)."""
    known = set(modules)
    seen, todo = set(), [RECORDS_MODULE]
    while todo:
        name = todo.pop()
        if name in seen or name == __name__:
            continue
        seen.add(name)
        todo.extend(_imported(name, modules[name], known) - seen)
    return sorted(seen)


def _digest(files: Iterable[tuple[str, bytes]]) -> str:
    digest = hashlib.sha256()
    for rel, content in sorted(files):
        digest.update(rel.encode() + b"\0" + content + b"\0")
    return digest.hexdigest()[:16]


def source_digests(root: Path | None = None) -> tuple[str, str]:
    """(``source``, ``search_source``): the first 16 hex digits of a SHA-256 over the
    package's ``*.py`` files and its ``configs`` and ``scenes`` folders, each file's relative
    path and bytes in path order; and the same over the files of :func:`record_modules` only
    (with the configs and scenes). Each file is listed and read once. ``root``: as
    :func:`record_modules`; the configs and scenes of a ``root`` given are those inside it or
    beside it (a source tree's), else this install's."""
    package = root or _package_root()
    modules = _module_files(package)
    code = {m: (f"avs_jax/{p.relative_to(package)}", p.read_bytes()) for m, p in modules.items()}
    data = []
    for name in ("configs", "scenes"):
        beside = (
            [] if root is None else [d for d in (root / name, root.parent / name) if d.is_dir()]
        )
        folder = beside[0] if beside else package_dir(name)
        data += [
            (f"{name}/{p.relative_to(folder)}", p.read_bytes())
            for p in folder.rglob("*")
            if p.is_file() and "__pycache__" not in p.parts
        ]
    return _digest([*code.values(), *data]), _digest([*(code[m] for m in _closure(modules)), *data])


def _version(name: str) -> str:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return "-"


def cpu_model(cpuinfo: str | None = None) -> str:
    """The processor's model name (``/proc/cpuinfo``'s first ``model name``, else
    ``platform.processor()``, else ``"-"``)."""
    text = cpuinfo if cpuinfo is not None else _read_cpuinfo()
    for line in text.splitlines():
        key, _, value = line.partition(":")
        if key.strip() == "model name":
            return value.strip()
    return platform.processor() or "-"


def cpu_isa(cpuinfo: str | None = None) -> str:
    """The widest x86 vector extension the processor lists (``avx512f``, ``avx2``, ``avx``,
    ``sse4_2``), what XLA's CPU code is compiled for; else the machine's architecture."""
    text = cpuinfo if cpuinfo is not None else _read_cpuinfo()
    flags: set[str] = set()
    for line in text.splitlines():
        key, _, value = line.partition(":")
        if key.strip() in ("flags", "Features"):
            flags = set(value.split())
            break
    for isa in ("avx512f", "avx2", "avx", "sse4_2"):
        if isa in flags:
            return isa
    return platform.machine() or "-"


def _read_cpuinfo() -> str:
    try:
        return Path("/proc/cpuinfo").read_text()
    except OSError:
        return ""


def devices_text(devices: Iterable[jax.Device] | None = None) -> str:
    """``"<count> x <device kind>"`` for each kind among ``devices`` (default: JAX's local
    devices), joined by ``"; "``, e.g. ``"1 x NVIDIA H100 80GB HBM3"`` or ``"1 x cpu"``."""
    kinds = Counter(d.device_kind for d in (devices or jax.local_devices()))
    return "; ".join(f"{n} x {kind}" for kind, n in sorted(kinds.items()))


def environment() -> dict[str, str]:
    """This process's environment as :data:`ENVIRONMENT_FIELDS` -> text."""
    source, search_source = source_digests()
    env = {"source": source, "search_source": search_source}
    env.update({name: _version(name) for name in PACKAGES})
    env.update(
        python=platform.python_version(),
        backend=jax.default_backend(),
        devices=devices_text(),
        cpu=cpu_model(),
        cpu_isa=cpu_isa(),
        xla_flags=os.environ.get("XLA_FLAGS", ""),
        matmul_precision=str(jax.config.jax_default_matmul_precision or "default"),
    )
    return env


def chunk_row(
    chunk: int, method: str, trials: int, from_checkpoint: bool, env: dict[str, str]
) -> dict[str, str]:
    """A ``provenance.csv`` row for chunk ``chunk`` (``trials`` trials of ``method``)
    finished now in ``env``."""
    return {
        "chunk": str(chunk),
        "method": method,
        "trials": str(trials),
        "from_checkpoint": "yes" if from_checkpoint else "no",
        "finished_utc": datetime.now(UTC).replace(microsecond=0).isoformat(),
        **env,
    }


def read(folder: Path) -> list[dict[str, str]]:
    """The rows of ``folder/provenance.csv`` (none when it is absent).

    Raises ConfigError naming the file, line and column for a ``chunk`` or ``trials`` that is
    not a whole number >= 0 (a file edited by hand: the run writes it atomically)."""
    path = Path(folder) / FILE
    if not path.is_file():
        return []
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for line, row in enumerate(rows, start=2):
        for column in ("chunk", "trials"):
            value = row.get(column)
            if value is None or not value.isdecimal():
                raise ConfigError(
                    f"{path}, line {line}: {column} = {value!r} is not allowed: a whole number >= 0"
                )
    return rows


SEARCH_SOURCE_OF = {
    "3a9ce851466e5f9f": "9dca1c0500bc6e99",  # the tree of b7ce12a
    "cc4f9a3352bbc33f": "9dca1c0500bc6e99",  # of 211b719
    "1b7ffe52ae991937": "9dca1c0500bc6e99",  # of e968f53
}
"""``source`` -> ``search_source`` of the package versions that wrote ``provenance.csv``
rows before the ``search_source`` column, each computed by :func:`source_digests` over the
tree of the commit named (tests/test_provenance.py computes them again where the repository's
history is at hand). Their rows stand for their search code by it."""


def record_fields(row: dict[str, str]) -> dict[str, str]:
    """The :data:`RECORD_FIELDS` of a row or an environment ("" where it lacks one). A row
    without ``search_source`` (written before the column) takes it from
    :data:`SEARCH_SOURCE_OF` where its ``source`` is there, else has ``source`` in its place."""
    rest = {f: row.get(f, "") for f in RECORD_FIELDS[1:]}
    if row.get("search_source"):
        return {"search_source": row["search_source"], **rest}
    if row.get("source") in SEARCH_SOURCE_OF:
        return {"search_source": SEARCH_SOURCE_OF[row["source"]], **rest}
    return {"source": row.get("source", ""), **rest}


def environments(rows: Iterable[dict[str, str]]) -> list[tuple[dict[str, str], int, int]]:
    """The distinct environments of ``rows`` by :func:`record_fields`, in first-seen
    order: (:func:`record_fields`, chunks, trials)."""
    seen: dict[tuple, list] = {}
    for row in rows:
        fields = record_fields(row)
        entry = seen.setdefault(tuple(fields.items()), [fields, 0, 0])
        entry[1] += 1
        entry[2] += int(row.get("trials") or 0)
    return [tuple(e) for e in seen.values()]


def describe(env: dict[str, str]) -> str:
    """One line naming an environment's record fields, e.g. ``search code 1a2b..., jax
    0.10.2, jaxlib 0.10.2, cpu, 1 x cpu, AMD EPYC (avx2)`` (``source 1a2b...`` for rows
    without ``search_source``; then XLA_FLAGS and the matmul precision where set)."""
    env = record_fields(env)
    code = (
        f"search code {env['search_source']}"
        if "search_source" in env
        else f"source {env['source']}"
    )
    text = (
        f"{code}, jax {env['jax']}, jaxlib {env['jaxlib']}, {env['backend']}, "
        f"{env['devices']}, {env['cpu']} ({env['cpu_isa']})"
    )
    if env.get("xla_flags"):
        text += f", XLA_FLAGS {env['xla_flags']}"
    if env.get("matmul_precision", "default") != "default":
        text += f", matmul precision {env['matmul_precision']}"
    return text


def counted(chunks: int, trials: int) -> str:
    """``"1 chunk, 9 trials"``: how much of a run one environment made."""
    return f"{chunks} chunk{'s' * (chunks != 1)}, {trials} trial{'s' * (trials != 1)}"


def listed(envs: Iterable[tuple[dict[str, str], int, int]], bullet: str) -> list[str]:
    """One line per environment of :func:`environments`: ``bullet``, :func:`describe`, then
    ``": "`` and :func:`counted`."""
    return [f"{bullet}{describe(env)}: {counted(c, t)}" for env, c, t in envs]
