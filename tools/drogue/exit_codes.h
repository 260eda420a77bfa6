#pragma once
/// @file
/// The process exit codes of every drogue command, and the one place that turns an
/// exception into a message and a code (docs/reliability.md lists them).

#include <string_view>

namespace drogue::tools {

/// Exit codes (README "Commands", docs/reliability.md).
enum ExitCode : int {
  kExitOk = 0,
  kExitInternal = 1,     ///< an unexpected exception (a bug), or out of memory
  kExitInput = 2,        ///< bad input: case, option, command line (core::InputError, CLI11)
  kExitRun = 3,          ///< a run failed part-way (core::RunError); rows before it are kept
  kExitNoPlots = 4,      ///< plots asked for without a plotting backend (text/CSV written)
  kExitOutput = 5,       ///< an output could not be written (core::OutputError)
  kExitSigint = 130,     ///< a sweep stopped by SIGINT (128 + 2): the samples run are written
  kExitSigterm = 143,    ///< likewise by SIGTERM (128 + 15)
};

/// Call inside `catch (...)`: prints "COMMAND: message" on stderr for the exception being
/// handled and returns its exit code. Never throws.
int ReportFailure(std::string_view command) noexcept;

}  // namespace drogue::tools
