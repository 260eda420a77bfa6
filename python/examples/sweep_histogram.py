"""Runs a dispersion sweep from Python and plots the envelope of the tether tension over
time (min … max band, P50 and P99 of the samples at each output time), the histogram of the
peak tension with its P50 and the tolerance bound (drogue.design_bound) marked, and the peak against its time.

    PYTHONPATH=build/python python3 python/examples/sweep_histogram.py \\
        [SPEC] [-o out/python_sweep.png] [--threads 2] [--scheduler tcp://host:8786]

SPEC defaults to the Python tests' 240-sample sweep (the sample problem to 0.6 s)."""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import drogue  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_SPEC = os.path.join(HERE, "..", "tests", "data", "fast_sweep.toml")


def main():
    p = argparse.ArgumentParser(description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("spec", nargs="?", default=DEFAULT_SPEC)
    p.add_argument("-o", "--output", default="out/python_sweep.png")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--scheduler", help="run on this Dask scheduler instead of in-process")
    a = p.parse_args()

    if a.scheduler:
        samples, summary, envelopes = drogue.dask_sweep(a.spec, a.scheduler)
    else:
        samples, summary, envelopes = drogue.sweep(a.spec, threads=a.threads)
    metric = "quaternion.peak_TENS"
    stats = summary["metrics"][metric]
    ok = samples[samples["status"] == "ok"]

    fig, (band, hist, scatter) = plt.subplots(1, 3, figsize=(15, 4.2))
    t = envelopes["T"]
    band.fill_between(t, envelopes["TENS_min"], envelopes["TENS_max"], color="#c6d4ea",
                      label="min … max")
    band.plot(t, envelopes["TENS_P50"], color="#4c72b0", label="P50")
    band.plot(t, envelopes["TENS_P99"], color="#c44e52", linestyle="--", label="P99")
    band.set_xlabel("time [s]")
    band.set_ylabel(f"tether tension [{stats['unit']}]")
    band.set_title("envelope over the samples")
    band.legend()
    hist.hist(ok[metric], bins=30, color="#4c72b0", edgecolor="white")
    bound, percentile = drogue.design_bound(stats, "90%")
    hist.axvline(stats["P50"], color="k", linestyle="--", label=f"P50 = {stats['P50']:.4g}")
    hist.axvline(bound, color="k", linestyle=":",
                 label=f"{percentile} bound (90 %) = {bound:.4g}")
    hist.set_xlabel(f"peak tether tension [{stats['unit']}]")
    hist.set_ylabel("samples")
    hist.set_title(f"{summary['title'].strip()}: {summary['samples']} samples")
    hist.legend()
    scatter.plot(ok["quaternion.t_peak_TENS"], ok[metric], ".", alpha=0.6)
    scatter.set_xlabel("time of the peak [s]")
    scatter.set_ylabel(f"peak tether tension [{stats['unit']}]")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(a.output)), exist_ok=True)
    fig.savefig(a.output, dpi=110)
    print(f"{metric}: mean {stats['mean']:.6g}, {percentile} <= {bound:.6g} {stats['unit']} "
          f"with 90 % confidence over {stats['count']} samples; plot {a.output}")


if __name__ == "__main__":
    main()
