#pragma once
/// @file
/// The parts of the _drogue extension, each registering its functions on the module.

#include <pybind11/pybind11.h>

namespace drogue::python {

/// Case, load_case, overrides.
void RegisterCase(pybind11::module_& m);
/// run, compare, linearize.
void RegisterRuns(pybind11::module_& m);
/// Sweeps and their chunks (the unit of a distributed sweep).
void RegisterSweep(pybind11::module_& m);

}  // namespace drogue::python
