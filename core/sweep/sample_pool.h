#pragma once
/// @file
/// The thread pool of a sweep: runs samples first … last − 1 on N std::threads. A worker
/// takes the next index from an atomic counter and the caller stores sample i's result at
/// index i, so results do not depend on the thread count or on which thread ran which
/// sample. Shared by the pair-case runner (sweep_runner.h) and the sequence runner
/// (sequence_sweep.h).
///
/// Two things can cut a pool short without losing a sample's result: a thread the system
/// cannot create (std::system_error: a process or address-space limit) leaves the samples to
/// the threads that were created (the caller's own at least), and a stop request (`drogue
/// sweep` makes SIGINT and SIGTERM one) makes each worker finish its sample and take no
/// other, so the samples run are always the first ones, 0 … done − 1.

#include <cstdint>
#include <functional>
#include <string_view>

namespace drogue::core::sweep {

/// The most worker threads a sweep takes (`--threads`, `threads=`): far above any core count
/// a sweep can use, and low enough that the threads' stacks (8 MiB each by default) fit in a
/// 4 GiB address space.
inline constexpr int kMaxSweepThreads = 256;

/// Throws InputError "OPTION N: must be at least 1" / "…: must be at most 256 …" unless
/// 1 ≤ threads ≤ kMaxSweepThreads.
void CheckThreadCount(int threads, std::string_view option);

/// What a pool ran.
struct PoolOutcome {
  std::int64_t done = 0;  ///< samples 0 … done − 1 ran (count unless stopped)
  int threads = 0;        ///< threads that ran them (fewer than asked when creation failed)
};

/// How a caller steers a pool (both members may be empty).
struct PoolControl {
  /// Called by each worker before it takes an index: once true, no further index is taken.
  std::function<bool()> stop;
  /// Called (on the caller's thread, once the others are started) when only `created` of the `asked`
  /// threads could be created; the pool runs on those.
  std::function<void(int created, int asked)> fewer_threads;
};

/// Calls run(i) for i = 0, 1, … count − 1 on `threads` threads (1 … kMaxSweepThreads, else
/// InputError naming "threads"; 1 runs on the caller's thread), and progress(done, count)
/// after each (serialized, never two at once; may be empty). run should record a sample's
/// failure in its result; an exception it throws (std::bad_alloc) stops the pool, and the
/// first one is rethrown here once every thread has ended.
PoolOutcome RunOnPool(std::int64_t count, int threads, const std::function<void(std::int64_t)>& run,
                      const std::function<void(std::int64_t, std::int64_t)>& progress,
                      const PoolControl& control = {});

}  // namespace drogue::core::sweep
