#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Fit the optional CR-2144 corrections of the B747 aerodynamic model.

Reads only repository files (data/b747/...) and writes

  data/b747/corrections/dCD_cruise_CLstar_mach.csv   dCD(CL_star, M), added to CD_Mach
  data/b747/corrections/dCm_mach_alphaw_mach.csv     dCm(alpha_w, M), added to Cm_basic
  data/b747/corrections/fit_report.json              fit quality before / after

and prints the same summary. See docs/data.md ("Corrections") for the method.

The model is the C++ model itself, through the Python bindings (`aerolpv`); the
script has no physics of its own:
  * the aircraft: aerolpv.load_aircraft(data/b747, mass_kg=636,636 lb) for the fit and
    its reports (Iyy and x_cg 0.25 of aircraft.json), aircraft.json's weight for the
    paper point and the paper's envelope;
  * the trims: trim_conventional (level flight, stabilizer-trimmed, elevator 0) and
    trim_level_flight (the paper's trim at alpha 2.29 deg);
  * CD, CL_star, Mach and Cm at a state: Aircraft.flight_quantities; the speed for a
    Mach number from the model's ISA speed of sound (V / Mach at that altitude); the
    static Cm (no alphadot, no n_z term) with AeroOptions alpha_dot_terms and
    load_factor_terms off; dCD/dCL_star by moving CL_star with the pitch rate;
  * AeroOptions switches the corrections being fitted (cruise_drag_correction,
    cm_mach_correction) off or on; cm_mach_slope_correction (fitted afterwards by
    tools/fit_cm_mach_slope.py on top of these two) stays off. A trial correction
    table reaches the model as a CSV file in a temporary copy of aircraft.json
    whose corrections point to it (every other table is the repository's file).
What stays here is the fit: reading the CR-2144 curves, the bilinear weights of
the correction's nodes (the fit is linear in them; checked against the model's
CD at every fitted trim), the least-squares programmes, the reports and the CSV
files. The C++ tests (tests/aero/corrections_test.cc) check the result
independently against the CR-2144 files; ctest runs `--check` (fit_corrections_check).

Usage:  PYTHONPATH=<build>/python /usr/bin/python3 tools/fit_corrections.py [--check]
  --check   fit and compare with the files on disk, write nothing (exit 1 if
            the tables on disk differ from a fresh fit by more than 5e-5).
"""

from __future__ import annotations

import argparse
import datetime
import json
import math
import sys
import tempfile
from pathlib import Path

import numpy as np

try:
    import aerolpv
except ImportError as e:
    sys.exit(f"fit_corrections.py needs the aerolpv Python package (PYTHONPATH=<build>/python): {e}")

ROOT = Path(__file__).resolve().parent.parent
B747 = ROOT / "data" / "b747"
OUT = B747 / "corrections"
SCRIPT = "tools/fit_corrections.py"

# Unit conversions of the source data (ft, lb, deg); the model itself is SI.
DEG = math.pi / 180.0
FT = 0.3048
LB = 0.45359237

# CR-2144 Section IX heavy weight (Table IX-3 FC3-10, Fig. IX-6): the fit weight.
W_FIT_LB = 636636.0
ALT_FT = {"SL": 0.0, "20K": 20000.0, "40K": 40000.0}

# ---------------------------------------------------------------- tables (the fit's unknowns)


def _content_lines(path: Path):
    for raw in path.read_text().splitlines():
        s = raw.strip()
        if s and not s.startswith("#"):
            yield [c.strip() for c in s.split(",")]


class Table2D:
    """Node values on a grid and their bilinear weights, clamped at the ends (tables/table.h, linear):
    the fit is linear in the node values of the correction."""

    def __init__(self, rows, cols, z):
        self.rows = np.asarray(rows, float)
        self.cols = np.asarray(cols, float)
        self.z = np.asarray(z, float).reshape(len(self.rows), len(self.cols))

    @staticmethod
    def _seg(axis, x):
        n = len(axis)
        if x <= axis[0]:
            return 0, 0.0
        if x >= axis[-1]:
            return n - 2, 1.0
        i = int(np.searchsorted(axis, x, side="right")) - 1
        return i, (x - axis[i]) / (axis[i + 1] - axis[i])

    def weights(self, r, c):
        """[(i, j, w)]: the value is sum w * z[i, j] (linear in the node values)."""
        i, tr = self._seg(self.rows, r)
        j, tc = self._seg(self.cols, c)
        return [(i, j, (1 - tr) * (1 - tc)), (i, j + 1, (1 - tr) * tc),
                (i + 1, j, tr * (1 - tc)), (i + 1, j + 1, tr * tc)]

    def row_slope_weights(self, r, c):
        """[(i, j, w)]: d value / d row-variable inside the segment that holds r."""
        i, _ = self._seg(self.rows, r)
        j, tc = self._seg(self.cols, c)
        h = self.rows[i + 1] - self.rows[i]
        return [(i + 1, j, (1 - tc) / h), (i + 1, j + 1, tc / h),
                (i, j, -(1 - tc) / h), (i, j + 1, -tc / h)]

    def __call__(self, r, c):
        return float(sum(w * self.z[i, j] for i, j, w in self.weights(r, c)))


def read_table(path: Path):
    """A 2-D table file (corner cell, column breakpoints; rows of breakpoint, values)."""
    lines = list(_content_lines(path))
    cols = [float(v) for v in lines[0][1:]]
    data = np.array([[float(v) for v in l] for l in lines[1:]])
    return Table2D(data[:, 0], cols, data[:, 1:])


def read_csv_records(path: Path):
    lines = list(_content_lines(path))
    keys = lines[0]
    return [dict(zip(keys, l)) for l in lines[1:]]


# ---------------------------------------------------------------- the model (aerolpv)

_TMP = tempfile.TemporaryDirectory(prefix="fit_corrections_")
_AIRCRAFT = {}  # (weight_lb, id(dcd), id(dcm)) -> (aerolpv.Aircraft, dcd, dcm)


def _write_trial_table(path: Path, corner: str, tab: Table2D):
    lines = [corner + "," + ",".join(repr(float(c)) for c in tab.cols)]
    for r, row in zip(tab.rows, tab.z):
        lines.append(repr(float(r)) + "," + ",".join(repr(float(v)) for v in row))
    path.write_text("\n".join(lines) + "\n")


def aircraft(weight_lb=None, dcd=None, dcm=None):
    """aerolpv.Aircraft of data/b747 (at weight_lb; None: aircraft.json's weight) whose cd_cruise /
    cm_mach corrections are the trial tables dcd / dcm (None: the files on disk, which the fit never
    switches on). Loaded once per set of tables."""
    key = (weight_lb, id(dcd), id(dcm))
    if key not in _AIRCRAFT:
        mass_kg = None if weight_lb is None else weight_lb * LB
        if dcd is None and dcm is None:
            ac = aerolpv.load_aircraft(str(B747), mass_kg=mass_kg)
        else:
            d = Path(_TMP.name) / f"trial{len(_AIRCRAFT)}"
            d.mkdir()
            cfg = json.loads((B747 / "aircraft.json").read_text())
            for section, keys in (("tables", None), ("propulsion", ("max_thrust_fraction_table", "idle_thrust_fraction_table")),
                                  ("corrections", None)):
                for k in keys or [k for k in cfg[section] if not k.startswith("_")]:
                    cfg[section][k] = str(B747 / cfg[section][k])
            if dcd is not None:
                _write_trial_table(d / "dcd.csv", "CL_star\\mach", dcd)
                cfg["corrections"]["cd_cruise"] = str(d / "dcd.csv")
            if dcm is not None:
                _write_trial_table(d / "dcm.csv", "alpha_w_deg\\mach", dcm)
                cfg["corrections"]["cm_mach"] = str(d / "dcm.csv")
            (d / "aircraft.json").write_text(json.dumps(cfg, indent=1))
            ac = aerolpv.load_aircraft(str(d), mass_kg=mass_kg)
        _AIRCRAFT[key] = (ac, dcd, dcm)  # the tables are kept alive with their ids
    return _AIRCRAFT[key][0]


def speed_at(mach, alt_m):
    """True airspeed at a Mach number: the model's speed of sound (ISA, atmosphere/isa.h) at alt_m."""
    fq = aircraft().flight_quantities([0.0, 0.0, 100.0, 0.0, alt_m], [0.0, 0.0, 0.0])
    return mach * (100.0 / fq["mach"])


class TrimFailed(RuntimeError):
    pass


class Model:
    """The C++ model in one configuration: the aircraft at weight_lb with the trial corrections
    dcd / dcm switched on (None: off) in the aerodynamic model `kind` ('reduced' or 'complete')."""

    def __init__(self, kind, dcd=None, dcm=None, weight_lb=W_FIT_LB):
        self.kind, self.weight_lb = kind, weight_lb
        self.ac = aircraft(weight_lb, dcd, dcm)
        flags = dict(cruise_drag_correction=dcd is not None, cm_mach_correction=dcm is not None,
                     cm_mach_slope_correction=False)
        self.aero = aerolpv.AeroOptions(kind, **flags)
        # Cm without the alphadot and n_z terms (aero_terms' cm_static; at x_cg = 0.25 MAC no transfer)
        self.aero_static = aerolpv.AeroOptions(kind, alpha_dot_terms=False, load_factor_terms=False, **flags)
        lim = self.ac.limits
        self.alpha_limits_deg = (lim.alpha_min_deg, lim.alpha_max_deg)

    def quantities(self, x, u, aero=None):
        return self.ac.flight_quantities(np.asarray(x, float), np.asarray(u, float), aero or self.aero)

    def _result(self, r):
        fq = self.quantities(r.x, r.u)
        return dict(alpha=float(r.x[0]), elevator=float(r.u[0]), sigma=float(r.u[1]), thrust_n=float(r.u[2]),
                    V=float(r.x[2]), h=float(r.x[4]), x=np.array(r.x), u=np.array(r.u),
                    mach=fq["mach"], cl=fq["cl"], cd=fq["cd"], cl_star=fq["cl_star"])

    def trim_stab(self, V, h):
        """Level flight at (V, h) trimmed with the stabilizer, elevator 0 (trim_conventional):
        alpha, stabilizer and thrust solved."""
        r = aerolpv.trim_conventional(self.ac, V, h, gamma_deg=0.0, fixed="elevator", fixed_value_deg=0.0,
                                      aero=self.aero)
        if not r.converged:
            raise TrimFailed(f"stabilizer trim at V = {V:.2f} m/s, h = {h:.0f} m did not converge "
                             f"(residual {r.residual_norm:.2e}): {r.message}")
        return self._result(r)

    def trim_or_none(self, V, h):
        """trim_stab(), or None when level flight is not possible inside the data range (CL above the
        table's maximum: the trim fails or lands outside limits.alpha_deg of aircraft.json)."""
        try:
            tr = self.trim_stab(V, h)
        except TrimFailed:
            return None
        if not (self.alpha_limits_deg[0] <= tr["alpha"] / DEG <= self.alpha_limits_deg[1]):
            return None
        return tr

    def trim_paper(self, alpha_deg, V, h):
        """trim_level_flight(): level flight at (alpha, V, h), solving (elevator, stabilizer, thrust)."""
        r = aerolpv.trim_level_flight(self.ac, alpha_deg, V, h, aero=self.aero)
        if not r.converged:
            raise TrimFailed(f"paper-mode trim did not converge: {r.message}")
        t = self._result(r)
        return dict(alpha_deg=t["alpha"] / DEG, elevator_deg=t["elevator"] / DEG, stabilizer_deg=t["sigma"] / DEG,
                    thrust_n=t["thrust_n"], cd=t["cd"], cl=t["cl"], cl_star=t["cl_star"], mach=t["mach"])

    def cm_alpha(self, tr, step_deg=1.0):
        """Static Cm_alpha about 0.25 MAC at a trim (per rad): central difference over alpha +-step_deg of
        the model's Cm without the alphadot and n_z terms, at the trim's q = 0, V, h, stabilizer, elevator 0."""
        p = self.ac.params
        if p.xcg_mac != p.moment_reference_mac:
            raise RuntimeError("cm_alpha: x_cg is not the moment reference (0.25 MAC); Cm would carry a transfer term")
        s = step_deg * DEG

        def cm(a):
            x = tr["x"].copy()
            x[0] = a
            return self.quantities(x, [0.0, tr["sigma"], tr["thrust_n"]], self.aero_static)["cm"]
        return (cm(tr["alpha"] + s) - cm(tr["alpha"] - s)) / (2 * s)

    def polar_slope(self, tr, e=1e-3):
        """dCD/dCL_star of the model's drag tables at the trim's CL_star and Mach: central difference over
        CL_star +-e, CL_star moved by the pitch rate (CD depends on q only through CL_star; Mach, alpha and
        the stabilizer stay)."""
        def at(q):
            x = tr["x"].copy()
            x[1] = q
            fq = self.quantities(x, tr["u"])
            return fq["cl_star"], fq["cd"]
        c0, _ = at(0.0)
        c1, _ = at(1e-2)
        dq = e * 1e-2 / (c1 - c0)  # CL_star is linear in q (CL_q qhat)
        (cp, dp), (cm_, dm) = at(dq), at(-dq)
        return (dp - dm) / (cp - cm_)


# ---------------------------------------------------------------- CR-2144 data


def load_cr2144():
    fig = [(float(r["mach"]), float(r["CD_trim"]))
           for r in read_csv_records(B747 / "cr2144" / "figure_IX6_trim_CD_vs_mach_40000ft.csv")]
    der = {}
    for r in read_csv_records(B747 / "cr2144" / "cr2144_p220_222_mach_derivatives_digitised.csv"):
        der.setdefault((r["quantity"], r["altitude"]), []).append((float(r["mach"]), float(r["value"])))
    for k in der:
        der[k].sort()
    return fig, der


def interp_curve(points, m):
    xs = np.array([p[0] for p in points])
    ys = np.array([p[1] for p in points])
    # the digitised cl_alpha curves have repeated Mach values on steep parts; np.interp needs increasing x
    keep = np.concatenate([[True], np.diff(xs) > 0])
    return float(np.interp(m, xs[keep], ys[keep]))


def stats(errors):
    e = np.asarray(errors, float)
    return dict(n=int(e.size), rms=float(np.sqrt(np.mean(e * e))), max_abs=float(np.max(np.abs(e))),
                mean=float(np.mean(e)))


# ---------------------------------------------------------------- drag fit

CD_CL = [0.0, 0.2, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.3]
CD_M = [0.0, 0.3, 0.5, 0.7, 0.75, 0.8, 0.85, 0.88, 0.92]


def cd_free_mask():
    """Nodes the fit may change. Held at zero: CL* <= 0.6 at M <= 0.7 (the table is plausible there: SL and
    20 kft cruise, CD about 0.022, and the paper's trim point) and CL* = 1.3 (table end, buffet, no data).
    Free: M >= 0.75 below CL* 1.3, and CL* 0.7-1.0 at every Mach (Fig. IX-6 at M 0.70-0.72, CL* 0.80-0.85 lies
    below the table's value at M 0.5, so the high-CL* over-prediction is not a high-Mach effect only;
    at M <= 0.5 the correction is Mach-independent, as the table is there)."""
    free = np.zeros((len(CD_CL), len(CD_M)), bool)
    for i, cl in enumerate(CD_CL):
        for j, m in enumerate(CD_M):
            free[i, j] = cl < 1.3 and (m > 0.7 or cl > 0.6)
    return free


def fit_drag(fig, der, log):
    """Quadratic programme on the free node values x of dCD:
    minimise |W (A x - b)|^2 over Fig. IX-6 levels, CR-2144 polar slopes, smoothness and a pull to zero,
    subject to: x <= 0 (the table over-predicts; the fit only removes drag); the corrected polar
    non-decreasing and convex in CL* above CL* 0.2 (and flat from 0 to 0.2 as the table); the corrected
    CD non-decreasing in Mach (drag rise) from M 0.7 at every CL*, from M 0.5 for CL* >= 0.7; and the
    correction Mach-independent at M <= 0.5, as the table is. The trims (hence CL*) depend on x, so the
    programme is re-solved until the nodes stop moving."""
    from scipy.optimize import minimize

    nr, nc = len(CD_CL), len(CD_M)
    grid = Table2D(CD_CL, CD_M, np.zeros((nr, nc)))
    # The base table CD_Mach(CL_star, M) (the file aircraft.json names) at the correction's nodes: the
    # constraints are on the corrected CD. Its grid is a subset of the correction's, so the correction's
    # bilinear weights reproduce it exactly; checked below against the model's CD at every fitted trim.
    base = read_table(B747 / json.loads((B747 / "aircraft.json").read_text())["tables"]["cd_mach"])
    if not (set(base.rows) <= set(CD_CL) and set(base.cols) <= set(CD_M)):
        raise RuntimeError("the CD_Mach table's breakpoints are not nodes of the correction (CD_CL x CD_M)")
    base_nodes = np.array([[base(cl, m) for m in CD_M] for cl in CD_CL])
    uncorrected = {k: Model(k) for k in ("reduced", "complete")}
    free = cd_free_mask()
    idx = -np.ones(free.shape, int)
    idx[free] = np.arange(free.sum())
    nfree = int(free.sum())
    h40 = 40000.0 * FT
    # Weights: 1 / the standard deviation assumed for each kind of residual.
    w_fig = 1.0 / 0.0005     # Fig. IX-6 trimmed CD (read to +-0.003; it is the target, fitted tightly)
    w_slope = 1.0 / 0.03     # polar slope dCD/dCL* against CR-2144 CD_alpha / CL_alpha
    w_smooth_m = 0.0025 / 0.02   # second divided differences along Mach (typical spacing^2 / tolerance)
    w_smooth_cl = 0.04 / 0.02    # second divided differences along CL*
    w_ridge = 1.0 / 0.03

    def lin(entries):
        """Row of coefficients on x and the constant part contributed by held (zero) nodes of dCD and
        by the base table, for a linear functional sum c * corrected[i, j]."""
        row = np.zeros(nfree)
        const = 0.0
        for i, j, c in entries:
            const += c * base_nodes[i, j]
            if free[i, j]:
                row[idx[i, j]] += c
        return row, const

    slope_pts = [(alt, m, v) for (qn, alt), pts in der.items() if qn == "cd_alpha" for m, v in pts if m <= 0.92]

    # Inequality constraints G x + g0 >= 0 and equalities E x = 0 (fixed; they do not depend on the trim).
    G, g0 = [], []

    def ineq(entries):
        r, c0 = lin(entries)
        if np.any(r):
            k = max(abs(c) for _, _, c in entries)  # margins in CD units
            G.append(r / k)
            g0.append(c0 / k)

    j07 = CD_M.index(0.7)
    for j in range(j07, nc):
        for i in range(1, nr - 1):
            ineq([(i + 1, j, 1.0), (i, j, -1.0)])                       # non-decreasing in CL*
        for i in range(2, nr - 1):
            h1, h2 = CD_CL[i] - CD_CL[i - 1], CD_CL[i + 1] - CD_CL[i]
            ineq([(i + 1, j, 1 / h2), (i, j, -1 / h2 - 1 / h1), (i - 1, j, 1 / h1)])  # convex in CL*
    j05 = CD_M.index(0.5)
    for j in range(j05 + 1):
        for i in range(2, nr - 1):
            h1, h2 = CD_CL[i] - CD_CL[i - 1], CD_CL[i + 1] - CD_CL[i]
            ineq([(i + 1, j, 1 / h2), (i, j, -1 / h2 - 1 / h1), (i - 1, j, 1 / h1)])  # convex in CL*
    for i in range(nr):
        for j in range(j07 if CD_CL[i] <= 0.6 else j05, nc - 1):
            ineq([(i, j + 1, 1.0), (i, j, -1.0)])                       # drag rise with Mach
    G, g0 = np.array(G), np.array(g0)
    E = []

    def equal(a, b):
        if free[a] and free[b]:
            r = np.zeros(nfree)
            r[idx[a]], r[idx[b]] = 1.0, -1.0
            E.append(r)

    for j in range(nc):
        equal((0, j), (1, j))                  # flat from CL* 0 to 0.2, as the table
    for i in range(nr):
        for j in range(j05):
            equal((i, j), (i, j + 1))          # Mach-independent at M <= 0.5, as the table
    E = np.array(E)

    dcd = Table2D(CD_CL, CD_M, np.zeros(free.shape))
    x = np.zeros(nfree)
    for it in range(8):
        reduced = Model("reduced", dcd=dcd)
        rows, rhs = [], []

        def add(entries, target, w):
            r, c0 = lin(entries)
            rows.append(r * w)
            rhs.append((target - c0) * w)

        def add_correction(entries, target, w):
            """Row: sum c * dCD[i, j] (the free nodes; the held ones are 0) = target."""
            r, _ = lin(entries)
            rows.append(r * w)
            rhs.append(target * w)

        for m, cd_fig in fig:
            # both models: the reduced (default) and the complete build-up (CL* and stabilizer drag differ a little)
            for model in ("reduced", "complete"):
                tr = Model(model, dcd=dcd).trim_stab(speed_at(m, h40), h40)
                # the model's CD at this trim without the correction: CD_Mach(CL*, M) (+ stabilizer drag)
                cd_off = uncorrected[model].quantities(tr["x"], tr["u"])["cd"]
                if model == "reduced" and abs(cd_off - base(tr["cl_star"], tr["mach"])) > 1e-12:
                    raise RuntimeError(f"the fit's bilinear weights do not reproduce the model's CD at M {m}")
                if abs(tr["cd"] - cd_off - dcd(tr["cl_star"], tr["mach"])) > 1e-12:
                    raise RuntimeError(f"the fit's bilinear weights do not reproduce the model's dCD at M {m}")
                add_correction(grid.weights(tr["cl_star"], m), cd_fig - cd_off, w_fig / math.sqrt(2.0))
        for alt, m, cda in slope_pts:
            tr = reduced.trim_or_none(speed_at(m, ALT_FT[alt] * FT), ALT_FT[alt] * FT)
            if tr is None:
                continue
            add(grid.row_slope_weights(tr["cl_star"], m), cda / interp_curve(der[("cl_alpha", alt)], m), w_slope)
        for j in range(nc):
            for i in range(1, nr - 1):
                h1, h2 = CD_CL[i] - CD_CL[i - 1], CD_CL[i + 1] - CD_CL[i]
                c = [2 / (h1 * (h1 + h2)), -2 / (h1 * h2), 2 / (h2 * (h1 + h2))]
                r = np.zeros(nfree)
                for k, ii in enumerate((i - 1, i, i + 1)):
                    if free[ii, j]:
                        r[idx[ii, j]] += c[k]
                rows.append(r * w_smooth_cl)
                rhs.append(0.0)
        for i in range(nr):
            for j in range(1, nc - 1):
                h1, h2 = CD_M[j] - CD_M[j - 1], CD_M[j + 1] - CD_M[j]
                c = [2 / (h1 * (h1 + h2)), -2 / (h1 * h2), 2 / (h2 * (h1 + h2))]
                r = np.zeros(nfree)
                for k, jj in enumerate((j - 1, j, j + 1)):
                    if free[i, jj]:
                        r[idx[i, jj]] += c[k]
                rows.append(r * w_smooth_m)
                rhs.append(0.0)
        for k in range(nfree):
            r = np.zeros(nfree)
            r[k] = w_ridge
            rows.append(r)
            rhs.append(0.0)
        A, b = np.array(rows), np.array(rhs)
        H, q = A.T @ A, A.T @ b
        # x in units of 0.01 (order one) and the objective normalised, for SLSQP's tolerances
        sc, norm = 0.01, float(np.max(np.abs(H))) * 1e-4
        Hs, qs_ = H * sc * sc / norm, q * sc / norm
        cons = [dict(type="ineq", fun=lambda v: G @ (sc * v) + g0, jac=lambda v: G * sc),
                dict(type="ineq", fun=lambda v: -v, jac=lambda v: -np.eye(nfree))]
        if len(E):
            cons.append(dict(type="eq", fun=lambda v: E @ v, jac=lambda v: E))
        res = minimize(lambda v: 0.5 * v @ Hs @ v - qs_ @ v, x / sc, jac=lambda v: Hs @ v - qs_,
                       method="SLSQP", constraints=cons, options=dict(maxiter=2000, ftol=1e-15))
        res.x = res.x * sc
        if not res.success:
            raise RuntimeError(f"drag fit: {res.message}")
        x_new = np.round(res.x, 5)
        x_new[np.abs(x_new) < 5e-6] = 0.0
        change = float(np.max(np.abs(x_new - x)))
        x = x_new
        z = np.zeros(free.shape)
        z[free] = x
        dcd = Table2D(CD_CL, CD_M, z)
        log(f"  drag fit iteration {it + 1}: largest node change {change:.2e}")
        if change < 2e-5:
            break
    # the constraints hold on the rounded table (to rounding)
    margins = G @ x + g0
    k = int(np.argmin(margins))
    log(f"  drag fit constraints: smallest margin {margins[k]:.1e} (constraint {k}), max node {np.max(x):.1e}")
    return dcd


def drag_report(fig, der, dcd):
    """Trimmed CD at 40 kft against Fig. IX-6, both models, corrections off and on; polar slopes."""
    h40 = 40000.0 * FT
    out = {}
    for model in ("reduced", "complete"):
        rows = []
        for m, cd_fig in fig:
            before = Model(model).trim_stab(speed_at(m, h40), h40)
            after = Model(model, dcd=dcd).trim_stab(speed_at(m, h40), h40)
            rows.append(dict(mach=m, cd_fig_ix6=cd_fig, cl_star=round(after["cl_star"], 4),
                             alpha_deg=round(after["alpha"] / DEG, 3),
                             cd_before=round(before["cd"], 5), cd_after=round(after["cd"], 5)))
        out[model] = dict(points=rows,
                          before=stats([r["cd_before"] - r["cd_fig_ix6"] for r in rows]),
                          after=stats([r["cd_after"] - r["cd_fig_ix6"] for r in rows]))
    # Polar slope dCD/dCL* (reduced model) against CR-2144 CD_alpha / CL_alpha.
    slopes = {}
    for alt in ("SL", "20K", "40K"):
        rows = []
        for m, cda in der[("cd_alpha", alt)]:
            if m > 0.92:
                continue
            target = cda / interp_curve(der[("cl_alpha", alt)], m)
            vals = {}
            for tag, d in (("before", None), ("after", dcd)):
                model = Model("reduced", dcd=d)
                tr = model.trim_or_none(speed_at(m, ALT_FT[alt] * FT), ALT_FT[alt] * FT)
                if tr is None:
                    break
                vals[tag] = model.polar_slope(tr)
                vals["cl_star"] = tr["cl_star"]
            if tr is None:
                continue
            rows.append(dict(mach=m, cl_star=round(vals["cl_star"], 4), target=round(target, 4),
                             before=round(vals["before"], 4), after=round(vals["after"], 4)))
        slopes[alt] = dict(points=rows, before=stats([r["before"] - r["target"] for r in rows]),
                           after=stats([r["after"] - r["target"] for r in rows]))
    out["polar_slope_dCD_dCLstar_vs_CDalpha_over_CLalpha"] = slopes
    # CR-2144 clean flight conditions FC3-10 (636,636 lb): trimmed CD before/after (reduced model).
    fcs = []
    for r in read_csv_records(B747 / "cr2144" / "table_IX3_flight_conditions.csv"):
        if r["config"] != "clean":
            continue
        m, hft = float(r["mach"]), float(r["h_ft"])
        b = Model("reduced").trim_stab(speed_at(m, hft * FT), hft * FT)
        a = Model("reduced", dcd=dcd).trim_stab(speed_at(m, hft * FT), hft * FT)
        fcs.append(dict(fc=int(r["FC"]), h_ft=hft, mach=m, cl_star=round(a["cl_star"], 4),
                        cd_before=round(b["cd"], 5), cd_after=round(a["cd"], 5),
                        change=round(a["cd"] - b["cd"], 5)))
    out["cr2144_flight_conditions_reduced"] = fcs
    return out


# ---------------------------------------------------------------- Cm fit

CM_AW = [-5.0, 0.0, 5.0, 10.0, 15.0, 20.0, 25.0]
CM_KNOTS = [0.75, 0.80, 0.84, 0.86, 0.88, 0.90]  # dCm_alpha(M) knots; 0 at and below 0.75, held above 0.90
CM_M = [0.0] + CM_KNOTS + [0.97]


def dcm_table(knot_values, aw_ref):
    vals = np.concatenate([[0.0], knot_values, [knot_values[-1]]])  # per deg, at CM_M
    z = np.array([[v * (aw - aw_ref) for v in vals] for aw in CM_AW])
    return Table2D(CM_AW, CM_M, np.round(z, 6)), vals


def fit_cm(der, dcd, log, aw_ref):
    """dCm_alpha(M) (per deg alpha_w), piecewise linear in Mach, fitted to the CR-2144 40K and 20K
    Cm_alpha points with M >= 0.75, on the COMPLETE model (the flexible build-up) at its trim."""
    uncorrected = Model("complete")
    pts = [(alt, m, v) for alt in ("40K", "20K") for m, v in der[("cm_alpha", alt)] if m >= 0.75]
    knots = np.zeros(len(CM_KNOTS) - 1)  # value at 0.75 is fixed at 0
    for it in range(6):
        tab, _ = dcm_table(np.concatenate([[0.0], knots]), aw_ref)
        rows, rhs = [], []
        for alt, m, target in pts:
            tr = Model("complete", dcd=dcd, dcm=tab).trim_or_none(speed_at(m, ALT_FT[alt] * FT), ALT_FT[alt] * FT)
            if tr is None:
                continue
            base = uncorrected.cm_alpha(tr)  # uncorrected slope at the corrected trim
            # interpolation weights of the free knots at m (per deg of alpha_w -> per rad)
            row = np.array([np.interp(m, CM_KNOTS, e) for e in np.eye(len(CM_KNOTS))])[1:] / DEG
            rows.append(row)
            rhs.append(target - base)
        # light smoothness on the knot values (second differences), per deg
        a = np.array(rows)
        b = np.array(rhs)
        reg = []
        full = np.vstack([np.zeros(len(knots)), np.eye(len(knots))])  # knot vector incl. fixed 0
        for k in range(1, len(CM_KNOTS) - 1):
            reg.append((full[k - 1] - 2 * full[k] + full[k + 1]) * 2.0)
        a = np.vstack([a, np.array(reg)])
        b = np.concatenate([b, np.zeros(len(reg))])
        new, *_ = np.linalg.lstsq(a, b, rcond=None)
        new = np.round(new, 6)
        change = float(np.max(np.abs(new - knots)))
        knots = new
        log(f"  Cm fit iteration {it + 1}: largest knot change {change:.2e} per deg")
        if change < 1e-6:
            break
    tab, vals = dcm_table(np.concatenate([[0.0], knots]), aw_ref)
    return tab, vals


def cm_report(der, dcd, dcm):
    aw_off = aircraft(W_FIT_LB).params.alpha_w_offset_rad
    out = {}
    for model in ("complete", "reduced"):
        per_alt = {}
        for alt in ("SL", "20K", "40K"):
            rows = []
            excluded = []
            for m, target in der[("cm_alpha", alt)]:
                v, h = speed_at(m, ALT_FT[alt] * FT), ALT_FT[alt] * FT
                off, on = Model(model), Model(model, dcd=dcd, dcm=dcm)
                tb, ta = off.trim_or_none(v, h), on.trim_or_none(v, h)
                if tb is None or ta is None:
                    excluded.append(m)
                    continue
                b, a = off.cm_alpha(tb), on.cm_alpha(ta)
                rows.append(dict(mach=m, cm_alpha_cr2144=target, alpha_w_trim_deg=round((ta["alpha"] + aw_off) / DEG, 3),
                                 before=round(b, 4), after=round(a, 4)))
            fitr = [r for r in rows if r["mach"] >= CM_KNOTS[0]]
            per_alt[alt] = dict(points=rows, not_trimmable_mach=excluded,
                                before=stats([r["before"] - r["cm_alpha_cr2144"] for r in rows]),
                                after=stats([r["after"] - r["cm_alpha_cr2144"] for r in rows]))
            if fitr:
                per_alt[alt]["fit_range_M_ge_0.75"] = dict(
                    before=stats([r["before"] - r["cm_alpha_cr2144"] for r in fitr]),
                    after=stats([r["after"] - r["cm_alpha_cr2144"] for r in fitr]))
        out[model] = per_alt
    return out


def trim_shift_report(dcd, dcm):
    """How much each correction changes trims: the paper point, the paper's envelope and CR-2144 FC3-10."""
    out = {}
    combos = [("off", None, None), ("drag", dcd, None), ("cm", None, dcm), ("both", dcd, dcm)]
    # The paper's trim (reduced model, fixed alpha 2.29 deg, solving elevator, stabilizer, thrust).
    res = {}
    for name, d, c in combos:
        r = Model("reduced", dcd=d, dcm=c, weight_lb=None).trim_paper(2.29, 203.0, 7000.0)
        res[name] = {k: (round(v, 1) if k == "thrust_n" else round(v, 5)) for k, v in r.items()}
    out["paper_point_reduced_fixed_alpha"] = res
    # Stabilizer trim (elevator 0) at the paper's speed and altitude, both models.
    for model in ("reduced", "complete"):
        res = {}
        for name, d, c in combos:
            r = Model(model, dcd=d, dcm=c, weight_lb=None).trim_stab(203.0, 7000.0)
            res[name] = dict(alpha_deg=round(r["alpha"] / DEG, 4), stabilizer_deg=round(r["sigma"] / DEG, 4),
                             thrust_n=round(r["thrust_n"], 1), cd=round(r["cd"], 5), cl_star=round(r["cl_star"], 4))
        out[f"paper_point_stabilizer_trim_{model}"] = res
    # The paper's envelope: 7000-10000 m, M 0.55-0.70, stabilizer trim at the default weight, both corrections.
    env = []
    for h in (7000.0, 8500.0, 10000.0):
        for m in (0.55, 0.60, 0.65, 0.70):
            v = speed_at(m, h)
            row = dict(altitude_m=h, mach=m)
            for model in ("reduced", "complete"):
                b_ = Model(model, weight_lb=None).trim_stab(v, h)
                a_ = Model(model, dcd=dcd, dcm=dcm, weight_lb=None).trim_stab(v, h)
                row[model] = dict(cl_star=round(b_["cl_star"], 3), cd=round(b_["cd"], 5),
                                  d_cd=round(a_["cd"] - b_["cd"], 5),
                                  d_thrust_pct=round(100 * (a_["thrust_n"] / b_["thrust_n"] - 1), 2),
                                  d_stabilizer_deg=round((a_["sigma"] - b_["sigma"]) / DEG, 4),
                                  d_alpha_deg=round((a_["alpha"] - b_["alpha"]) / DEG, 4))
            env.append(row)
    out["paper_envelope_stabilizer_trim"] = env
    fcs = []
    for r in read_csv_records(B747 / "cr2144" / "table_IX3_flight_conditions.csv"):
        if r["config"] != "clean":
            continue
        m, hft = float(r["mach"]), float(r["h_ft"])
        row = dict(fc=int(r["FC"]), h_ft=hft, mach=m, alpha_deg_cr2144=float(r["alpha_deg"]))
        for model in ("reduced", "complete"):
            b_ = Model(model).trim_stab(speed_at(m, hft * FT), hft * FT)
            a_ = Model(model, dcd=dcd, dcm=dcm).trim_stab(speed_at(m, hft * FT), hft * FT)
            row[model] = dict(alpha_deg=round(b_["alpha"] / DEG, 3), d_alpha_deg=round((a_["alpha"] - b_["alpha"]) / DEG, 3),
                              stabilizer_deg=round(b_["sigma"] / DEG, 3),
                              d_stabilizer_deg=round((a_["sigma"] - b_["sigma"]) / DEG, 3),
                              cd=round(b_["cd"], 5), d_cd=round(a_["cd"] - b_["cd"], 5),
                              thrust_n=round(b_["thrust_n"], 0),
                              d_thrust_pct=round(100 * (a_["thrust_n"] / b_["thrust_n"] - 1), 2))
        fcs.append(row)
    out["cr2144_clean_conditions_stabilizer_trim_636636lb"] = fcs
    return out


# ---------------------------------------------------------------- output


def fmt_row(vals, prec=5):
    return ",".join(f"{v + 0.0:.{prec}f}".replace("-0." + "0" * prec, "0." + "0" * prec) for v in vals)


def write_tables(dcd, dcm, cm_knot_vals, aw_ref, fit, today):
    OUT.mkdir(parents=True, exist_ok=True)
    d = fit["drag"]
    c = fit["cm_alpha"]["complete"]
    c40, c20 = c["40K"]["fit_range_M_ge_0.75"], c["20K"]["fit_range_M_ge_0.75"]
    rd, cp = d["reduced"], d["complete"]
    sl = d["polar_slope_dCD_dCLstar_vs_CDalpha_over_CLalpha"]
    cd_lines = [
        f"# source: fitted by {SCRIPT} (aerolpv) on {today} from repository files only:",
        "#   data/b747/cr2144/figure_IX6_trim_CD_vs_mach_40000ft.csv (NASA CR-2144 Fig. IX-6, trimmed CD vs Mach, 40000 ft,",
        "#   W = 636636 lb, S = 5500 ft^2; digitised by MatusGib/AtiSim, +-0.003) and the cd_alpha / cl_alpha curves of",
        "#   data/b747/cr2144/cr2144_p220_222_mach_derivatives_digitised.csv (SL, 20K, 40K, M <= 0.92), applied to",
        "#   data/b747/tables/CD_flapsup_CLstar_mach.csv (Hanke CR-114494 graphs 3.0-8/9 via Gijsrooy/747-400).",
        "# meaning: cruise-drag correction dCD(CL_star, M), ADDED to CD_Mach(CL_star, M) when AeroOptions::cruise_drag_correction",
        "#   is true (default false). Dimensionless. CL_star = lift without the control terms (the base table's argument).",
        "# method: constrained least squares on the node values, so that base + correction (both bilinear, as the model",
        "#   computes) matches Fig. IX-6 along the 40000 ft level-flight trim (stabilizer-trimmed, elevator 0, x_cg 0.25, ISA,",
        "#   thrust on its line; CL_star from the trim of the reduced and the complete model, not W/qS), with the polar slope",
        "#   dCD/dCL_star = CD_alpha/CL_alpha of CR-2144 as a weak second target, smoothness and a small pull to zero.",
        "#   Constraints: correction <= 0; corrected CD non-decreasing and convex in CL_star (flat from 0 to 0.2 as the table)",
        "#   and non-decreasing in Mach from M 0.7 (from M 0.5 for CL_star >= 0.7); Mach-independent at M <= 0.5 as the table.",
        "#   Held at exactly 0: CL_star <= 0.6 at M <= 0.7 (the table is plausible there: SL and 20 kft cruise, CD about 0.022,",
        "#   and the paper's trim point) and CL_star = 1.3 (table end). The fit also left it 0 at CL_star <= 0.2 at every Mach.",
        f"# fit quality, trimmed CD at 40000 ft vs Fig. IX-6 ({rd['after']['n']} points, M 0.70-0.92): reduced model RMS",
        f"#   {rd['before']['rms']:.4f} -> {rd['after']['rms']:.4f}, max {rd['before']['max_abs']:.4f} -> {rd['after']['max_abs']:.4f};"
        f" complete model RMS {cp['before']['rms']:.4f} -> {cp['after']['rms']:.4f}, max {cp['before']['max_abs']:.4f} ->"
        f" {cp['after']['max_abs']:.4f}.",
        f"#   Polar slope RMS error (per unit CL): SL {sl['SL']['before']['rms']:.3f} -> {sl['SL']['after']['rms']:.3f},"
        f" 20K {sl['20K']['before']['rms']:.3f} -> {sl['20K']['after']['rms']:.3f}, 40K {sl['40K']['before']['rms']:.3f} ->"
        f" {sl['40K']['after']['rms']:.3f}.",
        "#   Details: corrections/fit_report.json, docs/data.md (Corrections).",
        "# note: levels are validated only along the 40000 ft trim curve (CL_star 0.49-0.86); elsewhere the shape comes from",
        "#   the CR-2144 polar slopes and the constraints.",
        "# layout: 2-D table, first column = CL_star (rows), header row after first cell = mach breakpoints (columns);",
        "#   bilinear interpolation, clamped at ends (JSBSim convention)",
        "CL_star\\mach," + ",".join(f"{m:.2f}" for m in CD_M),
    ]
    for i, cl in enumerate(CD_CL):
        cd_lines.append(f"{cl:.2f}," + fmt_row(dcd.z[i]))
    (OUT / "dCD_cruise_CLstar_mach.csv").write_text("\n".join(cd_lines) + "\n")

    knots_txt = ", ".join(f"M {m:.2f}: {v:+.5f}" for m, v in zip(CM_M[1:], cm_knot_vals[1:]))
    cm_lines = [
        f"# source: fitted by {SCRIPT} (aerolpv) on {today} from repository files only:",
        "#   the cm_alpha curves (flexible airplane, 636600 lb, cg 0.25 MAC) of",
        "#   data/b747/cr2144/cr2144_p220_222_mach_derivatives_digitised.csv (NASA CR-2144 pp. 220-222, digitised by",
        "#   MatusGib/AtiSim), 40K and 20K points with M >= 0.75, against the model's Cm_alpha from",
        "#   data/b747/tables/Cm_basic_alphaw_flap.csv (Hanke graph 4.0-8/9, NO Mach dependence; graph 4.0-10 not transcribed).",
        "# meaning: Mach correction dCm(alpha_w, M) about 0.25 MAC, ADDED to Cm_basic when AeroOptions::cm_mach_correction is",
        "#   true (default false). Dimensionless. dCm = dCm_alpha(M) * (alpha_w_deg - alpha_w_ref), alpha_w_ref = "
        f"{aw_ref:.1f} deg",
        "#   (the 40000 ft cruise trim alpha_w, M 0.85-0.90, so trimmed cruise conditions move little); exactly linear in alpha_w.",
        "#   dCm_alpha(M) per deg alpha_w, zero at and below M 0.75, linear between the knots, held above M 0.90 (no data):",
        f"#   {knots_txt}.",
        "# method: least squares on the knot values so that the COMPLETE model's static Cm_alpha (central difference of Cm",
        "#   about 0.25 MAC over alpha +-1 deg, without the alphadot and n_z terms) at the stabilizer trim (W = 636636 lb,",
        "#   level flight, ISA) matches CR-2144; light smoothing on the knots.",
        "# fit quality, complete model, Cm_alpha per rad vs CR-2144 at M >= 0.75:",
        f"#   40K ({c40['after']['n']} points) RMS {c40['before']['rms']:.3f} -> {c40['after']['rms']:.3f}, max"
        f" {c40['before']['max_abs']:.3f} -> {c40['after']['max_abs']:.3f}; 20K ({c20['after']['n']} points) RMS"
        f" {c20['before']['rms']:.3f} -> {c20['after']['rms']:.3f}, max {c20['before']['max_abs']:.3f} -> {c20['after']['max_abs']:.3f};",
        "#   SL unchanged (data only to M 0.70). Below M 0.75 the remaining errors come from Cm_basic's break at alpha_w 9 deg",
        "#   (40K M 0.70, 20K M 0.46) and are not a Mach effect. With the REDUCED model (no aeroelastic terms) this correction",
        "#   makes Cm_alpha worse; use it with the complete model. Details: corrections/fit_report.json, docs/data.md.",
        "# note: exactly linear in alpha_w over the whole table; validated near the cruise trims only (alpha_w 1-8 deg).",
        "# layout: 2-D table, first column = alpha_w_deg (rows), header row after first cell = mach breakpoints (columns);",
        "#   bilinear interpolation, clamped at ends (JSBSim convention)",
        "alpha_w_deg\\mach," + ",".join(f"{m:.2f}" for m in CM_M),
    ]
    for i, aw in enumerate(CM_AW):
        cm_lines.append(f"{aw:.1f}," + fmt_row(dcm.z[i], prec=6))
    (OUT / "dCm_mach_alphaw_mach.csv").write_text("\n".join(cm_lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--check", action="store_true", help="fit and compare with the files on disk; write nothing")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args()
    log = (lambda s: None) if args.quiet else print
    fig, der = load_cr2144()
    log(f"aerolpv {aerolpv.__version__} from {Path(aerolpv.__file__).parent}")

    log("Fitting dCD(CL_star, M) to Fig. IX-6 (40000 ft, 636636 lb)...")
    dcd = fit_drag(fig, der, log)

    # alpha_w_ref: the complete model's 40 kft stabilizer-trim alpha_w, averaged over M 0.85-0.90, rounded to 0.5 deg.
    h40 = 40000.0 * FT
    model = Model("complete", dcd=dcd)
    aw_off = model.ac.params.alpha_w_offset_rad
    aws = [(model.trim_stab(speed_at(m, h40), h40)["alpha"] + aw_off) / DEG for m in (0.85, 0.88, 0.90)]
    aw_ref = round(2 * float(np.mean(aws))) / 2
    log(f"alpha_w_ref = {aw_ref:.1f} deg (40 kft trim alpha_w at M 0.85/0.88/0.90: " + ", ".join(f"{a:.2f}" for a in aws) + ")")

    log("Fitting dCm_alpha(M) to the CR-2144 Cm_alpha curves (40K, 20K, M >= 0.75)...")
    dcm, cm_vals = fit_cm(der, dcd, log, aw_ref)

    fit = dict(drag=drag_report(fig, der, dcd), cm_alpha=cm_report(der, dcd, dcm))
    shifts = trim_shift_report(dcd, dcm)
    today = datetime.date.today().isoformat()
    report = dict(
        generated_by=SCRIPT, date=today, fit_weight_lb=W_FIT_LB,
        definitions=dict(
            trim="level flight, stabilizer-trimmed (elevator 0), x_cg 0.25 MAC, ISA, thrust along its line (LTH 10 ft, 2.5 deg);"
                 " alpha, stabilizer and thrust solved; CL_star taken from the trim",
            drag_error="model trimmed CD minus Fig. IX-6 CD (dimensionless)",
            cm_alpha="static Cm_alpha about 0.25 MAC per rad: central difference of Cm (aero_terms cm_static: no alphadot,"
                     " no n_z term) over alpha +-1 deg at the trim; error = model minus CR-2144",
            polar_slope="dCD/dCL_star of the table at the trim CL_star vs CR-2144 CD_alpha / CL_alpha (a weak"
                        " second target of the drag fit, all altitudes, M <= 0.92)"),
        alpha_w_ref_deg=aw_ref,
        dcm_alpha_per_deg=dict(zip([f"{m:.2f}" for m in CM_M], [float(v) for v in cm_vals])),
        fit=fit, trim_shifts=shifts)
    summarize(report, log)

    if args.check:
        ok = True
        for name, tab in (("dCD_cruise_CLstar_mach.csv", dcd), ("dCm_mach_alphaw_mach.csv", dcm)):
            disk = read_table(OUT / name)
            diff = float(np.max(np.abs(disk.z - tab.z))) if disk.z.shape == tab.z.shape else math.inf
            print(f"check {name}: max difference from a fresh fit {diff:.2e}")
            ok &= diff <= 5e-5
        sys.exit(0 if ok else 1)
    write_tables(dcd, dcm, cm_vals, aw_ref, fit, today)
    (OUT / "fit_report.json").write_text(json.dumps(report, indent=1) + "\n")
    log(f"wrote {OUT.relative_to(ROOT)}/dCD_cruise_CLstar_mach.csv, dCm_mach_alphaw_mach.csv, fit_report.json")


def summarize(rep, log):
    d = rep["fit"]["drag"]
    log("\nTrimmed CD at 40000 ft vs CR-2144 Fig. IX-6 (636636 lb):")
    log("   M     CL*    Fig   reduced: before  after | complete: before  after")
    for r, rc in zip(d["reduced"]["points"], d["complete"]["points"]):
        log(f"  {r['mach']:.2f}  {r['cl_star']:.3f}  {r['cd_fig_ix6']:.4f}        {r['cd_before']:.4f}  {r['cd_after']:.4f}"
            f"  |          {rc['cd_before']:.4f}  {rc['cd_after']:.4f}")
    for model in ("reduced", "complete"):
        b, a = d[model]["before"], d[model]["after"]
        log(f"  {model:8s}: RMS {b['rms']:.4f} -> {a['rms']:.4f}, max {b['max_abs']:.4f} -> {a['max_abs']:.4f}")
    log("Polar slope dCD/dCL* vs CR-2144 CD_alpha/CL_alpha (reduced model):")
    for alt, s in d["polar_slope_dCD_dCLstar_vs_CDalpha_over_CLalpha"].items():
        log(f"  {alt:3s}: RMS {s['before']['rms']:.4f} -> {s['after']['rms']:.4f}, max {s['before']['max_abs']:.4f} -> {s['after']['max_abs']:.4f}")
    log("Trimmed CD at the CR-2144 clean conditions (reduced model):")
    for r in d["cr2144_flight_conditions_reduced"]:
        log(f"  FC{r['fc']:<2d} {r['h_ft']:7.0f} ft M {r['mach']:.2f} CL* {r['cl_star']:.3f}: {r['cd_before']:.4f} -> {r['cd_after']:.4f}")
    log(f"\ndCm_alpha(M) per deg, alpha_w_ref {rep['alpha_w_ref_deg']} deg: {rep['dcm_alpha_per_deg']}")
    for model in ("complete", "reduced"):
        log(f"Cm_alpha (per rad) vs CR-2144, {model} model:")
        for alt, s in rep["fit"]["cm_alpha"][model].items():
            log(f"  {alt:3s}: all trimmable points RMS {s['before']['rms']:.3f} -> {s['after']['rms']:.3f}, max "
                f"{s['before']['max_abs']:.3f} -> {s['after']['max_abs']:.3f} (not trimmable: {s['not_trimmable_mach']})")
            if "fit_range_M_ge_0.75" in s:
                f = s["fit_range_M_ge_0.75"]
                log(f"       M >= 0.75 ({f['after']['n']} points): RMS {f['before']['rms']:.3f} -> {f['after']['rms']:.3f}, "
                    f"max {f['before']['max_abs']:.3f} -> {f['after']['max_abs']:.3f}")
            for r in s["points"]:
                log(f"      M {r['mach']:.3f}  CR-2144 {r['cm_alpha_cr2144']:+.3f}  before {r['before']:+.3f}  after {r['after']:+.3f}"
                    f"  (alpha_w {r['alpha_w_trim_deg']:.2f})")
    log("\nPaper point, reduced model, fixed alpha 2.29 deg, 203 m/s, 7000 m (aircraft.json weight):")
    for k, v in rep["trim_shifts"]["paper_point_reduced_fixed_alpha"].items():
        log(f"  {k:4s}: elevator {v['elevator_deg']:+.4f} deg, stabilizer {v['stabilizer_deg']:+.4f} deg, "
            f"thrust {v['thrust_n']:.1f} N, CD {v['cd']:.5f}")
    for model in ("reduced", "complete"):
        log(f"Stabilizer trim at 203 m/s, 7000 m, {model} model:")
        for k, v in rep["trim_shifts"][f"paper_point_stabilizer_trim_{model}"].items():
            log(f"  {k:4s}: alpha {v['alpha_deg']:+.4f} deg, stabilizer {v['stabilizer_deg']:+.4f} deg, "
                f"thrust {v['thrust_n']:.1f} N, CD {v['cd']:.5f}")
    log("Paper envelope (stabilizer trim, both corrections on vs off):")
    for r in rep["trim_shifts"]["paper_envelope_stabilizer_trim"]:
        a, c = r["reduced"], r["complete"]
        log(f"  h {r['altitude_m']:6.0f} m M {r['mach']:.2f}: CL* {a['cl_star']:.3f} CD {a['cd']:.4f}  reduced dCD {a['d_cd']:+.5f}"
            f" dT {a['d_thrust_pct']:+.2f}% dsigma {a['d_stabilizer_deg']:+.3f}  | complete dCD {c['d_cd']:+.5f}"
            f" dT {c['d_thrust_pct']:+.2f}% dsigma {c['d_stabilizer_deg']:+.3f}")
    log("CR-2144 clean conditions (636,636 lb), stabilizer trim, both corrections on vs off:")
    for r in rep["trim_shifts"]["cr2144_clean_conditions_stabilizer_trim_636636lb"]:
        a, c = r["reduced"], r["complete"]
        log(f"  FC{r['fc']:<2d} {r['h_ft']:6.0f} ft M {r['mach']:.2f}: reduced dCD {a['d_cd']:+.5f} dT {a['d_thrust_pct']:+6.2f}%"
            f" dsigma {a['d_stabilizer_deg']:+.3f} | complete dCD {c['d_cd']:+.5f} dT {c['d_thrust_pct']:+6.2f}%"
            f" dsigma {c['d_stabilizer_deg']:+.3f} dalpha {c['d_alpha_deg']:+.3f}")


if __name__ == "__main__":
    main()
