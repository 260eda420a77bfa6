#pragma once
/// @file
/// How a metric's percentiles and tolerance bounds settle as the sample count grows: the
/// statistics of the first n samples for n = 50, 100, 200, 500, 1000, 2000, 5000, … and all
/// of them. Sample i is the same whatever the sample count (random_stream.h), so the first n
/// of a Monte Carlo sweep are an n-sample sweep of the same seed. (With a Latin hypercube the
/// first n are not a hypercube of n: the table then shows the prefix, not an n-sample design.)

#include <cstddef>
#include <vector>

#include "core/sweep/statistics.h"

namespace drogue::core::sweep {

/// The statistics of the first `n` samples.
struct ConvergenceRow {
  std::size_t n = 0;
  MetricSummary summary;
};

/// The counts tabulated for a sweep of `samples`: 50, 100, 200, 500, … below it, then it.
std::vector<std::size_t> ConvergenceCounts(std::size_t samples);

/// `sample` summarized over its first n samples for each ConvergenceCounts(n).
std::vector<ConvergenceRow> Convergence(const MetricSample& sample);

}  // namespace drogue::core::sweep
