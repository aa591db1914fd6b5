"""The persistent compilation cache: which folder the environment picks, and ``avs-jax
cache`` showing and clearing it."""

from __future__ import annotations

from pathlib import Path

from avs_jax import compile_cache
from avs_jax.cli import main


def test_the_folder_follows_the_environment_in_order(tmp_path):
    env = {"XDG_CACHE_HOME": str(tmp_path / "xdg")}
    assert compile_cache.cache_dir(env) == tmp_path / "xdg" / "avs_jax" / "jax"
    env["JAX_COMPILATION_CACHE_DIR"] = str(tmp_path / "jax")
    assert compile_cache.cache_dir(env) == tmp_path / "jax"
    env[compile_cache.ENV] = str(tmp_path / "ours")
    assert compile_cache.cache_dir(env) == tmp_path / "ours"
    for off in ("off", "0", "False", " no ", ""):
        assert compile_cache.cache_dir({compile_cache.ENV: off}) is None
    assert compile_cache.cache_dir({"HOME": str(tmp_path)}).parts[-2:] == ("avs_jax", "jax")


def test_cache_command_shows_and_clears_the_folder(tmp_path, monkeypatch, capsys):
    folder = tmp_path / "cache"
    (folder / "sub").mkdir(parents=True)
    (folder / "a-cache").write_bytes(b"x" * 1000)
    (folder / "sub" / "b-cache").write_bytes(b"y" * 500)
    monkeypatch.setenv(compile_cache.ENV, str(folder))
    assert main(["cache"]) == 0
    assert capsys.readouterr().out.strip() == f"compilation cache {folder}: 2 files, 0.0 MB"
    assert compile_cache.size_of(folder) == (2, 1500)
    assert main(["cache", "--clear"]) == 0
    assert "cleared (2 files" in capsys.readouterr().out
    assert not folder.exists() and compile_cache.size_of(folder) == (0, 0)
    monkeypatch.setenv(compile_cache.ENV, "off")
    assert main(["cache"]) == 0
    assert "off" in capsys.readouterr().out


def test_the_suite_compiles_into_its_own_cache():
    import jax

    folder = Path(jax.config.jax_compilation_cache_dir)
    assert folder == compile_cache.cache_dir()
    assert not str(folder).startswith(str(Path.home() / ".cache"))
