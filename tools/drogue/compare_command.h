#pragma once
/// @file
/// `drogue compare CASE [-o DIR] [--t-end T] [--rtol R --atol A] [--threshold KEY=VALUE]…`
/// `[--no-plots] [--python PY] [--epsi E] [--exact REF.csv [--exact-frame nesc|1974]`
/// `[--exact-interp torque-free|slerp]] [--decelerator-damping listing|roll-invariant]`
///
/// Runs the case with the 1974 formulation (legacy) and the quaternion one (the reference:
/// DP5(4) at a tight tolerance, its initial state converted from the legacy Euler angles and
/// rates by the shared case), and writes into DIR:
///
/// - legacy.csv, quaternion.csv — both runs' rows (TrajectoryCsvWriter, case units);
/// - differences.csv — per-quantity differences at the common rows (core/compare);
/// - report.txt (also printed), report.json — divergence statistics, freeze windows,
///   the reference's own estimated error (a rerun at `error_factor`× looser tolerances) and
///   the verdicts;
/// - compare_*.png — plots by scripts/plot_compare.py (matplotlib, Agg);
/// - view.html — the 3-D replay (`drogue view legacy.csv quaternion.csv --case CASE`: legacy
///   drawn solid, the quaternion reference as the ghost), unless --no-view or --no-plots.
///
/// With --exact, an exact attitude and body-rate history of a single body (the torque-free
/// reference format, core/compare/exact_reference.h) is evaluated at every compared row and
/// both formulations' errors against it are reported: the section "Against the exact
/// solution" of report.txt, "exact" in report.json, exact_* columns in differences.csv.
///
/// The reference uses the listing's decelerator damping law unless --decelerator-damping
/// roll-invariant: a comparison measures the formulations (integration, kinematics,
/// freezing), so both sides share the physics; the roll-invariant law is a physics change
/// (docs/quaternion-formulation.md) that would otherwise be counted as divergence.
///
/// The reference rows are every DT1/5 (the legacy step near vertical), so every legacy row
/// has a reference row at its time unless the inflation model halved a legacy step.
///
/// Exit codes: 0 the reports (and plots) are written, whatever the verdict; 2 bad use (a case
/// that cannot be read or converted, an output directory that cannot be created, a bad
/// threshold); 3 a run failed part-way (reports of the rows so far are still written);
/// 4 plots were requested but no plotting backend (python3 with matplotlib) was found or the
/// script failed, or the viewer's sources (three.js: `npm ci` in tools/viewer/) are not
/// installed — the text and JSON reports are written all the same.

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/app/compare_request.h"

namespace drogue::tools {

/// Options of `drogue compare`: the comparison's own (core/app/compare_request.h, shared with
/// drogue.compare, defaults there) and the command line's files, plots and output.
struct CompareOptions {
  std::string case_path;
  bool allow_any_table_path = false;  ///< --allow-any-table-path
  std::string output_dir = "compare_out";
  int case_index = 1;              ///< which case of a stacked deck (1-based)
  /// --rtol, --atol, --error-factor, --threshold, --double-trig, --dt1, --t-end, --epsi,
  /// --euler, --decelerator-damping, --max-steps, --max-rows.
  core::app::CompareRequest request;
  bool no_plots = false;           ///< neither the PNG plots nor view.html
  bool no_view = false;            ///< no view.html (tools/drogue/view_command.h)
  /// Interpreter for the plot script; empty: $DROGUE_PYTHON, then the first of
  /// /usr/bin/python3, python3 that has matplotlib (tools/drogue/plotting.h).
  std::string python;
  bool quiet = false;              ///< do not print the text report on stdout
  std::string exact_path;          ///< exact single-body history (empty: none)
  std::string exact_frame = "nesc";           ///< its axes: nesc (mapped by T) or 1974
  std::string exact_interp = "torque-free";   ///< between its samples: torque-free or slerp
};

/// Registers the subcommand; `options` must outlive the app.
CLI::App* RegisterCompareCommand(CLI::App& app, CompareOptions& options);

/// Runs it; returns the process exit code above (errors are printed on stderr).
int RunCompareCommand(const CompareOptions& options);

}  // namespace drogue::tools
