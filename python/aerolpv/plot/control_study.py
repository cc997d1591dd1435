# SPDX-License-Identifier: Apache-2.0
"""The figures of ``aerolpv control-study DIR`` (and ``aerolpv.control_study(...,
figures=True)``): reads DIR/data/*.csv and writes
DIR/figures/{envelope,nodal_margins,climb,descent,regulation}.png."""

from __future__ import annotations

import os

from ._common import new_figure, read_csv_columns, save_figure

DESIGNS = ("lti", "pointwise", "lpv_unbounded", "lpv_bounded")
LABELS = {"lti": "LTI (paper point)", "pointwise": "pointwise, interpolated",
          "lpv_unbounded": "LPV rate-unbounded", "lpv_bounded": "LPV rate-bounded"}
STYLE = {"lti": dict(color="tab:gray", ls="--"), "pointwise": dict(color="tab:orange", ls="-."),
         "lpv_unbounded": dict(color="tab:blue", ls="-"), "lpv_bounded": dict(color="tab:green", ls=":")}
#: The figure files, in the order draw_all writes them.
FILES = ("envelope.png", "nodal_margins.png", "climb.png", "descent.png", "regulation.png")


def _data(d, name):
    return read_csv_columns(os.path.join(d, "data", name))


def _run(d, scenario, design):
    """The columns of DIR/data/run_<scenario>_<design>.csv, None if not flown."""
    p = os.path.join(d, "data", f"run_{scenario}_{design}.csv")
    return read_csv_columns(p) if os.path.exists(p) else None


def envelope(d, out):
    """The level-trim region, the design grid and the flown paths in (V, h)."""
    reg = _data(d, "trim_region.csv")
    grid = _data(d, "grid.csv")
    fig = new_figure((7, 5), layout=None)
    ax = fig.subplots()
    ok = [i for i, a in enumerate(reg["acceptable"]) if a > 0.5]
    bad = [i for i, a in enumerate(reg["acceptable"]) if a <= 0.5]
    ax.scatter([reg["speed_m_s"][i] for i in ok], [reg["altitude_m"][i] for i in ok], s=6, c="#cde6c5",
               marker="s", label="acceptable level trim")
    ax.scatter([reg["speed_m_s"][i] for i in bad], [reg["altitude_m"][i] for i in bad], s=6, c="#f2c6c6",
               marker="s", label="no acceptable trim")
    act = [i for i, a in enumerate(grid["active"]) if a > 0.5]
    ina = [i for i, a in enumerate(grid["active"]) if a <= 0.5]
    ax.plot([grid["speed_m_s"][i] for i in act], [grid["altitude_m"][i] for i in act], "ko", label="design node")
    ax.plot([grid["speed_m_s"][i] for i in ina], [grid["altitude_m"][i] for i in ina], "kx", label="masked node")
    for sc in ("climb", "descent", "leave_grid"):
        for des in ("lti", "lpv_bounded"):
            r = _run(d, sc, des)
            if r:
                ax.plot(r["speed_m_s"], r["altitude_m"], lw=1.2, **STYLE[des],
                        label=f"{sc}, {LABELS[des]}" if sc == "climb" else None)
    ax.set_xlabel("true airspeed V (m/s)")
    ax.set_ylabel("altitude h (m)")
    ax.legend(fontsize=7, loc="lower right")
    ax.set_title("Level-trim region (elevator 0), design grid and flown paths")
    save_figure(fig, os.path.join(out, "envelope.png"), 110)


def nodal(d, out):
    """Per design: the nodal H-infinity norm and the elevator-loop phase margin."""
    n = _data(d, "nodes.csv")
    names = n["design"]
    fig = new_figure((13, 6), layout=None)
    axes = fig.subplots(2, 4, sharex=True, sharey=True)
    for j, des in enumerate(DESIGNS):
        idx = [i for i, nm in enumerate(names) if nm == des]
        for row, (key, title, vmax) in enumerate((("hinf_norm", "nodal H-inf norm", 6.0),
                                                  ("pm_elevator_deg", "elevator-loop PM (deg)", 90.0))):
            ax = axes[row][j]
            sc = ax.scatter([n["speed_m_s"][i] for i in idx], [n["altitude_m"][i] for i in idx],
                            c=[min(n[key][i], vmax) for i in idx], cmap="viridis", vmin=0, vmax=vmax, s=120)
            for i in idx:
                ax.annotate(f"{n[key][i]:.1f}", (n["speed_m_s"][i], n["altitude_m"][i]), fontsize=6,
                            ha="center", va="bottom", xytext=(0, 6), textcoords="offset points")
            ax.set_title(f"{LABELS[des]}\n{title}", fontsize=8)
            if row == 1:
                ax.set_xlabel("V (m/s)")
            if j == 0:
                ax.set_ylabel("h (m)")
        fig.colorbar(sc, ax=axes[1][3], fraction=0.05)
    fig.tight_layout()
    save_figure(fig, os.path.join(out, "nodal_margins.png"), 100)


def manoeuvre(d, out, scenario, name):
    """gamma, V, h, elevator and thrust of every design flying ``scenario``."""
    fig = new_figure((8, 10), layout=None)
    axes = fig.subplots(5, 1, sharex=True)
    first = True
    for des in DESIGNS:
        r = _run(d, scenario, des)
        if not r:
            continue
        t = r["t_s"]
        if first:
            axes[0].plot(t, r["gamma_cmd_deg"], "k", lw=0.6, label="command (lpv_bounded run)")
            axes[1].plot(t, r["speed_cmd_m_s"], "k", lw=0.6)
            first = False
        axes[0].plot(t, r["gamma_deg"], lw=1, **STYLE[des], label=LABELS[des])
        axes[1].plot(t, r["speed_m_s"], lw=1, **STYLE[des])
        axes[2].plot(t, r["altitude_m"], lw=1, **STYLE[des])
        axes[3].plot(t, r["elevator_deg"], lw=1, **STYLE[des])
        axes[4].plot(t, r["thrust_kn"], lw=1, **STYLE[des])
    for ax, lab in zip(axes, ("gamma (deg)", "V (m/s)", "h (m)", "elevator (deg)", "thrust (kN/engine)")):
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[-1].set_xlabel("t (s)")
    axes[0].set_title(scenario)
    fig.tight_layout()
    save_figure(fig, os.path.join(out, name), 100)


def regulation(d, out):
    """gamma and V of every design in the three regulation scenarios."""
    fig = new_figure((10, 8), layout=None)
    axes = fig.subplots(3, 2, sharex=True)
    for k, sc in enumerate(("regulation_1", "regulation_2", "regulation_3")):
        for des in DESIGNS:
            r = _run(d, sc, des)
            if not r:
                continue
            axes[k][0].plot(r["t_s"], r["gamma_deg"], lw=1, **STYLE[des], label=LABELS[des])
            axes[k][1].plot(r["t_s"], r["speed_m_s"], lw=1, **STYLE[des])
        axes[k][0].set_ylabel(f"{sc}\ngamma (deg)")
        axes[k][1].set_ylabel("V (m/s)")
    axes[0][0].legend(fontsize=7)
    axes[2][0].set_xlabel("t (s)")
    axes[2][1].set_xlabel("t (s)")
    fig.tight_layout()
    save_figure(fig, os.path.join(out, "regulation.png"), 100)


def draw_all(d):
    """Writes every figure of the study directory ``d`` into ``d``/figures/."""
    out = os.path.join(d, "figures")
    os.makedirs(out, exist_ok=True)
    envelope(d, out)
    nodal(d, out)
    manoeuvre(d, out, "climb", "climb.png")
    manoeuvre(d, out, "descent", "descent.png")
    regulation(d, out)
