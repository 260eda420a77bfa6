#pragma once
/// @file
/// The percentile bootstrap interval of a type-7 percentile (statistics.h), seeded and
/// reproducible. A resample draws n of the n sorted values with replacement; its j-th
/// smallest is x[⌊n·U_(j)⌋], U_(j) the j-th smallest of n uniforms on (0, 1) (⌊n·U⌋ is a
/// uniform index and ⌊n·⌋ keeps order), and U_(j) ~ Beta(j, n + 1 − j); the next one is
/// U_(j) + (1 − U_(j))(1 − V^{1/(n−j)}), the least of the n − j uniforms above it (V uniform).
/// So a resample's percentile costs two Beta draws instead of n draws and a sort: the same
/// distribution as the textbook resampling (tests/core/sweep/bootstrap_test.cc checks it
/// against one), at a cost that does not grow with n. Draws come from random_stream.h's
/// counter-based stream: a pure function of the key and the resample number.

#include <cstdint>
#include <vector>

namespace drogue::core::sweep {

/// Resamples per interval: the interval's ends are the 5th and 95th percentiles of this many
/// resampled percentiles (their own sampling error is ~ √(0.05·0.95/2000) = 0.5 % in level).
inline constexpr int kBootstrapResamples = 2000;
/// The interval's two-sided level.
inline constexpr double kBootstrapLevel = 0.90;

/// A two-sided interval [lo, hi] (±∞ where a value at ±∞ decides an end).
struct Interval {
  double lo = 0, hi = 0;
};

/// The kBootstrapLevel interval of the type-7 percentile p of `sorted` (ascending, not
/// empty; ±∞ allowed, as statistics.h places failed samples), from kBootstrapResamples
/// resamples drawn from the stream `key`.
Interval BootstrapPercentile(const std::vector<double>& sorted, double p, std::uint64_t key);

}  // namespace drogue::core::sweep
