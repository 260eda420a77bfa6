#include "tools/drogue/study_command.h"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <system_error>

#include "core/models/error.h"
#include "core/io/output_paths.h"
#include "core/models/units.h"
#include "tools/drogue/case_loading.h"
#include "tools/drogue/output_directory.h"
#include "core/compare/freeze_study.h"
#include "tools/drogue/exit_codes.h"
#include "tools/drogue/option_checks.h"
#include "tools/drogue/plotting.h"

namespace drogue::tools {

namespace fs = std::filesystem;

CLI::App* RegisterStudyCommand(CLI::App& app, StudyFreezeOptions& options) {
  CLI::App* study = app.add_subcommand("study", "Parameter studies");
  study->require_subcommand(1);
  CLI::App* sub = study->add_subcommand(
      "freeze", "Freeze-window error of the 1974 program over passage rate, EPSI and step");
  sub->add_option("CASE", options.case_path, "Case file (*.deck or *.toml)")->required();
  AddTablePathFlag(sub, &options.allow_any_table_path);
  sub->add_option("-o,--output", options.output_dir, "Output directory (created)")
      ->capture_default_str();
  sub->add_option("--case", options.case_index, "Which case of a stacked deck (1-based)");
  sub->add_option("--rates", options.rates_deg_s, "Initial pitch rates [deg/s], comma-separated")
      ->delimiter(',')
      ->check(FiniteNumber());
  sub->add_option("--epsi", options.epsi, "EPSI values, comma-separated")
      ->delimiter(',')
      ->check(FiniteNumber());
  sub->add_option("--dt1", options.dt1, "Legacy steps DT1 [s], comma-separated")
      ->delimiter(',')
      ->check(PositiveFinite());
  sub->add_option("--t-end", options.t_end, "Run up to T [s] instead of the case's TTT")
      ->check(FiniteNumber());
  sub->add_option("--rtol", options.rtol, "Reference DP5(4) relative tolerance")
      ->check(PositiveFinite())
      ->capture_default_str();
  sub->add_option("--atol", options.atol, "Reference DP5(4) absolute tolerance")
      ->check(PositiveFinite())
      ->capture_default_str();
  sub->add_flag("--double-trig", options.double_trig, "Legacy trigonometry in double precision");
  sub->add_flag("--no-plots", options.no_plots, "Do not draw the plot");
  sub->add_option("--python", options.python, "Python interpreter with matplotlib");
  return sub;
}

int RunStudyFreezeCommand(const StudyFreezeOptions& options) {
  try {
    core::models::Case c = LoadCase(options.case_path, options.case_index, options.allow_any_table_path);
    core::compare::CheckConvertible(c);
    for (double e : options.epsi) {
      if (!(e >= 0 && e < 1)) {
        throw core::models::InputError("--epsi " + std::to_string(e) + ": EPSI must lie in [0, 1)");
      }
    }
    for (double h : options.dt1) {
      if (!(h > 0)) throw core::models::InputError("--dt1 " + std::to_string(h) + " must be positive");
    }
    if (options.t_end) {
      if (!(*options.t_end > c.control.t0)) {
        throw core::models::InputError("--t-end " + std::to_string(*options.t_end) +
                               " must be after TO = " + std::to_string(c.control.t0));
      }
      c.control.ttt = *options.t_end;
    }
    const fs::path dir(options.output_dir);
    CreateOutputDirectory(options.output_dir, {"freeze_study.txt", "freeze_study.csv"},
                          {options.case_path});
    core::compare::FreezeStudySweep sweep;
    for (double r : options.rates_deg_s) sweep.pitch_rates.push_back(r * core::models::units::kRadianPerDegree);
    sweep.epsi = options.epsi;
    sweep.dt1 = options.dt1;
    core::compare::ComparisonSettings settings;
    settings.rtol = options.rtol;
    settings.atol = options.atol;
    settings.error_factor = 0;  // a sweep: the reference's error is checked by `compare`
    settings.legacy.single_precision_trig = !options.double_trig;
    const std::vector<core::compare::FreezeStudyRow> rows = core::compare::RunFreezeStudy(c, sweep, settings);

    std::ostringstream text;
    text << "freeze-window study: " << c.title << " (" << options.case_path << ")\n"
         << "reference: quaternion DP5(4), rtol = " << options.rtol << ", atol = " << options.atol
         << "; growth = error at the first row after the window − error at the last before\n\n";
    core::compare::WriteFreezeStudyTable(text, rows, c.units);
    std::ofstream txt(dir / "freeze_study.txt");
    txt << text.str();
    std::ofstream csv(dir / "freeze_study.csv");
    core::compare::WriteFreezeStudyCsv(csv, rows, c.units);
    core::io::CheckWritten(txt, (dir / "freeze_study.txt").string());
    core::io::CheckWritten(csv, (dir / "freeze_study.csv").string());
    txt.close();
    csv.close();  // complete on disk before the plot script reads it
    if (!txt || !csv) throw core::models::OutputError("-o " + options.output_dir + ": cannot write");
    std::cout << text.str() << "wrote " << (dir / "freeze_study.csv").string()
              << ", freeze_study.txt\n";
    if (options.no_plots) return 0;
    std::string cmd;
    const PlotOutcome plots =
        DrawPlots(options.python, "plot_freeze_study.py", dir.string(), &cmd);
    if (plots == PlotOutcome::kNoBackend) {
      std::cerr << "drogue study freeze: no plotting backend (python3 with matplotlib) found; "
                   "the CSV and text are written (--no-plots skips the plot).\n";
      return 4;
    }
    if (plots == PlotOutcome::kFailed) {
      std::cerr << "drogue study freeze: the plot script failed (" << cmd << ")\n";
      return 4;
    }
    return 0;
  } catch (...) {
    return ReportFailure("drogue study freeze");
  }
}

}  // namespace drogue::tools
