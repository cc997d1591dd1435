#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""JSBSim's own integration error at its default 120 Hz (issue 23, section 3).

Compares the step runs of two driver outputs made with different --dt (the
committed 120 Hz references against a 1200 Hz run of the same points) and
prints a Markdown table: for each aircraft and point, the largest absolute
difference over the run of alpha, q, V, theta and h, and of the thrust of
engine 0 (JSBSim's thrust follows the state). The sampling instants are the
same in both (the driver samples at fixed times).

Usage: compare_dt.py REF_DIR FINE_DIR
"""

from __future__ import annotations

import csv
import math
import os
import sys

COLS = [("alpha_rad", "α (deg)", 180 / math.pi), ("q_rad_s", "q (deg/s)", 180 / math.pi),
        ("vt_fps", "V (ft/s)", 1.0), ("theta_rad", "θ (deg)", 180 / math.pi),
        ("h_ft", "h (ft)", 1.0), ("thrust_lbf_0", "thrust/engine (lbf)", 1.0)]


def read(path: str) -> dict[str, list[float]]:
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    ref, fine = argv
    print("| aircraft | point | window (s) | " + " | ".join(c[1] for c in COLS) + " |")
    print("|---|---|---:|" + "---:|" * len(COLS))
    for ac in sorted(os.listdir(ref)):
        d = os.path.join(ref, ac)
        if not os.path.isdir(d):
            continue
        for f in sorted(os.listdir(d)):
            if not (f.startswith("step_") and f.endswith(".csv")):
                continue
            fp = os.path.join(fine, ac, f)
            if not os.path.exists(fp):
                continue
            a, b = read(os.path.join(d, f)), read(fp)
            n = min(len(a["t_s"]), len(b["t_s"]))
            assert all(abs(a["t_s"][i] - b["t_s"][i]) < 1e-9 for i in range(n))
            cells = []
            for col, _, scale in COLS:
                cells.append(f"{max(abs(a[col][i] - b[col][i]) for i in range(n)) * scale:.3g}")
            print(f"| {ac} | {f[5:-4]} | {a['t_s'][n - 1]:g} | " + " | ".join(cells) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
