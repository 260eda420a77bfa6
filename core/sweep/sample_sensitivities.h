#pragma once
/// @file
/// `--sensitivities all-samples`: the exact derivatives of every metric at every sample (one
/// Jet run per sample, CalcExactSensitivities), and a linearized importance ranking beside
/// Spearman's ρ. Only the spec's dispersed parameters that are Jet keys (IsJetKey) are
/// differentiated; central-only keys get no per-sample derivative (their central
/// differences would cost two runs per key and sample).
///
/// Importance of parameter p for metric M: the mean over the samples with a derivative of
/// |dM/dp|·σ_p, σ_p the standard deviation of p's drawn values (the design's, case units),
/// normalized so that a metric's importances sum to 1. It is the share of a first-order
/// (linearized) spread each input would cause, averaged over the dispersed region rather
/// than read at the base alone; where M is near a switch between extrema the linearization
/// is not the sweep's slope (the base sensitivities' NEAR A SWITCH), which ρ still sees.
///
/// Each sample's derivatives depend on that sample's Case alone and are stored at its index:
/// the same for any thread count.

#include <cstdint>
#include <string>
#include <vector>

#include "core/io/sweep_spec.h"
#include "core/sweep/run_metrics.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"

namespace drogue::core::sweep {

/// The per-sample derivatives and the ranking built from them.
struct SampleSensitivities {
  std::vector<std::string> keys;     ///< the differentiated spec parameters, in spec order
  std::vector<std::size_t> parameter;  ///< each key's index among the spec's parameters
  std::vector<double> sigma;         ///< σ of each key's drawn values (case units)
  std::int64_t samples = 0;
  /// exact[(sample · kNumMetrics + metric) · keys + key]: d metric / d key (SI per case
  /// unit); NaN for a failed sample (its run or its Jet run) or a metric without derivative.
  std::vector<double> exact;
  /// Per metric: the samples whose derivatives entered the importance (0: not ranked).
  std::vector<std::int64_t> used;
  /// importance[metric · keys + key] (sums to 1 over the keys of a ranked metric; NaN else).
  std::vector<double> importance;
  std::int64_t jet_failures = 0;  ///< completed samples whose Jet run failed
  double at(std::int64_t sample, std::size_t metric, std::size_t key) const {
    return exact[(static_cast<std::size_t>(sample) * kNumMetrics + metric) * keys.size() + key];
  }
};

/// The derivatives at every completed sample of `results` (the quaternion runs'), on
/// `threads` threads; throws InputError when no dispersed parameter is a Jet key.
SampleSensitivities CalcSampleSensitivities(const io::SweepSpec& spec, const PreparedSweep& prepared,
                                            const std::vector<SampleResult>& results, int threads);

}  // namespace drogue::core::sweep
