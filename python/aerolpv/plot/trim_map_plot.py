# SPDX-License-Identifier: Apache-2.0
"""The trim map in the (V, alpha) plane at one altitude, each cell coloured by
the primary reason its trim is or is not acceptable (Marcos & Balas 2001,
Fig. 2), with the paper's Table 2 trim points marked: from an
``aerolpv.TrimMapResult`` (:func:`trim_map`) or from the CSV of ``aerolpv
trim-map`` (:func:`read_map`, :func:`map_figure`; Fig. 2 of the report)."""

from __future__ import annotations

import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap
from matplotlib.lines import Line2D
from matplotlib.patches import Patch

from .. import _core
from ._common import edges, nearest_index, new_figure, read_csv_rows

#: The trim points of the paper's Table 2: (alpha deg, V m/s, h m).
PAPER_TRIM_POINTS = ((2.29, 203.0, 7000.0), (4.5, 185.0, 9000.0), (5.5, 195.0, 10000.0))

#: (reason as in aerolpv.TRIM_MAP_REASONS and the CSV, colour, legend text), in TrimMapReason order.
REASONS = (
    ("acceptable", "#2ca02c", "acceptable trim"),
    ("not_converged", "#000000", "no trim found"),
    ("elevator_limit", "#9ecae1", "elevator beyond its travel"),
    ("stabilizer_limit", "#c6b3e6", "stabilizer beyond its travel"),
    ("thrust_max", "#fdae6b", "thrust above maximum"),
    ("thrust_idle", "#fdd0a2", "thrust below idle"),
    ("alpha_range", "#bdbdbd", "alpha outside the data"),
    ("mach_range", "#e0e0e0", "Mach outside the data"),
    ("not_computed", "#ffffff", "not computed (cancelled)"),
)
_CODE = {name: k for k, (name, _, _) in enumerate(REASONS)}


def _draw_reasons(ax, grid, alphas, speeds):
    """Colours the cells of ``grid`` (reason codes, n_alpha x n_speed) and
    returns the legend patches of the reasons present, with their counts."""
    cmap = ListedColormap([c for _, c, _ in REASONS])
    norm = BoundaryNorm(np.arange(len(REASONS) + 1) - 0.5, cmap.N)
    ax.pcolormesh(edges(speeds), edges(alphas), grid, cmap=cmap, norm=norm, shading="flat")
    counts = {name: int(np.count_nonzero(grid == k)) for k, (name, _, _) in enumerate(REASONS)}
    handles = [Patch(facecolor=c, edgecolor="#666666", label=f"{text} ({counts[name]})")
               for name, c, text in REASONS if counts[name] > 0]
    return counts, handles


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
    alts = np.asarray(result.altitude_m)
    ih = nearest_index(alts, altitude_m)
    # (n_alpha, n_speed) indices into aerolpv.TRIM_MAP_REASONS, as codes of REASONS
    to_code = np.array([_CODE.get(name, _CODE["not_converged"]) for name in _core.TRIM_MAP_REASONS])
    reason = to_code[np.asarray(result.reason)[:, :, ih]]
    fig = new_figure(figsize)
    ax = fig.add_subplot()
    counts, handles = _draw_reasons(ax, reason, np.asarray(result.alpha_deg), np.asarray(result.speed_m_s))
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


def read_map(path):
    """(alpha deg, speed m/s, altitude m, reason) per row of a trim-map CSV;
    ValueError if it is not one."""
    _, rows = read_csv_rows(path, required=("alpha_deg", "speed_m_s", "altitude_m", "reason"))
    return [(float(r["alpha_deg"]), float(r["speed_m_s"]), float(r["altitude_m"]), r["reason"]) for r in rows]


def map_figure(rows, altitude=None, label=""):
    """The map of :func:`read_map` rows at ``altitude`` (m; default the first,
    else the nearest) as a new Figure, with the acceptable region outlined and
    the Table 2 points circled (filled at this altitude, hollow at others).

    Returns (fig, summary): summary is a dict with the altitude, the grid size
    and the acceptable percentage. ValueError if ``altitude`` is not in the map.
    """
    altitudes = sorted({r[2] for r in rows})
    alt = altitudes[0] if altitude is None else min(altitudes, key=lambda h: abs(h - altitude))
    if altitude is not None and abs(alt - altitude) > 1.0:
        raise ValueError(f"altitude {altitude} m is not in the map (has {altitudes})")
    rows = [r for r in rows if r[2] == alt]
    alphas = sorted({r[0] for r in rows})
    speeds = sorted({r[1] for r in rows})
    ia = {a: i for i, a in enumerate(alphas)}
    iv = {v: i for i, v in enumerate(speeds)}
    grid = np.full((len(alphas), len(speeds)), _CODE["not_computed"], dtype=int)
    for a, v, _, reason in rows:
        grid[ia[a], iv[v]] = _CODE.get(reason, _CODE["not_converged"])

    fig = new_figure((10, 6.5), layout=None)
    ax = fig.subplots()
    counts, handles = _draw_reasons(ax, grid, alphas, speeds)

    acceptable = grid == _CODE["acceptable"]
    if acceptable.any() and len(alphas) > 1 and len(speeds) > 1:
        ax.contour(speeds, alphas, acceptable.astype(float), levels=[0.5], colors="#006400", linewidths=1.2)

    for k, (a, v, h) in enumerate(PAPER_TRIM_POINTS, start=1):
        here = abs(h - alt) < 1.0
        if not (speeds[0] <= v <= speeds[-1] and alphas[0] <= a <= alphas[-1]):
            continue
        ax.plot(v, a, marker="o", markersize=10, markeredgewidth=2, markeredgecolor="#b30000",
                markerfacecolor="#ff3333" if here else "none", zorder=5)
        point_text = f"model {k}: {a:g} deg, {v:g} m/s, {h:g} m" + ("" if here else " (other altitude)")
        ax.annotate(point_text, (v, a), xytext=(10, 8), textcoords="offset points", fontsize=9, color="#7f0000",
                    bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="#b30000", alpha=0.85), zorder=6)

    total = grid.size
    handles.append(Line2D([], [], color="#006400", linewidth=1.2, label="acceptable region boundary"))
    for fill, where in (("#ff3333", "this altitude"), ("none", "other altitude")):
        handles.append(Line2D([], [], marker="o", linestyle="none", markersize=9, markeredgewidth=2,
                              markeredgecolor="#b30000", markerfacecolor=fill,
                              label=f"Table 2 trim point, {where}"))
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=9, frameon=True,
              title="primary reason (points)", title_fontsize=9)

    ax.set_xlabel("true airspeed V (m/s)")
    ax.set_ylabel("angle of attack alpha (deg)")
    frac = 100.0 * counts["acceptable"] / total if total else 0.0
    title = f"Trim map at h = {alt:g} m: {counts['acceptable']} of {total} points acceptable ({frac:.1f} %)"
    if label:
        title += f"\n{label}"
    ax.set_title(title, fontsize=11)
    ax.set_xlim(edges(speeds)[0], edges(speeds)[-1])
    ax.set_ylim(edges(alphas)[0], edges(alphas)[-1])
    ax.grid(True, color="#444444", alpha=0.15, linewidth=0.5)
    fig.tight_layout()
    return fig, {"altitude_m": alt, "n_alpha": len(alphas), "n_speed": len(speeds), "acceptable_percent": frac}
