# SPDX-License-Identifier: Apache-2.0
"""Every tracked source file carries its licence line, `SPDX-License-Identifier:
Apache-2.0`, as the comment of its language: first line (`//` for C++, `#`
for Python, shell, CMake), or the second after a shebang. The file list is
`git ls-files`: C++ (.cc, .h), Python (.py), shell (.sh), CMake
(CMakeLists.txt, .cmake), templates (.in, either comment) and .ci/run."""
import os
import shutil
import subprocess
from pathlib import Path

import pytest

from packaging_env import SOURCE_DIR

LINE = "SPDX-License-Identifier: Apache-2.0"


def comment_styles(path):
    """The comment markers allowed for `path`, or None if it is not checked."""
    name = Path(path).name
    if path == ".ci/run":
        return ("#",)
    if name == "CMakeLists.txt" or name.endswith((".cmake", ".py", ".sh")):
        return ("#",)
    if name.endswith((".cc", ".h")):
        return ("//",)
    if name.endswith(".in"):  # version.h.in (C++), aerolpvConfig.cmake.in (CMake)
        return ("//", "#")
    return None


def has_spdx_line(text, styles):
    lines = text.splitlines()
    if lines and lines[0].startswith("#!"):
        lines = lines[1:]
    return bool(lines) and any(lines[0] == f"{s} {LINE}" for s in styles)


def tracked_files():
    if shutil.which("git") is None:
        if os.environ.get("CI"):
            pytest.fail("git is not installed (CI): scripts/setup.sh installs it")
        pytest.skip("git is not installed")
    out = subprocess.run(["git", "-C", str(SOURCE_DIR), "ls-files", "-z", "--cached", "--others", "--exclude-standard"], capture_output=True, text=True)
    if out.returncode != 0:
        if os.environ.get("CI"):
            pytest.fail(f"git ls-files failed in {SOURCE_DIR} (CI): {out.stderr.strip()}")
        pytest.skip(f"{SOURCE_DIR} is not a git checkout")
    return [f for f in out.stdout.split("\0") if f]


def test_every_tracked_source_file_has_its_spdx_line():
    checked, missing = 0, []
    for rel in tracked_files():
        styles = comment_styles(rel)
        path = SOURCE_DIR / rel
        if styles is None or not path.is_file():  # a file deleted in the work tree is not checked
            continue
        checked += 1
        if not has_spdx_line(path.read_text(errors="replace"), styles):
            missing.append(rel)
    # The tree has a few hundred such files (373 when this test was written).
    assert checked > 300, checked
    assert missing == [], "no SPDX line (first line, or second after a shebang): " + ", ".join(missing)


@pytest.mark.parametrize("path,text,ok", [
    ("src/a.cc", f"// {LINE}\nint x;\n", True),
    ("src/a.cc", f"# {LINE}\nint x;\n", False),  # C++ needs //
    ("src/a.cc", f"int x;\n// {LINE}\n", False),  # not on the first line
    ("src/a.h", "// SPDX-License-Identifier: MIT\n", False),
    ("scripts/a.sh", f"#!/usr/bin/env bash\n# {LINE}\nset -e\n", True),
    ("scripts/a.sh", "#!/usr/bin/env bash\nset -e\n", False),
    ("tools/a.py", f'"""doc"""\n# {LINE}\n', False),
    ("CMakeLists.txt", f"# {LINE}\nproject(x)\n", True),
    ("cmake/version.h.in", f"// {LINE}\n", True),
    ("cmake/x.cmake.in", f"# {LINE}\n", True),
    (".ci/run", f"#!/usr/bin/env bash\n# {LINE}\n", True),
    ("tools/a.py", "", False),
])
def test_the_check_itself(path, text, ok):
    styles = comment_styles(path)
    assert styles is not None
    assert has_spdx_line(text, styles) is ok


def test_files_that_are_not_checked():
    for rel in ("README.md", "data/b747/aircraft.json", "LICENSE", "docs/figures/a.png"):
        assert comment_styles(rel) is None
