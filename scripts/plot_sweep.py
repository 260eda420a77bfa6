#!/usr/bin/env python3
"""Plots of a `drogue sweep` output directory (matplotlib, Agg backend).

Usage: plot_sweep.py DIR [--all] [--when-ready]

Reads DIR/samples.csv, DIR/summary.json and (when present) DIR/envelopes.csv, and writes
into DIR:

  sweep_histograms.png    a histogram of every metric (samples that have it), the failed
                          samples counted beside it, and for the peak tension its P99.865
                          (or the highest supported) 90 % tolerance bound marked
  sweep_envelopes.png     min-max, P50 and P99 bands over time of each enveloped column
  sweep_scatter.png       each model's peak tension against the inputs that drive it
                          (the four with the largest |Spearman rho|, drogue's, summary.json)
  sweep_convergence.png   the peak tension's percentiles and tolerance bounds against the
                          sample count (summary.json's "convergence")
  with --all, also sweep_scatter_<M>.png: every metric M against each input

A default sweep draws four figures, not one per metric (the per-metric scatters were most
of the plotting time). The histograms, the dearest figure, are drawn in a forked second
process while this one draws the rest (the sweep is over: both cores are free). With
--when-ready the script loads matplotlib, then waits for the line "draw" on its standard
input (drogue starts it before the samples run, tools/drogue/plotting.h: PlotJob); end of
input without it, or an interrupt while waiting, exits 0 having drawn nothing.

Exit status 0 on success, 1 on bad use, 10 when matplotlib is missing (plot_backend.py).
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


def design_bound(stats):
    """The highest quantile whose 90 % upper tolerance bound has a value: (name, bound)."""
    bounds = stats.get("upper_tolerance_bounds", {})
    for name in ("P99.865", "P99", "P95"):
        b = bounds.get(name, {}).get("90%")
        if b and b.get("value") is not None:
            return name, b
    return None, None


def scatter(out, samples, inputs, rho, metrics, units, name, dpi):
    """Each metric in `metrics` (one row each) against its inputs ranked by |rho|."""
    ranked = {m: ([k for k in rho.get(m, {}).keys() if k in inputs] or inputs)[:4]
              for m in metrics}
    ncols = max(len(r) for r in ranked.values())
    fig, axes = plt.subplots(len(metrics), ncols, figsize=(3.2 * ncols, 3 * len(metrics)),
                             squeeze=False)
    for row, m in zip(axes, metrics):
        for ax, k in zip(row, ranked[m]):
            ax.plot(samples[k], samples[m], ".", ms=2, color="tab:blue")
            r = rho.get(m, {}).get(k)
            ax.set_title("%s\nrho = %s" % (k, "n/a" if r is None else "%+.3f" % r), fontsize=8)
            ax.tick_params(labelsize=7)
        for ax in row[len(ranked[m]):]:
            ax.axis("off")
        row[0].set_ylabel("%s [%s]" % (m, units[m]), fontsize=8)
    layout(fig, top=1 - 0.45 / (3 * len(metrics)))
    fig.savefig(os.path.join(out, name), dpi=dpi)
    plt.close(fig)


def convergence(out, summary):
    """sweep_convergence.png from summary.json's convergence table (if any)."""
    table = summary.get("convergence", {})
    if not table:
        return False
    fig, axes = plt.subplots(1, len(table), figsize=(5 * len(table), 3.4), squeeze=False)
    for ax, (m, rows) in zip(axes.flat, table.items()):
        n = [r["n"] for r in rows]
        for key, style in (("P99", "-"), ("P99.865", "-"), ("P99@90%", "--"),
                           ("P99.865@90%", "--")):
            pts = [(k, r[key]) for k, r in zip(n, rows) if r.get(key) is not None]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], style, marker=".", label=key)
        ax.set_xscale("log")
        ax.set_xlabel("samples n (the first n)")
        ax.set_ylabel(summary["metrics"][m]["unit"])
        ax.set_title(m, fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    layout(fig, top=0.9, left=0.2 / len(table))
    fig.savefig(os.path.join(out, "sweep_convergence.png"), dpi=90)
    plt.close(fig)
    return True


def layout(fig, top=0.9, left=0.07):
    """Fixed margins: tight_layout measured every label's extent and cost more than all the
    drawing (3.2 of 8.7 s for the default figures of a 1000-sample sweep, under cProfile)."""
    fig.subplots_adjust(left=left, right=0.98, bottom=0.08, top=top, wspace=0.35, hspace=0.75)


def grid(n):
    ncols = min(n, 4)
    return (n + ncols - 1) // ncols, ncols


def histograms(out, samples, summary, shown, units):
    """sweep_histograms.png: every shown metric's histogram."""
    rows, cols = grid(len(shown))
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 2.8 * rows), squeeze=False)
    for ax, m in zip(axes.flat, shown):
        # One filled outline, not 30 bars: a bar is an artist of its own to draw.
        ax.hist(finite(samples[m]), bins=30, histtype="stepfilled", color="tab:blue", alpha=0.8)
        stats = summary["metrics"][m]
        title = m if not stats.get("failed") else "%s (%d failed)" % (m, stats["failed"])
        if m.endswith(".peak_TENS"):
            name, bound = design_bound(stats)
            if bound is not None:
                ax.axvline(bound["value"], color="tab:red", lw=1)
                title += "\n%s%s 90%% bound (r = %d)" % (
                    ">= " if bound["standing"] == "at_least" else "", name, bound["order"])
        ax.set_title(title, fontsize=8)
        ax.set_xlabel(units[m], fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[len(shown):]:
        ax.axis("off")
    fig.suptitle("%s: %d samples" % (summary.get("title", ""), summary["samples"]))
    layout(fig, top=1 - 0.9 / (2.8 * rows))
    fig.savefig(os.path.join(out, "sweep_histograms.png"), dpi=90)
    plt.close(fig)
    return ["sweep_histograms.png"]


def envelopes(out):
    """sweep_envelopes.png from envelopes.csv, when the sweep wrote one."""
    env_path = os.path.join(out, "envelopes.csv")
    if not os.path.exists(env_path):
        return []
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
    layout(fig, top=1 - 0.5 / (2.4 * len(names)))
    fig.savefig(os.path.join(out, "sweep_envelopes.png"), dpi=90)
    plt.close(fig)
    return ["sweep_envelopes.png"]


def in_two_processes(first, rest):
    """Runs `first` in a forked child and `rest` here; their lists of drawn files, first's
    before rest's. A failure of either is this script's failure (status 1)."""
    if not hasattr(os, "fork"):
        return first() + rest()
    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:  # the child: draw, report the names, and leave without Python's clean-up
        os.close(read_end)
        status = 1
        try:
            os.write(write_end, json.dumps(first()).encode())
            status = 0
        except BaseException as e:  # noqa: BLE001 (reported, then the status says it)
            sys.stderr.write("plot_sweep.py: %s\n" % e)
        finally:
            os._exit(status)
    os.close(write_end)
    try:
        drawn_here = rest()
    finally:
        with os.fdopen(read_end, "rb") as f:
            reported = f.read()
        _, raw = os.waitpid(pid, 0)
    if os.waitstatus_to_exitcode(raw) != 0:
        raise RuntimeError("the histograms could not be drawn")
    return json.loads(reported.decode()) + drawn_here


def wait_until_ready():
    """--when-ready: True once the line "draw" arrives; False at end of input or interrupt."""
    try:
        return sys.stdin.readline().strip() == "draw"
    except KeyboardInterrupt:
        return False


def main():
    args = sys.argv[1:]
    flags = [a for a in args[1:] if a in ("--all", "--when-ready")]
    if not args or len(flags) != len(args) - 1 or len(set(flags)) != len(flags):
        sys.stderr.write(__doc__)
        return 1
    if "--when-ready" in flags and not wait_until_ready():
        return 0
    out = args[0]
    header, samples = read_csv(os.path.join(out, "samples.csv"))
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    metrics = list(summary["metrics"].keys())
    inputs = [h for h in header[2:] if h not in metrics and h != "error"]
    units = {m: summary["metrics"][m]["unit"] for m in metrics}
    # Metrics with a spread (a constant or empty one has nothing to show; one below its
    # resolution is rounding noise, summary.json's not_ranked_below_resolution).
    noise = set(summary.get("not_ranked_below_resolution", []))
    shown = [m for m in metrics if m not in noise and len(set(finite(samples[m]))) > 1]
    rho = summary.get("rank_correlations", {})
    tension = [m for m in shown if m.endswith(".peak_TENS")] or shown[:1]

    def rest():
        drawn = envelopes(out)
        if tension and inputs:
            scatter(out, samples, inputs, rho, tension, units, "sweep_scatter.png", 80)
            drawn.append("sweep_scatter.png")
        if convergence(out, summary):
            drawn.append("sweep_convergence.png")
        if "--all" in flags:
            for m in shown:
                scatter(out, samples, inputs, rho, [m], units,
                        "sweep_scatter_%s.png" % m.replace(".", "_"), 80)
            drawn.append("sweep_scatter_*.png (%d)" % len(shown))
        return drawn

    drawn = in_two_processes(lambda: histograms(out, samples, summary, shown, units), rest)
    print("plots: %s/%s" % (out, ", ".join(drawn)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
