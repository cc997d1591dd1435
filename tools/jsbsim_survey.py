#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Grammar survey of JSBSim aircraft definitions (issue 23, section 3).

Walks every aircraft folder of a JSBSim ``aircraft/`` directory and tabulates
what the aerolpv loader must understand:

* the element names used inside ``<aerodynamics>`` (the function grammar),
  with the number of aircraft using each, and table shapes/lookups;
* every property referenced inside ``<aerodynamics>`` and where it comes from
  (defined by the aerodynamics itself, by a ``<system>``/``<flight_control>``/
  ``<autopilot>`` channel of the aircraft, or a JSBSim built-in);
* the axis names and frames;
* the engine and thruster types;
* the ``unit`` attributes used in ``<metrics>`` and ``<mass_balance>``.

Usage::

    tools/jsbsim_survey.py AIRCRAFT_DIR [--engine-dir DIR] [--systems-dir DIR]
                           [--markdown OUT.md] [--json OUT.json]
                           [--commit HASH] [--extra-column NAME=FILE.json]

AIRCRAFT_DIR is JSBSim's ``aircraft/`` folder (or any folder laid out the same
way: ``NAME/NAME.xml``).  ``--engine-dir`` and ``--systems-dir`` default to
``AIRCRAFT_DIR/../engine`` and ``AIRCRAFT_DIR/../systems``, where JSBSim looks
after the aircraft's own ``Engines/`` and ``Systems/`` folders.
``--extra-column NAME=FILE.json`` adds a column to the per-aircraft table
whose cells come from a JSON object {aircraft file stem: text} (meant for the
loader's "loads/trims in aerolpv" results).

Only the Python standard library is used.
"""

from __future__ import annotations

import argparse
import collections
import json
import os
import re
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

# JSBSim function operations (math/FGFunction.cpp at the surveyed snapshot).
FUNCTION_OPS = {
    "property", "p", "value", "v", "pi", "table", "t", "product", "sum", "avg",
    "difference", "min", "max", "and", "or", "quotient", "pow", "toradians",
    "todegrees", "sqrt", "log2", "ln", "log10", "sign", "exp", "abs", "sin",
    "cos", "tan", "asin", "acos", "atan", "floor", "ceil", "fmod",
    "roundmultiple", "atan2", "mod", "fraction", "integer", "lt", "le", "gt",
    "ge", "eq", "nq", "not", "ifthen", "random", "urandom", "switch",
    "interpolate1d", "rotation_alpha_local", "rotation_beta_local",
    "rotation_gamma_local", "rotation_bf_to_wf", "rotation_wf_to_bf",
}
# The grammar the aerolpv loader plans to support first (issue 23, item 1).
COMMON_OPS = {
    "function", "property", "p", "value", "v", "product", "sum", "difference",
    "quotient", "pow", "abs", "sin", "cos", "tan", "atan", "atan2", "exp",
    "min", "max", "table", "independentVar", "tableData", "description",
    "axis", "documentation", "aerodynamics", "toradians", "todegrees", "sqrt",
}
# Properties JSBSim itself provides (prefix match), as opposed to ones an
# aircraft's own channels compute.
BUILTIN_PREFIXES = (
    "aero/qbar", "aero/alpha", "aero/beta", "aero/mag-beta", "aero/bi2vel",
    "aero/ci2vel", "aero/h_b-", "aero/cl-squared", "aero/alphaw",
    "aero/stall-hyst-norm", "aero/qbarUW", "aero/qbarUV", "aero/Re",
    "aero/function/kCLge", "velocities/", "atmosphere/", "metrics/",
    "position/", "attitude/", "accelerations/", "inertia/", "gear/",
    "propulsion/", "simulation/", "forces/", "moments/", "flight-path/",
    "systems/stall-warn-norm", "ic/", "fcs/elevator-pos", "fcs/left-aileron-pos",
    "fcs/right-aileron-pos", "fcs/aileron-pos", "fcs/rudder-pos", "fcs/flap-pos",
    "fcs/speedbrake-pos", "fcs/spoiler-pos", "fcs/mag-elevator-pos",
    "fcs/mag-aileron-pos", "fcs/mag-rudder-pos", "fcs/mag-speedbrake-pos",
    "fcs/mag-spoiler-pos", "fcs/elevator-cmd-norm", "fcs/aileron-cmd-norm",
    "fcs/rudder-cmd-norm", "fcs/flap-cmd-norm", "fcs/speedbrake-cmd-norm",
    "fcs/spoiler-cmd-norm", "fcs/pitch-trim-cmd-norm", "fcs/roll-trim-cmd-norm",
    "fcs/yaw-trim-cmd-norm", "fcs/throttle-", "fcs/mixture-", "fcs/steer-",
    "fcs/left-brake", "fcs/right-brake", "fcs/center-brake",
)
SURFACE_POS_RE = re.compile(
    r"^fcs/(mag-)?(elevator|left-aileron|right-aileron|aileron|rudder|flap|"
    r"speedbrake|spoiler)-pos-(rad|deg|norm)$|^gear/gear-pos-norm$")


def is_builtin(prop: str) -> bool:
    return prop.startswith(BUILTIN_PREFIXES)


def mk_property_name(name: str) -> str:
    """JSBSim's FGPropertyManager::mkPropertyName(name, lowercase=true)."""
    out = []
    for ch in name:
        if ch.isupper():
            out.append(ch.lower())
        elif ch.isspace():
            out.append("-")
        else:
            out.append(ch)
    return "".join(out)


def clean_prop(text: str) -> str:
    t = (text or "").strip()
    if t.startswith("-"):
        t = t[1:]
    # Indexed properties such as propulsion/engine[0]/thrust-lbs stay as is.
    return t


def find_file(name: str, dirs: list[str]) -> str | None:
    cands = [name] if name.endswith(".xml") else [name + ".xml", name]
    for d in dirs:
        for c in cands:
            p = os.path.join(d, c)
            if os.path.isfile(p):
                return p
    return None


def parse(path: str) -> ET.Element | None:
    try:
        return ET.parse(path).getroot()
    except (ET.ParseError, OSError):
        return None


@dataclass
class Aircraft:
    name: str           # file stem
    folder: str
    path: str
    parse_error: str = ""
    aero_tags: collections.Counter = field(default_factory=collections.Counter)
    aero_props: collections.Counter = field(default_factory=collections.Counter)
    aero_defined: set = field(default_factory=set)
    axes: list = field(default_factory=list)
    table_kinds: collections.Counter = field(default_factory=collections.Counter)
    lookups: collections.Counter = field(default_factory=collections.Counter)
    engines: list = field(default_factory=list)      # (file, kind, detail)
    thrusters: list = field(default_factory=list)    # (file, kind)
    units: collections.Counter = field(default_factory=collections.Counter)
    system_defined: dict = field(default_factory=dict)  # prop -> channel file
    aero_from_systems: set = field(default_factory=set)
    aero_unresolved: set = field(default_factory=set)
    missing_files: list = field(default_factory=list)
    has_fcs: bool = False
    n_systems: int = 0
    aero_file: str = ""

    @property
    def unusual(self) -> list[str]:
        return sorted(t for t in self.aero_tags if t not in COMMON_OPS)


def section(root: ET.Element, tag: str, ac_dir: str, ac: Aircraft,
            extra_dirs: list[str]) -> list[ET.Element]:
    """The <tag> sections of an aircraft, following file= includes."""
    out = []
    for el in root.findall(tag):
        f = el.get("file")
        if f and len(el) == 0:
            p = find_file(f, [ac_dir] + extra_dirs)
            if p is None:
                ac.missing_files.append(f"{tag}:{f}")
                continue
            sub = parse(p)
            if sub is not None:
                out.append(sub)
                if tag == "aerodynamics":
                    ac.aero_file = os.path.relpath(p, ac_dir)
        else:
            out.append(el)
    return out


def survey_aero(aero: ET.Element, ac: Aircraft) -> None:
    for el in aero.iter():
        tag = el.tag
        if not isinstance(tag, str):
            continue
        ac.aero_tags[tag] += 1
        if tag == "function" and el.get("name"):
            ac.aero_defined.add(el.get("name").strip())
        if tag in ("property", "p", "independentVar"):
            p = clean_prop(el.text)
            if p:
                ac.aero_props[p] += 1
        if tag == "independentVar":
            ac.lookups[el.get("lookup", "(none)")] += 1
        if tag in ("table", "t"):
            n_iv = len(el.findall("independentVar"))
            bps = el.findall("tableData")
            has_bp = any(td.get("breakPoint") is not None for td in bps)
            kind = f"{n_iv}-D" + (" breakPoint" if has_bp else "")
            if el.get("name"):
                kind += " (named)"
            ac.table_kinds[kind] += 1
        if tag == "axis":
            ac.axes.append((el.get("name", "?"), el.get("frame", "")))
    for el in aero.iter():
        if el.tag in ("alphalimits", "hysteresis_limits"):
            ac.units[f"aerodynamics/{el.tag}:{el.get('unit', '-')}"] += 1


def survey_systems(elems: list[ET.Element], ac: Aircraft, label: str) -> None:
    for sysroot in elems:
        ac.n_systems += 1
        src = sysroot.get("name", label)
        for el in sysroot.iter():
            if not isinstance(el.tag, str):
                continue
            if el.tag == "channel" or el.tag == "documentation":
                continue
            parent_is_component = el.tag not in (
                "property", "function", "output", "channel", "system",
                "flight_control", "autopilot")
            name = el.get("name")
            if el.tag == "output" and el.text:
                ac.system_defined.setdefault(el.text.strip(), src)
            if name and (parent_is_component or el.tag == "function"):
                prop = name.strip()
                if "/" not in prop and el.tag != "function":
                    prop = "fcs/" + mk_property_name(prop)
                ac.system_defined.setdefault(prop, src)
        for el in sysroot.findall("property"):
            if el.text and el.text.strip():
                ac.system_defined.setdefault(el.text.strip(), src + " (declared)")


def classify_engine(root: ET.Element) -> tuple[str, str]:
    tag = root.tag
    detail = []
    if tag == "turbine_engine":
        aug = (root.findtext("augmented") or "0").strip()
        inj = (root.findtext("injected") or "0").strip()
        funcs = sorted({f.get("name", "") for f in root.findall("function")})
        tables = [f for f in funcs if f]
        detail.append("augmented" if aug not in ("0", "") else "no augmentation")
        if inj not in ("0", ""):
            detail.append("injected")
        detail.append("+".join(tables) if tables else "no thrust tables")
    return tag.replace("_engine", ""), "; ".join(detail)


def survey_propulsion(prop: ET.Element, ac: Aircraft, ac_dir: str,
                      engine_dir: str) -> None:
    eng_dirs = [os.path.join(ac_dir, d) for d in
                ("Engines", "engines", "Engine", "engine")] + [ac_dir, engine_dir]
    for eng in prop.findall("engine"):
        f = eng.get("file", "")
        p = find_file(f, eng_dirs)
        if p is None:
            ac.missing_files.append(f"engine:{f}")
            ac.engines.append((f, "missing", ""))
        else:
            r = parse(p)
            kind, detail = classify_engine(r) if r is not None else ("unparsable", "")
            ac.engines.append((f, kind, detail))
        for th in eng.findall("thruster"):
            tf = th.get("file", "")
            tp = find_file(tf, eng_dirs)
            if tp is None:
                ac.missing_files.append(f"thruster:{tf}")
                ac.thrusters.append((tf, "missing"))
            else:
                r = parse(tp)
                ac.thrusters.append((tf, r.tag if r is not None else "unparsable"))


def survey_units(elems: list[ET.Element], ac: Aircraft, label: str) -> None:
    for s in elems:
        for el in s.iter():
            u = el.get("unit")
            if u is not None:
                ac.units[f"{label}/{el.tag}:{u}"] += 1


def survey_aircraft(path: str, engine_dir: str, systems_dir: str) -> Aircraft:
    ac_dir = os.path.dirname(path)
    ac = Aircraft(name=os.path.splitext(os.path.basename(path))[0],
                  folder=os.path.basename(ac_dir), path=path)
    root = parse(path)
    if root is None:
        ac.parse_error = "XML parse error"
        return ac
    sys_dirs = [os.path.join(ac_dir, "Systems"), systems_dir]
    for aero in section(root, "aerodynamics", ac_dir, ac, []):
        survey_aero(aero, ac)
    survey_units(section(root, "metrics", ac_dir, ac, []), ac, "metrics")
    survey_units(section(root, "mass_balance", ac_dir, ac, []), ac, "mass_balance")
    for p in section(root, "propulsion", ac_dir, ac, []):
        survey_propulsion(p, ac, ac_dir, engine_dir)
        for tank in p.findall("tank"):
            for el in tank.iter():
                if el.get("unit") is not None:
                    ac.units[f"propulsion/tank/{el.tag}:{el.get('unit')}"] += 1
    fcs = section(root, "flight_control", ac_dir, ac, sys_dirs)
    ac.has_fcs = bool(fcs)
    survey_systems(fcs, ac, "flight_control")
    survey_systems(section(root, "system", ac_dir, ac, sys_dirs), ac, "system")
    survey_systems(section(root, "autopilot", ac_dir, ac, sys_dirs), ac, "autopilot")
    for prop in ac.aero_props:
        if prop in ac.aero_defined:
            continue
        if prop in ac.system_defined and not SURFACE_POS_RE.match(prop):
            ac.aero_from_systems.add(prop)
        elif not is_builtin(prop) and prop not in ac.system_defined:
            ac.aero_unresolved.add(prop)
    return ac


def find_aircraft(aircraft_dir: str) -> list[str]:
    paths = []
    for d in sorted(os.listdir(aircraft_dir)):
        full = os.path.join(aircraft_dir, d)
        if not os.path.isdir(full):
            continue
        for f in sorted(os.listdir(full)):
            if not f.endswith(".xml"):
                continue
            p = os.path.join(full, f)
            try:
                for _, el in ET.iterparse(p, events=("start",)):
                    if el.tag == "fdm_config":
                        paths.append(p)
                    break
            except ET.ParseError:
                if f == d + ".xml":
                    paths.append(p)
    return paths


def md_escape(s: str) -> str:
    return s.replace("|", "\\|")


def engine_summary(ac: Aircraft) -> str:
    c = collections.Counter((f, k, d) for f, k, d in ac.engines)
    parts = [f"{n}× {f} ({k}{'; ' + d if d else ''})" for (f, k, d), n in c.items()]
    return "; ".join(parts) if parts else "none"


def thruster_summary(ac: Aircraft) -> str:
    c = collections.Counter(ac.thrusters)
    return ", ".join(f"{n}× {f} ({k})" for (f, k), n in c.items()) or "-"


def write_markdown(acs: list[Aircraft], out, commit: str, src_label: str,
                   extra: dict[str, dict[str, str]]) -> None:
    w = out.write
    n = len(acs)
    w("# JSBSim aircraft grammar survey\n\n")
    w("Generated by `tools/jsbsim_survey.py` (do not edit by hand).\n\n")
    w(f"- JSBSim snapshot: commit `{commit or 'unknown'}`\n")
    w(f"- Aircraft directory: `{src_label}`\n")
    w(f"- Aircraft definitions (files whose root is `<fdm_config>`): {n}\n")
    w("- Regenerate: `tools/jsbsim_survey.py JSBSIM_SRC/aircraft --commit "
      f"{commit or 'HASH'} --label '{src_label}' --markdown docs/jsbsim_survey.md` "
      "(JSBSIM_SRC: a checkout of that commit; engine/ and systems/ beside "
      "aircraft/ are read too)\n\n")
    w("Counts are numbers of aircraft definitions using an item (and, in the "
      "second column where given, the total number of occurrences).\n\n")

    w("## Elements inside `<aerodynamics>`\n\n")
    w("| element | aircraft | occurrences | in planned common grammar |\n|---|---:|---:|---|\n")
    tag_ac = collections.Counter()
    tag_occ = collections.Counter()
    for ac in acs:
        for t, k in ac.aero_tags.items():
            tag_ac[t] += 1
            tag_occ[t] += k
    for t, k in sorted(tag_ac.items(), key=lambda x: (-x[1], x[0])):
        kind = "yes" if t in COMMON_OPS else ("function op" if t in FUNCTION_OPS else "other")
        w(f"| `{t}` | {k} | {tag_occ[t]} | {kind} |\n")

    w("\n## Tables\n\n| table kind | aircraft | tables |\n|---|---:|---:|\n")
    tk_ac, tk_occ = collections.Counter(), collections.Counter()
    for ac in acs:
        for t, k in ac.table_kinds.items():
            tk_ac[t] += 1
            tk_occ[t] += k
    for t in sorted(tk_ac):
        w(f"| {t} | {tk_ac[t]} | {tk_occ[t]} |\n")
    w("\n| `independentVar lookup=` | aircraft | occurrences |\n|---|---:|---:|\n")
    lk_ac, lk_occ = collections.Counter(), collections.Counter()
    for ac in acs:
        for t, k in ac.lookups.items():
            lk_ac[t] += 1
            lk_occ[t] += k
    for t in sorted(lk_ac):
        w(f"| `{t}` | {lk_ac[t]} | {lk_occ[t]} |\n")

    w("\n## Axes\n\n| axis (frame) | aircraft |\n|---|---:|\n")
    ax = collections.Counter()
    for ac in acs:
        for a in set(ac.axes):
            ax[f"{a[0]}" + (f" ({a[1]})" if a[1] else "")] += 1
    for a, k in sorted(ax.items(), key=lambda x: (-x[1], x[0])):
        w(f"| {a} | {k} |\n")
    combos = collections.Counter(
        " ".join(sorted({a[0] for a in ac.axes})) for ac in acs if ac.axes)
    w("\n| axis set | aircraft |\n|---|---:|\n")
    for a, k in sorted(combos.items(), key=lambda x: (-x[1], x[0])):
        w(f"| {a} | {k} |\n")

    w("\n## Propulsion\n\n| engine type | aircraft | engines |\n|---|---:|---:|\n")
    et_ac, et_occ = collections.Counter(), collections.Counter()
    for ac in acs:
        seen = set()
        for f, k, d in ac.engines:
            key = k + (f" ({d.split(';')[0]})" if k == "turbine" else "")
            et_occ[key] += 1
            seen.add(key)
        for key in seen:
            et_ac[key] += 1
    for t in sorted(et_ac):
        w(f"| {t} | {et_ac[t]} | {et_occ[t]} |\n")
    w("\n| thruster type | aircraft | thrusters |\n|---|---:|---:|\n")
    th_ac, th_occ = collections.Counter(), collections.Counter()
    for ac in acs:
        seen = set()
        for f, k in ac.thrusters:
            th_occ[k] += 1
            seen.add(k)
        for k in seen:
            th_ac[k] += 1
    for t in sorted(th_ac):
        w(f"| `{t}` | {th_ac[t]} | {th_occ[t]} |\n")
    w("\n| turbine thrust tables (function names) | aircraft |\n|---|---:|\n")
    tt = collections.Counter()
    for ac in acs:
        for d in {d for f, k, d in ac.engines if k == "turbine"}:
            tt[d.split("; ")[-1]] += 1
    for t, k in sorted(tt.items(), key=lambda x: (-x[1], x[0])):
        w(f"| {t} | {k} |\n")

    w("\n## Unit attributes (metrics, mass_balance, tanks, aero limits)\n\n")
    w("| section/element:unit | aircraft | occurrences |\n|---|---:|---:|\n")
    un_ac, un_occ = collections.Counter(), collections.Counter()
    for ac in acs:
        for t, k in ac.units.items():
            un_ac[t] += 1
            un_occ[t] += k
    for t in sorted(un_ac):
        w(f"| `{t}` | {un_ac[t]} | {un_occ[t]} |\n")

    w("\n## Properties referenced inside `<aerodynamics>`\n\n")
    w("Origin: *aero* = defined by a `<function name=…>` of the aerodynamics "
      "itself (for at least one aircraft); *system* = computed by a "
      "`<flight_control>`/`<system>`/`<autopilot>` channel of the aircraft "
      "(other than the standard surface positions); *built-in* = a JSBSim "
      "model property (prefix list in the script); *unresolved* = none of "
      "these (an input property set by the user/FlightGear, or a typo).\n\n")
    w("| property | aircraft | origin |\n|---|---:|---|\n")
    pr_ac = collections.Counter()
    origin = collections.defaultdict(set)
    for ac in acs:
        for p in ac.aero_props:
            pr_ac[p] += 1
            if p in ac.aero_defined:
                origin[p].add("aero")
            elif p in ac.aero_from_systems:
                origin[p].add("system")
            elif p in ac.aero_unresolved:
                origin[p].add("unresolved")
            elif p in ac.system_defined:
                origin[p].add("system (surface)")
            else:
                origin[p].add("built-in")
    for p, k in sorted(pr_ac.items(), key=lambda x: (-x[1], x[0])):
        w(f"| `{md_escape(p)}` | {k} | {', '.join(sorted(origin[p]))} |\n")

    w("\n## Per aircraft\n\n")
    w("*Surface/configuration positions* (`fcs/*-pos-*`, `gear/gear-pos-norm`) "
      "are not listed as channel outputs even where a channel computes them: "
      "they are the model's inputs and fixed configuration.\n")
    w("*Unusual elements*: elements inside `<aerodynamics>` outside the planned "
      "common grammar. *Aero reads channel outputs*: properties read by the "
      "aerodynamics that the aircraft's own FCS/system channels compute "
      "(other than `fcs/*-pos-*` surface positions).\n\n")
    cols = ["aircraft (file)", "folder", "engines", "thrusters", "axes",
            "channels", "tables (dims: count)", "ground effect (h_b-mac)",
            "unusual elements", "aero reads channel outputs",
            "unresolved aero properties"] + list(extra)
    w("| " + " | ".join(cols) + " |\n|" + "---|" * len(cols) + "\n")
    for ac in acs:
        axes = " ".join(sorted({a[0] + (f"({a[1][0]})" if a[1] else "")
                                for a in ac.axes})) or "-"
        row = [
            f"{ac.name}" + (f" ({ac.parse_error})" if ac.parse_error else ""),
            ac.folder, engine_summary(ac), thruster_summary(ac), axes,
            f"{'flight_control' if ac.has_fcs else 'no flight_control'}; "
            f"{ac.n_systems - (1 if ac.has_fcs else 0)} system/autopilot",
            ", ".join(f"{k}: {v}" for k, v in sorted(ac.table_kinds.items())) or "-",
            "yes" if "aero/h_b-mac-ft" in ac.aero_props else "no",
            ", ".join(f"`{t}`" for t in ac.unusual) or "-",
            ", ".join(f"`{p}`" for p in sorted(ac.aero_from_systems)) or "-",
            ", ".join(f"`{p}`" for p in sorted(ac.aero_unresolved)) or "-",
        ]
        for col in extra.values():
            row.append(col.get(ac.name, ""))
        w("| " + " | ".join(md_escape(c) for c in row) + " |\n")
    missing = [(ac.name, m) for ac in acs for m in ac.missing_files]
    if missing:
        w("\n## Files named but not found\n\n")
        for n_, m in missing:
            w(f"- {n_}: `{m}`\n")


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("aircraft_dir")
    ap.add_argument("--engine-dir")
    ap.add_argument("--systems-dir")
    ap.add_argument("--markdown", help="write the Markdown report here (default stdout)")
    ap.add_argument("--json", help="also write the raw per-aircraft data as JSON")
    ap.add_argument("--commit", default="", help="JSBSim commit to name in the report")
    ap.add_argument("--label", help="directory label printed in the report")
    ap.add_argument("--extra-column", action="append", default=[],
                    metavar="NAME=FILE.json")
    a = ap.parse_args(argv)
    adir = os.path.abspath(a.aircraft_dir)
    engine_dir = a.engine_dir or os.path.join(adir, "..", "engine")
    systems_dir = a.systems_dir or os.path.join(adir, "..", "systems")
    extra = {}
    for spec in a.extra_column:
        name, _, f = spec.partition("=")
        with open(f, encoding="utf-8") as fh:
            extra[name] = json.load(fh)
    acs = [survey_aircraft(p, engine_dir, systems_dir) for p in find_aircraft(adir)]
    label = a.label or a.aircraft_dir
    if a.markdown:
        with open(a.markdown, "w", encoding="utf-8") as fh:
            write_markdown(acs, fh, a.commit, label, extra)
    else:
        write_markdown(acs, sys.stdout, a.commit, label, extra)
    if a.json:
        data = {}
        for ac in acs:
            data[ac.name] = {
                "folder": ac.folder,
                "aero_tags": dict(ac.aero_tags),
                "aero_properties": dict(ac.aero_props),
                "axes": ac.axes,
                "engines": ac.engines,
                "thrusters": ac.thrusters,
                "units": dict(ac.units),
                "aero_reads_channel_outputs": sorted(ac.aero_from_systems),
                "aero_unresolved": sorted(ac.aero_unresolved),
                "unusual_elements": ac.unusual,
                "missing_files": ac.missing_files,
            }
        with open(a.json, "w", encoding="utf-8") as fh:
            json.dump(data, fh, indent=1, sort_keys=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
