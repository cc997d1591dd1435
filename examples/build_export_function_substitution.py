#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Build the Function Substitution quasi-LPV model about a trim point, look at its
decomposition functions f_i(z), and export it for MATLAB/LPVTools and JSON.

Run:  /usr/bin/python3 examples/build_export_function_substitution.py [--gamma 0.1] [--out DIR]

Writes DIR/function_substitution.mat (load it in MATLAB, see docs/export.md),
DIR/function_substitution.json and DIR/decomposition.png.
"""
import argparse
import os

import numpy as np
import scipy.io

import aerolpv
import aerolpv.plot


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--alpha", type=float, default=2.29, help="trim angle of attack, deg")
    p.add_argument("--speed", type=float, default=203.0, help="trim speed, m/s")
    p.add_argument("--altitude", type=float, default=7000.0, help="trim altitude, m")
    p.add_argument("--gamma", type=float, default=0.1, help="LP band Gamma")
    p.add_argument("--out", default=".", help="output directory")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)

    ac = aerolpv.load_b747()
    # One trim, then one LP per grid point and row: F(eta_z) = sum_i f_i(z) eta_zi.
    model = aerolpv.function_substitution_model(
        ac, trim_alpha_deg=args.alpha, trim_speed_m_s=args.speed, trim_altitude_m=args.altitude,
        gamma=args.gamma, alpha_deg=np.arange(-4.0, 14.01, 2.0), speed_m_s=np.arange(140.0, 280.1, 20.0),
        altitude_m=np.arange(5000.0, 11000.1, 1000.0))
    print(model.trim)
    print(model.summary)
    d = model.decomposition
    print(f"grid {d.shape}, max |sum f_i eta_i - F| = {np.nanmax(d.equality_residual):.2e}")

    A, B, _ = model.matrices(args.alpha + 3.0, args.speed - 20.0, args.altitude)
    print("A(z) at alpha + 3 deg, V - 20 m/s:\n", np.array2string(A, precision=4))

    fig = aerolpv.plot.decomposition(model)
    fig.savefig(os.path.join(args.out, "decomposition.png"), dpi=100)

    export = aerolpv.lpv_export(model, aircraft=ac)
    mat_path = os.path.join(args.out, "function_substitution.mat")
    print(export.write(mat_path))
    print(export.write(os.path.join(args.out, "function_substitution.json")))

    # Check the file the way a MATLAB user will read it.
    m = scipy.io.loadmat(mat_path)
    assert m["A"].shape == (5, 5) + export.shape
    assert np.array_equal(np.moveaxis(m["A"], (0, 1), (-2, -1)), export.A)
    print("reloaded", mat_path, "A", m["A"].shape, "mask", int(m["mask"].sum()), "of", m["mask"].size, "usable")
    print("""In MATLAB with LPVTools:
  S = load('function_substitution.mat');
  dom = rgrid({'alpha','V','h'}, {S.alpha_deg, S.speed_m_s, S.altitude_m});
  sys = pss(pmat(S.A, dom), pmat(S.B, dom), eye(5), zeros(5, 3));""")


if __name__ == "__main__":
    main()
