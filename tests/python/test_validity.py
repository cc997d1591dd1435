# SPDX-License-Identifier: Apache-2.0
"""Validity made visible (issue 23, section 4) from Python: where a run's
state left the data (SimulationSummary.left_data, data_exit), the status
completed_outside_data, and SimulationOptions.stop_on_leaving_data."""
import math

import numpy as np

import aerolpv

from conftest import PAPER_POINT

STEP = ["stabilizer=step:1:-20"]


def test_stabilizer_step_reports_where_it_left_the_data():
    r = aerolpv.simulate(**PAPER_POINT, inputs=STEP, duration_s=600)
    s = r.summary
    assert s.status == "completed_outside_data"
    assert s.completed
    assert s.left_data
    e = s.data_exit
    assert e["table"] == "cd_mach" and e["variable"] == "CL_star"
    assert e["lo"] == 0.0 and e["hi"] == 1.3
    assert e["value"] > e["hi"]
    # After the step at 1 s, bracketed by the accepted state before it.
    assert 1.0 < e["inside_time_s"] < e["time_s"] < 2.0
    assert "left the data of table cd_mach at t = " in s.data_exit_report
    assert "left the data" in str(s)
    assert s.to_dict()["left_data"]["time_s"] == e["time_s"]

    stopped = aerolpv.simulate(**PAPER_POINT, inputs=STEP, duration_s=600, stop_on_leaving_data=True)
    assert stopped.summary.status == "left_data"
    assert not stopped.summary.completed
    assert stopped.summary.final_time_s == e["time_s"]
    assert stopped.t[-1] <= e["time_s"]
    np.testing.assert_array_equal(stopped.x, r.x[: len(stopped.t)])


def test_a_run_inside_the_data_has_no_exit():
    r = aerolpv.simulate(**PAPER_POINT, inputs=["elevator=step:2:-0.5"], duration_s=10)
    assert r.summary.status == "completed"
    assert not r.summary.left_data
    assert r.summary.data_exit is None
    assert r.summary.data_exit_report == ""
    assert r.summary.to_dict()["left_data"] is None
    o = aerolpv.SimulationOptions()
    assert o.stop_on_leaving_data is False


def test_a_trim_outside_the_data_names_its_first_lookup(aircraft):
    inside = aerolpv.trim(aircraft, alpha_deg=2.29, speed_m_s=203.0, altitude_m=7000.0)
    assert inside.clamped_lookups == 0 and inside.outside_data is None
    # alpha 22 deg at 120 m/s, 3000 m: CL* beyond the drag table's axis end 1.3.
    out = aerolpv.trim(aircraft, alpha_deg=22.0, speed_m_s=120.0, altitude_m=3000.0)
    assert out.clamped_lookups > 0
    d = out.outside_data
    assert d["table"] == "cd_mach" and d["variable"] == "CL_star"
    assert d["hi"] == 1.3 and d["value"] > 1.3
    assert math.isfinite(d["value"])
    assert out.to_dict()["outside_data"] == d
