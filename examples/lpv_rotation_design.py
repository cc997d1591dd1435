#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""A rate-bounded LPV output-feedback design from Python: the rotation example
of Wu, Yang, Packard & Becker (1996), as in LPVTools' grid-synthesis tutorial.

Builds the plant on 7 points of rho in [-pi, pi] with |rho_dot| <= 5, the
weighted interconnection by signal name, designs the controller with the basis
[1, cos rho, sin rho] and a 2 % back-off (LPVTools reports 0.9250), and
simulates the closed loop along rho = sin(t) for a unit step in the
disturbance f.

    python3 examples/lpv_rotation_design.py [--plot FILE.png]
"""
import argparse
import math

import numpy as np

import aerolpv as a


def rotation_plant():
    rho = a.SchedulingParameter("rho", list(np.linspace(-math.pi, math.pi, 7)), "rad", -5.0, 5.0)

    def at(p):
        c, s = math.cos(p[0]), math.sin(p[0])
        A = np.array([[0.75, 2, c, s], [0, 0.5, -s, c], [0, 0, -10, 0], [0, 0, 0, -10]])
        B = np.array([[0, 0, 0], [3, 0, 0], [0, 10, 0], [0, 0, 10]], dtype=float)
        C = np.hstack([np.eye(2), np.zeros((2, 2))])
        return a.StateSpace(A, B, C, np.zeros((2, 3)), ["x1", "x2", "x3", "x4"], ["f", "u1", "u2"], ["v1", "v2"])

    return a.GriddedLpvSystem.from_function([rho], at)


def interconnection(G):
    blocks = [G,
              a.static_gain(np.eye(1), ["df"], ["f"]),
              a.static_gain(np.eye(2) / 280.0, ["u1", "u2"], ["eu1", "eu2"]),
              a.first_order(10.0, 100.0, 1000.0, "dn1", "n1"), a.first_order(10.0, 100.0, 1000.0, "dn2", "n2"),
              a.first_order(0.0, 20.0, 0.2, "dr1", "r1"), a.first_order(0.0, 20.0, 0.2, "dr2", "r2")]
    sums = [("ep1", [("v1", 1.0), ("r1", -1.0)]), ("ep2", [("v2", 1.0), ("r2", -1.0)]),
            ("y1", [("v1", 1.0), ("r1", -1.0), ("n1", 1.0)]), ("y2", [("v2", 1.0), ("r2", -1.0), ("n2", 1.0)])]
    return a.lpv_connect(blocks, sums, ["df", "dr1", "dr2", "dn1", "dn2", "u1", "u2"],
                         ["eu1", "eu2", "ep1", "ep2", "y1", "y2"])


def design():
    G = rotation_plant()
    H = interconnection(G)
    channels = a.SynthesisChannels(["df", "dr1", "dr2", "dn1", "dn2"], ["u1", "u2"],
                                   ["eu1", "eu2", "ep1", "ep2"], ["y1", "y2"])
    opt = a.SynthesisOptions()
    opt.x_basis = [a.constant_basis(1),
                   a.custom_basis("cos(rho)", lambda r: math.cos(r[0]), lambda r: np.array([-math.sin(r[0])])),
                   a.custom_basis("sin(rho)", lambda r: math.sin(r[0]), lambda r: np.array([math.cos(r[0])]))]
    opt.backoff = 0.02
    result = a.synthesize_output_feedback(H, channels, opt)
    return G, H, channels, result


def closed_loop_step(H, channels, result, duration_s=10.0):
    # The closed loop on the grid (rho, rho_rate): the controller is affine in the rate.
    nodes = []
    for rate in (-5.0, 5.0):
        nodes += [a.close_loop(H, result.controller, channels, np.array([rate])).node(k) for k in range(H.num_nodes)]
    params = list(H.parameters) + [a.SchedulingParameter("rho_rate", [-5.0, 5.0], "rad/s")]
    CL = a.GriddedLpvSystem(params, nodes)
    return a.simulate_lpv(CL, lambda t: np.array([math.sin(t)]), lambda t: np.array([math.cos(t)]),
                          lambda t: np.array([1.0 if t >= 1.0 else 0.0, 0, 0, 0, 0]),
                          np.zeros(CL.num_states), duration_s, 0.01)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plot", help="write the closed-loop step response to this PNG")
    args = ap.parse_args()
    G, H, channels, result = design()
    print(result.full_report().splitlines()[0])
    print(f"gamma = {result.gamma:.4f} (LPVTools, same problem: 0.9250)")
    sim = closed_loop_step(H, channels, result)
    print(f"closed loop along rho = sin(t): {sim.status}, "
          f"{sim.samples_outside_grid} samples outside the grid, {sim.samples_rate_violation} beyond the rate bound")
    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        t = np.array(sim.time_s)
        fig, ax = plt.subplots(2, 1, figsize=(7, 4.6), sharex=True, constrained_layout=True)
        ax[0].plot(t, sim.outputs[2], label="tracking error $e_{p1}$")
        ax[0].plot(t, sim.outputs[3], label="tracking error $e_{p2}$")
        ax[0].set_ylabel("weighted error")
        ax[0].legend(loc="upper right")
        ax[0].set_title(f"Rate-bounded LPV controller, $\\gamma$ = {result.gamma:.3f}: unit step in $d_f$ at t = 1 s")
        ax[1].plot(t, sim.parameters[0], color="gray")
        ax[1].set_ylabel(r"$\rho(t) = \sin t$ (rad)")
        ax[1].set_xlabel("time (s)")
        fig.savefig(args.plot, dpi=110)
        print(f"wrote {args.plot}")
    return 0 if result.ok() else 1


if __name__ == "__main__":
    raise SystemExit(main())
