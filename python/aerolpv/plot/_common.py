# SPDX-License-Identifier: Apache-2.0
"""What every figure of :mod:`aerolpv.plot` shares: a new Agg figure (no pyplot
state), saving a PNG or JSON atomically, reading the CSV files aerolpv writes,
and the cell edges of a grid for ``pcolormesh``."""

from __future__ import annotations

import csv
import json
import os

import matplotlib

matplotlib.use("Agg", force=False)

import numpy as np  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def new_figure(figsize, layout="constrained"):
    """A new :class:`~matplotlib.figure.Figure` with an Agg canvas attached, so
    that ``fig.savefig`` works without a display. ``layout=None`` for figures
    that call ``fig.tight_layout()`` themselves."""
    fig = Figure(figsize=figsize, layout=layout)
    FigureCanvasAgg(fig)
    return fig


def _replace_atomically(path, write):
    """Calls ``write(tmp)`` on a temporary file beside ``path``, then renames it
    to ``path``: a failure never leaves a truncated file."""
    path = os.fspath(path)
    root, ext = os.path.splitext(path)
    tmp = f"{root}.tmp-{os.getpid()}{ext}"
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def save_figure(fig, path, dpi):
    """Saves ``fig`` to ``path`` (PNG from its suffix) atomically."""
    _replace_atomically(path, lambda tmp: fig.savefig(tmp, dpi=dpi))


def save_json(data, path):
    """Writes ``data`` as indented, key-sorted JSON to ``path`` atomically."""
    def write(tmp):
        with open(tmp, "w") as f:
            json.dump(data, f, indent=2, sort_keys=True)
            f.write("\n")

    _replace_atomically(path, write)


def read_csv_rows(path, required=()):
    """(header, rows) of a CSV file with a header line, every row a dict of
    strings. ValueError when a ``required`` column is missing or there is no
    data row."""
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        header = list(reader.fieldnames or [])
        missing = [c for c in required if c not in header]
        if missing:
            raise ValueError(f"{path}: missing column(s) {', '.join(missing)}")
        rows = list(reader)
    if not rows:
        raise ValueError(f"{path}: no data rows")
    return header, rows


def read_csv_columns(path, required=()):
    """{column: values} of a CSV file: a float array for a numeric column
    (empty cells NaN), a list of strings for any other. ValueError as
    :func:`read_csv_rows`."""
    header, rows = read_csv_rows(path, required)
    columns = {}
    for name in header:
        cells = [r[name] for r in rows]
        try:
            columns[name] = np.array([float(c) if c not in ("", None) else np.nan for c in cells])
        except ValueError:
            columns[name] = cells
    return columns


def edges(centres):
    """Cell edges around sorted cell centres (half-way between neighbours)."""
    c = np.asarray(centres, dtype=float)
    if c.size == 1:
        return np.array([c[0] - 0.5, c[0] + 0.5])
    mid = 0.5 * (c[1:] + c[:-1])
    return np.concatenate(([c[0] - (mid[0] - c[0])], mid, [c[-1] + (c[-1] - mid[-1])]))


def nearest_index(values, value):
    """Index of the entry of ``values`` nearest to ``value`` (0 when it is None)."""
    if value is None:
        return 0
    return int(np.argmin(np.abs(np.asarray(values, dtype=float) - float(value))))
