#pragma once
/// @file
/// `drogue sweep --sensitivities` of a recovery-sequence spec: the derivatives of the
/// sequence metrics at the base case by CENTRAL DIFFERENCES of perturbed runs — not exact
/// derivatives. A sequence runs adaptive DP5(4) with located events (core/sequence), which
/// has no ceres::Jet path (the pair's exact derivatives, sensitivity.h, go through RK4 at a
/// fixed step); the outputs say so.
///
/// For a key with base value b (case units) the half-step is h = kSequenceRelativeStep·|b|
/// (kSequenceAbsoluteStep when b = 0), and each metric m (SI) gives
///   d(h)  = (m(b + h) − m(b − h)) / 2h,   d(2h) likewise at 2h.
/// Both carry the truncation error O(h²·m''') and the runs' tolerance noise, about
/// rtol·|m| / h; where they differ by more than kSequenceStepAgreement of the larger, the
/// metric is not smooth over the step (a different row peaks, an event fires in one run
/// only, a link is absent) and the derivative is flagged. The differentiated metrics are
/// every peak metric (peak_tension.LINK, its per-phase peaks, the bodies' peak_aero and
/// peak_body_load), t_event.EVENT, t_end and Z_end; the peaks' times t_peak_* are left out
/// (a peak's time moves in jumps where another local maximum takes over). A perturbed run that is
/// refused or fails gives no derivative for that key; the message is kept.

#include <string>
#include <vector>

#include "core/sequence/sequence_runner.h"
#include "core/sweep/sequence_sweep.h"

namespace drogue::core::sweep {

inline constexpr double kSequenceRelativeStep = 1e-3;
inline constexpr double kSequenceAbsoluteStep = 1e-6;  ///< [case unit] for a zero base value
inline constexpr double kSequenceStepAgreement = 0.01;

/// One metric's derivatives, one entry per key (NaN where a run failed or the metric is
/// undefined in one of them).
struct SequenceMetricSensitivity {
  std::size_t metric = 0;  ///< index in the prepared sweep's SequenceMetricSet
  double value = 0;        ///< [SI] at the base
  std::vector<double> at_h, at_2h;  ///< [SI per case unit of the key]
  std::vector<bool> flagged;        ///< d(h) and d(2h) differ beyond kSequenceStepAgreement
};

/// The sensitivities of a sequence sweep's base.
struct SequenceSensitivities {
  std::vector<std::string> keys;
  std::vector<double> base_values;  ///< case units
  std::vector<double> steps;        ///< h, case units
  std::vector<std::string> failures;  ///< per key: "" or why a perturbed run gave nothing
  std::vector<SequenceMetricSensitivity> metrics;
};

/// Runs the base and the four perturbed cases of each of prepared.sensitivity_targets with
/// `options` (the sweep's tolerances and limits). Throws RunError when the base run itself
/// fails (no derivative can be taken about it).
SequenceSensitivities CalcSequenceSensitivities(const PreparedSequenceSweep& prepared,
                                                const sequence::SequenceOptions& options);

}  // namespace drogue::core::sweep
