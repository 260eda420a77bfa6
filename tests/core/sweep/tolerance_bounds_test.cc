// Tests core/sweep/tolerance_bounds.h: Wilks' orders against the classical tabulated sample
// sizes and against an independent binomial computation.
#include "core/sweep/tolerance_bounds.h"

#include <cmath>

#include <gtest/gtest.h>

namespace drogue::core::sweep {
namespace {

TEST(WilksOrder, ClassicalSampleSizes) {
  // The 95 %/95 % one-sided sample sizes of the nuclear-safety literature (Wilks 1941; e.g.
  // Nutt & Wallis, Reliab. Eng. Syst. Saf. 83, 2004, table 1): 59 samples for the largest,
  // 93 for the second largest, 124 for the third, 153 for the fourth; one fewer does not.
  EXPECT_EQ(WilksOrder(58, 0.05, 0.95), 0);
  EXPECT_EQ(WilksOrder(59, 0.05, 0.95), 1);
  EXPECT_EQ(WilksOrder(92, 0.05, 0.95), 1);
  EXPECT_EQ(WilksOrder(93, 0.05, 0.95), 2);
  EXPECT_EQ(WilksOrder(123, 0.05, 0.95), 2);
  EXPECT_EQ(WilksOrder(124, 0.05, 0.95), 3);
  EXPECT_EQ(WilksOrder(153, 0.05, 0.95), 4);
  // 90 %/95 %: 45 and 77 (same table).
  EXPECT_EQ(WilksOrder(44, 0.05, 0.90), 0);
  EXPECT_EQ(WilksOrder(45, 0.05, 0.90), 1);
  EXPECT_EQ(WilksOrder(77, 0.05, 0.90), 2);
  EXPECT_EQ(WilksSamplesNeeded(0.05, 0.95), 59);
  EXPECT_EQ(WilksSamplesNeeded(0.05, 0.90), 45);
  // P99.865: ln 0.1 / ln 0.99865 = 1704.5 and ln 0.05 / ln 0.99865 = 2217.6.
  EXPECT_EQ(WilksSamplesNeeded(0.00135, 0.90), 1705);
  EXPECT_EQ(WilksSamplesNeeded(0.00135, 0.95), 2218);
}

/// P(Bin(n, q) ≥ r) the other way: 1 − P(Bin ≤ r − 1), the terms by the ratio recursion
/// t(k + 1) = t(k)·(n − k)/(k + 1)·q/(1 − q) from t(0) = (1 − q)^n, in long double.
long double UpperTailByRecursion(long n, long double q, long r) {
  long double term = std::pow(1 - q, static_cast<long double>(n));
  long double below = 0;
  for (long k = 0; k < r; ++k) {
    below += term;
    term *= static_cast<long double>(n - k) / static_cast<long double>(k + 1) * q / (1 - q);
  }
  return 1 - below;
}

TEST(WilksOrder, FiveThousandSamplesAgreeWithAnIndependentBinomialSum) {
  // n = 5000: for each quantile and confidence of the report, the order r returned must have
  // P(Bin ≥ r) ≥ γ and r + 1 must not, computed by the recursion above. The two sums differ
  // by rounding only (~1e-15); a margin of 1e-9 keeps a case within it from flipping.
  constexpr long kN = 5000;
  constexpr long double kMargin = 1e-9L;
  for (double tail : {0.05, 0.01, 0.00135}) {
    for (double gamma : {0.90, 0.95}) {
      const std::int64_t r = WilksOrder(kN, tail, gamma);
      ASSERT_GE(r, 1) << tail << " " << gamma;
      const long double at_r = UpperTailByRecursion(kN, tail, r);
      const long double next = UpperTailByRecursion(kN, tail, r + 1);
      EXPECT_GE(at_r, gamma - kMargin) << tail << " " << gamma;
      EXPECT_LT(next, gamma + kMargin) << tail << " " << gamma;
      ASSERT_TRUE(std::abs(at_r - gamma) > kMargin && std::abs(next - gamma) > kMargin);
      // lgamma(5001) ≈ 3.8e4 carries ~4e-12 of rounding into each log term: 1e-10.
      EXPECT_NEAR(BinomialUpperTail(kN, tail, r), static_cast<double>(at_r), 1e-10);
    }
  }
  // P99.865 at n = 5000 (mean 6.75 samples above it): r = 4 at 90 %, 3 at 95 %, by the
  // exact sum in integers (Python's math.comb): P(Bin ≥ 3) = 0.9643, P(Bin ≥ 4) = 0.9044,
  // P(Bin ≥ 5) = 0.8031.
  EXPECT_EQ(WilksOrder(kN, 0.00135, 0.90), 4);
  EXPECT_EQ(WilksOrder(kN, 0.00135, 0.95), 3);
}

}  // namespace
}  // namespace drogue::core::sweep
