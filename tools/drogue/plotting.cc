#include "tools/drogue/plotting.h"

#include <cstdlib>
#include <iostream>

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

bool PythonHasMatplotlib(const std::string& python) {
  const std::string cmd = Quote(python) + " -c 'import matplotlib' >/dev/null 2>&1";
  return std::system(cmd.c_str()) == 0;
}

}  // namespace

std::string FindPython(const std::string& requested) {
  if (!requested.empty()) return PythonHasMatplotlib(requested) ? requested : "";
  if (const char* env = std::getenv("DROGUE_PYTHON"); env != nullptr && *env != '\0') {
    return PythonHasMatplotlib(env) ? env : "";
  }
  for (const char* candidate : {"python3", "/usr/bin/python3"}) {
    if (PythonHasMatplotlib(candidate)) return candidate;
  }
  return "";
}

bool RunPlotScript(const std::string& python, const std::string& script,
                   const std::string& dir, std::string* command) {
  const char* script_env = std::getenv("DROGUE_PLOT_SCRIPT");
  const std::string path = script_env != nullptr && *script_env != '\0'
                               ? std::string(script_env)
                               : std::string(DROGUE_SCRIPTS_DIR) + "/" + script;
  *command = Quote(python) + " " + Quote(path) + " " + Quote(dir);
  std::cout.flush();  // the script's own output follows ours
  return std::system(command->c_str()) == 0;
}

}  // namespace drogue::tools
