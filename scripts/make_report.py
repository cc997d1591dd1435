#!/usr/bin/python3
"""Draw the figures of an `aerolpv reproduce` output directory.

Usage:
    /usr/bin/python3 scripts/make_report.py OUT_DIR [--python-path DIR] [--dpi 110]

Reads OUT_DIR/results.json (its "figures" list names, per figure, the runs it
overlays, their CSV files under OUT_DIR/data/ and the events to mark) and
writes OUT_DIR/figures/<figure>.png plus OUT_DIR/figures/figures.json, which
says for every figure whether it was drawn and, if not, why. The report
(report.md / report.html) is written by aerolpv afterwards from that status.

* Fig. 1 and Figs. 3-8: the paper's panels, alpha, q, V, theta and h against
  time, the first run solid (reference), the second dashed. When the Python
  package's `aerolpv.plot.time_responses` can be imported (a build with the
  Python module: pass its directory with --python-path, or have it installed)
  that function draws the panels, so the report and the Python API share one
  code path; otherwise the same layout is drawn here. On top: input edges
  (grey dotted), the first failed trim of a re-trimming model (red dashed) and
  the end of a run that stopped early (black).
* Fig. 2: scripts/plot_trim_map.py (the `aerolpv trim-map --plot` code path)
  on OUT_DIR/data/trim_map_<h>m.csv, the paper's trim point marked.

Each PNG is written to a temporary file and renamed, so a failed figure never
leaves a truncated file. Exit status 0 when figures.json was written (even if
some figure failed: that is reported there), 2 for a missing or malformed
results.json.
"""

import argparse
import csv
import json
import os
import subprocess
import sys
import textwrap

import matplotlib

matplotlib.use("Agg")
import numpy as np  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))

# (CSV column, axis label) in the paper's panel order; same labels as aerolpv.plot.
PANELS = [
    ("alpha_deg", "alpha [deg]"),
    ("q_deg_s", "q [deg/s]"),
    ("speed_m_s", "V [m/s]"),
    ("theta_deg", "theta [deg]"),
    ("altitude_m", "h [m]"),
]
STYLES = ["-", "--", "-.", ":"]
EVENT_STYLE = {
    "input": dict(color="#888888", linestyle=":", linewidth=0.9),
    "trim_failure": dict(color="#d62728", linestyle="--", linewidth=1.1),
    "stopped": dict(color="#000000", linestyle="-", linewidth=1.2),
}
EVENT_LABEL = {"input": "input edge", "trim_failure": "first failed trim", "stopped": "run stopped"}


class Run:
    """A simulation read from an aerolpv CSV, with the attributes aerolpv.plot uses."""

    class _Summary:
        def __init__(self, final_time_s):
            self.final_time_s = final_time_s

    def __init__(self, path, label, completed, final_time_s=None):
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        if not rows:
            raise ValueError(f"{path}: no samples")
        cols = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
        self.t = cols["time_s"]
        for key, _ in PANELS:
            setattr(self, key, cols[key])
        self.model_name = label
        self.completed = completed
        self.summary = Run._Summary(float(self.t[-1]) if final_time_s is None else float(final_time_s))


def load_shared_plot(python_path):
    """aerolpv.plot if it imports cleanly (checked in a child first: a stale
    compiled module must not crash this script), else None, with a note."""
    env = dict(os.environ)
    if python_path:
        env["PYTHONPATH"] = python_path + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    try:
        probe = subprocess.run([sys.executable, "-c", "import aerolpv.plot"], env=env, capture_output=True,
                               timeout=60)
    except (OSError, subprocess.SubprocessError) as e:
        return None, f"aerolpv.plot not usable ({e})"
    if probe.returncode != 0:
        last = (probe.stderr.decode(errors="replace").strip().splitlines() or ["import failed"])[-1]
        return None, f"aerolpv.plot not importable ({last})"
    if python_path and python_path not in sys.path:
        sys.path.insert(0, python_path)
    try:
        import aerolpv.plot as shared  # noqa: E402
    except Exception as e:  # pragma: no cover - the probe passed
        return None, f"aerolpv.plot not importable ({e})"
    return shared, "aerolpv.plot.time_responses"


def local_time_responses(runs, labels, title):
    """The layout of aerolpv.plot.time_responses, for when the package is absent."""
    fig = Figure(figsize=(8.0, 10.0), layout="constrained")
    FigureCanvasAgg(fig)
    axes = fig.subplots(len(PANELS), 1, sharex=True)
    for ax, (key, label) in zip(axes, PANELS):
        for i, (run, name) in enumerate(zip(runs, labels)):
            ax.plot(run.t, getattr(run, key), linestyle=STYLES[i % len(STYLES)], linewidth=1.6 if i == 0 else 1.3,
                    label=name)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.ticklabel_format(axis="y", useOffset=False)
    axes[-1].set_xlabel("time [s]")
    axes[0].legend(loc="best", fontsize="small")
    stopped = [f"{n} stopped at {r.summary.final_time_s:.1f} s" for r, n in zip(runs, labels) if not r.completed]
    if title or stopped:
        fig.suptitle("\n".join(([title] if title else []) + stopped), fontsize="medium")
    return fig


def add_events(fig, events):
    axes = [ax for ax in fig.axes if ax.get_ylabel()]
    kinds = []
    for ev in events:
        style = EVENT_STYLE.get(ev["kind"], EVENT_STYLE["input"])
        for ax in axes:
            ax.axvline(ev["time_s"], zorder=0.5, **style)
        if ev["kind"] not in kinds:
            kinds.append(ev["kind"])
    if axes and kinds:
        handles, labels = axes[0].get_legend_handles_labels()
        for k in kinds:
            handles.append(Line2D([], [], **EVENT_STYLE.get(k, EVENT_STYLE["input"])))
            labels.append(EVENT_LABEL.get(k, k))
        axes[0].legend(handles, labels, loc="best", fontsize="small", framealpha=0.9)


def save_atomically(fig, path, dpi):
    tmp = path + f".tmp-{os.getpid()}.png"
    try:
        fig.savefig(tmp, dpi=dpi)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def draw_time_figure(out_dir, fig_spec, shared, dpi, all_runs):
    runs, labels, missing = [], [], []
    for s in fig_spec["series"]:
        if s.get("csv") and os.path.exists(os.path.join(out_dir, s["csv"])):
            final = (all_runs.get(s["run"]) or {}).get("final_time_s")
            runs.append(Run(os.path.join(out_dir, s["csv"]), s["label"], s["status"] == "completed", final))
            labels.append(s["label"])
        else:
            missing.append(f"{s['label']}: {s['status']}" + (f" ({s['message']})" if s.get("message") else ""))
    if not runs:
        raise ValueError("no run of this figure has samples: " + "; ".join(missing))
    title = "\n".join(textwrap.wrap(fig_spec["title"], 88))
    if missing:
        title += "\n" + "\n".join(textwrap.wrap("not shown: " + "; ".join(missing), 88))
    note = ""
    fig = None
    if shared:
        try:
            fig = shared.time_responses(runs, labels=labels, title=title)
        except Exception as e:  # an API change in the package must not cost the figure
            note = f" (aerolpv.plot.time_responses failed: {type(e).__name__}: {e}; local panels used)"
    if fig is None:
        fig = local_time_responses(runs, labels, title)
    add_events(fig, fig_spec.get("events", []))
    save_atomically(fig, os.path.join(out_dir, fig_spec["file"]), dpi)
    return "drawn" + ("" if not missing else " without " + "; ".join(missing)) + note


def draw_trim_map(out_dir, fig_spec, dpi):
    csv_path = os.path.join(out_dir, fig_spec["csv"])
    if not os.path.exists(csv_path):
        raise ValueError(f"{fig_spec['csv']} is missing (the trim map was not computed)")
    target = os.path.join(out_dir, fig_spec["file"])
    tmp = target + f".tmp-{os.getpid()}.png"
    cmd = [sys.executable, os.path.join(HERE, "plot_trim_map.py"), csv_path, "--out", tmp,
           "--altitude", str(fig_spec["altitude_m"]), "--label", "aerolpv reduced model (paper eqs. 23-26), paper trim mode",
           "--dpi", str(dpi)]
    try:
        done = subprocess.run(cmd, capture_output=True, timeout=300)
        if done.returncode != 0:
            raise ValueError("plot_trim_map.py failed: " + done.stderr.decode(errors="replace").strip()[-400:])
        os.replace(tmp, target)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    return "drawn by scripts/plot_trim_map.py"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out_dir")
    ap.add_argument("--python-path", default="", help="directory holding the aerolpv Python package (optional)")
    ap.add_argument("--dpi", type=int, default=110)
    args = ap.parse_args()

    results_path = os.path.join(args.out_dir, "results.json")
    try:
        with open(results_path) as f:
            results = json.load(f)
        figures = results["figures"]
    except (OSError, ValueError, KeyError) as e:
        print(f"make_report.py: {results_path}: {e}", file=sys.stderr)
        return 2
    os.makedirs(os.path.join(args.out_dir, "figures"), exist_ok=True)

    needs_time = any(f["id"] != "fig2" for f in figures)
    shared, backend_note = load_shared_plot(args.python_path) if needs_time else (None, "")
    backend = (f"{backend_note}" if shared else f"local panels in scripts/make_report.py; {backend_note}") + \
        f"; matplotlib {matplotlib.__version__}"
    status = {}
    for spec in figures:
        try:
            if spec["id"] == "fig2":
                message = draw_trim_map(args.out_dir, spec, 150)
            else:
                message = draw_time_figure(args.out_dir, spec, shared, args.dpi, results.get("runs", {}))
            status[spec["id"]] = {"drawn": True, "file": spec["file"], "message": message}
        except Exception as e:  # one failed figure must not stop the others
            status[spec["id"]] = {"drawn": False, "file": spec["file"], "message": f"{type(e).__name__}: {e}"}
            print(f"make_report.py: {spec['id']}: {e}", file=sys.stderr)
    manifest = os.path.join(args.out_dir, "figures", "figures.json")
    tmp = manifest + f".tmp-{os.getpid()}"
    with open(tmp, "w") as f:
        json.dump({"backend": backend, "figures": status}, f, indent=2, sort_keys=True)
        f.write("\n")
    os.replace(tmp, manifest)
    drawn = sum(1 for s in status.values() if s["drawn"])
    print(f"make_report.py: {drawn} of {len(status)} figures drawn ({backend})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
