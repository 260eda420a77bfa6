#pragma once
/// @file
/// Where a phase's drag areas are not smooth in time, and what the runner does there. A
/// ramp's start and end (fill_s > 0) are kinks: CdS is continuous, its slope jumps, so a step
/// must end there (a DP5(4) stop time) and the steps either side are smooth. A step
/// (fill_s = 0) is a jump of CdS itself: both steps that meet there evaluate f at the jump
/// time, the one before with the old CdS (DragAreaRamp::At(start) = from) and the one after
/// must see the new, so a jump ends the integration segment and the model is rebuilt with
/// the ramp settled to its new value (SettleDragAreaJumps) before the next one starts.

#include <vector>

#include "core/multibody/multibody_model.h"

namespace drogue::core::multibody {

/// The times in (after_s, before_s) where a drag area ramp (fill_s > 0) of `model` has a
/// kink (its start and its end), ascending, each once.
std::vector<double> DragAreaKinks(const Model& model, double after_s, double before_s);

/// The earliest time after `after_s` where a drag area of `model` jumps (fill_s = 0 and
/// from_m2 ≠ to_m2); +inf if none.
double NextDragAreaJump(const Model& model, double after_s);

/// Every drag area of `model` that has jumped by t_s (fill_s = 0, start_s ≤ t_s) made
/// constant at its new value, so that At(t_s) is the value after the jump. Returns whether
/// any changed.
bool SettleDragAreaJumps(double t_s, Model* model);

}  // namespace drogue::core::multibody
