#include "tools/drogue/interrupt_signals.h"

#include <atomic>

namespace drogue::tools {
namespace {

// A lock-free atomic may be stored from a signal handler.
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "stored from a signal handler");

extern "C" void RecordSignal(int signal) { g_signal.store(signal, std::memory_order_relaxed); }

}  // namespace

InterruptSignals::InterruptSignals() {
  g_signal.store(0);
  struct sigaction action {};
  action.sa_handler = RecordSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

InterruptSignals::~InterruptSignals() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

bool InterruptSignals::requested() const { return g_signal.load(std::memory_order_relaxed) != 0; }

int InterruptSignals::signal() const { return g_signal.load(std::memory_order_relaxed); }

int InterruptedExitCode(int signal) { return 128 + signal; }

const char* SignalName(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "a signal";
}

}  // namespace drogue::tools
