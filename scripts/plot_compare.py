#!/usr/bin/env python3
"""Plots of a `drogue compare` output directory (matplotlib, Agg backend).

Usage: plot_compare.py DIR

Reads DIR/legacy.csv, DIR/quaternion.csv (case units, 1974 names), DIR/differences.csv and
DIR/report.json, and writes into DIR:

  compare_attitude.png     THEE, PSIE, PHIE of both runs and the attitude difference
  compare_rates.png        OMXBE, OMYBE, OMZBE of both runs and the body-rate difference
  compare_trajectory.png   Z and V of both runs, the position and velocity differences
  compare_loads.png        TENS (or the forebody force) of both runs and its difference
  compare_differences.png  every difference series against its threshold (log scale)

The legacy run's freeze windows are shaded (and marked by a line: they are often only
milliseconds long) in every plot. Exit status 0 on success, 1 on bad use, 10 when matplotlib
is missing.
"""

import csv
import json
import math
import os
import sys

from plot_backend import pyplot  # noqa: E402 (a sibling module)

plt = pyplot("plot_compare.py")


class Columns:
    """Columns of a CSV by header name, each converted to a float list when first read (empty
    cells and 'nan' -> NaN): the plots read ~20 of the 107 columns, and converting them all
    was a tenth of the script's time."""

    def __init__(self, header, rows):
        self._index = {h: i for i, h in enumerate(header)}
        self._header = header
        self._rows = rows
        self._converted = {}

    def __iter__(self):
        return iter(self._header)

    def __contains__(self, name):
        return name in self._index

    def __getitem__(self, name):
        if name not in self._converted:
            i = self._index[name]
            col = []
            for row in self._rows:
                cell = row[i] if i < len(row) else ""
                try:
                    col.append(float(cell) if cell not in ("", "nan") else math.nan)
                except ValueError:
                    col.append(math.nan)
            self._converted[name] = col
        return self._converted[name]


def read_csv(path):
    """The CSV's Columns."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        return Columns(header, list(reader))


def units(path):
    """Column -> unit from the TrajectoryCsvWriter's `<csv>.units` file (if present)."""
    out = {}
    if os.path.exists(path):
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                out[row["column"]] = row["unit"]
    return out


def shade(ax, windows):
    for w in windows:
        ax.axvspan(w["t_enter_s"], w["t_exit_s"], color="tab:red", alpha=0.25, lw=0)
        ax.axvline(0.5 * (w["t_enter_s"] + w["t_exit_s"]), color="tab:red", alpha=0.4, lw=0.8,
                   ls=":")


def both(ax, leg, ref, name, unit, windows, style=("-", "--")):
    ax.plot(leg["T"], leg[name], style[0], label=f"{name} legacy", lw=1.2)
    ax.plot(ref["T"], ref[name], style[1], label=f"{name} quaternion", lw=1.0)
    ax.set_ylabel(f"{name} [{unit}]")
    shade(ax, windows)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="best")


def diff(ax, dif, key, quantities, windows, log=True):
    col = next(c for c in dif if c.startswith(key + "["))
    q = quantities[key]
    vals = dif[col]
    if log:
        vals = [v if v > 0 else math.nan for v in vals]
        ax.set_yscale("log")
    ax.plot(dif["T[s]"], vals, color="k", lw=1.0, label=f"|d {key}|")
    if q.get("applicable") and "threshold" in q:
        ax.axhline(q["threshold"], color="tab:orange", ls="--", lw=1.0, label="threshold")
    ax.set_ylabel(f"{key} [{q['unit']}]")
    shade(ax, windows)
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7, loc="best")


def main(argv):
    if len(argv) != 2 or not os.path.isdir(argv[1]):
        sys.stderr.write("usage: plot_compare.py DIR (a `drogue compare` output directory)\n")
        return 1
    d = argv[1]
    leg = read_csv(os.path.join(d, "legacy.csv"))
    ref = read_csv(os.path.join(d, "quaternion.csv"))
    dif = read_csv(os.path.join(d, "differences.csv"))
    with open(os.path.join(d, "report.json")) as f:
        rep = json.load(f)
    u = units(os.path.join(d, "legacy.csv.units"))
    windows = rep["freeze_windows"]
    quantities = {q["key"]: q for q in rep["quantities"]}
    title = rep["case"]["title"]
    written = []

    def save(fig, name):
        fig.suptitle(f"{title}: legacy (1974 Euler) vs quaternion reference"
                     + ("" if not windows else "  (freeze windows shaded)"), fontsize=10)
        # Fixed margins in inches: tight_layout measured every tick label and took half of
        # the script's time (2.0 of 4.2 s on the sample).
        h = fig.get_figheight()
        fig.subplots_adjust(left=0.1, right=0.98, bottom=0.55 / h, top=1 - 0.6 / h,
                            hspace=0.32)
        path = os.path.join(d, name)
        fig.savefig(path, dpi=110)
        plt.close(fig)
        written.append(name)

    def attitude():
        fig, axs = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
        for ax, name in zip(axs, ("THEE", "PSIE", "PHIE")):
            both(ax, leg, ref, name, u.get(name, "deg"), windows)
        diff(axs[3], dif, "attitude", quantities, windows)
        axs[3].set_xlabel("T [s]")
        save(fig, "compare_attitude.png")

    def rates():
        fig, axs = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
        for ax, name in zip(axs, ("OMXBE", "OMYBE", "OMZBE")):
            both(ax, leg, ref, name, u.get(name, "deg/s"), windows)
        diff(axs[3], dif, "body_rates", quantities, windows)
        axs[3].set_xlabel("T [s]")
        save(fig, "compare_rates.png")

    def trajectory():
        fig, axs = plt.subplots(4, 1, figsize=(9, 10), sharex=True)
        both(axs[0], leg, ref, "Z", u.get("Z", ""), windows)
        both(axs[1], leg, ref, "V", u.get("V", ""), windows)
        diff(axs[2], dif, "position", quantities, windows)
        diff(axs[3], dif, "velocity", quantities, windows)
        axs[3].set_xlabel("T [s]")
        save(fig, "compare_trajectory.png")

    def loads():
        load = "tension" if quantities["tension"]["applicable"] else "force"
        fig, axs = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
        if load == "tension":
            both(axs[0], leg, ref, "TENS", u.get("TENS", ""), windows)
        else:
            both(axs[0], leg, ref, "FZ", u.get("FZ", ""), windows)
        diff(axs[1], dif, load, quantities, windows)
        axs[1].set_xlabel("T [s]")
        save(fig, "compare_loads.png")

    def differences():
        keys = [q["key"] for q in rep["quantities"] if q["applicable"]]
        fig, axs = plt.subplots(len(keys), 1, figsize=(9, 2.0 * len(keys) + 1), sharex=True,
                                squeeze=False)
        for ax, key in zip(axs[:, 0], keys):
            diff(ax, dif, key, quantities, windows)
        axs[-1, 0].set_xlabel("T [s]")
        save(fig, "compare_differences.png")

    # The figures are independent and drawing them is most of the time: where fork exists,
    # a child draws three while this process draws the other two (about 22 and 10 axes).
    here, there = [differences, loads], [attitude, rates, trajectory]
    pid = os.fork() if hasattr(os, "fork") else -1
    if pid == 0:
        try:
            for figure in there:
                figure()
        except BaseException:
            os._exit(1)
        os._exit(0)
    for figure in here + (there if pid < 0 else []):
        figure()
    if pid > 0:
        _, status = os.waitpid(pid, 0)
        if status != 0:
            sys.stderr.write("plot_compare.py: drawing the attitude, rates or trajectory "
                             "figure failed\n")
            return 1
        written.extend(["compare_attitude.png", "compare_rates.png", "compare_trajectory.png"])
    print("plots: wrote " + ", ".join(os.path.join(d, n) for n in written))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
