#pragma once
/// @file
/// `drogue sweep --until P99.865:0.9:2%`: run a sweep's samples in blocks, in index order,
/// until the upper tolerance bound of a percentile of a metric (statistics.h, at a confidence
/// of kConfidences) lies within a relative width of the percentile itself, or the spec's
/// samples (the budget) are spent. The design is the spec's whole one, so sample i is the
/// same whichever block runs it, and the outcome is the first n samples of the full sweep
/// (RunSweepRange).

#include <cstdint>
#include <string>
#include <vector>

#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"

namespace drogue::core::sweep {

/// What --until asks for.
struct StopRule {
  std::string metric = "quaternion.peak_TENS";  ///< a summary metric (the model's peak tension)
  std::size_t quantile = 2;    ///< index into kBoundTails / kUpperBoundNames (P99.865)
  std::size_t confidence = 0;  ///< index into kConfidences (90 %)
  double relative_width = 0.02;  ///< (bound − percentile) / |percentile| to reach
};

/// Parses "P99.865:0.9:2%" (percentile : confidence : width as "2%" or 0.02); throws
/// InputError naming `option` and the part at fault.
StopRule ParseStopRule(const std::string& text, const std::string& option);

/// The samples run and why the run stopped.
struct UntilOutcome {
  std::vector<SampleResult> results;  ///< samples 0 … n − 1
  std::string stopped;  ///< "the 90% bound of P99.865 … is within 2 % …" or the budget's
  bool interrupted = false;  ///< options.pool.stop cut a block short (samples 0 … n − 1 ran)
};

/// Runs blocks of `block` samples (≥ 1) of the spec's design until `rule` is met after a
/// block or every sample has run. `metric`'s tail must be the upper one.
UntilOutcome RunSweepUntil(const io::SweepSpec& spec, const PreparedSweep& prepared,
                           const SweepRunOptions& options, SweepModel model,
                           const StopRule& rule, std::int64_t block);

}  // namespace drogue::core::sweep
