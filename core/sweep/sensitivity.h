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

/// One metric's value and derivatives (SI per unit of each parameter in case units).
struct MetricSensitivity {
  double value = 0;  ///< [SI]
  double time = 0;   ///< [s] its time of occurrence
  std::vector<double> exact;    ///< one per parameter (Jet)
  std::vector<double> central;  ///< one per parameter (central difference)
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
