#pragma once
/// @file
/// Plots are drawn by Python scripts in scripts/ with matplotlib (Agg backend); this finds an
/// interpreter that has it and runs a script on an output directory.

#include <string>

namespace drogue::tools {

/// The interpreter for the plots: `requested` if given, else $DROGUE_PYTHON, else the first
/// of python3, /usr/bin/python3 that imports matplotlib; empty when none does.
std::string FindPython(const std::string& requested);

/// Runs scripts/`script` (or $DROGUE_PLOT_SCRIPT when `env_override` names it) with `python`
/// on `dir`; true when it succeeded. `command` receives the command line for messages.
bool RunPlotScript(const std::string& python, const std::string& script,
                   const std::string& dir, std::string* command);

}  // namespace drogue::tools
