#pragma once
/// @file
/// Plots are drawn by Python scripts in scripts/ with matplotlib (Agg backend): this runs a
/// script on an output directory with the first interpreter that has matplotlib.

#include <sys/types.h>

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

/// A plot script started before its inputs exist, so that the interpreter and matplotlib
/// load (~0.4 s) while the command computes: the first candidate of DrawPlots is started at
/// once with `--when-ready` and waits on its standard input; Draw() tells it to draw and
/// waits for it. A job destroyed without Draw() (the command failed, or decided to draw
/// nothing) closes that input: the script exits without drawing, and is reaped.
/// The script must accept `--when-ready` (scripts/plot_sweep.py does).
class PlotJob {
 public:
  PlotJob(std::string requested, std::string script, std::string dir);
  ~PlotJob();
  PlotJob(const PlotJob&) = delete;
  PlotJob& operator=(const PlotJob&) = delete;

  /// Draws as DrawPlots would: the waiting script first, then, if it was not found or had
  /// no matplotlib, the other candidates in turn (started then). Once only.
  PlotOutcome Draw(std::string* command);

 private:
  std::string requested_, script_, dir_;
  pid_t pid_ = -1;      ///< the waiting script, or -1 when it could not be started
  int to_script_ = -1;  ///< our end of its standard input
  int spawn_status_ = 0;  ///< the status a start that failed stands for (127: not found)
};

}  // namespace drogue::tools
