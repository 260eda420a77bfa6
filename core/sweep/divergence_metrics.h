#pragma once
/// @file
/// Per-sample metrics of a sweep with `--model both`: the 1974 run against the quaternion
/// reference of `drogue compare` (core/compare/comparison.h, without its reference-error
/// reruns), each sample's divergence maxima, its freeze windows' errors and what each
/// divergence is (core/compare/attribution.h). Values SI and radians.
///
/// - div_<quantity>: the maximum difference of each compared quantity (attitude …
///   moment, core/compare/divergence.h), legacy − reference;
/// - window_attitude_growth, window_body_rates_growth: the largest growth of the attitude and
///   body-rate error across one freeze window (error at the first row after exit − error at
///   the last row before entry); window_attitude_at_exit, window_body_rates_at_exit: the
///   largest error at a window's exit; NaN without a window;
/// - diverging: the count of quantities above their threshold; diverging_step,
///   diverging_freeze, diverging_formulation: how many of them are the legacy's step error, a
///   freeze window's and the formulation's. A sample is freeze-caused when
///   diverging_freeze > 0.

#include <array>
#include <cstddef>

#include "core/compare/comparison.h"
#include "core/sweep/run_metrics.h"

namespace drogue::core::sweep {

/// The divergence metrics, in report order (the first kQuantityCount are div_<quantity>).
enum DivergenceMetric : std::size_t {
  kWindowAttitudeGrowth = compare::kQuantityCount,
  kWindowRatesGrowth,
  kWindowAttitudeAtExit,
  kWindowRatesAtExit,
  kDiverging,
  kDivergingStep,
  kDivergingFreeze,
  kDivergingFormulation,
  kNumDivergenceMetrics,
};

/// All divergence metrics, indexed by DivergenceMetric.
const std::array<MetricInfo, kNumDivergenceMetrics>& DivergenceMetrics();

/// One sample's divergence metric values (SI, radians); NaN where undefined.
using DivergenceValues = std::array<double, kNumDivergenceMetrics>;

/// The metrics of a comparison (with its attribution).
DivergenceValues DivergenceMetricsOf(const compare::Comparison& cmp);

}  // namespace drogue::core::sweep
