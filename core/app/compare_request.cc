#include "core/app/compare_request.h"

#include "core/app/run_request.h"
#include "core/compare/divergence.h"
#include "core/models/error.h"

using drogue::core::models::Case;
using drogue::core::models::DeceleratorDampingFromName;
using drogue::core::quaternion::EulerBranch;
using drogue::core::models::InputError;

namespace drogue::core::app {

void ApplyCompareOverrides(const CompareRequest& request, Case* c, OptionStyle style) {
  if (request.t_end) {
    if (!(*request.t_end > c->control.t0)) {
      throw InputError(OptionLabel("t_end", style) + " " + std::to_string(*request.t_end) +
                       " must be after TO = " + std::to_string(c->control.t0));
    }
    c->control.ttt = *request.t_end;
  }
  if (request.epsi) {
    if (!(*request.epsi > 0 && *request.epsi < 1)) {
      throw InputError(OptionLabel("epsi", style) + " " + std::to_string(*request.epsi) +
                       " must be in (0, 1) (1 - |sin THEE| < EPSI)");
    }
    c->control.epsi = *request.epsi;
  }
}

compare::ComparisonSettings ComparisonSettingsOf(const CompareRequest& request, const Case& c,
                                                 OptionStyle style) {
  CheckComparisonTolerances(request.rtol, request.atol, request.error_factor, request.dt1, style);
  RequireChoice(request.euler, EulerChoices(), "euler", style);
  RequireChoice(request.decelerator_damping, DeceleratorDampingChoices(), "decelerator_damping",
                style);
  compare::ComparisonSettings settings;
  settings.rtol = request.rtol;
  settings.atol = request.atol;
  settings.error_factor = request.error_factor;
  settings.legacy.single_precision_trig = !request.double_trig;
  settings.legacy.limits = request.limits;
  settings.legacy.dt1_override = request.dt1;
  settings.thresholds = compare::DefaultThresholds();
  for (const std::string& spec : request.thresholds) {
    compare::SetThreshold(spec, c.units, &settings.thresholds);
  }
  settings.euler_branch = request.euler == "principal" ? EulerBranch::kPrincipal
                                                       : EulerBranch::kContinuous;
  settings.reference_damping = DeceleratorDampingFromName(request.decelerator_damping);
  return settings;
}

}  // namespace drogue::core::app
