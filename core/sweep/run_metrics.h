#pragma once
/// @file
/// Per-sample metrics of a sweep, accumulated from the output rows as they stream (no row is
/// kept). Values are SI and radians; each metric knows its dimension for the report units.
///
/// Definitions (rows are the output rows, every DT1·DTP):
/// - peak_TENS, t_peak_TENS: the largest tether tension TENS and the first row's time with it;
/// - peak_F, peak_TB: forebody load magnitudes |(FX, FY, FZ)| (aerodynamic force plus weight)
///   and |(TXB, TYB, TZB)| (aerodynamic moment at O, body axes);
/// - peak_FP, peak_TPB: the decelerator's |(FXP, FYP, FZP)| and |(TYPB, TZPB)|;
/// - peak_TPDXB, peak_TPDRB: the largest |TPDXB| and TPDRB, the tether load on the forebody
///   along and across its centreline (the attachment fitting's loads);
/// - max_OMXBE … max_OMZBE: the largest |ω| per forebody body axis;
/// - t_stretch, THEE/PSIE/PHIE_stretch: line stretch is the first slack → taut transition,
///   the first row with TENS > 0 after a row with TENS = 0 (a run that starts taut, as the
///   report's sample does, counts the first stretch after its first slack period), its time
///   and the forebody's 1974 attitude there; NaN when the tether never goes slack and taut;
/// - THEE/PSIE/PHIE_peak: the attitude at the row of peak_TENS;
/// - min_Z: the lowest altitude of O; t_end: the last row's time;
/// - freeze_windows, TNINY (legacy model only, NaN for the quaternion model): the passages
///   through the freeze window 1 − |sin θ| < EPSI, and the listing's TNINY at the last row.

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string_view>

#include "core/models/units.h"
#include "core/output/output_schema.h"

namespace drogue::core::sweep {

/// The metrics, in report order.
enum Metric : std::size_t {
  kPeakTens, kPeakTensTime, kPeakForce, kPeakMoment, kPeakDecelForce, kPeakDecelMoment,
  kPeakTetherAxial, kPeakTetherRadial, kMaxOmx, kMaxOmy, kMaxOmz,
  kStretchTime, kStretchTheta, kStretchPsi, kStretchPhi,
  kPeakTheta, kPeakPsi, kPeakPhi, kMinZ, kEndTime, kFreezeWindows, kTniny,
  kNumMetrics,
};

/// A metric's name and dimension.
struct MetricInfo {
  std::string_view name;
  models::units::Dimension dimension;
  /// An angle defined modulo 2π whose samples can straddle ±180° (ψ, φ: a planar case's
  /// 180° is printed as +180 or −180 by rounding). The outputs unwrap it about the samples'
  /// circular mean (sweep_report.h).
  bool circular = false;
};

/// All metrics, indexed by Metric.
const std::array<MetricInfo, kNumMetrics>& Metrics();

/// One run's metric values (SI, radians); NaN where undefined. With T a ceres::Jet (the
/// exact sensitivities, core/sweep/sensitivity.h), each value carries its derivative.
template <typename T>
using BasicMetricValues = std::array<T, kNumMetrics>;
using MetricValues = BasicMetricValues<double>;

/// Whether metric m is the largest (+1) or smallest (−1) value of a series over the rows, or
/// neither (0: a time, an attitude at a row, a count).
int ExtremumSign(Metric m);

/// Accumulates the metrics over a run's rows: one definition for the plain runs (T = double)
/// and the Jet run of the exact sensitivities (T = ceres::Jet, its rows holding the columns
/// the metrics read). Comparisons read the value part only.
template <typename T>
class BasicMetricsAccumulator {
 public:
  using Row = std::array<T, output::kNumColumns>;
  BasicMetricsAccumulator() { values_.fill(T(kNaN)); series_.fill(T(kNaN)); }
  /// Takes one output row (SI, radians), in time order.
  void Observe(const Row& r);
  /// Sets the legacy freeze metrics (count of windows, TNINY at the last row).
  void SetFreeze(double windows) {
    values_[kFreezeWindows] = T(windows);
    values_[kTniny] = any_row_ ? last_tniny_ : T(kNaN);
  }
  /// The values so far; TNINY is the last row's.
  const BasicMetricValues<T>& values() const { return values_; }
  /// The last row's value of each extremum's series (ExtremumSign ≠ 0: TENS, |F|, …, |ω_y|,
  /// Z), NaN for the other metrics: what a caller follows for the local extrema.
  const BasicMetricValues<T>& row_series() const { return series_; }

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  BasicMetricValues<T> values_;
  BasicMetricValues<T> series_;
  bool any_row_ = false;
  bool stretched_ = false;
  bool was_slack_ = false;  ///< a row so far had TENS = 0
  T last_tniny_ = T(0.0);
};

using MetricsAccumulator = BasicMetricsAccumulator<double>;

template <typename T>
void BasicMetricsAccumulator<T>::Observe(const Row& r) {
  using std::abs;
  using std::hypot;
  using std::sqrt;
  namespace c = output::col;
  BasicMetricValues<T>& v = values_;
  const auto norm3 = [](const T& x, const T& y, const T& z) { return T(sqrt(x * x + y * y + z * z)); };
  BasicMetricValues<T>& s = series_;
  s[kPeakTens] = r[c::TENS];
  s[kPeakForce] = norm3(r[c::FX], r[c::FY], r[c::FZ]);
  s[kPeakMoment] = norm3(r[c::TXB], r[c::TYB], r[c::TZB]);
  s[kPeakDecelForce] = norm3(r[c::FXP], r[c::FYP], r[c::FZP]);
  s[kPeakDecelMoment] = hypot(r[c::TYPB], r[c::TZPB]);
  s[kPeakTetherAxial] = abs(r[c::TPDXB]);
  s[kPeakTetherRadial] = abs(r[c::TPDRB]);
  s[kMaxOmx] = abs(r[c::OMXBE]);
  s[kMaxOmy] = abs(r[c::OMYBE]);
  s[kMaxOmz] = abs(r[c::OMZBE]);
  s[kMinZ] = r[c::Z];
  const bool first = !any_row_;
  if (first) {
    any_row_ = true;
    for (std::size_t m : {kPeakForce, kPeakMoment, kPeakDecelForce, kPeakDecelMoment,
                          kPeakTetherAxial, kPeakTetherRadial, kMaxOmx, kMaxOmy, kMaxOmz}) {
      v[m] = T(0.0);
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
  if (!stretched_ && r[c::TENS] > 0.0 && was_slack_) {
    stretched_ = true;
    v[kStretchTime] = r[c::T];
    v[kStretchTheta] = r[c::THEE];
    v[kStretchPsi] = r[c::PSIE];
    v[kStretchPhi] = r[c::PHIE];
  }
  for (std::size_t m : {kPeakForce, kPeakMoment, kPeakDecelForce, kPeakDecelMoment,
                        kPeakTetherAxial, kPeakTetherRadial, kMaxOmx, kMaxOmy, kMaxOmz}) {
    v[m] = std::max(v[m], s[m]);
  }
  if (!(r[c::TENS] > 0.0)) was_slack_ = true;
  v[kMinZ] = std::min(v[kMinZ], r[c::Z]);
  v[kEndTime] = r[c::T];
  last_tniny_ = r[c::TNINY];
}

}  // namespace drogue::core::sweep
