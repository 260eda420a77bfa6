#!/usr/bin/env python3
"""Tension of every link of a sequence run against time, event times marked: the CSV that
`drogue run SEQUENCE.toml -o RUN.csv` writes (docs/multibody-case.md). One panel per link,
a riser's segments (RISER/segN) together in one panel; each event a dashed line labelled
with its name. Units from RUN.csv.units.

Usage: scripts/plot_sequence.py RUN.csv -o OUT.png [--t-range T0,T1] [--title TEXT]"""

import argparse
import csv
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_backend import pyplot  # noqa: E402

PANEL_HEIGHT = 1.5  # [in] per link panel


def read_run(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    units = {}
    if os.path.exists(path + ".units"):
        with open(path + ".units") as f:
            units = {r["column"]: r["unit"] for r in csv.DictReader(f)}
    return header, rows, units


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv")
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--t-range", help="T0,T1 [s]: the time axis' limits")
    parser.add_argument("--title")
    args = parser.parse_args()
    plt = pyplot("plot_sequence.py")

    header, rows, units = read_run(args.csv)
    t_col, event_col = header.index("t"), header.index("event")
    times = [float(r[t_col]) for r in rows]
    events = [(float(r[t_col]), r[event_col]) for r in rows
              if r[event_col] and not r[event_col].startswith("before:")]
    groups = {}  # link (or riser) -> its tension columns, in CSV order
    for i, name in enumerate(header):
        if name.endswith(".T"):
            groups.setdefault(name[:-2].split("/")[0], []).append(i)
    if not groups:
        sys.exit(f"{args.csv}: no link tension columns (NAME.T)")
    t_range = [float(v) for v in args.t_range.split(",")] if args.t_range else [times[0], times[-1]]

    fig, axes = plt.subplots(len(groups), 1, sharex=True, squeeze=False,
                             figsize=(9, 1.2 + PANEL_HEIGHT * len(groups)))
    for ax, (group, columns) in zip(axes[:, 0], groups.items()):
        for i in columns:
            # An empty field: the link does not exist in that phase (a gap in the line).
            values = [float(r[i]) if r[i] else math.nan for r in rows]
            label = header[i][:-2]
            ax.plot(times, values, linewidth=0.8, label=label if len(columns) > 1 else None)
        ax.set_ylabel(f"{group}\n[{units.get(header[columns[0]], '')}]", fontsize=8)
        ax.grid(True, alpha=0.3)
        if 1 < len(columns) <= 8:
            ax.legend(fontsize=6, ncol=4, loc="upper right")
        for t, _ in events:
            ax.axvline(t, color="grey", linestyle="--", linewidth=0.6)
    top = axes[0, 0]
    for t, name in events:
        if t_range[0] <= t <= t_range[1]:
            top.annotate(name, (t, 1.0), xycoords=("data", "axes fraction"), rotation=60,
                         fontsize=7, ha="left", va="bottom")
    axes[-1, 0].set_xlabel("t [s]")
    axes[-1, 0].set_xlim(*t_range)
    if args.title:
        fig.suptitle(args.title, fontsize=10, y=0.995)
    fig.tight_layout()
    fig.savefig(args.output, dpi=110)


if __name__ == "__main__":
    main()
