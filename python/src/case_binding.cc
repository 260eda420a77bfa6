// Case objects: read from a deck or TOML file, and copies with fields overridden by their
// sweep keys ("forebody.WT", "scale.decelerator.CCAP" …) in the case's units, through the
// sweep's own overlay (core/sweep/case_overlay.h): one copy of key resolution and checks.
#include <string>

#include <pybind11/stl.h>

#include "core/models/case.h"
#include "core/models/units.h"
#include "core/sweep/case_overlay.h"
#include "python/src/bindings.h"
#include "tools/drogue/case_loading.h"

namespace py = pybind11;

namespace drogue::python {
namespace {

core::Case WithOverrides(const core::Case& base, const py::dict& overrides) {
  core::Case c = base;
  for (const auto& item : overrides) {
    const std::string key = py::cast<std::string>(item.first);
    const double value = py::cast<double>(item.second);
    // Resolved against the base: a key names the base's quantity, not an earlier override's.
    core::sweep::CaseOverlayTarget::Resolve(key, base).Apply(c, value);
  }
  return c;
}

}  // namespace

void RegisterCase(py::module_& m) {
  py::class_<core::Case>(m, "Case", "One case (immutable from Python; overrides copy it)")
      .def_readonly("title", &core::Case::title)
      .def_property_readonly("units",
                             [](const core::Case& c) {
                               return c.units == core::units::UnitSystem::kMetric ? "metric" : "english";
                             })
      .def_property_readonly("has_decelerator",
                             [](const core::Case& c) { return c.decelerator.has_value(); })
      .def("with_overrides", &WithOverrides, py::arg("overrides"),
           "A copy with {key: value} applied (case units; scale keys take a factor). Raises "
           "InputError naming the key and value.")
      .def("override", &WithOverrides, py::arg("overrides"), "Same as with_overrides.")
      .def(
          "value",
          [](const core::Case& c, const std::string& key) {
            return core::sweep::CaseOverlayTarget::Resolve(key, c).BaseValue(c);
          },
          py::arg("key"), "The case's value of a key, in case units (1 for a scale key).")
      .def("__repr__", [](const core::Case& c) { return "<drogue.Case '" + c.title + "'>"; });

  m.def("load_case", &tools::LoadCase, py::arg("path"), py::arg("case") = 1,
        py::arg("allow_any_table_path") = false,
        "The case-th (1-based) case of a deck (*.deck) or TOML case (*.toml); a TOML case's "
        "table files must stay in its folder unless allow_any_table_path (the CLI's "
        "--allow-any-table-path).");
}

}  // namespace drogue::python
