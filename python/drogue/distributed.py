"""Sweeps on a Dask cluster (distributed): the samples cut into chunks of contiguous
indices, one Dask task per chunk running the C++ engine on its worker, the chunks gathered
and reported by the same code as the in-process sweep. Sample i's inputs depend only on the
spec's seed and i, so the result is bit-identical to drogue.sweep of the same spec.

The spec (and the base case it names) must be readable at the same path on every worker
(a shared file system), and `drogue` importable there (PYTHONPATH)."""

import math
import os

from drogue import _drogue
from drogue.sweeps import sweep_frames


def run_chunk(spec_path, model, first, last, envelopes=True):
    """One task: samples first … last − 1 on one thread of the worker."""
    return _drogue.run_sweep_chunk(spec_path, model, 1, first, last, envelopes)


def chunk_bounds(total, chunk_size):
    """[(first, last)] covering 0 … total − 1 in chunks of chunk_size (the last shorter)."""
    return [(a, min(a + chunk_size, total)) for a in range(0, total, chunk_size)]


def dask_sweep(spec_path, client_or_address, chunk_size=None, model="quaternion",
               output_dir=None, envelopes=True, sensitivities=False, keep=0, keep_index=()):
    """Runs the spec on a Dask cluster: client_or_address is a distributed.Client or a
    scheduler address ("tcp://host:8786"). chunk_size: samples per task (default: about four
    tasks per worker thread, so that slow chunks even out). Returns the SweepResult
    (samples, summary, envelopes) drogue.sweep does; output_dir, envelopes, sensitivities,
    keep and keep_index as there (the sensitivities and kept trajectories are computed on
    the client after the gather)."""
    from distributed import Client

    spec_path = os.path.abspath(spec_path)
    total = _drogue.sweep_sample_count(spec_path)
    own = not isinstance(client_or_address, Client)
    client = Client(client_or_address) if own else client_or_address
    try:
        if chunk_size is None:
            threads = max(1, sum(client.nthreads().values()))
            chunk_size = max(1, math.ceil(total / (4 * threads)))
        if chunk_size < 1:
            raise _drogue.InputError(f"chunk_size {chunk_size}: must be at least 1")
        bounds = chunk_bounds(total, chunk_size)
        n = len(bounds)
        futures = client.map(run_chunk, [spec_path] * n, [model] * n, [a for a, _ in bounds],
                             [b for _, b in bounds], [envelopes] * n, pure=False)
        chunks = client.gather(futures)
    finally:
        if own:
            client.close()
    return sweep_frames(spec_path, model, chunks, output_dir, sensitivities, keep, keep_index)
