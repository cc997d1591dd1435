# SPDX-License-Identifier: Apache-2.0
"""aerolpv.plot returns matplotlib Figures (Agg) that save to PNG."""
import numpy as np
import pytest
from matplotlib.figure import Figure

import aerolpv
import aerolpv.plot
from conftest import PAPER_POINT


def _saved(fig, path):
    assert isinstance(fig, Figure)
    fig.savefig(str(path), dpi=60)
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000
    return data


def test_time_responses(tmp_path):
    runs = {name: aerolpv.simulate(name, **PAPER_POINT, inputs=aerolpv.PAPER_DEFLECTIONS[2], duration_s=30)
            for name in ("nonlinear", "state", "function")}
    fig = aerolpv.plot.time_responses(runs, title="deflection 2")
    axes = fig.get_axes()
    assert len(axes) == 5
    assert [a.get_ylabel() for a in axes] == ["alpha [deg]", "q [deg/s]", "V [m/s]", "theta [deg]", "h [m]"]
    assert len(axes[0].get_lines()) == 3
    np.testing.assert_allclose(axes[0].get_lines()[0].get_ydata(), runs["nonlinear"].alpha_deg)
    _saved(fig, tmp_path / "responses.png")
    _saved(aerolpv.plot.time_responses(runs["nonlinear"], deviations=True), tmp_path / "one.png")
    _saved(aerolpv.plot.input_history(list(runs.values())), tmp_path / "inputs.png")


def test_trim_map_plot(aircraft, tmp_path):
    m = aerolpv.compute_trim_map(aircraft, alpha_deg=np.arange(-1.0, 8.01, 1.0),
                                 speed_m_s=np.arange(150.0, 260.1, 10.0), altitude_m=[7000.0, 9000.0])
    fig = aerolpv.plot.trim_map(m, altitude_m=7000.0)
    ax = fig.get_axes()[0]
    assert ax.get_xlabel() == "V [m/s]" and ax.get_ylabel() == "alpha [deg]"
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert any(l.startswith("acceptable") for l in labels) and "paper trim point (Table 2)" in labels
    _saved(fig, tmp_path / "map.png")
    _saved(aerolpv.plot.trim_map(m, altitude_m=9000.0), tmp_path / "map9000.png")


def test_decomposition_plot(function_model, tmp_path):
    fig = aerolpv.plot.decomposition(function_model, rows=("alpha", "q"))
    assert len([a for a in fig.get_axes() if a.get_title()]) == 6
    _saved(fig, tmp_path / "f.png")
    _saved(aerolpv.plot.decomposition(function_model.decomposition, rows="speed", altitude_m=9000), tmp_path / "f9.png")


def test_plot_bad_input():
    with pytest.raises(aerolpv.InputError, match="SimulationResult"):
        aerolpv.plot.time_responses([1, 2])
    with pytest.raises(aerolpv.InputError, match="TrimMapResult"):
        aerolpv.plot.trim_map("map")
    with pytest.raises(aerolpv.InputError, match="row 'pitch' is unknown"):
        aerolpv.plot.decomposition(object.__new__(type("D", (), {"f": 0, "z_eq": 0})), rows=["pitch"])
