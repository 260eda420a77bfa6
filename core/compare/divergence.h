#pragma once
/// @file
/// The divergence of two runs of one case: the 1974 Euler-angle run (legacy) and the
/// quaternion reference. From rows at common times it measures, per quantity, the size of
/// the difference over time (forebody attitude as the angle of the relative rotation, the
/// decelerator axis angle, body rates, position, velocity, tether tension, forebody force
/// and moment), its maximum, RMS, time of maximum and first time above a threshold; for each
/// freeze window of the legacy run the state error at entry and exit and the growth the
/// window caused; and a verdict per quantity and overall. No CLI and no formulation code
/// here: the rows come from core::OutputRow sinks, the windows from the legacy run summary.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/output/output_schema.h"
#include "core/models/units.h"

namespace drogue::core::compare {

/// The compared quantities, in report order.
enum class Quantity : std::size_t {
  kAttitude,         ///< [rad] angle of R_BI,legacy · R_BI,refᵀ (PSIE THEE PHIE vs Q0..Q3)
  kDeceleratorAxis,  ///< [rad] angle between the two X_pb axes (PSIPE THEPE vs QP0..QP3)
  kBodyRates,        ///< [rad/s] |Δω_IB_B| (OMXBE OMYBE OMZBE)
  kPosition,         ///< [m] |Δp_IBo_I| (X Y Z)
  kVelocity,         ///< [m/s] |Δv_IBo_I| (XD YD ZD)
  kTension,          ///< [N] |ΔTENS|
  kForce,            ///< [N] |Δf_I| of the forebody's total force (FX FY FZ)
  kMoment,           ///< [N·m] |Δt_B| of the forebody's aerodynamic moment at O (TXB TYB TZB)
};
inline constexpr std::size_t kQuantityCount = 8;

/// What a quantity is and how its threshold reads.
struct QuantityInfo {
  std::string_view key;          ///< name in reports, CSV, JSON and --threshold (e.g. "attitude")
  std::string_view description;  ///< one line for the text report
  models::units::Dimension dimension;    ///< of the difference (SI inside, case units outside)
  /// true: the threshold is a fraction of the reference run's peak magnitude (printed in %);
  /// false: an absolute value in `dimension`.
  bool relative;
};

/// The quantities' descriptions, indexed by Quantity.
const std::array<QuantityInfo, kQuantityCount>& Quantities();

/// Index of a quantity by key; empty for an unknown key.
std::optional<Quantity> QuantityByKey(std::string_view key);

/// Agreement thresholds, indexed by Quantity: SI (rad, rad/s, m, m/s) for absolute ones, a
/// fraction of the reference peak for relative ones (tension, force, moment).
///
/// Defaults (DefaultThresholds): 0.1° attitude and decelerator axis, 0.1°/s body rates,
/// 0.1 ft position, 0.1 ft/s velocity, 1 % of the reference peak for tension, force and
/// moment. Reasons: they are the last digit the 1974 output block prints for angles, rates
/// and trajectory (F10.1-class fields), and 1 % of a peak load is below any design margin
/// that the loads feed (FSULT ≥ 1.25); differences below them are invisible in the 1974
/// output and irrelevant to the loads.
using Thresholds = std::array<double, kQuantityCount>;

/// The documented defaults above.
Thresholds DefaultThresholds();

/// Applies one override "key=value", the value in the unit the report prints for that
/// quantity: deg, deg/s, the case's length and velocity unit, % for the relative ones.
/// Throws InputError naming the key for an unknown key, a bad number or a value ≤ 0.
void SetThreshold(std::string_view spec, models::units::UnitSystem system, Thresholds* thresholds);

/// A threshold in the unit the report prints (deg, ft, %, …), and that unit's symbol.
double ThresholdForDisplay(Quantity q, double value, models::units::UnitSystem system);
std::string DisplayUnit(Quantity q, models::units::UnitSystem system);

/// Where the attitudes of the first row of Difference come from.
enum class AttitudeSource {
  kEuler,       ///< PSIE THEE PHIE and PSIPE THEPE (the legacy run)
  kQuaternion,  ///< Q0..Q3 and QP0..QP3 (another quaternion run)
};

/// The difference measure of one quantity between two rows (SI): `a` a legacy row (or, with
/// kQuaternion, another quaternion run's), `reference` a quaternion row. NaN when either row
/// does not have the quantity (e.g. no decelerator).
double Difference(Quantity q, const output::OutputRow& a, const output::OutputRow& reference,
                  AttitudeSource a_source = AttitudeSource::kEuler);

/// Angle [rad] of the rotation taking attitude b to attitude a, |∠(q_a⁻¹ q_b)|, in [0, π];
/// computed as 2·atan2(|vec|, |w|), accurate for small angles (no acos near 1).
double RelativeRotationAngle(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

/// R_IB of the forebody from a row: the 1974 angles (legacy) or Q0..Q3 (reference).
Eigen::Matrix3d ForebodyRotationFromEuler(const output::OutputRow& row);
Eigen::Matrix3d ForebodyRotationFromQuaternion(const output::OutputRow& row);

/// One freeze window of the legacy run, as legacy_euler::FreezeWindow reports it.
struct FreezeWindowInput {
  double t_enter = 0;     ///< [s] first SUBR evaluation with held accelerations
  double t_exit = 0;      ///< [s] first evaluation after it without
  double true_enter = 0;  ///< [s] interpolated crossing of 1 − |sin θ| = EPSI
  double true_exit = 0;   ///< [s]
  double tniny = 0;       ///< [s] what TNINY counted in the window
  int frozen_evaluations = 0;
};

/// Statistics of one quantity's difference series over the compared rows.
struct QuantityStats {
  bool applicable = false;  ///< false: neither run has it (every difference NaN)
  double max = 0;           ///< [SI]
  double rms = 0;           ///< [SI]
  double t_max = 0;         ///< [s]
  double threshold = 0;     ///< [SI] absolute (a relative threshold times `scale`)
  double scale = 0;         ///< [SI] reference peak magnitude (relative thresholds)
  std::optional<double> t_exceed;  ///< [s] first time the difference exceeds `threshold`
  bool agrees() const { return !applicable || max <= threshold; }
};

/// The state error around one freeze window (SI): at the last compared row before entry,
/// at the first compared row at or after exit, and exit − entry (the growth it caused).
struct WindowErrors {
  double at_entry = 0, at_exit = 0, growth = 0;
};

/// One freeze window as the comparison reports it.
struct WindowReport {
  FreezeWindowInput window;
  /// [s] the first legacy row flagged FROZEN = 1 in the window and the first row after it
  /// that is not (the FROZEN column's view of the window); empty when no row fell inside
  /// (a window shorter than the output interval).
  std::optional<double> row_enter, row_exit;
  double t_before = 0, t_after = 0;  ///< [s] times of the compared rows used for the errors
  /// Attitude, body rates, position, velocity: indexed as Quantity (other entries unused).
  std::array<WindowErrors, kQuantityCount> errors{};
  double peak_tens_legacy = 0;     ///< [N] peak TENS over the window's rows, legacy
  double peak_tens_reference = 0;  ///< [N] same rows, reference
};

/// The reference's own error, estimated two ways (max over the compared rows, SI), and the
/// larger taken:
/// - tolerance: the difference to a run at looser tolerance times `tolerance_ratio`
///   (tight / loose), valid while DP5(4)'s error follows its tolerance;
/// - grid: the difference to a run whose rows (and so whose restarts) are twice as dense.
///   When the output grid, not the tolerance, limits the step, both tolerance runs take the
///   same steps and the first estimate is 0; halving the grid halves the step, and for a
///   5th-order method the error at the coarser step is then 32/31 of that difference.
struct ReferenceError {
  std::array<double, kQuantityCount> loose_difference{};
  double tolerance_ratio = 0;
  std::array<double, kQuantityCount> grid_difference{};
  std::array<double, kQuantityCount> Estimate() const;
};

/// Everything a comparison reports.
struct Divergence {
  std::vector<double> t;                               ///< [s] compared rows
  std::vector<bool> frozen;                            ///< legacy FROZEN at those rows
  std::array<std::vector<double>, kQuantityCount> d;  ///< differences (SI) at those rows
  std::array<QuantityStats, kQuantityCount> stats;
  std::vector<WindowReport> windows;
  /// FROZEN = 1 row spans of the legacy rows not inside any reported window (should be
  /// none: each is an inconsistency between the FROZEN column and the run summary).
  std::vector<std::pair<double, double>> unmatched_frozen_spans;
  std::size_t legacy_rows = 0;     ///< rows of the legacy run
  std::size_t reference_rows = 0;  ///< rows of the reference run
  std::optional<ReferenceError> reference_error;
  bool agrees() const;  ///< every applicable quantity within its threshold
  /// The reference error is below kReferenceErrorFraction of every threshold and of every
  /// reported maximum difference that exceeds it (so what is reported is formulation error).
  bool reference_adequate() const;
};

/// Fraction of a threshold (and of a reported difference) the reference's own estimated
/// error must stay under for the comparison to call itself formulation error: 1 %, i.e. two
/// significant digits of every reported number are the formulation's.
inline constexpr double kReferenceErrorFraction = 0.01;

/// Rows of the two runs at the same times: a legacy row and the reference row within
/// `time_tolerance` of it (legacy rows with no such reference row are skipped).
struct AlignedRows {
  std::vector<output::OutputRow> legacy, reference;
};
AlignedRows AlignRows(const std::vector<output::OutputRow>& legacy,
                      const std::vector<output::OutputRow>& reference, double time_tolerance);

/// Compares the runs. `legacy` holds every legacy row (the FROZEN column is read from them),
/// `reference` every reference row; `windows` are the legacy run's freeze windows.
Divergence CalcDivergence(const std::vector<output::OutputRow>& legacy,
                          const std::vector<output::OutputRow>& reference,
                          const std::vector<FreezeWindowInput>& windows,
                          const Thresholds& thresholds, double time_tolerance);

/// max over rows of Difference(q, a, b, kQuaternion) for every quantity (0 when n/a), on
/// rows aligned within `time_tolerance`: the reference-vs-loose measure of ReferenceError.
std::array<double, kQuantityCount> MaxDifferences(const std::vector<output::OutputRow>& a,
                                                  const std::vector<output::OutputRow>& b,
                                                  double time_tolerance);

}  // namespace drogue::core::compare
