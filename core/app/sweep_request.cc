#include "core/app/sweep_request.h"

#include <optional>

#include "core/app/sequence_case_run.h"
#include "core/io/toml_sequence.h"
#include "core/models/error.h"
#include "core/sweep/kept_trajectories.h"
#include "core/sweep/sample_pool.h"
#include "core/sweep/sequence_kept_trajectories.h"
#include "core/sweep/sequence_sensitivity.h"
#include "core/sweep/sweep_report.h"

using drogue::core::models::InputError;

namespace drogue::core::app {

sweep::SweepModel SweepModelOf(const std::string& name, OptionStyle style) {
  for (sweep::SweepModel m :
       {sweep::SweepModel::kQuaternion, sweep::SweepModel::kLegacy, sweep::SweepModel::kBoth}) {
    if (sweep::ModelName(m) == name) return m;
  }
  // Each front end's own quoting, as its messages have always had it.
  const std::string shown = style == OptionStyle::kPython ? "'" + name + "'" : name;
  throw InputError(OptionLabel("model", style) + " " + shown + ": expected quaternion, legacy or both");
}

void CheckSweepRequest(const SweepRequest& request, OptionStyle style) {
  SweepModelOf(request.model, style);
  sweep::CheckThreadCount(request.threads, OptionLabel("threads", style));
  if (request.keep < 0) {
    throw InputError(OptionLabel("keep", style) + " " + std::to_string(request.keep) +
                     ": must not be negative");
  }
  if (request.sensitivities_all_samples && request.model == "legacy") {
    throw InputError(OptionLabel("sensitivities", style) + " all-samples: the exact derivatives "
                     "are the quaternion run's; " + OptionLabel("model", style) + " legacy runs none");
  }
}

bool IsSequenceSweep(const io::SweepSpec& spec) {
  try {
    return io::IsSequenceCaseFile(spec.base_case_path);
  } catch (const InputError&) {
    return false;
  }
}

void RefusePairSweepOptions(const SweepRequest& request, const std::string& base_case_path,
                            OptionStyle style) {
  const std::string pair = " (the base " + base_case_path + " is a pair case)";
  if (request.added_mass_terms != "listing") {
    throw InputError(OptionLabel("added_mass_terms", style) + " '" + request.added_mass_terms +
                     "': for a sequence sweep's canopies; a pair sweep runs the listing's terms" +
                     pair);
  }
  if (request.resolve_risers) {
    throw InputError(OptionLabel("resolve_risers", style) +
                     ": for a sequence sweep's risers; a pair case has none" + pair);
  }
}

SequenceSweepPlan PrepareSequenceSweepRequest(const io::SweepSpec& spec,
                                              const SweepRequest& request, OptionStyle style) {
  if (request.model != "quaternion") {
    throw InputError(OptionLabel("model", style) + " " + request.model +
                     ": a sequence case runs the multibody (quaternion) formulation only (the "
                     "base " + spec.base_case_path + " is a sequence case)");
  }
  if (request.sensitivities_all_samples) {
    throw InputError(OptionLabel("sensitivities", style) + " all-samples: a sequence spec's "
                     "sensitivities are central differences at the base case only (the base " +
                     spec.base_case_path + " is a sequence case)");
  }
  SequenceSweepPlan plan;
  plan.prepared = sweep::PrepareSequenceSweep(spec);
  // Every sample is the base overlaid, so its canopies carry the option too.
  ApplyAddedMassTerms(spec.base_case_path, request.added_mass_terms, style,
                      &plan.prepared.base.sequence);
  sweep::CheckKeptIndices(request.keep_index, plan.prepared.design.samples);
  plan.run = sweep::SequenceSweepOptionsFor(plan.prepared, request.threads, request.envelopes);
  plan.run.run.limits = request.limits;
  plan.run.run.reduce_risers = !request.resolve_risers;
  return plan;
}

sweep::SweepTexts RenderSequenceSweepRequest(const io::SweepSpec& spec,
                                             const SequenceSweepPlan& plan,
                                             const std::vector<sweep::SequenceSampleResult>& results,
                                             const SweepRequest& request) {
  std::optional<sweep::SequenceSensitivities> s;
  if (request.sensitivities) s = sweep::CalcSequenceSensitivities(plan.prepared, plan.run.run);
  sweep::SequenceSweepOutcome o;
  o.spec = &spec;
  o.prepared = &plan.prepared;
  o.results = &results;
  o.run = &plan.run;
  o.sensitivities = s ? &*s : nullptr;
  return sweep::RenderSequenceSweepOutputs(o);
}

std::vector<std::string> KeepSequenceTrajectories(
    const SequenceSweepPlan& plan, const std::vector<sweep::SequenceSampleResult>& results,
    const SweepRequest& request, const std::string& dir) {
  const std::vector<std::int64_t> kept =
      sweep::SelectKeptSequenceSamples(plan.prepared, results, request.keep, request.keep_index);
  if (kept.empty()) return {};
  return sweep::WriteKeptSequenceTrajectories(plan.prepared, plan.run, kept, dir);
}

}  // namespace drogue::core::app
