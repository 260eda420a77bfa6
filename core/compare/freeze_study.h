#pragma once
/// @file
/// The freeze-window study: how large the error of the 1974 acceleration freeze at θ = ±90°
/// is, and how it scales with the pitch rate at passage, with EPSI (the window's width) and
/// with the step. Each sweep point runs one comparison (core/compare/comparison.h) of a case
/// whose initial pitch rate, EPSI and DT1 are set from the sweep, and reports per freeze
/// window the error growth across it against the quaternion reference.

#include <optional>
#include <ostream>
#include <vector>

#include "core/models/case.h"
#include "core/compare/comparison.h"

namespace drogue::core::compare {

/// The sweep. Empty lists keep the case's own value.
struct FreezeStudySweep {
  std::vector<double> pitch_rates;  ///< [rad/s] initial θ̇ (body rate OMYBE = −θ̇ at φ = 0)
  std::vector<double> epsi;         ///< [-] EPSI values
  std::vector<double> dt1;          ///< [s] legacy steps
};

/// One freeze window of one sweep point (SI).
struct FreezeStudyRow {
  double initial_pitch_rate = 0;  ///< [rad/s]
  double epsi = 0;                ///< [-]
  double dt1 = 0;                 ///< [s]
  int window = 0;                 ///< 1-based window index; 0: the run had no window
  double passage_rate = 0;        ///< [rad/s] nose rate √(ωy² + ωz²) of the reference at entry
  double true_duration = 0;       ///< [s] time inside 1 − |sin θ| < EPSI
  double tniny = 0;               ///< [s] what the legacy's TNINY counted for the window
  double attitude_after = 0;      ///< [rad] attitude error at the first row after the window
  double attitude_growth = 0;     ///< [rad] … minus the error at the last row before it
  double rates_growth = 0;        ///< [rad/s]
  double position_growth = 0;     ///< [m]
  double velocity_growth = 0;     ///< [m/s]
  /// [-] (peak TENS legacy − reference) / reference over the whole run; NaN without tether
  double peak_tension_effect = 0;
};

/// Runs the sweep (the Cartesian product of the lists) on `c`.
std::vector<FreezeStudyRow> RunFreezeStudy(const core::models::Case& c, const FreezeStudySweep& sweep,
                                           const ComparisonSettings& settings);

/// Writes the rows as CSV (case units: deg, deg/s, ft or m; EPSI and the effect unitless).
void WriteFreezeStudyCsv(std::ostream& out, const std::vector<FreezeStudyRow>& rows,
                         core::models::units::UnitSystem system);

/// Writes the rows as an aligned text table.
void WriteFreezeStudyTable(std::ostream& out, const std::vector<FreezeStudyRow>& rows,
                           core::models::units::UnitSystem system);

}  // namespace drogue::core::compare
