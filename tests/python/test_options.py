# SPDX-License-Identifier: Apache-2.0
"""The Options classes generated from the C++ schemas (SimulationOptions,
ModelFactoryOptions with its grids, TrimOptions): keyword construction, units
(degrees at the boundary, SI inside), ranges, dict and repr, and that
simulate()/make_model() give the same runs whichever way the options come."""

import math

import numpy as np
import pytest

import aerolpv


def test_simulation_options_fields_ranges_and_dict():
    o = aerolpv.SimulationOptions(duration_s=20, integrator="rk4")
    assert o.duration_s == 20 and o.integrator == "rk4" and o.rtol == 1e-8
    with pytest.raises(ValueError, match=r"rtol = 0 is outside \[1e-14, 1\]"):
        o.rtol = 0.0
    with pytest.raises(ValueError, match="integrator"):
        o.integrator = "euler"
    with pytest.raises(TypeError, match="unknown option 'duration'"):
        aerolpv.SimulationOptions(duration=5)
    d = o.to_dict()
    assert d["duration_s"] == 20 and d["integrator"] == "rk4"
    again = aerolpv.SimulationOptions.from_dict(d)
    assert again.to_dict() == d
    assert repr(o).startswith("SimulationOptions(") and "duration_s=20.0" in repr(o)


def test_model_factory_options_degrees_lists_and_nested():
    o = aerolpv.ModelFactoryOptions(trim_alpha_deg=4.5, lambda_=0.01)
    assert o.trim_alpha_deg == pytest.approx(4.5, abs=1e-13)
    assert o.to_dict()["lambda"] == 0.01  # the JSON name; Python's is lambda_ (a keyword)
    # The grid axes in degrees, as lists; the default Jacobian grid is -2:1:12 deg.
    assert o.jacobian_grid.alpha_deg == pytest.approx(list(np.arange(-2.0, 12.5, 1.0)), abs=1e-12)
    o.jacobian_grid = dict(speed_m_s=[180.0, 200.0])  # a dict of the nested fields, on the defaults
    assert o.jacobian_grid.speed_m_s == [180.0, 200.0]
    assert len(o.jacobian_grid.altitude_m) == 7
    o.jacobian_grid.trim.max_iterations = 25  # nested objects are references
    assert o.to_dict()["jacobian_grid"]["trim"]["max_iterations"] == 25
    with pytest.raises(ValueError, match="must be a list of numbers"):
        o.function_grid.speed_m_s = 200.0
    with pytest.raises(ValueError, match="scales must have 3 elements"):
        o.function_grid.scales = [1.0, 2.0]
    with pytest.raises(ValueError, match=r"gamma = -1 is outside \[0, inf\]"):
        o.gamma = -1.0
    with pytest.raises(ValueError, match="stop, continue"):
        o.trim_failure_policy = "halt"


def test_simulate_options_object_dict_and_keywords_agree():
    inputs = ["elevator=step:2:-0.5"]
    by_keywords = aerolpv.simulate(inputs=inputs, duration_s=10, rate_hz=5)
    by_object = aerolpv.simulate(inputs=inputs, options=aerolpv.SimulationOptions(duration_s=10, output_rate_hz=5))
    by_dict = aerolpv.simulate(inputs=inputs, options=dict(duration_s=10, output_rate_hz=5))
    assert len(by_keywords) == 51
    np.testing.assert_array_equal(by_keywords.x, by_object.x)
    np.testing.assert_array_equal(by_keywords.x, by_dict.x)
    # Keywords override the object's fields.
    shorter = aerolpv.simulate(inputs=inputs, options=aerolpv.SimulationOptions(duration_s=10), duration_s=4)
    assert shorter.t[-1] == 4.0
    with pytest.raises(TypeError, match="options must be a SimulationOptions"):
        aerolpv.simulate(options=3)


def test_model_options_reach_the_model_and_default_to_the_start_point():
    grid = dict(alpha_deg=[0.0, 2.0, 4.0], speed_m_s=[190.0, 210.0], altitude_m=[6000.0, 8000.0])
    mf = aerolpv.ModelFactoryOptions(gamma=0.2, function_grid=grid)
    a = aerolpv.simulate("function", inputs=["elevator=step:2:-0.5"], duration_s=5, model_options=mf)
    b = aerolpv.simulate("function", inputs=["elevator=step:2:-0.5"], duration_s=5,
                         model_options=dict(gamma=0.2, function_grid=grid))
    np.testing.assert_array_equal(a.x, b.x)
    m = aerolpv.make_model("function", options=mf)
    assert m.decomposition.gamma == 0.2 and m.decomposition.shape == (4, 3, 3)  # trim point 2.29 deg inserted
    # No inputs: started at its own trim point (the start), the model is at rest.
    around = dict(alpha_deg=[2.0, 4.0, 6.0], speed_m_s=[170.0, 200.0], altitude_m=[8000.0, 10000.0])
    rest = aerolpv.simulate("function", alpha_deg=4.5, speed_m_s=185.0, altitude_m=9000.0, duration_s=5,
                            model_options=dict(function_grid=around))
    assert np.abs(rest.x[-1] - rest.x[0]).max() < 1e-9
    with pytest.raises(ValueError, match="function_grid.gamma = 0.3 is not used"):
        aerolpv.make_model("function", options=dict(function_grid=dict(gamma=0.3)))


def test_trim_options_keep_their_warm_starts():
    o = aerolpv.TrimOptions(max_iterations=30, initial_alpha_deg=3.0)
    assert o.max_iterations == 30 and o.initial_alpha_deg == pytest.approx(3.0)
    assert o.initial_guess is None
    o.initial_guess = [0.0, 0.01, 40000.0]
    assert o.initial_guess[2] == 40000.0
    with pytest.raises(ValueError, match=r"max_iterations = 0 is outside \[1, 10000\]"):
        aerolpv.TrimOptions(max_iterations=0)
    assert "initial_guess" not in o.to_dict()  # per call, not a setting
    assert math.isclose(aerolpv.TrimOptions().tolerance, 1e-11)
