"""Plots of aerolpv results with matplotlib (Agg; no display needed).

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
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg", force=False)

import numpy as np  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Patch  # noqa: E402

from . import _core

__all__ = ["time_responses", "input_history", "trim_map", "decomposition", "PAPER_TRIM_POINTS"]

#: The trim points of the paper's Table 2: (alpha deg, V m/s, h m).
PAPER_TRIM_POINTS = ((2.29, 203.0, 7000.0), (4.5, 185.0, 9000.0), (5.5, 195.0, 10000.0))

# (attribute of SimulationResult, axis label) in the paper's panel order.
_STATE_PANELS = (
    ("alpha_deg", "alpha [deg]"),
    ("q_deg_s", "q [deg/s]"),
    ("speed_m_s", "V [m/s]"),
    ("theta_deg", "theta [deg]"),
    ("altitude_m", "h [m]"),
)
_INPUT_PANELS = (
    ("elevator_deg", "elevator [deg]"),
    ("stabilizer_deg", "stabilizer [deg]"),
    ("thrust_n", "thrust/engine [N]"),
)
_STYLES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1)), (0, (3, 1, 1, 1, 1, 1)))

# Colours of the trim-map reasons (TRIM_MAP_REASONS order).
_REASON_COLOURS = {
    "acceptable": "#2ca02c",
    "not_converged": "#7f7f7f",
    "elevator_limit": "#ff7f0e",
    "stabilizer_limit": "#1f77b4",
    "thrust_max": "#d62728",
    "thrust_idle": "#9467bd",
    "alpha_range": "#8c564b",
    "mach_range": "#e377c2",
    "not_computed": "#ffffff",
}


def _new_figure(figsize):
    fig = Figure(figsize=figsize, layout="constrained")
    FigureCanvasAgg(fig)  # attach a canvas: fig.savefig works everywhere
    return fig


def _as_runs(results, labels):
    """(list of results, list of labels) from one result, a list or a dict."""
    if isinstance(results, dict):
        labels = list(results.keys()) if labels is None else list(labels)
        runs = list(results.values())
    elif isinstance(results, (list, tuple)):
        runs = list(results)
    else:
        runs = [results]
    if not runs:
        raise _core.InputError("plot: no simulation results given")
    for r in runs:
        if not hasattr(r, "t") or not hasattr(r, "alpha_deg"):
            raise _core.InputError(
                f"plot: expected aerolpv.SimulationResult objects, got {type(r).__name__}")
    if labels is None:
        labels = [getattr(r, "model_name", f"run {i + 1}") or f"run {i + 1}" for i, r in enumerate(runs)]
    labels = list(labels)
    if len(labels) != len(runs):
        raise _core.InputError(f"plot: {len(labels)} labels for {len(runs)} results")
    return runs, labels


def time_responses(results, labels=None, title=None, deviations=False, figsize=(8.0, 10.0)):
    """The paper's five state panels (alpha, q, V, theta, h) against time.

    Parameters
    ----------
    results : SimulationResult, list of them, or dict label -> result
        The first one is the reference (e.g. the nonlinear model), drawn solid;
        the others dashed, dash-dotted, ...
    labels : list of str, optional
        Legend entries (default: the model names or the dict keys).
    title : str, optional
        Figure title.
    deviations : bool
        Plot each state minus its initial value (the paper's figures show
        absolute values; deviations make small responses visible).
    figsize : (float, float)
        Inches.

    Returns
    -------
    matplotlib.figure.Figure
    """
    runs, labels = _as_runs(results, labels)
    fig = _new_figure(figsize)
    axes = fig.subplots(len(_STATE_PANELS), 1, sharex=True)
    for ax, (attr, label) in zip(axes, _STATE_PANELS):
        for i, (run, name) in enumerate(zip(runs, labels)):
            y = np.asarray(getattr(run, attr))
            if deviations and y.size:
                y = y - y[0]
            ax.plot(run.t, y, linestyle=_STYLES[i % len(_STYLES)], linewidth=1.6 if i == 0 else 1.3,
                    label=name)
        ax.set_ylabel(("d" if deviations else "") + label)
        ax.grid(True, alpha=0.3)
        ax.ticklabel_format(axis="y", useOffset=False)
    axes[-1].set_xlabel("time [s]")
    axes[0].legend(loc="best", fontsize="small")
    stopped = [f"{n} stopped at {r.summary.final_time_s:.1f} s" for r, n in zip(runs, labels) if not r.completed]
    if title or stopped:
        fig.suptitle("\n".join(([title] if title else []) + stopped), fontsize="medium")
    return fig


def input_history(results, labels=None, title=None, figsize=(8.0, 6.0)):
    """The three absolute inputs (elevator deg, stabilizer deg, thrust N) against time.

    Arguments as :func:`time_responses`. Returns the Figure.
    """
    runs, labels = _as_runs(results, labels)
    fig = _new_figure(figsize)
    axes = fig.subplots(len(_INPUT_PANELS), 1, sharex=True)
    for ax, (attr, label) in zip(axes, _INPUT_PANELS):
        for i, (run, name) in enumerate(zip(runs, labels)):
            ax.step(run.t, getattr(run, attr), where="post", linestyle=_STYLES[i % len(_STYLES)], label=name)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.ticklabel_format(axis="y", useOffset=False)
    axes[-1].set_xlabel("time [s]")
    axes[0].legend(loc="best", fontsize="small")
    if title:
        fig.suptitle(title, fontsize="medium")
    return fig


def _edges(centres):
    """Cell edges around grid centres (for pcolormesh)."""
    c = np.asarray(centres, dtype=float)
    if c.size == 1:
        return np.array([c[0] - 0.5, c[0] + 0.5])
    mid = 0.5 * (c[1:] + c[:-1])
    return np.concatenate(([c[0] - (mid[0] - c[0])], mid, [c[-1] + (c[-1] - mid[-1])]))


def _altitude_index(altitudes, altitude_m):
    altitudes = np.asarray(altitudes)
    if altitude_m is None:
        return 0
    return int(np.argmin(np.abs(altitudes - float(altitude_m))))


def trim_map(result, altitude_m=None, paper_points=True, title=None, figsize=(8.0, 6.0)):
    """The trim map in the (alpha, V) plane at one altitude, coloured by reason.

    Parameters
    ----------
    result : TrimMapResult
        From :func:`aerolpv.compute_trim_map`.
    altitude_m : float, optional
        The altitude to show (the nearest map altitude; default the first).
    paper_points : bool
        Mark the paper's Table 2 trim points that lie at this altitude
        (within half an altitude step) with a star and their label.
    title : str, optional
    figsize : (float, float)

    Returns
    -------
    matplotlib.figure.Figure
        Reasons are ``aerolpv.TRIM_MAP_REASONS``; the legend lists those present
        with their counts.
    """
    if not hasattr(result, "reason") or not hasattr(result, "alpha_deg"):
        raise _core.InputError(f"trim_map: expected an aerolpv.TrimMapResult, got {type(result).__name__}")
    names = list(_core.TRIM_MAP_REASONS)
    alts = np.asarray(result.altitude_m)
    ih = _altitude_index(alts, altitude_m)
    reason = np.asarray(result.reason)[:, :, ih]  # (n_alpha, n_speed)
    alpha = np.asarray(result.alpha_deg)
    speed = np.asarray(result.speed_m_s)
    cmap = ListedColormap([_REASON_COLOURS[n] for n in names])
    norm = BoundaryNorm(np.arange(len(names) + 1) - 0.5, cmap.N)
    fig = _new_figure(figsize)
    ax = fig.add_subplot()
    ax.pcolormesh(_edges(speed), _edges(alpha), reason, cmap=cmap, norm=norm, shading="flat")
    counts = {n: int(np.count_nonzero(reason == i)) for i, n in enumerate(names)}
    handles = [Patch(facecolor=_REASON_COLOURS[n], edgecolor="k", linewidth=0.3,
                     label=f"{n.replace('_', ' ')} ({counts[n]})") for n in names if counts[n] > 0]
    if paper_points:
        step = np.min(np.diff(alts)) / 2 if alts.size > 1 else 500.0
        labelled = False
        for k, (a, v, h) in enumerate(PAPER_TRIM_POINTS, start=1):
            if abs(h - alts[ih]) <= step:
                (pt,) = ax.plot(v, a, marker="*", markersize=14, color="gold", markeredgecolor="k",
                                linestyle="none")
                ax.annotate(f"model {k}: {a} deg, {v:g} m/s", (v, a), textcoords="offset points",
                            xytext=(8, 6), fontsize="small")
                if not labelled:  # one legend entry for the stars
                    pt.set_label("paper trim point (Table 2)")
                    handles.append(pt)
                    labelled = True
    ax.set_xlabel("V [m/s]")
    ax.set_ylabel("alpha [deg]")
    ax.legend(handles=handles, loc="upper right", fontsize="small", framealpha=0.9)
    frac = counts.get("acceptable", 0) / max(1, reason.size)
    ax.set_title(title or f"Trim map at h = {alts[ih]:g} m: {100 * frac:.1f} % acceptable", fontsize="medium")
    return fig


_ROW_INDEX = {name: i for i, name in enumerate(_core.STATE_NAMES)}
_COMPONENT_LABELS = ("f_alpha [per rad]", "f_V [per m/s]", "f_h [per m]")


def decomposition(decomp, rows=("alpha", "q", "speed"), altitude_m=None, title=None, figsize=None):
    """The Function Substitution coefficients f_i(z) over (alpha, V) at one altitude.

    Parameters
    ----------
    decomp : FunctionDecomposition or FunctionSubstitutionModel
        The decomposition (``model.decomposition``).
    rows : sequence of str
        Which rows of F to show (state names: 'alpha', 'q', 'speed', 'theta',
        'altitude'); one figure row each, one column per component
        (f_alpha, f_V, f_h).
    altitude_m : float, optional
        The altitude shown (nearest grid altitude; default the trim altitude).
    title : str, optional
    figsize : (float, float), optional

    Returns
    -------
    matplotlib.figure.Figure
        One cell per grid point coloured by f_i in SI units (per rad, per m/s,
        per m of eta_z), the trim point marked with a star. On the trim
        altitude's plane eta_h = 0, so f_h is held at f_eq there (a constant).
    """
    d = getattr(decomp, "decomposition", decomp)
    if not hasattr(d, "f") or not hasattr(d, "z_eq"):
        raise _core.InputError(f"decomposition: expected a FunctionDecomposition, got {type(decomp).__name__}")
    rows = [rows] if isinstance(rows, str) else list(rows)
    for r in rows:
        if r not in _ROW_INDEX:
            raise _core.InputError(f"decomposition: row '{r}' is unknown (allowed: {', '.join(_ROW_INDEX)})")
    z_eq = np.asarray(d.z_eq)
    alts = np.asarray(d.altitude_m)
    ih = _altitude_index(alts, z_eq[2] if altitude_m is None else altitude_m)
    f = np.asarray(d.f)[:, :, ih]  # (n_alpha, n_speed, 5, 3)
    alpha = np.asarray(d.alpha_deg)
    speed = np.asarray(d.speed_m_s)
    fig = _new_figure(figsize or (11.0, 3.2 * len(rows) + 0.6))
    axes = np.atleast_2d(fig.subplots(len(rows), 3, sharex=True, sharey=True, squeeze=False))
    for ir, row in enumerate(rows):
        for ic in range(3):
            ax = axes[ir, ic]
            values = f[:, :, _ROW_INDEX[row], ic]
            mesh = ax.pcolormesh(_edges(speed), _edges(alpha), values, shading="flat", cmap="viridis")
            if np.allclose(values, values.flat[0], rtol=1e-12, atol=0.0):
                # e.g. f_h on the trim altitude's plane: eta_h = 0 there, so f_h
                # is not identified and is held at f_eq.
                ax.text(0.5, 0.5, f"constant {values.flat[0]:.3g}\n(held at f_eq)", transform=ax.transAxes,
                        ha="center", va="center", fontsize="small", color="w")
            else:
                fig.colorbar(mesh, ax=ax, format="%.2g")
            ax.plot(z_eq[1], math.degrees(z_eq[0]), marker="*", color="gold", markeredgecolor="k",
                    markersize=12, linestyle="none")
            ax.set_title(f"row {row}': {_COMPONENT_LABELS[ic]}", fontsize="small")
            if ic == 0:
                ax.set_ylabel("alpha [deg]")
            if ir == len(rows) - 1:
                ax.set_xlabel("V [m/s]")
    fig.suptitle(title or (f"Function Substitution f_i(z) at h = {alts[ih]:g} m (gamma {d.gamma:g}; "
                           f"star: trim point {math.degrees(z_eq[0]):.2f} deg, {z_eq[1]:g} m/s, {z_eq[2]:g} m)"),
                 fontsize="medium")
    return fig
