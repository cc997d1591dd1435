# SPDX-License-Identifier: Apache-2.0
"""The three example scripts a new user runs first, each in a temporary directory."""
import os
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


@pytest.mark.parametrize("script, outputs", [
    ("trim_and_linearize.py", ["linear_model.json", "trim_map_7000m.png"]),
    ("compare_qlpv_models.py", ["compare_deflection_1.png"]),
    ("build_export_function_substitution.py",
     ["function_substitution.mat", "function_substitution.json", "decomposition.png"]),
])
def test_example_runs(script, outputs, tmp_path):
    out = subprocess.run([sys.executable, str(EXAMPLES / script)], cwd=tmp_path, capture_output=True, text=True,
                         timeout=600, env=dict(os.environ, MPLBACKEND="Agg"))
    assert out.returncode == 0, out.stdout + out.stderr
    for name in outputs:
        assert (tmp_path / name).stat().st_size > 0, name


def test_example_help(tmp_path):
    out = subprocess.run([sys.executable, str(EXAMPLES / "compare_qlpv_models.py"), "--help"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and "--deflection" in out.stdout
