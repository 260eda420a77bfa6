#pragma once
/// @file
/// A sequence event's trigger as the adaptive integrator sees it: kTime and kAfterEvent are
/// scheduled times (a phase is integrated up to them exactly); kAltitude, kDynamicPressure
/// and kLinkStretch are state events g(t, x) = 0 on the phase's system, located on the
/// DP5(4) dense output (core/numerics/integrators.h) to its event_time_tolerance.

#include <functional>
#include <string>

#include <Eigen/Core>

#include "core/multibody/multibody_system.h"
#include "core/sequence/phase_state.h"
#include "core/sequence/sequence_case.h"

namespace drogue::core::sequence {

/// True for the triggers located as state events (altitude, dynamic pressure, link stretch).
bool IsStateTrigger(const Trigger& trigger);

/// A state trigger's event function on one phase: fires when g rises through 0 (g is
/// oriented so, whatever the trigger's direction).
struct TriggerFunction {
  std::function<double(double, const Eigen::VectorXd&)> g;
  int direction = +1;  ///< as StateEvent::direction
};

/// The event function of a state trigger on `system` (the system of `phase`); false when the
/// node or link it watches is not part of this phase (the event cannot fire in it, and is
/// armed again in the phases that have it). For kLinkStretch on a riser, the length is the
/// chord between the riser's two end points and the rest length the whole riser's.
/// `system` must outlive the function. A trigger fires on a crossing inside a phase, and
/// when it already holds as its phase begins (a link added taut, a node added below the
/// altitude, an equal root of another trigger): TriggerHolds, which the runner checks there.
bool MakeTriggerFunction(const Trigger& trigger, const multibody::MultibodySystem& system,
                         const PhaseState& phase, TriggerFunction* out);

/// Whether the trigger's condition holds at (t, x): g on the side a crossing leaves it on
/// (≥ 0 for a rising trigger, ≤ 0 for a falling one), as at the located root's far bracket end.
bool TriggerHolds(const TriggerFunction& f, double t, const Eigen::VectorXd& x);

/// The trigger in words for the event log, e.g. "altitude of booster fell to 3000 m".
std::string DescribeTrigger(const Trigger& trigger);

/// The inertial position [m] of the attachment point `end` of the state x of `system`.
Eigen::Vector3d EndPosition(const multibody::MultibodySystem& system, const Eigen::VectorXd& x,
                            const multibody::LinkEnd& end);

}  // namespace drogue::core::sequence
