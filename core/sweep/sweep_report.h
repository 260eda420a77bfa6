#pragma once
/// @file
/// The outputs of a sweep, in the base case's units (angles in degrees):
/// - samples.csv: one row per sample — index, status (ok | failed), the inputs (the base's
///   value where a one-at-a-time sample leaves a parameter there), every metric of each
///   model run ("quaternion.peak_TENS", "legacy.TNINY" …; empty where undefined), error;
/// - summary.json and summary.txt: per metric count, mean, σ, min, max and the percentiles
///   of statistics.h (type 7), over the samples whose model ran to its end, and the failures.

#include <ostream>
#include <string>
#include <vector>

#include "core/io/sweep_spec.h"
#include "core/sweep/sensitivity.h"
#include "core/sweep/statistics.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"

namespace drogue::core::sweep {

/// One metric of one model over every sample, in case units (NaN where a sample does not
/// have it: it failed, or the metric is undefined for it).
struct MetricColumn {
  std::string name;  ///< "quaternion.peak_TENS", "compare.div_tension"
  std::string unit;  ///< "lbf"
  std::vector<double> values;  ///< one per sample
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
};

/// The header of summary.json and summary.txt.
struct SweepHeader {
  std::string title;  ///< the base case's
  std::string units;  ///< "english" | "metric"
  std::string model;  ///< "quaternion", "legacy", "both", "sequence"
};

/// The Spearman rank correlation (rank_correlation.h) of every metric with every input.
struct MetricCorrelations {
  std::string metric;             ///< "quaternion.peak_TENS"
  std::vector<double> rho;        ///< one per spec parameter, in spec order (NaN: none)
  std::vector<std::size_t> ranking;  ///< parameter indices by decreasing |ρ| (NaN last)
};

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
};

/// "quaternion", "legacy" or "both".
std::string ModelName(SweepModel model);

/// Every metric of every model run, in samples.csv's order: "quaternion.", "legacy." (with
/// the freeze metrics), and with kBoth "compare." (divergence_metrics.h). A circular metric
/// (ψ, φ) is unwrapped: each value v becomes μ + remainder(v − μ, 360°), μ the circular mean
/// of the samples (atan2 of the mean sine and cosine), so that samples on both sides of ±180°
/// are one cluster; its statistics are then those of a spread under 180°.
std::vector<MetricColumn> MetricColumns(const SweepOutcome& outcome);

/// The table of a pair-case sweep's outcome: inputs, MetricColumns, failures.
SweepTable TableOf(const SweepOutcome& outcome);

/// Every metric of every model run, in samples.csv's order.
std::vector<MetricStatistics> SummarizeMetrics(const SweepOutcome& outcome);

/// ρ of every metric with every input.
std::vector<MetricCorrelations> RankCorrelations(const SweepOutcome& outcome);

/// Unwraps angles [deg] about their circular mean as MetricColumns does (NaN kept).
void UnwrapAngles(std::vector<double>* degrees);

/// Writes samples.csv.
void WriteSamplesCsv(std::ostream& out, const SweepOutcome& outcome);

/// Writes summary.json.
void WriteSummaryJson(std::ostream& out, const SweepOutcome& outcome);

/// Writes summary.txt.
void WriteSummaryText(std::ostream& out, const SweepOutcome& outcome);

}  // namespace drogue::core::sweep
