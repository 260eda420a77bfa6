#pragma once
/// @file
/// What a run loop does between steps for the 1974 laws of a model (Model::case_1974,
/// core/multibody/case_1974_laws.h): the inflation latch XPBDI of each reefing stage
/// (LatchInflationState: at every RK4 step start with the step about to be taken, or at a
/// DP5(4) segment's ends with a window of kLatchAtBoundaryWindow) and the times where the
/// drag-area history has a kink or a jump, at which a DP5(4) run restarts (the reefing
/// boundaries TOTRk and each latched stage's TINF, TOI, TOIR). The latch is the run's own
/// state (RunSequence holds it), read by every derivative through the model's binding.

#include <vector>

#include "core/models/parachute_inflation.h"
#include "core/multibody/case_1974_laws.h"
#include "core/multibody/multibody_model.h"
#include "core/multibody/state_layout.h"
#include "core/models/rigid_body_dynamics.h"

namespace drogue::core::multibody {

/// [s] Window handed to LatchInflationState when a DP5(4) segment ends exactly on TOTRk: any
/// positive width works there since t == TOTRk; tiny so no other boundary is caught.
constexpr double kLatchAtBoundaryWindow = 1e-9;

/// Whether the model's 1974 laws carry a drag-area history (a 1974 decelerator, not one given
/// directly): then the run latches XPBDI and restarts DP5(4) at its kinks.
inline bool HasCase1974Inflation(const Model& model) {
  if (!model.case_1974 || model.case_1974->decelerator < 0) return false;
  const QuaternionModel& m = *model.case_1974->model;
  return m.has_decelerator && !m.direct_decelerator;
}

/// Latches XPBDI (LatchInflationState) from the decelerator's axial velocity relative to the
/// air at state x (laid out as `layout`), when the model has a drag-area history.
template <class State>
void LatchCase1974Inflation(const Model& model, const StateLayout& layout, double t,
                            double window, const State& x, models::InflationState* state) {
  if (!HasCase1974Inflation(model)) return;
  const Case1974Binding& b = *model.case_1974;
  const models::RigidBodyKinematics<double> dc = models::UnpackRigidBody<double>(x, layout.offset(b.decelerator));
  models::LatchInflationState(b.model->inflation, t, window, DeceleratorAirVelocity(*b.model, dc).x(),
                      state);
}

/// Times where the drag-area history has a kink or a jump (given the latch `s`), sorted; empty
/// without a drag-area history.
std::vector<double> Case1974InflationBreakpoints(const Model& model, const models::InflationState& s);

}  // namespace drogue::core::multibody
