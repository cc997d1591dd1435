#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""FGTrim and aerolpv's cold trim, side by side in one run (issue 23, section 5).

Runs, one after the other on the same machine:

1. JSBSim's FGTrim through this folder's driver (jsbsim_reference, built
   outside the repository as README.md says): a cold trim of each validation
   jet at each point of points.csv, 21 repetitions, thread CPU time;
2. aerolpv's `BM_JsbsimTrimColdAtPoint` (bench/bench_jsbsim.cc): the same
   jets, points, fuel, speed and altitude, the request of the FGTrim
   comparison test, 5 repetitions of Google Benchmark's timing, CPU time;

and prints one table: both medians per point, their ratio, and per aircraft
the median over its points. The load average before and after is printed
with it, because a loaded machine slows both.

Usage:
  side_by_side.py --driver /tmp/jsbsim-ref-build/jsbsim_reference \\
      --root /tmp/jref --bench build/bench/aerolpv_bench --out /tmp/side_by_side
"""

from __future__ import annotations

import argparse
import csv
import datetime
import json
import os
import statistics
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
JETS = ["737", "B747", "A320", "MD11", "f16"]


def load_average() -> str:
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def fgtrim_times(out: str) -> dict[tuple[str, str], float]:
    """(jet, point) -> FGTrim's cold-trim thread CPU median, seconds."""
    times = {}
    for jet in JETS:
        with open(os.path.join(out, jet, "timing.csv"), newline="") as f:
            for row in csv.DictReader(f):
                if row["what"] == "trim_cold":
                    if row["ok"] != "1":
                        raise SystemExit(f"FGTrim failed for {jet} {row['point']}")
                    times[(jet, row["point"])] = float(row["cpu_median_s"])
    return times


def aerolpv_times(bench_json: str) -> dict[tuple[str, str], float]:
    """(jet, point) -> aerolpv's cold-trim CPU median, seconds."""
    with open(bench_json) as f:
        data = json.load(f)
    times = {}
    for b in data["benchmarks"]:
        if b.get("aggregate_name") != "median":
            continue
        if "error_occurred" in b and b["error_occurred"]:
            raise SystemExit(f"{b['name']}: {b.get('error_message')}")
        jet, point = b["label"].split(" ", 1)
        unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
        times[(jet, point)] = b["cpu_time"] * unit
    return times


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--driver", required=True)
    ap.add_argument("--root", required=True, help="the scratch aircraft of make_scratch.py")
    ap.add_argument("--bench", required=True, help="the Release aerolpv_bench")
    ap.add_argument("--out", required=True)
    ap.add_argument("--repetitions", type=int, default=5)
    a = ap.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    start = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC")
    load_before = load_average()
    env = dict(os.environ, JSBSIM_DEBUG="0")
    jsb_out = os.path.join(a.out, "jsbsim")
    subprocess.run([a.driver, "--root", a.root, "--points", os.path.join(HERE, "points.csv"), "--out", jsb_out,
                    "--trim-reps", "21", "--run-reps", "1"], check=True, env=env, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    bench_json = os.path.join(a.out, "aerolpv_bench.json")
    subprocess.run([a.bench, "--benchmark_filter=BM_JsbsimTrimColdAtPoint",
                    f"--benchmark_repetitions={a.repetitions}", "--benchmark_report_aggregates_only=true",
                    "--benchmark_format=json", f"--benchmark_out={bench_json}"],
                   check=True, stdout=subprocess.DEVNULL)
    load_after = load_average()
    fg = fgtrim_times(jsb_out)
    ours = aerolpv_times(bench_json)
    print(f"{start}, nproc {os.cpu_count()}, load average {load_before} before, {load_after} after")
    print()
    print("| aircraft | point | FGTrim CPU (ms) | aerolpv CPU (us) | ratio |")
    print("|---|---|---:|---:|---:|")
    per_jet: dict[str, list[tuple[float, float]]] = {}
    for (jet, point), t in sorted(fg.items(), key=lambda kv: (JETS.index(kv[0][0]), kv[0][1])):
        if (jet, point) not in ours:
            raise SystemExit(f"no aerolpv benchmark for {jet} {point}")
        o = ours[(jet, point)]
        per_jet.setdefault(jet, []).append((t, o))
        print(f"| {jet} | {point} | {t * 1e3:.3f} | {o * 1e6:.2f} | {t / o:.0f} |")
    print()
    print("| aircraft | FGTrim median over points (ms) | aerolpv median (us) | ratio of medians | lowest point ratio |")
    print("|---|---:|---:|---:|---:|")
    for jet in JETS:
        ts = per_jet[jet]
        fm = statistics.median(t for t, _ in ts)
        om = statistics.median(o for _, o in ts)
        low = min(t / o for t, o in ts)
        print(f"| {jet} | {fm * 1e3:.3f} | {om * 1e6:.2f} | {fm / om:.0f} | {low:.0f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
