"""provenance.csv: which code, packages and processor made each chunk of a run, what the
report says of it, and how a merge carries it."""

from __future__ import annotations

import io
import json
import re
import shutil
import subprocess
import tarfile
from pathlib import Path

import jax
import pytest

from avs_jax import cli, provenance, report
from avs_jax.config import ConfigError, load_config
from avs_jax.experiments import rows_to_csv

from .test_merge import one_method_run
from .test_report import SYNTHETIC, synthetic_rows

INTEL = (
    "processor\t: 0\nmodel name\t: Intel(R) Xeon(R)\nflags\t\t: fpu sse4_2 avx avx2 fma avx512f\n"
)
EPYC = "processor\t: 0\nmodel name\t: AMD EPYC\nflags\t\t: fpu sse4_2 avx avx2 fma\n"
ARM = "processor\t: 0\nFeatures\t: fp asimd\n"


def test_the_processor_and_its_widest_vector_extension_are_read_from_cpuinfo():
    assert provenance.cpu_model(INTEL) == "Intel(R) Xeon(R)"
    assert provenance.cpu_isa(INTEL) == "avx512f"
    assert provenance.cpu_model(EPYC) == "AMD EPYC"
    assert provenance.cpu_isa(EPYC) == "avx2"
    assert provenance.cpu_isa(ARM) not in ("avx512f", "avx2", "avx", "sse4_2")


def test_the_environment_names_this_process_s_packages_and_devices():
    env = provenance.environment()
    assert tuple(env) == provenance.ENVIRONMENT_FIELDS
    assert env["jax"] == jax.__version__
    assert env["backend"] == jax.default_backend()
    assert env["devices"] == f"{jax.local_device_count()} x {jax.local_devices()[0].device_kind}"
    for code in ("source", "search_source"):
        assert len(env[code]) == 16 and int(env[code], 16) >= 0


def test_the_source_digest_follows_every_file_of_the_configs_and_scenes(tmp_path, monkeypatch):
    folders = {name: tmp_path / name for name in ("configs", "scenes")}
    for folder in folders.values():
        folder.mkdir()
        (folder / "a.txt").write_text("one")
    monkeypatch.setattr(provenance, "package_dir", lambda name: folders[name])
    first = provenance.source_digests()[0]
    assert provenance.source_digests()[0] == first
    (folders["scenes"] / "a.txt").write_text("two")
    second = provenance.source_digests()[0]
    assert second != first
    (folders["configs"] / "b.toml").write_text("")
    assert provenance.source_digests()[0] not in (first, second)


def test_the_record_modules_are_the_search_and_what_it_imports_not_the_reports():
    modules = provenance.record_modules()
    for made_by in (
        "avs_jax.experiments",
        "avs_jax.search",
        "avs_jax.belief",
        "avs_jax.planner",
        "avs_jax.sensing.camera",
        "avs_jax.sensing.detection",
        "avs_jax.navigation.controller",
        "avs_jax.attention.aim",
        "avs_jax.world.physics",
        "avs_jax.config",
    ):
        assert made_by in modules
    for describes in ("avs_jax.provenance", "avs_jax.report", "avs_jax.compare", "avs_jax.merge"):
        assert describes not in modules
    assert "avs_jax.figures" not in modules and "avs_jax.cli" not in modules


def test_record_modules_follow_relative_and_submodule_imports(tmp_path):
    root = tmp_path / "avs_jax"
    (root / "sub").mkdir(parents=True)
    files = {
        "__init__.py": "",
        "experiments.py": "from . import a\nfrom .sub import c\nimport json\n",
        "a.py": "from avs_jax.sub.d import f\n",
        "sub/__init__.py": "",
        "sub/c.py": "from ..e import g\n",
        "sub/d.py": "",
        "e.py": "",
        "unused.py": "from avs_jax import a\n",
    }
    for name, text in files.items():
        (root / name).write_text(text)
    assert provenance.record_modules(root) == [
        "avs_jax",
        "avs_jax.a",
        "avs_jax.e",
        "avs_jax.experiments",
        "avs_jax.sub",
        "avs_jax.sub.c",
        "avs_jax.sub.d",
    ]


def test_a_change_to_the_reports_alone_keeps_the_search_source(tmp_path):
    root = tmp_path / "avs_jax"
    shutil.copytree(
        Path(provenance.__file__).parent, root, ignore=shutil.ignore_patterns("__pycache__")
    )
    before = provenance.source_digests(root)
    assert before == provenance.source_digests()
    with open(root / "report.py", "a") as f:
        f.write("\n# another line\n")
    after_report = provenance.source_digests(root)
    assert after_report[0] != before[0] and after_report[1] == before[1]
    with open(root / "belief.py", "a") as f:
        f.write("\n# another line\n")
    after_belief = provenance.source_digests(root)
    assert after_belief[0] != after_report[0] and after_belief[1] != before[1]


def _row(chunk: int, method: str, trials: int, **env) -> dict[str, str]:
    base = {**dict.fromkeys(provenance.ENVIRONMENT_FIELDS, "x"), "xla_flags": ""}
    base["matmul_precision"] = "default"
    return provenance.chunk_row(chunk, method, trials, False, {**base, **env})


def test_environments_group_chunks_by_the_fields_that_change_records():
    rows = [
        _row(0, "NOSAL", 6),
        _row(1, "TD", 9, python="3.12", numpy="2.0"),  # changes no record
        _row(2, "TD", 5, cpu_isa="avx512f"),
    ]
    envs = provenance.environments(rows)
    assert [(e["cpu_isa"], chunks, trials) for e, chunks, trials in envs] == [
        ("x", 2, 15),
        ("avx512f", 1, 5),
    ]
    assert set(envs[0][0]) == set(provenance.RECORD_FIELDS)
    assert provenance.counted(1, 9) == "1 chunk, 9 trials"
    assert provenance.counted(2, 1) == "2 chunks, 1 trial"
    assert provenance.describe(envs[0][0]).startswith("search code x, jax x,")
    flagged = provenance.environments([_row(0, "TD", 9, xla_flags="--xla_cpu_max_isa=AVX")])
    assert provenance.describe(flagged[0][0]).endswith(", XLA_FLAGS --xla_cpu_max_isa=AVX")
    assert "XLA_FLAGS" not in provenance.describe(envs[0][0])


def test_rows_group_by_search_code_and_rows_from_before_it_by_the_package_digest():
    rows = [
        _row(0, "TD", 9, source="a", search_source="s"),
        _row(1, "TD", 9, source="b", search_source="s"),  # a report-only change
        _row(2, "TD", 9, source="c", search_source="t"),
        {**_row(3, "TD", 9, source="d"), "search_source": ""},  # written before the column
        {**_row(4, "TD", 9, source="d"), "search_source": ""},
    ]
    rows[4].pop("search_source")
    envs = provenance.environments(rows)
    assert [(e.get("search_source"), e.get("source"), c) for e, c, _ in envs] == [
        ("s", None, 2),
        ("t", None, 1),
        (None, "d", 2),
    ]
    assert provenance.describe(envs[0][0]).startswith("search code s, jax x,")
    assert provenance.describe(envs[2][0]).startswith("source d, jax x,")


def test_rows_from_before_the_column_of_a_known_version_group_with_its_search_code():
    (old, code), *_ = provenance.SEARCH_SOURCE_OF.items()
    rows = [
        {**_row(0, "TD", 9, source=old), "search_source": ""},
        _row(1, "TD", 9, source="newer", search_source=code),
    ]
    ((env, chunks, trials),) = provenance.environments(rows)
    assert (env["search_source"], chunks, trials) == (code, 2, 18)
    assert "source" not in env


@pytest.mark.parametrize(("source", "search_source"), provenance.SEARCH_SOURCE_OF.items())
def test_the_known_search_code_of_a_version_is_its_tree_s(tmp_path, source, search_source):
    """Each entry of SEARCH_SOURCE_OF again from its commit's tree (git archive of the
    commit its comment names), where this checkout has that history."""
    root = Path(__file__).resolve().parents[1]
    text = (root / "avs_jax" / "provenance.py").read_text()
    commit = re.search(rf'"{source}": "{search_source}",  # (?:the tree )?of (\w+)', text)[1]
    listed = subprocess.run(
        ["git", "-C", str(root), "archive", commit, "avs_jax", "configs", "scenes"],
        capture_output=True,
        timeout=60,
    )
    if listed.returncode != 0:
        pytest.skip(f"commit {commit} is not in this checkout's history (a shallow clone?)")
    with tarfile.open(fileobj=io.BytesIO(listed.stdout)) as tar:
        tar.extractall(tmp_path, filter="data")
    assert provenance.source_digests(tmp_path / "avs_jax") == (source, search_source)


def _write(folder: Path, rows: list[dict[str, str]]) -> None:
    (folder / provenance.FILE).write_text(rows_to_csv(rows, provenance.FIELDS))


@pytest.fixture
def parts(tmp_path, monkeypatch):
    """NOSAL and TD of the synthetic grid as runs of their own, each with provenance rows
    for its 24 trials (4 chunks of 6)."""
    monkeypatch.chdir(tmp_path)
    rows = synthetic_rows(load_config("paper.toml", SYNTHETIC))
    nosal, td = (one_method_run(tmp_path / m, m, rows) for m in ("NOSAL", "TD"))
    _write(nosal, [_row(c, "NOSAL", 6) for c in range(4)])
    return nosal, td


def test_the_report_names_one_environment_and_the_trials_without_a_row(parts):
    nosal, td = parts
    built = report.build_report(report.load_run(nosal), n_boot=50, n_perm=50)
    block = json.loads(report.to_json(built))["provenance"]
    assert block["trials_without"] == 0
    assert [(e["chunks"], e["trials"]) for e in block["environments"]] == [(4, 24)]
    assert "Made in one environment: search code x, jax x" in report.to_markdown(built)
    _write(nosal, [_row(c, "NOSAL", 6) for c in range(3)])
    built = report.build_report(report.load_run(nosal), n_boot=50, n_perm=50)
    assert built["provenance"]["trials_without"] == 6
    assert built["provenance"]["trials_without_by_method"] == {"NOSAL": 6}
    assert "6 trials have no provenance row (NOSAL 6;" in report.to_markdown(built)
    assert "provenance" not in report.build_report(report.load_run(td), n_boot=50, n_perm=50)
    assert "Made in" not in report.to_markdown(
        report.build_report(report.load_run(td), n_boot=50, n_perm=50)
    )


def test_a_merge_carries_the_rows_with_their_runs_and_says_when_environments_differ(parts, capsys):
    nosal, td = parts
    assert cli.main(["merge", str(nosal), str(td), "--out", "same"]) == 0
    assert "environments" not in capsys.readouterr().out
    merged = provenance.read(Path("same"))
    assert [(r["run"], r["chunk"]) for r in merged] == [(str(nosal), str(c)) for c in range(4)]
    built = report.build_report(report.load_run("same"), n_boot=50, n_perm=50)
    assert built["provenance"]["trials_without"] == 24  # TD's, made without the file
    assert built["provenance"]["trials_without_by_method"] == {"TD": 24}

    _write(td, [_row(c, "TD", 6, cpu_isa="avx512f") for c in range(4)])
    assert cli.main(["merge", str(nosal), str(td), "--out", "two"]) == 0
    out = capsys.readouterr().out
    assert "made in 2 environments" in out
    assert "AMD" not in out and "(avx512f): 4 chunks, 24 trials" in out
    markdown = report.to_markdown(report.build_report(report.load_run("two"), n_boot=50, n_perm=50))
    assert "**Made in 2 environments**" in markdown
    assert "(x): 4 chunks, 24 trials" in markdown and "(avx512f): 4 chunks, 24 trials" in markdown

    assert cli.main(["merge", "two", "--methods", "TD", "--out", "td_only"]) == 0
    kept = provenance.read(Path("td_only"))
    assert {r["method"] for r in kept} == {"TD"} and {r["run"] for r in kept} == {str(td)}


@pytest.mark.parametrize(
    "column, value", [("chunk", "x"), ("chunk", "²"), ("trials", "-1"), ("trials", "")]
)
def test_a_provenance_row_with_a_bad_count_is_refused_naming_file_line_and_column(
    tmp_path, column, value
):
    rows = [_row(0, "TD", 9), {**_row(1, "TD", 9), column: value}]
    _write(tmp_path, rows)
    with pytest.raises(
        ConfigError, match=rf"provenance.csv, line 3: {column} = '{value}' is not allowed"
    ):
        provenance.read(tmp_path)


def test_a_merge_with_a_bad_provenance_row_writes_nothing(parts, capsys):
    nosal, td = parts
    _write(td, [{**_row(0, "TD", 6), "trials": "six"}])
    assert cli.main(["merge", str(nosal), str(td), "--out", "bad"]) == 2
    assert "trials = 'six' is not allowed: a whole number >= 0" in capsys.readouterr().err
    assert not Path("bad").exists()
