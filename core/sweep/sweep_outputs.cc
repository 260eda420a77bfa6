#include "core/sweep/sweep_outputs.h"

#include <sstream>
#include <vector>

#include "core/sweep/envelopes.h"

namespace drogue::core::sweep {

SweepRunOptions SweepRunOptionsFor(const PreparedSweep& prepared, SweepModel model, int threads,
                                   bool envelopes) {
  SweepRunOptions run;
  run.model = model;
  run.threads = threads;
  if (envelopes) {
    run.envelope_columns = DefaultEnvelopeColumns();
    run.envelope_grid = GridOf(prepared.base);
  }
  return run;
}

Sensitivities SpecSensitivities(const io::SweepSpec& spec, const PreparedSweep& prepared) {
  return CalcSensitivities(prepared.base,
                           spec.sensitivities.empty() ? SensitivityKeys() : spec.sensitivities);
}

SweepTexts RenderSweepOutputs(const SweepOutcome& outcome, const SweepRunOptions& run) {
  SweepTexts t;
  std::ostringstream csv, json, txt;
  WriteSamplesCsv(csv, outcome);
  WriteSummaryJson(json, outcome);
  WriteSummaryText(txt, outcome);
  t.samples_csv = csv.str();
  t.summary_json = json.str();
  t.summary_txt = txt.str();
  if (!run.envelope_columns.empty()) {
    std::vector<const EnvelopeTrace*> traces;
    for (const SampleResult& r : *outcome.results) traces.push_back(&r.envelope);
    std::ostringstream env;
    WriteEnvelopesCsv(env, CalcEnvelopes(run.envelope_grid, run.envelope_columns, traces),
                      outcome.prepared->base.units);
    t.envelopes_csv = env.str();
  }
  return t;
}

}  // namespace drogue::core::sweep
