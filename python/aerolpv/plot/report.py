# SPDX-License-Identifier: Apache-2.0
"""The figures of an ``aerolpv reproduce`` output directory (``python3 -m
aerolpv.plot report DIR``).

Reads DIR/results.json (its "figures" list names, per figure, the runs it
overlays, their CSV files under DIR/data/ and the events to mark) and writes
DIR/figures/<figure>.png plus DIR/figures/figures.json, which says for every
figure whether it was drawn and, if not, why (and the "backend" that drew
them). The report (report.md / report.html) is written by aerolpv afterwards
from that status.

* Fig. 1 and Figs. 3-8: :func:`aerolpv.plot.time_responses`, the first run
  solid (reference), the second dashed; on top: input edges (grey dotted), the
  first failed trim of a re-trimming model (red dashed) and the end of a run
  that stopped early (black).
* Fig. 2: :func:`aerolpv.plot.trim_map_plot.map_figure` (the ``aerolpv trim-map
  --plot`` code path) on DIR/data/trim_map_<h>m.csv, the paper's trim point
  marked.

One process draws every figure: results.json and each run's CSV are read once,
then the figures are drawn in parallel by workers forked from this process
(one per core the process may use, at most one per figure; ``--jobs N``
overrides, 1 draws them here without forking), the trim map first. Each PNG is
written atomically, so a failed figure never leaves a truncated file.

With ``--wait-for-go`` it waits, after its imports, for the line "go" on
standard input (``aerolpv reproduce`` starts it before the experiments); end
of file instead: exit without drawing. Exit status 0 when figures.json was
written (even if some figure failed: that is reported there), 2 for a missing
or malformed results.json.
"""

from __future__ import annotations

import concurrent.futures
import json
import multiprocessing
import os
import signal
import sys
import textwrap

import matplotlib
from matplotlib.lines import Line2D

from ._common import save_figure, save_json
from .time_plot import CsvRun, read_run_csv, time_responses
from .trim_map_plot import map_figure, read_map

EVENT_STYLE = {
    "input": dict(color="#888888", linestyle=":", linewidth=0.9),
    "trim_failure": dict(color="#d62728", linestyle="--", linewidth=1.1),
    "stopped": dict(color="#000000", linestyle="-", linewidth=1.2),
}
EVENT_LABEL = {"input": "input edge", "trim_failure": "first failed trim", "stopped": "run stopped"}
#: What figures.json names as the drawing code.
BACKEND = "aerolpv.plot.time_responses"
_TRIM_MAP_LABEL = "aerolpv reduced model (paper eqs. 23-26), paper trim mode"


def add_events(fig, events):
    """Vertical lines at the events' times on every panel, one legend entry per kind."""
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


def draw_time_figure(out_dir, fig_spec, dpi, all_runs, run_data):
    """A figure of time responses; returns its status message."""
    runs, labels, missing = [], [], []
    for s in fig_spec["series"]:
        cols = run_data.get(s.get("csv") or "")
        if isinstance(cols, Exception):
            raise cols
        if cols is not None:
            final = (all_runs.get(s["run"]) or {}).get("final_time_s")
            runs.append(CsvRun(cols, s["label"], s["status"] == "completed", final))
            labels.append(s["label"])
        else:
            missing.append(f"{s['label']}: {s['status']}" + (f" ({s['message']})" if s.get("message") else ""))
    if not runs:
        raise ValueError("no run of this figure has samples: " + "; ".join(missing))
    title = "\n".join(textwrap.wrap(fig_spec["title"], 88))
    if missing:
        title += "\n" + "\n".join(textwrap.wrap("not shown: " + "; ".join(missing), 88))
    fig = time_responses(runs, labels=labels, title=title)
    add_events(fig, fig_spec.get("events", []))
    save_figure(fig, os.path.join(out_dir, fig_spec["file"]), dpi)
    return "drawn" + ("" if not missing else " without " + "; ".join(missing))


def draw_trim_map(out_dir, fig_spec, dpi):
    """Fig. 2 from its CSV; returns its status message."""
    csv_path = os.path.join(out_dir, fig_spec["csv"])
    if not os.path.exists(csv_path):
        raise ValueError(f"{fig_spec['csv']} is missing (the trim map was not computed)")
    fig, _ = map_figure(read_map(csv_path), float(fig_spec["altitude_m"]), _TRIM_MAP_LABEL)
    save_figure(fig, os.path.join(out_dir, fig_spec["file"]), dpi)
    return "drawn by aerolpv.plot.trim_map_plot"


def read_runs(out_dir, figures):
    """Every run CSV the time figures name, read once: {relative path: columns or the read error}."""
    data = {}
    for spec in figures:
        for s in spec.get("series", []):
            rel = s.get("csv")
            if not rel or rel in data or not os.path.exists(os.path.join(out_dir, rel)):
                continue
            try:
                data[rel] = read_run_csv(os.path.join(out_dir, rel))
            except (OSError, ValueError, KeyError) as e:  # raised again when a figure needs the run
                data[rel] = e
    return data


# What the forked workers draw from: set once in the parent before the fork.
_JOB = {}


def draw_figure(index):
    """Draws figure ``index`` of _JOB["figures"]; returns (drawn, message). Never raises."""
    spec = _JOB["figures"][index]
    try:
        if spec["id"] == "fig2":
            return True, draw_trim_map(_JOB["out_dir"], spec, 150)
        return True, draw_time_figure(_JOB["out_dir"], spec, _JOB["dpi"], _JOB["all_runs"], _JOB["run_data"])
    except Exception as e:  # one failed figure must not stop the others
        return False, f"{type(e).__name__}: {e}"


def usable_cores():
    """The cores this process may run on."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def draw_all(figures, jobs):
    """(drawn, message) per figure, drawn by ``jobs`` forked workers (1: here), the trim map first."""
    order = sorted(range(len(figures)), key=lambda i: figures[i]["id"] != "fig2")
    if jobs <= 1 or len(figures) <= 1:
        return {i: draw_figure(i) for i in order}
    results = {}
    ctx = multiprocessing.get_context("fork")
    with concurrent.futures.ProcessPoolExecutor(max_workers=min(jobs, len(figures)), mp_context=ctx) as pool:
        futures = {i: pool.submit(draw_figure, i) for i in order}
        for i, fut in futures.items():
            try:
                results[i] = fut.result()
            except Exception as e:  # a worker died (e.g. a crash in a compiled module)
                results[i] = (False, f"the drawing process failed: {type(e).__name__}: {e}")
    return results


def add_arguments(ap):
    """The options of ``python3 -m aerolpv.plot report``."""
    ap.add_argument("out_dir", help="the aerolpv reproduce output directory")
    ap.add_argument("--python-path", default="",
                    help="accepted for compatibility and ignored: the package drawing the figures is this one")
    ap.add_argument("--dpi", type=int, default=110)
    ap.add_argument("--jobs", type=int, default=0,
                    help="drawing processes (default 0: one per usable core; 1: no worker processes)")
    ap.add_argument("--wait-for-go", action="store_true",
                    help="after the imports, wait for the line 'go' on standard input (aerolpv reproduce starts "
                         "this before the experiments); end of file instead: exit without drawing")


def main(args):
    """Runs the ``report`` subcommand on parsed ``args``; returns the exit status."""
    if args.wait_for_go:
        previous = signal.signal(signal.SIGINT, signal.SIG_IGN)  # aerolpv handles Ctrl-C and closes the pipe
        line = sys.stdin.readline().strip()
        signal.signal(signal.SIGINT, previous)
        if line != "go":
            return 0

    results_path = os.path.join(args.out_dir, "results.json")
    try:
        with open(results_path) as f:
            results = json.load(f)
        figures = results["figures"]
    except (OSError, ValueError, KeyError) as e:
        print(f"aerolpv.plot report: {results_path}: {e}", file=sys.stderr)
        return 2
    os.makedirs(os.path.join(args.out_dir, "figures"), exist_ok=True)

    backend = f"{BACKEND}; matplotlib {matplotlib.__version__}"
    _JOB.update(out_dir=args.out_dir, figures=figures, dpi=args.dpi, all_runs=results.get("runs", {}),
                run_data=read_runs(args.out_dir, figures))
    drawn_by = draw_all(figures, args.jobs if args.jobs > 0 else usable_cores())
    status = {}
    for i, spec in enumerate(figures):
        drawn, message = drawn_by[i]
        status[spec["id"]] = {"drawn": drawn, "file": spec["file"], "message": message}
        if not drawn:
            print(f"aerolpv.plot report: {spec['id']}: {message}", file=sys.stderr)
    save_json({"backend": backend, "figures": status}, os.path.join(args.out_dir, "figures", "figures.json"))
    drawn = sum(1 for s in status.values() if s["drawn"])
    print(f"aerolpv.plot report: {drawn} of {len(status)} figures drawn ({backend})", file=sys.stderr)
    return 0
