#pragma once
/// @file
/// `drogue linearize CASE --at T [--model quaternion] [-o JACOBIAN.csv] [--case N]`: runs the
/// case with the quaternion formulation (RK4 at DT1) to the last output time at or before T,
/// forms the tangent-space Jacobian of the full-physics right-hand side there
/// (core/quaternion/quaternion_jacobian.h: per body δp_I, δv_I, δθ_B, δω_B; SI), and prints its
/// eigenvalues as the tethered system's modes (frequency [Hz], damping ratio, the share of
/// tether stretch in each), sorted, beside the 1974 program's FREQP estimate. The Jacobian
/// goes to stdout, or to a CSV with -o.

#include <string>

#include <CLI/CLI.hpp>

namespace drogue::tools {

/// Options of `drogue linearize`.
struct LinearizeOptions {
  std::string case_path;
  bool allow_any_table_path = false;  ///< --allow-any-table-path
  double at = 0;                     ///< [s] linearization time, in [T0, TTT]
  std::string model = "quaternion";  ///< only the quaternion formulation has a Jacobian
  std::string csv_path;              ///< Jacobian CSV; empty: printed
  int case_index = 1;                ///< which case of a stacked deck (1-based)
};

/// Registers the subcommand; `options` must outlive the app.
CLI::App* RegisterLinearizeCommand(CLI::App& app, LinearizeOptions& options);

/// Runs it; returns the process exit code (2: input error naming the option or field; 3: the
/// run failed before T).
int RunLinearizeCommand(const LinearizeOptions& options);

}  // namespace drogue::tools
