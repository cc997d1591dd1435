# SPDX-License-Identifier: Apache-2.0
"""scripts/check_layering.py: it passes on the repository and fails, naming
the file, line and what it found, on a generic folder that includes an
aircraft header or names aircraft-specific code (but not in a comment or a
string)."""
import pathlib
import subprocess
import sys

REPO = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = REPO / "scripts" / "check_layering.py"


def run(root):
    return subprocess.run([sys.executable, str(SCRIPT), str(root)], capture_output=True, text=True, timeout=60)


def write(root, rel, text):
    path = root / rel
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


def test_the_repository_passes():
    r = run(REPO)
    assert r.returncode == 0, r.stderr
    assert "trim" in r.stdout and "qlpv" in r.stdout


def test_a_generic_include_of_aircraft_code_fails(tmp_path):
    write(tmp_path, "include/aerolpv/aircraft/hanke747/hanke_aero.h", "#pragma once\n")
    write(tmp_path, "src/aircraft/loader.cc", '#include "aerolpv/aircraft/hanke747/hanke_aero.h"\n')
    assert run(tmp_path).returncode == 0  # the aircraft folder itself may
    write(tmp_path, "src/trim/solver.cc", '// uses the tables\n#include "aerolpv/aircraft/hanke747/hanke_aero.h"\n')
    r = run(tmp_path)
    assert r.returncode == 1
    assert "src/trim/solver.cc:2" in r.stderr and "hanke747/hanke_aero.h" in r.stderr


def test_naming_aircraft_code_fails_but_not_in_comments_or_strings(tmp_path):
    write(tmp_path, "include/aerolpv/qlpv/model.h",
          '// HankeAero is the 747 (a comment)\nconst char* s = "load_b747";\nint f();\n')
    assert run(tmp_path).returncode == 0
    write(tmp_path, "include/aerolpv/qlpv/model.h",
          '// fine\nint f(const Aircraft& ac) { return hanke_tables(ac).size(); }\n')
    r = run(tmp_path)
    assert r.returncode == 1 and "include/aerolpv/qlpv/model.h:2" in r.stderr and "hanke_tables" in r.stderr
