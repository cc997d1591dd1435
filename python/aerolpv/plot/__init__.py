# SPDX-License-Identifier: Apache-2.0
"""Plots of aerolpv results with matplotlib (Agg; no display needed), and the
figures the command line draws (``python3 -m aerolpv.plot SUBCOMMAND``).

Every function builds a new :class:`matplotlib.figure.Figure` with the
object-oriented API (no pyplot state) and returns it, so callers restyle it
and save it with ``fig.savefig("file.png")``.

* :func:`time_responses` -- the paper's five panels (alpha, q, V, theta, h) of
  one or several simulations, e.g. the nonlinear model against quasi-LPV models.
* :func:`trim_map` -- the trim map in the (alpha, V) plane at one altitude,
  coloured by the reason each point is or is not an acceptable trim, with the
  paper's trim points marked (Marcos & Balas, Fig. 2).
* :func:`decomposition` -- the Function Substitution coefficients f_i(z) over
  (alpha, V) at one altitude, one panel per row and component.
* :func:`input_history` -- the three inputs of one or several simulations.

Modules: ``_common`` (figure creation, atomic saving, CSV reading, cell
edges), ``time_plot``, ``trim_map_plot``, ``decomposition_plot``,
``control_study`` (the control study's figures), ``report`` (the
reproduction's figures) and ``__main__`` (the command line: ``report``,
``trim-map``, ``states``, ``decomposition``, ``control-study``).
"""

from .decomposition_plot import decomposition
from .time_plot import input_history, time_responses
from .trim_map_plot import PAPER_TRIM_POINTS, trim_map

__all__ = ["time_responses", "input_history", "trim_map", "decomposition", "PAPER_TRIM_POINTS"]
