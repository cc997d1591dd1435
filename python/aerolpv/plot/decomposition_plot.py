# SPDX-License-Identifier: Apache-2.0
"""The Function Substitution coefficients f_i(z) of F_r(eta_z) = f_alpha eta_alpha
+ f_V eta_V + f_h eta_h: over (alpha, V) at one altitude from a
``FunctionDecomposition`` (:func:`decomposition`), or as slices through the trim
point, with the LP slack eps, from the CSV of ``write_decomposition_csv``
(:func:`read_decomposition_csv`, :func:`csv_figure`)."""

from __future__ import annotations

import math

import matplotlib
import numpy as np

from .. import _core
from ._common import edges, nearest_index, new_figure, read_csv_rows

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
    ih = nearest_index(alts, z_eq[2] if altitude_m is None else altitude_m)
    f = np.asarray(d.f)[:, :, ih]  # (n_alpha, n_speed, 5, 3)
    alpha = np.asarray(d.alpha_deg)
    speed = np.asarray(d.speed_m_s)
    fig = new_figure(figsize or (11.0, 3.2 * len(rows) + 0.6))
    axes = np.atleast_2d(fig.subplots(len(rows), 3, sharex=True, sharey=True, squeeze=False))
    for ir, row in enumerate(rows):
        for ic in range(3):
            ax = axes[ir, ic]
            values = f[:, :, _ROW_INDEX[row], ic]
            mesh = ax.pcolormesh(edges(speed), edges(alpha), values, shading="flat", cmap="viridis")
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


# The CSV of write_decomposition_csv (C++): one row per grid node and row of F.
_COEFFS = ("f_alpha", "f_speed", "f_altitude")
_UNITS = {"f_alpha": "per rad", "f_speed": "per m/s", "f_altitude": "per m"}
_ROW_UNITS = {"alpha": "rad/s", "q": "rad/s^2", "speed": "m/s^2", "theta": "rad/s", "altitude": "m/s"}
_NUMERIC = ("alpha_deg", "speed_m_s", "altitude_m", "F", "eps", *_COEFFS, "f_eq_alpha", "f_eq_speed",
            "f_eq_altitude")


def read_decomposition_csv(path):
    """The rows of a write_decomposition_csv file as dicts, the numbers as floats
    (empty: NaN) and ``degenerate`` as int. ValueError if it is not one."""
    _, rows = read_csv_rows(path, required=("row", "degenerate") + _NUMERIC)
    for r in rows:
        for k in _NUMERIC:
            r[k] = float(r[k]) if r[k] != "" else np.nan
        r["degenerate"] = int(r["degenerate"])
    return rows


def csv_figure(data, rows=("alpha", "q", "speed", "altitude")):
    """Slices of the decomposition through the trim point, one row of panels per
    equation row r (theta' is identically zero). Columns 1-2: f_alpha, f_speed
    against alpha at the trim altitude, one line per speed (the trim speed
    bold). Column 3: f_altitude against altitude at the trim alpha (at the trim
    altitude eta_h = 0 and f_altitude is held at f_eq). Column 4: eps over
    (alpha, V) at the trim altitude. The trim point (the degenerate node,
    f = f_eq) is marked with a star. ValueError when the file has no trim node
    or lacks a row."""
    trims = {r["row"]: r for r in data if r["degenerate"] == 1}
    if not trims:
        raise ValueError("no degenerate (trim) node in the file: was insert_trim_point off?")
    any_trim = next(iter(trims.values()))
    a0, v0, h0 = any_trim["alpha_deg"], any_trim["speed_m_s"], any_trim["altitude_m"]
    rows = list(rows)
    for row in rows:
        if row not in trims:
            raise ValueError(f"row '{row}' not in the file")
    alphas = sorted({r["alpha_deg"] for r in data})
    speeds = sorted({r["speed_m_s"] for r in data})
    fig = new_figure((18, 3.4 * len(rows)), layout=None)
    axes = fig.subplots(len(rows), 4, squeeze=False)
    cmap = matplotlib.colormaps["viridis"]

    def lines(ax, sel, xkey, c):
        for k, v in enumerate(speeds):
            pts = sorted((r[xkey], r[c]) for r in sel if r["speed_m_s"] == v)
            if not pts:
                continue
            x, y = zip(*pts)
            bold = abs(v - v0) < 1e-9
            ax.plot(x, y, color="k" if bold else cmap(k / max(1, len(speeds) - 1)), lw=2.2 if bold else 0.9,
                    label=f"V {v:g}" if bold or k % 3 == 0 else None)

    for i, row in enumerate(rows):
        trim = trims[row]
        sel_h = [r for r in data if r["row"] == row and r["altitude_m"] == h0]
        sel_a = [r for r in data if r["row"] == row and r["alpha_deg"] == a0]
        for j, c in enumerate(_COEFFS):
            ax = axes[i][j]
            if c == "f_altitude":
                lines(ax, sel_a, "altitude_m", c)
                ax.plot([h0], [trim["f_eq_altitude"]], "r*", ms=12, label="trim (f_eq)")
                ax.set_title(f"{row}': {c} ({_UNITS[c]}), alpha = {a0:.2f} deg", fontsize=9)
                ax.set_xlabel("h (m)")
            else:
                lines(ax, sel_h, "alpha_deg", c)
                ax.plot([a0], [trim["f_eq_" + c[2:]]], "r*", ms=12, label="trim (f_eq)")
                ax.set_title(f"{row}': {c} ({_UNITS[c]}), h = {h0:g} m", fontsize=9)
                ax.set_xlabel("alpha (deg)")
            ax.ticklabel_format(axis="y", useOffset=False, style="sci", scilimits=(-3, 3))
            ax.grid(alpha=0.3)
            if j == 0:
                ax.legend(fontsize=7)
        ax = axes[i][3]
        grid = np.full((len(speeds), len(alphas)), np.nan)
        for r in sel_h:
            grid[speeds.index(r["speed_m_s"]), alphas.index(r["alpha_deg"])] = r["eps"]
        im = ax.pcolormesh(alphas, speeds, grid, shading="nearest", cmap="magma")
        ax.plot([a0], [v0], "c*", ms=12)
        fig.colorbar(im, ax=ax)
        ax.set_title(f"{row}': LP slack eps ({_ROW_UNITS[row]} per typical deviation), h = {h0:g} m", fontsize=9)
        ax.set_xlabel("alpha (deg)")
        ax.set_ylabel("V (m/s)")
    fig.suptitle(f"Function Substitution decomposition F_r = sum f_i eta_i (trim alpha {a0:.2f} deg, "
                 f"V {v0:g} m/s, h {h0:g} m)")
    fig.tight_layout()
    return fig
