"""Sweeps through the C++ sweep engine, in-process; chunks and their outputs."""

import io
import json
import os

from drogue import _drogue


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


def sweep_chunks(spec_path, model="quaternion", first=0, last=None, threads=1):
    """Runs samples first … last − 1 of the spec (the GIL released): a SweepChunk, which
    pickles bit-exactly. The unit of work of a distributed sweep."""
    return _drogue.run_sweep_chunk(os.path.abspath(spec_path), model, threads, first,
                                   -1 if last is None else last)


def sweep_frames(spec_path, model, chunks, output_dir=None):
    """(samples DataFrame, summary dict) of contiguous chunks, from the same report code as
    `drogue sweep`: samples.csv's columns (index, status, inputs, "<model>.<metric>" in case
    units, error) and summary.json's content. samples.attrs["summary_text"] is summary.txt.
    With output_dir, writes samples.csv, summary.json and summary.txt there as the CLI does."""
    import pandas as pd

    csv_text, json_text, txt = _drogue.sweep_outputs(os.path.abspath(spec_path), model,
                                                     list(chunks))
    samples = pd.read_csv(io.StringIO(csv_text), float_precision="round_trip",
                          keep_default_na=False, na_values=[""])
    first = min((c.first for c in chunks), default=0)
    if first:
        samples["index"] += first
    samples["error"] = samples["error"].fillna("").astype(str)
    summary = json.loads(json_text)
    samples.attrs["summary_text"] = txt
    if output_dir is not None:
        os.makedirs(output_dir, exist_ok=True)
        files = {"samples.csv": csv_text, "summary.json": json_text, "summary.txt": txt}
        if first:  # a part of the sweep: its own indices
            files["samples.csv"] = samples.to_csv(index=False)
        for name, text in files.items():
            with open(os.path.join(output_dir, name), "w", encoding="utf-8") as f:
                f.write(text)
    return samples, summary


def sweep(spec_path, threads=1, model="quaternion", indices=None, output_dir=None):
    """Runs a dispersion spec like `drogue sweep SPEC --threads N --model M` (the C++ thread
    pool, the GIL released). indices: None (all samples) or a contiguous part, range(a, b)
    or (a, b); sample i is the same whichever part it is run in. Returns (samples, summary):
    see sweep_frames."""
    total = _drogue.sweep_sample_count(os.path.abspath(spec_path))
    first, last = _range(indices, total)
    chunk = sweep_chunks(spec_path, model, first, last, threads)
    return sweep_frames(spec_path, model, [chunk], output_dir)
