# SPDX-License-Identifier: Apache-2.0
"""The MATLAB-side client, checked in GNU Octave with its control package:
each exported model (`jacobian-grid`, `state`, `function`) loads, `ss` objects
built at a few nodes have the eigenvalues aerolpv computes (`aerolpv
linearize` at the Jacobian nodes, `aerolpv.analyze_modes` or LAPACK of the
exported A elsewhere) to 1e-10,
and the LPVTools snippet of docs/export.md runs with stand-ins for LPVTools'
`rgrid`, `pmat` and `pss` (those three need MATLAB).

scripts/setup.sh installs octave and octave-control. Without them these tests
skip on a developer's machine, and fail under CI (CI set to any value;
conftest.missing_tool)."""
import json
import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

import aerolpv
from conftest import missing_tool

DOCS = Path(__file__).resolve().parents[2] / "docs"
MODELS = ["jacobian-grid", "state", "function"]


def _missing(what):
    missing_tool(what, f"scripts/setup.sh installs {what}")


@pytest.fixture(scope="module")
def octave():
    """Runs an Octave script; returns its stdout (the test fails on an error)."""
    if shutil.which("octave") is None:
        _missing("octave")

    def run(script):
        out = subprocess.run(["octave", "--no-gui", "--quiet", "--norc", "--eval", script],
                             capture_output=True, text=True, timeout=300)
        assert out.returncode == 0, out.stderr + out.stdout
        return out.stdout

    if "control-loaded" not in run("try, pkg load control; disp('control-loaded'); catch, disp('no'); end"):
        _missing("octave-control")
    return run


def test_octave_loads_the_mat_file(exports, octave, tmp_path):
    e = exports["function"]
    path = tmp_path / "function.mat"
    e.write(str(path))
    na, nv, nh = e.shape
    out = octave(f"""
S = load('{path}');
assert(isequal(size(S.A), [5 5 {na} {nv} {nh}]));
assert(isequal(size(S.B), [5 3 {na} {nv} {nh}]));
assert(islogical(S.mask) && isequal(size(S.mask), [{na} {nv} {nh}]));
assert(iscellstr(S.state_names) && strcmp(S.state_names{{2}}, 'q'));
assert(strcmp(S.model, 'function'));
assert(strcmp(S.aerolpv_version, '{aerolpv.__version__}'));
printf('%.17g\\n', S.A(2, 1, 2, 3, 1), S.B(3, 3, 1, 1, 2), S.f(2, 3, 2, 2, 2), sum(S.mask(:)), S.alpha_deg(2));
""")
    values = [float(v) for v in out.split()[-5:]]
    expected = [e.A[1, 2, 0, 1, 0], e.B[0, 0, 1, 2, 2], e.fields["f"][1, 1, 1, 1, 2], e.mask.sum(), e.alpha_deg[1]]
    np.testing.assert_array_equal(values, expected)


def _nodes(e, count=3):
    """Up to `count` usable nodes (mask true), spread over the grid, the paper's point first if usable."""
    usable = [tuple(int(i) for i in n) for n in np.argwhere(e.mask)]
    assert usable, "no usable node"
    paper = min(usable, key=lambda n: (abs(e.alpha_deg[n[0]] - 2.29), abs(e.speed_m_s[n[1]] - 203.0),
                                       abs(e.altitude_m[n[2]] - 7000.0)))
    spread = [usable[int(k)] for k in np.linspace(0, len(usable) - 1, count)]
    return list(dict.fromkeys([paper, *spread]))[:count]


def _assert_same_spectrum(got, want, context):
    got, want = np.asarray(got, complex), np.asarray(want, complex)
    assert got.shape == want.shape == (5,), context
    cost = np.abs(got[:, None] - want[None, :])
    rows, cols = linear_sum_assignment(cost)
    err = cost[rows, cols] / np.maximum(1.0, np.abs(want[cols]))
    assert err.max() <= 1e-10, f"{context}: octave {got}, aerolpv {want}"


def _reference_eigenvalues(model, e, node, aircraft):
    i, j, k = node
    if model == "jacobian-grid":
        # What `aerolpv linearize` computes at the node (the export's A is its Jacobian).
        lin = aerolpv.linearize_at_trim(aircraft, e.alpha_deg[i], e.speed_m_s[j], e.altitude_m[k])
        np.testing.assert_allclose(e.A[i, j, k], lin.A, rtol=0, atol=1e-12)
        return lin.modes().eigenvalues
    if model == "state":
        # Full-state form: the alpha, V and h columns are zero, so 0 is a
        # defective eigenvalue; its computed value moves by sqrt(eps) ~ 1e-8
        # with the algorithm (Eigen's Schur form gives +-8e-8j). LAPACK's
        # dgeev, which Octave also calls, gives the reference here.
        return np.linalg.eigvals(e.A[i, j, k])
    return aerolpv.analyze_modes(e.A[i, j, k]).eigenvalues


@pytest.mark.parametrize("model", MODELS)
def test_octave_ss_at_nodes_has_aerolpvs_eigenvalues(model, exports, aircraft, octave, tmp_path):
    e = exports[model]
    path = tmp_path / f"{model}.mat"
    e.write(str(path))
    nodes = _nodes(e)
    rows = "; ".join(f"{i + 1} {j + 1} {k + 1}" for i, j, k in nodes)
    out = octave(f"""
pkg load control
S = load('{path}');
nodes = [{rows}];
for n = 1:rows(nodes)
  i = nodes(n, 1); j = nodes(n, 2); k = nodes(n, 3);
  sys = ss(S.A(:, :, i, j, k), S.B(:, :, i, j, k), eye(5), zeros(5, 3));
  assert(isequal(size(sys), [5 3]));
  p = pole(sys);
  for m = 1:numel(p)
    printf('eig %d %.17g %.17g\\n', n, real(p(m)), imag(p(m)));
  end
end
""")
    poles = [line.split()[1:] for line in out.splitlines() if line.startswith("eig ")]
    assert len(poles) == 5 * len(nodes), out
    for n, node in enumerate(nodes):
        got = [complex(float(re_), float(im)) for idx, re_, im in poles if int(idx) == n + 1]
        _assert_same_spectrum(got, _reference_eigenvalues(model, e, node, aircraft), f"{model} node {node}")


def test_octave_eigenvalues_match_the_cli(exports, octave, tmp_path):
    """At the paper's point, `aerolpv linearize --json` itself (the command line)."""
    cli = os.environ.get("AEROLPV_CLI")
    assert cli, "ctest sets AEROLPV_CLI (tests/CMakeLists.txt)"
    out = subprocess.run([cli, "linearize", "--alpha", "2.29", "--speed", "203", "--altitude", "7000", "--json"],
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stderr
    want = [complex(z["re"], z["im"]) for z in json.loads(out.stdout)["eigenvalues"]]
    e = exports["jacobian-grid"]
    path = tmp_path / "jacobian_grid.mat"
    e.write(str(path))
    i, j, k = (int(np.argmin(np.abs(np.asarray(axis) - value)))
               for axis, value in ((e.alpha_deg, 2.29), (e.speed_m_s, 203.0), (e.altitude_m, 7000.0)))
    assert e.mask[i, j, k]
    got = octave(f"""
pkg load control
S = load('{path}');
p = pole(ss(S.A(:, :, {i + 1}, {j + 1}, {k + 1}), S.B(:, :, {i + 1}, {j + 1}, {k + 1}), eye(5), zeros(5, 3)));
printf('%.17g %.17g\\n', [real(p) imag(p)].');
""").split()
    _assert_same_spectrum([complex(float(a), float(b)) for a, b in zip(got[0::2], got[1::2])], want, "paper point")


# Stand-ins for the LPVTools constructors (MATLAB only): they check the
# arguments the snippet passes and return plain structs. Octave wants a
# statement before the functions of a script, hence "1;".
LPVTOOLS_STANDINS = """1;
function dom = rgrid(names, values)
  assert(iscellstr(names) && numel(names) == numel(values));
  dom = struct('names', {names}, 'values', {values});
end
function M = pmat(M, dom)
  sz = size(M);
  assert(isequal(sz(3:end), cellfun(@numel, dom.values)));
end
function sys = pss(A, B, C, D)
  assert(isequal(size(A, 1), size(B, 1), size(C, 2)) && isequal(size(D), [size(C, 1) size(B, 2)]));
  sys = struct('A', A, 'B', B, 'C', C, 'D', D);
end
"""


def test_docs_lpvtools_snippet_runs_in_octave(exports, octave, tmp_path):
    text = (DOCS / "export.md").read_text()
    snippet = re.search(r"## LPVTools.*?```matlab\n(.*?)```", text, re.S).group(1)
    assert "pmat(S.A, dom)" in snippet and "find(S.mask)" in snippet
    exports["jacobian-grid"].write(str(tmp_path / "jacobian_grid.mat"))
    (tmp_path / "snippet.m").write_text(LPVTOOLS_STANDINS + snippet)
    out = octave(f"cd('{tmp_path}'); snippet")
    e = exports["jacobian-grid"]
    assert f"{int(e.mask.sum())} of {e.mask.size} grid points have an acceptable trim" in out
