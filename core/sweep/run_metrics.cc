#include "core/sweep/run_metrics.h"

#include <cmath>
#include <limits>

using drogue::core::output::OutputRow;
namespace col = drogue::core::output::col;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Norm3(double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); }

}  // namespace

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

MetricsAccumulator::MetricsAccumulator() { values_.fill(kNaN); }

void MetricsAccumulator::Observe(const OutputRow& r) {
  namespace c = col;
  MetricValues& v = values_;
  const double force = Norm3(r[c::FX], r[c::FY], r[c::FZ]);
  const double moment = Norm3(r[c::TXB], r[c::TYB], r[c::TZB]);
  const double decel_force = Norm3(r[c::FXP], r[c::FYP], r[c::FZP]);
  const double decel_moment = std::hypot(r[c::TYPB], r[c::TZPB]);
  const bool first = !any_row_;
  if (first) {
    any_row_ = true;
    for (std::size_t m : {kPeakForce, kPeakMoment, kPeakDecelForce, kPeakDecelMoment,
                          kPeakTetherAxial, kPeakTetherRadial, kMaxOmx, kMaxOmy, kMaxOmz}) {
      v[m] = 0;
    }
    v[kMinZ] = r[c::Z];
  }
  // Strictly greater: the first row of a plateau is the peak's time.
  if (first || r[c::TENS] > v[kPeakTens]) {
    v[kPeakTens] = r[c::TENS];
    v[kPeakTensTime] = r[c::T];
    v[kPeakTheta] = r[c::THEE];
    v[kPeakPsi] = r[c::PSIE];
    v[kPeakPhi] = r[c::PHIE];
  }
  // Line stretch: the first slack → taut transition (a run that starts taut, as the report's
  // sample does, has its stretch after its first slack period).
  if (!stretched_ && r[c::TENS] > 0 && was_slack_) {
    stretched_ = true;
    v[kStretchTime] = r[c::T];
    v[kStretchTheta] = r[c::THEE];
    v[kStretchPsi] = r[c::PSIE];
    v[kStretchPhi] = r[c::PHIE];
  }
  v[kPeakForce] = std::max(v[kPeakForce], force);
  v[kPeakMoment] = std::max(v[kPeakMoment], moment);
  v[kPeakDecelForce] = std::max(v[kPeakDecelForce], decel_force);
  v[kPeakDecelMoment] = std::max(v[kPeakDecelMoment], decel_moment);
  v[kPeakTetherAxial] = std::max(v[kPeakTetherAxial], std::abs(r[c::TPDXB]));
  v[kPeakTetherRadial] = std::max(v[kPeakTetherRadial], std::abs(r[c::TPDRB]));
  v[kMaxOmx] = std::max(v[kMaxOmx], std::abs(r[c::OMXBE]));
  v[kMaxOmy] = std::max(v[kMaxOmy], std::abs(r[c::OMYBE]));
  v[kMaxOmz] = std::max(v[kMaxOmz], std::abs(r[c::OMZBE]));
  if (!(r[c::TENS] > 0)) was_slack_ = true;
  v[kMinZ] = std::min(v[kMinZ], r[c::Z]);
  v[kEndTime] = r[c::T];
  last_tniny_ = r[c::TNINY];
}

void MetricsAccumulator::SetFreeze(double windows) {
  values_[kFreezeWindows] = windows;
  values_[kTniny] = any_row_ ? last_tniny_ : kNaN;
}

}  // namespace drogue::core::sweep
