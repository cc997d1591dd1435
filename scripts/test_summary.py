#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Skip counts of the last ctest run, C++ (ctest entries) and Python (pytest).

Usage: /usr/bin/python3 scripts/test_summary.py [BUILD_DIR]   (default build)

Reads BUILD_DIR/Testing/ctest-junit.xml, which scripts/test.sh has ctest
write (--output-junit, with the tail of every test's output kept). Prints

  * the ctest entries skipped (a GoogleTest GTEST_SKIP, or exit 77 of the
    Chromium report check), each with the reason its output gives, and the
    disabled ones (DISABLED_ tests, out of the suite);
  * for each pytest entry (python_tests, packaging_*), pytest's own summary
    line ("N passed, M skipped in T s") and its "SKIPPED [..] reason" lines:
    pytest runs as one ctest entry, so its skips do not show in ctest's count;
  * the totals: "skipped: C++ (ctest) X of Y, Python (pytest) Z of W".

.ci/run calls it at the end, also when the tests failed. Exit status 0, or 1
when the JUnit file is missing or unreadable (ctest did not run).
"""
import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

PYTEST_SUMMARY = re.compile(r"^=*\s*((?:\d+ (?:passed|failed|skipped|xfailed|xpassed|errors?|warnings?|deselected)"
                            r"(?:, )?)+) in [\d.]+s.*$", re.M)


def gtest_skip_reason(out):
    # GoogleTest prints "<file>:<line>: Skipped" then the message lines.
    m = re.search(r": Skipped\n(.*?)(?:\n\n|\n\[  SKIPPED \])", out, re.S)
    if m:
        return " ".join(m.group(1).split()) or "(no reason given)"
    m = re.search(r"SKIPPED: (.*)", out)
    return m.group(1).strip() if m else "(no reason in the output)"


def main():
    build = Path(sys.argv[1] if len(sys.argv) > 1 else "build")
    path = build / "Testing" / "ctest-junit.xml"
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        print(f"test_summary: no ctest JUnit file ({path}: {e})")
        return 1
    cases = list(root.iter("testcase"))
    disabled = [c for c in cases if c.get("status") == "disabled"]
    skipped = [c for c in cases if c.find("skipped") is not None and c not in disabled]
    py_total = py_skipped = 0
    print(f"test_summary: ctest ran {len(cases)} entries ({path})")
    for c in skipped:
        out = (c.findtext("system-out") or "")
        print(f"  SKIPPED (ctest) {c.get('name')}: {gtest_skip_reason(out)}")
    for c in disabled:
        print(f"  DISABLED (ctest) {c.get('name')}: out of the suite, run by hand (see its comment)")
    for c in cases:
        name = c.get("name")
        out = c.findtext("system-out") or ""
        if name != "python_tests" and not name.startswith("packaging_"):
            continue
        lines = PYTEST_SUMMARY.findall(out)
        if not lines:
            print(f"  pytest {name}: no summary line in its output")
            continue
        line = lines[-1]
        print(f"  pytest {name}: {line}")
        for reason in re.findall(r"^SKIPPED \[\d+\] (.*)$", out, re.M):
            print(f"    SKIPPED (pytest) {reason}")
        for reason in re.findall(r"^XFAIL (.*)$", out, re.M):
            print(f"    XFAIL (pytest, a known failure) {reason}")
        counts = {k: int(n) for n, k in re.findall(r"(\d+) (\w+)", line)}
        py_skipped += counts.get("skipped", 0)
        py_total += sum(v for k, v in counts.items() if not k.startswith("warning") and k != "deselected")
    print(f"test_summary: skipped: C++ (ctest) {len(skipped)} of {len(cases)} entries "
          f"(and {len(disabled)} disabled), Python (pytest) {py_skipped} of {py_total} tests")
    return 0


if __name__ == "__main__":
    sys.exit(main())
