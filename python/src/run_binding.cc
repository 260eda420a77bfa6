// Runs of one case: either formulation (rows in case units, the 1974 column names), the
// comparison of both (the reports `drogue compare` writes, as text the Python side parses),
// and the linearization of `drogue linearize`. The GIL is released while the engine runs.
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/compare/compare_report.h"
#include "core/compare/comparison.h"
#include "core/io/trajectory_csv.h"
#include "core/models/decelerator_damping.h"
#include "core/models/error.h"
#include "core/output/output_schema.h"
#include "core/quaternion/linearization.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace drogue::python {
namespace {

/// Rows (n × kNumColumns) in case units.
py::array_t<double> RowsArray(const std::vector<core::OutputRow>& rows) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()),
                           static_cast<py::ssize_t>(core::kNumColumns)});
  double* data = out.mutable_data();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::copy(rows[i].begin(), rows[i].end(), data + i * core::kNumColumns);
  }
  return out;
}

const char* EndName(bool error, bool altitude) {
  return error ? "error" : (altitude ? "altitude" : "time");
}

core::QuaternionOptions QuaternionOptionsOf(const std::string& integrator, double rtol,
                                            double atol, std::optional<double> dt,
                                            const std::string& mass_rates,
                                            const std::string& decelerator_damping,
                                            const std::string& euler,
                                            const std::string& added_mass_terms) {
  core::QuaternionOptions qo;
  qo.decelerator_damping = core::DeceleratorDampingFromName(decelerator_damping);
  qo.added_mass_terms = core::AddedMassTermsFromName(added_mass_terms);
  if (euler == "principal") {
    qo.euler_branch = core::EulerBranch::kPrincipal;
  } else if (euler != "continuous") {
    throw core::InputError("euler '" + euler + "': expected continuous or principal");
  }
  if (integrator == "dopri5") {
    qo.integrator = core::QuaternionIntegrator::kDormandPrince54;
  } else if (integrator != "rk4") {
    throw core::InputError("integrator '" + integrator + "': expected rk4 or dopri5");
  }
  if (mass_rates == "kirchhoff") {
    qo.mass_rates = core::ApparentMassRates::kKirchhoff;
  } else if (mass_rates != "legacy") {
    throw core::InputError("apparent_mass_rates '" + mass_rates + "': expected legacy or kirchhoff");
  }
  qo.rtol = rtol;
  qo.atol = atol;
  qo.dt = dt;
  return qo;
}

/// One formulation's run: {"rows": array, "summary": dict}.
py::dict Run(const core::Case& c, const std::string& model, const std::string& integrator,
             double rtol, double atol, std::optional<double> dt1, bool double_trig,
             const std::string& mass_rates, const std::string& decelerator_damping,
             const std::string& euler, const std::string& added_mass_terms) {
  std::vector<core::OutputRow> rows;
  const auto sink = [&rows, &c](const core::OutputRow& r) {
    rows.push_back(core::io::ToCaseUnits(r, c.units));
  };
  py::dict summary;
  if (model == "quaternion") {
    const core::QuaternionOptions qo = QuaternionOptionsOf(integrator, rtol, atol, dt1, mass_rates,
                                                             decelerator_damping, euler,
                                                             added_mass_terms);
    core::QuaternionRunSummary s;
    {
      py::gil_scoped_release release;
      s = core::RunQuaternion(c, qo, sink);
    }
    summary["end"] = EndName(s.reason == core::QuaternionEndReason::kError,
                             s.reason == core::QuaternionEndReason::kAltitude);
    summary["error"] = s.error;
    summary["integrator"] = s.integrator;
    summary["t_end"] = s.t_end;
    summary["steps"] = s.steps;
    summary["rejected_steps"] = s.rejected_steps;
    summary["clamping"] = s.clamping;
  } else if (model == "legacy") {
    legacy_euler::LegacyOptions lo;
    lo.single_precision_trig = !double_trig;
    lo.dt1_override = dt1;
    legacy_euler::RunSummary s;
    {
      py::gil_scoped_release release;
      s = legacy_euler::RunLegacy(c, lo, sink);
    }
    summary["end"] = EndName(s.reason == legacy_euler::EndReason::kError,
                             s.reason == legacy_euler::EndReason::kAltitude);
    summary["error"] = s.error;
    summary["t_end"] = s.t_end;
    summary["steps"] = s.steps;
    summary["dt1"] = s.dt1;
    summary["tniny"] = s.tniny;
    summary["freeze_windows"] = s.windows.size();
    summary["clamping"] = s.clamping;
  } else {
    throw core::InputError("model '" + model + "': expected legacy, quaternion or both");
  }
  summary["model"] = model;
  summary["rows"] = rows.size();
  py::dict out;
  out["rows"] = RowsArray(rows);
  out["summary"] = summary;
  return out;
}

/// `drogue compare` without files: (report.json text, differences.csv text, failed).
py::tuple Compare(const core::Case& c, const std::string& case_path, double rtol, double atol,
                  double error_factor, bool double_trig, std::optional<double> dt1,
                  const std::vector<std::string>& thresholds) {
  if (!(rtol > 0) || !(atol > 0) || !(error_factor > 1)) {
    throw core::InputError("rtol and atol must be positive and error_factor above 1");
  }
  core::compare::ComparisonSettings settings;
  settings.rtol = rtol;
  settings.atol = atol;
  settings.error_factor = error_factor;
  settings.legacy.single_precision_trig = !double_trig;
  settings.legacy.dt1_override = dt1;
  for (const std::string& t : thresholds) {
    core::compare::SetThreshold(t, c.units, &settings.thresholds);
  }
  std::ostringstream json, csv;
  bool failed = false;
  {
    py::gil_scoped_release release;
    const core::compare::Comparison cmp = core::compare::RunComparison(c, settings);
    const core::compare::CompareContext ctx =
        core::compare::MakeCompareContext(c, case_path, settings, cmp);
    const core::compare::ExactErrors* exact = cmp.exact ? &*cmp.exact : nullptr;
    const core::compare::Attribution* attribution = cmp.attribution ? &*cmp.attribution : nullptr;
    core::compare::WriteJsonReport(json, ctx, cmp.divergence, exact, attribution);
    core::compare::WriteDifferencesCsv(csv, c.units, cmp.divergence, exact);
    failed = cmp.failed();
  }
  return py::make_tuple(json.str(), csv.str(), failed);
}

/// `drogue linearize`: {"jacobian", "t", "modes": [dict …]}.
py::dict Linearize(const core::Case& c, double at) {
  std::optional<core::Linearization> lin;
  {
    py::gil_scoped_release release;
    lin.emplace(core::LinearizeAt(c, at));
  }
  py::list modes;
  for (const core::Mode& mode : lin->modes) {
    py::dict d;
    d["real"] = mode.real;
    d["imag"] = mode.imag;
    d["frequency"] = mode.frequency;
    d["natural_frequency"] = mode.natural_frequency;
    d["damping_ratio"] = mode.damping_ratio;
    d["oscillatory"] = mode.oscillatory;
    d["tether_stretch_share"] = mode.tether_stretch_share;
    modes.append(d);
  }
  py::dict out;
  out["jacobian"] = lin->jacobian;
  out["t"] = lin->run.t_end;
  out["modes"] = modes;
  return out;
}

}  // namespace

void RegisterRuns(py::module_& m) {
  m.def(
      "output_columns",
      [](const std::string& system) {
        const core::units::UnitSystem u =
            system == "metric" ? core::units::UnitSystem::kMetric : core::units::UnitSystem::kEnglish;
        std::vector<std::pair<std::string, std::string>> out;
        for (const core::OutputColumn& col : core::OutputColumns()) {
          out.emplace_back(std::string(col.name), std::string(core::units::UnitSymbol(col.dimension, u)));
        }
        return out;
      },
      py::arg("units"), "[(name, unit)] of the output columns in a case's units.");
  m.def("run", &Run, py::arg("case"), py::arg("model"), py::arg("integrator"), py::arg("rtol"),
        py::arg("atol"), py::arg("dt1"), py::arg("double_trig"), py::arg("apparent_mass_rates"),
        py::arg("decelerator_damping"), py::arg("euler"), py::arg("added_mass_terms"));
  m.def("compare", &Compare, py::arg("case"), py::arg("case_path"), py::arg("rtol"),
        py::arg("atol"), py::arg("error_factor"), py::arg("double_trig"), py::arg("dt1"),
        py::arg("thresholds"));
  m.def("linearize", &Linearize, py::arg("case"), py::arg("at"));
}

}  // namespace drogue::python
