#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Fits the CR-2144 Cm_M correction dCm(M, h) of the complete model (issue 14).

The Hanke Cm_basic has no Mach dependence, so the model misses the Mach tuck
(negative Cm_M) of CR-2144 at SL M 0.6-0.7 and 20,000 ft M 0.75-0.9, and the
nose-up Cm_M at 40,000 ft M 0.72-0.80; the phugoid follows M_u. This tool
makes the model's 1-g Cm_M equal to the digitised CR-2144 cm_m curves
(data/b747/cr2144/cr2144_p220_222_mach_derivatives_digitised.csv) along Mach
at SL, 20,000 and 40,000 ft:

    d(dCm)/dM = cm_m_CR2144(M, h) - Cm_M_model(M, h)     (cell midpoints, 0.02 in Mach)

integrated from the first Mach of each curve (dCm = 0 there, held outside the
curve). Cm_M_model is the exact AD derivative of the C++ model, from the
Python bindings: aerolpv.stability_derivatives (the computation and JSON of
`aerolpv derivatives --json`) at the stabilizer trim (elevator 0) at
636,636 lb, Iyy 3.31e7 slug ft^2, cg 0.25, with the configuration the
correction is meant for (complete model, cruise drag and Cm(alpha, M)
corrections on, load-factor terms off; the CLI flags of CONFIG).

Writes data/b747/corrections/dCm_mach_slope_mach_alt.csv and
data/b747/corrections/cm_mach_slope_fit.json.
Usage: PYTHONPATH=<build>/python /usr/bin/python3 tools/fit_cm_mach_slope.py
"""
import csv
import json
import math
from pathlib import Path

import aerolpv

REPO = Path(__file__).resolve().parent.parent
SHEETS = REPO / "data/b747/cr2144/cr2144_p220_222_mach_derivatives_digitised.csv"
OUT_CSV = REPO / "data/b747/corrections/dCm_mach_slope_mach_alt.csv"
OUT_JSON = REPO / "data/b747/corrections/cm_mach_slope_fit.json"
ALTITUDES = [("SL", 0.0), ("20K", 20000.0), ("40K", 40000.0)]
STEP = 0.02
MACH_AXIS = [round(0.29 + STEP * i, 2) for i in range(34)]  # 0.29 ... 0.95: the FC Machs 0.50, 0.70, 0.80, 0.90 are cell midpoints
WEIGHT_KG = 636636 * 0.45359237
IYY = 3.31e7 * 1.3558179483314
CONFIG = ["--aero", "complete", "--drag-correction", "--cm-correction", "--no-load-factor"]  # as the CLI spells it
AERO = aerolpv.AeroOptions("complete", cruise_drag_correction=True, cm_mach_correction=True, load_factor_terms=False)


def read_curve(quantity, altitude):
    pts = []
    with open(SHEETS) as f:
        for row in csv.reader(line for line in f if not line.startswith("#")):
            if row and row[0] == quantity and row[1] == altitude:
                pts.append((float(row[2]), float(row[3])))
    return sorted(pts)


def interp(pts, m):
    if m <= pts[0][0]:
        return pts[0][1]
    for (m0, v0), (m1, v1) in zip(pts, pts[1:]):
        if m <= m1:
            return v0 + (m - m0) / (m1 - m0) * (v1 - v0) if m1 > m0 else v1
    return pts[-1][1]


def model_cm_mach(aircraft, mach, alt_ft):
    # Mach and altitude rounded as the CLI flags were given (--mach .4f, --altitude .3f)
    j = aerolpv.stability_derivatives(aircraft, mode="conventional", mach=float(f"{mach:.4f}"),
                                      altitude_m=float(f"{alt_ft * 0.3048:.3f}"), fixed="elevator",
                                      fixed_value_deg=0.0, aero=AERO)
    if not j["trim"]["converged"]:
        raise RuntimeError(f"trim did not converge at M {mach}, {alt_ft} ft")
    return j["nondimensional"]["Cm"]["mach"]


def main():
    aircraft = aerolpv.load_b747(data_dir=str(REPO / "data"), mass_kg=float(f"{WEIGHT_KG:.3f}"),
                                 iyy_kg_m2=float(f"{IYY:.1f}"))
    columns, report = {}, {"generated_by": "tools/fit_cm_mach_slope.py", "configuration": " ".join(CONFIG),
                           "weight_lb": 636636.0, "step_mach": STEP, "curves": {}}
    for label, alt_ft in ALTITUDES:
        pts = read_curve("cm_m", label)
        lo, hi = pts[0][0], pts[-1][0]
        dcm, value, cells = {}, 0.0, []
        for m in MACH_AXIS:
            dcm[m] = value
            mid = m + STEP / 2
            if lo - 1e-9 <= mid <= hi + 1e-9 and m < MACH_AXIS[-1]:
                model = model_cm_mach(aircraft, mid, alt_ft)
                published = interp(pts, mid)
                value += (published - model) * STEP
                cells.append({"mach": round(mid, 3), "cm_m_cr2144": round(published, 4),
                              "cm_m_model": round(model, 4), "slope_correction": round(published - model, 4)})
        columns[alt_ft] = dcm
        errs = [abs(c["slope_correction"]) for c in cells]
        report["curves"][label] = {"mach_range": [lo, hi], "cells": cells,
                                   "max_abs_slope_error_before": round(max(errs), 4) if errs else None,
                                   "rms_slope_error_before": round(math.sqrt(sum(e * e for e in errs) / len(errs)), 4)
                                   if errs else None}
    with open(OUT_CSV, "w") as f:
        f.write("# source: fitted by tools/fit_cm_mach_slope.py (aerolpv, issue 14) from repository files only: the cm_m\n"
                "#   curves of data/b747/cr2144/cr2144_p220_222_mach_derivatives_digitised.csv (NASA CR-2144 pp. 220-222,\n"
                "#   flexible airplane, 636600 lb, cg 0.25 MAC, digitised by MatusGib/AtiSim) against the exact Cm_M of\n"
                "#   `aerolpv derivatives " + " ".join(CONFIG) + "` at the stabilizer trim (636636 lb).\n"
                "# meaning: dCm(M, h) about 0.25 MAC, ADDED to Cm when AeroOptions::cm_mach_slope_correction is true (default\n"
                "#   false); dimensionless. d(dCm)/dM = cm_m(CR-2144) - Cm_M(model) on 0.02 Mach cells inside each curve's\n"
                "#   Mach range, zero at its first Mach and held outside (SL 0.30-0.67, 20K 0.38-0.96, 40K 0.72-0.93).\n"
                "# layout: 2-D table, first column = mach (rows), header row after first cell = alt_ft breakpoints (columns);\n"
                "#   bilinear interpolation, clamped at ends. Fit quality: cm_mach_slope_fit.json; docs/validation.md.\n")
        f.write("mach\\alt_ft," + ",".join(f"{a:.1f}" for _, a in ALTITUDES) + "\n")
        for m in MACH_AXIS:
            f.write(f"{m:.2f}," + ",".join(f"{columns[a][m]:.5f}" for _, a in ALTITUDES) + "\n")
    with open(OUT_JSON, "w") as f:
        json.dump(report, f, indent=1)
        f.write("\n")
    print(f"wrote {OUT_CSV} and {OUT_JSON}")


if __name__ == "__main__":
    main()
