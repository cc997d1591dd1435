#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""The cvxopt side of the SDP benchmark set (bench/sdp/bench_sdp_set.cc,
docs/performance.md "SDP benchmark set").

For every problem in a manifest written by aerolpv_bench_sdp it solves the
same LMIs with cvxopt's solvers.sdp and prints one JSON object per line
(status, optimum, solve time). Two kinds of problem:

* "norm": the bounded-real-lemma analysis of a gridded LPV system file
  (lpv_norm's LMIs). The LMIs are built here, from the system file alone,
  independently of aerolpv: P(rho) = sum_k f_k(rho) P_k with the polynomial
  basis f_k = rho^power_k of the one scheduling parameter (a constant P when
  rate-unbounded), and at every active node and every rate vertex v

      [ A'P + PA + dP   P B     C'    ]
      [ B'P            -g I     D'    ]  <= -eps I,   P(rho) >= eps I,
      [ C               D      -g I   ]

  with dP = sum_k f_k'(rho) v P_k; minimise g.
* "sdpa": an SDPA file written by aerolpv (SdpOptions::sdpa_path), for the
  syntheses, whose LMIs are not rebuilt here; these are the same LMIs as
  aerolpv's, not an independent construction.

Usage: /usr/bin/python3 bench/sdp_cvxopt.py MANIFEST.json [REPEATS]
"""
import json
import sys
import time

import cvxopt
from cvxopt import solvers


def sym_index(n):
    """(i, j) of each scalar of a symmetric n x n variable, lower triangle by columns."""
    return [(i, j) for j in range(n) for i in range(j, n)]


def build_norm_lmis(system, powers, strictness):
    """G, h blocks and c for cvxopt: h_l - sum_i x_i G_il >= 0."""
    params = system["parameters"]
    if len(params) != 1:
        raise ValueError("the norm problems of the benchmark have one scheduling parameter")
    grid = params[0]["grid"]
    rmin, rmax = params[0].get("rate_min"), params[0].get("rate_max")
    n = len(system["state_names"])
    m = len(system["input_names"])
    p = len(system["output_names"])
    mask = system.get("mask", [True] * len(grid))
    K = max(1, len(powers))
    pairs = sym_index(n)
    nP = len(pairs)
    nvar = K * nP + 1
    g_index = nvar - 1
    rate_dependent = any(pw != 0 for pw in powers)
    vertices = [0.0]
    if rate_dependent:
        if rmin is None or rmax is None:
            raise ValueError("a rate-dependent basis needs rate bounds")
        vertices = [rmin, rmax]
    Gs, hs = [], []

    def add_lmi(size, const, terms):
        # const: dict (i, j) -> value (full symmetric); terms: var -> dict (i, j) -> value
        vals, rows, cols = [], [], []
        # h - G x >= 0 with h = -(F0 + eps I) and G_i = F_i
        for var, entries in terms.items():
            for (i, j), v in entries.items():
                if v != 0.0:
                    vals.append(v)
                    rows.append(i + size * j)
                    cols.append(var)
        G = cvxopt.spmatrix(vals, rows, cols, (size * size, nvar))
        h = cvxopt.matrix(0.0, (size, size))
        for (i, j), v in const.items():
            h[i, j] = -v
        for i in range(size):
            h[i, i] -= strictness
        Gs.append(G)
        hs.append(h)

    def accumulate(d, i, j, v):
        d[(i, j)] = d.get((i, j), 0.0) + v

    for k, rho in enumerate(grid):
        if not mask[k]:
            continue
        node = system["nodes"][k]
        A, B, C, D = node["A"], node["B"], node["C"], node["D"]
        f = [rho ** pw if pw > 0 else 1.0 for pw in powers] if powers else [1.0]
        df = [pw * rho ** (pw - 1) if pw > 0 else 0.0 for pw in powers] if powers else [0.0]
        # P(rho) >= eps I  <=>  -P(rho) <= -eps I
        terms = {}
        for b in range(K):
            for q, (a, c) in enumerate(pairs):
                e = {}
                accumulate(e, a, c, -f[b])
                if a != c:
                    accumulate(e, c, a, -f[b])
                terms[b * nP + q] = e
        add_lmi(n, {}, terms)
        size = n + m + p
        for v in vertices:
            const = {}
            for i in range(p):
                for j in range(n):
                    const[(n + m + i, j)] = C[i][j]
                    const[(j, n + m + i)] = C[i][j]
                for j in range(m):
                    const[(n + m + i, n + j)] = D[i][j]
                    const[(n + j, n + m + i)] = D[i][j]
            terms = {g_index: {}}
            for i in range(m + p):
                terms[g_index][(n + i, n + i)] = -1.0
            for b in range(K):
                for q, (a, c) in enumerate(pairs):
                    # E = e_a e_c' + e_c e_a' (or e_a e_a'), coefficient of P_b(a, c)
                    e = {}
                    E = [(a, c)] if a == c else [(a, c), (c, a)]
                    for (r, s) in E:
                        # E A: row r, columns: A[s][:]
                        for j in range(n):
                            accumulate(e, r, j, f[b] * A[s][j])
                            accumulate(e, j, r, f[b] * A[s][j])
                        accumulate(e, r, s, df[b] * v)
                        # B' E: rows n..n+m-1 (B'[i][r] = B[r][i]), column s
                        for i in range(m):
                            accumulate(e, n + i, s, f[b] * B[r][i])
                            accumulate(e, s, n + i, f[b] * B[r][i])
                    terms[b * nP + q] = e
            add_lmi(size, const, terms)
    c = cvxopt.matrix(0.0, (nvar, 1))
    c[g_index] = 1.0
    return c, Gs, hs


def read_sdpa(path):
    lines = [l.split('"')[0].strip() for l in open(path) if not l.lstrip().startswith('"')]
    tokens = " ".join(lines).replace(",", " ").replace("{", " ").replace("}", " ").split()
    m = int(tokens[0])
    nblocks = int(tokens[1])
    sizes = [abs(int(t)) for t in tokens[2:2 + nblocks]]
    pos = 2 + nblocks
    c = [float(t) for t in tokens[pos:pos + m]]
    pos += m
    entries = {}
    while pos + 4 < len(tokens):
        k, b, i, j = (int(t) for t in tokens[pos:pos + 4])
        entries.setdefault(b, []).append((k, i - 1, j - 1, float(tokens[pos + 4])))
        pos += 5
    Gs, hs = [], []
    for b, n in enumerate(sizes, start=1):
        vals, rows, cols = [], [], []
        h = cvxopt.matrix(0.0, (n, n))
        for k, i, j, v in entries.get(b, []):
            if k == 0:
                h[i, j] = -v
                h[j, i] = -v
            else:
                vals.append(-v)
                rows.append(i + n * j)
                cols.append(k - 1)
                if i != j:
                    vals.append(-v)
                    rows.append(j + n * i)
                    cols.append(k - 1)
        Gs.append(cvxopt.spmatrix(vals, rows, cols, (n * n, m)))
        hs.append(h)
    return cvxopt.matrix(c), Gs, hs


def solve(c, Gs, hs, repeats):
    """cvxopt's solvers.sdp with dense G (faster than sparse G here) and
    tolerances like aerolpv's (relative gap 1e-8, residuals 1e-8); the
    median CPU and wall time of `repeats` solves."""
    solvers.options["show_progress"] = False
    solvers.options["abstol"] = 1e-9
    solvers.options["reltol"] = 1e-8
    solvers.options["feastol"] = 1e-8
    Gd = [cvxopt.matrix(G) for G in Gs]
    cpu, wall = [], []
    sol = None
    for _ in range(repeats):
        c0, w0 = time.process_time(), time.perf_counter()
        sol = solvers.sdp(c, Gs=Gd, hs=hs)
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
    cpu.sort()
    wall.sort()
    return sol, cpu[len(cpu) // 2], wall[len(wall) // 2]


def main():
    manifest = json.load(open(sys.argv[1]))
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    for prob in manifest["problems"]:
        t0 = time.perf_counter()
        if prob["kind"] == "norm":
            system = json.load(open(prob["system"]))
            c, Gs, hs = build_norm_lmis(system, prob["powers"], prob["strictness"])
        else:
            c, Gs, hs = read_sdpa(prob["sdpa"])
        build = time.perf_counter() - t0
        c0 = time.process_time()
        try:
            sol, cpu, wall = solve(c, Gs, hs, repeats)
        except (ArithmeticError, ValueError) as e:  # cvxopt can fail inside (ZeroDivisionError)
            out = {"name": prob["name"], "status": "error: " + type(e).__name__, "cpu_s": time.process_time() - c0,
                   "wall_s": None, "build_s": build, "primal_objective": None}
            print(json.dumps(out), flush=True)
            continue
        out = {"name": prob["name"], "status": sol["status"], "cpu_s": cpu, "wall_s": wall, "build_s": build,
               "primal_objective": sol["primal objective"], "dual_objective": sol["dual objective"],
               "relative_gap": sol["relative gap"], "primal_infeasibility": sol["primal infeasibility"],
               "dual_infeasibility": sol["dual infeasibility"], "iterations": sol.get("iterations")}
        print(json.dumps(out), flush=True)


if __name__ == "__main__":
    main()
