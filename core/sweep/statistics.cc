#include "core/sweep/statistics.h"

#include <algorithm>
#include <cmath>

namespace drogue::core::sweep {

double Percentile(const std::vector<double>& sorted, double p) {
  const std::size_t n = sorted.size();
  if (n == 1 || p <= 0) return sorted.front();
  if (p >= 1) return sorted.back();
  const double h = static_cast<double>(n - 1) * p;
  const double lo = std::floor(h);
  const auto k = static_cast<std::size_t>(lo);
  if (k + 1 >= n) return sorted.back();
  return sorted[k] + (h - lo) * (sorted[k + 1] - sorted[k]);
}

MetricSummary Summarize(const std::vector<double>& values) {
  std::vector<double> x;
  x.reserve(values.size());
  for (double v : values) {
    if (std::isfinite(v)) x.push_back(v);
  }
  MetricSummary s;
  s.count = x.size();
  if (x.empty()) return s;
  std::sort(x.begin(), x.end());
  // Two passes (mean, then squared deviations): no cancellation for large offsets.
  double sum = 0;
  for (double v : x) sum += v;
  s.mean = sum / static_cast<double>(x.size());
  double ss = 0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.sigma = x.size() > 1 ? std::sqrt(ss / static_cast<double>(x.size() - 1)) : 0.0;
  s.min = x.front();
  s.max = x.back();
  for (std::size_t i = 0; i < kPercentiles.size(); ++i) s.percentiles[i] = Percentile(x, kPercentiles[i]);
  return s;
}

}  // namespace drogue::core::sweep
