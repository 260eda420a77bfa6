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
/// Parameters: every key a pair spec can disperse (CaseOverlayTarget). Those whose value the
/// right-hand side reads through the one parameter block CaseParameters<P>
/// (core/multibody/case_1974_laws.h) are differentiated exactly, by seeding their slot:
/// - "scale.tether.spring" (the tether's spring part TENS scaled: PT and PS alike, or KS) and
///   "tether.CCRIT" (the quasilinear law's damping ratio);
/// - the automatic inflation's "inflation.SPR0…3", "inflation.TR0…3", "inflation.PCT01…03",
///   "inflation.POROS" (InflationValues: the stage timing and SP(t) at P);
/// - the table factors "scale.forebody.CCA … CCLNR" and "scale.decelerator.CCAP, CCNP, CCMP"
///   (a factor on the interpolated coefficient, which interpolation's linearity makes the
///   factor on the table).
/// - through the model build: the forebody's WT, IXB … IYZB and S, which MakeQuaternionModel
///   maps onto the forebody's mass properties and its aerodynamic scale only
///   (ForebodyMassDispersion): the build is differenced (algebraic, linear: exact to
///   rounding) and seeds those, the run is the Jet's.
/// Every other key (WTC, WTL, added-mass fits, lengths, c.g. offsets, the initial state,
/// "scale.tether.load", "scale.lines.load", …) enters the model through quantities read as
/// doubles outside that
/// block: it gets a central difference only, labelled so (exact = NaN, Sensitivities::jet
/// false). docs/design-loads.md lists which and why.
///
/// Held constant (value-dependent branches, docs/conventions.md §5): the slack/taut switch,
/// table segments, the inflation stage and phase chosen from t, and the step at which the
/// latch XPBDI is set. The latched velocity itself is a Jet (so TFI carries its derivative).
/// A TRk moves a kink of SP(t) continuously (TINT = T0 + TR is a Jet), but the step at which
/// the latch fires and the stage FindStage picks are decisions: exact as long as the
/// derivative does not move those decisions, which the central differences check.

#include <string>
#include <vector>

#include "core/models/case.h"
#include "core/sweep/case_overlay.h"
#include "core/sweep/run_metrics.h"

namespace drogue::core::sweep {

/// The keys with a slot in the parameter block (exact derivatives by Jet), in slot order.
const std::vector<std::string>& SensitivityKeys();
/// Whether `key` is differentiated by Jet: one of SensitivityKeys(), or a key the model build
/// maps onto the forebody's mass properties and its aerodynamic scale (WT, IXB … IYZB, S).
bool IsJetKey(const std::string& key);

/// The differentiated metrics: every metric of a pair sweep (run_metrics.h's Metric, by
/// which Sensitivities::metrics is indexed). Each is the Jet of the same definition
/// (BasicMetricsAccumulator<Jet>) on a Jet row holding the columns the metrics read, from
/// the same laws as the derivative (CaseLoads, CaseTetherLaw): an extremum over time is
/// differentiated at its row, an attitude at a row (THEE_peak, PSIE_stretch, …) at that row.
/// Without an exact derivative, said why (MetricSensitivity::no_derivative): a row time
/// (t_peak_TENS, t_stretch, t_end: piecewise constant in the parameters on the output grid),
/// the legacy model's freeze metrics, a metric undefined in the run (no stretch), or one
/// below its resolution (rounding noise, as max_OMZBE of a planar case).
inline constexpr std::size_t kSensitivityMetricCount = kNumMetrics;

/// A metric whose magnitude is below this fraction of the largest of its dimension's in the
/// run is rounding noise (as sweep_report.h's kResolution for a spread); also the relative
/// rounding level below which exact and central are not compared.
inline constexpr double kRoundingResolution = 1e-9;

/// Local maxima within this fraction of a maximum-over-time metric's global one compete
/// with it: a parameter change can make one of them the global maximum.
inline constexpr double kCompetingFraction = 0.10;
/// The exact and central-difference derivatives agree to 5e-6 on the sample away from a
/// switch (kRelativeStep's comment in sensitivity.cc); beyond 1 % of the larger they do not
/// describe the same maximum.
inline constexpr double kDerivativeAgreement = 0.01;
/// For the inflation keys, which move kinks of SP(t) in time: their central difference
/// carries the fixed-step map's sawtooth (kKinkRelativeStep in sensitivity.cc), up to 1.4 %
/// of d/dSPR1 on the sample (measured), so they disagree only beyond 2 %.
inline constexpr double kKinkDerivativeAgreement = 0.02;
/// kKinkDerivativeAgreement for an inflation key, else kDerivativeAgreement.
double DerivativeAgreementOf(const std::string& key);

/// A local maximum (a minimum's: a local minimum) over the rows other than the global one,
/// within kCompetingFraction of its magnitude.
struct CompetingPeak {
  double value = 0;  ///< [SI]
  double time = 0;   ///< [s]
  std::vector<double> exact;  ///< its own derivative, one per parameter (Jet; NaN: none)
};

/// One metric's value and derivatives (SI per unit of each parameter in case units).
struct MetricSensitivity {
  double value = 0;  ///< [SI]
  double time = 0;   ///< [s] its time of occurrence
  std::vector<double> exact;    ///< one per parameter (Jet; NaN: central only)
  std::vector<double> central;  ///< one per parameter (central difference)
  /// For an extremum over time (ExtremumSign ≠ 0: peak_TENS, peak_F, …, max_OMZBE, min_Z):
  /// the competing local extrema, by time.
  std::vector<CompetingPeak> competing;
  /// Empty: differentiated (exact by Jet per key, or central only). Else why there is no
  /// derivative (then `exact` and `central` are NaN and no flag is set).
  std::string no_derivative;
  /// Per parameter: exact and central differ beyond kDerivativeAgreement.
  std::vector<bool> disagree;
  /// Per parameter: the competing peak within the central difference's reach (the gap to the
  /// global one at most |Δd|·h, so the ±h runs may peak elsewhere), or -1.
  std::vector<int> within_reach;
  /// The global extremum is near a switch between extrema: some parameter disagrees or has a
  /// competing peak within reach. Its derivative is then not the sweep's slope. An attitude
  /// at the peak row (THEE_peak, …) is near a switch when peak_TENS is.
  bool near_switch = false;
};

/// The sensitivities of a case.
struct Sensitivities {
  std::vector<std::string> keys;     ///< the parameters, as given
  /// Per key: differentiated by Jet (true), or by central differences only (false: its
  /// `exact` entries are NaN, reported as "central only").
  std::vector<bool> jet;
  std::vector<double> base_values;   ///< their values in the case (case units)
  std::vector<double> steps;         ///< the central differences' half-steps (case units)
  /// Per key: a one-sided difference over `steps` (a side's case is invalid: the base value
  /// on its bound, TR0 = 0, SPR3 = 0, TR2 = TR3) instead of the central one.
  std::vector<bool> forward;
  std::vector<MetricSensitivity> metrics;  ///< indexed by Metric (run_metrics.h)
};

/// Throws InputError "sensitivities: KEY: …" unless every key is a sweep key of `base`
/// (CaseOverlayTarget::Resolve), once. A sweep checks its spec's keys so before its first
/// sample (sweep_setup.h).
void CheckSensitivityKeys(const std::vector<std::string>& keys, const models::Case& base);

/// Differentiates the metrics of `c` with respect to `keys` (sweep keys of `c`; throws
/// InputError otherwise, or for a case without a decelerator): by Jet for those with a slot,
/// central differences for all. RK4 at the case's DT1 up to its TTT.
Sensitivities CalcSensitivities(const models::Case& c, const std::vector<std::string>& keys);

/// The exact part of CalcSensitivities alone (`--sensitivities all-samples`: one Jet run, no
/// central differences): per metric its value, time, exact derivatives (one per key, each
/// key a Jet key: IsJetKey; NaN where the metric has none), competing extrema and
/// no_derivative; `central` and the flags empty.
std::vector<MetricSensitivity> CalcExactSensitivities(const models::Case& c,
                                                      const std::vector<std::string>& keys);

}  // namespace drogue::core::sweep
