#pragma once
// Fuzz-harness helper: a failed property stops the process with a message (libFuzzer and
// the replay driver then report the input that did it).

#include <cstdio>
#include <cstdlib>

namespace drogue::fuzz {

/// Aborts with `what` when `ok` is false.
inline void Require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz property violated: %s\n", what);
  std::abort();
}

}  // namespace drogue::fuzz
