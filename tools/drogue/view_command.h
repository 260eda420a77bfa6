#pragma once
/// @file
/// `drogue view RUN.csv [OTHER.csv] -o view.html [--case CASE [--case-index N]]`
///
/// Writes one self-contained HTML page (tools/drogue/view_page.h) that replays RUN.csv in
/// 3-D in a browser, OTHER.csv drawn as a semi-transparent ghost: the booster as a cylinder
/// along its body x, the tether between its attachment points coloured by TENS (grey when
/// TENS = 0), the canopy sized by SP; a time slider, play/pause, speed, follow/stay camera;
/// the freeze windows (FROZEN = 1 rows) on the timeline; TENS and THEE plots with a cursor.
/// Each CSV is read by its header with its .units file beside it (core/io/run_table.h).
/// The geometry (D, A B C, AP) comes from --case; without it, a stated default
/// (tools/drogue/view_data.h).
///
/// Exit codes: 0 written; 2 bad input (a CSV that cannot be read or lacks a column, runs of
/// different length units, a case that cannot be read); 4 the viewer's sources (the
/// template, or three.js from `npm ci` in tools/viewer/) are not installed; 5 the page could
/// not be written.

#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

namespace drogue::tools {

/// Options of `drogue view`.
struct ViewOptions {
  std::vector<std::string> runs;   ///< RUN.csv [OTHER.csv]
  std::string output;              ///< -o view.html
  std::string case_path;           ///< --case: geometry (empty: defaults)
  int case_index = 1;              ///< which case of a stacked deck (1-based)
  bool allow_any_table_path = false;
};

/// Registers the subcommand; `options` must outlive the app.
CLI::App* RegisterViewCommand(CLI::App& app, ViewOptions& options);

/// The page's data for `runs` (1 or 2 CSV paths; labels from their file names) with the
/// geometry of `case_path` (empty: defaults). Throws InputError naming the file.
nlohmann::json ViewDataForRuns(const std::vector<std::string>& runs, const std::string& case_path,
                               int case_index, bool allow_any_table_path);

/// Runs it; returns the process exit code above (errors are printed on stderr).
int RunViewCommand(const ViewOptions& options);

}  // namespace drogue::tools
