#include "core/sweep/sweep_outputs.h"

#include <iomanip>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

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
  std::vector<std::string> keys = spec.sensitivities;
  if (keys.empty()) {
    for (const io::SweepParameter& p : spec.parameters) keys.push_back(p.key);
  }
  return CalcSensitivities(prepared.base, keys);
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

void MarkInterrupted(SweepTexts* texts, const Interruption& what) {
  texts->summary_txt = "INTERRUPTED by " + what.signal + " after " + std::to_string(what.completed) +
                       " of " + std::to_string(what.samples) +
                       " samples: these are the statistics of the samples that ran; the same "
                       "command with --resume runs the rest\n" + texts->summary_txt;
  // summary.json was written by nlohmann::ordered_json with indent 2 (sweep_report.cc):
  // read back and written the same way, only the new member differs.
  const nlohmann::ordered_json old = nlohmann::ordered_json::parse(texts->summary_json);
  nlohmann::ordered_json j;
  j["interrupted"] = {{"signal", what.signal}, {"completed", what.completed}, {"samples", what.samples}};
  for (auto it = old.begin(); it != old.end(); ++it) j[it.key()] = it.value();
  std::ostringstream out;
  out << std::setw(2) << j << '\n';
  texts->summary_json = out.str();
}

}  // namespace drogue::core::sweep
