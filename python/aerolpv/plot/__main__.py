# SPDX-License-Identifier: Apache-2.0
"""The command line of the figures: ``python3 -m aerolpv.plot SUBCOMMAND ...``,
which the aerolpv CLI runs (reproduce, trim-map --plot, control-study).

  report DIR [--wait-for-go] [--jobs N] [--dpi D]   the figures of `aerolpv reproduce --out DIR`
  trim-map MAP.csv --out PNG [--altitude H] [--label T] [--dpi D]   a trim-map CSV
  states RUN.csv [MORE.csv ...] --out PNG [--labels a,b] [--title T]   simulation CSVs
  decomposition DECOMPOSITION.csv [-o PNG] [--rows alpha,q,speed,altitude]   a write_decomposition_csv file
  control-study DIR                                  the figures of `aerolpv control-study --out DIR`

Exit status 0 on success, 1 for an input file it cannot plot (one line on
standard error), 2 for bad arguments (and report: a bad results.json).
"""

import argparse
import sys

from . import _common, control_study, decomposition_plot, report, time_plot, trim_map_plot


def _trim_map(args):
    fig, info = trim_map_plot.map_figure(trim_map_plot.read_map(args.csv), args.altitude, args.label)
    _common.save_figure(fig, args.out, args.dpi)
    print(f"wrote {args.out}: h = {info['altitude_m']:g} m, {info['n_alpha']} x {info['n_speed']} points, "
          f"{info['acceptable_percent']:.2f} % acceptable")
    return 0


def _states(args):
    labels = args.labels.split(",") if args.labels else None
    fig = time_plot.states_figure(args.csv, labels, args.title)
    _common.save_figure(fig, args.out, 110)
    return 0


def _decomposition(args):
    rows = decomposition_plot.read_decomposition_csv(args.csv)
    fig = decomposition_plot.csv_figure(rows, args.rows.split(","))
    _common.save_figure(fig, args.output, 90)
    print(f"wrote {args.output}")
    return 0


def _control_study(args):
    control_study.draw_all(args.dir)
    return 0


def parser():
    """The argument parser of every subcommand."""
    ap = argparse.ArgumentParser(prog="python3 -m aerolpv.plot", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="subcommand", required=True, metavar="SUBCOMMAND")

    p = sub.add_parser("report", help="the figures of an `aerolpv reproduce` directory",
                       description=report.__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    report.add_arguments(p)
    p.set_defaults(run=report.main)

    p = sub.add_parser("trim-map", help="a trim-map CSV (aerolpv trim-map --out) as a PNG",
                       description=trim_map_plot.__doc__)
    p.add_argument("csv", help="trim-map CSV")
    p.add_argument("--out", required=True, help="output PNG")
    p.add_argument("--altitude", type=float, help="altitude to plot, m (default: the first in the file)")
    p.add_argument("--label", default="", help="extra text for the title, e.g. the aero model")
    p.add_argument("--dpi", type=int, default=150)
    p.set_defaults(run=_trim_map)

    p = sub.add_parser("states", help="the five states of simulation CSVs against time",
                       description=time_plot.__doc__)
    p.add_argument("csv", nargs="+", help="simulation CSV(s) (aerolpv simulate --out)")
    p.add_argument("--out", required=True, help="output PNG")
    p.add_argument("--labels", default="", help="comma-separated legend entries (default: the file names)")
    p.add_argument("--title", default="")
    p.set_defaults(run=_states)

    p = sub.add_parser("decomposition", help="a Function Substitution decomposition CSV as slices",
                       description=decomposition_plot.__doc__)
    p.add_argument("csv", help="write_decomposition_csv file")
    p.add_argument("-o", "--output", default="decomposition.png", help="output PNG")
    p.add_argument("--rows", default="alpha,q,speed,altitude", help="equation rows, comma-separated")
    p.set_defaults(run=_decomposition)

    p = sub.add_parser("control-study", help="the figures of an `aerolpv control-study` directory",
                       description=control_study.__doc__)
    p.add_argument("dir", help="the control-study output directory (reads data/, writes figures/)")
    p.set_defaults(run=_control_study)
    return ap


def main(argv=None):
    """Parses ``argv`` (default sys.argv[1:]) and runs the subcommand; returns the exit status."""
    args = parser().parse_args(argv)
    try:
        return args.run(args)
    except (OSError, ValueError, KeyError) as e:
        print(f"aerolpv.plot {args.subcommand}: {type(e).__name__}: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
