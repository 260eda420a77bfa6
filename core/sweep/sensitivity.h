#pragma once
/// @file
/// Exact sensitivities of a run's metrics to case parameters: forward-mode ceres::Jet
/// through the whole quaternion integration, cross-checked against central differences.
///
/// What is differentiated: the quaternion formulation at classical RK4 with the fixed step
/// DT1 — the run `drogue sweep` makes. RK4 at a fixed step is a fixed sequence of arithmetic
/// on the state, so the Jet carries the exact derivative of the discrete solution (no step
/// control whose decisions would have to be differentiated, as DP5(4)'s would). Each metric
/// is differentiated at its time of occurrence: d(peak_TENS)/dp is the derivative of TENS
/// at the row of the peak (the discrete maximum's derivative, exact away from ties).
///
/// Parameters: those the right-hand side takes as a Jet (CaseParameters,
/// core/quaternion/quaternion_model.h) — a documented subset of the case keys:
/// - "scale.tether.spring": the tether's spring part TENS scaled (the sweep's overlay scales
///   the tether's PT and the lines' PS alike, or KS of a constant tether; not
///   "scale.tether.load", which leaves PS, and scales CS);
/// - "tether.CCRIT": the quasilinear law's damping ratio c/c_cr.
/// Other keys (masses, aerodynamic tables) are not Jet inputs of the model yet.
///
/// Held constant (value-dependent branches, docs/conventions.md §5): the slack/taut switch, table
/// segments, and the inflation latch XPBDI (set from the axial velocity at step starts):
/// exact as long as the derivative does not move those decisions, which the central
/// differences check.

#include <string>
#include <vector>

#include "core/models/case.h"
#include "core/sweep/case_overlay.h"

namespace drogue::core::sweep {

/// The keys sensitivities can be taken for.
const std::vector<std::string>& SensitivityKeys();

/// The differentiated metrics, in report order.
enum class SensitivityMetric { kPeakTens, kMinZ, kMaxOmy };
inline constexpr int kSensitivityMetricCount = 3;
/// "peak_TENS", "min_Z", "max_OMYBE" (run_metrics.h's names).
const char* SensitivityMetricName(SensitivityMetric m);

/// Local maxima within this fraction of a maximum-over-time metric's global one compete
/// with it: a parameter change can make one of them the global maximum.
inline constexpr double kCompetingFraction = 0.10;
/// The exact and central-difference derivatives agree to 5e-6 on the sample away from a
/// switch (kRelativeStep's comment in sensitivity.cc); beyond 1 % of the larger they do not
/// describe the same maximum.
inline constexpr double kDerivativeAgreement = 0.01;

/// A local maximum over the rows other than the global one, within kCompetingFraction of it.
struct CompetingPeak {
  double value = 0;  ///< [SI]
  double time = 0;   ///< [s]
  std::vector<double> exact;  ///< its own derivative, one per parameter (Jet)
};

/// One metric's value and derivatives (SI per unit of each parameter in case units).
struct MetricSensitivity {
  double value = 0;  ///< [SI]
  double time = 0;   ///< [s] its time of occurrence
  std::vector<double> exact;    ///< one per parameter (Jet)
  std::vector<double> central;  ///< one per parameter (central difference)
  /// For a maximum over time (peak_TENS, max_OMYBE): the competing local maxima, by time.
  std::vector<CompetingPeak> competing;
  /// Per parameter: exact and central differ beyond kDerivativeAgreement.
  std::vector<bool> disagree;
  /// Per parameter: the competing peak within the central difference's reach (the gap to the
  /// global one at most |Δd|·h, so the ±h runs may peak elsewhere), or -1.
  std::vector<int> within_reach;
  /// The global maximum is near a switch between maxima: some parameter disagrees or has a
  /// competing peak within reach. Its derivative is then not the sweep's slope.
  bool near_switch = false;
};

/// The sensitivities of a case.
struct Sensitivities {
  std::vector<std::string> keys;     ///< the parameters, as given
  std::vector<double> base_values;   ///< their values in the case (case units)
  std::vector<double> steps;         ///< the central differences' half-steps (case units)
  std::vector<MetricSensitivity> metrics;  ///< indexed by SensitivityMetric
};

/// Throws InputError "sensitivities: KEY: …" unless every key is one of SensitivityKeys(),
/// once. A sweep checks its spec's keys so before its first sample (sweep_setup.h).
void CheckSensitivityKeys(const std::vector<std::string>& keys);

/// Differentiates the metrics of `c` with respect to `keys` (each one of SensitivityKeys();
/// throws InputError otherwise, or for a case without a decelerator). RK4 at the case's
/// DT1 up to its TTT.
Sensitivities CalcSensitivities(const Case& c, const std::vector<std::string>& keys);

}  // namespace drogue::core::sweep
