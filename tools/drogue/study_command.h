#pragma once
/// @file
/// `drogue study freeze CASE [--rates R,…] [--epsi E,…] [--dt1 H,…] [-o DIR] [--no-plots]`
///
/// Sweeps the initial pitch rate (deg/s), EPSI and the legacy step over a case and tabulates
/// the error of the 1974 acceleration freeze per window against the quaternion reference:
/// DIR/freeze_study.csv, DIR/freeze_study.txt (also printed) and DIR/freeze_study.png
/// (scripts/plot_freeze_study.py). Exit codes as `drogue compare`: 0 written, 2 bad use,
/// 3 a run failed part-way, 4 no plotting backend (the CSV and text are written).

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace drogue::tools {

/// Options of `drogue study freeze`.
struct StudyFreezeOptions {
  std::string case_path;
  bool allow_any_table_path = false;  ///< --allow-any-table-path
  std::string output_dir = "study_freeze_out";
  int case_index = 1;
  std::vector<double> rates_deg_s;  ///< initial pitch rates [deg/s]; empty: the case's
  std::vector<double> epsi;         ///< EPSI values; empty: the case's
  std::vector<double> dt1;          ///< legacy steps [s]; empty: the case's DT1
  std::optional<double> t_end;      ///< [s] instead of TTT
  double rtol = 1e-10;              ///< reference DP5(4) tolerances
  double atol = 1e-10;
  bool double_trig = false;
  bool no_plots = false;
  std::string python;
};

/// Registers `study` with its `freeze` subcommand; `options` must outlive the app.
CLI::App* RegisterStudyCommand(CLI::App& app, StudyFreezeOptions& options);

/// Runs `study freeze`; returns the exit code.
int RunStudyFreezeCommand(const StudyFreezeOptions& options);

}  // namespace drogue::tools
