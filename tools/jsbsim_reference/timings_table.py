#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Markdown tables of the driver's timing.csv files (issue 23, section 5).

Per aircraft: model load, cold trim (fresh model), FGTrim restarted on the
same model, and a 60-s run at the trim (no sampling); thread CPU time
(median, and the fastest repetition) and wall time (median).

Usage: timings_table.py OUT_DIR
"""

from __future__ import annotations

import csv
import os
import statistics
import sys


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    out = argv[0]
    what = [("load", "load"), ("trim_cold", "cold trim"), ("trim_same_model", "trim again, same model"),
            ("run_60s_hold_bare", "60-s run, 120 Hz")]
    head = " | ".join(f"{w[1]}: CPU median / min / wall median (ms)" for w in what)
    print(f"| aircraft | {head} |")
    print("|---|" + "---:|" * len(what))
    for ac in sorted(os.listdir(out)):
        f = os.path.join(out, ac, "timing.csv")
        if not os.path.exists(f):
            continue
        with open(f, newline="") as fh:
            rows = list(csv.DictReader(fh))
        cells = []
        for key, _ in what:
            rs = [r for r in rows if r["what"] == key]
            if not rs:
                cells.append("-")
                continue
            # Over the points of the aircraft: the median of the per-point
            # medians, and the fastest repetition of any point.
            cm = statistics.median(float(r["cpu_median_s"]) for r in rs) * 1e3
            cmin = min(float(r["cpu_min_s"]) for r in rs) * 1e3
            wm = statistics.median(float(r["median_s"]) for r in rs) * 1e3
            bad = "" if all(r["ok"] == "1" for r in rs) else " (a trim FAILED)"
            cells.append(f"{cm:.2f} / {cmin:.2f} / {wm:.2f}{bad}")
        print(f"| {ac} | " + " | ".join(cells) + " |")
    print()
    print("Per point (cold trim, CPU median ms; 60-s run, CPU median ms):")
    print()
    print("| aircraft | point | cold trim | trim again | 60-s run |")
    print("|---|---|---:|---:|---:|")
    for ac in sorted(os.listdir(out)):
        f = os.path.join(out, ac, "timing.csv")
        if not os.path.exists(f):
            continue
        with open(f, newline="") as fh:
            rows = list(csv.DictReader(fh))
        pts = [r["point"] for r in rows if r["what"] == "trim_cold"]
        for p in pts:
            get = lambda k: [float(r["cpu_median_s"]) * 1e3 for r in rows  # noqa: E731
                             if r["what"] == k and r["point"] == p][0]
            print(f"| {ac} | {p} | {get('trim_cold'):.2f} | {get('trim_same_model'):.2f} "
                  f"| {get('run_60s_hold_bare'):.1f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
