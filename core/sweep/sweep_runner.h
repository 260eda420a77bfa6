#pragma once
/// @file
/// Runs every sample of a sweep in-process on a pool of std::threads (sample_pool.h). Each sample's Case is
/// a copy of the immutable base with its inputs applied (case_overlay.h); it is run through
/// the formulations' own entry points, RunQuaternion and RunLegacy, which build their model
/// and run state from the Case and share no mutable state, so any number run at once. A
/// worker takes the next index from an atomic counter and stores its result at that index:
/// results do not depend on the thread count or on which thread ran which sample.

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/models/case.h"
#include "core/quaternion/quaternion_simulation.h"
#include "core/sweep/case_overlay.h"
#include "core/sweep/divergence_metrics.h"
#include "core/sweep/envelopes.h"
#include "core/sweep/run_metrics.h"
#include "core/sweep/sample_pool.h"
#include "core/sweep/sampling.h"
#include "legacy_euler/subr.h"

namespace drogue::core::sweep {

/// Which formulations a sweep runs. kBoth runs the quaternion model as kQuaternion does and
/// the legacy through `drogue compare`'s comparison (its reference, and the legacy at DT1/2
/// when a divergence needs attributing): the legacy metrics are those of that comparison's
/// legacy run, the same run kLegacy makes.
enum class SweepModel { kQuaternion, kLegacy, kBoth };

/// Options of a sweep run.
struct SweepRunOptions {
  SweepModel model = SweepModel::kQuaternion;
  int threads = 1;                        ///< worker threads (≥ 1)
  quaternion::QuaternionOptions quaternion;           ///< as `drogue run --model quaternion`
  legacy_euler::LegacyOptions legacy;     ///< as `drogue run --model legacy`
  /// Output columns each sample keeps on `envelope_grid` (envelopes.h), from its quaternion
  /// run (its legacy run with kLegacy); empty: none kept.
  std::vector<std::size_t> envelope_columns;
  EnvelopeGrid envelope_grid;
  /// Called after each sample with (done, total), serialized (never two at once); may be
  /// empty. Runs on a worker thread.
  std::function<void(std::int64_t, std::int64_t)> progress;
  /// A stop request (an interrupted sweep) and the notice of a short pool (sample_pool.h).
  PoolControl pool;
};

/// A model run of a sample that failed (not a rejected sample): when, and what it bounds.
struct RunFailure {
  double t = std::numeric_limits<double>::quiet_NaN();  ///< [s] where it stopped (NaN: never ran)
  /// [N] the tension it had passed (RunError::tension_exceeded), NaN: no bound.
  double tension_exceeded = std::numeric_limits<double>::quiet_NaN();
};

/// One sample's outcome.
struct SampleResult {
  bool ok = true;
  /// Why it failed: "rejected: KEY = VALUE: …" (the case refused a drawn value),
  /// "quaternion: …" / "legacy: …" (a run failed part-way or could not be built).
  std::string error;
  std::optional<MetricValues> quaternion;  ///< when the quaternion model ran to its end
  std::optional<MetricValues> legacy;      ///< likewise the legacy model
  /// The quaternion or legacy run that failed (its metrics are then censored, statistics.h).
  std::optional<RunFailure> quaternion_failure, legacy_failure;
  /// With kBoth: the legacy run against the quaternion reference (divergence_metrics.h).
  std::optional<DivergenceValues> divergence;
  EnvelopeTrace envelope;  ///< with SweepRunOptions::envelope_columns (else empty)
};

/// Whether the model runs `model`.
inline bool RunsQuaternion(SweepModel m) { return m != SweepModel::kLegacy; }
inline bool RunsLegacy(SweepModel m) { return m != SweepModel::kQuaternion; }

/// The Case of sample `index`: `base` with every target set to its input (NaN: left at the
/// base). Throws InputError "KEY = VALUE: …" when a value is rejected, and the readers'
/// message ("TTT = 1 must be greater than TO = 2") when the values together break a relation
/// between fields (core/io/case_relations.h), or the inflation stages' (ValidateInflationParams:
/// "inflation: SPR[2] = …: a reefed stage must not end smaller than it starts").
models::Case SampleCase(const models::Case& base, const std::vector<CaseOverlayTarget>& targets,
                const SampleDesign& design, std::int64_t index);

/// Runs one sample (never throws: failures are recorded in the result).
SampleResult RunSample(const models::Case& base, const std::vector<CaseOverlayTarget>& targets,
                       const SampleDesign& design, std::int64_t index,
                       const SweepRunOptions& options);

/// Runs every sample of `design` on options.threads threads; result i is sample i's. When
/// options.pool.stop cuts the sweep short, the results are those of samples 0 … k − 1 only
/// (k < design.samples), each as it would be in the whole sweep.
std::vector<SampleResult> RunSweep(const models::Case& base, const std::vector<CaseOverlayTarget>& targets,
                                   const SampleDesign& design, const SweepRunOptions& options);

/// Runs samples first … last − 1 only (0 ≤ first ≤ last ≤ design.samples; InputError
/// otherwise); result k is sample first + k's, bit-identical to RunSweep's result first + k
/// (a sample depends only on the seed and its index). A chunk of a distributed sweep;
/// options.progress counts the chunk's samples. Stopped (options.pool.stop), the chunk's
/// first k results only.
std::vector<SampleResult> RunSweepRange(const models::Case& base,
                                        const std::vector<CaseOverlayTarget>& targets,
                                        const SampleDesign& design, std::int64_t first,
                                        std::int64_t last, const SweepRunOptions& options);

}  // namespace drogue::core::sweep
