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

#include "core/app/compare_request.h"
#include "core/app/linearize_request.h"
#include "core/app/run_request.h"
#include "core/app/sequence_case_run.h"
#include "core/compare/compare_report.h"
#include "core/compare/comparison.h"
#include "core/io/trajectory_csv.h"
#include "core/models/units.h"
#include "core/models/error.h"
#include "core/output/output_schema.h"
#include "core/quaternion/linearization.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"
#include "python/src/bindings.h"

namespace py = pybind11;

namespace drogue::python {
namespace {

/// Messages name the options as drogue.run's keywords.
constexpr core::app::OptionStyle kStyle = core::app::OptionStyle::kPython;

/// Rows (n × kNumColumns) in case units.
py::array_t<double> RowsArray(const std::vector<core::output::OutputRow>& rows) {
  py::array_t<double> out({static_cast<py::ssize_t>(rows.size()),
                           static_cast<py::ssize_t>(core::output::kNumColumns)});
  double* data = out.mutable_data();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    std::copy(rows[i].begin(), rows[i].end(), data + i * core::output::kNumColumns);
  }
  return out;
}

const char* EndName(bool error, bool altitude) {
  return error ? "error" : (altitude ? "altitude" : "time");
}

/// One formulation's run: {"rows": array, "summary": dict}.
py::dict Run(const core::models::Case& c, const std::string& model, const std::string& integrator,
             double rtol, double atol, std::optional<double> dt1, bool double_trig,
             const std::string& mass_rates, const std::string& decelerator_damping,
             const std::string& euler, const std::string& added_mass_terms) {
  std::vector<core::output::OutputRow> rows;
  const auto sink = [&rows, &c](const core::output::OutputRow& r) {
    rows.push_back(core::io::ToCaseUnits(r, c.units));
  };
  // The command line's checks and translation of each option (core/app/run_request.h).
  core::app::PairRunRequest request;
  request.model = model;
  request.integrator = integrator;
  request.rtol = rtol;
  request.atol = atol;
  request.dt1 = dt1;
  request.double_trig = double_trig;
  request.apparent_mass_rates = mass_rates;
  request.decelerator_damping = decelerator_damping;
  request.euler = euler;
  request.added_mass_terms = added_mass_terms;
  core::app::CheckPairRunRequest(request, kStyle);
  std::optional<core::app::PairRun> run;
  {
    py::gil_scoped_release release;
    run = core::app::RunPairCase(c, request, kStyle, sink);
  }
  py::dict summary;
  if (run->quaternion) {
    const core::quaternion::RunSummary& s = *run->quaternion;
    summary["end"] = EndName(s.reason == core::quaternion::EndReason::kError,
                             s.reason == core::quaternion::EndReason::kAltitude);
    summary["error"] = s.error;
    summary["integrator"] = s.integrator;
    summary["t_end"] = s.t_end;
    summary["steps"] = s.steps;
    summary["rejected_steps"] = s.rejected_steps;
    summary["clamping"] = s.clamping;
  } else {
    const legacy_euler::RunSummary& s = *run->legacy;
    summary["end"] = EndName(s.reason == legacy_euler::EndReason::kError,
                             s.reason == legacy_euler::EndReason::kAltitude);
    summary["error"] = s.error;
    summary["t_end"] = s.t_end;
    summary["steps"] = s.steps;
    summary["dt1"] = s.dt1;
    summary["tniny"] = s.tniny;
    summary["freeze_windows"] = s.windows.size();
    summary["clamping"] = s.clamping;
  }
  summary["model"] = run->model;
  summary["rows"] = rows.size();
  py::dict out;
  out["rows"] = RowsArray(rows);
  out["summary"] = summary;
  return out;
}

/// `drogue compare` without files: (report.json text, differences.csv text, failed).
py::tuple Compare(const core::models::Case& c, const std::string& case_path, double rtol, double atol,
                  double error_factor, bool double_trig, std::optional<double> dt1,
                  const std::vector<std::string>& thresholds) {
  // The command line's checks and settings (core/app/compare_request.h).
  core::app::CompareRequest request;
  request.rtol = rtol;
  request.atol = atol;
  request.error_factor = error_factor;
  request.double_trig = double_trig;
  request.dt1 = dt1;
  request.thresholds = thresholds;
  const core::compare::ComparisonSettings settings = core::app::ComparisonSettingsOf(request, c, kStyle);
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

/// `drogue run` of a sequence case, its CSV written to `csv_path` (which the Python side reads
/// back, so its columns are the command line's): {"summary": dict, "events": [dict …],
/// "peaks": [{link, present, tension, t, phases: [{phase, t_begin, tension, t} …]} …],
/// "body_peaks": [{body, present, aero, t_aero, load, t_load, phases: [{phase, t_begin, aero,
/// t_aero, load, t_load} …]} …],
/// "text": the command line's summary}.
py::dict RunSequence(const std::string& path, const std::string& csv_path, double rtol,
                     double atol, bool allow_any_table_path, const std::string& added_mass_terms,
                     bool resolve_risers) {
  core::app::SequenceRunRequest request;
  request.resolve_risers = resolve_risers;
  request.rtol = rtol;
  request.atol = atol;
  request.allow_any_table_path = allow_any_table_path;
  request.added_mass_terms = added_mass_terms;  // checked where it is applied, as for the CLI
  std::optional<core::app::SequenceCaseRun> run;
  {
    py::gil_scoped_release release;
    run.emplace(core::app::RunSequenceCaseFile(path, request, csv_path, "", kStyle));
  }
  const core::sequence::SequenceResult& r = run->result;
  py::dict summary;
  summary["title"] = run->file.sequence.title;
  summary["units"] = run->file.units == core::models::units::UnitSystem::kMetric ? "metric" : "english";
  summary["model"] = "multibody";
  summary["end"] = core::app::SequenceEndName(r.end);
  summary["error"] = r.error;
  summary["t_end"] = r.t_final_s;
  summary["rows"] = r.rows;
  summary["phases"] = r.phases;
  summary["steps"] = r.accepted_steps;
  summary["rejected_steps"] = r.rejected_steps;
  py::list events;
  for (const core::sequence::EventRecord& e : r.events) {
    py::dict d;
    d["name"] = e.name;
    d["t"] = e.time_s;
    d["trigger"] = e.trigger;
    events.append(d);
  }
  // Peaks on the integration (core/sequence/load_peaks.h): overall, and per phase present.
  const core::sequence::SequencePeaks& sp = r.peaks;
  const auto force = [&](double f) {
    return core::models::units::FromSi(f, core::models::units::Dimension::kForce, run->file.units);
  };
  py::list peaks;
  for (std::size_t l = 0; l < sp.links.size(); ++l) {
    py::dict d;
    d["link"] = sp.links[l];
    d["present"] = sp.overall[l].seen;
    d["tension"] = force(sp.overall[l].tension_N);
    d["t"] = sp.overall[l].t_s;
    py::list phases;
    for (const core::sequence::PhasePeaks& phase : sp.phases) {
      if (!phase.links[l].seen) continue;
      py::dict ph;
      ph["phase"] = phase.name;
      ph["t_begin"] = phase.t_begin_s;
      ph["tension"] = force(phase.links[l].tension_N);
      ph["t"] = phase.links[l].t_s;
      phases.append(ph);
    }
    d["phases"] = phases;
    peaks.append(d);
  }
  // Body loads on the integration: |aerodynamic force| and |body load| (every external load
  // but the weight), overall and per phase present.
  py::list body_peaks;
  for (std::size_t b = 0; b < sp.bodies.size(); ++b) {
    const auto put = [&](py::dict& d, const core::sequence::LoadPeak& aero,
                         const core::sequence::LoadPeak& load) {
      d["aero"] = force(aero.tension_N);
      d["t_aero"] = aero.t_s;
      d["load"] = force(load.tension_N);
      d["t_load"] = load.t_s;
    };
    py::dict d;
    d["body"] = sp.bodies[b];
    d["present"] = sp.overall_aero[b].seen;
    put(d, sp.overall_aero[b], sp.overall_body_load[b]);
    py::list phases;
    for (const core::sequence::PhasePeaks& phase : sp.phases) {
      if (!phase.aero[b].seen) continue;
      py::dict ph;
      ph["phase"] = phase.name;
      ph["t_begin"] = phase.t_begin_s;
      put(ph, phase.aero[b], phase.body_load[b]);
      phases.append(ph);
    }
    d["phases"] = phases;
    body_peaks.append(d);
  }
  std::ostringstream text;
  core::app::PrintSequenceRunSummary(text, *run);
  py::dict out;
  out["summary"] = summary;
  out["events"] = events;
  out["peaks"] = peaks;
  out["body_peaks"] = body_peaks;
  out["text"] = text.str();
  return out;
}

/// `drogue linearize`: {"jacobian", "t", "modes": [dict …]}.
py::dict Linearize(const core::models::Case& c, double at) {
  std::optional<core::quaternion::Linearization> lin;
  {
    py::gil_scoped_release release;
    lin.emplace(core::app::LinearizeCase(c, at, kStyle));
  }
  py::list modes;
  for (const core::quaternion::Mode& mode : lin->modes) {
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
        const core::models::units::UnitSystem u =
            system == "metric" ? core::models::units::UnitSystem::kMetric : core::models::units::UnitSystem::kEnglish;
        std::vector<std::pair<std::string, std::string>> out;
        for (const core::output::OutputColumn& col : core::output::OutputColumns()) {
          out.emplace_back(std::string(col.name), std::string(core::models::units::UnitSymbol(col.dimension, u)));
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
  m.def(
      "refuse_pair_options",
      [](const std::string& path, const std::string& model, const std::vector<std::string>& given) {
        core::app::RefusePairOptions(path, model, given, kStyle);
      },
      py::arg("path"), py::arg("model"), py::arg("given"));
  m.def("run_sequence", &RunSequence, py::arg("path"), py::arg("csv_path"), py::arg("rtol"),
        py::arg("atol"), py::arg("allow_any_table_path"), py::arg("added_mass_terms") = "listing",
        py::arg("resolve_risers") = false);
  m.def(
      "refuse_sequence_options",
      [](const std::string& path, bool resolve_risers) {
        core::app::RefuseSequenceOptions(path, resolve_risers, kStyle);
      },
      py::arg("path"), py::arg("resolve_risers"));
}

}  // namespace drogue::python
