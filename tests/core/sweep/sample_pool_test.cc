// Tests core/sweep/sample_pool.h: a pool whose threads cannot all be created runs every
// sample on those it could (a thread the system refuses was std::terminate); a thread count
// outside 1 … kMaxSweepThreads is an InputError naming it; a stop request leaves the first
// samples run; an exception in a sample is rethrown, not std::terminate.
#include "core/sweep/sample_pool.h"

#include <sys/resource.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <new>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "core/models/error.h"

using drogue::core::models::InputError;

namespace drogue::core::sweep {
namespace {

/// The process's address space now [bytes] (/proc/self/statm's first field, in pages).
std::uint64_t AddressSpaceBytes() {
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

/// In a child: the address space capped 48 MiB above its present size, so at most a few of
/// 64 threads' 8 MiB stacks fit; exits 0 when the pool still ran all 1000 samples on fewer
/// threads and said how many.
[[noreturn]] void RunPoolWithCappedAddressSpace() {
  const rlim_t cap = AddressSpaceBytes() + (48u << 20);
  const rlimit limit{cap, cap};
  setrlimit(RLIMIT_AS, &limit);
  std::vector<int> ran(1000, 0);
  int created = 0;
  PoolControl control;
  control.fewer_threads = [&](int c, int) { created = c; };
  const PoolOutcome out = RunOnPool(
      1000, 64, [&](std::int64_t i) { ran[static_cast<std::size_t>(i)] = 1; }, {}, control);
  int all = 1;
  for (int r : ran) all &= r;
  std::fprintf(stderr, "created %d threads\n", out.threads);
  std::exit(all == 1 && out.done == 1000 && out.threads < 64 && created == out.threads ? 0 : 1);
}

TEST(SamplePool, ThreadsThatCannotBeCreatedLeaveTheSamplesToTheOthers) {
  EXPECT_EXIT(RunPoolWithCappedAddressSpace(), ::testing::ExitedWithCode(0), "created [0-9]+ threads");
}

TEST(SamplePool, ThreadCountOutsideItsRangeIsRefusedNamingIt) {
  const auto run = [](std::int64_t) {};
  try {
    RunOnPool(10, kMaxSweepThreads + 1, run, {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("threads 257: must be at most 256"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RunOnPool(10, 0, run, {}), InputError);
  EXPECT_THROW(CheckThreadCount(1000, "--threads"), InputError);
  EXPECT_NO_THROW(CheckThreadCount(kMaxSweepThreads, "--threads"));
}

TEST(SamplePool, StopLeavesTheFirstSamplesRun) {
  std::atomic<std::int64_t> runs{0};
  std::vector<int> ran(10000, 0);
  PoolControl control;
  control.stop = [&]() { return runs.load() >= 100; };
  const PoolOutcome out = RunOnPool(
      10000, 4, [&](std::int64_t i) { ran[static_cast<std::size_t>(i)] = 1; ++runs; }, {}, control);
  ASSERT_GE(out.done, 100);
  EXPECT_LT(out.done, 10000);
  for (std::int64_t i = 0; i < 10000; ++i) EXPECT_EQ(ran[static_cast<std::size_t>(i)], i < out.done ? 1 : 0) << i;
}

TEST(SamplePool, AnExceptionInASampleIsRethrownNotTerminate) {
  EXPECT_THROW(RunOnPool(
                   1000, 4,
                   [](std::int64_t i) {
                     if (i == 500) throw std::bad_alloc();
                   },
                   {}),
               std::bad_alloc);
}

}  // namespace
}  // namespace drogue::core::sweep
