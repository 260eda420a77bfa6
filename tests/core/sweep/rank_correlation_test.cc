// Tests core/sweep/rank_correlation.h: ρ = ±1 for monotone functions whatever their shape,
// hand-worked examples with and without ties, and the undefined cases.

#include "core/sweep/rank_correlation.h"

#include <cmath>

#include <gtest/gtest.h>

namespace drogue::core::sweep {
namespace {

/// ρ is a ratio of sums of at most a few hundred small numbers: rounding only.
constexpr double kRounding = 1e-14;

TEST(RankCorrelationTest, MonotoneFunctionsAreOne) {
  std::vector<double> x, up, down;
  for (int i = 0; i < 50; ++i) {
    const double v = std::sin(1.7 * i) * 3;  // not in order
    x.push_back(v);
    up.push_back(std::exp(v) + v * v * v);
    down.push_back(-std::atan(v));
  }
  EXPECT_NEAR(SpearmanRho(x, up), 1.0, kRounding);
  EXPECT_NEAR(SpearmanRho(x, down), -1.0, kRounding);
}

TEST(RankCorrelationTest, HandWorkedExamples) {
  // d = (-1, 1, -1, 1, 0): ρ = 1 − 6·Σd²/(n(n²−1)) = 1 − 24/120 = 0.8.
  EXPECT_NEAR(SpearmanRho({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}), 0.8, kRounding);
  // Reversed pairs: 1 − 6·(16+4+0+4+16)/120 = −1.
  EXPECT_NEAR(SpearmanRho({1, 2, 3, 4, 5}, {50, 40, 30, 20, 10}), -1.0, kRounding);
  // Ties: x ranks (1, 2.5, 2.5, 4), y ranks (1, 2, 3, 4); about the mean 2.5:
  // Σdxdy = 4.5, Σdx² = 4.5, Σdy² = 5 → ρ = 4.5/√22.5.
  EXPECT_NEAR(SpearmanRho({1, 2, 2, 3}, {10, 20, 30, 40}), 4.5 / std::sqrt(22.5), kRounding);
  EXPECT_EQ(Ranks({3, 1, 3, 2}), (std::vector<double>{3.5, 1, 3.5, 2}));
}

TEST(RankCorrelationTest, NonFinitePairsAreSkippedAndDegenerateIsNaN) {
  const double nan = std::nan("");
  // The pair (nan, 7) is left out: the rest is the first hand-worked example.
  EXPECT_NEAR(SpearmanRho({1, 2, nan, 3, 4, 5}, {2, 1, 7, 4, 3, 5}), 0.8, kRounding);
  EXPECT_TRUE(std::isnan(SpearmanRho({1, 2}, {1, 2})));
  EXPECT_TRUE(std::isnan(SpearmanRho({1, 2, 3}, {4, 4, 4})));
}

}  // namespace
}  // namespace drogue::core::sweep
