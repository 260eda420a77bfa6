#include "core/sweep/sweep_runner.h"

#include <cmath>
#include <exception>
#include <new>
#include <string>

#include "core/compare/comparison.h"
#include "core/io/case_relations.h"
#include "core/models/case_models.h"
#include "core/models/error.h"
#include "core/sweep/sweep_memory.h"
#include "legacy_euler/simulation.h"

using drogue::core::models::Case;
using drogue::core::quaternion::FillsColumn;
using drogue::core::models::InputError;
using drogue::core::models::MakeInflationParams;
using drogue::core::output::OutputRow;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::RowColumns;
using drogue::core::quaternion::RunQuaternion;

namespace drogue::core::sweep {
namespace {

void Fail(SampleResult& r, const std::string& what) {
  r.ok = false;
  r.error += (r.error.empty() ? "" : "; ") + what;
}

/// The quaternion options of a sample: rows without the derivative's columns (no extra
/// derivative per row) unless an envelope reads one; the metrics read loads and attitude only.
QuaternionOptions RowOptions(const SweepRunOptions& options) {
  QuaternionOptions o = options.quaternion;
  o.row_columns = RowColumns::kStateAndLoads;
  for (const std::size_t column : options.envelope_columns) {
    if (!FillsColumn(o.row_columns, column)) o.row_columns = RowColumns::kAll;
  }
  return o;
}

}  // namespace

Case SampleCase(const Case& base, const std::vector<CaseOverlayTarget>& targets,
                const SampleDesign& design, std::int64_t index) {
  Case c = base;
  for (std::size_t p = 0; p < targets.size(); ++p) {
    const double v = design.value(index, p);
    if (!std::isnan(v)) targets[p].Apply(c, v);
  }
  // Each value passed its own checks; together they may break a relation that the case
  // readers check (TTT > TO, LS against DP, …), e.g. a TTT drawn below the base's TO. The
  // sample is then refused as a case file holding it would be, in the case's units.
  io::CheckRelationsOfSiCase(c);
  // The stages' relations (a reefed stage never ends smaller than it starts, reefing times
  // in order, …): the check both models build their inflation with, so a reefed area drawn
  // above the full one is a rejected sample, not a run that fails.
  if (c.decelerator) MakeInflationParams(c);
  return c;
}

SampleResult RunSample(const Case& base, const std::vector<CaseOverlayTarget>& targets,
                       const SampleDesign& design, std::int64_t index,
                       const SweepRunOptions& options) {
  SampleResult result;
  Case c;
  try {
    c = SampleCase(base, targets, design, index);
  } catch (const InputError& e) {
    Fail(result, std::string("rejected: ") + e.what());
    return result;
  }
  const bool envelopes = !options.envelope_columns.empty();
  try {
    if (envelopes) result.envelope = EnvelopeTrace(options.envelope_grid, options.envelope_columns);
  } catch (const std::bad_alloc&) {  // on a worker thread: recorded, never std::terminate
    Fail(result, "out of memory for the sample's envelope trace");
    return result;
  }
  if (RunsQuaternion(options.model)) {
    try {
      MetricsAccumulator acc;
      const quaternion::RunSummary s =
          RunQuaternion(c, RowOptions(options), [&](const OutputRow& row) {
            acc.Observe(row);
            if (envelopes) result.envelope.Observe(row);
          });
      if (s.reason == quaternion::EndReason::kError) {
        Fail(result, "quaternion: " + s.error);
        result.quaternion_failure = RunFailure{s.t_end, s.error_tension_exceeded};
      } else {
        result.quaternion = acc.values();
      }
    } catch (const std::exception& e) {  // InputError: a case the model cannot build
      Fail(result, std::string("quaternion: ") + e.what());
      result.quaternion_failure = RunFailure{};
    }
  }
  if (options.model == SweepModel::kBoth) {
    try {
      compare::ComparisonSettings settings;
      settings.legacy = options.legacy;
      settings.error_factor = 0;  // no reference-error reruns: the default tolerance is kept
      const compare::Comparison cmp = compare::RunComparison(c, settings);
      MetricsAccumulator acc;
      for (const OutputRow& row : cmp.legacy_rows) acc.Observe(row);
      acc.SetFreeze(static_cast<double>(cmp.legacy.windows.size()));
      if (cmp.legacy.reason == legacy_euler::EndReason::kError) {
        Fail(result, "legacy: " + cmp.legacy.error);
        result.legacy_failure = RunFailure{cmp.legacy.t_end, cmp.legacy.error_tension_exceeded};
      } else if (cmp.failed()) {
        result.legacy = acc.values();
        Fail(result, "compare: " + compare::FailedRunMessage(cmp));
      } else {
        result.legacy = acc.values();
        result.divergence = DivergenceMetricsOf(cmp);
      }
    } catch (const std::exception& e) {
      Fail(result, std::string("legacy: ") + e.what());
      result.legacy_failure = RunFailure{};
    }
  } else if (RunsLegacy(options.model)) {
    try {
      MetricsAccumulator acc;
      const bool trace = envelopes && !RunsQuaternion(options.model);
      const legacy_euler::RunSummary s =
          legacy_euler::RunLegacy(c, options.legacy, [&](const OutputRow& row) {
            acc.Observe(row);
            if (trace) result.envelope.Observe(row);
          });
      acc.SetFreeze(static_cast<double>(s.windows.size()));
      if (s.reason == legacy_euler::EndReason::kError) {
        Fail(result, "legacy: " + s.error);
        result.legacy_failure = RunFailure{s.t_end, s.error_tension_exceeded};
      } else {
        result.legacy = acc.values();
      }
    } catch (const std::exception& e) {
      Fail(result, std::string("legacy: ") + e.what());
      result.legacy_failure = RunFailure{};
    }
  }
  return result;
}

std::vector<SampleResult> RunSweep(const Case& base, const std::vector<CaseOverlayTarget>& targets,
                                   const SampleDesign& design, const SweepRunOptions& options) {
  return RunSweepRange(base, targets, design, 0, design.samples, options);
}

std::vector<SampleResult> RunSweepRange(const Case& base,
                                        const std::vector<CaseOverlayTarget>& targets,
                                        const SampleDesign& design, std::int64_t first,
                                        std::int64_t last, const SweepRunOptions& options) {
  if (!(0 <= first && first <= last && last <= design.samples)) {
    throw InputError("samples [" + std::to_string(first) + ", " + std::to_string(last) +
                     ") requested: the sweep has " + std::to_string(design.samples) +
                     " samples (indices 0 to " + std::to_string(design.samples - 1) + ")");
  }
  const std::int64_t total = last - first;
  const std::size_t trace_values = options.envelope_columns.empty()
                                       ? 0
                                       : options.envelope_grid.points * options.envelope_columns.size();
  CheckSweepMemory(total, sizeof(SampleResult) + trace_values * sizeof(double),
                   "run fewer samples, without envelopes (--no-envelopes: no per-sample time "
                   "series), or in parts (drogue.sweep_chunks)");
  std::vector<SampleResult> results(static_cast<std::size_t>(total));
  const PoolOutcome ran = RunOnPool(
      total, options.threads,
      [&](std::int64_t i) {
        results[static_cast<std::size_t>(i)] = RunSample(base, targets, design, first + i, options);
      },
      options.progress, options.pool);
  results.resize(static_cast<std::size_t>(ran.done));
  return results;
}

}  // namespace drogue::core::sweep
