#pragma once
/// @file
/// SIGINT and SIGTERM turned into a stop request while an object of InterruptSignals lives
/// (a sweep), so the work done so far can be written before the process ends. The first
/// signal is recorded; a second one ends the process as the default action would (the
/// handlers are installed with SA_RESETHAND), so a stuck run can still be killed.

#include <csignal>

namespace drogue::tools {

/// Installs the handlers; the destructor restores the previous ones. One at a time.
class InterruptSignals {
 public:
  InterruptSignals();
  ~InterruptSignals();
  InterruptSignals(const InterruptSignals&) = delete;
  InterruptSignals& operator=(const InterruptSignals&) = delete;

  /// Whether SIGINT or SIGTERM arrived (async-signal-safe to set, cheap to poll).
  bool requested() const;
  /// The signal that arrived (0: none).
  int signal() const;

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

/// The exit code of a process ended by `signal`: 128 + its number (130 SIGINT, 143 SIGTERM).
int InterruptedExitCode(int signal);
/// "SIGINT", "SIGTERM" (or "signal N").
const char* SignalName(int signal);

}  // namespace drogue::tools
