#pragma once
/// @file
/// `drogue sweep` on a recovery-sequence case (issue 14): each sample's SequenceCase is a
/// copy of the immutable base with its inputs applied (sequence_overlay.h), run by
/// multibody::RunSequence (which builds its own phase models and state: nothing mutable is
/// shared, so any number run at once) on the sweep's pool (sample_pool.h), its rows reduced
/// to the metrics of sequence_metrics.h. A failing sample (a drawn value the case refuses, a
/// case the validation refuses, a run that fails part-way) is recorded, never stops the
/// sweep. The outputs are those of a pair-case sweep (sweep_report.h's SweepTable), with
/// the metrics named "sequence.<metric>" in the case file's units.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/io/sweep_spec.h"
#include "core/io/toml_sequence.h"
#include "core/sequence/sequence_runner.h"
#include "core/sweep/envelopes.h"
#include "core/sweep/sample_pool.h"
#include "core/sweep/sampling.h"
#include "core/sweep/sequence_envelopes.h"
#include "core/sweep/sequence_metrics.h"
#include "core/sweep/sequence_overlay.h"
#include "core/sweep/sweep_outputs.h"
#include "core/sweep/sweep_report.h"

namespace drogue::core::sweep {

/// A body's starting drag area and a set_drag_area that opens it in the base (a reefed
/// canopy and its disreef: the file's reefed_drag_area ≤ drag_area), or a canopy's reefed
/// stage and its full-open stage (canopy.reefing[K].drag_area ≤ drag_area).
struct OpeningDragArea {
  SequenceOverlayTarget start;   ///< bodies.NAME.drag_area | bodies.NAME.reefingK.drag_area
  SequenceOverlayTarget opened;  ///< events.EVENT.drag_area | bodies.NAME.drag_area
  bool canopy_stage = false;     ///< the second kind
};

/// The immutable inputs of a sequence sweep.
struct PreparedSequenceSweep {
  io::SequenceCaseFile base;                   ///< SI, the spec's [sweep.set] applied
  std::vector<SequenceOverlayTarget> targets;  ///< one per spec parameter, same order
  SampleDesign design;
  SequenceMetricSet metrics;                   ///< named from `base`
  /// Every set_drag_area of the base that opens its body (its area ≥ the body's start), and
  /// every canopy's reefed stage against its full-open one: each sample must keep it so
  /// (SampleSequence), as the case reader refuses a reefed drag area above the full one.
  std::vector<OpeningDragArea> openings;
  SequenceEnvelopeSet envelopes;  ///< the enveloped columns (sequence_envelopes.h)
  /// What --sensitivities differentiates by: the spec's sensitivities keys, or its
  /// parameters' when it names none (sequence_sensitivity.h).
  std::vector<SequenceOverlayTarget> sensitivity_targets;
};

/// Reads the base (a sequence case file), applies [sweep.set] (the result validated once:
/// ValidateSequence), resolves the parameters and designs the samples. Throws InputError
/// naming the spec entry ("sweep.parameters[2].key: links.x.stiffness: the base case has
/// no link \"x\"").
PreparedSequenceSweep PrepareSequenceSweep(const io::SweepSpec& spec);
/// As above, with the base given (tests, or a base read elsewhere).
PreparedSequenceSweep PrepareSequenceSweep(const io::SweepSpec& spec,
                                           const io::SequenceCaseFile& base);

/// Options of a sequence sweep.
struct SequenceSweepOptions {
  sequence::SequenceOptions run;  ///< every sample's (tolerances, work limits)
  int threads = 1;                 ///< worker threads (≥ 1)
  /// Called after each sample with (done, total), serialized; may be empty.
  std::function<void(std::int64_t, std::int64_t)> progress;
  /// A stop request (an interrupted sweep) and the notice of a short pool (sample_pool.h).
  PoolControl pool;
  /// Each sample keeps its envelope trace on this grid (SequenceSweepOptionsFor); false:
  /// metrics only (--no-envelopes).
  bool envelopes = false;
  EnvelopeGrid envelope_grid;
};

/// The options of `drogue sweep` of a sequence spec on `threads` threads: with `envelopes`
/// the base case's output grid (SequenceGridOf), without none.
SequenceSweepOptions SequenceSweepOptionsFor(const PreparedSequenceSweep& prepared, int threads,
                                             bool envelopes);

/// One sample's outcome.
struct SequenceSampleResult {
  bool ok = true;
  /// Why it failed: "rejected: KEY = VALUE: …" (a drawn value the case refuses) or
  /// "sequence: …" (the validation of the sample's case, or a run that failed part-way).
  std::string error;
  std::optional<SequenceMetricValues> metrics;  ///< when the run reached its end
  EnvelopeTrace envelope;  ///< with SequenceSweepOptions::envelopes (else empty)
};

/// The SequenceCase of sample `index` (InputError "KEY = VALUE: …" when a value is refused,
/// or naming both keys when the sample starts a body above the area its disreef opens it to).
sequence::SequenceCase SampleSequence(const PreparedSequenceSweep& prepared, std::int64_t index);

/// Runs one sample (never throws: failures are recorded in the result).
SequenceSampleResult RunSequenceSample(const PreparedSequenceSweep& prepared, std::int64_t index,
                                       const SequenceSweepOptions& options);

/// Runs samples first … design.samples − 1 on options.threads threads; result k is sample
/// first + k's, the same for any thread count (stopped by options.pool.stop: the first
/// results only).
std::vector<SequenceSampleResult> RunSequenceSweep(const PreparedSequenceSweep& prepared,
                                                   const SequenceSweepOptions& options,
                                                   std::int64_t first = 0);

/// The table the outputs write: inputs in case units (the base's value where a sample
/// leaves one there), a "sequence.<metric>" column per metric in case units.
SweepTable SequenceTableOf(const io::SweepSpec& spec, const PreparedSequenceSweep& prepared,
                           const std::vector<SequenceSampleResult>& results);

/// samples.csv, summary.json and summary.txt of a sequence sweep (no envelopes).
SweepTexts RenderSequenceSweepOutputs(const io::SweepSpec& spec,
                                      const PreparedSequenceSweep& prepared,
                                      const std::vector<SequenceSampleResult>& results);

struct SequenceSensitivities;  // sequence_sensitivity.h

/// What a sequence sweep's outputs are made of.
struct SequenceSweepOutcome {
  const io::SweepSpec* spec = nullptr;
  const PreparedSequenceSweep* prepared = nullptr;
  const std::vector<SequenceSampleResult>* results = nullptr;
  const SequenceSweepOptions* run = nullptr;  ///< the options the results ran with
  const SequenceSensitivities* sensitivities = nullptr;  ///< --sensitivities, or none
};

/// samples.csv, summary.json, summary.txt and, when run->envelopes, envelopes.csv (the bands
/// of sequence_envelopes.h's columns); with sensitivities, their section in summary.txt and
/// "sensitivities" in summary.json (said to be central differences).
SweepTexts RenderSequenceSweepOutputs(const SequenceSweepOutcome& outcome);

}  // namespace drogue::core::sweep
