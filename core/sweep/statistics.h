#pragma once
/// @file
/// Summary statistics of a sweep metric over its samples (docs/design-loads.md).
///
/// Percentiles are Hyndman & Fan's type 7 ("Sample quantiles in statistical packages", The
/// American Statistician 50(4), 1996), the default of R, NumPy and Excel's PERCENTILE.INC:
/// with the n values sorted x₀ ≤ … ≤ x_{n−1}, h = (n − 1)·p and
/// Q(p) = x_⌊h⌋ + (h − ⌊h⌋)(x_⌊h⌋+1 − x_⌊h⌋), linear interpolation between order statistics;
/// Q(0) = min, Q(1) = max.
///
/// What n supports: the k-th smallest of n lies on average at the k/(n + 1) level of the
/// distribution, so no order statistic reaches a level above n/(n + 1) (or below 1/(n + 1)):
/// there the type-7 value is an extrapolation towards the largest sample, not an estimate, and
/// it is reported as unsupported with the count that would support it. Beside each percentile
/// go a bootstrap interval (bootstrap.h) and, for the tail that matters, Wilks' one-sided
/// tolerance bounds (tolerance_bounds.h).
///
/// Failed samples are censored, not dropped: a failed run's metric is unknown, but at least
/// its bound (a tether-table overrun: the tension had passed the table's last load) or, with
/// no bound, placed at +∞ (−∞ for a metric whose low tail matters). The percentiles and bounds
/// are computed with the failures there; where moving the failures further out would change
/// a value, a failure decides it and it is reported as "≥" (or as unbounded).

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/sweep/bootstrap.h"

namespace drogue::core::sweep {

/// The reported percentiles: P1, P50, P95, P99 and P99.865 (the one-sided 3σ level of a
/// normal, Φ(3) = 0.99865).
inline constexpr std::array<double, 5> kPercentiles = {0.01, 0.50, 0.95, 0.99, 0.99865};
/// Their names in the outputs (100·p computed in double would print 99.865000000000009).
inline constexpr std::array<const char*, 5> kPercentileNames = {"P1", "P50", "P95", "P99",
                                                                "P99.865"};

/// The tail masses 1 − p of the quantiles given tolerance bounds: P95, P99, P99.865 of a
/// metric whose high tail matters, P5, P1, P0.135 of one whose low tail does.
inline constexpr std::array<double, 3> kBoundTails = {0.05, 0.01, 0.00135};
inline constexpr std::array<const char*, 3> kUpperBoundNames = {"P95", "P99", "P99.865"};
inline constexpr std::array<const char*, 3> kLowerBoundNames = {"P5", "P1", "P0.135"};
/// The confidences of the tolerance bounds.
inline constexpr std::array<double, 2> kConfidences = {0.90, 0.95};
inline constexpr std::array<const char*, 2> kConfidenceNames = {"90%", "95%"};

/// x_lo + f (x_hi − x_lo), x_lo where f = 0 or the two are equal (so ±∞ gives ±∞, not NaN).
double Interpolate(double lo, double hi, double f);

/// The type-7 percentile p ∈ [0, 1] of `sorted` (ascending, not empty; ±∞ allowed).
double Percentile(const std::vector<double>& sorted, double p);

/// Which tail of a metric a design load is read from.
enum class Tail {
  kUpper,  ///< the largest values: loads, rates, times (failures at their bound or +∞)
  kLower,  ///< the smallest: a minimum over the run such as min_Z (failures at −∞)
};

/// How far a percentile or tolerance bound is known.
enum class Standing {
  kValue,        ///< the value, no failed sample decides it
  kAtLeast,      ///< a failure at its bound decides it: the value is ≥ this (≤, kLower)
  kUnbounded,    ///< a failure with no bound decides it: no value
  kUnsupported,  ///< n does not reach it (value NaN; `needed` says what would)
};

/// A percentile or a tolerance bound.
struct Estimate {
  Standing standing = Standing::kValue;
  double value = std::numeric_limits<double>::quiet_NaN();
  std::int64_t needed = 0;  ///< with kUnsupported: the smallest n that supports it
  std::int64_t order = 0;   ///< a tolerance bound's r: the r-th largest (smallest, kLower)
  double confidence = std::numeric_limits<double>::quiet_NaN();  ///< a bound's P(Bin ≥ r)
};

/// A metric's values over the samples, with what the failed ones say.
struct MetricSample {
  std::vector<double> values;  ///< one per sample; NaN where it has none
  /// Empty, or one per sample: NaN where the sample is not censored, else the failed run's
  /// bound (a value the metric at least reached, kUpper; at most, kLower; ±∞ for none).
  std::vector<double> censored;
  Tail tail = Tail::kUpper;
  std::uint64_t bootstrap_key = 0;  ///< the bootstrap's stream (random_stream.h)
};

/// Statistics of one metric.
struct MetricSummary {
  std::size_t count = 0;   ///< finite values of completed runs
  std::size_t failed = 0;  ///< censored samples, counted in the percentiles and bounds
  double mean = 0;         ///< of the completed runs' values, as σ, min and max
  double sigma = 0;        ///< sample standard deviation (n − 1); 0 for one value
  double min = 0, max = 0;
  Tail tail = Tail::kUpper;
  /// Type 7 at kPercentiles of the values and the failures at their bounds (±∞ kept).
  std::array<double, kPercentiles.size()> percentiles{};
  std::array<Estimate, kPercentiles.size()> percentile_estimates{};
  std::array<Interval, kPercentiles.size()> bootstrap{};  ///< bootstrap.h, failures at bounds
  /// [kBoundTails][kConfidences]: the upper (lower, kLower) tolerance bound of each quantile.
  std::array<std::array<Estimate, kConfidences.size()>, kBoundTails.size()> bounds{};
};

/// The smallest n whose order statistics reach level p (n/(n + 1) ≥ p and 1/(n + 1) ≤ p).
std::int64_t SamplesSupporting(double p);

/// Summarizes `sample`; count + failed == 0 leaves the rest 0 and every estimate NaN.
MetricSummary Summarize(const MetricSample& sample);
/// Summarizes the finite entries of `values` (NaN: the sample does not have the metric), no
/// failure, high tail.
MetricSummary Summarize(const std::vector<double>& values);

}  // namespace drogue::core::sweep
