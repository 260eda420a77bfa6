#pragma once
/// @file
/// Summary statistics of a sweep metric over its samples.
///
/// Percentiles are Hyndman & Fan's type 7 ("Sample quantiles in statistical packages", The
/// American Statistician 50(4), 1996), the default of R, NumPy and Excel's PERCENTILE.INC:
/// with the n values sorted x₀ ≤ … ≤ x_{n−1}, h = (n − 1)·p and
/// Q(p) = x_⌊h⌋ + (h − ⌊h⌋)(x_⌊h⌋+1 − x_⌊h⌋), linear interpolation between order statistics;
/// Q(0) = min, Q(1) = max.

#include <array>
#include <cstddef>
#include <vector>

namespace drogue::core::sweep {

/// The reported percentiles: P1, P50, P95, P99 and P99.865 (the one-sided 3σ level of a
/// normal, Φ(3) = 0.99865).
inline constexpr std::array<double, 5> kPercentiles = {0.01, 0.50, 0.95, 0.99, 0.99865};
/// Their names in the outputs (100·p computed in double would print 99.865000000000009).
inline constexpr std::array<const char*, 5> kPercentileNames = {"P1", "P50", "P95", "P99",
                                                                "P99.865"};

/// The type-7 percentile p ∈ [0, 1] of `sorted` (ascending, not empty).
double Percentile(const std::vector<double>& sorted, double p);

/// Statistics of one metric over the samples that have it.
struct MetricSummary {
  std::size_t count = 0;   ///< finite values
  double mean = 0;
  double sigma = 0;        ///< sample standard deviation (n − 1); 0 for one value
  double min = 0, max = 0;
  std::array<double, kPercentiles.size()> percentiles{};  ///< at kPercentiles
};

/// Summarizes the finite entries of `values` (NaN: the sample does not have the metric).
/// count == 0 leaves the rest 0.
MetricSummary Summarize(const std::vector<double>& values);

}  // namespace drogue::core::sweep
