#pragma once
/// @file
/// Spearman's rank correlation of a metric with an input over a sweep's samples: Pearson's
/// correlation of the ranks, ties given their average rank (the definition of R's
/// cor(method = "spearman") and SciPy's spearmanr). It measures how monotonically the
/// metric follows the input, whatever the shape: 1 for any increasing function, −1 for any
/// decreasing one. Ranking the inputs by |ρ| says which drives the metric.

#include <string>
#include <vector>

namespace drogue::core::sweep {

/// Ranks 1..n of `values` (finite), ties the average of the ranks they span.
std::vector<double> Ranks(const std::vector<double>& values);

/// ρ over the pairs where both are finite; NaN with fewer than kMinRankPairs pairs or when
/// either side is constant over them.
double SpearmanRho(const std::vector<double>& x, const std::vector<double>& y);

/// Fewer pairs than this give no correlation (two points are always ±1).
inline constexpr std::size_t kMinRankPairs = 3;

}  // namespace drogue::core::sweep
