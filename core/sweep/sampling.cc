#include "core/sweep/sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/sweep/inverse_normal.h"
#include "core/sweep/sweep_memory.h"
#include "core/sweep/random_stream.h"

namespace drogue::core::sweep {
namespace {

using Kind = io::Distribution::Kind;

/// Where the lower tail's probabilities are inverted in log space: below, Φ(b) < 5e-198 is
/// on its way to underflow (at −38 it does, and every draw of [40, 41]σ landed on a bound).
constexpr double kLogSpaceBelow = -30.0;

/// z of N(0, 1) restricted to [a, b] at probability u, by inverse CDF.
double TruncatedStandardNormal(double a, double b, double u) {
  if (a > 0) return -TruncatedStandardNormal(-b, -a, 1 - u);  // keep to the lower tail
  if (b < kLogSpaceBelow) {
    // ln(Φ(a) + u(Φ(b) − Φ(a))) = ln Φ(b) + ln(u + (1 − u)·Φ(a)/Φ(b)), Φ(a)/Φ(b) ≤ 1.
    const double lb = LogNormalCdf(b);
    const double ratio = std::exp(LogNormalCdf(a) - lb);
    return std::clamp(InverseLogNormalCdf(lb + std::log(u + (1 - u) * ratio)), a, b);
  }
  const double fa = NormalCdf(a);
  const double fb = NormalCdf(b);
  const double z = InverseNormalCdf(fa + u * (fb - fa));
  return std::clamp(z, a, b);  // rounding in Φ and Φ⁻¹ may step a hair outside
}

}  // namespace

double Quantile(const io::Distribution& d, double u) {
  switch (d.kind) {
    case Kind::kUniform: return d.min + u * (d.max - d.min);
    case Kind::kNormal: return d.mean + d.sigma * InverseNormalCdf(u);
    case Kind::kTruncatedNormal: {
      const double z = TruncatedStandardNormal((d.min - d.mean) / d.sigma,
                                               (d.max - d.mean) / d.sigma, u);
      return std::clamp(d.mean + d.sigma * z, d.min, d.max);
    }
    case Kind::kLognormal: return std::exp(d.mu + d.sigma * InverseNormalCdf(u));
    case Kind::kChoice: {
      if (d.weights.empty()) {
        const auto n = static_cast<double>(d.values.size());
        const auto k = static_cast<std::size_t>(std::floor(u * n));
        return d.values[std::min(k, d.values.size() - 1)];
      }
      const double total = std::accumulate(d.weights.begin(), d.weights.end(), 0.0);
      const double target = u * total;
      double cumulative = 0;
      for (std::size_t k = 0; k < d.values.size(); ++k) {
        cumulative += d.weights[k];
        if (target < cumulative) return d.values[k];
      }
      // u·Σw rounded up to Σw: the last value with a positive weight.
      for (std::size_t k = d.values.size(); k-- > 0;) {
        if (d.weights[k] > 0) return d.values[k];
      }
      return d.values.back();
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double SampleUniform(std::uint64_t seed, std::uint64_t sample, std::uint64_t parameter) {
  return UnitOpen(StreamWord(StreamKey(seed, StreamDomain::kSampleDraw, sample, parameter), 0));
}

std::vector<std::int64_t> LatinPermutation(std::uint64_t seed, std::uint64_t parameter,
                                           std::int64_t n) {
  std::vector<std::int64_t> perm(static_cast<std::size_t>(n));
  std::iota(perm.begin(), perm.end(), std::int64_t{0});
  const std::uint64_t key = StreamKey(seed, StreamDomain::kLatinPermutation, parameter, 0);
  // Fisher–Yates from the top; j uniform in 0 … k from the word's top 53 bits (n ≤ 2⁵³).
  for (std::int64_t k = n - 1; k > 0; --k) {
    const double u = UnitOpen(StreamWord(key, static_cast<std::uint64_t>(k)));
    const auto j = std::min(static_cast<std::int64_t>(u * static_cast<double>(k + 1)), k);
    std::swap(perm[static_cast<std::size_t>(k)], perm[static_cast<std::size_t>(j)]);
  }
  return perm;
}

SampleDesign DesignSamples(const io::SweepSpec& spec) {
  SampleDesign design;
  design.samples = spec.samples;
  design.parameters = spec.parameters.size();
  const std::size_t np = design.parameters;
  const auto ns = static_cast<std::size_t>(spec.samples);
  CheckSweepMemory(spec.samples, np * sizeof(double), "run fewer samples");
  design.values.assign(ns * np, std::numeric_limits<double>::quiet_NaN());
  switch (spec.method) {
    case io::SweepMethod::kMonteCarlo: {
      const double n = static_cast<double>(spec.samples);
      for (std::size_t p = 0; p < np; ++p) {
        std::vector<std::int64_t> perm;
        if (spec.latin_hypercube) perm = LatinPermutation(spec.seed, p, spec.samples);
        for (std::size_t i = 0; i < ns; ++i) {
          double u = SampleUniform(spec.seed, i, p);
          if (spec.latin_hypercube) u = (static_cast<double>(perm[i]) + u) / n;
          design.values[i * np + p] = Quantile(spec.parameters[p].distribution, u);
        }
      }
      break;
    }
    case io::SweepMethod::kFullFactorial: {
      // Mixed-radix count, the last parameter fastest.
      for (std::size_t i = 0; i < ns; ++i) {
        std::size_t rest = i;
        for (std::size_t p = np; p-- > 0;) {
          const std::vector<double>& g = spec.parameters[p].grid;
          design.values[i * np + p] = g[rest % g.size()];
          rest /= g.size();
        }
      }
      break;
    }
    case io::SweepMethod::kOneAtATime: {
      std::size_t i = 1;  // sample 0: the base
      for (std::size_t p = 0; p < np; ++p) {
        for (double v : spec.parameters[p].grid) design.values[(i++) * np + p] = v;
      }
      break;
    }
  }
  return design;
}

}  // namespace drogue::core::sweep
