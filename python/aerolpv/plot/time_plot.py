# SPDX-License-Identifier: Apache-2.0
"""Time histories: the paper's five state panels (alpha, q, V, theta, h) and the
three inputs of one or several simulations, from ``aerolpv.SimulationResult``
objects or from the simulation CSVs the CLI writes (:class:`CsvRun`)."""

from __future__ import annotations

import os

import numpy as np

from .. import _core
from ._common import new_figure, read_csv_columns

# (attribute of SimulationResult = CSV column, axis label) in the paper's panel order.
STATE_PANELS = (
    ("alpha_deg", "alpha [deg]"),
    ("q_deg_s", "q [deg/s]"),
    ("speed_m_s", "V [m/s]"),
    ("theta_deg", "theta [deg]"),
    ("altitude_m", "h [m]"),
)
_INPUT_PANELS = (
    ("elevator_deg", "elevator [deg]"),
    ("stabilizer_deg", "stabilizer [deg]"),
    ("thrust_n", "thrust/engine [N]"),
)
STYLES = ("-", "--", "-.", ":", (0, (5, 1, 1, 1)), (0, (3, 1, 1, 1, 1, 1)))


class CsvRun:
    """A simulation read from an aerolpv simulation CSV (``time_s`` and the
    state columns), with the attributes :func:`time_responses` uses."""

    class _Summary:
        def __init__(self, final_time_s):
            self.final_time_s = final_time_s

    def __init__(self, columns, label, completed=True, final_time_s=None):
        self.t = columns["time_s"]
        for key, _ in STATE_PANELS:
            setattr(self, key, columns[key])
        self.model_name = label
        self.completed = completed
        self.summary = CsvRun._Summary(float(self.t[-1]) if final_time_s is None else float(final_time_s))


def read_run_csv(path):
    """{column: float array} of an aerolpv simulation CSV; ValueError if it has
    no samples or lacks a state column."""
    return read_csv_columns(path, required=("time_s",) + tuple(k for k, _ in STATE_PANELS))


def _as_runs(results, labels):
    """(list of results, list of labels) from one result, a list or a dict."""
    if isinstance(results, dict):
        labels = list(results.keys()) if labels is None else list(labels)
        runs = list(results.values())
    elif isinstance(results, (list, tuple)):
        runs = list(results)
    else:
        runs = [results]
    if not runs:
        raise _core.InputError("plot: no simulation results given")
    for r in runs:
        if not hasattr(r, "t") or not hasattr(r, "alpha_deg"):
            raise _core.InputError(
                f"plot: expected aerolpv.SimulationResult objects, got {type(r).__name__}")
    if labels is None:
        labels = [getattr(r, "model_name", f"run {i + 1}") or f"run {i + 1}" for i, r in enumerate(runs)]
    labels = list(labels)
    if len(labels) != len(runs):
        raise _core.InputError(f"plot: {len(labels)} labels for {len(runs)} results")
    return runs, labels


def time_responses(results, labels=None, title=None, deviations=False, figsize=(8.0, 10.0)):
    """The paper's five state panels (alpha, q, V, theta, h) against time.

    Parameters
    ----------
    results : SimulationResult, list of them, or dict label -> result
        The first one is the reference (e.g. the nonlinear model), drawn solid;
        the others dashed, dash-dotted, ... (:class:`CsvRun` objects work too).
    labels : list of str, optional
        Legend entries (default: the model names or the dict keys).
    title : str, optional
        Figure title.
    deviations : bool
        Plot each state minus its initial value (the paper's figures show
        absolute values; deviations make small responses visible).
    figsize : (float, float)
        Inches.

    Returns
    -------
    matplotlib.figure.Figure
    """
    runs, labels = _as_runs(results, labels)
    fig = new_figure(figsize)
    axes = fig.subplots(len(STATE_PANELS), 1, sharex=True)
    for ax, (attr, label) in zip(axes, STATE_PANELS):
        for i, (run, name) in enumerate(zip(runs, labels)):
            y = np.asarray(getattr(run, attr))
            if deviations and y.size:
                y = y - y[0]
            ax.plot(run.t, y, linestyle=STYLES[i % len(STYLES)], linewidth=1.6 if i == 0 else 1.3,
                    label=name)
        ax.set_ylabel(("d" if deviations else "") + label)
        ax.grid(True, alpha=0.3)
        ax.ticklabel_format(axis="y", useOffset=False)
    axes[-1].set_xlabel("time [s]")
    axes[0].legend(loc="best", fontsize="small")
    stopped = [f"{n} stopped at {r.summary.final_time_s:.1f} s" for r, n in zip(runs, labels) if not r.completed]
    if title or stopped:
        fig.suptitle("\n".join(([title] if title else []) + stopped), fontsize="medium")
    return fig


def input_history(results, labels=None, title=None, figsize=(8.0, 6.0)):
    """The three absolute inputs (elevator deg, stabilizer deg, thrust N) against time.

    Arguments as :func:`time_responses`. Returns the Figure.
    """
    runs, labels = _as_runs(results, labels)
    fig = new_figure(figsize)
    axes = fig.subplots(len(_INPUT_PANELS), 1, sharex=True)
    for ax, (attr, label) in zip(axes, _INPUT_PANELS):
        for i, (run, name) in enumerate(zip(runs, labels)):
            ax.step(run.t, getattr(run, attr), where="post", linestyle=STYLES[i % len(STYLES)], label=name)
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        ax.ticklabel_format(axis="y", useOffset=False)
    axes[-1].set_xlabel("time [s]")
    axes[0].legend(loc="best", fontsize="small")
    if title:
        fig.suptitle(title, fontsize="medium")
    return fig


def states_figure(paths, labels=None, title=None):
    """:func:`time_responses` of simulation CSV files (``python3 -m aerolpv.plot
    states``); labels default to the file names. ValueError for a bad file."""
    labels = list(labels) if labels else [os.path.basename(p) for p in paths]
    if len(labels) != len(paths):
        raise ValueError(f"{len(labels)} labels for {len(paths)} files")
    runs = [CsvRun(read_run_csv(p), name) for p, name in zip(paths, labels)]
    return time_responses(runs, labels=labels, title=title or None)
