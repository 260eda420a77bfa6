# %% [markdown]
# # Recovery loads from Python
#
# A notebook in the percent format (`# %%` cells: Jupyter with jupytext, VS Code, Spyder),
# also a plain script, which the test suite runs (python/tests/test_examples.py):
#
#     python3 python/examples/sequence_loads.py [OUTPUT_DIR]     (default out/sequence_loads)
#
# It runs the 1974 sample (the report's deck) and the SRB-like recovery sequence, plots their
# loads with the events marked, and draws a small dispersion's histogram of the peak tether
# tension with its tolerance bound. Needs drogue installed (`pip install .`, docs/python.md)
# and matplotlib.

# %%
import os
import sys

import matplotlib

if "ipykernel" not in sys.modules:
    matplotlib.use("Agg")  # a script writes PNGs; a notebook shows the figures inline
import matplotlib.pyplot as plt  # noqa: E402

import drogue  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.abspath(os.path.join(HERE, "..", ".."))
OUT = sys.argv[1] if len(sys.argv) > 1 and "ipykernel" not in sys.modules else "out/sequence_loads"
os.makedirs(OUT, exist_ok=True)


def save(fig, name):
    path = os.path.join(OUT, name)
    fig.savefig(path, dpi=100)
    print("wrote", path)


def mark_events(ax, events):
    """A vertical line and a label at each event's time (drogue.run's df.attrs["events"])."""
    for e in events:
        ax.axvline(e["t"], color="0.5", linestyle=":", linewidth=1)
        ax.annotate(e["name"], (e["t"], 1.0), xycoords=("data", "axes fraction"),
                    rotation=90, va="top", ha="right", fontsize=7, color="0.3")


# %% [markdown]
# ## The 1974 sample: 54-ft drogue deployment, both formulations
#
# The deck of NASA-CR-120261's sample problem, run by the legacy Euler-angle program and the
# quaternion formulation. Its "events" are the line stretch (first tether load) and the peak.

# %%
sample = drogue.load_case(os.path.join(REPO, "data", "sample", "sample_54ft_drogue.deck"))
pair = drogue.run(sample, model="both")
unit = pair["quaternion"].attrs["units"]["TENS"]
fig, ax = plt.subplots(figsize=(9, 4))
for model, df in pair.items():
    ax.plot(df["T"], df["TENS"], label=model)
q = pair["quaternion"]
loaded = q[q["TENS"] > 0]
sample_events = [{"name": "line stretch", "t": float(loaded["T"].iloc[0])},
                 {"name": "peak", "t": float(q.loc[q["TENS"].idxmax(), "T"])}]
mark_events(ax, sample_events)
ax.set_xlabel("time [s]")
ax.set_ylabel(f"tether tension TENS [{unit}]")
ax.set_title(sample.title.strip())
ax.legend()
fig.tight_layout()
save(fig, "sample_tension.png")
print(f"sample: peak TENS {q['TENS'].max():.6g} {unit} (quaternion), "
      f"{pair['legacy']['TENS'].max():.6g} {unit} (legacy)")

# %% [markdown]
# ## The SRB-like recovery sequence
#
# Pilot, reefed drogue, disreef, drogue release, three mains with two disreefs: one
# multibody run whose phases change at the events (data/sequences/srb_recovery.toml). The
# rows are the columns of `drogue run`'s CSV; the events come with their located times.

# %%
srb = drogue.run(os.path.join(REPO, "data", "sequences", "srb_recovery.toml"))
force = srb.attrs["units"]["pilot_bridle.T"]
links = {"pilot bridle": "pilot_bridle.T", "drogue riser": "drogue_riser/seg1.T",
         "main riser": "main_riser/seg1.T"}
fig, ax = plt.subplots(figsize=(10, 4.5))
for label, column in links.items():
    ax.plot(srb["t"], srb[column], label=label)
mark_events(ax, srb.attrs["events"])
ax.set_xlabel("time [s]")
ax.set_ylabel(f"link tension [{force}]")
ax.set_title(srb.attrs["summary"]["title"])
ax.legend(loc="upper right")
fig.tight_layout()
save(fig, "srb_tensions.png")
print(srb.attrs["summary_text"], end="")

# %% [markdown]
# ## A dispersion and its tolerance bound
#
# 240 Latin-hypercube samples of the sample problem to 0.6 s (python/tests/data/
# fast_sweep.toml): the histogram of the peak tether tension with its one-sided upper
# tolerance bound (Wilks) marked: the highest percentile the samples support.


# %%
samples, summary, envelopes = drogue.sweep(
    os.path.join(REPO, "python", "tests", "data", "fast_sweep.toml"), threads=2)
metric = "quaternion.peak_TENS"
stats = summary["metrics"][metric]
ok = samples[samples["status"] == "ok"]
bound, percentile = drogue.design_bound(stats, "90%")  # 240 samples: P99 (P99.865 needs 1705)
bound_label = f"{percentile} bound at 90 % confidence"
fig, ax = plt.subplots(figsize=(7, 4))
ax.hist(ok[metric], bins=30, color="#4c72b0", edgecolor="white")
ax.axvline(bound, color="#c44e52", linestyle="--", label=f"{bound_label} = {bound:.5g}")
ax.set_xlabel(f"peak tether tension [{stats['unit']}]")
ax.set_ylabel("samples")
ax.set_title(f"{summary['samples']} samples")
ax.legend()
fig.tight_layout()
save(fig, "dispersion_histogram.png")
print(f"{metric}: {len(ok)} samples, {bound_label} {bound:.6g} {stats['unit']}")
