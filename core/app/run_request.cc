#include "core/app/run_request.h"

#include <cmath>

#include "core/io/case_fields.h"
#include "core/models/decelerator_damping.h"
#include "core/models/error.h"

using drogue::core::models::AddedMassTermsFromName;
using drogue::core::models::ApparentMassRates;
using drogue::core::models::Case;
using drogue::core::models::DeceleratorDampingFromName;
using drogue::core::quaternion::EulerBranch;
using drogue::core::models::InputError;
using drogue::core::quaternion::QuaternionIntegrator;
using drogue::core::quaternion::QuaternionOptions;
using drogue::core::quaternion::RunQuaternion;

namespace drogue::core::app {

void CheckPairRunRequest(const PairRunRequest& r, OptionStyle style) {
  if (!r.model.empty()) RequireChoice(r.model, ModelChoices(), "model", style);
  RequireChoice(r.integrator, IntegratorChoices(), "integrator", style);
  RequirePositiveFinite(r.rtol, "rtol", style);
  RequirePositiveFinite(r.atol, "atol", style);
  if (r.dt1) RequirePositiveFinite(*r.dt1, "dt1", style);
  RequireChoice(r.apparent_mass_rates, MassRatesChoices(), "apparent_mass_rates", style);
  RequireChoice(r.euler, EulerChoices(), "euler", style);
  // The models' own readers of these names are their checks; the message names the option.
  try {
    DeceleratorDampingFromName(r.decelerator_damping);
  } catch (const InputError& e) {
    throw InputError(OptionLabel("decelerator_damping", style) + ": " + e.what());
  }
  try {
    AddedMassTermsFromName(r.added_mass_terms);
  } catch (const InputError& e) {
    throw InputError(OptionLabel("added_mass_terms", style) + ": " + e.what());
  }
  RequireWorkLimit(r.limits.max_steps, "max_steps", style);
  RequireWorkLimit(r.limits.max_rows, "max_rows", style);
}

std::string ModelToRun(const PairRunRequest& request, const Case& c) {
  if (!request.model.empty()) return request.model;
  const bool direct = c.bodies.forebody || c.bodies.decelerator;
  return direct ? "quaternion" : "legacy";
}

QuaternionOptions QuaternionOptionsOf(const PairRunRequest& r, OptionStyle style) {
  CheckPairRunRequest(r, style);
  QuaternionOptions qo;
  qo.integrator = r.integrator == "dopri5" ? QuaternionIntegrator::kDormandPrince54
                                           : QuaternionIntegrator::kRk4;
  qo.dt = r.dt1;
  qo.rtol = r.rtol;
  qo.atol = r.atol;
  qo.mass_rates = r.apparent_mass_rates == "kirchhoff" ? ApparentMassRates::kKirchhoff
                                                       : ApparentMassRates::kLegacyMassFlux;
  qo.euler_branch = r.euler == "principal" ? EulerBranch::kPrincipal : EulerBranch::kContinuous;
  qo.decelerator_damping = DeceleratorDampingFromName(r.decelerator_damping);
  qo.added_mass_terms = AddedMassTermsFromName(r.added_mass_terms);
  qo.limits = r.limits;
  return qo;
}

legacy_euler::LegacyOptions LegacyOptionsOf(const PairRunRequest& r, OptionStyle style) {
  CheckPairRunRequest(r, style);
  legacy_euler::LegacyOptions lo;
  lo.single_precision_trig = !r.double_trig;
  lo.dt1_override = r.dt1;
  lo.limits = r.limits;
  return lo;
}

bool PairRun::failed() const {
  if (quaternion) return quaternion->reason == quaternion::EndReason::kError;
  return legacy && legacy->reason == legacy_euler::EndReason::kError;
}

std::string PairRun::error() const {
  if (quaternion) return quaternion->error;
  return legacy ? legacy->error : std::string();
}

PairRun RunPairCase(const Case& c, const PairRunRequest& request, OptionStyle style,
                    const quaternion::RowSink& sink) {
  CheckPairRunRequest(request, style);
  PairRun run;
  run.model = ModelToRun(request, c);
  if (run.model == "quaternion") {
    run.quaternion = RunQuaternion(c, QuaternionOptionsOf(request, style), sink);
  } else {
    run.legacy = legacy_euler::RunLegacy(c, LegacyOptionsOf(request, style), sink);
  }
  return run;
}

void CheckComparisonTolerances(double rtol, double atol, double error_factor,
                               std::optional<double> dt1, OptionStyle style) {
  RequirePositiveFinite(rtol, "rtol", style);
  RequirePositiveFinite(atol, "atol", style);
  if (!(std::isfinite(error_factor) && error_factor > 1)) {
    throw InputError(OptionLabel("error_factor", style) + " = " + io::FormatNumber(error_factor) +
                     ": must be a finite number above 1");
  }
  if (dt1) RequirePositiveFinite(*dt1, "dt1", style);
}

}  // namespace drogue::core::app
