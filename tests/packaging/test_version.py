# SPDX-License-Identifier: Apache-2.0
"""One version: `project(aerolpv VERSION ...)` is what the CLI, the Python
package, the LPV exports (.mat, JSON, CSV) and the reproduction report print,
and the version literal is written nowhere else in the sources."""
import json

import pytest
import scipy.io

import aerolpv
from packaging_env import CLI, SOURCE_DIR, project_version, run

VERSION = project_version()


def test_cli_version():
    assert run([CLI, "--version"]).stdout.strip() == f"aerolpv {VERSION}"


def test_python_version():
    assert aerolpv.__version__ == VERSION


@pytest.fixture(scope="module")
def small_export():
    ac = aerolpv.load_b747()
    grid, _ = aerolpv.build_gridded_lpv_model(ac, alpha_deg=[2.29], speed_m_s=[203.0], altitude_m=[7000.0])
    return aerolpv.lpv_export(grid, aircraft=ac)


def test_exports_carry_the_version(small_export, tmp_path):
    small_export.write(str(tmp_path / "m.json"))
    assert json.loads((tmp_path / "m.json").read_text())["aerolpv_version"] == VERSION
    small_export.write(str(tmp_path / "m.mat"))
    m = scipy.io.loadmat(str(tmp_path / "m.mat"))
    assert str(m["aerolpv_version"][0]) == VERSION
    assert f"written by aerolpv {VERSION}:" in m["__header__"].decode()
    small_export.write(str(tmp_path / "m.csv"))
    assert (tmp_path / "m.csv").read_text().splitlines()[0].startswith(f"# aerolpv {VERSION} LPV export")
    # The readers accept the new key (and ignore it).
    for name in ("m.json", "m.mat"):
        assert aerolpv.read_lpv_export(str(tmp_path / name)).shape == small_export.shape


def test_reproduction_report_carries_the_version(tmp_path):
    out = tmp_path / "paper"
    run([CLI, "reproduce", "--out", out, "--no-figures", "--experiments", "fig2", "--duration", "1"])
    assert json.loads((out / "results.json").read_text())["aerolpv_version"] == VERSION
    assert f"(aerolpv {VERSION})" in (out / "report.md").read_text()


def test_changelog_has_the_version():
    changelog = (SOURCE_DIR / "CHANGELOG.md").read_text()
    assert f"## [{VERSION}]" in changelog


def test_version_literal_is_written_only_in_cmakelists():
    suffixes = {".cc", ".h", ".in", ".py", ".txt", ".cmake", ".sh"}
    files = [f for d in ("apps", "src", "include", "python", "cmake", "scripts", "examples")
             for f in (SOURCE_DIR / d).rglob("*") if f.is_file() and f.suffix in suffixes]
    assert len(files) > 50, "the source directories were not found"
    quoted = [f'"{VERSION}"', f"'{VERSION}'", f"aerolpv {VERSION}"]
    offenders = [str(f.relative_to(SOURCE_DIR)) for f in files
                 if any(q in f.read_text(errors="replace") for q in quoted)]
    assert offenders == []
