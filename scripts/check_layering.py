#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Checks the line between the generic library and aircraft data: no library
folder other than `aircraft` (include/aerolpv/<folder>/, src/<folder>/)
includes a header of `aerolpv/aircraft/` or names an aircraft's own code (the
Hanke 747 build-up, the data loaders). Those folders (tables, expr, model,
aero, trim, linear, qlpv, lpv, sdp, lti, control, sim, io, pipeline,
analysis, core, atmosphere) see an aircraft only through the generic
interfaces of aero/aero_model.h and model/aircraft.h. Clients (apps/,
python/, studies/, tests/, bench/) may include anything. Comments and string
literals are not checked. Run by ctest (layering).

    /usr/bin/python3 scripts/check_layering.py [SOURCE_DIR]
"""
import pathlib
import re
import sys

DATA_FOLDER = "aircraft"
INCLUDE = re.compile(r'^\s*#\s*include\s+"aerolpv/aircraft/[^"]+"', re.M)
# Identifiers of aircraft-specific code (aircraft/ and aircraft/hanke747/).
NAMES = re.compile(r"\b(Hanke\w*|hanke_\w+|AeroTables|load_b747|load_aircraft|load_jsbsim\w*|"
                   r"JsbsimConfiguration|default_data_dir)\b")
COMMENT_OR_STRING = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"', re.S)


def code_only(text):
    """The text with comments and string literals blanked (line numbers kept)."""
    return COMMENT_OR_STRING.sub(lambda m: "\n" * m.group(0).count("\n") if m.group(0)[0] == "/" else '""', text)


def violations(root):
    out = []
    for base in (root / "include" / "aerolpv", root / "src"):
        if not base.is_dir():
            continue
        for path in sorted(base.rglob("*")):
            if path.suffix not in (".h", ".cc") or not path.is_file():
                continue
            rel = path.relative_to(base).parts
            if len(rel) < 2 or rel[0] == DATA_FOLDER:
                continue
            text = path.read_text(errors="replace")
            where = path.relative_to(root)
            for m in INCLUDE.finditer(text):
                line = text.count("\n", 0, m.start()) + 1
                out.append(f"{where}:{line}: generic folder '{rel[0]}' includes aircraft data code: {m.group(0).strip()}")
            code = code_only(text)
            for m in NAMES.finditer(code):
                line = code.count("\n", 0, m.start()) + 1
                out.append(f"{where}:{line}: generic folder '{rel[0]}' names aircraft-specific code: {m.group(0)}")
    return out


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[1])
    found = violations(root)
    if found:
        print("check_layering: the generic library reaches into aircraft data code:", file=sys.stderr)
        for v in found:
            print("  " + v, file=sys.stderr)
        return 1
    folders = sorted({p.name for b in (root / "include" / "aerolpv", root / "src") if b.is_dir()
                      for p in b.iterdir() if p.is_dir() and p.name != DATA_FOLDER})
    print(f"check_layering: {len(folders)} generic folders include no aircraft data code ({', '.join(folders)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
