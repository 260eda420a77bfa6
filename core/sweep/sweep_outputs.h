#pragma once
/// @file
/// The files of a sweep as text — samples.csv, summary.json, summary.txt and envelopes.csv —
/// made once for `drogue sweep` and the Python module (in-process or gathered from Dask
/// chunks), which write these same bytes; and the run options and sensitivities both use.

#include <cstdint>
#include <string>

#include "core/io/sweep_spec.h"
#include "core/sweep/sensitivity.h"
#include "core/sweep/sweep_report.h"
#include "core/sweep/sweep_runner.h"
#include "core/sweep/sweep_setup.h"

namespace drogue::core::sweep {

/// The run options of `drogue sweep --model M --threads N`: with `envelopes` the default
/// envelope columns (envelopes.h) on the base case's grid, without (--no-envelopes) none.
SweepRunOptions SweepRunOptionsFor(const PreparedSweep& prepared, SweepModel model, int threads,
                                   bool envelopes);

/// `--sensitivities`: the derivatives for the spec's sensitivities keys, or for every key it
/// disperses when it names none (each by Jet where it has a slot, else central only).
Sensitivities SpecSensitivities(const io::SweepSpec& spec, const PreparedSweep& prepared);

/// A sweep's outputs as text.
struct SweepTexts {
  std::string samples_csv, summary_json, summary_txt;
  std::string envelopes_csv;  ///< empty without envelopes (run.envelope_columns empty)
};

/// The outputs of `outcome`, whose results ran with `run` (its envelope grid and columns).
SweepTexts RenderSweepOutputs(const SweepOutcome& outcome, const SweepRunOptions& run);

/// Why a sweep's outputs hold only its first samples.
struct Interruption {
  std::string signal;          ///< "SIGINT", "SIGTERM"
  std::int64_t completed = 0;  ///< samples 0 … completed − 1 ran
  std::int64_t samples = 0;    ///< the spec's
};

/// Marks the outputs of an interrupted sweep: summary.txt opens with a line saying so and
/// how to resume, summary.json with "interrupted": {"signal", "completed", "samples"}.
void MarkInterrupted(SweepTexts* texts, const Interruption& what);

}  // namespace drogue::core::sweep
