"""Config files: where a named config or scene file is, TOML reading with ``base`` chains,
and ``section.key=value`` overrides. Knows nothing of the config's fields (avs_jax.config).
"""

from __future__ import annotations

import os
import tomllib
from pathlib import Path
from typing import Any


class ConfigError(ValueError):
    """A configuration value, key or file that is not allowed."""


def package_dir(name: str) -> Path:
    """The folder ``configs`` or ``scenes``, installed inside the package or beside it."""
    here = Path(__file__).resolve().parent
    for candidate in (here / name, here.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"cannot find the '{name}' folder next to {here}")


def has_folder_part(path: str | Path) -> bool:
    """Whether ``path`` names a folder as well as a file (``configs/smoke.toml``,
    ``./smoke.toml``, an absolute path), unlike a bare name (``smoke.toml``)."""
    text = os.fspath(path)
    return os.path.basename(text) != text or text in (".", "..")


def find_file(path: str | Path, folder: str) -> tuple[Path | None, Path]:
    """(the file ``path`` means, or None; the shipped ``folder`` searched).

    A path with a folder part means exactly that file. A bare name means the file of that
    name in the working folder if there is one, else the one in the shipped ``folder``
    (``configs`` or ``scenes``). A folder is never a file.
    """
    p = Path(path)
    shipped = package_dir(folder)
    candidates = (p,) if has_folder_part(path) else (p, shipped / p.name)
    for candidate in candidates:
        if candidate.is_file():
            return Path(os.path.abspath(candidate)), shipped
    return None, shipped


def missing_reason(path: str | Path, shipped: Path) -> str:
    """Why :func:`find_file` found no file for ``path``: "is a folder, not a file" or
    "not found (...)" with what was searched and what is shipped."""
    p = Path(path)
    if p.is_dir():
        return "is a folder, not a file"
    names = sorted(f.name for f in shipped.iterdir() if f.is_file() and f.suffix == p.suffix)
    if has_folder_part(path):
        hint = (
            f"; for the shipped {p.name} give its bare name '{p.name}'" if p.name in names else ""
        )
        return f"not found (a path with a folder part must exist{hint})"
    return f"not found, here nor in {shipped} (shipped: {', '.join(names) or 'none'})"


def resolve_config_path(path: str | Path) -> Path:
    """The config file ``path`` means (see :func:`find_file`), as an absolute path;
    ConfigError naming it if there is none."""
    found, shipped = find_file(path, "configs")
    if found is None:
        raise ConfigError(f"config file '{path}' {missing_reason(path, shipped)}")
    return found


def parse_override(text: str) -> tuple[str, str, Any]:
    """Parse ``section.key=value`` (value in TOML syntax, bare words taken as strings)."""
    if "=" not in text:
        raise ConfigError(f"override '{text}' must look like section.key=value")
    key, raw = text.split("=", 1)
    parts = key.strip().split(".")
    if len(parts) != 2 or not all(parts):
        raise ConfigError(f"override key '{key}' must look like section.key")
    try:
        value = tomllib.loads(f"v = {raw.strip()}")["v"]
    except tomllib.TOMLDecodeError:
        value = raw.strip()
    return parts[0], parts[1], value


def _merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    out = {k: dict(v) if isinstance(v, dict) else v for k, v in base.items()}
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = {**out[k], **v}
        else:
            out[k] = v
    return out


def _load_chain(path: str | Path, chain: tuple[Path, ...] = ()) -> tuple[dict, tuple[Path, ...]]:
    """(the merged TOML data of ``path`` and its bases, the files read: ``path`` first, then
    its base, its base's base, ...). ``chain``: the files that named ``path`` as their base.

    A base with a folder part is relative to the file naming it; a bare base name is the
    file of that name beside it, else the shipped one.
    """
    p = resolve_config_path(path)
    if p in chain:
        cycle = " -> ".join(str(f) for f in (*chain[chain.index(p) :], p))
        raise ConfigError(f"config file '{chain[0]}': its bases form a cycle: {cycle}")
    try:
        text = p.read_text(encoding="utf-8")
    except UnicodeDecodeError as e:
        raise ConfigError(f"config file '{p}' is not UTF-8 text: {e}") from None
    except OSError as e:
        raise ConfigError(f"config file '{p}' cannot be read: {e.strerror}") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise ConfigError(f"config file '{p}' is not valid TOML: {e}") from e
    base = data.pop("base", None)
    if base is None:
        return data, (p,)
    if not isinstance(base, str) or not base:
        raise ConfigError(f"config file '{p}': base = {base!r}: expected a config file name")
    beside = p.parent / base
    if not has_folder_part(base) and not beside.is_file():
        beside = Path(base)  # a bare name: the shipped file of that name
    base_data, files = _load_chain(beside, (*chain, p))
    return _merge(base_data, data), (p, *files)


def load_toml(path: str | Path) -> dict[str, Any]:
    """Read a config TOML, following its optional top-level ``base = "other.toml"``."""
    return _load_chain(path)[0]


def config_files(path: str | Path) -> tuple[Path, ...]:
    """The absolute paths of the files a config is read from: ``path`` (resolved as by
    :func:`resolve_config_path`), then its base, its base's base, ..."""
    return _load_chain(path)[1]
