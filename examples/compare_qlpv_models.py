#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Simulate the nonlinear model and the quasi-LPV models for one of the paper's
input deflections and compare them with the paper's error index (eqs. 34-35).

Run:  /usr/bin/python3 examples/compare_qlpv_models.py [--deflection 1|2|3|strong] [--out DIR]

Writes DIR/compare_deflection_<N>.png (the five state panels) and prints the
error index of every quasi-LPV model against the nonlinear run.
"""
import argparse
import os

import aerolpv
import aerolpv.plot

MODELS = ("nonlinear", "jacobian", "state", "function", "jacobian-grid")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--deflection", default="1", choices=["1", "2", "3", "strong"])
    p.add_argument("--duration", type=float, default=60.0, help="simulated time, s")
    p.add_argument("--out", default=".", help="output directory")
    args = p.parse_args()
    os.makedirs(args.out, exist_ok=True)
    key = args.deflection if args.deflection == "strong" else int(args.deflection)
    inputs = aerolpv.PAPER_DEFLECTIONS[key]
    point = aerolpv.paper_point()               # alpha 2.29 deg, 203 m/s, 7000 m

    runs = {}
    for name in MODELS:
        # Same trim, inputs and output grid for every model; the Function
        # Substitution model is built about the same trim point.
        runs[name] = aerolpv.simulate(name, **point, inputs=inputs, duration_s=args.duration)
        print(f"{name:14s} {runs[name]}")

    print(f"\nerror index against the nonlinear model, deflection {args.deflection} ({'; '.join(inputs)}):")
    print(f"{'model':14s} " + " ".join(f"{'J' + str(i + 1) + ' ' + n:>14s}" for i, n in enumerate(aerolpv.ErrorIndex.names))
          + f" {'sum':>11s}")
    for name in MODELS[1:]:
        j = aerolpv.error_index(runs["nonlinear"], runs[name])
        print(f"{name:14s} " + " ".join(f"{v:14.4e}" for v in j.J) + f" {j.sum:11.4e}"
              + ("" if j.coverage == 1 else f"  (covers {100 * j.coverage:.0f} % of the run)"))

    fig = aerolpv.plot.time_responses(runs, title=f"B747, deflection {args.deflection}: {'; '.join(inputs)}")
    path = os.path.join(args.out, f"compare_deflection_{args.deflection}.png")
    fig.savefig(path, dpi=110)
    print("wrote", path)


if __name__ == "__main__":
    main()
