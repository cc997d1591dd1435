#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Check that an `aerolpv reproduce` report opens in a browser with every figure.

Usage:
    /usr/bin/python3 scripts/check_report_html.py OUT_DIR            # an existing report
    /usr/bin/python3 scripts/check_report_html.py --aerolpv BUILD/aerolpv  # run the reproduction first (temp dir)

Opens OUT_DIR/report.html in headless Chromium (Debian's `chromium`, installed
by scripts/setup.sh) with --dump-dom. The report carries a small script that,
on the page's load event, counts the images that loaded (naturalWidth > 0) and
writes the counts into <p id="image-check" data-loaded=... data-total=...>.
The check passes when the page loaded, the counts were written, every image
loaded, and there are as many images as figures in OUT_DIR/results.json (all
eight for a full run), and the two error tables are in the page.

Exit status: 0 pass, 1 fail (with the reason), 2 usage error, 77 skipped
because no Chromium is installed (ctest SKIP_RETURN_CODE) -- except under CI
(the environment variable CI set, to any value), where a missing Chromium is
a failure (1), as for every test that needs a tool.
"""

import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
]


def find_chromium():
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


def dump_dom(chromium, html_path, timeout_s):
    profile = tempfile.mkdtemp(prefix="aerolpv_chromium_")
    try:
        cmd = [chromium, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", "--dump-dom",
               "file://" + os.path.abspath(html_path)]
        done = subprocess.run(cmd, capture_output=True, timeout=timeout_s)
        if done.returncode != 0:
            raise RuntimeError(f"chromium exited with {done.returncode}: "
                               + done.stderr.decode(errors="replace").strip()[-600:])
        return done.stdout.decode(errors="replace")
    finally:
        shutil.rmtree(profile, ignore_errors=True)


def check(out_dir, chromium, timeout_s):
    html = os.path.join(out_dir, "report.html")
    if not os.path.exists(html):
        return f"{html} does not exist"
    with open(os.path.join(out_dir, "results.json")) as f:
        expected = len(json.load(f)["figures"])
    dom = dump_dom(chromium, html, timeout_s)
    m = re.search(r'<p\b[^>]*\bid="image-check"[^>]*>', dom)
    if not m:
        return "the page has no image-check element (not an aerolpv report?)"
    tag = m.group(0)
    attrs = dict(re.findall(r'(data-[a-z]+)="([^"]*)"', tag))
    if attrs.get("data-state") != "done":
        return f"the load handler did not run (element: {tag})"
    loaded, total = int(attrs.get("data-loaded", "-1")), int(attrs.get("data-total", "-1"))
    print(f"check_report_html: {loaded} of {total} images loaded; {expected} figures expected")
    if total != expected:
        return f"the page has {total} images, results.json lists {expected} figures"
    if total == 0:
        return "the report has no figures"
    if loaded != total:
        return f"only {loaded} of {total} images loaded"
    for needle in ("Table 3", "Table 4", "<table"):
        if needle not in dom:
            return f"'{needle}' is missing from the page"
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out_dir", nargs="?", help="a reproduce output directory")
    ap.add_argument("--aerolpv", help="run `AEROLPV reproduce --out TMP` first and check TMP")
    ap.add_argument("--keep", action="store_true", help="keep the temporary output directory")
    ap.add_argument("--timeout", type=float, default=180.0, help="seconds for Chromium")
    args = ap.parse_args()
    if bool(args.out_dir) == bool(args.aerolpv):
        ap.error("give either OUT_DIR or --aerolpv PATH")
    chromium = find_chromium()
    if chromium is None:
        # The tests' one rule for skips: under CI (CI set, to any value) a
        # missing tool is a failure; elsewhere a skip that says why.
        if os.environ.get("CI") is not None:
            print("check_report_html: FAILED: no chromium on PATH, and CI "
                  f"(CI={os.environ['CI']!r}) must run this check (scripts/setup.sh installs Debian's chromium)")
            return 1
        print("check_report_html: SKIPPED: no chromium on PATH (scripts/setup.sh installs Debian's chromium)")
        return 77
    tmp = None
    out_dir = args.out_dir
    try:
        if args.aerolpv:
            tmp = tempfile.mkdtemp(prefix="aerolpv_report_check_")
            out_dir = os.path.join(tmp, "paper")
            run = subprocess.run([args.aerolpv, "reproduce", "--out", out_dir], capture_output=True, timeout=1800)
            if run.returncode != 0:
                print("check_report_html: FAILED: aerolpv reproduce exited with "
                      f"{run.returncode}: {run.stderr.decode(errors='replace')[-800:]}")
                return 1
        problem = check(out_dir, chromium, args.timeout)
    except (OSError, subprocess.SubprocessError, RuntimeError, ValueError, KeyError) as e:
        problem = f"{type(e).__name__}: {e}"
    finally:
        if tmp and not args.keep:
            shutil.rmtree(tmp, ignore_errors=True)
        elif tmp:
            print(f"check_report_html: kept {out_dir}")
    if problem:
        print(f"check_report_html: FAILED: {problem}")
        return 1
    print(f"check_report_html: OK: {os.path.join(out_dir, 'report.html')}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
