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


TEST(Summarize, TwentySamplesDoNotSupportP99OrP99865) {
  // n = 20: the largest of 20 lies on average at the 20/21 = 95.2 % level, so P99 and
  // P99.865 are not estimated (740 samples reach 99.865 %: 740/741 ≥ 0.99865 > 739/740);
  // P95 and P50 are. The Wilks bounds need 45 (90 %) and 59 (95 %) samples for P95.
  std::vector<double> x;
  for (int i = 1; i <= 20; ++i) x.push_back(i);
  const MetricSummary s = Summarize(x);
  EXPECT_EQ(s.percentile_estimates[2].standing, Standing::kValue);
  EXPECT_EQ(s.percentile_estimates[3].standing, Standing::kUnsupported);
  EXPECT_EQ(s.percentile_estimates[3].needed, 99);
  EXPECT_EQ(s.percentile_estimates[4].standing, Standing::kUnsupported);
  EXPECT_EQ(s.percentile_estimates[4].needed, 740);
  EXPECT_TRUE(std::isnan(s.percentile_estimates[4].value));
  EXPECT_EQ(s.bounds[0][0].standing, Standing::kUnsupported);
  EXPECT_EQ(s.bounds[0][0].needed, 45);
  EXPECT_EQ(s.bounds[0][1].needed, 59);
  EXPECT_EQ(SamplesSupporting(0.99865), 740);
  EXPECT_EQ(SamplesSupporting(0.01), 99);
}

TEST(Summarize, WilksBoundIsTheOrderStatisticTheBinomialPicks) {
  // n = 124 values 1 … 124: the 95 %/95 % upper bound of P95 is the 3rd largest (124 is the
  // classical size for r = 3), 122; the lower bound of P5 of a low-tail metric the 3rd
  // smallest, 3.
  std::vector<double> x;
  for (int i = 1; i <= 124; ++i) x.push_back(i);
  const MetricSummary up = Summarize(x);
  EXPECT_EQ(up.bounds[0][1].order, 3);
  EXPECT_EQ(up.bounds[0][1].value, 122);
  const MetricSummary low = Summarize(MetricSample{x, {}, Tail::kLower, 0});
  EXPECT_EQ(low.bounds[0][1].order, 3);
  EXPECT_EQ(low.bounds[0][1].value, 3);
}

TEST(Summarize, FailedSamplesAreCountedAtTheirBound) {
  // 19 completed runs 1 … 19 and one failure that passed 50 (a table overrun). n = 20 with
  // it: P50 (h = 9.5) is 10.5 whatever the failure is; P95 (h = 18.05) is
  // 19 + 0.05·(50 − 19) = 20.55 with the failure at its bound, and more if it was above:
  // "at least". Mean and σ are the completed runs'.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> values, censored(20, nan);
  for (int i = 1; i <= 19; ++i) values.push_back(i);
  values.push_back(nan);
  censored[19] = 50;
  const MetricSummary s = Summarize(MetricSample{values, censored, Tail::kUpper, 0});
  EXPECT_EQ(s.count, 19u);
  EXPECT_EQ(s.failed, 1u);
  EXPECT_NEAR(s.mean, 10, kHandWorked);
  EXPECT_EQ(s.percentile_estimates[1].standing, Standing::kValue);
  EXPECT_NEAR(s.percentile_estimates[1].value, 10.5, kHandWorked);
  EXPECT_EQ(s.percentile_estimates[2].standing, Standing::kAtLeast);
  // h = 19·0.95 rounds in its last bit; times the gap of 31: ~1e-14, so 1e-12.
  EXPECT_NEAR(s.percentile_estimates[2].value, 20.55, 1e-12);
  // A failure with no bound decides P95: no value.
  censored[19] = std::numeric_limits<double>::infinity();
  const MetricSummary u = Summarize(MetricSample{values, censored, Tail::kUpper, 0});
  EXPECT_EQ(u.percentile_estimates[2].standing, Standing::kUnbounded);
  EXPECT_EQ(u.percentile_estimates[1].standing, Standing::kValue);
}

}  // namespace
}  // namespace drogue::core::sweep
