# SPDX-License-Identifier: Apache-2.0
"""`python3 -m aerolpv.plot report DIR` (aerolpv.plot.report, what `aerolpv
reproduce` runs): one process draws a report's figures (in parallel by forked
workers) from results.json and the CSVs, waits for 'go' when asked, and
reports a figure it cannot draw instead of failing."""
import csv
import json
import struct
import subprocess
import sys

import matplotlib.image
import numpy as np

COLUMNS = ["time_s", "alpha_deg", "q_deg_s", "speed_m_s", "theta_deg", "altitude_m"]


def write_run(path, scale):
    t = np.linspace(0.0, 10.0, 101)
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(COLUMNS)
        for x in t:
            w.writerow([x, 2.0 + scale * np.sin(x), scale * np.cos(x), 200.0 + x, 2.0, 7000.0 + 3.0 * x])


def make_out_dir(tmp_path):
    (tmp_path / "data").mkdir(parents=True)
    write_run(tmp_path / "data" / "a.csv", 1.0)
    write_run(tmp_path / "data" / "b.csv", 0.5)
    with open(tmp_path / "data" / "map.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["alpha_deg", "speed_m_s", "altitude_m", "reason"])
        for a in (0.0, 1.0, 2.0, 3.0):
            for v in (180.0, 190.0, 200.0):
                w.writerow([a, v, 7000.0, "acceptable" if a > 1.0 else "thrust_max"])

    def series(csv_name, label):
        return {"csv": csv_name, "label": label, "status": "completed", "run": label}

    figures = [
        {"id": "fig1", "file": "figures/fig1.png", "title": "two runs",
         "series": [series("data/a.csv", "a"), series("data/b.csv", "b")],
         "events": [{"kind": "input", "time_s": 2.0}]},
        {"id": "fig2", "file": "figures/fig2.png", "csv": "data/map.csv", "altitude_m": 7000.0},
        {"id": "fig3", "file": "figures/fig3.png", "title": "one run missing",
         "series": [series("data/a.csv", "a"),
                    {"csv": None, "label": "c", "status": "failed", "run": "c", "message": "no trim"}]},
        {"id": "fig4", "file": "figures/fig4.png", "title": "nothing to draw",
         "series": [{"csv": None, "label": "d", "status": "failed", "run": "d"}]},
    ]
    with open(tmp_path / "results.json", "w") as f:
        json.dump({"figures": figures, "runs": {}}, f)
    return tmp_path


def run(out_dir, *args, stdin=None):
    return subprocess.run([sys.executable, "-m", "aerolpv.plot", "report", str(out_dir), *args], input=stdin,
                          capture_output=True, timeout=300)


def manifest(out_dir):
    with open(out_dir / "figures" / "figures.json") as f:
        return json.load(f)["figures"]


def png_size(path):
    """(width, height) of a PNG, from its IHDR chunk."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    return struct.unpack(">II", data[16:24])


def test_draws_in_parallel_what_it_draws_serially(tmp_path):
    serial = make_out_dir(tmp_path / "serial")
    parallel = make_out_dir(tmp_path / "parallel")
    assert run(serial, "--jobs", "1").returncode == 0
    done = run(parallel, "--jobs", "3")
    assert done.returncode == 0, done.stderr
    status = manifest(parallel)
    assert status == manifest(serial)
    assert [k for k, s in sorted(status.items()) if s["drawn"]] == ["fig1", "fig2", "fig3"]
    assert "without c: failed (no trim)" in status["fig3"]["message"]
    assert "no run of this figure has samples" in status["fig4"]["message"]
    for name in ("fig1", "fig2", "fig3"):
        a = matplotlib.image.imread(serial / "figures" / f"{name}.png")
        b = matplotlib.image.imread(parallel / "figures" / f"{name}.png")
        assert a.shape == b.shape and np.array_equal(a, b), name
    assert not (parallel / "figures" / "fig4.png").exists()
    # The paper's panels at 8 x 10 in and 110 dpi; the trim map at 10 x 6.5 in and 150 dpi.
    assert png_size(parallel / "figures" / "fig1.png") == (880, 1100)
    assert png_size(parallel / "figures" / "fig2.png") == (1500, 975)
    with open(parallel / "figures" / "figures.json") as f:
        assert json.load(f)["backend"].startswith("aerolpv.plot.time_responses; matplotlib ")
    assert not [p for p in (parallel / "figures").iterdir() if ".tmp" in p.name]


def test_waits_for_go_and_draws_nothing_without_it(tmp_path):
    out = make_out_dir(tmp_path)
    closed = run(out, "--wait-for-go", stdin=b"")
    assert closed.returncode == 0
    assert not (out / "figures").exists()
    told = run(out, "--wait-for-go", "--jobs", "2", stdin=b"go\n")
    assert told.returncode == 0, told.stderr
    assert manifest(out)["fig2"]["drawn"]
