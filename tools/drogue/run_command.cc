#include "tools/drogue/run_command.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/app/option_checks.h"
#include "core/app/run_request.h"
#include "core/app/sequence_case_run.h"
#include "core/models/error.h"
#include "core/io/output_paths.h"
#include "core/io/input_echo.h"
#include "core/io/text_report.h"
#include "core/io/trajectory_csv.h"
#include "core/quaternion/quaternion_simulation.h"
#include "legacy_euler/simulation.h"
#include "tools/drogue/case_loading.h"
#include "tools/drogue/exit_codes.h"
#include "tools/drogue/option_checks.h"
#include "tools/drogue/run_summary.h"
#include "tools/drogue/sequence_run.h"
#include "core/io/toml_sequence.h"

namespace drogue::tools {

CLI::App* RegisterRunCommand(CLI::App& app, RunOptions& options) {
  CLI::App* sub = app.add_subcommand("run", "Run one case with one formulation");
  sub->add_option("CASE", options.case_path, "Case file (*.deck or *.toml)")->required();
  AddTablePathFlag(sub, &options.allow_any_table_path);
  sub->add_option("--model", options.request.model,
                  "Formulation (default: legacy; quaternion for a case with a body given directly)")
      ->check(CLI::IsMember(core::app::ModelChoices()));
  sub->add_option("-o,--output", options.csv_path, "Output CSV (1974 names, case units)");
  sub->add_option("--report", options.report_path, "1974 block report (text)");
  sub->add_option("--dt1", options.request.dt1, "Override the step DT1 [s] (step-refinement studies)")
      ->check(PositiveFinite());
  sub->add_flag("--double-trig", options.request.double_trig,
                "Legacy trigonometry in double instead of the 1974 single precision");
  sub->add_option("--case", options.case_index,
                  "Which case of a stacked deck (1-based); default: every case in turn");
  sub->add_option("--integrator", options.request.integrator, "Quaternion integrator")
      ->check(CLI::IsMember(core::app::IntegratorChoices()));
  sub->add_option("--rtol", options.request.rtol, "Quaternion DP5(4) relative tolerance")
      ->check(PositiveFinite());
  sub->add_option("--atol", options.request.atol, "Quaternion DP5(4) absolute tolerance (SI state)")
      ->check(PositiveFinite());
  sub->add_option("--apparent-mass-rates", options.request.apparent_mass_rates,
                  "Quaternion: legacy (QMAXPB, frozen apparent mass) or kirchhoff (Mdot v, Jdot w)")
      ->check(CLI::IsMember(core::app::MassRatesChoices()));
  sub->add_option("--euler", options.request.euler,
                  "Quaternion rows' Euler angles: continuous (nearest the previous row's, as the "
                  "legacy's pass +-90 deg) or principal (theta in [-90, 90] deg)")
      ->check(CLI::IsMember(core::app::EulerChoices()));
  sub->add_option("--decelerator-damping", options.request.decelerator_damping,
                  "Quaternion decelerator damping: roll-invariant (default) or listing (1974)")
      ->check(CLI::IsMember(core::app::DeceleratorDampingChoices()));
  sub->add_option("--added-mass-terms", options.request.added_mass_terms,
                  "Quaternion decelerator added-mass terms: listing (1974, default), complete, "
                  "or a comma-separated set of coupling (v-w block of the lateral added mass "
                  "at the canopy c.m.), density-rate (DMD with MPAL rhodot/rho), "
                  "inertia-rates (exact IXPB, IYPB rates; kirchhoff only)")
      ->check([](const std::string& name) {
        try {
          core::models::AddedMassTermsFromName(name);
          return std::string();
        } catch (const core::models::InputError& e) {
          return std::string(e.what());
        }
      });
  sub->add_flag("--resolve-risers", options.resolve_risers,
                "Sequence case: keep every beaded riser's beads throughout (no quasi-static "
                "reduction of a settled riser; docs/riser.md)");
  AddWorkLimitOptions(sub, &options.request.limits);
  for (const char* key : {"integrator", "apparent_mass_rates", "euler", "decelerator_damping",
                          "added_mass_terms"}) {
    sub->get_option(core::app::OptionLabel(key, core::app::OptionStyle::kCommandLine))
        ->each([&options, key](const std::string&) { options.pair_options_given.push_back(key); });
  }
  return sub;
}

namespace {

// One case's run, its outputs at `csv_path` and `report_path` (empty: none); the exit code.
int RunOneCase(const RunOptions& options, const core::models::Case& c, const std::string& csv_path,
               const std::string& report_path) {
  try {
    core::io::CheckOutputPaths(core::io::RunOutputPaths(csv_path, report_path), {options.case_path});
    // The outputs are created at the first row, so a case refused before its run starts
    // (work limits, validation) leaves no file, and an existing one is left as it was.
    std::unique_ptr<core::io::TrajectoryCsvWriter> csv;
    std::ofstream report_file;
    std::unique_ptr<core::io::TextReportWriter> report;
    const auto open_outputs = [&]() {
      if (!csv_path.empty()) {
        csv = std::make_unique<core::io::TrajectoryCsvWriter>(csv_path, c.units);
      }
      if (!report_path.empty()) {
        report_file.open(report_path);
        if (!report_file) {
          throw core::models::OutputError(report_path + ": cannot open the report for writing");
        }
        report = std::make_unique<core::io::TextReportWriter>(report_file, c.title, c.units);
        core::io::WriteInputEcho(report_file, c);  // the 1974 input listing, then the blocks
      }
    };
    // No output file: an empty sink, so the runs do not assemble rows at all. A failed
    // report write stops the run at once (OutputError, exit 5, naming the path).
    bool opened = false;
    core::quaternion::RowSink write_row;
    if (!csv_path.empty() || !report_path.empty()) {
      write_row = [&](const core::output::OutputRow& row) {
        if (!opened) {
          opened = true;
          open_outputs();
        }
        if (csv) csv->Write(row);
        if (report) {
          report->Write(row);
          if (!report_file) throw core::models::OutputError(report_path + ": write failed");
        }
      };
    }
    // The rows so far reach their files also when the run failed part-way.
    const auto close_outputs = [&](const std::string& closing_line) {
      if (csv) csv->Close();
      if (report) {
        report->Close(closing_line);
        core::io::CheckWritten(report_file, report_path);
      }
    };
    const core::app::PairRun run = core::app::RunPairCase(
        c, options.request, core::app::OptionStyle::kCommandLine, write_row);
    close_outputs(run.failed() ? "RUN FAILED: " + run.error() : "RUN ENDED BY CONSTRAINTS.");
    if (run.quaternion) {
      PrintQuaternionRunSummary(std::cout, c, *run.quaternion);
    } else {
      PrintRunSummary(std::cout, c, *run.legacy);
    }
    return run.failed() ? kExitRun : kExitOk;
  } catch (...) {
    return ReportFailure("drogue run");
  }
}

}  // namespace

int RunRunCommand(const RunOptions& options) {
  std::vector<core::models::Case> cases;
  try {
    // A sequence case (bodies, links, events) runs in the multibody formulation.
    if (core::io::IsSequenceCaseFile(options.case_path)) return RunSequenceCase(options);
    core::app::RefuseSequenceOptions(options.case_path, options.resolve_risers,
                                     core::app::OptionStyle::kCommandLine);
    if (options.case_index) {
      cases.push_back(
          LoadCase(options.case_path, *options.case_index, options.allow_any_table_path));
    } else {
      cases = LoadCases(options.case_path, options.allow_any_table_path);
    }
    // A stack's numbered outputs are one command's: none may be another case's.
    std::vector<core::io::OutputPath> outputs;
    for (std::size_t n = 1; n <= cases.size() && cases.size() > 1; ++n) {
      for (core::io::OutputPath& o : core::io::RunOutputPaths(
               core::io::NumberedOutputPath(options.csv_path, n),
               core::io::NumberedOutputPath(options.report_path, n))) {
        outputs.push_back(std::move(o));
      }
    }
    core::io::CheckOutputPaths(outputs, {options.case_path});
  } catch (...) {
    return ReportFailure("drogue run");
  }
  // A stacked deck runs every case in turn, as the 1974 program did: one output set each
  // (OUT.csv, OUT-2.csv …). A failing case does not stop the next; the worst status wins.
  int status = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::size_t n = i + 1;
    if (cases.size() > 1) {
      std::cout << "case " << n << " of " << cases.size() << ": " << cases[i].title << '\n';
    }
    const int rc = RunOneCase(options, cases[i], core::io::NumberedOutputPath(options.csv_path, n),
                              core::io::NumberedOutputPath(options.report_path, n));
    status = std::max(status, rc);
  }
  return status;
}

}  // namespace drogue::tools
