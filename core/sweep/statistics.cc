#include "core/sweep/statistics.h"

#include <algorithm>
#include <cmath>

#include "core/sweep/tolerance_bounds.h"

namespace drogue::core::sweep {
namespace {

/// The value of an order statistic or percentile with the failures at their bounds, `b`, and
/// at ±∞, `inf`: equal, no failure decides it; else one does.
Estimate Decided(double b, double inf) {
  Estimate e;
  e.value = b;
  if (std::isinf(b)) {
    e.standing = Standing::kUnbounded;
    e.value = std::numeric_limits<double>::quiet_NaN();
  } else if (!(b == inf)) {
    e.standing = Standing::kAtLeast;
  }
  return e;
}

}  // namespace

double Interpolate(double lo, double hi, double f) {
  if (f == 0 || lo == hi) return lo;
  return lo + f * (hi - lo);
}

double Percentile(const std::vector<double>& sorted, double p) {
  const std::size_t n = sorted.size();
  if (n == 1 || p <= 0) return sorted.front();
  if (p >= 1) return sorted.back();
  const double h = static_cast<double>(n - 1) * p;
  const double lo = std::floor(h);
  const auto k = static_cast<std::size_t>(lo);
  if (k + 1 >= n) return sorted.back();
  return Interpolate(sorted[k], sorted[k + 1], h - lo);
}

std::int64_t SamplesSupporting(double p) {
  const auto reaches = [p](std::int64_t n) {
    const auto nd = static_cast<double>(n);
    return nd / (nd + 1) >= p && 1 / (nd + 1) <= p;
  };
  const double q = std::min(p, 1 - p);
  auto n = static_cast<std::int64_t>(std::ceil((1 - q) / q));
  if (n < 1) n = 1;
  while (!reaches(n)) ++n;  // a rounding of (1 − q)/q one short
  while (n > 1 && reaches(n - 1)) --n;
  return n;
}

MetricSummary Summarize(const MetricSample& sample) {
  const double far = sample.tail == Tail::kUpper ? std::numeric_limits<double>::infinity()
                                                 : -std::numeric_limits<double>::infinity();
  std::vector<double> x, at_bounds, at_far;
  x.reserve(sample.values.size());
  for (std::size_t i = 0; i < sample.values.size(); ++i) {
    const bool censored = i < sample.censored.size() && !std::isnan(sample.censored[i]);
    if (censored) {
      at_bounds.push_back(sample.censored[i]);
      at_far.push_back(far);
    } else if (std::isfinite(sample.values[i])) {
      x.push_back(sample.values[i]);
    }
  }
  MetricSummary s;
  s.tail = sample.tail;
  s.count = x.size();
  s.failed = at_bounds.size();
  if (s.count + s.failed == 0) return s;
  std::sort(x.begin(), x.end());
  if (!x.empty()) {
    // Two passes (mean, then squared deviations): no cancellation for large offsets.
    double sum = 0;
    for (double v : x) sum += v;
    s.mean = sum / static_cast<double>(x.size());
    double ss = 0;
    for (double v : x) ss += (v - s.mean) * (v - s.mean);
    s.sigma = x.size() > 1 ? std::sqrt(ss / static_cast<double>(x.size() - 1)) : 0.0;
    s.min = x.front();
    s.max = x.back();
  }
  at_bounds.insert(at_bounds.end(), x.begin(), x.end());
  at_far.insert(at_far.end(), x.begin(), x.end());
  std::sort(at_bounds.begin(), at_bounds.end());
  std::sort(at_far.begin(), at_far.end());
  const auto n = static_cast<std::int64_t>(at_bounds.size());
  for (std::size_t i = 0; i < kPercentiles.size(); ++i) {
    const double p = kPercentiles[i];
    s.percentiles[i] = Percentile(at_bounds, p);
    const std::int64_t needed = SamplesSupporting(p);
    if (n < needed) {
      s.percentile_estimates[i].standing = Standing::kUnsupported;
      s.percentile_estimates[i].needed = needed;
    } else {
      s.percentile_estimates[i] = Decided(s.percentiles[i], Percentile(at_far, p));
    }
    s.bootstrap[i] = BootstrapPercentile(at_bounds, p, sample.bootstrap_key + i);
  }
  for (std::size_t q = 0; q < kBoundTails.size(); ++q) {
    for (std::size_t c = 0; c < kConfidences.size(); ++c) {
      Estimate& e = s.bounds[q][c];
      const std::int64_t r = WilksOrder(n, kBoundTails[q], kConfidences[c]);
      if (r == 0) {
        e.standing = Standing::kUnsupported;
        e.needed = WilksSamplesNeeded(kBoundTails[q], kConfidences[c]);
        continue;
      }
      // The r-th largest is sorted[n − r]; the r-th smallest sorted[r − 1].
      const auto k = static_cast<std::size_t>(sample.tail == Tail::kUpper ? n - r : r - 1);
      e = Decided(at_bounds[k], at_far[k]);
      e.order = r;
      e.confidence = BinomialUpperTail(n, kBoundTails[q], r);
    }
  }
  return s;
}

MetricSummary Summarize(const std::vector<double>& values) { return Summarize(MetricSample{values, {}, Tail::kUpper, 0}); }

}  // namespace drogue::core::sweep
