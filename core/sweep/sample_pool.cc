#include "core/sweep/sample_pool.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>
#include <vector>

namespace drogue::core::sweep {

void RunOnPool(std::int64_t count, int threads, const std::function<void(std::int64_t)>& run,
               const std::function<void(std::int64_t, std::int64_t)>& progress) {
  std::atomic<std::int64_t> next{0};
  std::int64_t done = 0;  // guarded by progress_mutex
  std::mutex progress_mutex;
  auto worker = [&]() {
    for (std::int64_t i = next.fetch_add(1); i < count; i = next.fetch_add(1)) {
      run(i);
      std::lock_guard<std::mutex> lock(progress_mutex);
      ++done;
      if (progress) progress(done, count);
    }
  };
  const int n = std::max(1, threads);
  if (n == 1) {
    worker();
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
}

}  // namespace drogue::core::sweep
