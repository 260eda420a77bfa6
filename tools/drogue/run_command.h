#pragma once
/// @file
/// `drogue run CASE [--model legacy|quaternion] [-o OUT.csv] [--report OUT.txt]`
/// `[--integrator rk4|dopri5] [--rtol R --atol A]` (quaternion; --dt1 sets its RK4 step)
/// `[--max-steps N] [--max-rows N]` (the work limits, core/models/work_limits.h).

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/models/work_limits.h"

namespace drogue::tools {

/// Options of `drogue run`.
struct RunOptions {
  std::string case_path;
  bool allow_any_table_path = false;  ///< --allow-any-table-path
  std::string model = "legacy";
  std::string csv_path;
  std::string report_path;
  std::optional<double> dt1;   ///< [s] DT1 override for step studies (legacy)
  bool double_trig = false;    ///< evaluate the legacy trigonometry in double precision
  int case_index = 1;          ///< which case of a stacked deck (1-based)
  std::string integrator = "rk4";  ///< quaternion: rk4 | dopri5
  double rtol = 1e-8;          ///< quaternion DP5(4) relative tolerance
  double atol = 1e-8;          ///< quaternion DP5(4) absolute tolerance (SI state)
  core::WorkLimits limits;     ///< --max-steps, --max-rows
  std::string mass_rates = "legacy";  ///< quaternion apparent-mass rates: legacy | kirchhoff
  std::string euler = "continuous";   ///< quaternion rows' Euler angles: continuous | principal
  /// quaternion decelerator damping law: roll-invariant | listing
  std::string decelerator_damping = "roll-invariant";
};

/// Registers the subcommand; `options` must outlive the app.
CLI::App* RegisterRunCommand(CLI::App& app, RunOptions& options);

/// Runs it; returns the process exit code (errors are printed naming the field).
int RunRunCommand(const RunOptions& options);

}  // namespace drogue::tools
