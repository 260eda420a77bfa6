#include "core/sweep/run_metrics.h"

#include <cmath>
#include <limits>

namespace units = drogue::core::models::units;

namespace drogue::core::sweep {

const std::array<MetricInfo, kNumMetrics>& Metrics() {
  using D = units::Dimension;
  static const std::array<MetricInfo, kNumMetrics> metrics = {{
      {"peak_TENS", D::kForce},      {"t_peak_TENS", D::kTime},
      {"peak_F", D::kForce},         {"peak_TB", D::kTorque},
      {"peak_FP", D::kForce},        {"peak_TPB", D::kTorque},
      {"peak_TPDXB", D::kForce},     {"peak_TPDRB", D::kForce},
      {"max_OMXBE", D::kAngularRate}, {"max_OMYBE", D::kAngularRate},
      {"max_OMZBE", D::kAngularRate},
      {"t_stretch", D::kTime},       {"THEE_stretch", D::kAngle},
      {"PSIE_stretch", D::kAngle, true}, {"PHIE_stretch", D::kAngle, true},
      {"THEE_peak", D::kAngle},      {"PSIE_peak", D::kAngle, true},
      {"PHIE_peak", D::kAngle, true},      {"min_Z", D::kLength},
      {"t_end", D::kTime},           {"freeze_windows", D::kNone},
      {"TNINY", D::kTime},
  }};
  return metrics;
}

int ExtremumSign(Metric m) {
  switch (m) {
    case kPeakTens: case kPeakForce: case kPeakMoment: case kPeakDecelForce:
    case kPeakDecelMoment: case kPeakTetherAxial: case kPeakTetherRadial:
    case kMaxOmx: case kMaxOmy: case kMaxOmz:
      return 1;
    case kMinZ: return -1;
    default: return 0;
  }
}

}  // namespace drogue::core::sweep
