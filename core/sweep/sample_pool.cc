#include "core/sweep/sample_pool.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "core/models/error.h"

using drogue::core::models::InputError;

namespace drogue::core::sweep {

void CheckThreadCount(int threads, std::string_view option) {
  const std::string where = std::string(option) + " " + std::to_string(threads);
  if (threads < 1) throw InputError(where + ": must be at least 1");
  if (threads > kMaxSweepThreads) {
    throw InputError(where + ": must be at most " + std::to_string(kMaxSweepThreads) +
                     " (more threads than any machine's cores gain nothing, and their stacks "
                     "may not fit in memory)");
  }
}

PoolOutcome RunOnPool(std::int64_t count, int threads, const std::function<void(std::int64_t)>& run,
                      const std::function<void(std::int64_t, std::int64_t)>& progress,
                      const PoolControl& control) {
  CheckThreadCount(threads, "threads");
  std::atomic<std::int64_t> next{0};
  std::int64_t done = 0;  // guarded by progress_mutex
  std::mutex progress_mutex;
  // An exception escaping a std::thread's function is std::terminate: the first one a worker
  // meets (std::bad_alloc when memory runs out) stops the pool and is rethrown by the caller.
  std::exception_ptr failure;  // guarded by progress_mutex
  std::atomic<bool> failed{false};
  auto worker = [&]() {
    while (!failed && !(control.stop && control.stop())) {
      const std::int64_t i = next.fetch_add(1);
      if (i >= count) return;
      try {
        run(i);
        std::lock_guard<std::mutex> lock(progress_mutex);
        ++done;
        if (progress) progress(done, count);
      } catch (...) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        if (!failure) failure = std::current_exception();
        failed = true;
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(threads - 1));
  // The caller's thread is one of the workers, so a pool whose threads cannot be created
  // still runs every sample.
  for (int t = 1; t < threads; ++t) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {  // EAGAIN: a thread or memory limit
      break;
    }
  }
  const int created = static_cast<int>(pool.size()) + 1;
  if (created < threads && control.fewer_threads) control.fewer_threads(created, threads);
  worker();
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  // Every index taken ran to its end, so the samples run are 0 … min(next, count) − 1.
  return {std::min(next.load(), count), created};
}

}  // namespace drogue::core::sweep
