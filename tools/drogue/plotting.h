#pragma once
/// @file
/// Plots are drawn by Python scripts in scripts/ with matplotlib (Agg backend): this runs a
/// script on an output directory with the first interpreter that has matplotlib.

#include <string>

namespace drogue::tools {

/// Exit status of the plot scripts when their interpreter has no matplotlib.
inline constexpr int kPlotNoMatplotlibStatus = 10;

/// What DrawPlots did.
enum class PlotOutcome {
  kDrawn,      ///< the script ran and succeeded
  kNoBackend,  ///< no candidate interpreter could run it (missing, or without matplotlib)
  kFailed,     ///< the script ran and failed
};

/// Runs scripts/`script` (or $DROGUE_PLOT_SCRIPT) on `dir` with `requested` if given, else
/// $DROGUE_PYTHON, else the first of /usr/bin/python3 (Debian's, which scripts/install-deps.sh
/// equips with matplotlib), python3 that can: a candidate that
/// is not found (status 127) or has no matplotlib (kPlotNoMatplotlibStatus) passes to the
/// next. No separate probe: it cost one more interpreter start-up (~0.5 s) per command.
/// `command` receives the last command line run, for messages.
PlotOutcome DrawPlots(const std::string& requested, const std::string& script,
                      const std::string& dir, std::string* command);

}  // namespace drogue::tools
