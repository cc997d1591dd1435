#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Trim the B747 at the paper's flight point, linearise there and look at the modes.

Run:  /usr/bin/python3 examples/trim_and_linearize.py [--alpha 2.29 --speed 203 --altitude 7000] [--out DIR]

Writes DIR/linear_model.json (A, B, operating point, modes) and DIR/trim_map_7000m.png.
"""
import argparse
import json
import os

import numpy as np

import aerolpv
import aerolpv.plot


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--alpha", type=float, default=2.29, help="angle of attack, deg")
    p.add_argument("--speed", type=float, default=203.0, help="true airspeed, m/s")
    p.add_argument("--altitude", type=float, default=7000.0, help="altitude, m")
    p.add_argument("--out", default=".", help="output directory")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)

    ac = aerolpv.load_b747()                       # the built-in data, immutable
    print(ac)

    # 1. The paper's trim: level flight at a given (alpha, V, h).
    trim = aerolpv.trim_level_flight(ac, args.alpha, args.speed, args.altitude)
    print(trim)                                     # one line; repr(trim) is the full table
    if not trim.acceptable:
        print("violations:", [str(v) for v in trim.violations])

    # Another mode: alpha free, elevator held at 0, 2 deg climb at the same speed.
    climb = aerolpv.trim_climb(ac, args.speed, args.altitude, gamma_deg=2.0, fixed="elevator")
    print(climb)

    # 2. Linearise at the trim (exact Jacobians by automatic differentiation).
    lin = aerolpv.linearize_at_trim(ac, args.alpha, args.speed, args.altitude)
    np.set_printoptions(precision=4, suppress=False, linewidth=120)
    print("states:", lin.state_names, "inputs:", lin.input_names)
    print("A =\n", lin.A)
    print("B =\n", lin.B)
    print("equilibrium:", lin.is_equilibrium(ac))

    # 3. Modes: short period, phugoid, height mode.
    modes = lin.modes()
    print(modes)
    sp = modes.short_period
    print(f"short period: omega_n {sp.natural_frequency_rad_s:.3f} rad/s, zeta {sp.damping_ratio:.3f}")

    with open(os.path.join(args.out, "linear_model.json"), "w") as f:
        json.dump(lin.to_dict(), f, indent=1)

    # 4. Where trim is acceptable around this point (the paper's Fig. 2).
    tmap = aerolpv.compute_trim_map(ac, alpha_deg=np.arange(-2.0, 12.01, 0.5),
                                    speed_m_s=np.arange(120.0, 300.1, 5.0), altitude_m=args.altitude)
    print(tmap)
    fig = aerolpv.plot.trim_map(tmap)
    fig.savefig(os.path.join(args.out, "trim_map_7000m.png"), dpi=110)
    print("wrote", os.path.join(args.out, "linear_model.json"), "and trim_map_7000m.png")


if __name__ == "__main__":
    main()
