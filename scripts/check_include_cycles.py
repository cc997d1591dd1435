#!/usr/bin/env python3
# SPDX-License-Identifier: Apache-2.0
"""Checks that no two folders of the library include each other, directly or
through others: builds the folder graph from `#include "aerolpv/<folder>/..."`
in include/aerolpv/<folder>/ and src/<folder>/, and from
`#include "<study>/..."` for the studies (studies/<study>/, each its own node
`studies/<study>`: a study may include any library folder and other studies,
but no library folder may include a study), and fails listing the edges of
every cycle. Run by ctest (include_cycles).

    /usr/bin/python3 scripts/check_include_cycles.py [SOURCE_DIR]
"""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"aerolpv/([a-z_]+)/[^"]+"', re.M)
# `#include "<folder>/<file>"`: a study's header (matched against the study names).
LOCAL_INCLUDE = re.compile(r'^\s*#\s*include\s+"([A-Za-z0-9_]+)/[^"]+"', re.M)


def study_names(root):
    base = root / "studies"
    return sorted(p.name for p in base.iterdir() if p.is_dir()) if base.is_dir() else []


def included_studies(text, studies):
    return ["studies/" + t for t in LOCAL_INCLUDE.findall(text) if t in studies]


def folder_graph(root):
    edges = {}
    studies = study_names(root)
    for base, kind in ((root / "include" / "aerolpv", "include"), (root / "src", "src")):
        if not base.is_dir():
            continue
        for path in base.rglob("*"):
            if path.suffix not in (".h", ".cc") or not path.is_file():
                continue
            rel = path.relative_to(base).parts
            if len(rel) < 2:
                continue
            folder = rel[0]
            text = path.read_text(errors="replace")
            for target in INCLUDE.findall(text) + included_studies(text, studies):
                if target != folder:
                    edges.setdefault(folder, {}).setdefault(target, set()).add(str(path.relative_to(root)))
    for study in studies:
        folder = "studies/" + study
        for path in (root / "studies" / study).rglob("*"):
            if path.suffix in (".h", ".cc") and path.is_file():
                text = path.read_text(errors="replace")
                for target in INCLUDE.findall(text) + included_studies(text, studies):
                    if target != folder:
                        edges.setdefault(folder, {}).setdefault(target, set()).add(str(path.relative_to(root)))
    return edges


def cycles(edges):
    """Strongly connected components with more than one folder (Tarjan)."""
    index, low, stack, on, out, counter = {}, {}, [], set(), [], [0]
    nodes = set(edges) | {t for e in edges.values() for t in e}

    def visit(v):
        index[v] = low[v] = counter[0]
        counter[0] += 1
        stack.append(v)
        on.add(v)
        for w in edges.get(v, {}):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in sorted(nodes):
        if v not in index:
            visit(v)
    return out


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[1])
    edges = folder_graph(root)
    found = cycles(edges)
    library_to_study = sorted(
        f"  {a} -> {b}: {f}" for a, e in edges.items() if not a.startswith("studies/")
        for b, files in e.items() if b.startswith("studies/") for f in files)
    if library_to_study:
        print("check_include_cycles: a library folder includes a study:\n" + "\n".join(library_to_study),
              file=sys.stderr)
        return 1
    if not found:
        print(f"check_include_cycles: no cycles among {len(set(edges) | {t for e in edges.values() for t in e})} folders")
        return 0
    for comp in found:
        print("check_include_cycles: these folders include each other: " + ", ".join(comp), file=sys.stderr)
        for a in comp:
            for b in comp:
                for f in sorted(edges.get(a, {}).get(b, ())):
                    print(f"  {a} -> {b}: {f}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
