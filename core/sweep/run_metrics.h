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
#include <cstddef>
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

/// One run's metric values (SI, radians); NaN where undefined.
using MetricValues = std::array<double, kNumMetrics>;

/// Accumulates the metrics over a run's rows.
class MetricsAccumulator {
 public:
  MetricsAccumulator();
  /// Takes one output row (SI, radians), in time order.
  void Observe(const output::OutputRow& row);
  /// Sets the legacy freeze metrics (count of windows, TNINY at the last row).
  void SetFreeze(double windows);
  /// The values so far; TNINY is the last row's.
  const MetricValues& values() const { return values_; }

 private:
  MetricValues values_;
  bool any_row_ = false;
  bool stretched_ = false;
  bool was_slack_ = false;  ///< a row so far had TENS = 0
  double last_tniny_ = 0;
};

}  // namespace drogue::core::sweep
