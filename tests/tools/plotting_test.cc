// Tests tools/drogue/plotting.h: a plot script's exit status decides the outcome; an
// interpreter that is missing or lacks matplotlib (the scripts' status 10) is "no backend",
// any other failure is a failed plot, not a reason to try another interpreter.
#include "tools/drogue/plotting.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace drogue::tools {
namespace {

/// A shell "plot script" exiting with `status`, run by /bin/sh as the interpreter.
PlotOutcome DrawWith(const std::string& interpreter, int status) {
  const std::filesystem::path script =
      std::filesystem::temp_directory_path() / ("drogue_plot_" + std::to_string(status) + ".sh");
  std::ofstream(script) << "exit " << status << "\n";
  setenv("DROGUE_PLOT_SCRIPT", script.c_str(), 1);
  std::string command;
  const PlotOutcome outcome = DrawPlots(interpreter, "unused.py", "/tmp", &command);
  unsetenv("DROGUE_PLOT_SCRIPT");
  std::filesystem::remove(script);
  EXPECT_NE(command.find(script.string()), std::string::npos) << command;
  return outcome;
}

TEST(Plotting, ExitStatusDecidesTheOutcome) {
  EXPECT_EQ(DrawWith("/bin/sh", 0), PlotOutcome::kDrawn);
  EXPECT_EQ(DrawWith("/bin/sh", kPlotNoMatplotlibStatus), PlotOutcome::kNoBackend);
  EXPECT_EQ(DrawWith("/bin/sh", 1), PlotOutcome::kFailed);
  EXPECT_EQ(DrawWith("/bin/sh", 2), PlotOutcome::kFailed);  // e.g. Python's own usage error
}

TEST(Plotting, MissingInterpreterIsNoBackend) {
  EXPECT_EQ(DrawWith("/nonexistent/python3", 0), PlotOutcome::kNoBackend);
}

}  // namespace
}  // namespace drogue::tools
