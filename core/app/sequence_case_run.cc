#include "core/app/sequence_case_run.h"

#include <iomanip>
#include <memory>

#include "core/io/output_paths.h"
#include "core/io/sequence_csv.h"
#include "core/models/error.h"
#include "core/quaternion/quaternion_options.h"
#include "core/models/units.h"
#include "core/sequence/sequence_validation.h"

using drogue::core::models::AddedMassTerms;
using drogue::core::models::AddedMassTermsFromName;
using drogue::core::models::AtmosphereModel;
using drogue::core::models::InputError;
namespace units = drogue::core::models::units;

namespace drogue::core::app {

namespace mb = multibody;
using units::Dimension;

const char* SequenceEndName(sequence::SequenceEnd end) {
  switch (end) {
    case sequence::SequenceEnd::kEndTime: return "t_end";
    case sequence::SequenceEnd::kFloor: return "floor altitude";
    case sequence::SequenceEnd::kError: return "error";
    case sequence::SequenceEnd::kStopped: return "stopped at a row";
  }
  return "";
}

void ApplyAddedMassTerms(const std::string& path, const std::string& name, OptionStyle style,
                         sequence::SequenceCase* sequence) {
  const AddedMassTerms terms = AddedMassTermsFromName(name);
  const std::string label = OptionLabel("added_mass_terms", style);
  if (terms.coupling || terms.exact_inertia_rates) {
    throw InputError(path + ": " + label + " " + name + " does not apply to a sequence case: "
                     "a sequence canopy's apparent mass is isotropic (no lateral mass at an arm "
                     "for coupling, no apparent inertias for inertia-rates); listing or "
                     "density-rate apply");
  }
  if (!terms.density_rate) return;
  if (sequence->initial.environment.atmosphere.model != AtmosphereModel::k1962) {
    // ρ̇ is taken through the 1962 model's layers (CalcDensityRate1962) only, as the pair's.
    throw InputError(path + ": " + label + " density-rate: needs the 1962 atmosphere (the case "
                     "sets environment.atmosphere to another model)");
  }
  for (mb::Node& n : sequence->initial.nodes) n.aero.canopy.apparent_mass_density_rate = true;
  for (sequence::Event& e : sequence->events) {
    for (sequence::Action& a : e.actions) {
      if (a.kind == sequence::Action::Kind::kAddNode) a.node.aero.canopy.apparent_mass_density_rate = true;
    }
  }
}

void RefusePairOptions(const std::string& path, const std::string& model,
                       const std::vector<std::string>& given, OptionStyle style) {
  const auto label = [style](std::string_view key) { return OptionLabel(key, style); };
  const std::string why = ": a sequence case runs in the multibody formulation (DP5(4) with "
                          "located events; " + label("rtol") + ", " + label("atol") + ", " +
                          label("max_steps") + ", " + label("max_rows") + " apply)";
  if (model == "legacy") {
    throw InputError(path + ": " + label("model") + " legacy cannot run a sequence case: the "
                     "legacy formulation is the 1974 forebody-decelerator pair" + why);
  }
  for (const std::string& key : given) {
    const std::string detail = key == "case" ? " (one case per file)"
                               : key == "dt1" || key == "double_trig"
                                   ? ""
                                   : " (an option of the forebody-decelerator pair)";
    throw InputError(path + ": " + label(key) + " does not apply" + detail + why);
  }
}

void RefuseSequenceOptions(const std::string& path, bool resolve_risers, OptionStyle style) {
  if (!resolve_risers) return;
  throw InputError(path + ": " + OptionLabel("resolve_risers", style) +
                   " applies to a sequence case (a pair case has no risers)");
}

SequenceCaseRun RunSequenceCaseFile(const std::string& path, const SequenceRunRequest& request,
                                    const std::string& csv_path, const std::string& report_path,
                                    OptionStyle style) {
  RequirePositiveFinite(request.rtol, "rtol", style);
  RequirePositiveFinite(request.atol, "atol", style);
  RequireWorkLimit(request.limits.max_steps, "max_steps", style);
  RequireWorkLimit(request.limits.max_rows, "max_rows", style);
  io::TomlReadOptions read;
  read.allow_any_table_path = request.allow_any_table_path;
  SequenceCaseRun run;
  run.file = io::ReadSequenceFile(path, read);
  ApplyAddedMassTerms(path, request.added_mass_terms, style, &run.file.sequence);
  const sequence::SequenceCase& sequence = run.file.sequence;
  sequence::ValidateSequence(sequence);  // InputError (exit 2) before any file is made

  io::CheckOutputPaths(io::RunOutputPaths(csv_path, report_path), {path});
  std::unique_ptr<io::SequenceCsvWriter> csv;
  const auto on_row = [&](const sequence::SequenceRow& row) {
    if (!csv_path.empty() && !csv) {
      csv = std::make_unique<io::SequenceCsvWriter>(csv_path, sequence, run.file.units);
    }
    if (csv) csv->Write(row);
  };
  run.options.rtol = request.rtol;
  run.options.atol = request.atol;
  run.options.limits = request.limits;
  run.options.reduce_risers = !request.resolve_risers;
  run.result = sequence::RunSequence(sequence, run.options, on_row);
  if (csv) csv->Close();
  return run;
}

void PrintSequenceRunSummary(std::ostream& out, const SequenceCaseRun& run) {
  const io::SequenceCaseFile& file = run.file;
  const sequence::SequenceResult& r = run.result;
  const auto units = file.units;
  const std::string_view force = units::UnitSymbol(Dimension::kForce, units);
  out << "case: " << file.sequence.title << '\n'
      << "model: multibody, DP5(4) (rtol = " << run.options.rtol << ", atol = " << run.options.atol
      << ")\n"
      << "end: " << SequenceEndName(r.end) << " at t = " << r.t_final_s << " s after "
      << r.accepted_steps << " steps (" << r.rejected_steps << " rejected, " << r.rhs_evaluations
      << " evaluations), " << r.phases << " phases, " << r.rows << " output rows every "
      << file.sequence.output_interval_s << " s\n";
  if (!run.options.reduce_risers) {
    out << "risers: resolved throughout (--resolve-risers)\n";
  } else if (!r.reduced_spans_s.empty()) {
    double reduced_s = 0.0;
    for (const auto& span : r.reduced_spans_s) reduced_s += span[1] - span[0];
    out << "risers: reduced to their massless chain " << r.reduced_spans_s.size()
        << " times when settled, " << reduced_s << " s in all (docs/riser.md)\n";
  }
  if (!r.error.empty()) out << "error: " << r.error << '\n';
  out << "events: " << r.events.size() << " of " << file.sequence.events.size() << " fired\n";
  for (const sequence::EventRecord& e : r.events) {
    out << "  " << std::left << std::setw(20) << e.name << std::right << " t = " << std::fixed
        << std::setprecision(6) << std::setw(12) << e.time_s << " s  " << std::defaultfloat << e.trigger << '\n';
  }
  for (const sequence::Event& e : file.sequence.events) {
    bool fired = false;
    for (const sequence::EventRecord& f : r.events) fired = fired || f.name == e.name;
    if (!fired) out << "  " << std::left << std::setw(20) << e.name << std::right << " did not fire\n";
  }
  const sequence::SequencePeaks& peaks = r.peaks;
  const auto print = [&](const sequence::LoadPeak& p) {
    out << std::fixed << std::setprecision(1) << std::setw(14)
        << units::FromSi(p.tension_N, Dimension::kForce, units) << ' ' << force << " at t = "
        << std::setprecision(4) << p.t_s << " s\n" << std::defaultfloat;
  };
  out << "peak tension (on the integration: every step, refined on its dense output), overall "
         "and per phase (named by the event that began it):\n";
  for (std::size_t l = 0; l < peaks.links.size(); ++l) {
    out << "  " << std::left << std::setw(24) << peaks.links[l] << std::right;
    if (!peaks.overall[l].seen) {
      out << " never present\n";
      continue;
    }
    print(peaks.overall[l]);
    for (const sequence::PhasePeaks& phase : peaks.phases) {
      if (!phase.links[l].seen) continue;
      out << "    " << std::left << std::setw(22) << phase.name << std::right;
      print(phase.links[l]);
    }
  }
  const auto cell = [&](const sequence::LoadPeak& p) {
    out << std::fixed << std::setprecision(1) << std::setw(14)
        << units::FromSi(p.tension_N, Dimension::kForce, units) << ' ' << force << " at t = "
        << std::setprecision(4) << std::setw(9) << p.t_s << " s" << std::defaultfloat;
  };
  out << "peak body loads (on the integration): |aerodynamic force|, |body load| (every external "
         "load but the weight), overall and per phase:\n";
  for (std::size_t b = 0; b < peaks.bodies.size(); ++b) {
    out << "  " << std::left << std::setw(24) << peaks.bodies[b] << std::right;
    if (!peaks.overall_aero[b].seen) {
      out << " never present\n";
      continue;
    }
    cell(peaks.overall_aero[b]);
    cell(peaks.overall_body_load[b]);
    out << '\n';
    for (const sequence::PhasePeaks& phase : peaks.phases) {
      if (!phase.aero[b].seen) continue;
      out << "    " << std::left << std::setw(22) << phase.name << std::right;
      cell(phase.aero[b]);
      cell(phase.body_load[b]);
      out << '\n';
    }
  }
}

}  // namespace drogue::core::app
