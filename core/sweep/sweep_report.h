#pragma once
/// @file
/// The outputs of a sweep, in the base case's units (angles in degrees):
/// - samples.csv: one row per sample — index, status (ok | failed), the inputs (the base's
///   value where a one-at-a-time sample leaves a parameter there), every metric of each
///   model run ("quaternion.peak_TENS", "legacy.TNINY" …; empty where undefined), error;
/// - summary.json and summary.txt: per metric count, mean, σ, min, max and the percentiles
///   of statistics.h (type 7) with their bootstrap intervals and Wilks tolerance bounds, over
///   the samples whose model ran to its end and those whose run failed (censored at their
///   bound, statistics.h), and every failure with its time.

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "core/io/sweep_spec.h"
#include "core/sweep/sample_sensitivities.h"
#include "core/sweep/sensitivity.h"
#include "core/sweep/statistics.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"

namespace drogue::core::sweep {

/// One metric of one model over every sample, in case units (NaN where a sample does not
/// have it: it failed, or the metric is undefined for it).
struct MetricColumn {
  MetricColumn() = default;
  MetricColumn(std::string name_, std::string unit_, std::vector<double> values_,
               std::vector<double> censored_ = {}, Tail tail_ = Tail::kUpper)
      : name(std::move(name_)), unit(std::move(unit_)), values(std::move(values_)),
        censored(std::move(censored_)), tail(tail_) {}
  std::string name;  ///< "quaternion.peak_TENS", "compare.div_tension"
  std::string unit;  ///< "lbf"
  std::vector<double> values;  ///< one per sample
  /// Empty, or one per sample: NaN, or the failed run's bound in case units (±∞: none) —
  /// statistics.h's MetricSample::censored.
  std::vector<double> censored;
  Tail tail = Tail::kUpper;  ///< kLower for a minimum over the run (min_Z)
};

/// What the outputs tabulate, whichever kind of case the samples ran: each sample's inputs,
/// its metrics and whether it failed. A pair-case sweep's (TableOf) and a sequence sweep's
/// (core/sweep/sequence_sweep.h) outputs are this table's, written by the same code.
struct SweepTable {
  const io::SweepSpec* spec = nullptr;
  /// [parameter][sample] in case units (the base's value where a sample leaves it there).
  std::vector<std::vector<double>> inputs;
  std::vector<MetricColumn> columns;  ///< samples.csv's order
  std::vector<std::string> errors;    ///< one per sample: why it failed ("" when it ran)
  std::vector<bool> ok;               ///< one per sample
  /// One per sample, or empty: [s] where its failed run stopped (NaN: it did not run).
  std::vector<double> failed_at;
};

/// The header of summary.json and summary.txt.
struct SweepHeader {
  SweepHeader() = default;
  SweepHeader(std::string title_, std::string units_, std::string model_,
              std::string stopped_ = {})
      : title(std::move(title_)), units(std::move(units_)), model(std::move(model_)),
        stopped(std::move(stopped_)) {}
  std::string title;  ///< the base case's
  std::string units;  ///< "english" | "metric"
  std::string model;  ///< "quaternion", "legacy", "both", "sequence"
  std::string stopped;  ///< with --until: why the sweep stopped where it did (sweep_until.h)
};

/// The Spearman rank correlation (rank_correlation.h) of every metric with every input.
struct MetricCorrelations {
  std::string metric;             ///< "quaternion.peak_TENS"
  std::vector<double> rho;        ///< one per spec parameter, in spec order (NaN: none)
  std::vector<std::size_t> ranking;  ///< parameter indices by decreasing |ρ| (NaN last)
  /// The metric's spread is below its resolution (kResolution): ρ would rank rounding noise,
  /// so every ρ is NaN.
  bool below_resolution = false;
};

/// A metric's resolution relative to the largest magnitude among its model's metrics of the
/// same unit (the scale the run computes it at): a planar case's max_OMZBE of 1e-18 deg/s
/// beside pitch rates of 100 deg/s is rounding. Roundoff over a run of ~10^5 steps is
/// ~1e-16·√10^5 ≈ 3e-14 relative; 1e-9 leaves four decades of margin and is still far below
/// any dispersion worth ranking.
inline constexpr double kResolution = 1e-9;

/// One summarized metric of one model.
struct MetricStatistics {
  std::string name;   ///< "quaternion.peak_TENS"
  std::string unit;   ///< "lbf"
  MetricSummary summary;  ///< in case units
};

/// Every column of `table` summarized, in its order.
std::vector<MetricStatistics> SummarizeMetrics(const SweepTable& table);
/// ρ of every column of `table` with every input.
std::vector<MetricCorrelations> RankCorrelations(const SweepTable& table);
/// samples.csv of `table`.
void WriteSamplesCsv(std::ostream& out, const SweepTable& table);
/// summary.json and summary.txt of `table` (no sensitivities, no divergence counts).
void WriteSummaryJson(std::ostream& out, const SweepTable& table, const SweepHeader& header);
void WriteSummaryText(std::ostream& out, const SweepTable& table, const SweepHeader& header);

/// Everything the outputs describe.
struct SweepOutcome {
  const io::SweepSpec* spec = nullptr;
  const PreparedSweep* prepared = nullptr;
  SweepModel model = SweepModel::kQuaternion;
  const std::vector<SampleResult>* results = nullptr;
  /// With `--sensitivities`: the exact derivatives at the base case (sensitivity.h).
  const Sensitivities* sensitivities = nullptr;
  /// With `--sensitivities all-samples`: the derivatives at every sample and the linearized
  /// importance ranking (sample_sensitivities.h).
  const SampleSensitivities* sample_sensitivities = nullptr;
  /// With `--until`: why the sweep stopped after results->size() samples (sweep_until.h).
  std::string stopped;
};

/// "quaternion", "legacy" or "both".
std::string ModelName(SweepModel model);

/// Every metric of every model run, in samples.csv's order: "quaternion.", "legacy." (with
/// the freeze metrics), and with kBoth "compare." (divergence_metrics.h). A circular metric
/// (ψ, φ) is unwrapped: each value v becomes c + remainder(v − c, 360°), c the base case's
/// own value of it (circular_reference.h), so that samples on both sides of ±180° are one
/// cluster around the base and each sample's value depends on that sample alone (a part of a
/// sweep reports the whole's values bit for bit). A sample whose run failed is censored in
/// that model's metrics (peak_TENS at the tension a table overrun passed; the rest unbounded).
std::vector<MetricColumn> MetricColumns(const SweepOutcome& outcome);

/// The table of a pair-case sweep's outcome: inputs, MetricColumns, failures.
SweepTable TableOf(const SweepOutcome& outcome);

/// Every metric of every model run, in samples.csv's order.
std::vector<MetricStatistics> SummarizeMetrics(const SweepOutcome& outcome);

/// ρ of every metric with every input.
std::vector<MetricCorrelations> RankCorrelations(const SweepOutcome& outcome);

/// Unwraps angles [deg] about `reference_deg` as MetricColumns does (NaN kept; a NaN
/// reference is 0).
void UnwrapAngles(std::vector<double>* degrees, double reference_deg);

/// Writes samples.csv.
void WriteSamplesCsv(std::ostream& out, const SweepOutcome& outcome);

/// Writes summary.json.
void WriteSummaryJson(std::ostream& out, const SweepOutcome& outcome);

/// Writes summary.txt.
void WriteSummaryText(std::ostream& out, const SweepOutcome& outcome);

}  // namespace drogue::core::sweep
