# SPDX-License-Identifier: Apache-2.0
"""What the packaging tests share: the paths ctest passes in the environment
(tests/CMakeLists.txt) and the project version, read from the one place it is
written, `project(aerolpv VERSION ...)` in the top-level CMakeLists.txt."""
import os
import re
import subprocess
from pathlib import Path

SOURCE_DIR = Path(os.environ["AEROLPV_SOURCE_DIR"])
BUILD_DIR = Path(os.environ["AEROLPV_BUILD_DIR"])
CLI = Path(os.environ["AEROLPV_CLI"])

#: The paper's flight point (Marcos & Balas 2001), as CLI arguments.
PAPER_POINT_ARGS = ["--alpha", "2.29", "--speed", "203", "--altitude", "7000"]


def project_version():
    text = (SOURCE_DIR / "CMakeLists.txt").read_text()
    m = re.search(r"^project\(aerolpv\s+VERSION\s+([0-9]+\.[0-9]+\.[0-9]+)", text, re.MULTILINE)
    assert m, "no project(aerolpv VERSION x.y.z) in CMakeLists.txt"
    return m.group(1)


def run(cmd, **kwargs):
    """Runs cmd, fails the test with its output if it exits non-zero."""
    out = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kwargs)
    assert out.returncode == 0, f"{cmd} exited {out.returncode}:\n{out.stdout}\n{out.stderr}"
    return out


def eigenvalues(modes_or_linear_json):
    """The eigenvalues of a `modes` or `linearize --json` object as complex numbers."""
    return sorted((complex(e["re"], e["im"]) for e in modes_or_linear_json["eigenvalues"]),
                  key=lambda z: (z.real, z.imag))
