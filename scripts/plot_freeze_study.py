#!/usr/bin/env python3
"""Plots a `drogue study freeze` table: freeze-window attitude and rate error growth against
EPSI (one line per initial pitch rate) and against the passage rate (one line per EPSI).
Usage: plot_freeze_study.py DIR   (reads DIR/freeze_study.csv, writes DIR/freeze_study.png)"""
import csv
import sys
from collections import defaultdict

from plot_backend import pyplot  # noqa: E402 (a sibling module)

plt = pyplot("plot_freeze_study.py")


def main(directory):
    with open(f"{directory}/freeze_study.csv", newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["window"] not in ("", "0")]
    if not rows:
        print("plot_freeze_study: no freeze window in the table; nothing to plot")
        return 0
    key = {k.split("[")[0]: k for k in rows[0]}

    def val(r, name):
        v = r[key[name]]
        return float(v) if v else float("nan")

    fig, axes = plt.subplots(2, 2, figsize=(11, 8))
    for col, (metric, label) in enumerate(
        [("attitude_growth", "attitude error growth"), ("rates_growth", "rate error growth")]
    ):
        by_rate = defaultdict(list)
        by_epsi = defaultdict(list)
        for r in rows:
            if r["window"] != "1":
                continue
            by_rate[val(r, "initial_pitch_rate")].append((val(r, "EPSI"), abs(val(r, metric))))
            by_epsi[val(r, "EPSI")].append((val(r, "passage_rate"), abs(val(r, metric))))
        unit = key[metric][len(metric):]
        ax = axes[0][col]
        for rate, pts in sorted(by_rate.items()):
            pts.sort()
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=f"rate0 {rate:g}")
        ax.set_xlabel("EPSI")
        ax.set_ylabel(f"{label} {unit}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        ax = axes[1][col]
        for epsi, pts in sorted(by_epsi.items()):
            pts.sort()
            ax.loglog([p[0] for p in pts], [p[1] for p in pts], "s-", label=f"EPSI {epsi:g}")
        ax.set_xlabel("pitch rate at passage " + key["passage_rate"][len("passage_rate"):])
        ax.set_ylabel(f"{label} {unit}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("1974 freeze window: error caused by holding the accelerations (first window)")
    fig.tight_layout()
    out = f"{directory}/freeze_study.png"
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "."))
