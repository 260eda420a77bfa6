#include "tools/drogue/sequence_run.h"

#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/io/output_paths.h"
#include "core/io/sequence_csv.h"
#include "core/models/error.h"
#include "core/models/units.h"
#include "core/sequence/sequence_validation.h"
#include "tools/drogue/exit_codes.h"

namespace drogue::tools {
namespace {

namespace mb = core::multibody;
using core::units::Dimension;

/// Options of the 1974 pair that a sequence run has no use for.
void RefusePairOptions(const RunOptions& o) {
  const std::string why = ": a sequence case runs in the multibody formulation (DP5(4) with "
                          "located events; --rtol, --atol, --max-steps, --max-rows apply)";
  if (o.model == "legacy") {
    throw core::InputError(o.case_path + ": --model legacy cannot run a sequence case: the legacy "
                           "formulation is the 1974 forebody-decelerator pair" + why);
  }
  if (o.dt1) throw core::InputError(o.case_path + ": --dt1 does not apply" + why);
  if (o.case_index) throw core::InputError(o.case_path + ": --case does not apply (one case per file)" + why);
  if (o.double_trig) throw core::InputError(o.case_path + ": --double-trig does not apply" + why);
  for (const std::string& name : o.pair_options_given) {
    throw core::InputError(o.case_path + ": " + name + " does not apply (an option of the "
                           "forebody-decelerator pair)" + why);
  }
}

const char* EndName(mb::SequenceEnd end) {
  switch (end) {
    case mb::SequenceEnd::kEndTime: return "t_end";
    case mb::SequenceEnd::kFloor: return "floor altitude";
    case mb::SequenceEnd::kError: return "error";
  }
  return "";
}

}  // namespace

void PrintSequenceRunSummary(std::ostream& out, const core::io::SequenceCaseFile& file,
                             const mb::SequenceResult& r, const std::vector<LinkPeak>& peaks,
                             const mb::SequenceOptions& options) {
  const auto units = file.units;
  const std::string_view force = core::units::UnitSymbol(Dimension::kForce, units);
  out << "case: " << file.sequence.title << '\n'
      << "model: multibody, DP5(4) (rtol = " << options.rtol << ", atol = " << options.atol << ")\n"
      << "end: " << EndName(r.end) << " at t = " << r.t_final_s << " s after " << r.accepted_steps
      << " steps (" << r.rejected_steps << " rejected, " << r.rhs_evaluations << " evaluations), "
      << r.phases << " phases, " << r.rows << " output rows every " << file.sequence.output_interval_s
      << " s\n";
  if (!r.error.empty()) out << "error: " << r.error << '\n';
  out << "events: " << r.events.size() << " of " << file.sequence.events.size() << " fired\n";
  for (const mb::EventRecord& e : r.events) {
    out << "  " << std::left << std::setw(20) << e.name << std::right << " t = " << std::fixed
        << std::setprecision(6) << std::setw(12) << e.time_s << " s  " << std::defaultfloat << e.trigger << '\n';
  }
  for (const mb::Event& e : file.sequence.events) {
    bool fired = false;
    for (const mb::EventRecord& f : r.events) fired = fired || f.name == e.name;
    if (!fired) out << "  " << std::left << std::setw(20) << e.name << std::right << " did not fire\n";
  }
  out << "peak tension (at output rows):\n";
  for (const LinkPeak& p : peaks) {
    out << "  " << std::left << std::setw(24) << p.link << std::right;
    if (!p.seen) {
      out << " never present\n";
      continue;
    }
    out << std::fixed << std::setprecision(1) << std::setw(14)
        << core::units::FromSi(p.tension_N, Dimension::kForce, units) << ' ' << force << " at t = "
        << std::setprecision(4) << p.t_s << " s\n" << std::defaultfloat;
  }
}

int RunSequenceCase(const RunOptions& options) {
  try {
    RefusePairOptions(options);
    core::io::TomlReadOptions read;
    read.allow_any_table_path = options.allow_any_table_path;
    const core::io::SequenceCaseFile file = core::io::ReadSequenceFile(options.case_path, read);
    const mb::SequenceCase& sequence = file.sequence;
    mb::ValidateSequence(sequence);  // InputError (exit 2) before any file is made

    core::io::CheckOutputPaths(core::io::RunOutputPaths(options.csv_path, options.report_path),
                               {options.case_path});
    std::unique_ptr<core::io::SequenceCsvWriter> csv;
    std::vector<LinkPeak> peaks;
    for (const std::string& link : mb::ListSequenceNames(sequence).links) peaks.push_back({link});
    const auto on_row = [&](const mb::SequenceRow& row) {
      if (!options.csv_path.empty() && !csv) {
        csv = std::make_unique<core::io::SequenceCsvWriter>(options.csv_path, sequence, file.units);
      }
      if (csv) csv->Write(row);
      const mb::Model& model = row.system->model();
      for (std::size_t l = 0; l < model.links.size() && l < row.links.size(); ++l) {
        for (LinkPeak& p : peaks) {
          if (p.link != model.links[l].name) continue;
          if (!p.seen || row.links[l].tension_N > p.tension_N) {
            p.tension_N = row.links[l].tension_N;
            p.t_s = row.t_s;
          }
          p.seen = true;
        }
      }
    };
    mb::SequenceOptions so;
    so.rtol = options.rtol;
    so.atol = options.atol;
    so.limits = options.limits;
    const mb::SequenceResult result = mb::RunSequence(sequence, so, on_row);
    if (csv) csv->Close();
    std::ostringstream summary;
    PrintSequenceRunSummary(summary, file, result, peaks, so);
    std::cout << summary.str();
    if (!options.report_path.empty()) {
      std::ofstream report(options.report_path);
      report << summary.str();
      core::io::CheckWritten(report, options.report_path);
    }
    return result.end == mb::SequenceEnd::kError ? kExitRun : kExitOk;
  } catch (...) {
    return ReportFailure("drogue run");
  }
}

}  // namespace drogue::tools
