#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Wall time of the whole `aerolpv reproduce --out DIR` (figures included).

Usage:
    /usr/bin/python3 bench/bench_reproduce_cli.py [--aerolpv BIN ...] [--runs 5] [-- EXTRA ARGS]

Runs each binary `--runs` times, the binaries alternating (A B A B ...), so
that a machine whose speed drifts affects all of them alike. Each run writes
into a fresh temporary directory. Prints, per binary, every wall time, the
minimum and the median, the median CPU time (user + system of the command
and its plotting processes: less sensitive to other jobs on the machine), and
the parts timing.json reports (reproduction, plotting); the exit status is that of the first failed run, if any.
Default binary: build/aerolpv of this source tree.
"""

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def one_run(binary, extra):
    with tempfile.TemporaryDirectory(prefix="aerolpv-bench-") as out:
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        done = subprocess.run([binary, "reproduce", "--out", out, *extra], capture_output=True)
        wall = time.perf_counter() - t0
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
        if done.returncode != 0:
            sys.stderr.write(done.stderr.decode(errors="replace"))
            return done.returncode, wall, cpu, {}
        with open(os.path.join(out, "timing.json")) as f:
            timing = json.load(f)
        return 0, wall, cpu, timing


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--aerolpv", action="append", help="aerolpv binary (repeat to compare; default build/aerolpv)")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("extra", nargs="*", help="extra arguments for reproduce (after --)")
    args = ap.parse_args()
    binaries = args.aerolpv or [os.path.join(HERE, "..", "build", "aerolpv")]
    walls = {b: [] for b in binaries}
    cpus = {b: [] for b in binaries}
    parts = {b: [] for b in binaries}
    status = 0
    for _ in range(args.runs):
        for b in binaries:
            rc, wall, cpu, timing = one_run(b, args.extra)
            status = status or rc
            walls[b].append(wall)
            cpus[b].append(cpu)
            parts[b].append(timing)
    for b in binaries:
        w = walls[b]
        repro = [t.get("total_s") for t in parts[b] if t]  # timing.json: the reproduction's wall time
        plot = [t.get("plotting_s") for t in parts[b] if t]
        print(f"{b}: wall min {min(w):.2f} s, median {statistics.median(w):.2f} s over {len(w)} runs "
              f"({', '.join(f'{x:.2f}' for x in w)}); CPU (user + system, with the plotting processes) "
              f"median {statistics.median(cpus[b]):.2f} s")
        if repro and all(x is not None for x in repro):
            print(f"    reproduction median {statistics.median(repro):.2f} s; "
                  f"plotting median {statistics.median([p for p in plot if p is not None] or [0]):.2f} s")
    return status


if __name__ == "__main__":
    sys.exit(main())
