#!/usr/bin/env python3
"""Log-log plot of the convergence study of docs/convergence.md: the decelerator's final
position error against derivative evaluations, one line per integrator and event choice,
from the CSV that tests/benchmarks/tethered_pair_convergence writes.

Usage: scripts/plot_convergence.py CONVERGENCE.csv OUT.png"""

import csv
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_backend import pyplot  # noqa: E402

EVENTS = {0: "no events", 1: "stretch", 2: "stretch + clamp"}
FLOOR = 1e-12  # [m] errors below the reference's own (7.4e-10 m) drawn at this floor


def main(src, dst):
    plt = pyplot("plot_convergence.py")
    series = {}
    with open(src) as f:
        for row in csv.DictReader(f):
            key = (row["integrator"], int(row["events"]))
            series.setdefault(key, []).append(
                (float(row["evaluations"]), max(float(row["error_m"]), FLOOR)))
    fig, ax = plt.subplots(figsize=(8, 5))
    for (integrator, events), points in sorted(series.items()):
        points.sort()
        ax.loglog([e for e, _ in points], [err for _, err in points], marker="o", markersize=3,
                  linestyle="-" if integrator.startswith("DP") else "--",
                  label=f"{integrator}, {EVENTS[events]}")
    ax.axhline(1e-6, color="black", linewidth=0.8, linestyle=":", label="1e-6 m")
    ax.set_xlabel("derivative evaluations")
    ax.set_ylabel("final decelerator position error [m]")
    ax.set_title("tethered pair, 10 s: accuracy against cost")
    ax.grid(True, which="major", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(dst, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
