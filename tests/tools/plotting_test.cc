// Tests tools/drogue/plotting.h: a plot script's exit status decides the outcome; an
// interpreter that is missing or lacks matplotlib (the scripts' status 10) is "no backend",
// any other failure is a failed plot, not a reason to try another interpreter. A PlotJob's
// script, started early, draws only when told to, and one that exited before it was told
// (no matplotlib) costs the command nothing (no SIGPIPE).
#include "tools/drogue/plotting.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include <unistd.h>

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

/// A shell "plot script" for a PlotJob: with --when-ready it reads one line and, if that is
/// "draw", writes DIR/drawn and exits with `status`; without the line it exits 0.
std::filesystem::path WaitingScript(int status) {
  const std::filesystem::path script = std::filesystem::path(::testing::TempDir()) /
                                       ("drogue_plot_wait_" + std::to_string(status) + ".sh");
  std::ofstream(script) << "[ \"$2\" = --when-ready ] || exit 99\n"
                        << "read line || exit 0\n"
                        << "[ \"$line\" = draw ] || exit 0\n"
                        << "touch \"$1/drawn\"\n"
                        << "exit " << status << "\n";
  return script;
}

std::filesystem::path CleanDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(PlotJob, DrawsOnlyWhenTold) {
  const std::filesystem::path script = WaitingScript(0);
  setenv("DROGUE_PLOT_SCRIPT", script.c_str(), 1);
  const std::filesystem::path told = CleanDir("plot_job_told");
  const std::filesystem::path untold = CleanDir("plot_job_untold");
  {
    PlotJob job("/bin/sh", "unused.py", told.string());
    std::string command;
    EXPECT_EQ(job.Draw(&command), PlotOutcome::kDrawn);
    EXPECT_NE(command.find("--when-ready"), std::string::npos) << command;
  }
  { PlotJob job("/bin/sh", "unused.py", untold.string()); }  // destroyed: end of input
  unsetenv("DROGUE_PLOT_SCRIPT");
  EXPECT_TRUE(std::filesystem::exists(told / "drawn"));
  EXPECT_FALSE(std::filesystem::exists(untold / "drawn"));
}

TEST(PlotJob, StatusDecidesTheOutcome) {
  const std::filesystem::path dir = CleanDir("plot_job_status");
  for (const auto& [status, outcome] :
       {std::pair{1, PlotOutcome::kFailed}, std::pair{kPlotNoMatplotlibStatus, PlotOutcome::kNoBackend}}) {
    setenv("DROGUE_PLOT_SCRIPT", WaitingScript(status).c_str(), 1);
    PlotJob job("/bin/sh", "unused.py", dir.string());
    std::string command;
    EXPECT_EQ(job.Draw(&command), outcome) << status;
  }
  unsetenv("DROGUE_PLOT_SCRIPT");
}

TEST(PlotJob, ScriptGoneBeforeDrawIsNoBackendNotASignal) {
  // The script exits at once (as plot_backend.py does without matplotlib): writing "draw"
  // to it afterwards must not raise SIGPIPE in the command.
  const std::filesystem::path script = std::filesystem::path(::testing::TempDir()) / "drogue_plot_gone.sh";
  std::ofstream(script) << "exit " << kPlotNoMatplotlibStatus << "\n";
  setenv("DROGUE_PLOT_SCRIPT", script.c_str(), 1);
  PlotJob job("/bin/sh", "unused.py", CleanDir("plot_job_gone").string());
  usleep(200000);  // let it exit first (the order the test is about; either order must work)
  std::string command;
  EXPECT_EQ(job.Draw(&command), PlotOutcome::kNoBackend);
  unsetenv("DROGUE_PLOT_SCRIPT");
}

TEST(PlotJob, MissingInterpreterIsNoBackend) {
  PlotJob job("/nonexistent/python3", "unused.py", CleanDir("plot_job_missing").string());
  std::string command;
  EXPECT_EQ(job.Draw(&command), PlotOutcome::kNoBackend);
}

}  // namespace
}  // namespace drogue::tools
