#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Are the reference states inside each aircraft's aerodynamic table data?

For every <table> inside <aerodynamics> of data/jsbsim/NAME/NAME.xml, takes
the range of breakpoints of each independent variable, and reports the rows
of the reference files (trim.csv, points.csv: the recorded value of that
property; step_*.csv: alpha, Mach, elevator and altitude over the run) where
a variable lies outside it, i.e. where JSBSim holds the table's end value.
Outside values where a 1-D table is held at a neutral end value (0 for an
increment table, 1 for a factor such as a ground-effect factor) are reported
but not counted as out of the data. Exit 1 if any other value is outside.

Usage: check_ranges.py DATA_JSBSIM_DIR FIXTURES_DIR
"""

from __future__ import annotations

import csv
import math
import os
import sys
import xml.etree.ElementTree as ET

# Step-file columns that carry a table's independent variable.
STEP_COLS = {"aero/alpha-rad": "alpha_rad", "velocities/mach": "mach",
             "fcs/elevator-pos-rad": "elevator_pos_rad"}
WIDE_ALIASES = {"velocities/mach": "mach", "aero/alpha-rad": "alpha_rad",
                "fcs/elevator-pos-rad": "elevator_pos_rad",
                "aero/h_b-mac-ft": "h_b_mac_ft", "fcs/flap-pos-deg": "flap_pos_deg",
                "gear/gear-pos-norm": "gear_pos_norm", "aero/qbar-psf": "qbar_psf",
                "fcs/flap-pos-norm": "flap_pos_norm",
                "fcs/speedbrake-pos-norm": "speedbrake_pos_norm",
                "fcs/spoiler-pos-norm": "spoiler_pos_norm"}


def numbers(text: str) -> list[list[float]]:
    return [[float(v) for v in line.split()] for line in (text or "").strip().splitlines()
            if line.strip()]


def table_ranges(table: ET.Element) -> list[tuple[str, float, float, tuple]]:
    """(property, min, max, (value at min, value at max)) of each independent
    variable of a table; the end values only for 1-D tables (else None)."""
    ivs = {iv.get("lookup", "row"): iv.text.strip().lstrip("-")
           for iv in table.findall("independentVar")}
    datas = table.findall("tableData")
    out = []
    rows = [r for td in datas for r in numbers(td.text)]
    if not rows:
        return out
    if len(ivs) == 1:
        keys = [r[0] for r in rows]
        lo = min(rows, key=lambda r: r[0])[1]
        hi = max(rows, key=lambda r: r[0])[1]
        out.append((next(iter(ivs.values())), min(keys), max(keys), (lo, hi)))
    else:
        first = numbers(datas[0].text)
        cols = first[0]
        rws = [r[0] for r in first[1:]]
        out.append((ivs.get("row"), min(rws), max(rws), None))
        out.append((ivs.get("column"), min(cols), max(cols), None))
        if "table" in ivs:
            bps = [float(td.get("breakPoint")) for td in datas]
            out.append((ivs["table"], min(bps), max(bps), None))
    return [o for o in out if o[0]]


def held(ends, below: bool) -> str:
    """A note when a 1-D table is held at a neutral end value (0 for an
    increment, 1 for a factor): the data's designed extension, not a gap."""
    if ends is None:
        return ""
    v = ends[0] if below else ends[1]
    return f" (held at its end value {v:g}: neutral)" if v in (0.0, 1.0) else ""


def value(row: dict[str, str], prop: str) -> float | None:
    for key in (prop, WIDE_ALIASES.get(prop, "")):
        if key and key in row and row[key] != "":
            return float(row[key])
    return None


def main(argv: list[str]) -> int:
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    data, fixtures = argv
    outside = 0
    for ac in sorted(os.listdir(fixtures)):
        xml = os.path.join(data, ac, ac + ".xml")
        if not os.path.exists(xml):
            continue
        aero = ET.parse(xml).getroot().find("aerodynamics")
        ranges = []
        for fn in aero.iter("function"):
            for t in fn.iter("table"):
                for prop, lo, hi, ends in table_ranges(t):
                    ranges.append((fn.get("name"), prop, lo, hi, ends))
        unknown = set()
        for f in sorted(os.listdir(os.path.join(fixtures, ac))):
            path = os.path.join(fixtures, ac, f)
            if f in ("trim.csv", "points.csv"):
                with open(path, newline="") as fh:
                    rows = list(csv.DictReader(fh))
                for r in rows:
                    label = r["point"] + ("/" + r["perturbation"] if "perturbation" in r else "")
                    for fname, prop, lo, hi, ends in ranges:
                        v = value(r, prop)
                        if v is None:
                            # all-zero columns are left out of the file
                            v = 0.0 if prop.startswith(("fcs/", "aero/beta", "velocities/p",
                                                        "velocities/r")) else None
                        if v is None:
                            unknown.add(prop)
                            continue
                        if v < lo - 1e-12 or v > hi + 1e-12:
                            note = held(ends, v < lo)
                            if not note:
                                outside += 1
                            print(f"{ac} {f} {label}: {prop} = {v:.6g} outside "
                                  f"[{lo:g}, {hi:g}] of {fname}{note}")
            elif f.startswith("step_"):
                with open(path, newline="") as fh:
                    rows = list(csv.DictReader(fh))
                for fname, prop, lo, hi, ends in ranges:
                    col = STEP_COLS.get(prop)
                    if not col:
                        continue
                    vals = [float(r[col]) for r in rows]
                    below, above = min(vals) < lo - 1e-12, max(vals) > hi + 1e-12
                    if below or above:
                        note = held(ends, below) if below != above else ""
                        if not note:
                            outside += 1
                        print(f"{ac} {f}: {prop} in [{min(vals):.6g}, {max(vals):.6g}] leaves "
                              f"[{lo:g}, {hi:g}] of {fname}{note}")
        if unknown:
            print(f"{ac}: not recorded, not checked: {', '.join(sorted(unknown))}")
    print(f"{outside} value(s) outside table data other than at a neutral end value")
    return 0 if outside == 0 else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
