// Case objects: read from a deck or TOML file (core/app/case_loading.h, as the command line
// reads its CASE), and copies with fields overridden by their sweep keys ("forebody.WT",
// "scale.decelerator.CCAP" …) in the case's units, through the sweep's own overlay
// (core/sweep/case_overlay.h) and relation check: one copy of key resolution and checks.
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "core/app/case_loading.h"
#include "core/io/case_relations.h"
#include "core/io/toml_sequence.h"
#include "core/models/case.h"
#include "core/models/units.h"
#include "core/sweep/case_overlay.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace drogue::python {
namespace {

core::models::Case WithOverrides(const core::models::Case& base, const py::dict& overrides) {
  core::models::Case c = base;
  for (const auto& item : overrides) {
    // A TypeError naming the key, not pybind11's "Unable to cast Python instance".
    if (!py::isinstance<py::str>(item.first)) {
      throw py::type_error("overrides: key " + py::repr(item.first).cast<std::string>() +
                           " is not a str (a key such as 'control.TTT')");
    }
    const std::string key = item.first.cast<std::string>();
    // A number: anything float() takes without parsing text (numpy scalars too), not a bool.
    const bool number =
        py::hasattr(item.second, "__float__") && !py::isinstance<py::bool_>(item.second);
    if (!number) {
      throw py::type_error("overrides['" + key + "']: " +
                           py::repr(item.second).cast<std::string>() + " is not a number");
    }
    const double value = item.second.cast<double>();
    // Resolved against the base: a key names the base's quantity, not an earlier override's.
    core::sweep::CaseOverlayTarget::Resolve(key, base).Apply(c, value);
  }
  // Each value passed its own check; together they may break a relation (TTT > TO …) that
  // a case file holding them would be refused for.
  core::io::CheckRelationsOfSiCase(c);
  return c;
}

}  // namespace

void RegisterCase(py::module_& m) {
  py::class_<core::models::Case>(m, "Case", "One case (immutable from Python; overrides copy it)")
      .def_readonly("title", &core::models::Case::title)
      .def_property_readonly("units",
                             [](const core::models::Case& c) {
                               return c.units == core::models::units::UnitSystem::kMetric ? "metric" : "english";
                             })
      .def_property_readonly("has_decelerator",
                             [](const core::models::Case& c) { return c.decelerator.has_value(); })
      .def("with_overrides", &WithOverrides, py::arg("overrides"),
           "A copy with {key: value} applied (case units; scale keys take a factor). Raises "
           "InputError naming the key and value.")
      .def("override", &WithOverrides, py::arg("overrides"), "Same as with_overrides.")
      .def(
          "value",
          [](const core::models::Case& c, const std::string& key) {
            return core::sweep::CaseOverlayTarget::Resolve(key, c).BaseValue(c);
          },
          py::arg("key"), "The case's value of a key, in case units (1 for a scale key).")
      .def("__repr__", [](const core::models::Case& c) { return "<drogue.Case '" + c.title + "'>"; });

  m.def("is_sequence_case", &core::io::IsSequenceCaseFile, py::arg("path"),
        "Whether the file is a sequence case (bodies, links, events: docs/multibody-case.md).");
  m.def(
      "compared_case",
      [](const std::string& path, bool allow_any_table_path) {
        std::string note;
        std::vector<core::models::Case> cases =
            core::app::LoadComparedCases(path, allow_any_table_path, &note);
        return py::make_tuple(cases.front(), note);
      },
      py::arg("path"), py::arg("allow_any_table_path") = false,
      "The pair `drogue compare` runs both formulations on for a sequence case file (its 1974 "
      "pair: core/app/case_loading.h LoadComparedCases) and the note naming what of the "
      "sequence the comparison leaves out; InputError saying why when it has no 1974 pair.");
  m.def("load_case", &core::app::LoadCase, py::arg("path"), py::arg("case") = 1,
        py::arg("allow_any_table_path") = false,
        "The case-th (1-based) case of a deck (*.deck) or TOML case (*.toml); a TOML case's "
        "table files must stay in its folder unless allow_any_table_path (the CLI's "
        "--allow-any-table-path).");
}

}  // namespace drogue::python
