#include "core/sweep/tolerance_bounds.h"

#include <cmath>

namespace drogue::core::sweep {
namespace {

/// ln P(Bin(n, q) = k) for 0 < q < 1.
double LogBinomialTerm(std::int64_t n, double q, std::int64_t k) {
  const auto nd = static_cast<double>(n);
  const auto kd = static_cast<double>(k);
  return std::lgamma(nd + 1) - std::lgamma(kd + 1) - std::lgamma(nd - kd + 1) +
         kd * std::log(q) + (nd - kd) * std::log1p(-q);
}

/// The largest k whose term can matter: terms past mean + 40 σ + 40 are below e^−40 of the
/// largest (Chernoff), far under the double epsilon of a tail near γ; summing from there
/// instead of n keeps a 10^4-sample bound to ~100 terms.
std::int64_t TopTerm(std::int64_t n, double q) {
  const double mean = static_cast<double>(n) * q;
  const double cut = mean + 40 * std::sqrt(mean * (1 - q)) + 40;
  return cut >= static_cast<double>(n) ? n : static_cast<std::int64_t>(cut);
}

}  // namespace

double BinomialUpperTail(std::int64_t n, double q, std::int64_t r) {
  if (r <= 0) return 1;
  if (r > n || q <= 0) return 0;
  if (q >= 1) return 1;
  double tail = 0;
  const std::int64_t top = TopTerm(n, q) > r ? TopTerm(n, q) : r;
  for (std::int64_t k = top; k >= r; --k) tail += std::exp(LogBinomialTerm(n, q, k));
  return std::fmin(tail, 1.0);
}

std::int64_t WilksOrder(std::int64_t n, double tail, double gamma) {
  if (n <= 0 || !(tail > 0 && tail < 1)) return 0;
  // P(Bin ≥ r) falls as r grows: add the terms from k = n down and stop at the first r whose
  // tail reaches γ (the largest such r).
  double sum = 0;
  for (std::int64_t k = TopTerm(n, tail); k >= 1; --k) {
    sum += std::exp(LogBinomialTerm(n, tail, k));
    if (sum >= gamma) return k;
  }
  return 0;
}

std::int64_t WilksSamplesNeeded(double tail, double gamma) {
  // 1 − (1 − tail)^n ≥ γ ⟺ n ≥ ln(1 − γ)/ln(1 − tail); the ceiling is checked against
  // WilksOrder so that rounding in the logarithms cannot give one sample too few.
  auto n = static_cast<std::int64_t>(std::ceil(std::log1p(-gamma) / std::log1p(-tail)));
  if (n < 1) n = 1;
  while (WilksOrder(n, tail, gamma) < 1) ++n;
  while (n > 1 && WilksOrder(n - 1, tail, gamma) >= 1) --n;
  return n;
}

}  // namespace drogue::core::sweep
