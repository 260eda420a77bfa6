#pragma once
/// @file
/// The thread pool of a sweep: runs samples first … last − 1 on N std::threads. A worker
/// takes the next index from an atomic counter and the caller stores sample i's result at
/// index i, so results do not depend on the thread count or on which thread ran which
/// sample. Shared by the pair-case runner (sweep_runner.h) and the sequence runner
/// (sequence_sweep.h).

#include <cstdint>
#include <functional>

namespace drogue::core::sweep {

/// Calls run(i) for every i in [0, count) on `threads` threads (≥ 1; 1 runs on the caller's
/// thread), and progress(done, count) after each (serialized, never two at once; may be
/// empty). run must not throw.
void RunOnPool(std::int64_t count, int threads, const std::function<void(std::int64_t)>& run,
               const std::function<void(std::int64_t, std::int64_t)>& progress);

}  // namespace drogue::core::sweep
