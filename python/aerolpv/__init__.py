# SPDX-License-Identifier: Apache-2.0
"""aerolpv: the Boeing 747-100/200 nonlinear longitudinal model of Marcos & Balas
(2001), its trim, linearisation and quasi-LPV models, from Python.

The compiled core is ``aerolpv._core`` (pybind11 bindings of the C++ library);
this package re-exports it and adds :mod:`aerolpv.plot`.

Units
-----
* State vectors are SI, in the order ``[alpha rad, q rad/s, V m/s, theta rad, h m]``
  (:data:`STATE_NAMES`, :data:`STATE_UNITS`); input vectors are absolute,
  ``[elevator rad, stabilizer rad, thrust N per engine]`` (:data:`INPUT_NAMES`).
* Scalar arguments carry their unit in their name, and angles are in degrees at
  this boundary, as on the command line: ``alpha_deg``, ``gamma_deg``,
  ``speed_m_s``, ``altitude_m``. Named accessors of results do the same
  (``result.alpha_deg``, ``trim.elevator_deg``).

Errors
------
Bad arguments (wrong array shape, NaN, an unknown name, a value out of range)
raise :class:`InputError`, a :class:`ValueError`; bad data files raise
:class:`DataError` (a :class:`RuntimeError`); unwritable outputs raise
:class:`OutputError` (an :class:`OSError`). All derive from :class:`Error`.
A trim that does not converge or a simulation that stops early is an outcome
reported in the result, never an exception.

Quick start
-----------
>>> import aerolpv
>>> ac = aerolpv.load_b747()
>>> tr = aerolpv.trim_level_flight(ac, alpha_deg=2.29, speed_m_s=203, altitude_m=7000)
>>> lin = aerolpv.linearize_at_trim(ac, 2.29, 203, 7000)
>>> run = aerolpv.simulate("nonlinear", 2.29, 203, 7000, inputs=["elevator=step:2:-0.5"])
>>> run.alpha_deg[-1]  # doctest: +SKIP
"""

import os as _os
from pathlib import Path as _Path

from . import _core
from ._core import *  # noqa: F401,F403  (the bound API, documented in docs/python.md)
from ._core import (  # noqa: F401  (names used below, and for static tools)
    Aircraft,
    DataError,
    Error,
    InputError,
    OutputError,
    default_data_dir,
)

__version__ = _core.__version__


def _present_as_aerolpv():
    # Show the bound classes and exceptions as aerolpv.X rather than
    # aerolpv._core.X (in reprs and tracebacks).
    for _name in dir(_core):
        _obj = getattr(_core, _name)
        if isinstance(_obj, type) and getattr(_obj, "__module__", "") == "aerolpv._core":
            try:
                _obj.__module__ = "aerolpv"
            except (AttributeError, TypeError):
                pass


_present_as_aerolpv()

#: The copy of the built-in data installed inside the package (if any).
_BUNDLED_DATA_DIR = _Path(__file__).resolve().parent / "data"


def _data_dir_or_bundled(data_dir):
    """``data_dir`` if given; else the library's default (``$AEROLPV_DATA_DIR``,
    installed data, source tree); else the copy installed with this package."""
    if data_dir is not None:
        return _os.fspath(data_dir)
    if _os.environ.get("AEROLPV_DATA_DIR"):
        return None
    try:
        default_data_dir()
        return None
    except DataError:
        if (_BUNDLED_DATA_DIR / "b747" / "aircraft.json").is_file():
            return str(_BUNDLED_DATA_DIR)
        raise


def load_b747(data_dir=None, mass_kg=None, iyy_kg_m2=None, xcg_mac=None) -> Aircraft:
    """Load the built-in Boeing 747-100/200.

    Parameters
    ----------
    data_dir : str or path-like, optional
        Directory holding ``b747/aircraft.json``. Default: ``$AEROLPV_DATA_DIR``,
        the installed data, the source tree aerolpv was built from, and finally the
        copy installed inside this package.
    mass_kg : float, optional
        Mass override, kg, in [1e5, 5e5] (CLI ``--mass-kg``).
    iyy_kg_m2 : float, optional
        Pitch inertia override, kg m^2, in [1e6, 1e9] (CLI ``--iyy-kg-m2``).
    xcg_mac : float, optional
        Centre-of-gravity override, fraction of MAC, in [0.05, 0.45] (CLI ``--xcg``).

    Returns
    -------
    Aircraft
        Immutable; ``params`` and ``limits`` are read-only.

    Raises
    ------
    DataError
        Missing or malformed data (the message names the file and line or field).
    InputError
        An override out of range.
    """
    return _core.load_b747(_data_dir_or_bundled(data_dir), mass_kg, iyy_kg_m2, xcg_mac)


_DEFAULT_AIRCRAFT = None


def default_aircraft() -> Aircraft:
    """The built-in B747 as ``load_b747()`` loads it, loaded once and cached (the
    default ``aircraft`` of :func:`simulate` and the model builders)."""
    global _DEFAULT_AIRCRAFT
    if _DEFAULT_AIRCRAFT is None:
        _DEFAULT_AIRCRAFT = load_b747()
    return _DEFAULT_AIRCRAFT


def paper_point():
    """The paper's trim point as a dict: alpha 2.29 deg, 203 m/s, 7000 m."""
    return dict(_core._PAPER_TRIM_POINT)  # trim/paper_point.h


#: The paper's input deflections 1-3 and the strong doublet (Table 1), as input specs.
PAPER_DEFLECTIONS = {
    1: ["elevator=step:2:-0.5"],
    2: ["stabilizer=pulses:2-5:+0.5,12-15:-0.5"],
    3: ["thrust=step:2:40000"],
    "strong": ["stabilizer=pulses:2-10:+5,20-28:-5"],
}


def __getattr__(name):
    # `aerolpv.plot` imports matplotlib; load it on first use only.
    if name == "plot":
        import importlib

        return importlib.import_module(".plot", __name__)
    raise AttributeError(f"module 'aerolpv' has no attribute {name!r}")


def control_study(out=None, scenarios=(), speed_grid_m_s=(), altitude_grid_m=(), sensor_noise=True,
                  figures=False, data_dir=""):
    """The 747 LPV flight-control study (``aerolpv control-study``, docs/control.md).

    Builds the design model, designs the four controllers (LTI at the paper's
    point, pointwise-interpolated, LPV rate-unbounded, LPV rate-bounded),
    checks them at every node and flies them through the scenarios on the
    nonlinear model. Returns the ``results.json`` content as a dict (plus
    ``"timing"``). With ``out``, also writes the report directory (report.md,
    report.html, results.json, timing.json, data/); ``figures=True`` draws the
    figures first with :mod:`aerolpv.plot.control_study` (in this process; a
    figure that fails is reported as a warning and the report says the figures
    were not drawn).

    ``scenarios``: names to fly (default all); ``speed_grid_m_s`` /
    ``altitude_grid_m``: another design grid (default 170-260 m/s x
    5,000-11,000 m). Unknown names or bad grids raise :class:`InputError`.
    """
    results, handle = _core._control_study(str(out) if out else "", list(scenarios), list(speed_grid_m_s),
                                           list(altitude_grid_m), bool(sensor_noise), str(data_dir))
    if out:
        drawn = False
        if figures:
            import warnings

            from .plot import control_study as _figures
            try:
                _figures.draw_all(str(out))
                drawn = True
            except Exception as e:  # noqa: BLE001 - the report says so; the study's numbers stand
                warnings.warn(f"aerolpv.control_study: figures not drawn: {type(e).__name__}: {e}", stacklevel=2)
        handle.write(str(out), drawn)
    return results
