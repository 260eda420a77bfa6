// The _drogue extension: thin bindings of the C++ engine. The errors are the engine's
// InputError (a ValueError) and RunError (a RuntimeError), with the message the CLI prints
// after "drogue <command>: ".
#include <pybind11/pybind11.h>

#include "core/models/error.h"
#include "python/src/bindings.h"

PYBIND11_MODULE(_drogue, m) {
  m.doc() = "drogue: the C++ engine (cases, runs, comparisons, linearization, sweeps)";
  pybind11::register_exception<drogue::core::models::InputError>(m, "InputError", PyExc_ValueError);
  pybind11::register_exception<drogue::core::models::RunError>(m, "RunError", PyExc_RuntimeError);
  drogue::python::RegisterCase(m);
  drogue::python::RegisterRuns(m);
  drogue::python::RegisterSweep(m);
}
