#!/usr/bin/env python3
"""Plot the five states of one or more aerolpv simulation CSVs against time.

Usage: plot_states.py RUN.csv [MORE.csv ...] --out FIG.png [--labels a,b] [--title T]
Panels: alpha (deg), q (deg/s), V (m/s), theta (deg), h (m), as in the paper.
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

PANELS = [
    ("alpha_deg", r"$\alpha$ (deg)"),
    ("q_deg_s", "q (deg/s)"),
    ("speed_m_s", "V (m/s)"),
    ("theta_deg", r"$\theta$ (deg)"),
    ("altitude_m", "h (m)"),
]


def read_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"plot_states.py: {path}: no samples")
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("csv", nargs="+")
    ap.add_argument("--out", required=True)
    ap.add_argument("--labels", default="")
    ap.add_argument("--title", default="")
    args = ap.parse_args()
    labels = args.labels.split(",") if args.labels else [os.path.basename(p) for p in args.csv]
    runs = [read_csv(p) for p in args.csv]
    fig, axes = plt.subplots(len(PANELS), 1, figsize=(8, 10), sharex=True)
    styles = ["-", "--", "-.", ":"]
    for i, (run, label) in enumerate(zip(runs, labels)):
        for ax, (key, ylabel) in zip(axes, PANELS):
            ax.plot(run["time_s"], run[key], styles[i % len(styles)], lw=1.6, label=label)
            ax.set_ylabel(ylabel)
            ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("time (s)")
    if len(runs) > 1:
        axes[0].legend(loc="best", fontsize=9)
    if args.title:
        fig.suptitle(args.title, fontsize=11)
    fig.tight_layout()
    tmp = args.out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, args.out)


if __name__ == "__main__":
    main()
