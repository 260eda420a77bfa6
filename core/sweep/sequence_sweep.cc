#include "core/sweep/sequence_sweep.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <sstream>

#include "core/models/error.h"
#include "core/sequence/sequence_validation.h"
#include "core/sweep/sweep_memory.h"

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
std::vector<OpeningDragArea> OpeningsOf(const mb::SequenceCase& base, units::UnitSystem units) {
  std::vector<OpeningDragArea> openings;
  for (const mb::Event& e : base.events) {
    for (const mb::Action& a : e.actions) {
      if (a.kind != mb::Action::Kind::kSetDragArea) continue;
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
    const std::string body = "bodies." + n.name;
    for (std::size_t k = 0; k + 1 < n.aero.canopy.stages.size(); ++k) {
      openings.push_back({SequenceOverlayTarget::Resolve(body + ".reefing" + std::to_string(k + 1) + ".drag_area", base, units),
                          SequenceOverlayTarget::Resolve(body + ".drag_area", base, units), true});
    }
  };
  for (const mb::Node& n : base.initial.nodes) add_stages(n);
  for (const mb::Event& e : base.events) {
    for (const mb::Action& a : e.actions) {
      if (a.kind == mb::Action::Kind::kAddNode) add_stages(a.node);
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
  mb::SequenceCase& sequence = prepared.base.sequence;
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
      mb::ValidateSequence(sequence);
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
  if (!spec.sensitivities.empty()) {
    throw InputError(Prefix(spec) + "sweep.sensitivities: the exact derivatives are for a 1974 pair "
                     "case (the base is a sequence case)");
  }
  prepared.design = DesignSamples(spec);
  prepared.metrics = SequenceMetricSet(sequence);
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

mb::SequenceCase SampleSequence(const PreparedSequenceSweep& prepared, std::int64_t index) {
  std::vector<double> values(prepared.targets.size());
  for (std::size_t p = 0; p < values.size(); ++p) values[p] = prepared.design.value(index, p);
  mb::SequenceCase sample = ApplySequenceTargets(prepared.base.sequence, prepared.targets, values);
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

SequenceSampleResult RunSequenceSample(const PreparedSequenceSweep& prepared, std::int64_t index,
                                       const SequenceSweepOptions& options) {
  SequenceSampleResult result;
  mb::SequenceCase sequence;
  try {
    sequence = SampleSequence(prepared, index);
  } catch (const InputError& e) {
    result.ok = false;
    result.error = std::string("rejected: ") + e.what();
    return result;
  }
  try {
    SequenceMetricsAccumulator acc(prepared.metrics);
    const mb::SequenceResult r =
        mb::RunSequence(sequence, options.run, [&](const mb::SequenceRow& row) { acc.Observe(row); });
    if (r.end == mb::SequenceEnd::kError) {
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
  CheckSweepMemory(total,
                   sizeof(SequenceSampleResult) + prepared.metrics.metrics().size() * sizeof(double),
                   "run fewer samples");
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

SweepTexts RenderSequenceSweepOutputs(const io::SweepSpec& spec,
                                      const PreparedSequenceSweep& prepared,
                                      const std::vector<SequenceSampleResult>& results) {
  const SweepTable table = SequenceTableOf(spec, prepared, results);
  const SweepHeader header{prepared.base.sequence.title, UnitsName(prepared.base.units), kSequenceModel};
  std::ostringstream csv, json, txt;
  WriteSamplesCsv(csv, table);
  WriteSummaryJson(json, table, header);
  WriteSummaryText(txt, table, header);
  SweepTexts texts;
  texts.samples_csv = csv.str();
  texts.summary_json = json.str();
  texts.summary_txt = txt.str();
  return texts;
}

}  // namespace drogue::core::sweep
