#include "core/sweep/sweep_setup.h"

#include "core/io/read_case.h"
#include "core/io/toml_case.h"
#include "core/models/error.h"
#include "core/sweep/sensitivity.h"

using drogue::core::models::Case;
using drogue::core::models::InputError;

namespace drogue::core::sweep {
namespace {

std::string Prefix(const io::SweepSpec& spec) {
  return spec.source.empty() ? std::string() : spec.source + ": ";
}

}  // namespace

PreparedSweep PrepareSweep(const io::SweepSpec& spec, const Case& base) {
  PreparedSweep prepared;
  prepared.base = base;
  for (const io::SweepSetting& s : spec.settings) {
    try {
      CaseOverlayTarget::Resolve(s.key, prepared.base).Apply(prepared.base, s.value);
    } catch (const InputError& e) {
      throw InputError(Prefix(spec) + "sweep.set: " + e.what());
    }
  }
  if (!spec.settings.empty()) {
    // Each value passed its own checks; together they may still break a relation the case
    // readers check (TTT > TO, …): the base must stay a case a file could hold. Once per
    // sweep (~1 ms), by reading it back: every check of both readers. A sample gets the
    // per-value checks and the relations of core/io/case_relations.h (SampleCase).
    try {
      io::ParseTomlCase(io::WriteTomlCase(prepared.base).toml, "", "");
    } catch (const InputError& e) {
      throw InputError(Prefix(spec) + "sweep.set: the base case with these values is not a valid case: " +
                       e.what());
    }
  }
  for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
    try {
      prepared.targets.push_back(CaseOverlayTarget::Resolve(spec.parameters[p].key, prepared.base));
    } catch (const InputError& e) {
      throw InputError(Prefix(spec) + "sweep.parameters[" + std::to_string(p + 1) + "].key: " +
                       e.what());
    }
  }
  try {  // used after the samples (--sensitivities), checked before them
    CheckSensitivityKeys(spec.sensitivities, prepared.base);
  } catch (const InputError& e) {
    throw InputError(Prefix(spec) + "sweep." + e.what());
  }
  prepared.design = DesignSamples(spec);
  return prepared;
}

PreparedSweep PrepareSweep(const io::SweepSpec& spec) {
  Case base;
  try {
    base = io::ReadCase(spec.base_case_path);
  } catch (const InputError& e) {
    throw InputError(Prefix(spec) + "sweep.base: " + e.what());
  }
  return PrepareSweep(spec, base);
}

}  // namespace drogue::core::sweep
