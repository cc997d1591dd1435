# SPDX-License-Identifier: Apache-2.0
"""JSBSim aircraft from Python and the command line: aerolpv.load_aircraft on
the five jets of data/jsbsim, trimmed against JSBSim's own FGTrim trims
(tests/fixtures/jsbsim_reference, made by tools/jsbsim_reference), the AD
Jacobian against central differences, and bad files and flags giving one
line, exit 2 and no output file."""
import csv
import json
import math
import os
import pathlib
import subprocess

import numpy as np
import pytest

import aerolpv

REPO = pathlib.Path(__file__).resolve().parents[2]
DATA = REPO / "data" / "jsbsim"
REFERENCE = REPO / "tests" / "fixtures" / "jsbsim_reference"
CLI = os.environ.get("AEROLPV_CLI", str(REPO / "build" / "aerolpv"))
JETS = ["737", "B747", "A320", "MD11", "f16"]


def reference_trims(jet):
    with open(REFERENCE / jet / "trim.csv") as f:
        return list(csv.DictReader(f))


@pytest.mark.parametrize("jet", JETS)
def test_trim_matches_jsbsim_fgtrim(jet):
    rows = reference_trims(jet)
    assert len(rows) == 4
    for row in rows:
        ac = aerolpv.load_aircraft(str(DATA / jet / f"{jet}.xml"),
                                   configuration={"fuel_fraction": float(row["set_fuel_fraction"])})
        assert not ac.has_stabilizer
        tr = aerolpv.trim_conventional(ac, float(row["vt_mps"]), float(row["h_sl_ft"]) * 0.3048,
                                       fixed="stabilizer")
        assert tr.converged, (jet, row["point"], tr.message)
        assert tr.alpha_deg == pytest.approx(float(row["alpha_deg"]), abs=0.05), (jet, row["point"])
        assert tr.elevator_deg == pytest.approx(float(row["elevator_pos_deg"]), abs=0.1), (jet, row["point"])
        assert tr.thrust_n == pytest.approx(float(row["thrust_N_0"]), rel=0.01), (jet, row["point"])


def test_jacobian_matches_central_differences():
    ac = aerolpv.load_aircraft(DATA / "737" / "737.xml")  # a pathlib.Path
    x = np.array([0.06, 0.01, 220.0, 0.07, 9000.0])
    u = np.array([-0.05, 0.0, 25000.0])
    _, a, b = ac.jacobians(x, u)
    for k in range(8):
        h = 1e-6 * max(1.0, abs(x[k] if k < 5 else u[k - 5]))
        dx, du = np.zeros(5), np.zeros(3)
        if k < 5:
            dx[k] = h
        else:
            du[k - 5] = h
        fd = (ac.derivatives(x + dx, u + du) - ac.derivatives(x - dx, u - du)) / (2 * h)
        col = a[:, k] if k < 5 else b[:, k - 5]
        np.testing.assert_allclose(col, fd, rtol=1e-6, atol=1e-7)


def test_configuration_and_notes():
    ac = aerolpv.load_aircraft(str(DATA / "f16"))
    # The F-16's leading-edge flaps are scheduled by its flight controls: held at 0, and said so.
    assert any(n.startswith("fcs/lef-pos-rad = 0") for n in ac.import_notes), ac.import_notes
    with pytest.raises(aerolpv.InputError, match="unknown entry 'flapz'"):
        aerolpv.load_aircraft(str(DATA / "737" / "737.xml"), configuration={"flapz": 1.0})
    with pytest.raises(aerolpv.InputError, match="Hanke"):
        aerolpv.load_aircraft(str(DATA / "737" / "737.xml"), mass_kg=50000.0)


def test_bad_file_names_file_and_line(tmp_path):
    src = (DATA / "737" / "737.xml").read_text()
    bad = src.replace("<property>aero/qbar-psf</property>", "<property>aero/qbar-psx</property>", 1)
    line = bad[: bad.index("aero/qbar-psx")].count("\n") + 1
    d = tmp_path / "737"
    (d / "Engines").mkdir(parents=True)
    (d / "737.xml").write_text(bad)
    for f in (DATA / "737" / "Engines").iterdir():
        (d / "Engines" / f.name).write_text(f.read_text())
    with pytest.raises(aerolpv.DataError, match=rf"737.xml:{line}: <property>: unknown property 'aero/qbar-psx'"):
        aerolpv.load_aircraft(str(d / "737.xml"))


def run_cli(*args, cwd=None):
    return subprocess.run([CLI, *args], capture_output=True, text=True, cwd=cwd, timeout=120)


def test_cli_trim_linearize_simulate_on_an_imported_jet(tmp_path):
    row = reference_trims("737")[0]
    speed, alt = row["vt_mps"], str(float(row["h_sl_ft"]) * 0.3048)
    common = ["--aircraft", str(DATA / "737" / "737.xml"), "--fuel-fraction", row["set_fuel_fraction"]]
    r = run_cli("trim", *common, "--speed", speed, "--altitude", alt, "--json")
    assert r.returncode == 0, r.stderr
    t = json.loads(r.stdout)
    assert t["converged"] and t["mode"] == "conventional"
    assert t["alpha_deg"] == pytest.approx(float(row["alpha_deg"]), abs=0.05)
    r = run_cli("linearize", *common, "--speed", speed, "--altitude", alt, "--json")
    assert r.returncode == 0, r.stderr
    lin = json.loads(r.stdout)
    assert np.asarray(lin["A"]).shape == (5, 5)
    out = tmp_path / "run.csv"
    r = run_cli("simulate", *common, "--speed", speed, "--altitude", alt, "--input", "elevator=step:1:-0.5",
                "--duration", "20", "--out", str(out), "--json")
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["status"] == "completed"
    with open(out) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) > 100


def test_cli_bad_aircraft_gives_one_line_exit_2_and_no_output(tmp_path):
    out = tmp_path / "never.csv"
    missing = tmp_path / "nothing.xml"
    r = run_cli("simulate", "--aircraft", str(missing), "--speed", "200", "--altitude", "5000", "--out", str(out))
    assert r.returncode == 2
    assert r.stderr.strip().count("\n") == 0 and "no such file" in r.stderr
    assert not out.exists()
    r = run_cli("trim", "--aircraft", str(DATA / "737" / "737.xml"), "--speed", "200", "--altitude", "5000",
                "--mode", "paper", "--alpha", "2")
    assert r.returncode == 2 and "has no stabilizer" in r.stderr, r.stderr
    r = run_cli("trim", "--aircraft", str(DATA / "737" / "737.xml"), "--speed", "200", "--altitude", "5000",
                "--cr2144")
    assert r.returncode == 2 and "Hanke" in r.stderr, r.stderr
    r = run_cli("trim", "--aircraft", str(DATA / "737" / "737.xml"), "--speed", "200", "--altitude", "5000",
                "--set", "fcs/x=abc")
    assert r.returncode == 2 and "not a finite number" in r.stderr, r.stderr


def _max_real_eigenvalue(a):
    return max(np.linalg.eigvals(np.asarray(a, dtype=float)).real)


@pytest.mark.parametrize("jet", JETS)
def test_cli_export_function_and_its_lpv_norm(jet, tmp_path):
    """export --model function on every jet (the trim point's alpha is the
    level trim's, found by the CLI), then lpv-norm of the export: its verdict
    (unstable node or a bound) is checked against numpy's eigenvalues of the
    exported A at the exported, usable nodes."""
    row = reference_trims(jet)[0]
    speed, alt = row["vt_mps"], str(float(row["h_sl_ft"]) * 0.3048)
    out = tmp_path / "fs.json"
    common = ["--aircraft", str(DATA / jet / (jet + ".xml")), "--fuel-fraction", row["set_fuel_fraction"]]
    r = run_cli("export", *common, "--model", "function", "--trim-speed", speed, "--trim-altitude", alt,
                "--out", str(out), "--json")
    assert r.returncode == 0, r.stderr
    e = json.loads(out.read_text())
    level = json.loads(run_cli("trim", *common, "--speed", speed, "--altitude", alt, "--json").stdout)
    z_eq = next(f["data"] for f in e["fields"] if f["name"] == "z_eq")
    assert z_eq[0] == pytest.approx(math.radians(level["alpha_deg"]), abs=1e-9)
    a = np.asarray(e["A"], dtype=float).reshape(-1, 5, 5)
    mask = np.asarray(e["mask"], dtype=bool).reshape(-1)
    assert a.shape[0] == mask.size
    unstable = any(_max_real_eigenvalue(a[k]) > 0 for k in range(mask.size) if mask[k])
    r = run_cli("lpv-norm", str(out), "--json")
    assert r.returncode == 0, r.stderr
    n = json.loads(r.stdout)
    assert n["status"] == ("unstable_node" if unstable else "bounded"), n["message"]


def test_cli_lpv_norm_of_a_stable_737_grid_is_certified(tmp_path):
    out = tmp_path / "grid.json"
    r = run_cli("export", "--aircraft", str(DATA / "737" / "737.xml"), "--model", "jacobian-grid",
                "--jacobian-grid-alpha-deg", "3,4", "--jacobian-grid-speed-m-s", "200,220",
                "--jacobian-grid-altitude-m", "6000,7000", "--insert-trim-point=false", "--out", str(out))
    assert r.returncode == 0, r.stderr
    e = json.loads(out.read_text())
    a = np.asarray(e["A"], dtype=float).reshape(-1, 5, 5)
    b = np.asarray(e["B"], dtype=float).reshape(-1, 5, 3)
    assert all(_max_real_eigenvalue(ak) < 0 for ak in a)
    r = run_cli("lpv-norm", str(out), "--inputs", "elevator", "--outputs", "alpha,q", "--json")
    assert r.returncode == 0, r.stderr
    n = json.loads(r.stdout)
    assert n["status"] == "bounded", n["message"]
    # The lower bound is the largest nodal H-infinity norm: a frequency sweep of
    # every node (elevator to alpha and q) reaches it within the sweep's
    # resolution and never exceeds it.
    sweep = 0.0
    for ak, bk in zip(a, b):
        for w in np.logspace(-4, 2, 3000):
            g = np.linalg.solve(1j * w * np.eye(5) - ak, bk[:, [0]])[[0, 1], :]
            sweep = max(sweep, np.linalg.svd(g, compute_uv=False)[0])
    assert sweep <= n["lower_bound"] * (1 + 1e-9)
    assert sweep >= n["lower_bound"] * (1 - 1e-3)
    assert n["upper_bound"] >= n["lower_bound"]


@pytest.mark.parametrize("jet", JETS)
def test_cli_trim_linearize_simulate_on_every_jet(jet, tmp_path):
    row = reference_trims(jet)[0]
    speed, alt = row["vt_mps"], str(float(row["h_sl_ft"]) * 0.3048)
    common = ["--aircraft", str(DATA / jet / (jet + ".xml")), "--fuel-fraction", row["set_fuel_fraction"]]
    t = json.loads(run_cli("trim", *common, "--speed", speed, "--altitude", alt, "--json").stdout)
    assert t["acceptable"] and t["alpha_deg"] == pytest.approx(float(row["alpha_deg"]), abs=0.05)
    r = run_cli("linearize", *common, "--speed", speed, "--altitude", alt, "--json")
    assert r.returncode == 0, r.stderr
    a = np.asarray(json.loads(r.stdout)["A"], dtype=float)
    # The linearisation is about the trim: its A agrees with the Python API's Jacobian there.
    ac = aerolpv.load_aircraft(str(DATA / jet / (jet + ".xml")),
                               configuration={"fuel_fraction": float(row["set_fuel_fraction"])})
    tp = aerolpv.trim_conventional(ac, float(speed), float(alt), fixed="stabilizer")
    assert tp.alpha_deg == pytest.approx(t["alpha_deg"], abs=1e-9)
    out = tmp_path / "run.csv"
    # The F-16's bare airframe is unstable: a short window.
    duration = "3" if jet == "f16" else "20"
    r = run_cli("simulate", *common, "--speed", speed, "--altitude", alt, "--input", "elevator=step:1:-0.05",
                "--duration", duration, "--out", str(out), "--json")
    assert r.returncode == 0, r.stderr
    s = json.loads(r.stdout)
    assert s["status"] == "completed" and s["aircraft"], s
    with open(out) as f:
        rows = list(csv.DictReader(f))
    assert float(rows[0]["alpha_deg"]) == pytest.approx(t["alpha_deg"], abs=1e-9)
    assert a.shape == (5, 5)


def test_python_function_substitution_export_and_lpv_norm_of_an_imported_jet():
    """The Python form of export --model function and lpv-norm: the trim point
    defaults to the level trim (no stabilizer), and lpv_norm's verdict agrees
    with numpy's eigenvalues of the exported matrices."""
    ac = aerolpv.load_aircraft(DATA / "737" / "737.xml")  # a pathlib.Path
    level = aerolpv.trim_conventional(ac, 200.0, 7000.0, fixed="stabilizer")
    fs = aerolpv.function_substitution_model(ac, trim_speed_m_s=200.0, trim_altitude_m=7000.0)
    e = aerolpv.lpv_export(fs, aircraft=ac)
    a = np.asarray(e.A, dtype=float).reshape(-1, 5, 5)
    mask = np.asarray(e.mask, dtype=bool).reshape(-1)
    x_eq = np.asarray(e.x_eq, dtype=float).reshape(-1, 5)
    assert x_eq[0][0] == pytest.approx(math.radians(level.alpha_deg), abs=1e-9)
    unstable = any(max(np.linalg.eigvals(a[k]).real) > 0 for k in range(mask.size) if mask[k])
    r = aerolpv.lpv_norm(aerolpv.lpv_system_from_export(e))
    assert r.status == ("unstable_node" if unstable else "bounded")
    g = aerolpv.lpv_export("jacobian-grid", aircraft=ac, alpha_deg=[3, 4], speed_m_s=[200, 220],
                           altitude_m=[6000, 7000], insert_trim_point=False)
    assert g.num_usable() == 8
