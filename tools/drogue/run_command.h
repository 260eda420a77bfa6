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

#include "core/models/work_limits.h"

namespace drogue::tools {

/// Options of `drogue run`.
struct RunOptions {
  std::string case_path;
  bool allow_any_table_path = false;  ///< --allow-any-table-path
  /// Empty: legacy, or quaternion for a case with a body given directly (which the legacy
  /// formulation cannot run).
  std::string model;
  std::string csv_path;
  std::string report_path;
  std::optional<double> dt1;   ///< [s] DT1 override for step studies (legacy)
  bool double_trig = false;    ///< evaluate the legacy trigonometry in double precision
  std::optional<int> case_index;  ///< --case: one case of a stacked deck (1-based); else all
  std::string integrator = "rk4";  ///< quaternion: rk4 | dopri5
  double rtol = 1e-8;          ///< quaternion DP5(4) relative tolerance
  double atol = 1e-8;          ///< quaternion DP5(4) absolute tolerance (SI state)
  core::WorkLimits limits;     ///< --max-steps, --max-rows, --max-work
  std::string mass_rates = "legacy";  ///< quaternion apparent-mass rates: legacy | kirchhoff
  std::string euler = "continuous";   ///< quaternion rows' Euler angles: continuous | principal
  /// quaternion decelerator damping law: roll-invariant | listing
  std::string decelerator_damping = "roll-invariant";
  /// quaternion added-mass terms: listing | complete | a set of coupling, density-rate,
  /// inertia-rates (core::AddedMassTermsFromName)
  std::string added_mass_terms = "listing";
  /// The quaternion-pair options given on the command line, by key ("integrator", "euler" …,
  /// core/app/option_checks.h): a sequence case refuses them rather than ignore them.
  std::vector<std::string> pair_options_given;
};

/// Registers the subcommand; `options` must outlive the app.
CLI::App* RegisterRunCommand(CLI::App& app, RunOptions& options);

/// Runs it; returns the process exit code (errors are printed naming the field); for a
/// stacked deck the largest of the cases' codes.
int RunRunCommand(const RunOptions& options);

}  // namespace drogue::tools
