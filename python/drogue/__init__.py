"""drogue: the tumbling-booster / drogue-parachute simulator from Python.

Thin wrappers over the C++ engine (the compiled ``drogue._drogue``): every number comes from
the same code the ``drogue`` command line runs, and errors carry the command line's message.

    import drogue
    case = drogue.load_case("data/sample/sample_54ft_drogue.toml")
    fast = case.override({"control.TTT": 0.6})
    df = drogue.run(fast, model="quaternion")         # pandas, 1974 names, case units
    report, diffs = drogue.compare(fast)
    jac, modes = drogue.linearize(case, at=0.5)
    seq = drogue.run("data/sequences/srb_recovery.toml")  # a sequence case: its CSV's columns
    samples, summary, envelopes = drogue.sweep("data/sweeps/x.toml", threads=2)
    samples, summary, envelopes = drogue.dask_sweep("data/sweeps/x.toml", "tcp://host:8786")
"""

from drogue import _build_info, _interpreter

_interpreter.check_extension()  # before the import, whose failure would not say why

from drogue._drogue import Case, InputError, RunError, SweepChunk  # noqa: E402
from drogue.runs import compare, linearize, output_units, run  # noqa: E402
from drogue.sequences import SequenceCase, load_case  # noqa: E402
from drogue.sweeps import (SweepResult, design_bound, sweep, sweep_chunks,  # noqa: E402
                           sweep_frames)

__version__ = _build_info.version  # the CMake project's version (CMakeLists.txt)


def dask_sweep(spec_path, client_or_address, chunk_size=None, model="quaternion",
               output_dir=None, envelopes=True, sensitivities=False, keep=0, keep_index=()):
    """A sweep on a Dask cluster, bit-identical to drogue.sweep: see drogue.distributed.
    (Imported on first use: `import drogue` does not load Dask.)"""
    from drogue.distributed import dask_sweep as run_on_dask
    return run_on_dask(spec_path, client_or_address, chunk_size, model, output_dir, envelopes,
                       sensitivities, keep, keep_index)


__all__ = [
    "Case", "InputError", "RunError", "SequenceCase", "SweepChunk", "SweepResult", "load_case",
    "run", "compare", "linearize", "output_units", "sweep", "sweep_chunks", "sweep_frames",
    "dask_sweep", "__version__",
]
