"""Sweeps through the C++ sweep engine, in-process; chunks and their outputs."""

import collections
import io
import json
import os

from drogue import _args, _drogue


def _range(indices, total):
    """(first, last) of a contiguous index set: None (all), range(a, b) or (a, b)."""
    if indices is None:
        return 0, total
    if isinstance(indices, range):
        if indices.step != 1:
            raise _drogue.InputError(f"indices {indices}: must be contiguous (step 1)")
        return indices.start, indices.stop
    first, last = indices
    return int(first), int(last)


class SweepResult(collections.namedtuple("SweepResult", "samples summary envelopes")):
    """What a sweep gives: samples (DataFrame of samples.csv: index, status, the inputs,
    "<model>.<metric>" in case units, error; attrs["summary_text"] is summary.txt), summary
    (summary.json as a dict) and envelopes (DataFrame of envelopes.csv: T, n and per
    enveloped column <NAME>_min, _P50, _P99, _max in case units; None with envelopes=False).
    Unpacks as (samples, summary, envelopes)."""


def sweep_chunks(spec_path, model="quaternion", first=0, last=None, threads=1, envelopes=True):
    """Runs samples first … last − 1 of the spec (the GIL released): a SweepChunk, which
    pickles bit-exactly (metrics and envelope traces). The unit of work of a distributed
    sweep."""
    return _drogue.run_sweep_chunk(os.path.abspath(spec_path), model, threads, first,
                                   -1 if last is None else last, envelopes)


def _read_csv(text):
    import pandas as pd

    return pd.read_csv(io.StringIO(text), float_precision="round_trip", keep_default_na=False,
                       na_values=[""])


def sweep_frames(spec_path, model, chunks, output_dir=None, sensitivities=False, keep=0,
                 keep_index=(), sensitivities_all_samples=False):
    """The SweepResult of contiguous chunks, from the same report code as `drogue sweep`.
    With output_dir, writes samples.csv, summary.json, summary.txt and envelopes.csv there,
    byte-identical to the CLI's; sensitivities, keep and keep_index as `drogue sweep
    --sensitivities --keep K --keep-index I,J` (kept trajectories: the whole sweep only,
    into output_dir/trajectories; summary["kept"] lists their paths);
    sensitivities_all_samples as `--sensitivities all-samples` (the whole sweep only:
    summary["sample_sensitivities"] holds the linearized importance beside rho)."""
    chunks = list(chunks)
    trajectories = os.path.join(output_dir, "trajectories") if output_dir is not None else ""
    if trajectories and (keep or keep_index):
        os.makedirs(trajectories, exist_ok=True)
    texts = _drogue.sweep_outputs(os.path.abspath(spec_path), model, chunks, sensitivities,
                                  keep, list(keep_index), trajectories, sensitivities_all_samples)
    first = min((c.first for c in chunks), default=0)
    return _frames(texts, first, output_dir)


def _frames(texts, first, output_dir):
    """The SweepResult of a sweep's output texts (first: the index of its first sample),
    written to output_dir when given."""
    samples = _read_csv(texts["samples.csv"])
    if first:
        samples["index"] += first
    samples["error"] = samples["error"].fillna("").astype(str)
    summary = json.loads(texts["summary.json"])
    if texts["kept"]:
        summary["kept"] = list(texts["kept"])
    samples.attrs["summary_text"] = texts["summary.txt"]
    envelopes = None if texts["envelopes.csv"] is None else _read_csv(texts["envelopes.csv"])
    if output_dir is not None:
        os.makedirs(output_dir, exist_ok=True)
        files = {name: texts[name] for name in
                 ("samples.csv", "summary.json", "summary.txt", "envelopes.csv")
                 if texts[name] is not None}
        if first:  # a part of the sweep: its own indices
            files["samples.csv"] = samples.to_csv(index=False)
        for name, text in files.items():
            with open(os.path.join(output_dir, name), "w", encoding="utf-8") as f:
                f.write(text)
    return SweepResult(samples, summary, envelopes)


def sweep(spec_path, threads=1, model="quaternion", indices=None, output_dir=None,
          envelopes=True, sensitivities=False, keep=0, keep_index=(), added_mass_terms="listing",
          resolve_risers=False):
    """Runs a dispersion spec like `drogue sweep SPEC --threads N --model M` (the C++ thread
    pool, the GIL released). indices: None (all samples) or a contiguous part, range(a, b)
    or (a, b); sample i is the same whichever part it is run in. envelopes=False is
    --no-envelopes. Returns a SweepResult (samples, summary, envelopes): see sweep_frames.

    A spec whose base is a sequence case runs whole (indices None, model "quaternion": the
    multibody formulation) by the command line's stages: its envelopes are the first body's
    altitude and every link's tension; sensitivities are central differences of perturbed
    runs (summary["sensitivities"]["method"] says so); keep as --keep; added_mass_terms
    ("listing" or "density-rate") reaches its canopies' apparent mass as `drogue sweep
    --added-mass-terms` does. A pair spec takes "listing" only. resolve_risers (a sequence
    spec only) as `drogue sweep --resolve-risers`: every sample's beaded risers resolved
    throughout."""
    spec_path = _args.path("spec_path", spec_path)
    threads = _args.integer("threads", threads)
    model = _args.text("model", model)
    envelopes = _args.flag("envelopes", envelopes)
    # sensitivities: False, True (the base case's) or "all-samples" (every sample's too).
    if isinstance(sensitivities, str) and sensitivities != "all-samples":
        raise _drogue.InputError(f"sensitivities {sensitivities!r}: expected False, True or "
                                 "'all-samples'")
    all_samples = sensitivities == "all-samples"
    sensitivities = True if all_samples else _args.flag("sensitivities", sensitivities)
    keep = _args.integer("keep", keep)
    added_mass_terms = _args.text("added_mass_terms", added_mass_terms)
    resolve_risers = _args.flag("resolve_risers", resolve_risers)
    if _drogue.is_sequence_sweep(os.path.abspath(spec_path)):
        if indices is not None:
            raise _drogue.InputError("indices: a sequence spec's sweep runs whole (indices=None)")
        if all_samples:
            raise _drogue.InputError("sensitivities 'all-samples': a sequence spec's sensitivities "
                                     "are central differences at the base case only")
        trajectories = os.path.join(output_dir, "trajectories") if output_dir is not None else ""
        if trajectories and (keep or keep_index):
            os.makedirs(trajectories, exist_ok=True)
        texts = _drogue.sequence_sweep(os.path.abspath(spec_path), model, threads, envelopes,
                                       sensitivities, keep, [int(i) for i in keep_index],
                                       trajectories, added_mass_terms, resolve_risers)
        return _frames(texts, 0, output_dir)
    _drogue.refuse_pair_sweep_options(os.path.abspath(spec_path), added_mass_terms,
                                      resolve_risers)
    total = _drogue.sweep_sample_count(os.path.abspath(spec_path))
    first, last = _range(indices, total)
    chunk = sweep_chunks(spec_path, model, first, last, threads, envelopes)
    return sweep_frames(spec_path, model, [chunk], output_dir, sensitivities, keep, keep_index,
                        all_samples)


def design_bound(stats, confidence="90%"):
    """The one-sided tolerance bound (Wilks) of the most extreme percentile a metric's samples
    support at `confidence` ("90%" or "95%"): (value, percentile) from the metric's entry in
    summary.json, e.g. summary["metrics"]["quaternion.peak_TENS"]. Upper bounds of P99.865,
    P99, P95 (lower ones of P0.135, P1, P5 for a minimum such as min_Z), the first with a
    value. Raises ValueError naming the counts needed when n supports none."""
    key = "lower_tolerance_bounds" if stats.get("tail") == "lower" else "upper_tolerance_bounds"
    bounds = stats[key]
    reasons = []
    for percentile in sorted(bounds, key=lambda p: -abs(float(p[1:]) - 50.0)):
        bound = bounds[percentile][confidence]
        if bound["value"] is not None:
            return bound["value"], percentile
        reasons.append(bound["reason"])
    raise ValueError("; ".join(reasons))
