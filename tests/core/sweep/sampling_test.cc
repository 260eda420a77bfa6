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
