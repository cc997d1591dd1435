#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Solves an SDPA sparse file (.dat-s) with cvxopt's solvers.sdp and prints
one line, the second solver's own report for the SDP tests to judge
(tests/sdp/second_solver_reports.h):

    status primal_objective dual_objective gap relative_gap primal_infeasibility dual_infeasibility

("nan" where cvxopt gives None).

SDPA's problem is  min c'x  s.t.  sum_i x_i F_i - F_0 >= 0  (one block per
LMI); cvxopt's is  min c'x  s.t.  h_k - sum_i x_i G_ik >= 0, so h_k = -F_0k
and G_ik = -F_ik.
"""
import sys

import cvxopt
from cvxopt import solvers


def read_sdpa(path):
    lines = [l.split('"')[0].strip() for l in open(path) if not l.lstrip().startswith('"')]
    tokens = " ".join(lines).replace(",", " ").replace("{", " ").replace("}", " ").split()
    m = int(tokens[0])
    nblocks = int(tokens[1])
    sizes = [abs(int(t)) for t in tokens[2:2 + nblocks]]
    pos = 2 + nblocks
    c = [float(t) for t in tokens[pos:pos + m]]
    pos += m
    F = {}  # (matrix, block) -> dict (i, j) -> value
    while pos + 4 < len(tokens) + 1 and pos < len(tokens):
        k, b, i, j = (int(t) for t in tokens[pos:pos + 4])
        v = float(tokens[pos + 4])
        pos += 5
        F.setdefault((k, b), {})[(i - 1, j - 1)] = v
    return m, sizes, c, F


def main():
    m, sizes, c, F = read_sdpa(sys.argv[1])
    Gs, hs = [], []
    for b, n in enumerate(sizes, start=1):
        G = cvxopt.matrix(0.0, (n * n, m))
        h = cvxopt.matrix(0.0, (n, n))
        for (i, j), v in F.get((0, b), {}).items():
            h[i, j] = -v
            h[j, i] = -v
        for k in range(1, m + 1):
            for (i, j), v in F.get((k, b), {}).items():
                G[i + n * j, k - 1] = -v
                G[j + n * i, k - 1] = -v
        Gs.append(G)
        hs.append(h)
    solvers.options["show_progress"] = False
    solvers.options["abstol"] = 1e-9
    solvers.options["reltol"] = 1e-9
    solvers.options["feastol"] = 1e-9
    sol = solvers.sdp(cvxopt.matrix(c), Gs=Gs, hs=hs)
    keys = ["primal objective", "dual objective", "gap", "relative gap",
            "primal infeasibility", "dual infeasibility"]
    values = [sol.get(k) for k in keys]
    print(sol["status"], " ".join("nan" if v is None else repr(float(v)) for v in values))


if __name__ == "__main__":
    main()
