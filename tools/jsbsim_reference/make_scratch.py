#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Make the scratch JSBSim aircraft the reference driver runs (issue 23).

For each aircraft of data/jsbsim/ this writes OUT/aircraft/NAME/NAME.xml
(plus its Engines/ files, copied) in which the reasons JSBSim and a
longitudinal rigid-body model differ are removed:

* <flight_control> is replaced by a pass-through pitch channel:
  fcs/elevator-cmd-norm + fcs/pitch-trim-cmd-norm, clipped to [-1, 1], feeds a
  copy of the aircraft's own <aerosurface_scale> whose output is
  fcs/elevator-pos-rad (same range, gain and domain, so the position is a
  known static function of the command). No lags, actuators, kinematic
  rate limits, SAS, PID or schedules. All other surfaces stay at JSBSim's
  default 0 (aileron, rudder, flaps, speedbrake, spoilers); the gear position
  is set to 0 (up) by the driver.
* Properties the aerodynamics read that only the removed channels created
  are declared with a fixed value (listed in FIXED below, e.g. the F-16's
  leading-edge flap fcs/lef-pos-rad = 0).
* <system> and <autopilot> elements are removed, and so are the top-level
  <input> and <output> elements (the 737 opens TCP/UDP input sockets on
  ports 5137 and 5139, the F-16 writes f16_datalog.csv): the reference runs
  use no network and write only the driver's own files.
* A <planet> element replaces the rotating WGS84 Earth by a non-rotating
  sphere 1000 times Earth's radius whose GM gives the standard gravity
  32.174049 ft/s^2 at its surface (the driver also selects the standard,
  J2-free, gravity model).

The aircraft files in data/jsbsim stay unmodified; the scratch copies are
not committed (they are derived from GPL/LGPL data files).

Usage: make_scratch.py DATA_JSBSIM_DIR OUT_DIR [NAME ...]
"""

from __future__ import annotations

import copy
import os
import shutil
import sys
import xml.etree.ElementTree as ET

G0_FTPS2 = 9.80665 / 0.3048          # JSBSim's gAccelReference
EARTH_A_FT = 20925646.32546           # WGS84 semimajor axis (JSBSim default)
RADIUS_FT = 1000.0 * EARTH_A_FT
GM_FT3PS2 = G0_FTPS2 * RADIUS_FT ** 2

# Properties created by the removed channels that the aerodynamics read,
# with the value they are fixed at (clean configuration, neutral lateral).
FIXED = {
    "f16": {
        "fcs/lef-pos-rad": 0.0,        # leading-edge flap (scheduled on alpha in the real FCS)
        "fcs/flaperon-mix-rad": 0.0,   # trailing-edge flaperons (flaps 0, aileron 0)
        "fcs/aileron-pos-rad": 0.0,    # aileron (lateral, 0 in the longitudinal runs)
    },
}

# FGFCS's own surface/configuration properties (models/FGFCS.cpp): they exist
# without any channel, at 0 unless set (gear: 1 until the driver sets 0).
FCS_BUILTIN = {
    f"fcs/{s}-pos-{u}" for s in ("elevator", "left-aileron", "right-aileron", "rudder",
                                 "speedbrake", "spoiler", "flap")
    for u in ("rad", "deg", "norm")
} | {"fcs/mag-elevator-pos-rad", "fcs/mag-left-aileron-pos-rad",
     "fcs/mag-right-aileron-pos-rad", "fcs/mag-rudder-pos-rad",
     "fcs/mag-speedbrake-pos-rad", "fcs/mag-spoiler-pos-rad",
     "gear/gear-pos-norm", "gear/gear-cmd-norm"}


def check_aero_inputs(name: str, root: ET.Element) -> None:
    """Every fcs/ or systems/ property the aerodynamics read must be an
    FGFCS built-in or fixed in FIXED (else the removed channels made it)."""
    aero = root.find("aerodynamics")
    missing = set()
    for el in aero.iter():
        if el.tag in ("property", "p", "independentVar") and el.text:
            prop = el.text.strip().lstrip("-")
            if prop.startswith(("fcs/", "systems/")) and prop not in FCS_BUILTIN \
                    and prop not in FIXED.get(name, {}):
                missing.add(prop)
    if missing:
        raise SystemExit(f"{name}: aerodynamics read {sorted(missing)}, made by the removed "
                         "channels: add them to FIXED with the value they are held at")


def elevator_scale(fcs: ET.Element) -> ET.Element:
    """The aircraft's own component that writes fcs/elevator-pos-rad."""
    for el in fcs.iter():
        if el.tag != "aerosurface_scale":
            continue
        outs = [o.text.strip() for o in el.findall("output") if o.text]
        if "fcs/elevator-pos-rad" in outs or el.get("name") == "fcs/elevator-pos-rad":
            return el
    raise SystemExit("no aerosurface_scale writes fcs/elevator-pos-rad")


def passthrough_fcs(name: str, fcs: ET.Element) -> ET.Element:
    new = ET.Element("flight_control", {"name": f"reference pass-through ({name})"})
    for prop, val in FIXED.get(name, {}).items():
        p = ET.SubElement(new, "property", {"value": repr(val)})
        p.text = prop
    ch = ET.SubElement(new, "channel", {"name": "Pitch pass-through"})
    summer = ET.SubElement(ch, "summer", {"name": "fcs/ref-pitch-sum"})
    for i in ("fcs/elevator-cmd-norm", "fcs/pitch-trim-cmd-norm"):
        ET.SubElement(summer, "input").text = i
    clip = ET.SubElement(summer, "clipto")
    ET.SubElement(clip, "min").text = "-1"
    ET.SubElement(clip, "max").text = "1"
    scale = copy.deepcopy(elevator_scale(fcs))
    for inp in scale.findall("input"):
        scale.remove(inp)
    inp = ET.Element("input")
    inp.text = "fcs/ref-pitch-sum"
    scale.insert(0, inp)
    if not any((o.text or "").strip() == "fcs/elevator-pos-rad" for o in scale.findall("output")):
        ET.SubElement(scale, "output").text = "fcs/elevator-pos-rad"
    scale.set("name", "fcs/ref-elevator-scale")
    ch.append(scale)
    return new


def planet() -> ET.Element:
    p = ET.Element("planet", {"name": "reference sphere (non-rotating)"})
    for tag, unit, val in (("semimajor_axis", "FT", RADIUS_FT),
                           ("semiminor_axis", "FT", RADIUS_FT),
                           ("rotation_rate", "RAD/SEC", 0.0),
                           ("GM", "FT3/SEC2", GM_FT3PS2)):
        ET.SubElement(p, tag, {"unit": unit}).text = repr(val)
    ET.SubElement(p, "J2").text = "0.0"
    return p


def make(data_dir: str, out_dir: str, name: str) -> None:
    src = os.path.join(data_dir, name)
    dst = os.path.join(out_dir, "aircraft", name)
    os.makedirs(dst, exist_ok=True)
    if os.path.isdir(os.path.join(dst, "Engines")):
        shutil.rmtree(os.path.join(dst, "Engines"))
    shutil.copytree(os.path.join(src, "Engines"), os.path.join(dst, "Engines"))
    tree = ET.parse(os.path.join(src, name + ".xml"))
    root = tree.getroot()
    check_aero_inputs(name, root)
    fcs = root.find("flight_control")
    idx = list(root).index(fcs)
    root.remove(fcs)
    root.insert(idx, passthrough_fcs(name, fcs))
    for tag in ("system", "autopilot", "input", "output"):
        for el in root.findall(tag):
            root.remove(el)
    for el in root.findall("planet"):
        root.remove(el)
    # <planet> must come before <metrics> (FGFDMExec reads it first).
    root.insert(list(root).index(root.find("metrics")), planet())
    tree.write(os.path.join(dst, name + ".xml"), encoding="utf-8", xml_declaration=True)


def main(argv: list[str]) -> int:
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    data_dir, out_dir = argv[0], argv[1]
    names = argv[2:] or sorted(d for d in os.listdir(data_dir)
                               if os.path.isfile(os.path.join(data_dir, d, d + ".xml")))
    for n in names:
        make(data_dir, out_dir, n)
        print(f"{out_dir}/aircraft/{n}/{n}.xml")
    # JSBSim wants engine/ and systems/ folders to exist.
    for d in ("engine", "systems"):
        os.makedirs(os.path.join(out_dir, d), exist_ok=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
