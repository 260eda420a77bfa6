// Tests core/sweep/sampling.h and inverse_normal.h: drawn inputs follow their distributions
// (Kolmogorov–Smirnov), truncation holds, Latin hypercube strata are each hit once, and the
// draws are a pure function of (seed, sample, parameter).
#include "core/sweep/sampling.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <set>

#include <gtest/gtest.h>

#include "core/sweep/inverse_normal.h"

namespace drogue::core::sweep {
namespace {

using io::Distribution;
using Kind = io::Distribution::Kind;

// Kolmogorov–Smirnov: n = 20 000 draws per distribution; at level α = 0.001 the asymptotic
// critical value of sup|F_n − F| is K/√n with K = √(−ln(α/2)/2) = 1.9495, i.e. 0.013785.
// The draws are deterministic (fixed seed), so the test does not flake; a wrong σ by 5 % or
// a shifted mean by 0.05σ moves D by about 0.012–0.02 and is caught at this n.
constexpr std::int64_t kKsSamples = 20000;
constexpr double kKsCritical = 1.9495 / 141.42135623730951;  // K / √20000
// Φ(Φ⁻¹(p)) = p: AS 241 gives z to ~1e-16 relative and erfc is good to a few ulp; since
// d ln Φ / dz ≈ −z in the lower tail, a relative error δ in z becomes z²δ in p. The bound is
// kRoundTripUlps·ε·(1 + z²); an error in a coefficient shifts z by far more (> 1e-9).
constexpr double kRoundTripUlps = 8;

io::SweepSpec Spec(const Distribution& d, std::int64_t n, bool lhs = false,
                   std::uint64_t seed = 12345) {
  io::SweepSpec spec;
  spec.samples = n;
  spec.seed = seed;
  spec.latin_hypercube = lhs;
  spec.parameters.push_back({"p", d, {}});
  return spec;
}

std::vector<double> Draw(const Distribution& d, std::int64_t n, bool lhs = false) {
  const SampleDesign design = DesignSamples(Spec(d, n, lhs));
  return design.values;
}

double KsStatistic(std::vector<double> x, const std::function<double(double)>& cdf) {
  std::sort(x.begin(), x.end());
  const double n = static_cast<double>(x.size());
  double d = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = cdf(x[i]);
    d = std::max({d, static_cast<double>(i + 1) / n - f, f - static_cast<double>(i) / n});
  }
  return d;
}

Distribution Make(Kind kind) {
  Distribution d;
  d.kind = kind;
  return d;
}

TEST(InverseNormal, InvertsTheCdf) {
  for (double p : {1e-300, 1e-20, 1e-11, 1e-5, 0.02, 0.075, 0.3, 0.5, 0.7, 0.925, 0.99, 1 - 1e-9}) {
    const double z = InverseNormalCdf(p);
    const double tolerance = kRoundTripUlps * std::numeric_limits<double>::epsilon() * (1 + z * z);
    EXPECT_NEAR(NormalCdf(z) / p, 1.0, tolerance) << p;
  }
  EXPECT_DOUBLE_EQ(InverseNormalCdf(0.5), 0.0);
  EXPECT_NEAR(InverseNormalCdf(0.975), 1.959963984540054, 1e-15);  // tabulated z_0.975
}

TEST(Sampling, UniformPassesKs) {
  Distribution d = Make(Kind::kUniform);
  d.min = 2;
  d.max = 5;
  const double ks = KsStatistic(Draw(d, kKsSamples), [](double x) { return (x - 2) / 3; });
  EXPECT_LT(ks, kKsCritical);
}

TEST(Sampling, NormalPassesKs) {
  Distribution d = Make(Kind::kNormal);
  d.mean = 10;
  d.sigma = 2;
  const double ks =
      KsStatistic(Draw(d, kKsSamples), [](double x) { return NormalCdf((x - 10) / 2); });
  EXPECT_LT(ks, kKsCritical);
  // And is not trivially passing: the same draws against a 5 % wider normal fail.
  const double wrong =
      KsStatistic(Draw(d, kKsSamples), [](double x) { return NormalCdf((x - 10) / 2.1 ); });
  EXPECT_GT(wrong, kKsCritical);
}

TEST(Sampling, TruncatedNormalPassesKsAndStaysInBounds) {
  for (auto [lo, hi] : {std::pair{-1.0, 2.0}, std::pair{1.5, 4.0}}) {  // two-sided; upper tail
    Distribution d = Make(Kind::kTruncatedNormal);
    d.mean = 0;
    d.sigma = 1;
    d.min = lo;
    d.max = hi;
    const std::vector<double> x = Draw(d, kKsSamples);
    for (double v : x) {
      ASSERT_GE(v, lo);
      ASSERT_LE(v, hi);
    }
    const double fa = NormalCdf(lo), fb = NormalCdf(hi);
    const double ks = KsStatistic(x, [&](double v) { return (NormalCdf(v) - fa) / (fb - fa); });
    EXPECT_LT(ks, kKsCritical) << lo << " " << hi;
  }
}

/// The exact mean and standard deviation of N(0, 1) truncated to [a, b], 0 < a < b: with
/// Z = Q(a) − Q(b) (Q the upper tail), mean = (φ(a) − φ(b))/Z and variance
/// 1 + (aφ(a) − bφ(b))/Z − mean². In long double, whose range (to 1e-4951) holds φ(41) ≈
/// 1e-365 and Q(41), which a double cannot; glibc's erfcl is good to a few ulp there.
std::pair<double, double> TruncatedMeanSd(long double a, long double b) {
  const long double kInvSqrtTwoPi = 0.398942280401432677939946059934L;
  const long double kInvSqrtTwo = 0.707106781186547524400844362105L;
  const long double pa = kInvSqrtTwoPi * std::exp(-a * a / 2), pb = kInvSqrtTwoPi * std::exp(-b * b / 2);
  const long double z = (std::erfc(a * kInvSqrtTwo) - std::erfc(b * kInvSqrtTwo)) / 2;
  const long double mean = (pa - pb) / z;
  const long double var = 1 + (a * pa - b * pb) / z - mean * mean;
  return {static_cast<double>(mean), static_cast<double>(std::sqrt(var))};
}

TEST(Sampling, TruncatedNormalFarInItsTailHasTheExactMean) {
  // Issue 24: on [40, 41]σ, Φ underflowed and every draw was the upper bound (mean 41, not
  // 40.0249). n draws: the sample mean is within kSigmas standard errors sd/√n of the exact
  // mean (the draws are fixed by the seed, so the test cannot flake; a mean off by a tenth
  // of sd is 14 standard errors at this n and is caught). Both tails, by reflection.
  constexpr std::int64_t kN = 20000;
  constexpr double kSigmas = 5;
  for (double a : {2.0, 10.0, 40.0}) {
    for (double sign : {1.0, -1.0}) {
      Distribution d = Make(Kind::kTruncatedNormal);
      d.mean = 0;
      d.sigma = 1;
      d.min = sign > 0 ? a : -(a + 1);
      d.max = sign > 0 ? a + 1 : -a;
      const std::vector<double> x = Draw(d, kN);
      double sum = 0;
      for (double v : x) {
        ASSERT_GE(v, d.min);
        ASSERT_LE(v, d.max);
        sum += v;
      }
      const auto [mean, sd] = TruncatedMeanSd(a, a + 1);
      EXPECT_NEAR(sum / kN, sign * mean, kSigmas * sd / std::sqrt(double(kN))) << "[" << d.min << ", " << d.max << "]";
    }
  }
}

TEST(InverseNormal, LogCdfAndItsInverseFarInTheTail) {
  // ln Φ is continuous where it switches to the series (−30): the two sides agree to the
  // series' 1e-14 relative error (a few ulp of ln Φ ≈ −454).
  EXPECT_NEAR(LogNormalCdf(-30.0), std::log(NormalCdf(-30.0)), 1e-12);
  EXPECT_NEAR(LogNormalCdf(-30.0 - 1e-9), std::log(NormalCdf(-30.0 - 1e-9)), 1e-12);
  // The inverse inverts it to a few ulp of z (Newton's fixed point) from −5σ to −1000σ, and
  // matches AS 241 where both apply.
  for (double z : {-5.0, -8.0, -20.0, -37.0, -40.5, -100.0, -1000.0}) {
    EXPECT_NEAR(InverseLogNormalCdf(LogNormalCdf(z)), z, 4 * std::numeric_limits<double>::epsilon() * -z) << z;
  }
  EXPECT_NEAR(InverseLogNormalCdf(std::log(1e-20)), InverseNormalCdf(1e-20), 1e-13);
}

TEST(Sampling, LognormalPassesKs) {
  Distribution d = Make(Kind::kLognormal);
  d.mu = std::log(3.0);
  d.sigma = 0.4;
  const double ks = KsStatistic(Draw(d, kKsSamples), [&](double x) {
    return NormalCdf((std::log(x) - d.mu) / d.sigma);
  });
  EXPECT_LT(ks, kKsCritical);
}

TEST(Sampling, ChoiceFollowsWeights) {
  Distribution d = Make(Kind::kChoice);
  d.values = {-1, 0, 1};
  d.weights = {1, 2, 1};
  const std::vector<double> x = Draw(d, kKsSamples);
  // KS on the step CDF: F(-1) = 0.25, F(0) = 0.75, F(1) = 1 (checked at the jumps).
  std::array<double, 3> counts{};
  for (double v : x) counts[static_cast<std::size_t>(v + 1)] += 1;
  const double n = static_cast<double>(x.size());
  EXPECT_LT(std::abs(counts[0] / n - 0.25), kKsCritical);
  EXPECT_LT(std::abs((counts[0] + counts[1]) / n - 0.75), kKsCritical);
}

TEST(Sampling, LatinHypercubeHitsEachStratumOnce) {
  constexpr std::int64_t kN = 500;
  io::SweepSpec spec;
  spec.samples = kN;
  spec.seed = 99;
  spec.latin_hypercube = true;
  Distribution u = Make(Kind::kUniform);
  u.min = 0;
  u.max = 1;
  Distribution z = Make(Kind::kNormal);
  z.mean = 0;
  z.sigma = 1;
  spec.parameters = {{"a", u, {}}, {"b", z, {}}};
  const SampleDesign design = DesignSamples(spec);
  for (std::size_t p = 0; p < 2; ++p) {
    std::set<std::int64_t> strata;
    for (std::int64_t i = 0; i < kN; ++i) {
      const double x = design.value(i, p);
      const double prob = p == 0 ? x : NormalCdf(x);
      strata.insert(static_cast<std::int64_t>(std::floor(prob * kN)));
    }
    EXPECT_EQ(strata.size(), static_cast<std::size_t>(kN)) << "parameter " << p;
    EXPECT_EQ(*strata.begin(), 0);
    EXPECT_EQ(*strata.rbegin(), kN - 1);
  }
  // The two parameters' permutations differ (no diagonal design).
  EXPECT_NE(LatinPermutation(99, 0, kN), LatinPermutation(99, 1, kN));
}

TEST(Sampling, DrawsArePureFunctionsOfSeedSampleParameter) {
  EXPECT_EQ(SampleUniform(1, 7, 0), SampleUniform(1, 7, 0));
  EXPECT_NE(SampleUniform(1, 7, 0), SampleUniform(1, 8, 0));
  EXPECT_NE(SampleUniform(1, 7, 0), SampleUniform(1, 7, 1));
  EXPECT_NE(SampleUniform(1, 7, 0), SampleUniform(2, 7, 0));
  // A sample's draw does not depend on how many samples the sweep has (no sequential state).
  Distribution d = Make(Kind::kNormal);
  d.sigma = 1;
  const SampleDesign small = DesignSamples(Spec(d, 10));
  const SampleDesign large = DesignSamples(Spec(d, 1000));
  for (std::int64_t i = 0; i < 10; ++i) EXPECT_EQ(small.value(i, 0), large.value(i, 0));
  std::set<double> distinct;
  for (std::uint64_t i = 0; i < 1000; ++i) distinct.insert(SampleUniform(5, i, 0));
  EXPECT_EQ(distinct.size(), 1000u);
}

TEST(Sampling, GridsEnumerate) {
  io::SweepSpec spec;
  spec.method = io::SweepMethod::kFullFactorial;
  spec.samples = 6;
  spec.parameters = {{"a", {}, {1, 2}}, {"b", {}, {10, 20, 30}}};
  const SampleDesign full = DesignSamples(spec);
  EXPECT_EQ(full.value(0, 0), 1);
  EXPECT_EQ(full.value(0, 1), 10);
  EXPECT_EQ(full.value(1, 1), 20);  // last parameter fastest
  EXPECT_EQ(full.value(5, 0), 2);
  EXPECT_EQ(full.value(5, 1), 30);
  spec.method = io::SweepMethod::kOneAtATime;
  const SampleDesign oat = DesignSamples(spec);
  EXPECT_TRUE(std::isnan(oat.value(0, 0)) && std::isnan(oat.value(0, 1)));  // the base
  EXPECT_EQ(oat.value(2, 0), 2);
  EXPECT_TRUE(std::isnan(oat.value(2, 1)));
  EXPECT_EQ(oat.value(5, 1), 30);
}

}  // namespace
}  // namespace drogue::core::sweep
