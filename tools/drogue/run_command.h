#pragma once
/// @file
/// `drogue run CASE [--model legacy|quaternion] [-o OUT.csv] [--report OUT.txt]`
/// `[--integrator rk4|dopri5] [--rtol R --atol A]` (quaternion; --dt1 sets its RK4 step)
/// `[--max-steps N] [--max-rows N] [--max-work N]` (the work limits, core/models/work_limits.h;
/// --max-work: a sequence case's steps × state size).
/// A stacked deck without `--case N` runs every case in turn, as the 1974 program did, with
/// one output set per case (OUT.csv, OUT-2.csv …; the report likewise); `--report` starts
/// each case's report with the 1974 input listing (core/io/input_echo.h).

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/app/run_request.h"

namespace drogue::tools {

/// Options of `drogue run`: the run's own (core/app/run_request.h, shared with drogue.run,
/// defaults there; a sequence case takes its rtol, atol and limits) and the command line's
/// case, outputs and stack.
struct RunOptions {
  std::string case_path;
  bool allow_any_table_path = false;  ///< --allow-any-table-path
  /// --model, --integrator, --rtol, --atol, --dt1, --double-trig, --apparent-mass-rates,
  /// --euler, --decelerator-damping, --added-mass-terms, --max-steps, --max-rows, --max-work.
  core::app::PairRunRequest request;
  std::string csv_path;
  std::string report_path;
  std::optional<int> case_index;  ///< --case: one case of a stacked deck (1-based); else all
  /// The quaternion-pair options given on the command line, by key ("integrator", "euler" …,
  /// core/app/option_checks.h): a sequence case refuses them rather than ignore them.
  std::vector<std::string> pair_options_given;
  /// --resolve-risers: a sequence case's beaded risers resolved throughout (no reduction).
  bool resolve_risers = false;
};

/// Registers the subcommand; `options` must outlive the app.
CLI::App* RegisterRunCommand(CLI::App& app, RunOptions& options);

/// Runs it; returns the process exit code (errors are printed naming the field); for a
/// stacked deck the largest of the cases' codes.
int RunRunCommand(const RunOptions& options);

}  // namespace drogue::tools
