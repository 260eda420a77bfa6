#!/usr/bin/env python3
"""Plots of a `drogue sweep` output directory (matplotlib, Agg backend).

Usage: plot_sweep.py DIR

Reads DIR/samples.csv, DIR/summary.json and (when present) DIR/envelopes.csv, and writes
into DIR:

  sweep_histograms.png    a histogram of every metric (samples that have it)
  sweep_envelopes.png     min-max, P50 and P99 bands over time of each enveloped column
  sweep_scatter_<M>.png   metric M against each input, panels ordered by |Spearman rho|
                          (the rank correlations are drogue's, from summary.json)

Exit status 0 on success, 1 on bad use, 2 when matplotlib is missing.
"""

import csv
import json
import math
import os
import sys

from plot_backend import pyplot  # noqa: E402 (a sibling module)

plt = pyplot("plot_sweep.py")


def read_csv(path):
    """Columns of a CSV by header name, as lists of floats (empty cells -> NaN), and the
    header order. Non-numeric columns (status, error) are kept as strings."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        cols = {h: [] for h in header}
        for row in reader:
            for h, v in zip(header, row):
                try:
                    cols[h].append(float(v) if v != "" else math.nan)
                except ValueError:
                    cols[h].append(v)
    return header, cols


def finite(values):
    return [v for v in values if isinstance(v, float) and math.isfinite(v)]


def grid(n):
    ncols = min(n, 4)
    return (n + ncols - 1) // ncols, ncols


def main():
    if len(sys.argv) != 2:
        sys.stderr.write(__doc__)
        return 1
    out = sys.argv[1]
    header, samples = read_csv(os.path.join(out, "samples.csv"))
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    metrics = list(summary["metrics"].keys())
    inputs = [h for h in header[2:] if h not in metrics and h != "error"]
    units = {m: summary["metrics"][m]["unit"] for m in metrics}
    # Metrics with a spread (a constant or empty one has nothing to show).
    shown = [m for m in metrics if len(set(finite(samples[m]))) > 1]

    rows, cols = grid(len(shown))
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 2.8 * rows), squeeze=False)
    for ax, m in zip(axes.flat, shown):
        ax.hist(finite(samples[m]), bins=30, color="tab:blue", alpha=0.8)
        ax.set_title(m, fontsize=8)
        ax.set_xlabel(units[m], fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(shown):]:
        ax.axis("off")
    fig.suptitle("%s: %d samples" % (summary.get("title", ""), summary["samples"]))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sweep_histograms.png"), dpi=90)
    plt.close(fig)

    env_path = os.path.join(out, "envelopes.csv")
    if os.path.exists(env_path):
        eh, env = read_csv(env_path)
        names = [h[:-4] for h in eh if h.endswith("_min")]
        fig, axes = plt.subplots(len(names), 1, figsize=(8, 2.4 * len(names)), squeeze=False)
        t = env["T"]
        for ax, name in zip(axes.flat, names):
            ax.fill_between(t, env[name + "_min"], env[name + "_max"], color="tab:blue",
                            alpha=0.2, label="min-max")
            ax.plot(t, env[name + "_P50"], color="tab:blue", lw=1, label="P50")
            ax.plot(t, env[name + "_P99"], color="tab:red", lw=1, label="P99")
            ax.set_ylabel(name)
            ax.grid(alpha=0.3)
        axes.flat[0].legend(fontsize=8, loc="upper right")
        axes.flat[-1].set_xlabel("T [s]")
        fig.suptitle("envelopes over the samples (each point: the samples with a row there)")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "sweep_envelopes.png"), dpi=90)
        plt.close(fig)

    rho = summary.get("rank_correlations", {})
    for m in shown:
        ranked = [k for k in rho.get(m, {}).keys() if k in inputs] or inputs
        fig, axes = plt.subplots(1, len(ranked), figsize=(3.2 * len(ranked), 3), squeeze=False)
        for ax, k in zip(axes.flat, ranked):
            ax.plot(samples[k], samples[m], ".", ms=2, color="tab:blue")
            r = rho.get(m, {}).get(k)
            ax.set_title("%s\nrho = %s" % (k, "n/a" if r is None else "%+.3f" % r), fontsize=8)
            ax.tick_params(labelsize=7)
        axes.flat[0].set_ylabel("%s [%s]" % (m, units[m]), fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "sweep_scatter_%s.png" % m.replace(".", "_")), dpi=80)
        plt.close(fig)
    print("plots: %s/sweep_histograms.png, sweep_envelopes.png, sweep_scatter_*.png (%d)"
          % (out, len(shown)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
