// Tests core/sweep/bootstrap.h: the order-statistic shortcut against textbook resampling, and
// its reproducibility.
#include "core/sweep/bootstrap.h"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "core/sweep/random_stream.h"
#include "core/sweep/statistics.h"

namespace drogue::core::sweep {
namespace {

TEST(BootstrapPercentile, MatchesTextbookResampling) {
  // x = 1, 4, 9, …, n² (n = 40, uneven gaps). The textbook bootstrap: draw n indices with
  // replacement, sort, take the type-7 percentile; 20000 times. Its 5 % and 95 % points must
  // agree with the shortcut's within their sampling error: each end is a quantile of ~2000
  // (shortcut) draws, standard error in level √(0.05·0.95/2000) ≈ 0.005, i.e. a fraction of
  // the gap between neighbouring values; 1.5 gaps at the end's position is over 5 SE.
  constexpr std::size_t kN = 40;
  constexpr int kTextbook = 20000;
  std::vector<double> x;
  for (std::size_t i = 1; i <= kN; ++i) x.push_back(static_cast<double>(i * i));
  for (double p : {0.5, 0.95}) {
    std::vector<double> boot;
    std::uint64_t word = 0;
    const std::uint64_t key = StreamKey(7, StreamDomain::kSampleDraw, 99, 0);
    for (int b = 0; b < kTextbook; ++b) {
      std::vector<double> r;
      for (std::size_t i = 0; i < kN; ++i) {
        r.push_back(x[static_cast<std::size_t>(UnitOpen(StreamWord(key, word++)) * kN)]);
      }
      std::sort(r.begin(), r.end());
      boot.push_back(Percentile(r, p));
    }
    std::sort(boot.begin(), boot.end());
    const Interval got = BootstrapPercentile(x, p, 12345);
    const double lo = Percentile(boot, 0.05), hi = Percentile(boot, 0.95);
    const auto gap = [&](double v) {  // the spacing of x around v: 2√v + 1
      return 2 * std::sqrt(v) + 1;
    };
    EXPECT_NEAR(got.lo, lo, 1.5 * gap(lo)) << "P" << 100 * p;
    EXPECT_NEAR(got.hi, hi, 1.5 * gap(hi)) << "P" << 100 * p;
    EXPECT_LT(got.lo, got.hi);
  }
}

TEST(BootstrapPercentile, SameKeySameIntervalBitForBit) {
  std::vector<double> x;
  for (int i = 0; i < 500; ++i) x.push_back(std::sin(i) * 100 + i);
  std::sort(x.begin(), x.end());
  const Interval a = BootstrapPercentile(x, 0.99, 42);
  const Interval b = BootstrapPercentile(x, 0.99, 42);
  EXPECT_EQ(a.lo, b.lo);
  EXPECT_EQ(a.hi, b.hi);
  // Another key draws other resamples (at P50, where the resampled values spread over many
  // distinct interpolations; P99's ends fall on the same few order statistics).
  const Interval m = BootstrapPercentile(x, 0.5, 42);
  const Interval c = BootstrapPercentile(x, 0.5, 43);
  EXPECT_TRUE(m.lo != c.lo || m.hi != c.hi);
}

}  // namespace
}  // namespace drogue::core::sweep
