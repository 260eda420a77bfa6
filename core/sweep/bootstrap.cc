#include "core/sweep/bootstrap.h"

#include <algorithm>
#include <cmath>

#include "core/sweep/inverse_normal.h"
#include "core/sweep/random_stream.h"
#include "core/sweep/statistics.h"

namespace drogue::core::sweep {
namespace {

/// Successive uniforms of one counter-based stream.
class Uniforms {
 public:
  explicit Uniforms(std::uint64_t key) : key_(key) {}
  double Next() { return UnitOpen(StreamWord(key_, k_++)); }

 private:
  std::uint64_t key_;
  std::uint64_t k_ = 0;
};

/// A Gamma(a, 1) variate, a ≥ 1: Marsaglia and Tsang, "A simple method for generating gamma
/// variables", ACM TOMS 26(3), 2000 (squeeze, then the exact log test), the normals by
/// inverse_normal.h so every machine draws the same.
double Gamma(double a, Uniforms& u) {
  const double d = a - 1.0 / 3.0;
  const double c = 1.0 / std::sqrt(9 * d);
  for (;;) {
    double x = 0, v = 0;
    do {
      x = InverseNormalCdf(u.Next());
      v = 1 + c * x;
    } while (v <= 0);
    v = v * v * v;
    const double w = u.Next();
    if (w < 1 - 0.0331 * x * x * x * x) return d * v;
    if (std::log(w) < 0.5 * x * x + d * (1 - v + std::log(v))) return d * v;
  }
}

/// A Beta(a, b) variate, a, b ≥ 1, as X/(X + Y) of two gammas.
double Beta(double a, double b, Uniforms& u) {
  const double x = Gamma(a, u);
  const double y = Gamma(b, u);
  return x / (x + y);
}

}  // namespace

Interval BootstrapPercentile(const std::vector<double>& sorted, double p, std::uint64_t key) {
  const std::size_t n = sorted.size();
  if (n == 1) return {sorted.front(), sorted.front()};
  const auto nd = static_cast<double>(n);
  const double h = (nd - 1) * std::clamp(p, 0.0, 1.0);
  const auto k = std::min(static_cast<std::size_t>(std::floor(h)), n - 1);  // 0-based
  const double f = h - static_cast<double>(k);
  const auto at = [&](double unit) {
    return sorted[std::min(n - 1, static_cast<std::size_t>(std::floor(nd * unit)))];
  };
  Uniforms u(key);
  std::vector<double> resampled(kBootstrapResamples);
  for (double& q : resampled) {
    // U_(k+1) (1-based order k + 1) ~ Beta(k + 1, n − k).
    const double uk = Beta(static_cast<double>(k + 1), nd - static_cast<double>(k), u);
    double next = uk;
    if (f > 0 && k + 1 < n) {
      const double v = u.Next();
      next = uk + (1 - uk) * -std::expm1(std::log(v) / (nd - static_cast<double>(k + 1)));
    }
    q = Interpolate(at(uk), at(next), f);
  }
  std::sort(resampled.begin(), resampled.end());
  const double alpha = (1 - kBootstrapLevel) / 2;
  return {Percentile(resampled, alpha), Percentile(resampled, 1 - alpha)};
}

}  // namespace drogue::core::sweep
