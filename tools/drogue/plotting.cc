#include "tools/drogue/plotting.h"

#include <sys/wait.h>

#include <cstdlib>
#include <iostream>
#include <vector>

#ifndef DROGUE_SCRIPTS_DIR
#define DROGUE_SCRIPTS_DIR "scripts"
#endif

namespace drogue::tools {
namespace {

std::string Quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) {
    if (ch == '\'') {
      q += "'\\''";
    } else {
      q += ch;
    }
  }
  return q + "'";
}

/// The exit status of a std::system call, or -1 when it did not exit normally.
int ExitStatus(int raw) {
  if (raw == -1 || !WIFEXITED(raw)) return -1;
  return WEXITSTATUS(raw);
}

}  // namespace

PlotOutcome DrawPlots(const std::string& requested, const std::string& script,
                      const std::string& dir, std::string* command) {
  const char* script_env = std::getenv("DROGUE_PLOT_SCRIPT");
  const std::string path = script_env != nullptr && *script_env != '\0'
                               ? std::string(script_env)
                               : std::string(DROGUE_SCRIPTS_DIR) + "/" + script;
  std::vector<std::string> candidates;
  const char* env = std::getenv("DROGUE_PYTHON");
  if (!requested.empty()) {
    candidates = {requested};
  } else if (env != nullptr && *env != '\0') {
    candidates = {env};
  } else {
    candidates = {"/usr/bin/python3", "python3"};
  }
  constexpr int kCommandNotFound = 127;  // sh: the interpreter does not exist
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    *command = Quote(candidates[i]) + " " + Quote(path) + " " + Quote(dir);
    std::cout.flush();  // the script's own output follows ours
    // A candidate with a next one after it is told so: a missing matplotlib is then no
    // message of its own (the scripts read DROGUE_PLOT_CANDIDATE).
    const std::string run =
        (i + 1 < candidates.size() ? "DROGUE_PLOT_CANDIDATE=1 " : "") + *command;
    const int status = ExitStatus(std::system(run.c_str()));
    if (status == 0) return PlotOutcome::kDrawn;
    if (status != kCommandNotFound && status != kPlotNoMatplotlibStatus) {
      return PlotOutcome::kFailed;
    }
  }
  return PlotOutcome::kNoBackend;
}

}  // namespace drogue::tools
