#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Which JSBSim aircraft aerolpv loads and trims (issue 23, section 3).

Runs aerolpv.load_aircraft on every ``NAME/NAME.xml`` of a JSBSim
``aircraft/`` directory and, when it loads, a conventional level trim (the
stabilizer held when there is none) at Mach 0.5 and 3000 m, clean, with the
file's fuel. Writes a JSON object {file stem: "loads, trims" | "loads, trim
not converged: ..." | "refused: <first message>"} for tools/jsbsim_survey.py
--extra-column, and prints a summary.

Usage: PYTHONPATH=build/python tools/jsbsim_load_survey.py AIRCRAFT_DIR OUT.json
"""
import json
import pathlib
import sys

import aerolpv


def survey_one(xml: pathlib.Path, root: pathlib.Path) -> str:
    try:
        ac = aerolpv.load_aircraft(str(xml))
    except aerolpv.Error as e:
        # Paths relative to the JSBSim checkout, so the table does not name this machine.
        first = str(e).split("\n")[0].replace(str(root.resolve().parent) + "/", "")
        return "refused: " + first
    altitude = 3000.0
    speed = 0.5 * 328.58  # Mach 0.5 at 3000 m (ISA speed of sound 328.58 m/s)
    try:
        fixed = "elevator" if ac.has_stabilizer else "stabilizer"
        tr = aerolpv.trim_conventional(ac, speed, altitude, fixed=fixed)
    except aerolpv.Error as e:
        return "loads; trim refused: " + str(e).split("\n")[0]
    if tr.converged and tr.acceptable:
        return f"loads, trims (alpha {tr.alpha_deg:.2f} deg, elevator {tr.elevator_deg:.2f} deg)"
    return "loads; trim " + ("outside the limits" if tr.converged else "not converged") + ": " + tr.message


def main(argv):
    if len(argv) != 3:
        print(__doc__)
        return 2
    root = pathlib.Path(argv[1]).resolve()
    out = {}
    for d in sorted(p for p in root.iterdir() if p.is_dir()):
        xml = d / f"{d.name}.xml"
        if xml.is_file():
            out[d.name] = survey_one(xml, root)
    pathlib.Path(argv[2]).write_text(json.dumps(out, indent=1, sort_keys=True) + "\n")
    trims = sum(v.startswith("loads, trims") for v in out.values())
    loads = sum(v.startswith("loads") for v in out.values())
    print(f"{len(out)} aircraft: {loads} load, {trims} trim at Mach 0.5 and 3000 m, {len(out) - loads} refused")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
