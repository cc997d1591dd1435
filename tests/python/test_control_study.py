# SPDX-License-Identifier: Apache-2.0
"""aerolpv.control_study from Python, on a small grid: the same results as the
CLI's results.json, and InputError for bad input."""
import json
import os
import subprocess

import pytest

import aerolpv


def test_small_study_matches_the_cli(tmp_path):
    kw = dict(scenarios=["regulation_1"], speed_grid_m_s=[190.0, 230.0], altitude_grid_m=[6000.0, 9000.0])
    res = aerolpv.control_study(out=tmp_path / "py", **kw)
    assert [d["kind"] for d in res["designs"]] == ["lti", "pointwise", "lpv_unbounded", "lpv_bounded"]
    assert all(d["ok"] for d in res["designs"])
    assert len(res["runs"]) == 4
    assert (tmp_path / "py" / "report.md").is_file()
    cli = os.environ.get("AEROLPV_CLI")
    if cli:
        subprocess.run([cli, "control-study", "--out", str(tmp_path / "cli"), "--no-figures", "--speed-grid", "190,230",
                        "--altitude-grid", "6000,9000", "--scenario", "regulation_1"], check=True,
                       capture_output=True)
        with open(tmp_path / "cli" / "results.json") as f:
            cli_res = json.load(f)
        res.pop("timing")
        assert cli_res == json.loads(json.dumps(res))


def test_bad_scenario_is_an_input_error():
    with pytest.raises(aerolpv.InputError, match="unknown scenario"):
        aerolpv.control_study(scenarios=["barrel_roll"])
