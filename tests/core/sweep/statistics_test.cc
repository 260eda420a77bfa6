// Tests core/sweep/statistics.h: the type-7 percentile on hand-worked arrays, and the
// percentiles of a metric that is an analytic function of a drawn input.
#include "core/sweep/statistics.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/sweep/sampling.h"

namespace drogue::core::sweep {
namespace {

// Hand-worked values are sums and products of a few short decimals: a few ulp.
constexpr double kHandWorked = 1e-14;

TEST(Percentile, HandWorkedArrays) {
  // x = 1 2 3 4 (n = 4): h = 3p. P50: h = 1.5 → 2 + 0.5·1 = 2.5; P95: h = 2.85 → 3.85;
  // P1: h = 0.03 → 1.03; P0 = min, P100 = max.
  const std::vector<double> a = {1, 2, 3, 4};
  EXPECT_NEAR(Percentile(a, 0.50), 2.5, kHandWorked);
  EXPECT_NEAR(Percentile(a, 0.95), 3.85, kHandWorked);
  EXPECT_NEAR(Percentile(a, 0.01), 1.03, kHandWorked);
  EXPECT_EQ(Percentile(a, 0.0), 1);
  EXPECT_EQ(Percentile(a, 1.0), 4);
  // x = 10 20 40 (n = 3): h = 2p. P25: h = 0.5 → 15; P75: h = 1.5 → 30; P99: h = 1.98 → 39.6.
  const std::vector<double> b = {10, 20, 40};
  EXPECT_NEAR(Percentile(b, 0.25), 15, kHandWorked);
  EXPECT_NEAR(Percentile(b, 0.75), 30, kHandWorked);
  EXPECT_NEAR(Percentile(b, 0.99), 39.6, kHandWorked);
  // One value: every percentile is it.
  EXPECT_EQ(Percentile({7}, 0.3), 7);
}

TEST(Summarize, MomentsAndNaNSkipped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // 2 4 4 4 5 5 7 9: mean 5, Σ(x−5)² = 32, σ (n − 1) = √(32/7).
  const MetricSummary s = Summarize({2, 4, nan, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.count, 8u);
  EXPECT_NEAR(s.mean, 5, kHandWorked);
  EXPECT_NEAR(s.sigma, std::sqrt(32.0 / 7.0), kHandWorked);
  EXPECT_EQ(s.min, 2);
  EXPECT_EQ(s.max, 9);
  EXPECT_NEAR(s.percentiles[1], 4.5, kHandWorked);  // P50: h = 3.5 between 4 and 5
  EXPECT_EQ(Summarize({nan}).count, 0u);
}

TEST(Summarize, PercentilesOfAnAnalyticMetric) {
  // Input x ~ U(0, 1) drawn by the sweep sampler, metric y = e^{2x} (monotone), so the
  // p-quantile of y is e^{2p} exactly. The sample quantile's standard error is
  // √(p(1−p)/n) / f_y(Q) with density f_y(y) = 1/(2y): √(p(1−p)/n)·2e^{2p}. Tolerance: 4 SE
  // (the draws are fixed, so this does not flake).
  constexpr std::int64_t kN = 20000;
  constexpr double kStandardErrors = 4;
  io::SweepSpec spec;
  spec.samples = kN;
  spec.seed = 2026;
  io::Distribution u;
  u.kind = io::Distribution::Kind::kUniform;
  u.min = 0;
  u.max = 1;
  spec.parameters.push_back({"x", u, {}});
  const SampleDesign design = DesignSamples(spec);
  std::vector<double> y;
  for (double x : design.values) y.push_back(std::exp(2 * x));
  const MetricSummary s = Summarize(y);
  for (std::size_t i = 0; i < kPercentiles.size(); ++i) {
    const double p = kPercentiles[i];
    const double se = std::sqrt(p * (1 - p) / kN) * 2 * std::exp(2 * p);
    EXPECT_NEAR(s.percentiles[i], std::exp(2 * p), kStandardErrors * se) << "P" << 100 * p;
  }
  // Mean of e^{2x}: (e² − 1)/2; its standard error σ/√n with σ² = (e⁴ − 1)/4 − mean².
  const double mean = (std::exp(2.0) - 1) / 2;
  const double sd = std::sqrt((std::exp(4.0) - 1) / 4 - mean * mean);
  EXPECT_NEAR(s.mean, mean, kStandardErrors * sd / std::sqrt(static_cast<double>(kN)));
}

}  // namespace
}  // namespace drogue::core::sweep
