#include "core/sweep/sequence_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/io/case_fields.h"
#include "core/models/error.h"
#include "core/sequence/sequence_validation.h"
#include "core/sweep/sequence_sensitivity.h"
#include "core/sweep/sweep_memory.h"

using drogue::core::models::InputError;
namespace units = drogue::core::models::units;

namespace drogue::core::sweep {
namespace {

namespace mb = multibody;

std::string Prefix(const io::SweepSpec& spec) {
  return spec.source.empty() ? std::string() : spec.source + ": ";
}

std::string UnitsName(units::UnitSystem u) {
  return u == units::UnitSystem::kMetric ? "metric" : "english";
}

/// The name of a sequence sweep's model in the outputs (summary "model:", column prefix).
constexpr const char* kSequenceModel = "sequence";

/// The set_drag_area actions of `base` that open their body (see PreparedSequenceSweep), as
/// the overlay's keys: an event with several such actions has no events.NAME.drag_area key
/// and no sweep can move it.
std::vector<OpeningDragArea> OpeningsOf(const sequence::SequenceCase& base, units::UnitSystem units) {
  std::vector<OpeningDragArea> openings;
  for (const sequence::Event& e : base.events) {
    for (const sequence::Action& a : e.actions) {
      if (a.kind != sequence::Action::Kind::kSetDragArea) continue;
      try {
        OpeningDragArea o{SequenceOverlayTarget::Resolve("bodies." + a.name + ".drag_area", base, units),
                          SequenceOverlayTarget::Resolve("events." + e.name + ".drag_area", base, units)};
        if (o.start.BaseValue(base) <= o.opened.BaseValue(base)) openings.push_back(std::move(o));
      } catch (const InputError&) {  // no such key for this body or event
      }
    }
  }
  // Each canopy's reefed stages, initial or added, against its full-open stage.
  const auto add_stages = [&](const mb::Node& n) {
    if (n.aero.kind != mb::NodeAero::Kind::kDragArea) return;
    // A 1974-law canopy's stages follow its items, whose order the overlay checks as the case
    // reader does (SPR non-decreasing: BuildStages1974); it has no reefingK keys.
    if (n.aero.canopy.law == mb::CanopyInflation::Law::k1974) return;
    const std::string body = "bodies." + n.name;
    for (std::size_t k = 0; k + 1 < n.aero.canopy.stages.size(); ++k) {
      openings.push_back({SequenceOverlayTarget::Resolve(body + ".reefing" + std::to_string(k + 1) + ".drag_area", base, units),
                          SequenceOverlayTarget::Resolve(body + ".drag_area", base, units), true});
    }
  };
  for (const mb::Node& n : base.initial.nodes) add_stages(n);
  for (const sequence::Event& e : base.events) {
    for (const sequence::Action& a : e.actions) {
      if (a.kind == sequence::Action::Kind::kAddNode) add_stages(a.node);
    }
  }
  return openings;
}

std::string Show(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

PreparedSequenceSweep PrepareSequenceSweep(const io::SweepSpec& spec,
                                           const io::SequenceCaseFile& base) {
  PreparedSequenceSweep prepared;
  prepared.base = base;
  sequence::SequenceCase& sequence = prepared.base.sequence;
  for (const io::SweepSetting& s : spec.settings) {
    try {
      SequenceOverlayTarget::Resolve(s.key, sequence, base.units).Apply(sequence, s.value);
    } catch (const InputError& e) {
      throw InputError(Prefix(spec) + "sweep.set: " + e.what());
    }
  }
  if (!spec.settings.empty()) {
    // Each value passed its own checks; together they may still break a relation of the
    // case (a riser's beads without mass, …): the base must stay a case that can run.
    try {
      sequence::ValidateSequence(sequence);
    } catch (const InputError& e) {
      throw InputError(Prefix(spec) + "sweep.set: the base case with these values is not a valid case: " +
                       e.what());
    }
  }
  for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
    try {
      prepared.targets.push_back(SequenceOverlayTarget::Resolve(spec.parameters[p].key, sequence, base.units));
    } catch (const InputError& e) {
      throw InputError(Prefix(spec) + "sweep.parameters[" + std::to_string(p + 1) + "].key: " +
                       e.what());
    }
  }
  for (std::size_t k = 0; k < spec.sensitivities.size(); ++k) {
    try {
      prepared.sensitivity_targets.push_back(
          SequenceOverlayTarget::Resolve(spec.sensitivities[k], sequence, base.units));
    } catch (const InputError& e) {
      throw InputError(Prefix(spec) + "sweep.sensitivities[" + std::to_string(k + 1) + "]: " + e.what());
    }
  }
  if (spec.sensitivities.empty()) prepared.sensitivity_targets = prepared.targets;
  prepared.design = DesignSamples(spec);
  prepared.metrics = SequenceMetricSet(sequence);
  prepared.envelopes = SequenceEnvelopeSet(prepared.metrics);
  prepared.openings = OpeningsOf(sequence, base.units);
  return prepared;
}

PreparedSequenceSweep PrepareSequenceSweep(const io::SweepSpec& spec) {
  io::SequenceCaseFile base;
  try {
    base = io::ReadSequenceFile(spec.base_case_path);
  } catch (const InputError& e) {
    throw InputError(Prefix(spec) + "sweep.base: " + e.what());
  }
  return PrepareSequenceSweep(spec, base);
}

sequence::SequenceCase SampleSequence(const PreparedSequenceSweep& prepared, std::int64_t index) {
  std::vector<double> values(prepared.targets.size());
  for (std::size_t p = 0; p < values.size(); ++p) values[p] = prepared.design.value(index, p);
  sequence::SequenceCase sample = ApplySequenceTargets(prepared.base.sequence, prepared.targets, values);
  for (const OpeningDragArea& o : prepared.openings) {
    const double start = o.start.BaseValue(sample), opened = o.opened.BaseValue(sample);
    if (start > opened) {
      throw InputError(o.start.key() + " = " + Show(start) + " exceeds " + o.opened.key() + " = " +
                       Show(opened) + (o.canopy_stage
                                           ? ", the canopy's full-open drag area (a case file refuses a "
                                             "reefed stage above it)"
                                           : ", the area its disreef opens it to (a case file refuses a "
                                             "reefed_drag_area above the drag_area)"));
    }
  }
  return sample;
}

SequenceSweepOptions SequenceSweepOptionsFor(const PreparedSequenceSweep& prepared, int threads,
                                             bool envelopes) {
  SequenceSweepOptions o;
  o.threads = threads;
  o.envelopes = envelopes;
  if (envelopes) o.envelope_grid = SequenceGridOf(prepared.base.sequence);
  return o;
}

SequenceSampleResult RunSequenceSample(const PreparedSequenceSweep& prepared, std::int64_t index,
                                       const SequenceSweepOptions& options) {
  SequenceSampleResult result;
  sequence::SequenceCase sequence;
  try {
    sequence = SampleSequence(prepared, index);
  } catch (const InputError& e) {
    result.ok = false;
    result.error = std::string("rejected: ") + e.what();
    return result;
  }
  try {
    SequenceMetricsAccumulator acc(prepared.metrics);
    if (options.envelopes) {
      result.envelope = EnvelopeTrace(options.envelope_grid, prepared.envelopes.ColumnIds());
    }
    const sequence::SequenceResult r = sequence::RunSequence(sequence, options.run, [&](const sequence::SequenceRow& row) {
      acc.Observe(row);
      if (options.envelopes) result.envelope.ObserveValues(row.t_s, prepared.envelopes.ValuesOf(row));
    });
    if (r.end == sequence::SequenceEnd::kError) {
      result.ok = false;
      result.error = "sequence: " + r.error;
    } else {
      acc.Finish(r);
      result.metrics = acc.values();
    }
  } catch (const std::exception& e) {  // InputError: the sample's case fails validation
    result.ok = false;
    result.error = std::string("sequence: ") + e.what();
  }
  return result;
}

std::vector<SequenceSampleResult> RunSequenceSweep(const PreparedSequenceSweep& prepared,
                                                   const SequenceSweepOptions& options,
                                                   std::int64_t first) {
  const std::int64_t total = prepared.design.samples - std::clamp<std::int64_t>(first, 0, prepared.design.samples);
  const std::size_t trace = options.envelopes
      ? options.envelope_grid.points * prepared.envelopes.columns().size() * sizeof(double) : 0;
  CheckSweepMemory(total,
                   sizeof(SequenceSampleResult) + prepared.metrics.metrics().size() * sizeof(double) + trace,
                   options.envelopes ? "run fewer samples, or --no-envelopes" : "run fewer samples");
  std::vector<SequenceSampleResult> results(static_cast<std::size_t>(total));
  const PoolOutcome ran = RunOnPool(
      total, options.threads,
      [&](std::int64_t i) {
        results[static_cast<std::size_t>(i)] = RunSequenceSample(prepared, first + i, options);
      },
      options.progress, options.pool);
  results.resize(static_cast<std::size_t>(ran.done));
  return results;
}

SweepTable SequenceTableOf(const io::SweepSpec& spec, const PreparedSequenceSweep& prepared,
                           const std::vector<SequenceSampleResult>& results) {
  SweepTable t;
  t.spec = &spec;
  const units::UnitSystem system = prepared.base.units;
  const auto n = static_cast<std::int64_t>(results.size());
  t.inputs.resize(prepared.targets.size());
  for (std::size_t p = 0; p < prepared.targets.size(); ++p) {
    const double base = prepared.targets[p].BaseValue(prepared.base.sequence);
    for (std::int64_t i = 0; i < n; ++i) {
      const double v = prepared.design.value(i, p);
      t.inputs[p].push_back(std::isnan(v) ? base : v);
    }
  }
  const std::vector<SequenceMetricInfo>& metrics = prepared.metrics.metrics();
  for (std::size_t m = 0; m < metrics.size(); ++m) {
    MetricColumn col{std::string(kSequenceModel) + "." + metrics[m].name,
                     std::string(units::UnitSymbol(metrics[m].dimension, system)), {}};
    col.values.reserve(results.size());
    for (const SequenceSampleResult& r : results) {
      col.values.push_back(r.metrics ? units::FromSi((*r.metrics)[m], metrics[m].dimension, system)
                                     : std::nan(""));
    }
    t.columns.push_back(std::move(col));
  }
  for (const SequenceSampleResult& r : results) {
    t.ok.push_back(r.ok);
    t.errors.push_back(r.error);
  }
  return t;
}

namespace {

/// summary.txt's section of the sequence sensitivities.
void WriteSequenceSensitivityText(std::ostream& out, const PreparedSequenceSweep& p,
                                  const SequenceSensitivities& s) {
  const units::UnitSystem system = p.base.units;
  out << "\nSensitivities at the base case by CENTRAL DIFFERENCES of perturbed runs (not exact "
         "derivatives: a sequence runs adaptive DP5(4) with located events, which has no Jet "
         "path); h = " << io::FormatNumber(kSequenceRelativeStep) << " x |base value|; "
         "\"FLAGGED\": the estimates at h and 2h differ by more than "
      << io::FormatNumber(100 * kSequenceStepAgreement) << " % (not smooth over the step):\n";
  char line[320];
  std::snprintf(line, sizeof line, "%-34s %12s %-6s  %-42s %14s %14s\n", "metric", "value", "unit",
                "parameter (value)", "d/dp (h)", "d/dp (2h)");
  out << line;
  for (const SequenceMetricSensitivity& m : s.metrics) {
    const SequenceMetricInfo& info = p.metrics.metrics()[m.metric];
    const std::string unit(units::UnitSymbol(info.dimension, system));
    for (std::size_t i = 0; i < s.keys.size(); ++i) {
      const std::string param = s.keys[i] + " (" + io::FormatNumber(s.base_values[i]) + ")";
      std::snprintf(line, sizeof line, "%-34s %12.6g %-6s  %-42s %14.7g %14.7g%s\n",
                    i == 0 ? info.name.c_str() : "", units::FromSi(m.value, info.dimension, system),
                    unit.c_str(), param.c_str(), units::FromSi(m.at_h[i], info.dimension, system),
                    units::FromSi(m.at_2h[i], info.dimension, system),
                    m.flagged[i] ? "  FLAGGED" : "");
      out << line;
    }
  }
  for (const std::string& f : s.failures) {
    if (!f.empty()) out << "  no derivative: " << f << "\n";
  }
}

/// summary.json's "sensitivities" of a sequence sweep, added to the rendered document.
std::string WithSequenceSensitivityJson(const std::string& json, const PreparedSequenceSweep& p,
                                        const SequenceSensitivities& s) {
  using Json = nlohmann::ordered_json;
  Json j = Json::parse(json);
  const units::UnitSystem system = p.base.units;
  const auto number = [](double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); };
  Json js;
  js["method"] = "central differences of perturbed runs (not exact derivatives)";
  js["relative_step"] = kSequenceRelativeStep;
  js["agreement"] = kSequenceStepAgreement;
  js["keys"] = s.keys;
  js["base_values"] = s.base_values;
  js["steps"] = s.steps;
  Json failures = Json::array();
  for (const std::string& f : s.failures) failures.push_back(f.empty() ? Json(nullptr) : Json(f));
  js["failures"] = failures;
  Json metrics = Json::object();
  for (const SequenceMetricSensitivity& m : s.metrics) {
    const SequenceMetricInfo& info = p.metrics.metrics()[m.metric];
    Json e;
    e["value"] = number(units::FromSi(m.value, info.dimension, system));
    e["unit"] = std::string(units::UnitSymbol(info.dimension, system));
    Json h = Json::array(), h2 = Json::array(), flagged = Json::array();
    for (std::size_t i = 0; i < s.keys.size(); ++i) {
      h.push_back(number(units::FromSi(m.at_h[i], info.dimension, system)));
      h2.push_back(number(units::FromSi(m.at_2h[i], info.dimension, system)));
      flagged.push_back(static_cast<bool>(m.flagged[i]));
    }
    e["d_at_h"] = h;
    e["d_at_2h"] = h2;
    e["flagged"] = flagged;
    metrics["sequence." + info.name] = e;
  }
  js["metrics"] = metrics;
  j["sensitivities"] = js;
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace

SweepTexts RenderSequenceSweepOutputs(const SequenceSweepOutcome& o) {
  const io::SweepSpec& spec = *o.spec;
  const PreparedSequenceSweep& prepared = *o.prepared;
  const std::vector<SequenceSampleResult>& results = *o.results;
  const SweepTable table = SequenceTableOf(spec, prepared, results);
  const SweepHeader header{prepared.base.sequence.title, UnitsName(prepared.base.units), kSequenceModel};
  std::ostringstream csv, json, txt;
  WriteSamplesCsv(csv, table);
  WriteSummaryJson(json, table, header);
  WriteSummaryText(txt, table, header);
  SweepTexts texts;
  texts.samples_csv = csv.str();
  texts.summary_json = json.str();
  if (o.sensitivities != nullptr) {
    WriteSequenceSensitivityText(txt, prepared, *o.sensitivities);
    texts.summary_json = WithSequenceSensitivityJson(texts.summary_json, prepared, *o.sensitivities);
  }
  texts.summary_txt = txt.str();
  if (o.run != nullptr && o.run->envelopes) {
    std::vector<const EnvelopeTrace*> traces;
    for (const SequenceSampleResult& r : results) traces.push_back(&r.envelope);
    const Envelopes e = CalcEnvelopes(o.run->envelope_grid, prepared.envelopes.ColumnIds(), traces);
    std::ostringstream env;
    WriteEnvelopesCsv(env, e, prepared.envelopes.columns(), prepared.base.units);
    texts.envelopes_csv = env.str();
  }
  return texts;
}

SweepTexts RenderSequenceSweepOutputs(const io::SweepSpec& spec,
                                      const PreparedSequenceSweep& prepared,
                                      const std::vector<SequenceSampleResult>& results) {
  SequenceSweepOutcome o;
  o.spec = &spec;
  o.prepared = &prepared;
  o.results = &results;
  return RenderSequenceSweepOutputs(o);
}

}  // namespace drogue::core::sweep
