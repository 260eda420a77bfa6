#include "core/sweep/sweep_memory.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "core/models/error.h"

using drogue::core::models::InputError;

namespace drogue::core::sweep {
namespace {

std::string Gigabytes(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f GB", bytes / 1e9);
  return buf;
}

}  // namespace

std::uint64_t UsableMemoryBytes() {
  std::uint64_t usable = 0;
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page = sysconf(_SC_PAGESIZE);
  if (pages > 0 && page > 0) usable = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
  rlimit limit{};
  if (getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
    const auto as = static_cast<std::uint64_t>(limit.rlim_cur);
    usable = usable == 0 ? as : std::min(usable, as);
  }
  return usable;
}

void CheckSweepMemory(std::int64_t samples, std::uint64_t bytes_per_sample, std::string_view hint) {
  const std::uint64_t usable = UsableMemoryBytes();
  const double need = static_cast<double>(samples) * static_cast<double>(bytes_per_sample);
  if (usable == 0 || need <= static_cast<double>(usable)) return;
  throw InputError("sweep.samples = " + std::to_string(samples) + ": the sweep would hold about " +
                   Gigabytes(need) + " of results (" + std::to_string(bytes_per_sample) +
                   " bytes a sample) until its outputs are written, more than the " +
                   Gigabytes(static_cast<double>(usable)) +
                   " this process may use (physical memory, or ulimit -v); " + std::string(hint));
}

}  // namespace drogue::core::sweep
