#pragma once
/// @file
/// The reference about which a sweep unwraps its circular metrics (ψ, φ at line stretch and
/// at the peak tension): the base case's own value, from one quaternion run of the base (RK4
/// at DT1, the default options). It depends on the spec alone, not on which samples are
/// reported, so a part of a sweep unwraps as the whole does; samples within 180° of the base
/// stay one cluster.

#include "core/models/case.h"
#include "core/sweep/run_metrics.h"

namespace drogue::core::sweep {

/// The base case's metrics [SI, rad]; NaN throughout when its run fails.
MetricValues BaseCaseMetrics(const models::Case& base);

}  // namespace drogue::core::sweep
