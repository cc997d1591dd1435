#!/usr/bin/python3
# SPDX-License-Identifier: Apache-2.0
"""Fail on any test that cannot fail: a test body without an assertion.

Usage: /usr/bin/python3 scripts/check_test_assertions.py [REPO_ROOT]

Reads
  * every TEST / TEST_F / TEST_P / RC_GTEST_PROP / RC_GTEST_FIXTURE_PROP /
    AEROLPV_PROP body in tests/**/*.cc (the fuzz targets, which are not
    tests, left out), and
  * every test_* function in tests/python/*.py and tests/packaging/*.py,
and fails (exit 1, listing file:line and name) on any body that has none of
  * C++: a GoogleTest or rapidcheck assertion (EXPECT_*, ASSERT_*, FAIL(),
    ADD_FAILURE(), GTEST_FAIL(), RC_ASSERT*, RC_FAIL, RC_SUCCEED_IF...), or a
    call of a helper function (in tests/) whose own body asserts -- followed
    through helpers that call helpers;
  * Python: an `assert`, `pytest.raises` / `pytest.warns` / `pytest.fail`,
    a numpy.testing assert_* call, or a call of a helper (in the same file or
    in conftest.py) that asserts -- again followed through helpers;
  * or a documented reason: a comment "no assertion: <why>" in the body or
    on the lines just above the test.

It also fails on a test that writes to a fixed temporary path
(`temp_directory_path() / "name"` in C++ outside tests/test_utilities/
temp_dir.h and the two mkdtemp helpers; "/tmp/..." string literals in
Python): tests use a unique directory removed in every case (TempDir,
tmp_path).

Before reading the repository it checks itself on a small tree of known good
and bad tests (it must report exactly the bad ones), so that it can fail.

Exit status: 0 (prints how many tests it read), 1 with the offenders.
"""
import ast
import re
import sys
from pathlib import Path

CPP_ASSERT = re.compile(
    r"\b(EXPECT_\w+|ASSERT_\w+|FAIL|ADD_FAILURE|ADD_FAILURE_AT|GTEST_FAIL|GTEST_FAIL_AT|SUCCEED_IF_NEVER|"
    r"RC_ASSERT\w*|RC_FAIL|RC_SUCCEED_IF|RC_DISCARD_IF|EXPECT_THAT|ASSERT_THAT)\s*\(")
CPP_TEST = re.compile(r"^[ \t]*(TEST|TEST_F|TEST_P|RC_GTEST_PROP|RC_GTEST_FIXTURE_PROP|AEROLPV_PROP)\s*\(\s*(\w+)\s*,\s*(\w+)", re.M)
# A function or lambda definition: name(...) [const] [noexcept] [override] [-> T] {
CPP_FUNC = re.compile(r"\b(\w+)\s*\(([^;{}()]|\([^;{}()]*\)|\{\})*\)\s*(const\s*)?(noexcept\s*)?(override\s*)?"
                      r"(->\s*[\w:<>, ]+\s*)?\{")
CPP_LAMBDA = re.compile(r"\b(?:auto|const auto|std::function<[^>]*>)\s+(\w+)\s*=\s*\[[^\]]*\]\s*\([^)]*\)"
                        r"\s*(?:mutable\s*)?(?:->\s*[\w:<>, ]+\s*)?\{")
REASON = re.compile(r"no assertion:\s*\S", re.I)
KEYWORDS = {"if", "for", "while", "switch", "catch", "return", "sizeof", "decltype", "static_assert", "TEST",
            "TEST_F", "TEST_P", "RC_GTEST_PROP", "RC_GTEST_FIXTURE_PROP", "AEROLPV_PROP"}


def strip_cpp(text):
    """Comments and string/char literals blanked (same length, newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            if m:
                end = text.find(")" + m.group(1) + '"', i)
                j = n if end < 0 else end + len(m.group(1)) + 2
                out.append('"' + re.sub(r"[^\n]", " ", text[i + 1:j - 1]) + '"')
                i = j
            else:
                out.append(c)
                i += 1
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator 1'000
                out.append(c)
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            out.append(c + " " * (j - i - 2) + c if j - i >= 2 else text[i:j])
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


def brace_body(code, open_at):
    """The text between the brace at open_at and its match."""
    depth = 0
    for j in range(open_at, len(code)):
        if code[j] == "{":
            depth += 1
        elif code[j] == "}":
            depth -= 1
            if depth == 0:
                return code[open_at + 1:j]
    return code[open_at + 1:]


def cpp_definitions(text):
    """name -> bodies of the functions and lambdas defined in one file."""
    bodies = {}
    code = strip_cpp(text)
    for rx in (CPP_FUNC, CPP_LAMBDA):
        for m in rx.finditer(code):
            name = m.group(1)
            if name not in KEYWORDS:
                bodies.setdefault(name, []).append(brace_body(code, m.end() - 1))
    return bodies


def included_headers(path, text, tests_dir, files):
    """The test headers `path` includes, directly or through other test
    headers (#include "..." resolved against the file's folder and tests/)."""
    seen, todo = [], [(path, text)]
    while todo:
        p, t = todo.pop()
        for inc in re.findall(r'^\s*#\s*include\s+"([^"]+)"', t, re.M):
            for cand in (p.parent / inc, tests_dir / inc):
                cand = cand.resolve()
                if cand in files and cand not in seen and cand != path:
                    seen.append(cand)
                    todo.append((cand, files[cand]))
                    break
    return seen


def cpp_helpers(path, files, tests_dir, definitions):
    """Names of the functions/lambdas visible in `path` (defined there or in
    the test headers it includes) whose bodies assert, directly or through
    other such helpers. Resolved per file, so that a `run` that asserts in
    one file does not vouch for a `run` that does not in another."""
    bodies = {}
    for f in [path] + included_headers(path, files[path], tests_dir, files):
        for name, bs in definitions[f].items():
            bodies.setdefault(name, []).extend(bs)
    asserting = {n for n, bs in bodies.items() if any(CPP_ASSERT.search(b) for b in bs)}
    changed = True
    while changed:
        changed = False
        for n, bs in bodies.items():
            if n in asserting:
                continue
            if any(calls_any(b, asserting) for b in bs):
                asserting.add(n)
                changed = True
    return asserting


def calls_any(body, names):
    return any(name in names for name in re.findall(r"\b(\w+)\s*[(<{]", body))


def comment_block_above(lines, line):
    """The // comment lines directly above 1-based `line` (no blank line between)."""
    out = []
    i = line - 2
    while i >= 0 and lines[i].strip().startswith("//"):
        out.append(lines[i])
        i -= 1
    return "\n".join(reversed(out))


def check_cpp(root, problems):
    files = {p.resolve(): p.read_text(errors="replace") for p in sorted((root / "tests").rglob("*"))
             if p.suffix in (".cc", ".h") and "fuzz" not in p.relative_to(root).parts}
    tests_dir = (root / "tests").resolve()
    definitions = {p: cpp_definitions(t) for p, t in files.items()}
    count = 0
    for path, text in files.items():
        code = strip_cpp(text)
        rel = path.relative_to(root.resolve())
        helpers = cpp_helpers(path, files, tests_dir, definitions)
        for m in CPP_TEST.finditer(code):
            brace = code.find("{", m.end())
            if brace < 0:
                continue
            count += 1
            line = code.count("\n", 0, m.start()) + 1
            body = brace_body(code, brace)
            raw_body = text[brace:brace + len(body) + 2]
            above = comment_block_above(text.splitlines(), line)
            if CPP_ASSERT.search(body) or calls_any(body, helpers) or REASON.search(raw_body) or REASON.search(above):
                continue
            problems.append(f"{rel}:{line}: {m.group(2)}.{m.group(3)} has no assertion "
                            "(EXPECT_/ASSERT_/FAIL, an asserting helper, or a 'no assertion: <why>' comment)")
    for path, text in files.items():
        rel = path.relative_to(root.resolve())
        if rel.as_posix() in ("tests/test_utilities/temp_dir.h", "tests/reliability/cli_process.h"):
            continue
        code = strip_cpp(text)
        for m in re.finditer(r"temp_directory_path\(\)", code):
            line = code.count("\n", 0, m.start()) + 1
            problems.append(f"{rel}:{line}: temp_directory_path(): use aerolpv::testing::TempDir "
                            "(tests/test_utilities/temp_dir.h), a unique directory removed in every case")
    return count


PY_ASSERT_CALLS = {"fail", "raises", "warns", "deprecated_call"}


def py_asserts(node, helpers):
    for n in ast.walk(node):
        if isinstance(n, ast.Assert):
            return True
        if isinstance(n, ast.Call):
            f = n.func
            name = f.attr if isinstance(f, ast.Attribute) else f.id if isinstance(f, ast.Name) else None
            if name is None:
                continue
            base = f.value if isinstance(f, ast.Attribute) else None
            base_name = base.id if isinstance(base, ast.Name) else base.attr if isinstance(base, ast.Attribute) else ""
            if name.startswith("assert_") or name.startswith("assert"):
                return True
            if base_name == "pytest" and name in PY_ASSERT_CALLS:
                return True
            if name in helpers:
                return True
    return False


def py_function_defs(tree):
    return [n for n in ast.walk(tree) if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))]


def check_python(root, problems):
    count = 0
    dirs = [root / "tests" / "python", root / "tests" / "packaging"]
    for d in dirs:
        if not d.is_dir():
            continue
        trees = {p: ast.parse(p.read_text(), str(p)) for p in sorted(d.glob("*.py"))}
        for path, tree in trees.items():
            # Helpers visible in this module: its own functions and conftest's.
            defs = {}
            for t in [tree] + [trees[c] for c in trees if c.name == "conftest.py" and c != path]:
                for f in py_function_defs(t):
                    defs.setdefault(f.name, []).append(f)
            helpers = set()
            changed = True
            while changed:
                changed = False
                for name, fs in defs.items():
                    if name not in helpers and any(py_asserts(f, helpers) for f in fs):
                        helpers.add(name)
                        changed = True
            lines = path.read_text().splitlines()
            for f in py_function_defs(tree):
                if not f.name.startswith("test_"):
                    continue
                count += 1
                first = (f.decorator_list[0].lineno if f.decorator_list else f.lineno)
                above = []
                i = first - 2
                while i >= 0 and lines[i].strip().startswith("#"):
                    above.append(lines[i])
                    i -= 1
                src = "\n".join(above + lines[first - 1:f.end_lineno])
                if py_asserts(f, helpers - {f.name}) or REASON.search(src):
                    continue
                problems.append(f"{path.relative_to(root)}:{f.lineno}: {f.name} has no assertion "
                                "(assert, pytest.raises/fail, an asserting helper, or a 'no assertion: <why>' comment)")
        for path in trees:
            for i, line in enumerate(path.read_text().splitlines(), 1):
                if re.search(r"""["']/tmp/""", line):
                    problems.append(f"{path.relative_to(root)}:{i}: a fixed /tmp path: use tmp_path")
    return count


SELF_TEST_CPP = r"""
void helper_that_asserts(int x) { EXPECT_EQ(x, 1); }
void helper_calling_helper() { helper_that_asserts(1); }
void run() { EXPECT_TRUE(true); }
TEST(Good, Direct) { EXPECT_TRUE(true); }
TEST(Good, ThroughHelpers) { helper_calling_helper(); }
// no assertion: a printout, run by hand
TEST(Good, DISABLED_Documented) { print(); }
TEST(Bad, NoAssertion) {
  const char* s = "EXPECT_EQ(1, 1) in a string";  // EXPECT_TRUE(x) in a comment
  (void)s;
}
TEST_F(Fixture, BadToo) { int x = 0; (void)x; }
TEST(Bad, FixedTemp) {
  const auto p = std::filesystem::temp_directory_path() / "fixed";
  EXPECT_TRUE(true);
}
"""
SELF_TEST_CPP_OTHER = r"""
#include "x/helper.h"
void run() {}  // does not assert: a test here calling run() has no assertion
TEST(Other, CallsItsOwnRun) { run(); }
TEST(Other, CallsAHeaderHelper) { header_helper(); }
"""
SELF_TEST_CPP_HEADER = r"""
#pragma once
inline void header_helper() { ASSERT_EQ(1, 1); }
"""
SELF_TEST_PY = '''
import pytest


def _asserts(x):
    assert x


def test_good_direct():
    assert 1


def test_good_helper():
    _asserts(1)


def test_good_raises():
    with pytest.raises(ValueError):
        int("x")


def test_bad():
    x = 1  # assert x in a comment
    print("assert in a string", x)


def test_bad_tmp():
    open("/tmp/fixed", "w")
    assert True
'''


def self_test():
    """The checker on a small tree with known good and bad tests: it must
    report exactly the bad ones (so that the check itself can fail)."""
    import tempfile
    with tempfile.TemporaryDirectory(prefix="aerolpv_check_assertions_") as d:
        root = Path(d)
        (root / "tests" / "x").mkdir(parents=True)
        (root / "tests" / "python").mkdir(parents=True)
        (root / "tests" / "x" / "a_test.cc").write_text(SELF_TEST_CPP)
        (root / "tests" / "x" / "b_test.cc").write_text(SELF_TEST_CPP_OTHER)
        (root / "tests" / "x" / "helper.h").write_text(SELF_TEST_CPP_HEADER)
        (root / "tests" / "python" / "test_a.py").write_text(SELF_TEST_PY)
        problems = []
        n_cpp, n_py = check_cpp(root, problems), check_python(root, problems)
        found = sorted(p.split(": ", 1)[1] for p in problems)
        expected = ["Bad.NoAssertion has no", "Fixture.BadToo has no", "Other.CallsItsOwnRun has no",
                    "a fixed /tmp path", "temp_directory_path()", "test_bad has no"]
        ok = (n_cpp, n_py) == (8, 5) and len(found) == len(expected) and all(
            f.startswith(e) for f, e in zip(found, expected))
        if not ok:
            print(f"check_test_assertions: SELF-TEST FAILED: read {n_cpp} C++ and {n_py} Python tests "
                  f"(expected 8 and 5); reported (expected: {expected}):")
            for p in found:
                print(f"  {p}")
            return False
    print("check_test_assertions: self-test passed (8 C++ and 5 Python cases, the 6 bad ones reported)")
    return True


def main():
    root = Path(sys.argv[1] if len(sys.argv) > 1 else Path(__file__).resolve().parents[1])
    if not self_test():
        return 1
    problems = []
    n_cpp = check_cpp(root, problems)
    n_py = check_python(root, problems)
    for p in problems:
        print(f"check_test_assertions: {p}")
    print(f"check_test_assertions: read {n_cpp} C++ and {n_py} Python tests; {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
