#!/usr/bin/env python3
"""Plot a Function Substitution decomposition written by
aerolpv::write_decomposition_csv (C++) -- the coefficients f_i(z) of
F_r(eta_z) = f_alpha eta_alpha + f_speed eta_V + f_altitude eta_h and the LP
slack eps -- as slices through the trim point.

Usage:
    scripts/plot_decomposition.py DECOMPOSITION.csv [-o OUT.png] [--rows alpha,q,speed,altitude]

Figure layout: one row of panels per equation row r (alpha', q', V', h';
theta' is identically zero). Columns 1-2: f_alpha, f_speed against alpha at
the trim altitude, one line per speed (the trim speed bold). Column 3:
f_altitude against altitude at the trim alpha (at the trim altitude eta_h = 0
and f_altitude is held at f_eq), one line per speed. Column 4: eps over
(alpha, V) at the trim altitude. The trim point (the degenerate node,
f = f_eq) is marked with a star; on the planes through it the component whose
eta is zero is held at f_eq (flat lines).
"""
import argparse
import csv
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COEFFS = ["f_alpha", "f_speed", "f_altitude"]
UNITS = {"f_alpha": "per rad", "f_speed": "per m/s", "f_altitude": "per m"}
ROW_UNITS = {"alpha": "rad/s", "q": "rad/s^2", "speed": "m/s^2", "theta": "rad/s", "altitude": "m/s"}


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"{path}: no data")
    for r in rows:
        for k in ("alpha_deg", "speed_m_s", "altitude_m", "F", "eps", *COEFFS, "f_eq_alpha", "f_eq_speed",
                  "f_eq_altitude"):
            r[k] = float(r[k]) if r[k] != "" else np.nan
        r["degenerate"] = int(r["degenerate"])
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("-o", "--output", default="decomposition.png")
    ap.add_argument("--rows", default="alpha,q,speed,altitude")
    args = ap.parse_args()
    data = read(args.csv)
    trims = {r["row"]: r for r in data if r["degenerate"] == 1}
    if not trims:
        sys.exit("no degenerate (trim) node in the file: was insert_trim_point off?")
    any_trim = next(iter(trims.values()))
    a0, v0, h0 = any_trim["alpha_deg"], any_trim["speed_m_s"], any_trim["altitude_m"]
    rows = args.rows.split(",")
    alphas = sorted({r["alpha_deg"] for r in data})
    speeds = sorted({r["speed_m_s"] for r in data})
    fig, axes = plt.subplots(len(rows), 4, figsize=(18, 3.4 * len(rows)), squeeze=False)
    cmap = plt.get_cmap("viridis")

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
        if row not in trims:
            sys.exit(f"row '{row}' not in the file")
        trim = trims[row]
        sel_h = [r for r in data if r["row"] == row and r["altitude_m"] == h0]
        sel_a = [r for r in data if r["row"] == row and r["alpha_deg"] == a0]
        for j, c in enumerate(COEFFS):
            ax = axes[i][j]
            if c == "f_altitude":
                lines(ax, sel_a, "altitude_m", c)
                ax.plot([h0], [trim["f_eq_altitude"]], "r*", ms=12, label="trim (f_eq)")
                ax.set_title(f"{row}': {c} ({UNITS[c]}), alpha = {a0:.2f} deg", fontsize=9)
                ax.set_xlabel("h (m)")
            else:
                lines(ax, sel_h, "alpha_deg", c)
                ax.plot([a0], [trim["f_eq_" + c[2:]]], "r*", ms=12, label="trim (f_eq)")
                ax.set_title(f"{row}': {c} ({UNITS[c]}), h = {h0:g} m", fontsize=9)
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
        ax.set_title(f"{row}': LP slack eps ({ROW_UNITS[row]} per typical deviation), h = {h0:g} m", fontsize=9)
        ax.set_xlabel("alpha (deg)")
        ax.set_ylabel("V (m/s)")
    fig.suptitle(f"Function Substitution decomposition F_r = sum f_i eta_i (trim alpha {a0:.2f} deg, "
                 f"V {v0:g} m/s, h {h0:g} m)")
    fig.tight_layout()
    fig.savefig(args.output, dpi=90)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
